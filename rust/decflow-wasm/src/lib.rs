//! decflow-wasm: the wasm-bindgen facade over `decflow-kernels`, with no logic of its own.
//!
//! Typed arrays and numbers in and out; options in as one JSON object (parsed into the kernels'
//! typed options); reports out as the kernels' serde JSON; errors thrown as JS `Error`s carrying
//! the kernel's `code` and `retrySmallerStep` ([`error`]). One class per family: [`SurfaceFlow`]
//! over the kernels' `SurfaceStepper` (implicit MCF or the conformal flow, chosen by
//! `options.flow`), [`RaceFlow`] over the kernels' race (the seed's Figure 3: a flow at its own
//! largest stable step), [`CurveFlow`] over the curves' `CurveStepper`. Every named choice is exported
//! by [`choices_json`]. A Rust panic cannot unwind on wasm32, so a panic hook records its message;
//! the JS wrapper (`web/wasm/kernels.ts`, `cli/wasm.mjs`) reads it with `takeLastPanic()`.

#![allow(clippy::manual_is_multiple_of)] // is_multiple_of needs Rust 1.87, the workspace allows 1.85

#[cfg(feature = "bench")]
mod bench;
mod curves;
mod dec;
mod dec_lab;
mod error;
mod mesh;
mod panic;
mod race;
mod surface;

#[cfg(feature = "bench")]
pub use bench::*;
#[cfg(not(feature = "bench"))]
pub use no_bench::*;
pub use curves::*;
pub use dec::*;
pub use dec_lab::*;
pub use mesh::*;
pub use panic::*;
pub use race::*;
pub use surface::*;

use wasm_bindgen::prelude::*;

/// Version of the kernels crate compiled into this module.
#[wasm_bindgen(js_name = kernelsVersion)]
pub fn kernels_version() -> String {
    decflow_kernels::KERNELS_VERSION.to_string()
}

/// Every named choice of the kernels (Laplacians, flows, solvers, normalisations, examples,
/// presets, operators, error codes, …) as JSON: `{list: {what, default, choices: [{name, label,
/// description, …}]}}`.
#[wasm_bindgen(js_name = choicesJson)]
pub fn choices_json() -> String {
    decflow_kernels::choices::choices_json()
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

/// A build without the `bench` feature (the page's optimised build) still answers `benchCases()`,
/// with no cases (and has no `BenchCase`); `npm run bench` builds the module with them.
#[cfg(not(feature = "bench"))]
mod no_bench {
    use wasm_bindgen::prelude::*;

    /// Names of the benchmark cases: none in this build.
    #[wasm_bindgen(js_name = benchCases)]
    pub fn bench_cases() -> Vec<String> {
        Vec::new()
    }
}
