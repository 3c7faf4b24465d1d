//! `mcf mesh.obj --laplacian L --step T --steps N [...] --out out.obj [--json]`: implicit mean
//! curvature flow ([Desbrun99]; docs/mcf.md#mcf-system), as `decflow mcf`: the same options object
//! for the kernels' `surface_stepper`, the same reports.

use super::surface_run::{outcome, positive, run_steps, step_count};
use crate::choice::{pick, Names};
use crate::io::{input, load_mesh, write_obj, CliError};
use crate::js::{number, to_json, to_precision};
use decflow_kernels::dec::operators::laplacian::LaplacianKind;
use decflow_kernels::mcf::Normalization;
use decflow_kernels::solve::SolverChoice;
use decflow_kernels::surface::{surface_stepper, SurfaceOptions};
use serde_json::{json, Value};

/// Backward-Euler mean curvature flow, T in world units as in (M + tL)x = Mx₀. JSON: {laplacian,
/// step, h2, steps: [{step, volume, area, seconds, solver, slivers, turned_over, quality_warning,
/// …}]} with step 0 the input; --out writes the final mesh as OBJ at full precision.
#[derive(clap::Args)]
pub struct Args {
    /// the OBJ file
    mesh: Option<String>,
    /// the Laplacian
    #[arg(long, value_parser = Names::<LaplacianKind>::new())]
    laplacian: Option<String>,
    /// the step T in world units (T/h2 is the scale-free step)
    #[arg(long, allow_hyphen_values = true)]
    step: Option<String>,
    /// number of steps (default 1)
    #[arg(long, allow_hyphen_values = true)]
    steps: Option<String>,
    /// keep the Laplacian of the input mesh
    #[arg(long)]
    fixed_laplacian: bool,
    /// the normalisation after each step
    #[arg(long, value_parser = Names::<Normalization>::new())]
    normalize: Option<String>,
    /// keep the boundary vertices in place
    #[arg(long)]
    fix_boundary: bool,
    /// the linear solver
    #[arg(long, value_parser = Names::<SolverChoice>::new())]
    solver: Option<String>,
    /// retry a refused step with the step halved (up to 4 times) and go on at that step
    #[arg(long)]
    adaptive: bool,
    /// write the final mesh here (OBJ)
    #[arg(long)]
    out: Option<String>,
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<String, CliError> {
    let t =
        positive(a.step.as_deref()).ok_or_else(|| CliError::usage("--step must be a positive number (world units)"))?;
    let steps = step_count(a.steps.as_deref())?;
    let laplacian: LaplacianKind = pick("laplacian", a.laplacian.as_deref())?;
    let normalize: Normalization = pick("normalize", a.normalize.as_deref())?;
    let solver: SolverChoice = pick("solver", a.solver.as_deref())?;
    let options = json!({
        "flow": "mcf", "laplacian": laplacian.name(), "fixedLaplacian": a.fixed_laplacian,
        "normalize": normalize.name(), "fixBoundary": a.fix_boundary, "solver": solver.name(),
    });
    let path = input(&a.mesh, "OBJ mesh")?;
    let m = load_mesh(path)?;
    let faces = m.mesh.faces().to_vec();
    let mut flow = SurfaceOptions::from_json(&options.to_string())
        .and_then(|o| surface_stepper(m.mesh, m.positions, o))
        .map_err(|e| CliError::new(format!("{path}: {}", e.message)))?;
    let s0 = flow.state();
    let first = json!({ "step": 0, "volume": s0["volume"], "area": s0["area"], "willmore": s0["willmore"], "seconds": 0, "solver": null });
    let run = run_steps(&mut *flow, first, t, steps, a.adaptive);
    if let Some(out) = &a.out {
        write_obj(out, flow.positions(), &faces, m.tex.as_ref())?;
    }
    let text = if a.json {
        #[derive(serde::Serialize)]
        struct Out<'a> {
            laplacian: &'static str,
            step: f64,
            h2: &'a Value,
            steps: &'a [Value],
            #[serde(skip_serializing_if = "Option::is_none")]
            error: &'a Option<String>,
        }
        let out = Out { laplacian: laplacian.name(), step: t, h2: &s0["h2"], steps: &run.reports, error: &run.failure };
        to_json(&out) + "\n"
    } else {
        summary(laplacian.name(), t, &s0, &run.reports)
    };
    outcome(text, run.failure)
}

/// The text summary (as `decflow mcf` without --json).
fn summary(laplacian: &str, t: f64, s0: &Value, reports: &[Value]) -> String {
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let last = &reports[reports.len() - 1];
    let mut out = format!(
        "{laplacian} MCF, t = {} ({} h²): {} steps, volume {} → {}, area {} → {}\n",
        number(t),
        to_precision(t / f(&s0["h2"]), 3),
        reports.len() - 1,
        to_precision(f(&s0["volume"]), 6),
        to_precision(f(&last["volume"]), 6),
        to_precision(f(&s0["area"]), 6),
        to_precision(f(&last["area"]), 6)
    );
    let warned: Vec<&Value> = reports.iter().filter(|r| truthy(&r["quality_warning"])).collect();
    if let Some(w) = warned.last() {
        out += &format!(
            "mesh quality: warned at {} steps, last at step {}: {}\n",
            warned.len(),
            w["step"],
            w["quality_warning"].as_str().unwrap_or_default()
        );
    }
    let halved = reports.iter().filter(|r| r["halvings"].as_f64().is_some_and(|h| h > 0.0)).count();
    if halved > 0 {
        out += &format!(
            "adaptive: {halved} steps were refused and retried smaller; the run went on at {}\n",
            number(f(&last["step_used"]))
        );
    }
    out
}

/// JavaScript truthiness of a JSON value.
pub fn truthy(v: &Value) -> bool {
    match v {
        Value::Null => false,
        Value::Bool(b) => *b,
        Value::Number(n) => n.as_f64().is_some_and(|x| x != 0.0),
        Value::String(s) => !s.is_empty(),
        _ => true,
    }
}
