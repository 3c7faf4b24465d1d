//! The OBJ parser (syntax in the module docs of [`crate::obj`]).

use super::{ObjData, ObjError, ObjErrorKind, ObjWarning};

const IGNORED: &[&str] = &[
    "vt",
    "vn",
    "vp",
    "o",
    "g",
    "s",
    "mtllib",
    "usemtl",
    "l",
    "p",
    "cstype",
    "deg",
    "bmat",
    "step",
    "curv",
    "curv2",
    "surf",
    "parm",
    "trim",
    "hole",
    "scrv",
    "sp",
    "end",
    "con",
    "mg",
    "bevel",
    "c_interp",
    "d_interp",
    "lod",
    "shadow_obj",
    "trace_obj",
    "ctech",
    "stech",
    "maplib",
    "usemap",
];

fn err(line: usize, kind: ObjErrorKind, message: String) -> ObjError {
    ObjError { line, kind, message }
}

fn show(tok: &str) -> String {
    let t: String = tok.chars().take(40).collect();
    if t.len() < tok.len() {
        format!("{t}…")
    } else {
        t
    }
}

/// Size limits (docs/robustness.md): inputs above them are refused with a message naming the limit,
/// so memory stays bounded (a 2M-vertex, 4M-face mesh fits; WASM memory is at most 4 GB).
pub const MAX_BYTES: usize = 256 << 20;
/// Largest number of vertices accepted.
pub const MAX_VERTICES: usize = 4_000_000;
/// Largest number of triangles (after fan triangulation) accepted.
pub const MAX_TRIANGLES: usize = 8_000_000;

/// Reads OBJ text given as bytes (so that non-UTF-8 input is reported with its line).
///
/// Errors: an [`ObjError`] naming the first offending line — see [`ObjErrorKind`].
pub fn read_obj(bytes: &[u8]) -> Result<ObjData, ObjError> {
    if bytes.len() > MAX_BYTES {
        let mb = |b: usize| b / (1 << 20);
        return Err(err(
            0,
            ObjErrorKind::TooLarge,
            format!("the file is {} MB; the limit is {} MB", mb(bytes.len()), mb(MAX_BYTES)),
        ));
    }
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let mut out = ObjData::default();
    // positive indices may refer forward: checked after the whole file is read
    let mut pending: Vec<(usize, u32)> = Vec::new(); // (line, max positive index) per f line
    let mut saw_data = false;
    let mut refs: Vec<u32> = Vec::new();
    for (ln0, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let line_no = ln0 + 1;
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        let Ok(text) = std::str::from_utf8(raw) else {
            return Err(err(line_no, ObjErrorKind::NotText, "line is not valid UTF-8 text (binary data?)".into()));
        };
        if text.chars().any(|c| c.is_control() && c != '\t' && c != '\x0c' && c != '\r') {
            return Err(err(line_no, ObjErrorKind::NotText, "line holds control characters (binary data?)".into()));
        }
        let text = match text.find('#') {
            Some(i) => &text[..i],
            None => text,
        };
        let mut toks = text.split_ascii_whitespace();
        let Some(key) = toks.next() else { continue };
        saw_data = true;
        match key {
            "v" => {
                let mut c = [0.0f64; 3];
                let mut n = 0usize;
                for t in toks {
                    let x: f64 = t.parse().map_err(|_| {
                        err(
                            line_no,
                            ObjErrorKind::BadNumber,
                            format!("vertex coordinate '{}' is not a number", show(t)),
                        )
                    })?;
                    if !x.is_finite() {
                        return Err(err(
                            line_no,
                            ObjErrorKind::BadNumber,
                            format!("vertex coordinate '{}' is not finite", show(t)),
                        ));
                    }
                    if n < 3 {
                        c[n] = x;
                    }
                    n += 1;
                }
                if n < 3 {
                    return Err(err(line_no, ObjErrorKind::BadVertex, format!("vertex has {n} coordinates (needs 3)")));
                }
                if n > 7 {
                    return Err(err(
                        line_no,
                        ObjErrorKind::BadVertex,
                        format!("vertex has {n} numbers (at most 7: x y z [w] or x y z r g b)"),
                    ));
                }
                if out.positions.len() >= MAX_VERTICES {
                    return Err(err(
                        line_no,
                        ObjErrorKind::TooLarge,
                        format!("too many vertices: the limit is {MAX_VERTICES}"),
                    ));
                }
                out.positions.push(c);
            }
            "f" => {
                refs.clear();
                let count = out.positions.len() as i64;
                let mut max_pos = 0u32;
                for t in toks {
                    let mut parts = t.split('/');
                    let vs = parts.next().unwrap_or("");
                    for (q, extra) in parts.enumerate() {
                        if q >= 2 || (!extra.is_empty() && extra.parse::<i64>().is_err()) {
                            return Err(err(
                                line_no,
                                ObjErrorKind::BadIndex,
                                format!("face vertex '{}' is not of the form v, v/vt, v//vn or v/vt/vn", show(t)),
                            ));
                        }
                    }
                    let k: i64 = vs.parse().map_err(|_| {
                        err(line_no, ObjErrorKind::BadIndex, format!("face index '{}' is not an integer", show(t)))
                    })?;
                    let idx = if k > 0 {
                        if k > u32::MAX as i64 - 1 {
                            return Err(err(
                                line_no,
                                ObjErrorKind::BadIndex,
                                format!("face index {k} is out of range"),
                            ));
                        }
                        max_pos = max_pos.max(k as u32);
                        (k - 1) as u32
                    } else if k < 0 {
                        let r = count + k;
                        if r < 0 {
                            return Err(err(
                                line_no,
                                ObjErrorKind::BadIndex,
                                format!(
                                    "relative face index {k} points before the first vertex ({count} vertices so far)"
                                ),
                            ));
                        }
                        r as u32
                    } else {
                        return Err(err(
                            line_no,
                            ObjErrorKind::BadIndex,
                            "face index 0 is invalid (OBJ indices start at 1)".into(),
                        ));
                    };
                    refs.push(idx);
                }
                if refs.len() < 3 {
                    return Err(err(
                        line_no,
                        ObjErrorKind::ShortFace,
                        format!("face has {} vertices (needs at least 3)", refs.len()),
                    ));
                }
                if max_pos as usize > out.positions.len() {
                    pending.push((line_no, max_pos));
                }
                if out.faces.len() + refs.len() - 2 > MAX_TRIANGLES {
                    return Err(err(
                        line_no,
                        ObjErrorKind::TooLarge,
                        format!("too many faces: the limit is {MAX_TRIANGLES} triangles"),
                    ));
                }
                for i in 1..refs.len() - 1 {
                    out.faces.push([refs[0], refs[i], refs[i + 1]]);
                }
                out.polygon_count += 1;
            }
            k if IGNORED.contains(&k) => {}
            k => {
                out.warning_count += 1;
                if out.warnings.len() < 100 {
                    out.warnings
                        .push(ObjWarning { line: line_no, message: format!("unknown keyword '{}' ignored", show(k)) });
                }
            }
        }
    }
    let nv = out.positions.len();
    if let Some(&(line, k)) = pending.iter().find(|&&(_, k)| k as usize > nv) {
        return Err(err(
            line,
            ObjErrorKind::BadIndex,
            format!("face index {k} is out of range (the file has {nv} vertices)"),
        ));
    }
    if !saw_data {
        return Err(err(0, ObjErrorKind::Empty, "empty file (no vertices, no faces)".into()));
    }
    if out.faces.is_empty() {
        return Err(err(0, ObjErrorKind::NoFaces, format!("no faces ({nv} vertices but no 'f' line)")));
    }
    Ok(out)
}

/// [`read_obj`] for text already in memory.
pub fn read_obj_str(s: &str) -> Result<ObjData, ObjError> {
    read_obj(s.as_bytes())
}
