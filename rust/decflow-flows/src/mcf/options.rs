//! Options of the implicit mean curvature flow (flows-spec §3.3, §3.4).

use crate::solve::{PcgOptions, SolverChoice, DEFAULT_CG_MAX_RATIO};

/// The three operators of Desbrun et al. 1999, each in its symmetric SPD form
/// (flows-spec §3.1, §3.3; conventions §9): the step is (M + tL) f' = M f.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Laplacian {
    /// Cotangent (curvature-flow) operator: L = d0ᵀ⋆1d0 (PSD, = −C of flows-spec §0.2),
    /// M = barycentric ⋆0. Time has units of length²; flows-spec §3.1 item 3 with the
    /// barycentric area, so the flow is ∂f/∂t = Δf = −2HN.
    #[default]
    Cotan,
    /// Umbrella: L = D − A (graph Laplacian), M = D = diag(valence): (I − tU) f' = f with
    /// U = D⁻¹A − I (flows-spec §3.1 item 1). Dimensionless time.
    Umbrella,
    /// Scale-dependent umbrella (Fujiwara): L_ij = −1/|e_ij|, L_ii = Σ_j 1/|e_ij|,
    /// M = diag(Σ_j |e_ij|/2) (flows-spec §3.1 item 2, §3.3). Time in length².
    ScaleUmbrella,
}

impl Laplacian {
    /// `"cotan"`, `"umbrella"`, `"scale-umbrella"` (the CLI's names).
    pub fn as_str(self) -> &'static str {
        match self {
            Laplacian::Cotan => "cotan",
            Laplacian::Umbrella => "umbrella",
            Laplacian::ScaleUmbrella => "scale-umbrella",
        }
    }
    /// Parses [`Self::as_str`] names (also `scale_umbrella`, `scale-dependent`).
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "cotan" => Some(Laplacian::Cotan),
            "umbrella" => Some(Laplacian::Umbrella),
            "scale-umbrella" | "scale_umbrella" | "scale-dependent" => Some(Laplacian::ScaleUmbrella),
            _ => None,
        }
    }
    /// All three, in the order of the paper's comparison.
    pub const ALL: [Laplacian; 3] = [Laplacian::Umbrella, Laplacian::ScaleUmbrella, Laplacian::Cotan];
}

/// What is restored after each step (flows-spec §3.4; §3.3 "Modified MCF").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Normalization {
    /// Nothing: the surface shrinks (flows-spec §3.6 "Shrinkage").
    #[default]
    None,
    /// Translate so that the mean of the referenced vertex positions is the origin
    /// (the DDG fixture's "subtract the vertex centroid").
    Center,
    /// Scale about the centroid by β = (V0/V)^{1/3} and move the centroid back to the
    /// initial one (flows-spec §3.4). Closed meshes only: on a mesh with boundary (or
    /// V0 = 0) it is skipped and the step report carries a warning.
    Volume,
    /// Scale about the centroid by β = (A0/A)^{1/2} and move the centroid back to the
    /// initial one (standard for conformalized MCF, flows-spec §3.3/§3.4).
    Area,
}

impl Normalization {
    /// `"none"`, `"center"`, `"volume"`, `"area"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Normalization::None => "none",
            Normalization::Center => "center",
            Normalization::Volume => "volume",
            Normalization::Area => "area",
        }
    }
    /// Parses [`Self::as_str`] names (also `centre`).
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "none" => Some(Normalization::None),
            "center" | "centre" => Some(Normalization::Center),
            "volume" => Some(Normalization::Volume),
            "area" => Some(Normalization::Area),
            _ => None,
        }
    }
}

/// Options of [`super::ImplicitMcf`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct McfOptions {
    /// Operator (default cotan).
    pub laplacian: Laplacian,
    /// Keep L from the input mesh and rebuild only M each step (Kazhdan et al. 2012,
    /// "modified"/conformalized MCF, flows-spec §3.3). Default false: rebuild both.
    pub fixed_laplacian: bool,
    /// Normalisation after each step (default none).
    pub normalization: Normalization,
    /// Keep boundary vertices (on an edge with exactly one face) fixed: their rows become
    /// identity rows and their known values move to the right-hand side, so the system
    /// stays symmetric (default false: boundary vertices move freely). With fixed
    /// boundary vertices present, normalisation is skipped (it would move them) and the
    /// step report says so.
    pub fix_boundary: bool,
    /// Solver choice (default auto, see [`crate::solve::choose_solver`]).
    pub solver: SolverChoice,
    /// Auto picks PCG while t/(time unit) < this (default 30, solvers.md).
    pub cg_max_ratio: f64,
    /// PCG tolerance and iteration limit (defaults 1e-10, 10 000).
    pub pcg: PcgOptions,
    /// Diagonal shift s added to L (L + sI), e.g. the DDG course's 1e-8 (default 0).
    pub laplacian_shift: f64,
    /// Refuse a step in which more than this share of the faces turned over (normal turned
    /// by more than 90°: the surface is crumpling), [`super::quality`]. Default 0.25; 1 or
    /// more turns the check off. Above [`QUALITY_WARNING_FRACTION`] the step succeeds with a
    /// `quality_warning`.
    pub max_flipped_fraction: f64,
    /// Refuse a step that raises the number of sliver faces (a corner angle below 1°) above
    /// this share of the faces, [`super::quality`]. Default 0.25; 1 or more turns it off.
    /// Above [`QUALITY_WARNING_FRACTION`] the step succeeds with a `quality_warning`.
    pub max_sliver_fraction: f64,
}

/// Default of [`McfOptions::max_flipped_fraction`] and [`McfOptions::max_sliver_fraction`]:
/// a quarter of the faces. MCF with large steps legitimately turns and thins many faces of a
/// coarse real mesh (suzanne, umbrella, t = 100: 12 % turned over in the first step; the
/// seed's Figure 3 shows MCF degrading a mesh on purpose), so the refusal is kept for the
/// clear break-down and the warning below flags the degradation early.
pub const DEFAULT_QUALITY_FRACTION: f64 = 0.25;

/// Share of faces (turned over in the step, or slivers after a step that made more of them)
/// above which a successful step carries a `quality_warning`.
pub const QUALITY_WARNING_FRACTION: f64 = 0.05;

impl Default for McfOptions {
    fn default() -> Self {
        McfOptions {
            laplacian: Laplacian::Cotan,
            fixed_laplacian: false,
            normalization: Normalization::None,
            fix_boundary: false,
            solver: SolverChoice::Auto,
            cg_max_ratio: DEFAULT_CG_MAX_RATIO,
            pcg: PcgOptions::default(),
            laplacian_shift: 0.0,
            max_flipped_fraction: DEFAULT_QUALITY_FRACTION,
            max_sliver_fraction: DEFAULT_QUALITY_FRACTION,
        }
    }
}

impl McfOptions {
    /// Default options with the given operator.
    pub fn with_laplacian(laplacian: Laplacian) -> Self {
        McfOptions { laplacian, ..Default::default() }
    }
}
