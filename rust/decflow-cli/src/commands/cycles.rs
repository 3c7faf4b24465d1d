//! `cycles mesh.obj|cx.json [--json]`: Betti numbers (ℚ and ℤ₂) and a basis of H1 and H2 over the
//! rationals as signed lists of edges and faces (docs/dec.md#dec-generators), as `decflow cycles`.

use super::dec_input::{at, is_obj, load_dec_input};
use crate::io::CliError;
use crate::js::to_json;

/// Homology generators over the rationals. JSON: betti, betti_z2, euler_characteristic, edges,
/// faces, h1 and h2 (each generator a list of [index, coefficient]), methods.
#[derive(clap::Args)]
pub struct Args {
    /// the OBJ mesh or JSON complex
    input: Option<String>,
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<String, CliError> {
    let (path, input) = load_dec_input(a.input.as_deref())?;
    let r = input.cycles().map_err(at(path))?;
    if a.json {
        return Ok(to_json(&r) + "\n");
    }
    let v = serde_json::to_value(&r).expect("reports serialise");
    let list = |k: &str| v[k].as_array().map_or(0, Vec::len);
    let join = |k: &str| v[k].as_array().into_iter().flatten().map(|x| x.to_string()).collect::<Vec<_>>().join(", ");
    let method = |i: usize| v["methods"][i].as_str().unwrap_or_default().to_string();
    let h1: Vec<String> =
        v["h1"].as_array().into_iter().flatten().map(|g| g.as_array().map_or(0, Vec::len).to_string()).collect();
    let lengths = if h1.is_empty() { String::new() } else { format!(", lengths {} edges", h1.join(", ")) };
    Ok([
        format!(
            "{path}: {}, {} edges, {} faces",
            if is_obj(path) { "mesh numbering" } else { "complex numbering" },
            list("edges"),
            list("faces")
        ),
        format!("Betti over ℚ ({}), over ℤ₂ ({}), χ = {}", join("betti"), join("betti_z2"), v["euler_characteristic"]),
        format!("H1: {} generator(s) by {}{lengths}", list("h1"), method(0)),
        format!("H2: {} generator(s) by {}", list("h2"), method(1)),
    ]
    .join("\n")
        + "\n")
}
