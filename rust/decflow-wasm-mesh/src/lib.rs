//! decflow-wasm-mesh: the mesh part of the wasm facade, with no logic of its own — what both the
//! full kernels (`decflow-wasm`) and the Surfaces lab's module (`decflow-wasm-surfaces`,
//! docs/building.md#build-surfaces) export: [`Mesh`] (OBJ in and out, the diagnostics),
//! [`parse_obj`] for the OBJ Worker, the generated examples ([`MeshData`]), [`SurfaceFlow`] over the
//! kernels' `SurfaceStepper` (implicit MCF or the conformal flow, chosen by `options.flow`) and
//! [`RaceFlow`] over the kernels' race (the seed's Figure 3). Typed arrays and numbers in and out,
//! options in as one JSON object, reports out as the kernels' serde JSON, errors as JS `Error`s
//! with the kernel's `code` (`decflow_wasm_base`).

#![allow(clippy::manual_is_multiple_of)] // is_multiple_of needs Rust 1.87, the workspace allows 1.85

mod dec;
pub mod error;
mod mesh;
mod race;
mod surface;

pub use dec::*;
pub use mesh::*;
pub use race::*;
pub use surface::*;
