//! Curve flow cases: one step on a noisy circle of n points.

use crate::Bench;
use decflow_kernels::curves::{presets, IsometricFlow, IsometricMode, Polygon, PositionFlow};

/// One step of a curve flow on a noisy circle of n points. The flow is rebuilt from the initial
/// curve every 50 steps so that the timed work stays representative (no convergence to a circle).
pub struct CurveStep {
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
    pub fn positions(n: usize) -> Self {
        let initial = Self::noisy(n);
        let flow = PositionFlow::new(&initial);
        let tau = 0.25 * flow.tau_max().tau_max;
        CurveStep { flow: CurveFlowKind::Positions(flow, tau), initial, taken: 0 }
    }
    pub fn isometric(n: usize, mode: IsometricMode) -> Self {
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
