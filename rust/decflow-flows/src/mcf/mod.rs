//! Implicit mean curvature flow / implicit fairing (Desbrun, Meyer, Schröder, Barr 1999;
//! flows-spec §3), on `decflow-dec` triangle meshes.
//!
//! **Model.** Backward (linearly implicit) Euler in the symmetric SPD form of
//! flows-spec §3.3, per coordinate: (M + tL) f^{n+1} = M f^n, with (L, M) assembled at f^n:
//!
//! | [`Laplacian`] | L (PSD) | M |
//! |---|---|---|
//! | `Cotan` | d0ᵀ⋆1d0, ⋆1 = (cot α + cot β)/2 | barycentric ⋆0 |
//! | `Umbrella` | D − A (graph Laplacian) | D = diag(valence) |
//! | `ScaleUmbrella` | L_ij = −1/\|e_ij\|, L_ii = Σ_j 1/\|e_ij\| | diag(Σ_j \|e_ij\|/2) |
//!
//! With the cotan pair this is ∂f/∂t = Δf = −2HN, so a round sphere follows
//! r_{n+1} = r_n/(1 + 2t/r_n²) per step and r² = r0² − 4t in the limit (flows-spec §3.5).
//! `t` is in world units: length² for cotan and scale-dependent umbrella, dimensionless
//! for the umbrella ([`ImplicitMcf::time_unit`]).
//!
//! **Modes.** Rebuild L and M every step (default) or keep L of the input and rebuild M
//! (`fixed_laplacian`, Kazhdan et al. 2012; flows-spec §3.3 "Modified MCF").
//! **Normalisation** after each step: [`Normalization`] (flows-spec §3.4).
//! **Boundaries** free by default, or fixed (`fix_boundary`, symmetric elimination).
//! **Solvers**: [`crate::solve`]; the sparsity pattern is fixed per mesh, so the direct
//! solver's symbolic analysis is computed once and reused every step.
//!
//! **Timing.** No clock is read inside the crate (wasm32-unknown-unknown has no
//! `std::time`): [`ImplicitMcf::step_with_marks`] calls back at each [`Phase`] boundary.
//!
//! **Guards.** A step is refused with the mesh kept on NaN, collapsed area, a volume of the
//! wrong sign, and when the triangulation degenerates ([`quality`]: too many faces turned over
//! in one step, or a growing share of sliver triangles).
//!
//! **Colouring / plots.** [`curvature::mean_curvature`] (H, sphere H = 1/r > 0) and
//! [`curvature::willmore_energy`] (W = Σ H² A, the smoothness measure).

pub mod curvature;
mod error;
mod normalize;
mod operators;
mod options;
mod pattern;
pub mod quality;
mod stepper;

pub use curvature::{mean_curvature, mean_curvature_and_area, willmore_energy};
pub use error::FlowError;
pub use operators::laplacian_and_mass;
pub use options::{Laplacian, McfOptions, Normalization, DEFAULT_QUALITY_FRACTION, QUALITY_WARNING_FRACTION};
pub use stepper::{ImplicitMcf, McfStepReport, Phase};
