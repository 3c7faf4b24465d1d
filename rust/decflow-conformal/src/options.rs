//! Options of [`crate::ConformalFlow`]: one serde struct, read from the JS options object
//! (camelCase keys, every key optional, unknown keys refused).

use crate::constraints::ConstraintSet;
use crate::eigen::EigenOptions;
use serde::{Deserialize, Serialize};

/// Settings of the conformal flow (defaults in brackets).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, rename_all = "camelCase", deny_unknown_fields)]
pub struct ConformalOptions {
    /// Inverse iteration settings ([`EigenOptions::default`]).
    pub eigen: EigenOptions,
    /// What ρ̇ is projected off: {1, N_x, N_y, N_z} (docs/conformal.md#conformal-constraints) and, on
    /// genus ≥ 1, the linearised period conditions of the 2g handle cycles ([`crate::periods`])
    /// [`ConstraintSet::Constrained`]; the other values are for comparisons
    /// (docs/conformal.md#conformal-constraint-sets).
    pub constraints: ConstraintSet,
    /// Area-weighted centroid to the origin and total area back to the input's
    /// (docs/conformal.md#conformal-normalization normalisation) [true].
    pub normalize: bool,
    /// Rotate each result onto the previous positions (Kabsch, area-weighted) to remove the
    /// global rotation of the λq freedom (docs/conformal.md#conformal-normalization) [true].
    pub align_rotation: bool,
    /// Fail the step when the eigen residual (unit-sphere units) exceeds this [1e-6].
    pub max_eigen_residual: f64,
    /// Fail the step when W grows by more than this, relatively [0.01]; `f64::INFINITY`
    /// turns the check off (e.g. for the sign test with ρ = +2τPH).
    pub max_willmore_increase: f64,
    /// Fail the step when a face is inverted: its normal flips relative to the previous
    /// step's normal turned by the local rotation of λ ([`crate::ConformalFlow`] docs) [true].
    pub check_inversions: bool,
}

/// The default step τ in curvature space (stable below 1), meant with the adaptive step (a refused
/// step retried with τ halved, up to 4 times, the run going on at the τ that worked; the kernels'
/// default for this flow, `docs/conformal.md#conformal-time-step`).
///
/// Measured (5 steps each, shared closed meshes and the generated examples): without the adaptive
/// step no τ ≥ 0.05 lets all of them flow (nefertiti: 39 253 / 19 892 / 11 866 triangles flipped at
/// step 1 for τ = 0.5 / 0.2 / 0.1, and at step 2 for 0.05; cheburashka and homer fail at step 1
/// for τ ≥ 0.2, rocker-arm at 0.5). With it, τ = 0.5 flows every one of them: spot, the bumpy blob
/// and the bumpy torus at 0.5 throughout, rocker-arm after one halving, homer after two,
/// cheburashka after three, nefertiti down to τ ≈ 0.008 in its first steps; the smooth meshes keep
/// the large step (spot: W 133 → 13.6 in 5 steps at 0.5, 18.4 at 0.2).
pub const DEFAULT_TAU: f64 = 0.5;

impl Default for ConformalOptions {
    fn default() -> Self {
        ConformalOptions {
            eigen: EigenOptions::default(),
            constraints: ConstraintSet::Constrained,
            normalize: true,
            align_rotation: true,
            max_eigen_residual: 1e-6,
            max_willmore_increase: 0.01,
            check_inversions: true,
        }
    }
}

impl ConformalOptions {
    pub(crate) fn validate(&self) -> Result<(), &'static str> {
        let e = &self.eigen;
        if !(e.shift_epsilon.is_finite() && e.shift_epsilon > 0.0) {
            return Err("eigen.shift_epsilon must be finite and > 0");
        }
        if e.max_iterations == 0 || e.max_iterations > 1000 {
            return Err("eigen.max_iterations must be in 1..=1000");
        }
        if e.preconditioned_max_iterations > 10_000 {
            return Err("eigen.preconditioned_max_iterations must be ≤ 10000");
        }
        if !(e.tolerance >= 0.0) {
            return Err("eigen.tolerance must be ≥ 0");
        }
        if !(e.screen_residual >= 0.0 && e.screen_residual.is_finite()) {
            return Err("eigen.screen_residual must be finite and ≥ 0");
        }
        if !(self.max_eigen_residual > 0.0) {
            return Err("max_eigen_residual must be > 0");
        }
        if !(self.max_willmore_increase >= 0.0) {
            return Err("max_willmore_increase must be ≥ 0");
        }
        Ok(())
    }
}
