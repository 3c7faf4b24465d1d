//! Explicit (forward Euler) mean curvature flow, f ← f − t M⁻¹ L f (Desbrun et al. 1999 §3, the
//! scheme their implicit one replaces; docs/mcf.md#mcf-explicit), for the seed's Figure 3
//! comparison: each flow at its largest stable step.
//!
//! **Step.** The caller's step is a **fraction** of the linear stability limit
//! t_max = 2/λ_max(M⁻¹L) (default [`DEFAULT_EXPLICIT_FRACTION`] = 0.9): the mode of M⁻¹L with
//! eigenvalue λ is multiplied by 1 − tλ per step, which stays in [−1, 1] for every mode exactly
//! when t ≤ 2/λ_max. The report carries the step in world units (`t`) and `t_max`.
//!
//! **λ_max** by power iteration on M⁻¹L (docs/mcf.md#mcf-explicit): x ← M⁻¹Lx / ‖M⁻¹Lx‖_M, the
//! Rayleigh quotient xᵀLx / xᵀMx its estimate (M⁻¹L is self-adjoint in the M inner product, so
//! the quotient converges to λ_max from below, with an error quadratic in the angle to the top
//! eigenvector). It is **re-estimated every step** at the current positions (L and M change as
//! the mesh moves; shrinking by a factor s multiplies λ_max by 1/s²), warm-started from the last
//! step's vector: up to [`FIRST_POWER_ITERATIONS`] iterations the first time and up to
//! [`WARM_POWER_ITERATIONS`] afterwards, stopping early when the quotient changes by less than
//! [`POWER_TOLERANCE`] relatively. Held vertices (unreferenced, zero mass, fixed boundary) are left
//! out of the operator: they do not move.
//!
//! Everything else is the implicit flow's ([`ImplicitMcf`]): the Laplacian and mass of the operator
//! layer assembled at the current positions (or L frozen at the input in fixed-Laplacian mode),
//! the normalisations and the mesh-quality guard, the errors ([`McfError`]). A refused step keeps
//! the positions.

use crate::error::McfError;
use crate::options::McfOptions;
use crate::report::{McfState, McfStepReport};
use crate::stepper::ImplicitMcf;
use decflow_core::{Coded, KernelError, SurfaceField, SurfaceStepper};
use decflow_dec::generate::rng::XorShift64;
use decflow_dec::{geometry, TriangleMesh};
use serde::Serialize;
use serde_json::Value;

/// Default fraction of t_max = 2/λ_max taken per step (the `explicit-mcf` surface flow's default).
pub const DEFAULT_EXPLICIT_FRACTION: f64 = 0.9;
/// Power iterations at most for the first estimate of λ_max.
pub const FIRST_POWER_ITERATIONS: usize = 1000;
/// Power iterations at most per step afterwards (warm-started).
pub const WARM_POWER_ITERATIONS: usize = 20;
/// Relative change of the Rayleigh quotient below which the power iteration stops.
pub const POWER_TOLERANCE: f64 = 1e-7;

/// What one explicit step did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExplicitStepReport {
    /// 1-based number of this step since construction / reset.
    pub step: usize,
    /// The fraction of t_max asked for.
    pub fraction: f64,
    /// The step in world units, fraction · t_max.
    pub t: f64,
    /// t / time unit of the Laplacian (t/h² for the length² kinds).
    pub t_over_h2: f64,
    /// The stable limit 2/λ_max at the start of the step.
    pub t_max: f64,
    /// The power-iteration estimate of λ_max(M⁻¹L).
    pub lambda_max: f64,
    /// Power iterations spent on it in this step.
    pub power_iterations: usize,
    /// Enclosed volume after the step.
    pub volume: f64,
    /// Total area after the step.
    pub area: f64,
    /// Willmore energy after the step (filled by the [`SurfaceStepper`] step).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub willmore: Option<f64>,
    /// The normalisation of the options was applied.
    pub normalization_applied: bool,
    /// Why a normalisation was skipped, if it was.
    pub warning: Option<String>,
    /// Largest vertex displacement in this step.
    pub max_displacement: f64,
    /// Faces with a corner angle below 1° after the step ([`crate::quality`]).
    pub slivers: usize,
    /// Faces whose normal turned by more than 90° in this step.
    pub turned_over: usize,
    /// Set when the triangulation is degrading but not yet refused ([`crate::quality`]).
    pub quality_warning: Option<String>,
}

/// Forward Euler mean curvature flow at a fraction of its stable step (module docs).
pub struct ExplicitMcf {
    inner: ImplicitMcf,
    /// The power iteration's vector (M-normalised; empty before the first estimate).
    power: Vec<f64>,
    lap_x: Vec<f64>,
}

impl ExplicitMcf {
    /// Sets up the flow: as [`ImplicitMcf::new`] (the solver options are not used).
    ///
    /// Errors: as [`ImplicitMcf::new`].
    pub fn new(mesh: TriangleMesh, positions: Vec<[f64; 3]>, options: McfOptions) -> Result<Self, McfError> {
        Ok(ExplicitMcf { inner: ImplicitMcf::new(mesh, positions, options)?, power: Vec::new(), lap_x: Vec::new() })
    }

    /// Current positions.
    pub fn positions(&self) -> &[[f64; 3]] {
        self.inner.positions()
    }
    /// The implicit flow whose operators, normalisation and guards this one uses.
    pub fn implicit(&self) -> &ImplicitMcf {
        &self.inner
    }
    /// The state between steps (as [`ImplicitMcf::state`]).
    pub fn state(&self) -> McfState {
        self.inner.state()
    }

    /// λ_max(M⁻¹L) at the current positions, the power iteration run to convergence (at most
    /// [`FIRST_POWER_ITERATIONS`]); returns (λ_max, iterations).
    ///
    /// Errors: [`McfError::Laplacian`].
    pub fn lambda_max(&mut self) -> Result<(f64, usize), McfError> {
        self.inner.assemble_laplacian()?;
        Ok(self.power_iteration(FIRST_POWER_ITERATIONS))
    }

    /// One forward Euler step of `fraction` · t_max (module docs).
    ///
    /// Errors (positions unchanged): [`McfError::InvalidStep`] (fraction not finite or ≤ 0);
    /// [`McfError::Laplacian`]; [`McfError::Degenerate`] (no positive eigenvalue: nothing can
    /// move; area collapsed; volume of the wrong sign); [`McfError::NonFinite`];
    /// [`McfError::Crumpling`], [`McfError::Slivers`] (the quality guard; above the stable limit
    /// the high-frequency modes grow and crumple the mesh, which the guard refuses).
    pub fn step(&mut self, fraction: f64) -> Result<ExplicitStepReport, McfError> {
        if !(fraction.is_finite() && fraction > 0.0) {
            return Err(McfError::InvalidStep { t: fraction });
        }
        self.inner.assemble_laplacian()?;
        let budget = if self.power.is_empty() { FIRST_POWER_ITERATIONS } else { WARM_POWER_ITERATIONS };
        let (lambda, iterations) = self.power_iteration(budget);
        if !(lambda > 0.0 && lambda.is_finite()) {
            return Err(McfError::Degenerate(format!("M⁻¹L has no positive eigenvalue (estimate {lambda:e})")));
        }
        let t_max = 2.0 / lambda;
        let t = fraction * t_max;
        let next = self.euler_positions(t)?;
        let unit = self.inner.time_unit();
        let mut base = self.inner.empty_report(t, if unit > 0.0 { t / unit } else { f64::INFINITY });
        self.inner.commit_step(next, &mut base)?;
        Ok(report(base, fraction, t_max, lambda, iterations))
    }

    /// f − t M⁻¹ L f at the assembled L and M; held vertices keep their positions.
    fn euler_positions(&mut self, t: f64) -> Result<Vec<[f64; 3]>, McfError> {
        let n = self.inner.mesh.n_vertices();
        let mut next = self.inner.positions.clone();
        let mut f = vec![0.0; n];
        for c in 0..3 {
            for i in 0..n {
                f[i] = self.inner.positions[i][c];
            }
            apply_laplacian(&self.inner, &f, &mut self.lap_x);
            for i in 0..n {
                if !self.inner.held[i] {
                    next[i][c] = f[i] - t * self.lap_x[i] / self.inner.weights.mass[i];
                }
            }
        }
        for (i, q) in next.iter().enumerate() {
            if !q.iter().all(|v| v.is_finite() && v.abs() <= geometry::MAX_COORD) {
                return Err(McfError::NonFinite { vertex: i });
            }
        }
        Ok(next)
    }

    /// Power iteration on M⁻¹L over the free vertices, warm-started from `self.power` (a seeded
    /// random vector the first time); returns (Rayleigh quotient, iterations).
    fn power_iteration(&mut self, max_iter: usize) -> (f64, usize) {
        let n = self.inner.mesh.n_vertices();
        if self.power.len() != n {
            let mut rng = XorShift64::new(0x9E37_79B9);
            self.power = (0..n).map(|_| rng.symmetric()).collect();
        }
        let (held, mass) = (&self.inner.held, &self.inner.weights.mass);
        let mut x = std::mem::take(&mut self.power);
        for i in 0..n {
            if held[i] {
                x[i] = 0.0;
            }
        }
        if m_normalize(&mut x, mass, held) == 0.0 {
            x.iter_mut().enumerate().for_each(|(i, v)| *v = if held[i] { 0.0 } else { 1.0 + (i % 2) as f64 });
            m_normalize(&mut x, mass, held);
        }
        let mut lambda = 0.0;
        let mut iterations = 0;
        for it in 1..=max_iter.max(1) {
            iterations = it;
            apply_laplacian(&self.inner, &x, &mut self.lap_x);
            let rq: f64 = (0..n).filter(|&i| !held[i]).map(|i| x[i] * self.lap_x[i]).sum();
            for i in 0..n {
                x[i] = if held[i] { 0.0 } else { self.lap_x[i] / mass[i] };
            }
            let settled = it > 1 && (rq - lambda).abs() <= POWER_TOLERANCE * rq.abs();
            lambda = rq;
            if m_normalize(&mut x, mass, held) == 0.0 || settled {
                break;
            }
        }
        self.power = x;
        (lambda, iterations)
    }
}

/// y = L x with the L values of the last assembly (full symmetric pattern, CSC).
fn apply_laplacian(flow: &ImplicitMcf, x: &[f64], y: &mut Vec<f64>) {
    let (cp, ri) = (&flow.pattern.col_ptr, &flow.pattern.row_idx);
    let lap = flow.current_laplacian();
    y.clear();
    y.resize(x.len(), 0.0);
    for j in 0..x.len() {
        let xj = x[j];
        if xj == 0.0 {
            continue;
        }
        for idx in cp[j]..cp[j + 1] {
            y[ri[idx]] += lap[idx] * xj;
        }
    }
}

/// x ← x / ‖x‖_M over the free vertices; returns the norm before (0: left as it was).
fn m_normalize(x: &mut [f64], mass: &[f64], held: &[bool]) -> f64 {
    let s: f64 = (0..x.len()).filter(|&i| !held[i]).map(|i| mass[i] * x[i] * x[i]).sum::<f64>().sqrt();
    if s > 0.0 && s.is_finite() {
        x.iter_mut().for_each(|v| *v /= s);
        s
    } else {
        0.0
    }
}

fn report(b: McfStepReport, fraction: f64, t_max: f64, lambda_max: f64, power_iterations: usize) -> ExplicitStepReport {
    ExplicitStepReport {
        step: b.step,
        fraction,
        t: b.t,
        t_over_h2: b.step_ratio,
        t_max,
        lambda_max,
        power_iterations,
        volume: b.volume,
        area: b.area,
        willmore: None,
        normalization_applied: b.normalization_applied,
        warning: b.warning,
        max_displacement: b.max_displacement,
        slivers: b.slivers,
        turned_over: b.turned_over,
        quality_warning: b.quality_warning,
    }
}

impl SurfaceStepper for ExplicitMcf {
    /// `dt` is the fraction of t_max (module docs).
    fn step_marked(&mut self, dt: f64, mark: &mut dyn FnMut(&'static str)) -> Result<Value, KernelError> {
        let mut r = self.step(dt).map_err(|e| e.kernel_error())?;
        mark("stepped");
        r.willmore = Some(self.inner.willmore_energy());
        Ok(serde_json::to_value(&r).expect("reports serialise"))
    }
    fn state(&self) -> Value {
        SurfaceStepper::state(&self.inner)
    }
    fn positions(&self) -> &[[f64; 3]] {
        self.inner.positions()
    }
    fn reset(&mut self) {
        self.inner.reset();
    }
    /// 1: the step is a fraction of the stable limit, scale-free already.
    fn time_unit(&self) -> f64 {
        1.0
    }
    fn field(&self, field: SurfaceField) -> Option<Vec<f64>> {
        SurfaceStepper::field(&self.inner, field)
    }
}
