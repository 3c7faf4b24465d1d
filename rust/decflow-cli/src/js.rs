//! Numbers written the way the JS CLI writes them, so both builds print the same bytes:
//! [`to_json`] (serde JSON with JavaScript's `Number.prototype.toString` for every float, as
//! `JSON.stringify` writes them: `1` not `1.0`, `1e-7`, `1e+21`, `-0` as `0`), [`to_precision`]
//! and [`to_exponential`] (JavaScript's `toPrecision` / `toExponential`, for the text summaries).

use serde::Serialize;
use std::io;

/// The shortest round-trip digits of a finite, non-zero `|x|` and the decimal exponent `n` with
/// `|x| = 0.d₁d₂… × 10ⁿ` (ECMAScript's Number::toString, step 5).
fn shortest(x: f64) -> (String, i32) {
    let s = format!("{:e}", x.abs()); // Rust prints the shortest round-trip digits too
    let (mantissa, exp) = s.split_once('e').expect("LowerExp has an exponent");
    let digits: String = mantissa.chars().filter(|c| *c != '.').collect();
    (digits, exp.parse::<i32>().expect("integer exponent") + 1)
}

/// `x` as JavaScript's `String(x)` (`NaN`, `Infinity` for the non-finite).
pub fn number(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return if x.is_nan() {
            "NaN".into()
        } else if x > 0.0 {
            "Infinity".into()
        } else {
            "-Infinity".into()
        };
    }
    let sign = if x < 0.0 { "-" } else { "" };
    let (d, n) = shortest(x);
    let k = d.len() as i32;
    let body = if k <= n && n <= 21 {
        format!("{d}{}", "0".repeat((n - k) as usize))
    } else if 0 < n && n <= 21 {
        format!("{}.{}", &d[..n as usize], &d[n as usize..])
    } else if -6 < n && n <= 0 {
        format!("0.{}{d}", "0".repeat((-n) as usize))
    } else {
        let e = n - 1;
        let m = if k == 1 { d.clone() } else { format!("{}.{}", &d[..1], &d[1..]) };
        format!("{m}e{}{}", if e < 0 { '-' } else { '+' }, e.abs())
    };
    format!("{sign}{body}")
}

/// Digits and exponent of `x` rounded to `p` significant digits: `x ≈ d₁.d₂…d_p × 10^e`.
fn rounded(x: f64, p: usize) -> (String, i32) {
    let s = format!("{:.*e}", p - 1, x.abs());
    let (mantissa, exp) = s.split_once('e').expect("LowerExp has an exponent");
    (mantissa.chars().filter(|c| *c != '.').collect(), exp.parse().expect("integer exponent"))
}

/// JavaScript's `x.toPrecision(p)` (1 ≤ p ≤ 100).
pub fn to_precision(x: f64, p: usize) -> String {
    if !x.is_finite() {
        return number(x);
    }
    let sign = if x < 0.0 { "-" } else { "" };
    let (d, e) = if x == 0.0 { ("0".repeat(p), 0) } else { rounded(x, p) };
    let body = if e < -6 || e >= p as i32 {
        let m = if p == 1 { d.clone() } else { format!("{}.{}", &d[..1], &d[1..]) };
        format!("{m}e{}{}", if e < 0 { '-' } else { '+' }, e.abs())
    } else if e >= 0 {
        let int = (e + 1) as usize;
        if int == p {
            d
        } else {
            format!("{}.{}", &d[..int], &d[int..])
        }
    } else {
        format!("0.{}{d}", "0".repeat((-e - 1) as usize))
    };
    format!("{sign}{body}")
}

/// JavaScript's `x.toExponential(f)`.
pub fn to_exponential(x: f64, f: usize) -> String {
    if !x.is_finite() {
        return number(x);
    }
    let sign = if x < 0.0 { "-" } else { "" };
    let (d, e) = if x == 0.0 { ("0".repeat(f + 1), 0) } else { rounded(x, f + 1) };
    let m = if f == 0 { d.clone() } else { format!("{}.{}", &d[..1], &d[1..]) };
    format!("{sign}{m}e{}{}", if e < 0 { '-' } else { '+' }, e.abs())
}

/// serde_json's compact formatter with floats written by [`number`] (`null` for non-finite, as
/// `JSON.stringify`).
struct JsFormatter;

impl serde_json::ser::Formatter for JsFormatter {
    fn write_f64<W: ?Sized + io::Write>(&mut self, w: &mut W, x: f64) -> io::Result<()> {
        w.write_all(if x.is_finite() { number(x) } else { "null".into() }.as_bytes())
    }
    fn write_f32<W: ?Sized + io::Write>(&mut self, w: &mut W, x: f32) -> io::Result<()> {
        self.write_f64(w, x as f64)
    }
}

/// `v` as `JSON.stringify(v)` writes it (keys in the order serde gives them).
pub fn to_json(v: &impl Serialize) -> String {
    let mut out = Vec::new();
    v.serialize(&mut serde_json::Serializer::with_formatter(&mut out, JsFormatter)).expect("reports serialise");
    String::from_utf8(out).expect("JSON is UTF-8")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_as_javascript_writes_them() {
        let cases = [
            (1.0, "1"),
            (-0.0, "0"),
            (0.1, "0.1"),
            (1e-7, "1e-7"),
            (1.5e-7, "1.5e-7"),
            (0.000001, "0.000001"),
            (123456.789, "123456.789"),
            (1e21, "1e+21"),
            (1e20, "100000000000000000000"),
            (-2.5e-10, "-2.5e-10"),
            (12.566370614359172, "12.566370614359172"),
        ];
        for (x, s) in cases {
            assert_eq!(number(x), s, "{x}");
        }
        assert_eq!(to_json(&serde_json::json!({"a": [1.0, 0.5, f64::NAN], "b": 3})), r#"{"a":[1,0.5,null],"b":3}"#);
    }

    #[test]
    fn to_precision_and_to_exponential_as_javascript() {
        assert_eq!(to_precision(12.566370614359172, 6), "12.5664");
        assert_eq!(to_precision(0.000123456789, 6), "0.000123457");
        assert_eq!(to_precision(1.23456789e-7, 4), "1.235e-7");
        assert_eq!(to_precision(123456789.0, 6), "1.23457e+8");
        assert_eq!(to_precision(100000.0, 6), "100000");
        assert_eq!(to_precision(0.0, 3), "0.00");
        assert_eq!(to_precision(-1.0, 4), "-1.000");
        assert_eq!(to_precision(999999.5, 6), "1.00000e+6");
        assert_eq!(to_exponential(1.2345e-5, 2), "1.23e-5");
        assert_eq!(to_exponential(0.0, 2), "0.00e+0");
        assert_eq!(to_exponential(31415.9, 3), "3.142e+4");
    }
}
