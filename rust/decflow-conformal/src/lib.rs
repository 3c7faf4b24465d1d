//! # decflow-conformal — conformal curvature flow via spin transformations
//!
//! Conformal Willmore flow of Crane, Pinkall and Schröder (2013, "Robust fairing via
//! conformal curvature flow"), in the vertex-λ discretisation of docs/conformal.md#conformal-dirac: the flow
//! runs in curvature space (ρ̇ = −2H), and each step realises the curvature change by the
//! closest integrable spin transformation df̃ = λ̄ df λ, which is conformal by construction.
//!
//! * [`quaternion`] — quaternions and their 4×4 real blocks (docs/conventions.md#conv-quaternions);
//! * [`direction`] — ρ = τ·P(−2H), P the A-orthogonal projection off {1, N_x, N_y, N_z}
//!   (docs/conformal.md#conformal-step, docs/conformal.md#conformal-constraints);
//! * [`pattern`] — fixed sparsity patterns (vertex adjacency, and in 4×4 blocks);
//! * [`dirac`] — E(ρ) = (D − R)ᵀM_F(D − R) by the per-face block formula (docs/conformal.md#conformal-dirac);
//! * [`eigen`] — shifted inverse iteration with one Cholesky (docs/conformal.md#conformal-eigen);
//! * [`lobpcg`] — the default eigensolver: LOBPCG preconditioned by the scalar part of E;
//! * [`edges`] — transformed edges ẽ (docs/conformal.md#conformal-edges);
//! * [`poisson`] — the cotan Poisson reconstruction (docs/conformal.md#conformal-poisson);
//! * [`normalize`] — centroid, area, rotation alignment, Procrustes (docs/conformal.md#conformal-dirac, docs/conformal.md#conformal-normalization);
//! * [`distortion`] — QC distortion and corner-angle change relative to the input (docs/checks.md#checks-conformal);
//! * [`ConformalFlow`] — the stepper with phase marks and guards (it implements
//!   [`decflow_core::SurfaceStepper`]); every error has a stable code ([`ConformalError`]).
//!
//! **Supported input**: closed, connected, consistently oriented manifolds of any genus
//! without degenerate faces; other meshes get a clear error ([`ConformalError`]). On genus
//! g ≥ 1 the flow direction is also projected off the linearised period conditions of the 2g
//! handle cycles ([`periods`]; our derivation of the 2013 paper's integrability conditions,
//! docs/conformal.md#conformal-periods), without which the flow of tori breaks down.
//!
//! Sparse linear algebra: [`decflow_solve::CholeskySolver`] (faer sparse Cholesky, symbolic
//! analysis once per pattern); mean curvature, normals, areas and the cotan weights of the
//! Poisson solve come from the operator layer (`decflow-dec`). No clock is read and no thread is
//! started (wasm32).

#![allow(clippy::needless_range_loop)] // index loops are intentional in the numeric code
#![allow(clippy::neg_cmp_op_on_partial_ord)] // `!(x > 0.0)` is meant to be true for NaN
#![allow(clippy::manual_is_multiple_of)] // is_multiple_of needs Rust 1.87, the workspace allows 1.85

pub mod constraints;
pub mod dirac;
pub mod direction;
pub mod distortion;
pub mod edges;
pub mod eigen;
mod error;
mod flow;
pub mod lobpcg;
pub mod screening;
pub mod normalize;
mod options;
pub mod pattern;
pub mod periods;
pub mod poisson;
pub mod qpcg;
pub mod quaternion;
mod report;
mod topology;
mod transform;

pub use constraints::ConstraintSet;
pub use eigen::{EigenMethod, EigenOptions, EigenResult};
pub use error::{ConformalError, StepFailure, TopologyIssue};
pub use flow::ConformalFlow;
pub use options::{ConformalOptions, DEFAULT_TAU};
pub use report::{ConformalState, ConformalStepReport, Phase};
pub use topology::check_supported;
pub use quaternion::Quaternion;
