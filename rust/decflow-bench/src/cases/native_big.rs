//! The native-only rows (`npm run bench -- --filter native-big`): one implicit MCF step on a torus
//! too large for the WASM build's 4 GB, natively, as `decflow --native mcf` runs it (cotan, volume
//! normalisation, t = h², where `auto` picks PCG; docs/huge-meshes.md#huge-native). Opt-in and
//! never in the WASM table: the set-up alone takes tens of seconds and gigabytes. [`TorusStep::direct`]
//! is the same step at t = 100 h² with the direct solver (the factor that does not fit in wasm32),
//! which `npm run bench -- --filter native-big --references` compares with CHOLMOD on the same system.

use crate::Bench;
use decflow_kernels::dec::generate::surfaces;
use decflow_kernels::mcf::{ImplicitMcf, LaplacianKind, McfOptions, Normalization};
use decflow_kernels::solve::SolverChoice;

/// One MCF step on the `nu` × `nv` torus of revolution (R = 1, r = 0.4).
pub struct TorusStep {
    flow: ImplicitMcf,
    t: f64,
}

impl TorusStep {
    /// Untimed set-up: the torus, cotan MCF, volume normalisation, automatic solver, t = h².
    pub fn new(nu: usize, nv: usize) -> Self {
        Self::with(nu, nv, SolverChoice::Auto, 1.0)
    }

    /// [`Self::new`] with the direct solver (sparse Cholesky) at t = 100 h².
    pub fn direct(nu: usize, nv: usize) -> Self {
        Self::with(nu, nv, SolverChoice::Direct, 100.0)
    }

    /// The `nu` × `nv` torus stepped with `solver` at t = `units` h².
    fn with(nu: usize, nv: usize, solver: SolverChoice, units: f64) -> Self {
        let (mesh, p) = surfaces::torus(1.0, 0.4, nu, nv).expect("a valid torus");
        let options =
            McfOptions { laplacian: LaplacianKind::Cotan, normalization: Normalization::Volume, solver, ..Default::default() };
        let flow = ImplicitMcf::new(mesh, p, options).expect("the torus is a valid mesh");
        let t = units * flow.time_unit();
        TorusStep { flow, t }
    }
}

impl Bench for TorusStep {
    /// One step from where the last one left off; the checksum is the volume plus Σ x of the first
    /// vertices (NaN if the step failed).
    fn run(&mut self) -> f64 {
        match self.flow.step(self.t) {
            Ok(r) => r.volume + self.flow.positions().iter().take(16).map(|q| q[0]).sum::<f64>(),
            Err(_) => f64::NAN,
        }
    }
}
