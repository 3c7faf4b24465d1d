//! The adaptive step: a step refused with a code whose fix is a smaller step
//! ([`decflow_core::ErrorCode::retry_smaller_step`]: flipped triangles, crumpling, an energy
//! increase, …) is retried with the step halved, up to [`MAX_HALVINGS`] times, the state kept
//! between tries (every flow leaves it unchanged on a refusal). The report says the step used and
//! the number of halvings, so the caller can go on with the smaller step. Refusals that a smaller
//! step cannot fix (boundary, genus, topology, slivers, …) are returned at once.

use decflow_core::{KernelError, SurfaceStepper};
use serde::Serialize;
use serde_json::{Map, Value};

/// Halvings tried before a refusal is final.
pub const MAX_HALVINGS: u32 = 4;

/// The phase mark sent after a refused try, before the retry: the refused try's time after its
/// last phase (the check that refused it) goes to this phase, not to the retry's first phase
/// ([`crate::phases`]).
pub const REFUSED_PHASE: &str = "refused";

/// A successful adaptive step: the flow's report plus the step that worked.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AdaptiveReport {
    /// The flow's own step report.
    #[serde(flatten)]
    pub report: Map<String, Value>,
    /// The step size that succeeded (dt / 2^halvings).
    pub step_used: f64,
    /// How many times the step was halved.
    pub halvings: u32,
}

/// One step of `dt` on `flow`, halving it (at most `max_halvings` times) while the refusal says a
/// smaller step is the fix. `mark` receives the phase marks of every try, and [`REFUSED_PHASE`]
/// after each refused one that is retried.
///
/// Errors: the first refusal a smaller step does not fix, or the last one after `max_halvings`
/// halvings (its message then says which step sizes were tried).
pub fn adaptive_step<S: SurfaceStepper + ?Sized>(
    flow: &mut S,
    dt: f64,
    max_halvings: u32,
    mark: &mut dyn FnMut(&'static str),
) -> Result<AdaptiveReport, KernelError> {
    let mut step = dt;
    let mut halvings = 0;
    loop {
        match flow.step_marked(step, mark) {
            Ok(Value::Object(report)) => return Ok(AdaptiveReport { report, step_used: step, halvings }),
            Ok(other) => {
                let mut report = Map::new();
                report.insert("report".into(), other);
                return Ok(AdaptiveReport { report, step_used: step, halvings });
            }
            Err(e) if e.retry_smaller_step && halvings < max_halvings => {
                mark(REFUSED_PHASE);
                halvings += 1;
                step /= 2.0;
            }
            Err(mut e) => {
                if halvings > 0 {
                    e.message = format!("{} (refused at {} step sizes, from {dt} down to {step})", e.message, halvings + 1);
                }
                return Err(e);
            }
        }
    }
}
