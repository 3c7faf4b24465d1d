//! decflow-wasm: the wasm-bindgen facade over `decflow-kernels`, with no logic of its own — the
//! full kernels module (the DEC lab, the CLI, Node, the library).
//!
//! Typed arrays and numbers in and out; options in as one JSON object (parsed into the kernels'
//! typed options); reports out as the kernels' serde JSON; errors thrown as JS `Error`s carrying
//! the kernel's `code` and `retrySmallerStep` (`decflow_wasm_base`). One class per family: from
//! `decflow-wasm-mesh` (which the Surfaces lab's own module `decflow-wasm-surfaces` exports too:
//! docs/building.md#build-surfaces) [`Mesh`], [`SurfaceFlow`] over the kernels' `SurfaceStepper`
//! (implicit MCF or the conformal flow, chosen by `options.flow`) and [`RaceFlow`] over the kernels'
//! race (the seed's Figure 3: a flow at its own largest stable step); from `decflow-wasm-base`
//! (which the Curves lab's own small module `decflow-wasm-curves` exports too:
//! docs/building.md#build-curves) [`CurveFlow`] over the curves' `CurveStepper`, the panic capture
//! and the version; here alone the DEC lab ([`DecComplex`]), the operators of a mesh
//! ([`mesh_operators_json`], [`mesh_operator`]) and the simplicial complexes ([`complex_json`]). Every named choice is exported by
//! [`choices_json`]. A Rust panic cannot unwind on wasm32, so a panic hook records its message;
//! the JS wrapper (`web/wasm/kernels.ts`, `cli/wasm.mjs`) reads it with `takeLastPanic()`.

#![allow(clippy::manual_is_multiple_of)] // is_multiple_of needs Rust 1.87, the workspace allows 1.85

#[cfg(feature = "bench")]
mod bench;
mod dec_lab;
mod ops;

#[cfg(feature = "bench")]
pub use bench::*;
pub use dec_lab::*;
pub use decflow_wasm_base::*;
pub use decflow_wasm_mesh::*;
#[cfg(not(feature = "bench"))]
pub use no_bench::*;
pub use ops::*;

use wasm_bindgen::prelude::*;

/// Runs when the module is instantiated: panics record their message (`takeLastPanic`).
#[wasm_bindgen(start)]
pub fn start() {
    install_panic_hook();
}

/// Every named choice of the kernels (Laplacians, flows, solvers, normalisations, examples,
/// presets, operators, error codes, …) as JSON: `{list: {what, default, choices: [{name, label,
/// description, …}]}}`.
#[wasm_bindgen(js_name = choicesJson)]
pub fn choices_json() -> String {
    decflow_kernels::choices::choices_json()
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
