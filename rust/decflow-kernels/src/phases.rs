//! Phase times of a step: the marks a stepper sends after each of its phases
//! (`SurfaceStepper::step_marked`) turned into seconds per phase. A phase that comes more than once
//! — in each try of an adaptive step ([`crate::adaptive`]) — gets the sum of its times, so the
//! phases of a step add up to its wall time. The caller owns the clock: the kernels read none
//! (wasm32 has none; the wasm facade passes `performance.now()`, the native CLI `Instant`).

use serde_json::{Map, Value};

/// Seconds per phase since a start time (module docs).
#[derive(Clone, Debug, Default)]
pub struct PhaseTimes {
    last: f64,
    phases: Map<String, Value>,
}

impl PhaseTimes {
    /// No phase yet; `now` is the start, in seconds of the caller's clock.
    pub fn new(now: f64) -> Self {
        PhaseTimes { last: now, phases: Map::new() }
    }

    /// Phase `phase` ended at `now` (seconds): the time since the previous mark (or the start) is
    /// added to it.
    pub fn mark(&mut self, phase: &str, now: f64) {
        let sum = self.phases.get(phase).and_then(Value::as_f64).unwrap_or(0.0) + (now - self.last);
        self.phases.insert(phase.to_string(), Value::from(sum));
        self.last = now;
    }

    /// The seconds per phase, as the `phases` object of a step report.
    pub fn into_json(self) -> Value {
        Value::Object(self.phases)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_repeated_phase_sums_its_times_and_all_add_up_to_the_span() {
        let mut t = PhaseTimes::new(10.0);
        for (phase, now) in [("curvature", 10.5), ("eigen", 12.0), ("refused", 12.25), ("curvature", 12.5), ("eigen", 13.0)] {
            t.mark(phase, now);
        }
        let j = t.into_json();
        assert_eq!(j["curvature"], 0.75);
        assert_eq!(j["eigen"], 2.0);
        assert_eq!(j["refused"], 0.25);
        let total: f64 = j.as_object().unwrap().values().filter_map(Value::as_f64).sum();
        assert_eq!(total, 3.0);
    }
}
