//! decflow-wasm-surfaces: the Surfaces lab's wasm (docs/building.md#build-surfaces). It exports
//! what `decflow-wasm-mesh` and `decflow-wasm-base` have — `Mesh`, `parseObj`, `objText`, the
//! generated examples, `SurfaceFlow`, `RaceFlow`, `CurveFlow`, `takeLastPanic`,
//! `kernelsVersion` — and nothing of the DEC lab (`DecComplex`), the operator tables
//! (`meshOperatorsJson`, `meshOperator`) or the simplicial complexes (`complexJson`), so the linker
//! leaves those kernels out. The same code runs in the full kernels module (`decflow-wasm`), so
//! both give the same meshes and flows.

pub use decflow_wasm_base::*;
pub use decflow_wasm_mesh::*;

use wasm_bindgen::prelude::*;

/// Runs when the module is instantiated: panics record their message ([`take_last_panic`]).
#[wasm_bindgen(start)]
pub fn start() {
    install_panic_hook();
}
