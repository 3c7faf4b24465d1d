//! Named benchmark cases, shared by the native runner (`decflow-bench`) and the WASM facade so both
//! time exactly the same code. Set-up is untimed; `run` is one timed iteration.

use crate::curves::{presets, IsometricFlow, IsometricMode, Polygon, PositionFlow};
use nalgebra::DVector;
use nalgebra_sparse::{CooMatrix, CscMatrix};

/// One prepared benchmark.
pub trait Bench {
    /// One timed iteration. Returns a checksum so the optimiser cannot drop the work.
    fn run(&mut self) -> f64;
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
    Case { name: "curve positions step 1k", setup: || Box::new(CurveStep::positions(1_000)) },
    Case { name: "curve positions step 10k", setup: || Box::new(CurveStep::positions(10_000)) },
    Case { name: "curve positions step 100k", setup: || Box::new(CurveStep::positions(100_000)) },
    Case { name: "curve isometric step 1k", setup: || Box::new(CurveStep::isometric(1_000, IsometricMode::Unconstrained)) },
    Case { name: "curve isometric step 10k", setup: || Box::new(CurveStep::isometric(10_000, IsometricMode::Unconstrained)) },
    Case { name: "curve isometric step 100k", setup: || Box::new(CurveStep::isometric(100_000, IsometricMode::Unconstrained)) },
    Case { name: "curve isometric-closed step 1k", setup: || Box::new(CurveStep::isometric(1_000, IsometricMode::ConstrainedClosed)) },
    Case { name: "curve isometric-closed step 10k", setup: || Box::new(CurveStep::isometric(10_000, IsometricMode::ConstrainedClosed)) },
    Case { name: "curve isometric-closed step 100k", setup: || Box::new(CurveStep::isometric(100_000, IsometricMode::ConstrainedClosed)) },
];

/// One step of a curve flow on a noisy circle of n points. The flow is rebuilt from the initial
/// curve every 50 steps so that the timed work stays representative (no convergence to a circle).
struct CurveStep {
    initial: Polygon,
    flow: CurveFlowKind,
    taken: usize,
}

enum CurveFlowKind {
    Positions(PositionFlow, f64),
    Isometric(IsometricFlow, IsometricMode),
}

impl CurveStep {
    fn noisy(n: usize) -> Polygon {
        presets::noisy_circle(n, 0.2 / n as f64 * 64.0, 11).expect("noisy circle preset")
    }
    fn positions(n: usize) -> Self {
        let initial = Self::noisy(n);
        let flow = PositionFlow::new(&initial);
        let tau = 0.25 * flow.tau_max().tau_max;
        CurveStep { flow: CurveFlowKind::Positions(flow, tau), initial, taken: 0 }
    }
    fn isometric(n: usize, mode: IsometricMode) -> Self {
        let initial = Self::noisy(n);
        CurveStep { flow: CurveFlowKind::Isometric(IsometricFlow::new(&initial, mode), mode), initial, taken: 0 }
    }
}

impl Bench for CurveStep {
    fn run(&mut self) -> f64 {
        self.taken += 1;
        if self.taken % 50 == 0 {
            match &mut self.flow {
                CurveFlowKind::Positions(f, _) => *f = PositionFlow::new(&self.initial),
                CurveFlowKind::Isometric(f, m) => *f = IsometricFlow::new(&self.initial, *m),
            }
        }
        let r = match &mut self.flow {
            CurveFlowKind::Positions(f, tau) => f.step(*tau),
            CurveFlowKind::Isometric(f, _) => f.step(0.1),
        };
        r.map(|r| r.energy).unwrap_or(f64::NAN)
    }
}

/// y = L x with the graph Laplacian of an icosphere (a sparse matrix with ~7 nonzeros a row).
struct Spmv {
    l: CscMatrix<f64>,
    x: DVector<f64>,
}

impl Spmv {
    fn new(level: u32) -> Self {
        let (p, f) = crate::shapes::icosphere(level);
        let n = p.len();
        let mut coo = CooMatrix::new(n, n);
        for &[a, b, c] in &f {
            for (i, j) in [(a, b), (b, c), (c, a)] {
                let (i, j) = (i as usize, j as usize);
                // each undirected edge appears in two faces: weight 1/2 per appearance
                coo.push(i, j, -0.5);
                coo.push(j, i, -0.5);
                coo.push(i, i, 0.5);
                coo.push(j, j, 0.5);
            }
        }
        let x = DVector::from_iterator(n, p.iter().map(|v| v[0] + 2.0 * v[1] - v[2]));
        Spmv { l: CscMatrix::from(&coo), x }
    }
}

impl Bench for Spmv {
    fn run(&mut self) -> f64 {
        let y = &self.l * &self.x;
        y[0] + y[y.len() - 1]
    }
}
