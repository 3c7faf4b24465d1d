//! `curve input.json --flow F --step T --steps N [--every K] [--json]`: one curve flow on a closed
//! polygon (the kernels' `CurveStepper`, as `decflow curve`): energy, length, closure error,
//! turning number and edge-length change.

use crate::choice::{pick, Names};
use crate::io::{read_input, CliError};
use crate::js::{number, to_exponential, to_json, to_precision};
use decflow_kernels::core::{Coded, NamedChoice};
use decflow_kernels::curves::{CurveFlowKind, CurveOptions, Polygon, StepReport};

/// Runs a curve flow on the closed polygon in input.json ({"points": [[x, y], ...]}). JSON: flow,
/// step, points (final), steps (reports: step, energy, length, closure_error, turning_number, …).
#[derive(clap::Args)]
pub struct Args {
    /// the input JSON file
    input: Vec<String>,
    /// the curve flow
    #[arg(long, value_parser = Names::<CurveFlowKind>::new())]
    flow: Option<String>,
    /// the time step τ of the equation, > 0
    #[arg(long, allow_hyphen_values = true)]
    step: Option<String>,
    /// number of steps (0 or more)
    #[arg(long, allow_hyphen_values = true)]
    steps: Option<String>,
    /// report every K steps (default 1); step 0 and the last step are always reported
    #[arg(long, allow_hyphen_values = true)]
    every: Option<String>,
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

/// A numeric option as the JS CLI checks it: `min` inclusive, or exclusive when `above`.
pub fn number_flag(
    name: &str,
    raw: Option<&str>,
    integer: bool,
    min: f64,
    above: bool,
    fallback: Option<f64>,
) -> Result<f64, CliError> {
    let Some(raw) = raw else {
        return fallback.ok_or_else(|| CliError::new(format!("--{name} is required (see decflow curve --help)")));
    };
    let v = raw.trim().parse::<f64>().unwrap_or(f64::NAN);
    let ok = !raw.trim().is_empty()
        && v.is_finite()
        && (!integer || v.fract() == 0.0)
        && if above { v > min } else { v >= min };
    if !ok {
        let kind = if integer { "an integer" } else { "a number" };
        return Err(CliError::new(format!(
            "--{name} must be {kind} {} {}, not '{raw}'",
            if above { ">" } else { ">=" },
            number(min)
        )));
    }
    Ok(v)
}

/// The points of `{"points": [[x, y], ...]}`; errors name the file and the index.
fn read_points(file: &str) -> Result<Vec<[f64; 2]>, CliError> {
    let bytes = read_input(file).map_err(|_| CliError::new(format!("cannot read {file}: no such file")))?;
    let data: serde_json::Value =
        serde_json::from_slice(&bytes).map_err(|e| CliError::new(format!("{file} is not valid JSON: {e}")))?;
    let Some(pts) = data.get("points").and_then(|p| p.as_array()) else {
        return Err(CliError::new(format!("{file}: expected an object {{\"points\": [[x, y], ...]}}")));
    };
    pts.iter()
        .enumerate()
        .map(|(i, p)| match p.as_array().map(|a| a.iter().map(|v| v.as_f64()).collect::<Vec<_>>()) {
            Some(v) if v.len() == 2 && v.iter().all(Option::is_some) => Ok([v[0].unwrap(), v[1].unwrap()]),
            _ => Err(CliError::new(format!("{file}: points[{i}] is not a pair of finite numbers [x, y]"))),
        })
        .collect()
}

/// `decflow curve`'s number format: exponential for large and small values.
fn g(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e4 || v.abs() < 1e-3 {
        to_exponential(v, 3)
    } else {
        to_precision(v, 6)
    }
}

pub fn run(a: Args) -> Result<String, CliError> {
    if a.input.len() != 1 {
        return Err(CliError::new(format!(
            "expected one input file, got {} (see decflow curve --help)",
            a.input.len()
        )));
    }
    let file = &a.input[0];
    if a.flow.is_none() {
        let names: Vec<&str> = CurveFlowKind::all().iter().map(|c| c.name()).collect();
        return Err(CliError::new(format!("--flow is required ({})", names.join(", "))));
    }
    let flow: CurveFlowKind = pick("flow", a.flow.as_deref())?;
    let tau = number_flag("step", a.step.as_deref(), false, 0.0, true, None)?;
    let steps = number_flag("steps", a.steps.as_deref(), true, 0.0, false, None)? as u64;
    let every = number_flag("every", a.every.as_deref(), true, 1.0, false, Some(1.0))? as u64;
    let points = read_points(file)?;
    let poly = Polygon::new(points)
        .map_err(|e| CliError::new(format!("{file}: not a usable closed curve: {}", e.kernel_error().message)))?;
    let mut f = CurveOptions { flow, ..Default::default() }.stepper(&poly);
    let mut reports: Vec<StepReport> = vec![f.report()];
    for i in 1..=steps {
        let r = f.step(tau).map_err(|e| {
            CliError::new(format!(
                "the {} flow stopped at step {i} of {steps} ({} steps succeeded): {}",
                flow.name(),
                i - 1,
                e.kernel_error().message
            ))
        })?;
        if i % every == 0 || i == steps {
            reports.push(r);
        }
    }
    let points = f.points();
    if a.json {
        #[derive(serde::Serialize)]
        struct Out<'a> {
            flow: &'static str,
            step: f64,
            points: &'a [[f64; 2]],
            steps: &'a [StepReport],
        }
        return Ok(to_json(&Out { flow: flow.name(), step: tau, points, steps: &reports }) + "\n");
    }
    let (r0, r1) = (&reports[0], &reports[reports.len() - 1]);
    Ok([
        format!("{} flow, τ = {}, {steps} steps on {} points", flow.name(), number(tau), points.len()),
        format!("  energy          {} → {}", g(r0.energy), g(r1.energy)),
        format!("  length          {} → {}", g(r0.total_length), g(r1.total_length)),
        format!("  closure error   {}", g(r1.closure_error)),
        format!("  turning number  {} → {}", r0.turning_number, r1.turning_number),
        format!("  max edge-length change {}", g(r1.max_rel_length_change)),
        String::new(),
    ]
    .join("\n"))
}
