//! `complex file.json [--dual D] [--json]`: f-vector, Euler characteristic and Betti numbers of a
//! simplicial complex; with positions and --dual the diagonal Hodge stars (docs/dec.md#dec-stars),
//! as `decflow complex`.

use super::dec_input::{at, load_complex};
use crate::choice::{pick, Names};
use crate::io::CliError;
use crate::js::to_json;
use decflow_kernels::dec::geometry::DualArea;

/// Input: {"simplices": [[0,1,2], …], "vertices": [[x,y,z], …]}. Output: dimension, f_vector,
/// euler_characteristic, betti; with --dual also simplices_by_dim and hodge [⋆0, …, ⋆n].
#[derive(clap::Args)]
pub struct Args {
    /// the complex JSON file
    complex: Option<String>,
    /// the duals of the stars (needs "vertices" and a pure complex)
    #[arg(long, value_parser = Names::<DualArea>::new())]
    dual: Option<String>,
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<String, CliError> {
    let dual: Option<DualArea> = a.dual.as_deref().map(|d| pick("dual", Some(d))).transpose()?;
    let path = a.complex.as_deref().ok_or_else(|| CliError::usage("missing input: give the complex JSON file"))?;
    let mut lab = load_complex(path)?;
    let r = lab.complex_report(dual).map_err(at(path))?;
    if a.json {
        return Ok(to_json(&r) + "\n");
    }
    let join = |v: &[usize]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(", ");
    let mut out =
        format!("f-vector ({}), χ = {}, Betti ({})\n", join(&r.f_vector), r.euler_characteristic, join(&r.betti));
    for (i, s) in r.hodge.iter().flatten().enumerate() {
        out += &format!("⋆{i}: {} values\n", s.len());
    }
    Ok(out)
}
