//! Flow B: isometric flow in curvature space, `κ̇ = −2κ` with frozen edge lengths (flows-spec §2).
//!
//! State: the frozen primal lengths ℓ_k (and L_i), the exterior angles φ_i (the degrees of
//! freedom, κ_i = φ_i/L_i), the fixed direction θ_0 of edge 0 and the reconstructed vertices.
//! The angles are carried as state rather than re-measured from the (possibly open) chain, so
//! Σφ is conserved to rounding and the lengths never drift.

use crate::closing::close_curvature;
use crate::constraints::{b_orthonormalize, b_project_out, closure_constraints};
use crate::error::FlowError;
use crate::poisson::poisson_positions;
use crate::polygon::{validate, Polygon};
use crate::quantities::{
    centroid, closure_error, dual_lengths, energy_from_angles, exterior_angles,
    max_relative_change, turning_number,
};
use crate::reconstruct::{chain_positions, tangent_angles, tangents};
use crate::report::{FlowLimits, StepReport};
use crate::vec2::{norm, sub, V2};

/// Which variant of flow B to run (flows-spec §2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IsometricMode {
    /// No projection (§2 "Unconstrained version"): Σφ changes, the curve opens and straightens.
    /// `closure_error` is the gap |Σ T_k| of the open chain.
    Unconstrained,
    /// Projection off {1, γ_x, γ_y}, cumulative-sum reconstruction only (§2 steps 1–6). Closed to
    /// first order: `closure_error` is the O(τ²) gap, which accumulates over steps.
    Constrained,
    /// As `Constrained`, followed by the exact-length closing correction of [`crate::closing`]:
    /// the state stays a closed polygon (`closure_error` ≈ 1e-15 × length). Recommended.
    ConstrainedClosed,
    /// As `Constrained`, but positions from the Poisson fit of §2 "Closing variant": exactly
    /// closed, lengths change by O(τ²) per step; φ is re-measured on the fitted polygon.
    /// `closure_error` is the gap of the integrated tangents that the fit absorbed.
    Poisson,
}

impl IsometricMode {
    fn constrained(self) -> bool {
        self != IsometricMode::Unconstrained
    }
    fn closed(self) -> bool {
        matches!(self, IsometricMode::ConstrainedClosed | IsometricMode::Poisson)
    }
}

/// Relative closure error above which the closing correction counts as failed.
pub const CLOSURE_FAIL_REL: f64 = 1e-9;

/// State of the isometric curvature flow (flows-spec §2).
#[derive(Debug, Clone)]
pub struct IsometricFlow {
    mode: IsometricMode,
    lengths: Vec<f64>,
    dual: Vec<f64>,
    phi: Vec<f64>,
    theta0: f64,
    points: Vec<V2>,
    tangents: Vec<V2>,
    closure: f64,
    initial_total: f64,
    step: usize,
    limits: FlowLimits,
    recenter: bool,
}

impl IsometricFlow {
    /// Starts the flow at `polygon`, freezing its edge lengths ℓ_k, with default [`FlowLimits`].
    pub fn new(polygon: &Polygon, mode: IsometricMode) -> Self {
        let points = polygon.points().to_vec();
        let tangents = polygon.edge_vectors();
        let lengths = polygon.edge_lengths();
        IsometricFlow {
            mode,
            dual: dual_lengths(&lengths),
            initial_total: lengths.iter().sum(),
            lengths,
            phi: exterior_angles(&points),
            theta0: tangents[0][1].atan2(tangents[0][0]),
            points,
            tangents,
            closure: 0.0,
            step: 0,
            limits: FlowLimits::default(),
            recenter: false,
        }
    }

    /// Replaces the blow-up limits (builder style).
    pub fn with_limits(mut self, limits: FlowLimits) -> Self {
        self.limits = limits;
        self
    }

    /// If true, each step translates the curve so its vertex centroid stays put (§2 step 7).
    pub fn with_recenter(mut self, recenter: bool) -> Self {
        self.recenter = recenter;
        self
    }

    /// Switches the variant; the current state is kept.
    pub fn set_mode(&mut self, mode: IsometricMode) {
        self.mode = mode;
    }

    /// The current variant.
    pub fn mode(&self) -> IsometricMode {
        self.mode
    }

    /// Current vertices γ_0 … γ_{n−1} (an open chain in the unclosed modes).
    pub fn points(&self) -> &[V2] {
        &self.points
    }

    /// Current tangents T_k (edge k as integrated; T_{n−1} is the closing edge).
    pub fn tangents(&self) -> &[V2] {
        &self.tangents
    }

    /// The frozen primal edge lengths ℓ_k.
    pub fn lengths(&self) -> &[f64] {
        &self.lengths
    }

    /// The frozen dual lengths L_i.
    pub fn dual_lengths(&self) -> &[f64] {
        &self.dual
    }

    /// Current exterior angles φ_i (state).
    pub fn exterior_angles(&self) -> &[f64] {
        &self.phi
    }

    /// Current curvatures κ_i = φ_i/L_i.
    pub fn curvatures(&self) -> Vec<f64> {
        self.phi.iter().zip(&self.dual).map(|(p, l)| p / l).collect()
    }

    /// Total turning `Σ_i κ_i L_i = Σ φ_i` (conserved by the constrained modes, §8 Flow 2 item 2).
    pub fn total_turning(&self) -> f64 {
        self.phi.iter().sum()
    }

    /// Energy `E = Σ φ_i²/L_i` with the frozen L (§0.1).
    pub fn energy(&self) -> f64 {
        energy_from_angles(&self.phi, &self.dual)
    }

    /// Closure error |Σ T_k| of the last step (see [`IsometricMode`]).
    pub fn closure_error(&self) -> f64 {
        self.closure
    }

    /// The flow direction κ̇ at the current state: `−2κ` (§2 step 2), B-orthogonally projected
    /// off {1, γ_x, γ_y} in the constrained modes (§2 step 3).
    pub fn flow_direction(&self) -> Vec<f64> {
        let mut kdot: Vec<f64> = self.curvatures().iter().map(|k| -2.0 * k).collect();
        if self.mode.constrained() {
            let basis = b_orthonormalize(&closure_constraints(&self.points), &self.dual);
            b_project_out(&mut kdot, &basis, &self.dual);
        }
        kdot
    }

    /// Current edge lengths: chain edges from the vertices, plus the closing edge (measured from
    /// the vertices in the closed modes, |T_{n−1}| otherwise).
    fn current_lengths(&self, points: &[V2], tangents: &[V2], closed: bool) -> Vec<f64> {
        let n = points.len();
        (0..n)
            .map(|k| match (k + 1 < n, closed) {
                (true, _) | (false, true) => norm(sub(points[(k + 1) % n], points[k])),
                (false, false) => norm(tangents[k]),
            })
            .collect()
    }

    /// Report for the current state. The turning number is measured on the closed polygon in the
    /// closed modes and taken from the state Σφ/2π otherwise.
    pub fn report(&self) -> StepReport {
        let closed = self.mode.closed();
        let lengths = self.current_lengths(&self.points, &self.tangents, closed);
        let tn = if closed && self.step > 0 {
            turning_number(&exterior_angles(&self.points))
        } else {
            turning_number(&self.phi)
        };
        StepReport {
            step: self.step,
            energy: self.energy(),
            total_length: lengths.iter().sum(),
            closure_error: self.closure,
            turning_number: tn.rounded,
            turning_number_raw: tn.raw,
            max_rel_length_change: max_relative_change(&lengths, &self.lengths),
        }
    }

    /// One forward Euler step of `κ̇ = −2κ` (flows-spec §2 "One step"), then reconstruction.
    ///
    /// * `tau` — time step; stable for 0 < τ < 1 at any resolution, τ = 1/2 is the natural large
    ///   step (§2 "Stability").
    ///
    /// # Errors
    /// `InvalidTimeStep`, `NonFinite`, `EnergyIncrease` / `LengthExplosion` (see [`FlowLimits`]),
    /// `ClosureFailed` (ConstrainedClosed: the gap stayed above [`CLOSURE_FAIL_REL`] × length),
    /// `Degenerate` (Poisson: the fit collapsed an edge). On error the state is unchanged.
    pub fn step(&mut self, tau: f64) -> Result<StepReport, FlowError> {
        if !(tau > 0.0 && tau.is_finite()) {
            return Err(FlowError::InvalidTimeStep { tau });
        }
        let e_old = self.energy();
        // §2 steps 2–4: κ ← κ + τ κ̇, φ_i = κ_i L_i.
        let kdot = self.flow_direction();
        let mut phi: Vec<f64> =
            self.phi.iter().zip(&kdot).zip(&self.dual).map(|((p, k), l)| p + tau * k * l).collect();
        if phi.iter().any(|p| !p.is_finite()) {
            return Err(FlowError::NonFinite);
        }
        let total: f64 = self.lengths.iter().sum();
        if self.mode == IsometricMode::ConstrainedClosed {
            let r = close_curvature(&mut phi, self.theta0, &self.lengths, &self.dual, 1e-15 * total, 12);
            if r.residual.is_nan() || r.residual > CLOSURE_FAIL_REL * total {
                return Err(FlowError::ClosureFailed { residual: r.residual / total });
            }
        }
        // §2 steps 5–6: tangents with the primal lengths, positions by cumulative sums.
        let gamma0 = self.points[0];
        let mut t = tangents(&tangent_angles(self.theta0, &phi), &self.lengths);
        let closure = closure_error(&t);
        let mut theta0 = self.theta0;
        let mut pts = if self.mode == IsometricMode::Poisson {
            // §2 "Closing variant": least-squares positions, then re-measure the angles.
            let p = poisson_positions(gamma0, &t, &self.lengths);
            validate(&p)?;
            phi = exterior_angles(&p);
            t = crate::quantities::edge_vectors(&p);
            theta0 = t[0][1].atan2(t[0][0]);
            p
        } else {
            chain_positions(gamma0, &t)
        };
        if pts.iter().any(|p| !(p[0].is_finite() && p[1].is_finite())) {
            return Err(FlowError::NonFinite);
        }
        if self.recenter {
            let shift = sub(centroid(&pts), centroid(&self.points));
            pts.iter_mut().for_each(|p| *p = sub(*p, shift));
        }
        let e_new = energy_from_angles(&phi, &self.dual);
        let new_len: f64 = self.current_lengths(&pts, &t, self.mode.closed()).iter().sum();
        self.limits.check(e_old, e_new, new_len, self.initial_total)?;
        (self.phi, self.points, self.tangents, self.closure, self.theta0) = (phi, pts, t, closure, theta0);
        self.step += 1;
        Ok(self.report())
    }
}
