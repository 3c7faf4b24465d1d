//! # decflow-flows — surface flows of decflow
//!
//! * [`solve`] — sparse SPD solver layer: faer sparse Cholesky with symbolic reuse,
//!   warm-started Jacobi-PCG, automatic choice (solvers.md; flows-spec §0.4);
//! * [`mcf`] — implicit mean curvature flow / implicit fairing (Desbrun, Meyer, Schröder,
//!   Barr 1999; flows-spec §3) with the cotan, umbrella and scale-dependent umbrella
//!   Laplacians in their symmetric SPD forms (flows-spec §3.3), the fixed-Laplacian variant
//!   (Kazhdan et al. 2012), normalisation, boundaries, mean curvature and Willmore energy;
//! * [`examples`] — generated surfaces for the Surfaces lab and the benchmarks;
//! * [`bench`](mod@bench) — benchmark cases (untimed set-up, one timed step per `run`).
//!
//! Conventions: `decflow-dec`'s `docs/conventions.md` (positive semidefinite Laplacians,
//! barycentric ⋆0, outward CCW faces) and flows-spec §0.2. Nothing here reads a clock:
//! callers time the phases (see [`mcf::ImplicitMcf::step_with_marks`]).

#![allow(clippy::needless_range_loop)] // index loops are intentional in the numeric code
#![allow(clippy::neg_cmp_op_on_partial_ord)] // `!(x > 0.0)` is meant to be true for NaN
#![allow(clippy::manual_is_multiple_of)] // is_multiple_of needs Rust 1.87, the workspace allows 1.85

pub mod bench;
pub mod examples;
pub mod mcf;
pub mod solve;

pub use mcf::{FlowError, ImplicitMcf, Laplacian, McfOptions, McfStepReport, Normalization, Phase};
pub use solve::{CholeskySolver, Pcg, PcgOptions, SolveError, SolverChoice, SolverKind};
