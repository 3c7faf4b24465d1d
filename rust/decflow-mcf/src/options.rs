//! Options of the implicit mean curvature flow: one serde struct, read from the JS options object
//! (camelCase keys, every key optional, unknown keys refused).

use decflow_dec::operators::laplacian::LaplacianKind;
use decflow_solve::{PcgOptions, SolverChoice, DEFAULT_CG_MAX_RATIO};
use serde::{Deserialize, Serialize};

decflow_core::named_choice! {
    /// What is restored after each step ("modified MCF" normalisations).
    pub enum Normalization: () {
        what = "normalisation", default = None;
        /// Nothing: the surface shrinks.
        None { name: "none", label: "none", description: "Nothing is restored: the surface shrinks.", spec: () },
        /// Translate so that the mean of the referenced vertex positions is the origin.
        Center { name: "center", aliases: ["centre"], label: "center",
            description: "The vertex centroid is moved back to the origin.", spec: () },
        /// Scale about the centroid by β = (V0/V)^{1/3} and move the centroid back (closed meshes only:
        /// skipped with a warning on a mesh with boundary or V0 = 0).
        Volume { name: "volume", label: "volume",
            description: "The enclosed volume is scaled back to the input's, about the centroid, which is moved back (closed meshes).", spec: () },
        /// Scale about the centroid by β = (A0/A)^{1/2} and move the centroid back.
        Area { name: "area", label: "area",
            description: "The total area is scaled back to the input's, about the centroid, which is moved back.", spec: () },
    }
}

/// Options of [`crate::ImplicitMcf`] (defaults in brackets).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, rename_all = "camelCase", deny_unknown_fields)]
pub struct McfOptions {
    /// The operator [cotan].
    pub laplacian: LaplacianKind,
    /// Keep L from the input mesh and rebuild only M each step (Kazhdan et al. 2012,
    /// "modified"/conformalized MCF) [false: rebuild both].
    pub fixed_laplacian: bool,
    /// Normalisation after each step [none]; JS key `normalize`.
    #[serde(rename = "normalize")]
    pub normalization: Normalization,
    /// Keep boundary vertices (on an edge with exactly one face) fixed: their rows become identity
    /// rows and their known values move to the right-hand side, so the system stays symmetric
    /// [false]. With fixed boundary vertices present, normalisation is skipped (it would move
    /// them) and the step report says so.
    pub fix_boundary: bool,
    /// Solver choice [auto, see [`decflow_solve::choose_solver`]].
    pub solver: SolverChoice,
    /// Auto picks PCG while t/(time unit) < this [30].
    pub cg_max_ratio: f64,
    /// PCG tolerance and iteration limit [1e-10, 10 000].
    pub pcg: PcgOptions,
    /// Diagonal shift s added to L (L + sI), e.g. the DDG course's 1e-8 [0].
    pub laplacian_shift: f64,
    /// Refuse a step in which more than this share of the faces turned over (normal turned by
    /// more than 90°: the surface is crumpling), [`crate::quality`] [0.25; 1 or more turns the
    /// check off]. Above [`QUALITY_WARNING_FRACTION`] the step succeeds with a `quality_warning`.
    pub max_flipped_fraction: f64,
    /// Refuse a step that raises the number of sliver faces (a corner angle below 1°) above this
    /// share of the faces [0.25; 1 or more turns it off].
    pub max_sliver_fraction: f64,
    /// Refuse a step that raises the Willmore energy by more than this share (e.g. 0.01, as the
    /// conformal flow's guard; docs/mcf.md#mcf-guards) [none: off]. The race of the seed's Figure 3
    /// turns it on, so that "stable" means what docs/flows.md#time-steps says: W does not grow.
    pub max_willmore_increase: Option<f64>,
}

/// Default of [`McfOptions::max_flipped_fraction`] and [`McfOptions::max_sliver_fraction`]: a
/// quarter of the faces. MCF with large steps legitimately turns and thins many faces of a coarse
/// real mesh (suzanne, umbrella, t = 100: 12 % turned over in the first step), so the refusal is
/// kept for the clear break-down and the warning below flags the degradation early.
pub const DEFAULT_QUALITY_FRACTION: f64 = 0.25;

/// Share of faces (turned over in the step, or slivers after a step that made more of them) above
/// which a successful step carries a `quality_warning`.
pub const QUALITY_WARNING_FRACTION: f64 = 0.05;

impl Default for McfOptions {
    fn default() -> Self {
        McfOptions {
            laplacian: LaplacianKind::Cotan,
            fixed_laplacian: false,
            normalization: Normalization::None,
            fix_boundary: false,
            solver: SolverChoice::Auto,
            cg_max_ratio: DEFAULT_CG_MAX_RATIO,
            pcg: PcgOptions::default(),
            laplacian_shift: 0.0,
            max_flipped_fraction: DEFAULT_QUALITY_FRACTION,
            max_sliver_fraction: DEFAULT_QUALITY_FRACTION,
            max_willmore_increase: None,
        }
    }
}

impl McfOptions {
    /// Default options with the given operator.
    pub fn with_laplacian(laplacian: LaplacianKind) -> Self {
        McfOptions { laplacian, ..Default::default() }
    }

    /// Checks the numeric options. Errors: the message of the first one out of range.
    pub fn validate(&self) -> Result<(), &'static str> {
        if !(self.laplacian_shift.is_finite() && self.laplacian_shift >= 0.0) {
            return Err("laplacianShift must be finite and ≥ 0");
        }
        if self.cg_max_ratio.is_nan() {
            return Err("cgMaxRatio must not be NaN");
        }
        if !(self.pcg.tolerance.is_finite() && self.pcg.tolerance > 0.0) {
            return Err("the PCG tolerance must be finite and > 0");
        }
        if self.pcg.max_iterations == 0 {
            return Err("the PCG iteration limit must be ≥ 1");
        }
        if !(self.max_flipped_fraction >= 0.0) || !(self.max_sliver_fraction >= 0.0) {
            return Err("maxFlippedFraction and maxSliverFraction must be ≥ 0");
        }
        if self.max_willmore_increase.is_some_and(|w| !(w >= 0.0)) {
            return Err("maxWillmoreIncrease must be ≥ 0");
        }
        Ok(())
    }
}
