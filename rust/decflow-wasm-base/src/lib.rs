//! decflow-wasm-base: the part of the wasm facade that both modules export — the full kernels
//! (`decflow-wasm`) and the Curves lab's small module (`decflow-wasm-curves`,
//! docs/building.md#build-curves): [`CurveFlow`] over the curves' `CurveStepper`, the curve presets
//! and sketch clean-up, the panic capture ([`take_last_panic`]), the kernels' version, and the JS
//! `Error` of a kernel error ([`js_error`], [`coded`], [`invalid`]). A Rust panic cannot unwind on wasm32, so a panic hook
//! records its message; the JS wrapper (`web/wasm/kernels.ts`, `web/wasm/curve-kernels.ts`,
//! `cli/wasm.mjs`) reads it with `takeLastPanic()`.

#![allow(clippy::manual_is_multiple_of)] // is_multiple_of needs Rust 1.87, the workspace allows 1.85

mod curves;
mod error;
mod panic;

pub use curves::*;
pub use error::{coded, invalid, js_error};
pub use panic::*;

use wasm_bindgen::prelude::*;

/// Version of the kernels crate compiled into this module.
#[wasm_bindgen(js_name = kernelsVersion)]
pub fn kernels_version() -> String {
    decflow_kernels::KERNELS_VERSION.to_string()
}

/// Bytes of linear memory the module holds now (it only grows; 4 GiB at most on wasm32).
#[wasm_bindgen(js_name = wasmMemoryBytes)]
pub fn wasm_memory_bytes() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        (core::arch::wasm32::memory_size(0) as f64) * 65536.0
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        0.0
    }
}
