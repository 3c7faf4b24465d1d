//! The stepping loop shared by `mcf` and `conformal` (the JS CLI's `cli/commands/surface-run.mjs`):
//! plain or adaptive steps of the kernels' `SurfaceStepper` (a refused step retried halved, the run
//! going on at the step that worked, [`decflow_kernels::adaptive`]), each report with its phases
//! and the wall time of its step in seconds, as the wasm facade's `SurfaceFlow` adds them.

use decflow_kernels::adaptive::{adaptive_step, MAX_HALVINGS};
use decflow_kernels::core::SurfaceStepper;
use decflow_kernels::phases::PhaseTimes;
use serde_json::Value;
use std::time::Instant;

/// The reports (the first one the caller's, for the input) and, when a step was refused, why.
pub struct Run {
    pub reports: Vec<Value>,
    pub failure: Option<String>,
}

/// One step of `dt` with its phases timed (`phases`, seconds) and `seconds`, the step's wall time.
fn timed_step(flow: &mut dyn SurfaceStepper, dt: f64, adaptive: bool) -> Result<Value, String> {
    let t0 = Instant::now();
    let mut times = PhaseTimes::new(0.0);
    let mut mark = |phase: &'static str| times.mark(phase, t0.elapsed().as_secs_f64());
    let result = if adaptive {
        adaptive_step(flow, dt, MAX_HALVINGS, &mut mark).map(|r| serde_json::to_value(r).expect("reports serialise"))
    } else {
        flow.step_marked(dt, &mut mark)
    };
    let mut report = result.map_err(|e| e.message)?;
    if let Value::Object(m) = &mut report {
        m.insert("phases".into(), times.into_json());
        m.insert("seconds".into(), Value::from(t0.elapsed().as_secs_f64()));
    }
    Ok(report)
}

/// `steps` steps of `step` (adaptive: each at the last step that worked) after `first`.
pub fn run_steps(flow: &mut dyn SurfaceStepper, first: Value, step: f64, steps: u64, adaptive: bool) -> Run {
    let mut reports = vec![first];
    let mut dt = step;
    for i in 1..=steps {
        match timed_step(flow, dt, adaptive) {
            Ok(r) => {
                if adaptive {
                    dt = r["step_used"].as_f64().unwrap_or(dt);
                }
                reports.push(r);
            }
            Err(message) => {
                let failure = format!("stopped at step {i} of {steps} ({} steps succeeded): {message}", i - 1);
                return Run { reports, failure: Some(failure) };
            }
        }
    }
    Run { reports, failure: None }
}

/// The command's output: `text` when every step ran, else the failure with `text` kept as the
/// partial output (printed before the error, as the JS CLI does).
pub fn outcome(text: String, failure: Option<String>) -> Result<String, crate::io::CliError> {
    match failure {
        None => Ok(text),
        Some(f) => Err(crate::io::CliError { partial: text, ..crate::io::CliError::new(f) }),
    }
}

/// A positive finite number from the option's text (`Number(text)` in the JS CLI), or `None`.
pub fn positive(raw: Option<&str>) -> Option<f64> {
    raw.and_then(|s| s.trim().parse::<f64>().ok()).filter(|v| *v > 0.0 && v.is_finite())
}

/// `--steps` (default 1): a positive integer, or the JS CLI's usage error.
pub fn step_count(raw: Option<&str>) -> Result<u64, crate::io::CliError> {
    let n = raw.map_or(Some(1.0), |s| s.trim().parse::<f64>().ok());
    match n {
        Some(n) if n >= 1.0 && n.fract() == 0.0 && n.is_finite() => Ok(n as u64),
        _ => Err(crate::io::CliError::usage("--steps must be a positive integer")),
    }
}
