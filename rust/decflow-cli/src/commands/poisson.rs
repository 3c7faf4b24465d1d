//! `poisson mesh.obj|cx.json --rho rho.json [--json]`: Δφ = ρ − ρ̄ on a surface
//! (docs/dec.md#dec-poisson), as `decflow poisson`.

use super::dec_input::{at, load_dec_input};
use crate::io::{read_values, CliError};
use crate::js::{to_exponential, to_json, to_precision};

/// rho.json: {"rho": [one per vertex]} in the file's vertex order. JSON: phi (per vertex),
/// rho_mean (per vertex), residual (max |Δφ − (ρ − ρ̄)| / max |ρ − ρ̄|).
#[derive(clap::Args)]
pub struct Args {
    /// the OBJ mesh or JSON complex
    input: Option<String>,
    /// the density, {"rho": [one per vertex]}
    #[arg(long)]
    rho: Option<String>,
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<String, CliError> {
    let rho =
        a.rho.as_deref().ok_or_else(|| CliError::usage("missing --rho rho.json ({\"rho\": [one per vertex]})"))?;
    let (path, mut input) = load_dec_input(a.input.as_deref())?;
    let values = read_values(rho, "rho")?;
    let r = input.poisson(&values).map_err(at(path))?;
    if a.json {
        return Ok(to_json(&r) + "\n");
    }
    let (lo, hi) = r.phi.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| (lo.min(x), hi.max(x)));
    Ok(format!(
        "φ on {} vertices, min {}, max {}; residual {}\n",
        r.phi.len(),
        to_precision(lo, 6),
        to_precision(hi, 6),
        to_exponential(r.residual, 2)
    ))
}
