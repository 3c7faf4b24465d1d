//! `ops mesh.obj [--dual D] [--laplacian L] [--json]`: the DEC operators (the kernels'
//! `operators_report`, as `decflow ops`).

use crate::choice::{pick, Names};
use crate::io::{input, load_mesh, CliError};
use decflow_kernels::dec::geometry::DualArea;
use decflow_kernels::dec::operators::export::operators_report;
use decflow_kernels::dec::operators::laplacian::LaplacianKind;

/// DEC operators in the documented orderings (docs/conventions.md): edges ([tail, head]), hodge0,
/// hodge1, hodge2 (diagonals), d0, d1 and laplacian (the PSD Laplacian of --laplacian), the sparse
/// ones as triplets [row, col, value].
#[derive(clap::Args)]
pub struct Args {
    /// the OBJ file
    mesh: Option<String>,
    /// the dual area of ⋆0 (default: the kernels' default)
    #[arg(long, value_parser = Names::<DualArea>::new())]
    dual: Option<String>,
    /// the Laplacian (default: the kernels' default)
    #[arg(long, value_parser = Names::<LaplacianKind>::new())]
    laplacian: Option<String>,
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<String, CliError> {
    let dual: DualArea = pick("dual", a.dual.as_deref())?;
    let kind: LaplacianKind = pick("laplacian", a.laplacian.as_deref())?;
    let path = input(&a.mesh, "OBJ mesh")?;
    let m = load_mesh(path)?;
    let r = operators_report(&m.mesh, &m.positions, dual, kind).map_err(|e| CliError::new(format!("{path}: {e}")))?;
    let text = serde_json::to_string(&r).expect("reports serialise");
    if a.json {
        return Ok(text + "\n");
    }
    let v: serde_json::Value = serde_json::from_str(&text).expect("own JSON");
    let len = |k: &str| v[k].as_array().map_or(0, Vec::len);
    Ok(format!(
        "edges {}; d0 {} nonzeros; d1 {} nonzeros; {} laplacian {} nonzeros (use --json for the values)\n",
        len("edges"),
        len("d0"),
        len("d1"),
        kind.name(),
        len("laplacian")
    ))
}
