//! Benchmark cases for the shared benchmark table (issue 5: one MCF step on ~10k, ~40k,
//! ~160k vertices at t = h² and t = 100h², native and WASM).
//!
//! [`McfStepBench::new`] is the untimed set-up; [`McfStepBench::run`] is one timed step
//! (assembly + solve + normalisation) returning a checksum, so wrapping it in the lead's
//! [`Bench`] trait is one line:
//! `impl Bench for W { fn run(&mut self) -> f64 { self.0.run() } }`.
//!
//! The mesh is [`examples::benchmark_sphere`] (radial noise ± 0.3h), the flow is cotan
//! MCF with volume normalisation (so the size stays put), t = `t_over_h2`·h² of the input.
//! Every [`RESET_EVERY`] steps the flow goes back to the noisy input so the work stays
//! representative; a reset keeps the symbolic analysis. The first direct run includes the
//! analysis; [`McfStepBench::last_report`] says whether the symbolic analysis was reused
//! (for the "symbolic reused" column), and [`McfStepBench::run_with_marks`] passes the
//! phase marks through for an assembly / analyse / factor / solve split.

use crate::Bench;
use decflow_kernels::dec;
use decflow_kernels::dec::generate::examples;
use decflow_kernels::mcf::{ImplicitMcf, LaplacianKind as Laplacian, McfOptions, McfStepReport, Normalization, Phase};
use decflow_kernels::solve::SolverChoice;

/// Steps between resets to the noisy input.
pub const RESET_EVERY: usize = 20;

/// The cases of the table: (icosphere level, t/h², solver).
pub const MCF_CASES: [(u32, f64, SolverChoice); 6] = [
    (5, 1.0, SolverChoice::Auto),
    (6, 1.0, SolverChoice::Auto),
    (7, 1.0, SolverChoice::Auto),
    (5, 100.0, SolverChoice::Auto),
    (6, 100.0, SolverChoice::Auto),
    (7, 100.0, SolverChoice::Auto),
];

/// A table name such as `"mcf cotan step icosphere-7 (164k V) t=1h² auto"`.
pub fn case_name(level: u32, t_over_h2: f64, solver: SolverChoice) -> String {
    let v = 10 * 4usize.pow(level) + 2;
    let size = if v >= 1000 { format!("{}k", (v + 500) / 1000) } else { v.to_string() };
    let s = match solver {
        SolverChoice::Auto => "auto",
        SolverChoice::Direct => "direct",
        SolverChoice::Cg => "cg",
    };
    format!("mcf cotan step icosphere-{level} ({size} V) t={t_over_h2}h² {s}")
}

/// One prepared MCF step benchmark (module docs).
pub struct McfStepBench {
    flow: ImplicitMcf,
    t: f64,
    cycle: super::Cycle<McfStepReport>,
}

impl McfStepBench {
    /// Untimed set-up: benchmark sphere of `level`, cotan MCF, volume normalisation,
    /// t = `t_over_h2`·h², the given solver choice.
    pub fn new(level: u32, t_over_h2: f64, solver: SolverChoice) -> Self {
        let options = McfOptions {
            laplacian: Laplacian::Cotan,
            normalization: Normalization::Volume,
            solver,
            ..Default::default()
        };
        Self::with_options(level, t_over_h2, options)
    }

    /// Untimed set-up with any options (t = `t_over_h2` · time unit of the operator).
    pub fn with_options(level: u32, t_over_h2: f64, options: McfOptions) -> Self {
        let (mesh, p) = examples::benchmark_sphere(level);
        let flow = ImplicitMcf::new(mesh, p, options).expect("benchmark mesh is valid");
        let t = t_over_h2 * flow.time_unit();
        McfStepBench { flow, t, cycle: super::Cycle::new(RESET_EVERY) }
    }

    /// One timed step; returns a checksum (volume + Σ x of the first vertices), NaN if the
    /// step failed.
    pub fn run(&mut self) -> f64 {
        self.run_with_marks(&mut |_| {})
    }

    /// [`Self::run`] with the phase marks of [`ImplicitMcf::step_with_marks`].
    pub fn run_with_marks(&mut self, mark: &mut dyn FnMut(Phase)) -> f64 {
        let t = self.t;
        self.cycle.run(
            &mut self.flow,
            |f| f.reset(),
            |f| {
                let r = f.step_with_marks(t, mark)?;
                let s = r.volume + f.positions().iter().take(16).map(|q| q[0]).sum::<f64>();
                Ok::<_, decflow_kernels::mcf::McfError>((r, s))
            },
        )
    }

    /// Report of the last successful run.
    pub fn last_report(&self) -> Option<&McfStepReport> {
        self.cycle.last.as_ref()
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.flow.mesh().n_vertices()
    }

    /// The time step in world units.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// The flow (e.g. for [`ImplicitMcf::solver_stats`]).
    pub fn flow(&self) -> &ImplicitMcf {
        &self.flow
    }
}

impl Bench for McfStepBench {
    fn run(&mut self) -> f64 {
        McfStepBench::run(self)
    }
}

/// The first step of a new flow: operator set-up, symbolic analysis, numeric factorisation, solve.
pub struct McfFirst {
    mesh: dec::TriangleMesh,
    p: Vec<[f64; 3]>,
    t: f64,
}

impl McfFirst {
    pub fn new(level: u32) -> Self {
        let (mesh, p) = examples::benchmark_sphere(level);
        let h2 = dec::geometry::edge_lengths(&mesh, &p)
            .map(|l| l.iter().map(|x| x * x).sum::<f64>() / l.len() as f64)
            .expect("h2");
        McfFirst { mesh, p, t: 100.0 * h2 }
    }
}

impl Bench for McfFirst {
    fn run(&mut self) -> f64 {
        let mut o = McfOptions::with_laplacian(Laplacian::Cotan);
        o.normalization = Normalization::Volume;
        let mut flow = ImplicitMcf::new(self.mesh.clone(), self.p.clone(), o).expect("flow");
        let r = flow.step(self.t).expect("step");
        assert!(r.analysed, "the first step must analyse");
        r.volume
    }
}
