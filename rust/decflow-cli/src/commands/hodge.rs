//! `hodge mesh.obj|cx.json --form form.json [--inner-product I] [--out parts.json] [--json]`:
//! Hodge decomposition ω = dα + δβ + h of a 1-form on a closed surface (docs/dec.md#dec-hodge), as
//! `decflow hodge`.

use super::dec_input::{at, load_dec_input};
use crate::choice::{pick, Names};
use crate::io::{read_values, write_file, CliError};
use crate::js::{to_exponential, to_json, to_precision};
use decflow_kernels::hodge::InnerProduct;

/// form.json: {"values": [one per edge]} in the edge order and orientation of `cycles` / `ops`.
/// JSON: harmonic_dimension, norms {exact, coexact, harmonic, total}, inner_product and the
/// errors; --out writes {exact, coexact, harmonic, alpha, beta, harmonic_coefficients}.
#[derive(clap::Args)]
pub struct Args {
    /// the OBJ mesh or JSON complex (a closed surface)
    input: Option<String>,
    /// the 1-form, {"values": [one per edge]}
    #[arg(long)]
    form: Option<String>,
    /// the inner product of 1-forms
    #[arg(long, value_parser = Names::<InnerProduct>::new())]
    inner_product: Option<String>,
    /// write the parts here (JSON)
    #[arg(long)]
    out: Option<String>,
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<String, CliError> {
    let form =
        a.form.as_deref().ok_or_else(|| CliError::usage("missing --form form.json ({\"values\": [one per edge]})"))?;
    let inner: InnerProduct = pick("inner-product", a.inner_product.as_deref())?;
    let (path, mut input) = load_dec_input(a.input.as_deref())?;
    let values = read_values(form, "values")?;
    let r = input.hodge(&values, inner).map_err(at(path))?;
    if let Some(out) = &a.out {
        write_file(out, &(to_json(&r.parts) + "\n"))?;
    }
    if a.json {
        return Ok(to_json(&r.report) + "\n");
    }
    let v = serde_json::to_value(&r.report).expect("reports serialise");
    let n = |k: &str| to_precision(v["norms"][k].as_f64().unwrap_or(f64::NAN), 6);
    let e = |k: &str| to_exponential(v[k].as_f64().unwrap_or(f64::NAN), 2);
    Ok(format!(
        "harmonic dimension {} ({}); norms exact {}, coexact {}, harmonic {}, total {}; reconstruction error {}, orthogonality error {}\n",
        v["harmonic_dimension"],
        v["inner_product"].as_str().unwrap_or_default(),
        n("exact"),
        n("coexact"),
        n("harmonic"),
        n("total"),
        e("reconstruction_error"),
        e("orthogonality_error")
    ))
}
