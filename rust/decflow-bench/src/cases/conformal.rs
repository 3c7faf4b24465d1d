//! Benchmark cases (issue 6: one conformal step on a spot-sized ~3k-V mesh and a ~35k-V
//! generated mesh, phases broken down, native and WASM).
//!
//! [`ConformalStepBench::new`] is the untimed set-up (mesh generation, patterns, state);
//! [`ConformalStepBench::run`] is one timed step at τ = 0.5 returning a checksum (NaN if the
//! step failed); [`ConformalStepBench::run_with_marks`] passes the [`Phase`] marks through.
//! The first run includes the two symbolic analyses (Dirac and Poisson); later runs reuse
//! them. Every [`RESET_EVERY`] steps the flow goes back to the input so the work stays
//! representative (a blob becomes a sphere in ~3 steps).
//!
//! Meshes: [`examples::bumpy_blob`] at icosphere level 4 (2562 V, spot has
//! 2930) and level 6 (40 962 V, the generated size closest to 35k).

use crate::Bench;
use decflow_kernels::conformal::{
    ConformalFlow, ConformalOptions, ConformalStepReport, EigenMethod, EigenOptions, Phase,
};
use decflow_kernels::dec::generate::examples;

/// Steps between resets to the input.
pub const RESET_EVERY: usize = 3;
/// The time step of the benchmark.
pub const BENCH_TAU: f64 = 0.5;
/// (name, icosphere level of the bumpy blob).
pub const CONFORMAL_CASES: [(&str, u32); 2] = [
    ("conformal step bumpy-blob icosphere-4 (2.6k V) tau=0.5", 4),
    ("conformal step bumpy-blob icosphere-6 (41k V) tau=0.5", 6),
];

/// One prepared conformal step benchmark (module docs).
pub struct ConformalStepBench {
    flow: ConformalFlow,
    cycle: super::Cycle<ConformalStepReport>,
}

impl ConformalStepBench {
    /// Untimed set-up: bumpy blob at icosphere `level`, default options.
    pub fn new(level: u32) -> Self {
        Self::with_eigen_method(level, EigenOptions::default().method)
    }

    /// [`Self::new`] with the eigensolver `method` (the direct one for comparison).
    pub fn with_eigen_method(level: u32, method: EigenMethod) -> Self {
        let (mesh, p) = examples::bumpy_blob(level);
        let mut options = ConformalOptions::default();
        options.eigen.method = method;
        let flow = ConformalFlow::new(mesh, p, options).expect("benchmark mesh is genus 0");
        ConformalStepBench { flow, cycle: super::Cycle::new(RESET_EVERY) }
    }

    /// Untimed set-up on the genus-1 bumpy torus example at `resolution` (6: 256 × 128 = 32 768 V),
    /// default options (the period conditions by PCG, docs/conformal.md#conformal-periods).
    pub fn bumpy_torus(resolution: u32) -> Self {
        let (mesh, p) = examples::SurfaceExample::BumpyTorus.generate(Some(resolution));
        let flow = ConformalFlow::new(mesh, p, ConformalOptions::default()).expect("the bumpy torus is supported");
        ConformalStepBench { flow, cycle: super::Cycle::new(RESET_EVERY) }
    }

    /// One timed step; checksum = W + Σ x of the first 16 vertices (NaN on failure).
    pub fn run(&mut self) -> f64 {
        self.run_with_marks(&mut |_| {})
    }

    /// [`Self::run`] with the phase marks of [`ConformalFlow::step_with_marks`].
    pub fn run_with_marks(&mut self, mark: &mut dyn FnMut(Phase)) -> f64 {
        self.cycle.run(
            &mut self.flow,
            |f| f.reset(),
            |f| {
                let r = f.step_with_marks(BENCH_TAU, mark)?;
                let s = r.willmore + f.positions().iter().take(16).map(|q| q[0]).sum::<f64>();
                Ok::<_, decflow_kernels::conformal::ConformalError>((r, s))
            },
        )
    }

    /// Report of the last successful run.
    pub fn last_report(&self) -> Option<&ConformalStepReport> {
        self.cycle.last.as_ref()
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.flow.mesh().n_vertices()
    }

    /// The flow.
    pub fn flow(&self) -> &ConformalFlow {
        &self.flow
    }
}

impl Bench for ConformalStepBench {
    fn run(&mut self) -> f64 {
        ConformalStepBench::run(self)
    }
    fn run_marked(&mut self, mark: &mut dyn FnMut(&'static str)) -> f64 {
        self.run_with_marks(&mut |p| mark(p.name()))
    }
}
