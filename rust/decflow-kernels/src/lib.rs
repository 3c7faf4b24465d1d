//! # decflow-kernels — the kernels' single entry point
//!
//! * re-exports of the crates ([`core`], [`dec`], [`solve`], [`curves`], [`mcf`], [`conformal`]);
//! * [`choices`] — every named choice (Laplacians, normalisations, solvers, eigen methods, duals,
//!   flows, fields, examples, presets, operators, problems, the DEC lab's built-in complexes,
//!   cochain operators and inner products, error codes) with name, label,
//!   description and metadata, as one JSON document: the CLI's help and validation, the web UI's
//!   menus and the generated TS types all come from it;
//! * [`surface`] — the surface-flow options as one serde value and the constructor that picks the
//!   stepper ([`surface::surface_stepper`]), [`adaptive`] — the adaptive step (halve a refused
//!   step up to four times);
//! * [`race`] — the seed's Figure 3 race: each flow at its own largest stable step for the same
//!   wall-clock budget ([`race::RaceFlow`], [`race::race`]);
//! * [`presets`] — the Surfaces lab's named experiments (the seed's Figures 2 and 3).
//!
//! Pure functions over plain data; no web dependencies.

pub use decflow_conformal as conformal;
pub use decflow_core as core;
pub use decflow_curves as curves;
pub use decflow_dec as dec;
pub use decflow_hodge as hodge;
pub use decflow_mcf as mcf;
pub use decflow_solve as solve;

pub mod adaptive;
pub mod choices;
pub mod phases;
pub mod presets;
pub mod race;
pub mod surface;

/// Version of the kernels (the workspace version).
pub const KERNELS_VERSION: &str = env!("CARGO_PKG_VERSION");
