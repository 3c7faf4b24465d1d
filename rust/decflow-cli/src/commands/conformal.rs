//! `conformal mesh.obj --step TAU --steps N [--out out.obj] [--json]`: conformal curvature flow
//! ([Crane13]; docs/conformal.md#conformal-step) of a closed surface of any genus, as `decflow
//! conformal`: the same options object for the kernels' `surface_stepper`, the adaptive step on by
//! default (the kernels' `surface_flow` choice says so).

use super::surface_run::{outcome, positive, run_steps, step_count};
use crate::choice::{pick, Names};
use crate::io::{input, load_mesh, write_obj, CliError};
use crate::js::{number, to_json, to_precision};
use decflow_kernels::conformal::{ConstraintSet, EigenMethod};
use decflow_kernels::core::NamedChoice;
use decflow_kernels::surface::{surface_stepper, SurfaceFlowKind, SurfaceOptions};
use serde_json::{json, Map, Value};

/// Conformal Willmore flow by spin transformations; TAU is the step in curvature space (stable
/// below 1). A refused step is retried with τ halved, up to 4 times (--no-adaptive: off). JSON:
/// {step, constraints, handle_cycles, steps: [{step, willmore, eigen_residual, eigen_method,
/// poisson_misfit, qc_mean, qc_max, seconds, phases, step_used, halvings}], phase_seconds}.
#[derive(clap::Args)]
pub struct Args {
    /// the OBJ file (closed, connected, oriented manifold)
    mesh: Option<String>,
    /// τ in curvature space (default: the kernels' default step)
    #[arg(long, allow_hyphen_values = true)]
    step: Option<String>,
    /// number of steps (default 1)
    #[arg(long, allow_hyphen_values = true)]
    steps: Option<String>,
    /// the eigensolver
    #[arg(long, value_parser = Names::<EigenMethod>::new())]
    eigen: Option<String>,
    /// the constraint set (for comparisons)
    #[arg(long, value_parser = Names::<ConstraintSet>::new())]
    constraints: Option<String>,
    /// --constraints conformal-no-handles
    #[arg(long)]
    no_handle_constraints: bool,
    /// --constraints conformal-no-projection
    #[arg(long)]
    no_projection: bool,
    /// turn the adaptive step off
    #[arg(long)]
    no_adaptive: bool,
    /// the adaptive step (the default)
    #[arg(long)]
    adaptive: bool,
    /// write the final mesh here (OBJ)
    #[arg(long)]
    out: Option<String>,
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

/// The constraint set named by --constraints or one of its two shorthands (at most one of them).
fn constraint_set(a: &Args) -> Result<ConstraintSet, CliError> {
    let mut given: Vec<ConstraintSet> = Vec::new();
    if a.constraints.is_some() {
        given.push(pick("constraints", a.constraints.as_deref())?);
    }
    for (on, name) in [(a.no_handle_constraints, "conformal-no-handles"), (a.no_projection, "conformal-no-projection")]
    {
        if on {
            given.push(ConstraintSet::from_name(name).expect("a kernels' constraint set"));
        }
    }
    given.dedup();
    if given.iter().any(|c| *c != given[0]) {
        return Err(CliError::usage("choose one of --constraints, --no-handle-constraints and --no-projection"));
    }
    Ok(given.first().copied().unwrap_or_default())
}

pub fn run(a: Args) -> Result<String, CliError> {
    let spec = SurfaceFlowKind::Conformal.spec();
    let tau = match a.step.as_deref() {
        None => Some(spec.default_step),
        raw => positive(raw),
    }
    .ok_or_else(|| CliError::usage("--step must be a positive number (τ in curvature space)"))?;
    let steps = step_count(a.steps.as_deref())?;
    let method: EigenMethod = pick("eigen", a.eigen.as_deref())?;
    let constraints = constraint_set(&a)?;
    let adaptive = if a.no_adaptive { false } else { a.adaptive || spec.adaptive_default };
    let path = input(&a.mesh, "OBJ mesh")?;
    let m = load_mesh(path)?;
    let faces = m.mesh.faces().to_vec();
    let options =
        json!({ "flow": "conformal", "eigen": { "method": method.name() }, "constraints": constraints.name() });
    let mut flow = SurfaceOptions::from_json(&options.to_string())
        .and_then(|o| surface_stepper(m.mesh, m.positions, o))
        .map_err(|e| CliError::new(format!("{path}: {}", e.message)))?;
    let s0 = flow.state();
    let first =
        json!({ "step": 0, "willmore": s0["willmore"], "eigen_residual": 0, "qc_mean": 1, "qc_max": 1, "seconds": 0 });
    let run = run_steps(&mut *flow, first, tau, steps, adaptive);
    let mut totals = Map::new();
    for r in &run.reports[1..] {
        for (p, s) in r["phases"].as_object().into_iter().flatten() {
            let sum = totals.get(p).and_then(Value::as_f64).unwrap_or(0.0) + s.as_f64().unwrap_or(0.0);
            totals.insert(p.clone(), Value::from(sum));
        }
    }
    if let Some(out) = &a.out {
        write_obj(out, flow.positions(), &faces, m.tex.as_ref())?;
    }
    let text = if a.json {
        #[derive(serde::Serialize)]
        struct Out<'a> {
            step: f64,
            constraints: &'static str,
            handle_cycles: &'a Value,
            steps: &'a [Value],
            phase_seconds: &'a Map<String, Value>,
            #[serde(skip_serializing_if = "Option::is_none")]
            error: &'a Option<String>,
        }
        let out = Out {
            step: tau,
            constraints: constraints.name(),
            handle_cycles: &s0["handle_cycles"],
            steps: &run.reports,
            phase_seconds: &totals,
            error: &run.failure,
        };
        to_json(&out) + "\n"
    } else {
        summary(constraints.name(), tau, &s0, &run.reports)
    };
    outcome(text, run.failure)
}

/// The text summary (as `decflow conformal` without --json).
fn summary(constraints: &str, tau: f64, s0: &Value, reports: &[Value]) -> String {
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let last = &reports[reports.len() - 1];
    let mut out = format!(
        "conformal flow ({constraints}), τ = {}: {} steps, W {} → {} (4π = {}), QC mean {}, max {}\n",
        number(tau),
        reports.len() - 1,
        to_precision(f(&s0["willmore"]), 6),
        to_precision(f(&last["willmore"]), 6),
        to_precision(4.0 * std::f64::consts::PI, 6),
        to_precision(f(&last["qc_mean"]), 4),
        to_precision(f(&last["qc_max"]), 4)
    );
    let halved = reports.iter().filter(|r| r["halvings"].as_f64().is_some_and(|h| h > 0.0)).count();
    if halved > 0 {
        out += &format!(
            "adaptive: {halved} steps were refused and retried with τ halved; the run went on at τ = {}\n",
            number(f(&last["step_used"]))
        );
    }
    out
}
