//! Flow A: explicit (forward Euler) gradient flow of the vertex positions (flows-spec §1).

use crate::error::FlowError;
use crate::gradient::energy_and_gradient;
use crate::polygon::{validate, Polygon};
use crate::quantities::{edge_lengths, energy, exterior_angles, max_relative_change, turning_number};
use crate::report::{FlowLimits, StepReport};
use crate::stability::{estimate_tau_max, TauMaxEstimate};
use crate::vec2::{scale, sub, V2};

/// State of the positions flow `γ ← γ − τ ∇E(γ)` (flows-spec §1 "Update").
#[derive(Debug, Clone)]
pub struct PositionFlow {
    points: Vec<V2>,
    energy: f64,
    initial_lengths: Vec<f64>,
    initial_total: f64,
    step: usize,
    limits: FlowLimits,
}

impl PositionFlow {
    /// Starts the flow at `polygon` with the default [`FlowLimits`].
    pub fn new(polygon: &Polygon) -> Self {
        Self::with_limits(polygon, FlowLimits::default())
    }

    /// Starts the flow at `polygon` with the given blow-up limits.
    pub fn with_limits(polygon: &Polygon, limits: FlowLimits) -> Self {
        let points = polygon.points().to_vec();
        let initial_lengths = edge_lengths(&points);
        PositionFlow {
            energy: energy(&points),
            initial_total: initial_lengths.iter().sum(),
            initial_lengths,
            points,
            step: 0,
            limits,
        }
    }

    /// Current vertices.
    pub fn points(&self) -> &[V2] {
        &self.points
    }

    /// Current energy `E`.
    pub fn energy(&self) -> f64 {
        self.energy
    }

    /// Replaces the blow-up limits.
    pub fn set_limits(&mut self, limits: FlowLimits) {
        self.limits = limits;
    }

    /// Estimate of the maximum stable step at the current state (see [`estimate_tau_max`]).
    /// A UI can take `τ = fraction × tau_max().tau_max`.
    pub fn tau_max(&self) -> TauMaxEstimate {
        estimate_tau_max(&self.points, 300)
    }

    /// Report for the current state.
    pub fn report(&self) -> StepReport {
        let tn = turning_number(&exterior_angles(&self.points));
        let lengths = edge_lengths(&self.points);
        StepReport {
            step: self.step,
            energy: self.energy,
            total_length: lengths.iter().sum(),
            closure_error: 0.0,
            turning_number: tn.rounded,
            turning_number_raw: tn.raw,
            max_rel_length_change: max_relative_change(&lengths, &self.initial_lengths),
        }
    }

    /// One forward Euler step `γ ← γ − τ ∇E(γ)` (flows-spec §1 "Update").
    ///
    /// * `tau` — time step; stable below ≈ [`PositionFlow::tau_max`] (∝ h³, §1 "Stability").
    ///
    /// # Errors
    /// `InvalidTimeStep` (τ not positive/finite), `NonFinite`, `Degenerate` (the new points are not
    /// a valid polygon), `EnergyIncrease`, `LengthExplosion` (see [`FlowLimits`]). On error the
    /// state is unchanged.
    pub fn step(&mut self, tau: f64) -> Result<StepReport, FlowError> {
        if !(tau > 0.0 && tau.is_finite()) {
            return Err(FlowError::InvalidTimeStep { tau });
        }
        let (e_old, grad) = energy_and_gradient(&self.points);
        let new: Vec<V2> =
            self.points.iter().zip(&grad).map(|(p, g)| sub(*p, scale(*g, tau))).collect();
        if new.iter().any(|p| !(p[0].is_finite() && p[1].is_finite())) {
            return Err(FlowError::NonFinite);
        }
        validate(&new)?;
        let e_new = energy(&new);
        let length: f64 = edge_lengths(&new).iter().sum();
        self.limits.check(e_old, e_new, length, self.initial_total)?;
        self.points = new;
        self.energy = e_new;
        self.step += 1;
        Ok(self.report())
    }
}
