//! The benchmark cases, by subject.

pub mod conformal;
pub mod curves;
pub mod dec;
pub mod dec_lab;
pub mod mcf;
pub mod native_big;

/// The step of a case that goes back to its input every `every` steps (so the timed work stays
/// representative): counts the steps, resets first when due, keeps the last successful report.
pub(crate) struct Cycle<R> {
    taken: usize,
    every: usize,
    pub(crate) last: Option<R>,
}

impl<R> Cycle<R> {
    pub(crate) fn new(every: usize) -> Self {
        Cycle { taken: 0, every, last: None }
    }

    /// One step of `flow` (`step` returns the report and the checksum); NaN if it failed.
    pub(crate) fn run<F, E>(
        &mut self,
        flow: &mut F,
        reset: impl FnOnce(&mut F),
        step: impl FnOnce(&mut F) -> Result<(R, f64), E>,
    ) -> f64 {
        if self.taken > 0 && self.taken % self.every == 0 {
            reset(flow);
        }
        self.taken += 1;
        match step(flow) {
            Ok((r, checksum)) => {
                self.last = Some(r);
                checksum
            }
            Err(_) => {
                self.last = None;
                f64::NAN
            }
        }
    }
}
