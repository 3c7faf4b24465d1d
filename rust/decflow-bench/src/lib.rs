//! # decflow-bench — the named benchmark cases
//!
//! Shared by the native runner (`src/main.rs`, `cargo run --release -p decflow-bench`) and the wasm
//! facade's `BenchCase` export, so both time exactly the same code; `npm run bench` tabulates them.
//! Set-up is untimed; `run` is one timed iteration. The case names are the rows of the bench table
//! and do not change.

#![allow(clippy::manual_is_multiple_of)] // is_multiple_of needs Rust 1.87, the workspace allows 1.85

pub mod cases;

use cases::conformal::ConformalStepBench;
use cases::curves::CurveStep;
use cases::dec::{DecCase, DecOp, Spmv};
use cases::dec_lab as lab;
use cases::mcf::{McfFirst, McfStepBench};
use decflow_kernels::conformal::EigenMethod;
use decflow_kernels::curves::IsometricMode;
use decflow_kernels::solve::SolverChoice;

/// One prepared benchmark.
pub trait Bench {
    /// One timed iteration. Returns a checksum so the optimiser cannot drop the work.
    fn run(&mut self) -> f64;
    /// The same iteration, calling `mark(phase)` at the end of each phase so the harness can time
    /// the phases with its own clock (the kernels read none). Cases without phases just run.
    fn run_marked(&mut self, _mark: &mut dyn FnMut(&'static str)) -> f64 {
        self.run()
    }
}

/// A named case and its (untimed) set-up.
pub struct Case {
    pub name: &'static str,
    pub setup: fn() -> Box<dyn Bench>,
}

/// All cases, in table order.
pub static CASES: &[Case] = &[
    Case { name: "spmv graph-laplacian icosphere-5 (10k V)", setup: || Box::new(Spmv::new(5)) },
    Case { name: "spmv graph-laplacian icosphere-7 (164k V)", setup: || Box::new(Spmv::new(7)) },
    Case { name: "dec d0+d1 torus 100k F", setup: || Box::new(DecCase::new(DecOp::Exterior)) },
    Case { name: "dec hodge stars torus 100k F", setup: || Box::new(DecCase::new(DecOp::Hodge)) },
    Case { name: "dec cotan laplacian torus 100k F", setup: || Box::new(DecCase::new(DecOp::Cotan)) },
    Case { name: "dec betti numbers (from faces) torus 100k F", setup: || Box::new(DecCase::new(DecOp::Betti)) },
    Case {
        name: "dec intrinsic delaunay flips ellipsoid 1:1:0.1 icosphere-6 (41k V)",
        setup: || Box::new(DecCase::new(DecOp::IntrinsicFlips)),
    },
    Case { name: "dec diagnostics torus 100k F", setup: || Box::new(DecCase::new(DecOp::Diagnose)) },
    Case { name: "dec obj parse torus 100k F", setup: || Box::new(DecCase::new(DecOp::ObjParse)) },
    Case {
        name: "dec hodge decomposition acute torus 100k F (diagonal ⋆1, set-up + solve)",
        setup: lab::hodge_diagonal,
    },
    Case { name: "dec hodge decomposition torus 100k F (whitney, set-up + solve)", setup: lab::hodge_whitney },
    Case { name: "dec hodge decomposition torus 100k F (whitney, factorisations reused)", setup: lab::hodge_reused },
    Case { name: "dec H1 generators (tree-cotree) torus 100k F", setup: lab::h1_generators },
    Case { name: "dec betti numbers tet ball 105k T", setup: lab::betti_tets },
    Case { name: "mcf cotan step 10k V t=h² (auto: pcg)", setup: || mcf(5, 1.0) },
    Case { name: "mcf cotan step 41k V t=h² (auto: pcg)", setup: || mcf(6, 1.0) },
    Case { name: "mcf cotan step 164k V t=h² (auto: pcg)", setup: || mcf(7, 1.0) },
    Case { name: "mcf cotan step 10k V t=100h² (direct, symbolic reused)", setup: || mcf(5, 100.0) },
    Case { name: "mcf cotan step 41k V t=100h² (direct, symbolic reused)", setup: || mcf(6, 100.0) },
    Case { name: "mcf cotan step 164k V t=100h² (direct, symbolic reused)", setup: || mcf(7, 100.0) },
    Case {
        name: "mcf cotan first step 10k V t=100h² (set-up + analyse + factor)",
        setup: || Box::new(McfFirst::new(5)),
    },
    Case {
        name: "mcf cotan first step 41k V t=100h² (set-up + analyse + factor)",
        setup: || Box::new(McfFirst::new(6)),
    },
    Case {
        name: "mcf cotan first step 164k V t=100h² (set-up + analyse + factor)",
        setup: || Box::new(McfFirst::new(7)),
    },
    Case { name: "conformal step bumpy blob 2.6k V tau=0.5", setup: || Box::new(ConformalStepBench::new(4)) },
    Case { name: "conformal step bumpy blob 41k V tau=0.5", setup: || Box::new(ConformalStepBench::new(6)) },
    Case {
        name: "conformal step (direct eigensolver) bumpy blob 2.6k V tau=0.5",
        setup: || Box::new(ConformalStepBench::with_eigen_method(4, EigenMethod::Krylov)),
    },
    Case {
        name: "conformal step (direct eigensolver) bumpy blob 41k V tau=0.5",
        setup: || Box::new(ConformalStepBench::with_eigen_method(6, EigenMethod::Krylov)),
    },
    Case {
        name: "conformal step bumpy torus 33k V tau=0.5 (genus 1)",
        setup: || Box::new(ConformalStepBench::bumpy_torus(6)),
    },
    Case { name: "curve positions step 1k", setup: || Box::new(CurveStep::positions(1_000)) },
    Case { name: "curve positions step 10k", setup: || Box::new(CurveStep::positions(10_000)) },
    Case { name: "curve positions step 100k", setup: || Box::new(CurveStep::positions(100_000)) },
    Case {
        name: "curve isometric step 1k",
        setup: || Box::new(CurveStep::isometric(1_000, IsometricMode::Unconstrained)),
    },
    Case {
        name: "curve isometric step 10k",
        setup: || Box::new(CurveStep::isometric(10_000, IsometricMode::Unconstrained)),
    },
    Case {
        name: "curve isometric step 100k",
        setup: || Box::new(CurveStep::isometric(100_000, IsometricMode::Unconstrained)),
    },
    Case {
        name: "curve isometric-closed step 1k",
        setup: || Box::new(CurveStep::isometric(1_000, IsometricMode::ConstrainedClosed)),
    },
    Case {
        name: "curve isometric-closed step 10k",
        setup: || Box::new(CurveStep::isometric(10_000, IsometricMode::ConstrainedClosed)),
    },
    Case {
        name: "curve isometric-closed step 100k",
        setup: || Box::new(CurveStep::isometric(100_000, IsometricMode::ConstrainedClosed)),
    },
];

/// The opt-in native-only cases ([`cases::native_big`]): run when `--filter` names them
/// (`native-big`), never by default and never in WASM. Each reports its peak resident memory.
pub static NATIVE_ONLY: &[Case] = &[
    Case {
        name: "native-big mcf cotan step torus 4480×2240 (10.0M V) t=h² (auto: pcg)",
        setup: || Box::new(cases::native_big::TorusStep::new(4480, 2240)),
    },
    Case {
        name: "native-big mcf cotan step torus 2300×1150 (2.6M V) t=100h² (direct)",
        setup: || Box::new(cases::native_big::TorusStep::direct(2300, 1150)),
    },
    Case {
        name: "native-big mcf cotan step torus 3226×1613 (5.2M V) t=100h² (direct)",
        setup: || Box::new(cases::native_big::TorusStep::direct(3226, 1613)),
    },
    Case {
        name: "native-big mcf cotan step torus 4096×2048 (8.4M V) t=100h² (direct)",
        setup: || Box::new(cases::native_big::TorusStep::direct(4096, 2048)),
    },
    Case {
        name: "native-big mcf cotan step torus 5120×2560 (13.1M V) t=100h² (direct)",
        setup: || Box::new(cases::native_big::TorusStep::direct(5120, 2560)),
    },
];

/// One implicit MCF step (cotan, volume normalisation) on the noisy benchmark sphere of `level`,
/// after an untimed first step, so later steps reuse the symbolic factorisation.
fn mcf(level: u32, t_over_h2: f64) -> Box<dyn Bench> {
    Box::new(McfStepBench::new(level, t_over_h2, SolverChoice::Auto))
}
