//! decflow-wasm-curves: the Curves lab's wasm (docs/building.md#build-curves). It exports what
//! `decflow-wasm-base` has — `CurveFlow`, `curvePreset`, `curveFromSketch`, `takeLastPanic`,
//! `kernelsVersion` — and nothing of the mesh kernels, so the linker leaves out the meshes, the
//! surface flows, the DEC lab and the sparse Cholesky. The same code runs in the full kernels
//! module (`decflow-wasm`), so both give the same curves.

pub use decflow_wasm_base::*;

use wasm_bindgen::prelude::*;

/// Runs when the module is instantiated: panics record their message ([`take_last_panic`]).
#[wasm_bindgen(start)]
pub fn start() {
    install_panic_hook();
}
