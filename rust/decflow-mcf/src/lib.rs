//! # decflow-mcf — implicit mean curvature flow
//!
//! Implicit mean curvature flow / implicit fairing (Desbrun, Meyer, Schröder, Barr 1999;
//! `docs/flows.md`), on `decflow-dec` triangle meshes.
//!
//! **Model.** Backward (linearly implicit) Euler in the symmetric SPD form, per coordinate:
//! (M + tL) f^{n+1} = M f^n, with the pair (L, M) of any [`LaplacianKind`] assembled at f^n from
//! its vertex-pair weights ([`decflow_dec::operators::laplacian::PairWeights`]): cotan (L = d0ᵀ⋆1d0,
//! barycentric ⋆0), umbrella (D − A, D), scale-dependent umbrella (1/|e|, Σ|e|/2), intrinsic
//! Delaunay cotan. With the cotan pair this is ∂f/∂t = Δf = −2HN, so a round sphere follows
//! r_{n+1} = r_n/(1 + 2t/r_n²) per step. `t` is in world units: length² for the kinds whose
//! [`decflow_dec::operators::laplacian::TimeUnit`] is length², dimensionless for the umbrella
//! ([`ImplicitMcf::time_unit`]).
//!
//! **Modes.** Rebuild L and M every step (default) or keep L of the input and rebuild M
//! (`fixed_laplacian`, Kazhdan et al. 2012, "modified MCF"). **Normalisation** after each step:
//! [`Normalization`]. **Boundaries** free by default, or fixed (`fix_boundary`, symmetric
//! elimination). **Solvers**: `decflow-solve`; the sparsity pattern is that of the Laplacian's
//! pairs, fixed per mesh for the mesh-edge kinds, so the direct solver's symbolic analysis is
//! computed once and reused every step (the intrinsic Delaunay pairs may change with the
//! positions; the analysis is then redone).
//!
//! **Timing.** No clock is read inside the crate (wasm32-unknown-unknown has no `std::time`):
//! [`ImplicitMcf::step_with_marks`] calls back at each [`Phase`] boundary.
//!
//! **Guards.** A step is refused with the mesh kept on NaN, collapsed area, a volume of the wrong
//! sign, and when the triangulation degenerates ([`quality`]: too many faces turned over in one
//! step, or a growing share of sliver triangles). Every error has a stable code ([`McfError`]).
//!
//! **Explicit flow.** [`ExplicitMcf`] (`explicit`): forward Euler f ← f − t M⁻¹ L f with the same
//! operators, normalisations and guards, its step a fraction of the stable limit 2/λ_max(M⁻¹L)
//! estimated by power iteration (docs/mcf.md#mcf-explicit), for the seed's Figure 3 race.
//!
//! **Colouring / plots.** Mean curvature and the Willmore energy come from the geometry layer
//! ([`decflow_dec::geometry::MeshGeometry`]). The flow implements
//! [`decflow_core::SurfaceStepper`].

#![allow(clippy::needless_range_loop)] // index loops are intentional in the numeric code
#![allow(clippy::neg_cmp_op_on_partial_ord)] // `!(x > 0.0)` is meant to be true for NaN

mod assemble;
mod error;
pub mod explicit;
mod normalize;
mod options;
pub mod quality;
mod report;
mod step;
mod stepper;

pub use decflow_dec::operators::laplacian::LaplacianKind;
pub use decflow_solve::SolverChoice;
pub use error::McfError;
pub use explicit::{ExplicitMcf, ExplicitStepReport, DEFAULT_EXPLICIT_FRACTION};
pub use options::{McfOptions, Normalization, DEFAULT_QUALITY_FRACTION, QUALITY_WARNING_FRACTION};
pub use report::{McfState, McfStepReport, Phase};
pub use stepper::ImplicitMcf;
