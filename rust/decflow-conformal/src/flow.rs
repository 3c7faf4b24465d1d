//! The conformal Willmore flow stepper (docs/conformal.md#conformal-step; any genus, handles: [`crate::periods`]):
//! state, set-up and the step; the transformation itself is in `transform.rs`.
//!
//! One step at the current surface f:
//! 1. **curvature** — H (signed, docs/quantities.md#mean-curvature), area-weighted unit normals N,
//!    barycentric A (cached from the end of the previous step); ρ = τ·P(−2H) with P the
//!    A-orthogonal projection off {1, N_x, N_y, N_z} ([`crate::direction`], docs/conformal.md#conformal-step, docs/conformal.md#conformal-constraints);
//! 2. **assemble** — E(ρ) per face and corner pair ([`crate::dirac`], docs/conformal.md#conformal-dirac);
//! 3. **factor** — by default the scalar part S of K = E + σM_V ([`crate::lobpcg`]); with the
//!    direct methods, or when LOBPCG does not converge, K itself (sparse Cholesky, symbolic
//!    analysis reused, docs/conformal.md#conformal-dirac);
//! 4. **eigen** — LOBPCG preconditioned by S ([`crate::lobpcg`]), or shifted inverse
//!    iteration, Krylov-accelerated ([`crate::eigen`], docs/conformal.md#conformal-eigen);
//! 5. **edges** — transformed edges ẽ ([`crate::edges`], docs/conformal.md#conformal-edges);
//! 6. **poisson** — (−C) f̃ = ∇·ẽ with the current cotan weights ([`crate::poisson`], docs/conformal.md#conformal-edges);
//! 7. **normalize** — centroid to the origin, area back to A0, rotation onto the previous
//!    step ([`crate::normalize`], docs/conformal.md#conformal-dirac, docs/conformal.md#conformal-normalization);
//! 8. **check** — guards (non-finite positions, collapsed faces, inverted faces, W increase;
//!    the eigen residual is checked after step 4), then H, N, A and W of
//!    the new surface and the distortion relative to the **input** ([`crate::distortion`]).
//!
//! A failed step returns [`ConformalError::StepFailed`] and leaves the mesh as it was.
//!
//! **Inverted face** (guard): a face f whose new normal ñ_f points against the normal the
//! spin transformation prescribes, i.e. ñ_f · R(λ̄_f n_f λ_f) ≤ 0 with n_f the previous
//! step's normal, λ_f = λ_i + λ_j + λ_k and R the global alignment rotation. A large step
//! may legitimately turn a face by more than 90° (spot's ears at τ = 0.5), so the
//! comparison is with the locally rotated previous normal, not with the previous normal.

use crate::direction::{willmore_rho, willmore_rho_with};
use crate::distortion::mean_max;
use crate::error::{ConformalError, StepFailure};
use crate::options::ConformalOptions;
use crate::pattern::VertexPattern;
use crate::periods::{handle_cycles, period_constraints, Cycle, PeriodSystem};
use crate::poisson::PoissonSolver;
use crate::report::{ConformalState, ConformalStepReport, Phase};
use crate::topology::check_supported;
use decflow_core::{Coded, KernelError, SurfaceField, SurfaceStepper};
use decflow_dec::geometry::{self, MeshGeometry};
use decflow_dec::vec3::triangle_cross;
use decflow_dec::{TriangleMesh, VertexFlags};
use decflow_solve::{CholeskySolver, CholeskyStats, SolveError};
use nalgebra_sparse::CscMatrix;
use serde_json::Value;

/// Conformal curvature flow (Crane, Pinkall, Schröder 2013) of a closed triangle mesh of any
/// genus by discrete spin transformations (module docs; docs/conformal.md#conformal-step).
pub struct ConformalFlow {
    pub(crate) mesh: TriangleMesh,
    pub(crate) input: Vec<[f64; 3]>,
    pub(crate) positions: Vec<[f64; 3]>,
    pub(crate) options: ConformalOptions,
    pub(crate) pattern: VertexPattern,
    pub(crate) k: CscMatrix<f64>,
    pub(crate) diag_pos: Vec<[usize; 4]>,
    pub(crate) eig: CholeskySolver,
    /// S + σ_T M (the scalar part of K, [`crate::lobpcg`]) and its factorisation.
    pub(crate) s: CscMatrix<f64>,
    pub(crate) prec: CholeskySolver,
    /// Steps whose LOBPCG did not converge and fell back to the factorisation of K.
    pub(crate) fallbacks: usize,
    /// Steps refused on LOBPCG's coarse iterate ([`crate::screening`]).
    pub(crate) screened_refusals: usize,
    /// The 2g handle cycles (genus ≥ 1) and the period system E₀ + σM ([`crate::periods`]).
    cycles: Vec<Cycle>,
    period: Option<PeriodSystem>,
    /// The period-constraint functions at the current positions, kept for the retries of a
    /// refused step (they do not depend on τ); cleared when the positions or options change.
    pub(crate) period_basis: Option<Vec<Vec<f64>>>,
    pub(crate) poisson: PoissonSolver,
    pub(crate) flags: VertexFlags,
    pub(crate) a0: f64,
    pub(crate) h: Vec<f64>,
    pub(crate) area: Vec<f64>,
    pub(crate) normals: Vec<[f64; 3]>,
    pub(crate) willmore: f64,
    pub(crate) fnormals: Vec<[f64; 3]>,
    pub(crate) distortion: Vec<f64>,
    pub(crate) steps: usize,
    pub(crate) et: Vec<[f64; 3]>,
    pub(crate) newp: Vec<[f64; 3]>,
}

/// Surface state used by the flow: (H, A, N, W) from the geometry layer.
pub(crate) fn evaluate(mesh: &TriangleMesh, p: &[[f64; 3]]) -> (Vec<f64>, Vec<f64>, Vec<[f64; 3]>, f64) {
    let g = MeshGeometry::new(mesh, p).expect("positions validated");
    let h = g.require_mean_curvature().to_vec();
    let a = g.require_cotan().mass.clone();
    let n = g.require_vertex_normals().to_vec();
    // W = Σ_i H_i² A_i
    let w = h.iter().zip(&a).map(|(h, a)| h * h * a).sum();
    (h, a, n, w)
}

/// Unnormalised face normals (f_j − f_i) × (f_k − f_i) (length 2A_f).
pub(crate) fn face_cross(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Vec<[f64; 3]> {
    mesh.faces().iter().map(|f| triangle_cross(p[f[0] as usize], p[f[1] as usize], p[f[2] as usize])).collect()
}

impl ConformalFlow {
    /// Prepares the flow of `mesh` at `positions`: checks the topology
    /// ([`check_supported`]), builds the fixed sparsity patterns and the state (H, N, A, W).
    /// No factorisation yet. Vertices in no face are allowed and never move.
    ///
    /// Errors: [`ConformalError::UnsupportedTopology`] (boundary, non-manifold, several
    /// components, inconsistent orientation), [`ConformalError::DegenerateInput`],
    /// [`ConformalError::Geometry`], [`ConformalError::InvalidOption`].
    pub fn new(
        mesh: TriangleMesh,
        positions: Vec<[f64; 3]>,
        options: ConformalOptions,
    ) -> Result<Self, ConformalError> {
        options.validate().map_err(ConformalError::InvalidOption)?;
        check_supported(&mesh, &positions)?;
        let cycles = handle_cycles(&mesh);
        let n = mesh.n_vertices();
        let flags = mesh.vertex_flags();
        let pattern = VertexPattern::new(&mesh);
        let k = pattern.try_block_matrix().ok_or(ConformalError::TooLarge { bytes: pattern.block_matrix_bytes() })?;
        let s = pattern.scalar_matrix(vec![0.0; pattern.nnz()]);
        let period = if cycles.is_empty() {
            None
        } else {
            Some(PeriodSystem::new(&pattern).ok_or(ConformalError::TooLarge { bytes: pattern.block_matrix_bytes() })?)
        };
        let diag_pos = (0..n)
            .map(|i| {
                let (base, stride) = pattern.block_offset(pattern.pairs.diag[i], i);
                [base, base + stride + 1, base + 2 * stride + 2, base + 3 * stride + 3]
            })
            .collect();
        let pinned = flags.referenced.iter().position(|&r| r).unwrap_or(0);
        let poisson = PoissonSolver::new(&pattern, pinned, &flags.referenced);
        let a0 = geometry::total_area(&mesh, &positions)?;
        let (h, area, normals, willmore) = evaluate(&mesh, &positions);
        let fnormals = face_cross(&mesh, &positions);
        let distortion = vec![1.0; mesh.n_faces()];
        Ok(ConformalFlow {
            input: positions.clone(),
            positions,
            options,
            pattern,
            k,
            diag_pos,
            eig: CholeskySolver::new(),
            s,
            prec: CholeskySolver::new(),
            fallbacks: 0,
            screened_refusals: 0,
            period,
            period_basis: None,
            cycles,
            poisson,
            flags,
            a0,
            h,
            area,
            normals,
            willmore,
            fnormals,
            distortion,
            steps: 0,
            et: Vec::new(),
            newp: Vec::new(),
            mesh,
        })
    }

    /// The connectivity.
    pub fn mesh(&self) -> &TriangleMesh {
        &self.mesh
    }
    /// Current positions (the last good mesh).
    pub fn positions(&self) -> &[[f64; 3]] {
        &self.positions
    }
    /// The input positions.
    pub fn input_positions(&self) -> &[[f64; 3]] {
        &self.input
    }
    /// Willmore energy W = Σ H_i² A_i of the current state (docs/quantities.md#willmore-energy).
    pub fn willmore(&self) -> f64 {
        self.willmore
    }
    /// Signed mean curvature H per vertex of the current state (sphere: 1/r > 0).
    pub fn mean_curvature(&self) -> &[f64] {
        &self.h
    }
    /// Barycentric vertex areas of the current state.
    pub fn vertex_areas(&self) -> &[f64] {
        &self.area
    }
    /// Area-weighted unit vertex normals of the current state.
    pub fn vertex_normals(&self) -> &[[f64; 3]] {
        &self.normals
    }
    /// Per-face QC distortion σ_max/σ_min of the current state relative to the input (for
    /// colouring; all 1 before the first step).
    pub fn face_distortion(&self) -> &[f64] {
        &self.distortion
    }
    /// Steps taken since construction / reset.
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// Total area the normalisation restores (the input's).
    pub fn target_area(&self) -> f64 {
        self.a0
    }
    /// The options.
    pub fn options(&self) -> &ConformalOptions {
        &self.options
    }
    /// Replaces the options (e.g. to change guards between steps).
    ///
    /// Errors: [`ConformalError::InvalidOption`].
    pub fn set_options(&mut self, options: ConformalOptions) -> Result<(), ConformalError> {
        options.validate().map_err(ConformalError::InvalidOption)?;
        self.options = options;
        self.period_basis = None;
        Ok(())
    }
    /// Steps whose preconditioned eigensolver did not converge and fell back to factoring
    /// K = E + σM_V ([`crate::EigenMethod::Preconditioned`]).
    pub fn fallbacks(&self) -> usize {
        self.fallbacks
    }

    /// Steps refused on LOBPCG's coarse iterate, before the eigensolve converged
    /// ([`crate::screening`], docs/conformal.md#conformal-screening).
    pub fn screened_refusals(&self) -> usize {
        self.screened_refusals
    }

    /// Statistics of the factored preconditioner S + σ_T M ([`crate::lobpcg`]).
    pub fn preconditioner_stats(&self) -> CholeskyStats {
        self.prec.stats()
    }

    /// Statistics of the Dirac Cholesky (analyses, factorisations, solves).
    pub fn eigen_solver_stats(&self) -> CholeskyStats {
        self.eig.stats()
    }
    /// Statistics of the Poisson Cholesky.
    pub fn poisson_solver_stats(&self) -> CholeskyStats {
        self.poisson.cholesky().stats()
    }

    /// Back to the input positions (keeps the symbolic analyses).
    pub fn reset(&mut self) {
        self.positions = self.input.clone();
        self.period_basis = None;
        let (h, area, normals, w) = evaluate(&self.mesh, &self.positions);
        (self.h, self.area, self.normals, self.willmore) = (h, area, normals, w);
        self.fnormals = face_cross(&self.mesh, &self.positions);
        self.distortion.iter_mut().for_each(|d| *d = 1.0);
        self.steps = 0;
    }

    /// The curvature change ρ = τ·P(−2H) with P the projection off {1, N} (docs/conformal.md#conformal-step
    /// steps 1–4): what the next [`Self::step`] uses on genus 0. On a surface with handles the
    /// step also projects off the period conditions ([`crate::periods`]), which need a solve.
    pub fn willmore_rho(&self, tau: f64) -> Vec<f64> {
        willmore_rho(&self.h, &self.normals, &self.area, tau, self.options.constraints.projects_basis())
    }

    /// The 6g period-constraint functions at the current positions (genus ≥ 1; empty for
    /// genus 0), [`crate::periods`]; computed once per state, so a refused step's retries with a
    /// smaller τ do not solve for them again.
    fn require_period_basis(&mut self) -> Result<(), SolveError> {
        if self.period_basis.is_none() {
            self.period_basis = Some(self.solve_period_basis()?);
        }
        Ok(())
    }

    /// The period functions, solved ([`Self::require_period_basis`] keeps them).
    fn solve_period_basis(&mut self) -> Result<Vec<Vec<f64>>, SolveError> {
        let direct = self.options.eigen.method != crate::EigenMethod::Preconditioned;
        match self.period.as_mut() {
            Some(sys) if self.options.constraints.keeps_periods() => period_constraints(
                &self.mesh,
                &self.positions,
                &self.pattern,
                &self.diag_pos,
                &self.cycles,
                &self.area,
                sys,
                direct,
            ),
            _ => Ok(Vec::new()),
        }
    }

    /// PCG iterations of the last period solve (0 on genus 0 or when it was direct) and the
    /// number of factorisations of E₀ so far ([`crate::periods`]).
    pub fn period_solver_stats(&self) -> (usize, usize) {
        self.period.as_ref().map_or((0, 0), |s| (s.last_iterations, s.factorizations))
    }

    /// Period solves so far: one per state the flow stepped from (a refused step's retries reuse
    /// the functions, [`Self::require_period_basis`]); 0 on genus 0.
    pub fn period_solves(&self) -> usize {
        self.period.as_ref().map_or(0, |s| s.solves)
    }

    /// Number of handle cycles (2g) whose periods the flow constrains.
    pub fn handle_cycles(&self) -> usize {
        self.cycles.len()
    }

    /// One conformal Willmore step of size τ (docs/conformal.md#conformal-step; τ ≈ 0.5 works best, τ < 1).
    ///
    /// Errors: [`ConformalError::InvalidStep`], [`ConformalError::StepFailed`] (mesh kept).
    pub fn step(&mut self, tau: f64) -> Result<ConformalStepReport, ConformalError> {
        self.step_with_marks(tau, &mut |_| {})
    }

    /// [`Self::step`] calling `mark` after each [`Phase`].
    ///
    /// Errors: as [`Self::step`].
    pub fn step_with_marks(
        &mut self,
        tau: f64,
        mark: &mut dyn FnMut(Phase),
    ) -> Result<ConformalStepReport, ConformalError> {
        if !tau.is_finite() {
            return Err(ConformalError::InvalidStep(format!("τ = {tau} is not finite")));
        }
        self.require_period_basis().map_err(|error| ConformalError::StepFailed { tau: Some(tau), failure: StepFailure::Solver { phase: "curvature", error } })?;
        let extra = self.period_basis.as_deref().unwrap_or_default();
        let rho = willmore_rho_with(&self.h, &self.normals, &self.area, tau, self.options.constraints.projects_basis(), extra);
        mark(Phase::Curvature);
        self.transform(rho, Some(tau), mark)
    }

    /// One spin transformation with an explicit vertex curvature change ρ (docs/conformal.md#conformal-step;
    /// no projection), with the same normalisation and guards as a step. ρ = 0 reproduces
    /// the input up to a similarity.
    ///
    /// Errors: [`ConformalError::InvalidStep`] (wrong length, non-finite),
    /// [`ConformalError::StepFailed`].
    pub fn spin_transform(&mut self, rho: &[f64]) -> Result<ConformalStepReport, ConformalError> {
        if rho.len() != self.mesh.n_vertices() {
            return Err(ConformalError::InvalidStep(format!(
                "ρ has {} values for {} vertices",
                rho.len(),
                self.mesh.n_vertices()
            )));
        }
        if rho.iter().any(|r| !r.is_finite()) {
            return Err(ConformalError::InvalidStep("ρ has a non-finite value".into()));
        }
        let mut m = |_| {};
        m(Phase::Curvature);
        self.transform(rho.to_vec(), None, &mut m)
    }

    /// The state between steps.
    pub fn state(&self) -> ConformalState {
        let (qc_mean, qc_max) = mean_max(&self.distortion);
        ConformalState {
            step: self.steps,
            willmore: self.willmore,
            area: self.area.iter().sum(),
            volume: geometry::enclosed_volume_of(&self.mesh, &self.positions),
            qc_mean,
            qc_max,
            handle_cycles: self.cycles.len(),
        }
    }

    /// The face distortion averaged onto the vertices, minus 1 (0 before the first step), for
    /// colouring.
    pub fn vertex_distortion(&self) -> Vec<f64> {
        let n = self.mesh.n_vertices();
        let (mut sum, mut count) = (vec![0.0; n], vec![0usize; n]);
        for (f, &q) in self.mesh.faces().iter().zip(&self.distortion) {
            for &v in f {
                sum[v as usize] += q;
                count[v as usize] += 1;
            }
        }
        sum.iter().zip(&count).map(|(s, &c)| if c > 0 { s / c as f64 - 1.0 } else { 0.0 }).collect()
    }
}

fn to_value<T: serde::Serialize>(v: &T) -> Value {
    serde_json::to_value(v).expect("reports serialise")
}

impl SurfaceStepper for ConformalFlow {
    fn step_marked(&mut self, dt: f64, mark: &mut dyn FnMut(&'static str)) -> Result<Value, KernelError> {
        let r = self.step_with_marks(dt, &mut |p| mark(p.name())).map_err(|e| e.kernel_error())?;
        Ok(to_value(&r))
    }
    fn state(&self) -> Value {
        to_value(&ConformalFlow::state(self))
    }
    fn positions(&self) -> &[[f64; 3]] {
        &self.positions
    }
    fn reset(&mut self) {
        ConformalFlow::reset(self)
    }
    fn time_unit(&self) -> f64 {
        1.0
    }
    fn field(&self, field: SurfaceField) -> Option<Vec<f64>> {
        Some(match field {
            SurfaceField::MeanCurvature => self.h.clone(),
            SurfaceField::Displacement => {
                self.positions.iter().zip(&self.input).map(|(p, q)| decflow_dec::vec3::distance(*p, *q)).collect()
            }
            SurfaceField::Distortion => self.vertex_distortion(),
        })
    }
}
