//! The conformal Willmore flow stepper (flows-spec §4.3; any genus, handles: [`crate::periods`]).
//!
//! One step at the current surface f:
//! 1. **curvature** — H (signed, flows-spec §0.2), area-weighted unit normals N,
//!    barycentric A (cached from the end of the previous step); ρ = τ·P(−2H) with P the
//!    A-orthogonal projection off {1, N_x, N_y, N_z} ([`crate::direction`], §4.3–4.4);
//! 2. **assemble** — E(ρ) per face and corner pair ([`crate::dirac`], §4.2);
//! 3. **factor** — by default the scalar part S of K = E + σM_V ([`crate::lobpcg`]); with the
//!    direct methods, or when LOBPCG does not converge, K itself (sparse Cholesky, symbolic
//!    analysis reused, §4.2);
//! 4. **eigen** — LOBPCG preconditioned by S ([`crate::lobpcg`]), or shifted inverse
//!    iteration, Krylov-accelerated ([`crate::eigen`], §4.2);
//! 5. **edges** — transformed edges ẽ ([`crate::edges`], §4.2);
//! 6. **poisson** — (−C) f̃ = ∇·ẽ with the current cotan weights ([`crate::poisson`], §4.2);
//! 7. **normalize** — centroid to the origin, area back to A0, rotation onto the previous
//!    step ([`crate::normalize`], §4.2, §4.7);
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

use crate::dirac::{assemble_dirac, cross, dot, norm, sub};
use crate::direction::{willmore_rho, willmore_rho_with};
use crate::distortion::{angle_change_deg, face_distortion, mean_max};
use crate::edges::transformed_edges;
use crate::eigen::{add_mass_shift, smallest_eigenpair, EigenMethod, EigenOptions};
use crate::error::{ConformalError, StepFailure, TopologyIssue};
use crate::lobpcg::{lobpcg, scalar_part, QuaternionMatrix};
use crate::normalize::{best_rotation, weighted_centroid};
use crate::options::ConformalOptions;
use crate::pattern::VertexPattern;
use crate::periods::{handle_cycles, period_constraints, Cycle};
use crate::poisson::PoissonSolver;
use crate::quaternion::Quaternion;
use decflow_dec::diagnostics::diagnose;
use decflow_dec::geometry;
use decflow_dec::TriangleMesh;
use decflow_flows::solve::CholeskyStats;
use decflow_flows::{CholeskySolver, SolveError};
use nalgebra::Vector3;
use nalgebra_sparse::CscMatrix;

/// Phase boundaries reported to the callback of [`ConformalFlow::step_with_marks`], each
/// right after the phase finished (the crate reads no clock; time them on the caller's side).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// ρ = τ·P(−2H) computed (H, N, A were cached by the previous step's check).
    Curvature,
    /// E(ρ) assembled.
    Assemble,
    /// K = E + σM_V factored (symbolic analysis on the first step only).
    Factor,
    /// Inverse iteration done.
    Eigen,
    /// Transformed edges computed.
    Edges,
    /// Cotan Poisson system assembled, factored and solved.
    Poisson,
    /// Centroid, area and rotation normalised.
    Normalize,
    /// Guards, curvature/Willmore of the new surface and distortion done; step committed.
    Check,
}

impl Phase {
    /// All phases in order.
    pub const ALL: [Phase; 8] = [
        Phase::Curvature,
        Phase::Assemble,
        Phase::Factor,
        Phase::Eigen,
        Phase::Edges,
        Phase::Poisson,
        Phase::Normalize,
        Phase::Check,
    ];
    /// Lower-case name ("curvature", "assemble", …) for JSON.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Curvature => "curvature",
            Phase::Assemble => "assemble",
            Phase::Factor => "factor",
            Phase::Eigen => "eigen",
            Phase::Edges => "edges",
            Phase::Poisson => "poisson",
            Phase::Normalize => "normalize",
            Phase::Check => "check",
        }
    }
}

/// What one successful step did.
#[derive(Clone, Debug, PartialEq)]
pub struct ConformalStepReport {
    /// 1-based step number since construction / [`ConformalFlow::reset`].
    pub step: usize,
    /// τ of the step (`None` for [`ConformalFlow::spin_transform`] with an explicit ρ).
    pub tau: Option<f64>,
    /// W = Σ H_i² A_i before the step.
    pub willmore_before: f64,
    /// W after the step.
    pub willmore: f64,
    /// Smallest eigenvalue γ of E λ = γ M_V λ (mesh units; a measure of non-integrability).
    pub eigenvalue: f64,
    /// Relative residual ‖Eλ − γMλ‖/‖Mλ‖ in unit-sphere units ([`crate::eigen`]).
    pub eigen_residual: f64,
    /// Iterations of the method that produced λ (LOBPCG iterations, or inverse iterations).
    pub eigen_iterations: usize,
    /// The method that produced λ: [`EigenMethod::Preconditioned`], or the direct one
    /// (after a preconditioned run that did not converge, see [`ConformalFlow::fallbacks`]).
    pub eigen_method: EigenMethod,
    /// Shift ε actually used (raised ×1000 if the first Cholesky failed).
    pub shift_epsilon: f64,
    /// Mean |f̃_j − f̃_i − ẽ_ij| / |ẽ_ij| after the Poisson solve.
    pub poisson_misfit: f64,
    /// Mean per-face QC distortion σ_max/σ_min relative to the input.
    pub qc_mean: f64,
    /// Max per-face QC distortion relative to the input.
    pub qc_max: f64,
    /// Mean |corner-angle change| vs the input, degrees.
    pub angle_change_mean_deg: f64,
    /// Max |corner-angle change| vs the input, degrees.
    pub angle_change_max_deg: f64,
    /// Total area after the step.
    pub area: f64,
    /// Largest vertex displacement of the step (after normalisation).
    pub max_displacement: f64,
    /// The factorisation of this step (of S for the preconditioned eigensolver, of K for the
    /// direct one) reused the stored symbolic analysis.
    pub symbolic_reused: bool,
}

/// Conformal curvature flow (Crane, Pinkall, Schröder 2013) of a closed triangle mesh of any
/// genus by discrete spin transformations (module docs; flows-spec §4).
pub struct ConformalFlow {
    mesh: TriangleMesh,
    input: Vec<[f64; 3]>,
    positions: Vec<[f64; 3]>,
    options: ConformalOptions,
    pattern: VertexPattern,
    k: CscMatrix<f64>,
    diag_pos: Vec<[usize; 4]>,
    eig: CholeskySolver,
    /// S + σ_T M (the scalar part of K, [`crate::lobpcg`]) and its factorisation.
    s: CscMatrix<f64>,
    prec: CholeskySolver,
    /// Steps whose LOBPCG did not converge and fell back to the factorisation of K.
    fallbacks: usize,
    /// The 2g handle cycles (genus ≥ 1), E₀ + σM and its factorisation ([`crate::periods`]).
    cycles: Vec<Cycle>,
    period_k: Option<CscMatrix<f64>>,
    period_solver: CholeskySolver,
    poisson: PoissonSolver,
    referenced: Vec<bool>,
    a0: f64,
    h: Vec<f64>,
    area: Vec<f64>,
    normals: Vec<[f64; 3]>,
    willmore: f64,
    fnormals: Vec<[f64; 3]>,
    distortion: Vec<f64>,
    steps: usize,
    et: Vec<[f64; 3]>,
    newp: Vec<[f64; 3]>,
}

/// Surface state used by the flow: (H, A, N, W).
fn evaluate(mesh: &TriangleMesh, p: &[[f64; 3]]) -> (Vec<f64>, Vec<f64>, Vec<[f64; 3]>, f64) {
    let (h, a) = decflow_flows::mcf::mean_curvature_and_area(mesh, p).expect("positions validated");
    let n = geometry::vertex_normals(mesh, p).expect("positions validated");
    // flows-spec §0.2: W = Σ_i H_i² A_i
    let w = h.iter().zip(&a).map(|(h, a)| h * h * a).sum();
    (h, a, n, w)
}

/// Unnormalised face normals (f_j − f_i) × (f_k − f_i) (length 2A_f).
fn face_cross(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Vec<[f64; 3]> {
    mesh.faces()
        .iter()
        .map(|f| {
            let (a, b, c) = (p[f[0] as usize], p[f[1] as usize], p[f[2] as usize]);
            cross(sub(b, a), sub(c, a))
        })
        .collect()
}

/// Checks that `mesh` is a closed, connected, consistently oriented manifold without
/// degenerate faces (any genus: handles get the period constraints, [`crate::periods`]).
///
/// Errors: [`ConformalError::UnsupportedTopology`], [`ConformalError::DegenerateInput`],
/// [`ConformalError::Geometry`].
pub fn check_supported(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<(), ConformalError> {
    geometry::validate(mesh, positions)?;
    if mesh.n_faces() == 0 {
        return Err(ConformalError::UnsupportedTopology(TopologyIssue::Empty));
    }
    let info = diagnose(mesh, Some(positions));
    if !info.degenerate_faces.is_empty() {
        return Err(ConformalError::DegenerateInput { faces: info.degenerate_faces.len() });
    }
    if !info.manifold {
        return Err(ConformalError::UnsupportedTopology(TopologyIssue::NonManifold {
            edges: info.non_manifold_edges.len(),
            vertices: info.non_manifold_vertices.len(),
        }));
    }
    if !info.closed {
        return Err(ConformalError::UnsupportedTopology(TopologyIssue::Boundary { loops: info.boundary_loops.len() }));
    }
    if !info.consistently_oriented {
        return Err(ConformalError::UnsupportedTopology(TopologyIssue::Inconsistent));
    }
    if info.components.len() != 1 {
        return Err(ConformalError::UnsupportedTopology(TopologyIssue::Components(info.components.len())));
    }
    match info.genus {
        Some(g) if g >= 0 => Ok(()),
        Some(g) => Err(ConformalError::UnsupportedTopology(TopologyIssue::Genus(g))),
        None => Err(ConformalError::UnsupportedTopology(TopologyIssue::NonManifold { edges: 0, vertices: 0 })),
    }
}

impl ConformalFlow {
    /// Prepares the flow of `mesh` at `positions`: checks the topology
    /// ([`check_supported`]), builds the fixed sparsity patterns and the state (H, N, A, W).
    /// No factorisation yet. Vertices in no face are allowed and never move.
    ///
    /// Errors: [`ConformalError::UnsupportedTopology`] (boundary, non-manifold, several
    /// components, inconsistent orientation; genus ≥ 1 with `project_constraints` off), [`ConformalError::DegenerateInput`],
    /// [`ConformalError::Geometry`], [`ConformalError::InvalidOption`].
    pub fn new(
        mesh: TriangleMesh,
        positions: Vec<[f64; 3]>,
        options: ConformalOptions,
    ) -> Result<Self, ConformalError> {
        options.validate().map_err(ConformalError::InvalidOption)?;
        check_supported(&mesh, &positions)?;
        let cycles = handle_cycles(&mesh);
        if !cycles.is_empty() && !options.project_constraints {
            return Err(ConformalError::UnsupportedTopology(TopologyIssue::Genus(cycles.len() as i64 / 2)));
        }
        let n = mesh.n_vertices();
        let mut referenced = vec![false; n];
        for f in mesh.faces() {
            for &v in f {
                referenced[v as usize] = true;
            }
        }
        let pattern = VertexPattern::new(&mesh);
        let k = pattern.try_block_matrix().ok_or(ConformalError::TooLarge { bytes: pattern.block_matrix_bytes() })?;
        let s = pattern.scalar_matrix(vec![0.0; pattern.nnz()]);
        let period_k = if cycles.is_empty() {
            None
        } else {
            Some(pattern.try_block_matrix().ok_or(ConformalError::TooLarge { bytes: pattern.block_matrix_bytes() })?)
        };
        let diag_pos = (0..n)
            .map(|i| {
                let (base, stride) = pattern.block_offset(pattern.diag[i], i);
                [base, base + stride + 1, base + 2 * stride + 2, base + 3 * stride + 3]
            })
            .collect();
        let pinned = referenced.iter().position(|&r| r).unwrap_or(0);
        let poisson = PoissonSolver::new(&pattern, pinned, &referenced);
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
            period_k,
            cycles,
            period_solver: CholeskySolver::new(),
            poisson,
            referenced,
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
    /// Willmore energy W = Σ H_i² A_i of the current state (flows-spec §0.2).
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
        if !self.cycles.is_empty() && !options.project_constraints {
            return Err(ConformalError::InvalidOption("a surface with handles needs project_constraints"));
        }
        self.options = options;
        Ok(())
    }
    /// Steps whose preconditioned eigensolver did not converge and fell back to factoring
    /// K = E + σM_V ([`crate::EigenMethod::Preconditioned`]).
    pub fn fallbacks(&self) -> usize {
        self.fallbacks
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
        let (h, area, normals, w) = evaluate(&self.mesh, &self.positions);
        (self.h, self.area, self.normals, self.willmore) = (h, area, normals, w);
        self.fnormals = face_cross(&self.mesh, &self.positions);
        self.distortion.iter_mut().for_each(|d| *d = 1.0);
        self.steps = 0;
    }

    /// The curvature change ρ = τ·P(−2H) with P the projection off {1, N} (flows-spec §4.3
    /// steps 1–4): what the next [`Self::step`] uses on genus 0. On a surface with handles the
    /// step also projects off the period conditions ([`crate::periods`]), which need a solve.
    pub fn willmore_rho(&self, tau: f64) -> Vec<f64> {
        willmore_rho(&self.h, &self.normals, &self.area, tau, self.options.project_constraints)
    }

    /// The 6g period-constraint functions at the current positions (genus ≥ 1; empty for
    /// genus 0), [`crate::periods`].
    fn period_basis(&mut self) -> Result<Vec<Vec<f64>>, SolveError> {
        match self.period_k.as_mut() {
            Some(k0) if self.options.project_constraints && self.options.handle_constraints => period_constraints(
                &self.mesh,
                &self.positions,
                &self.pattern,
                &self.diag_pos,
                &self.cycles,
                &self.area,
                k0,
                &mut self.period_solver,
            ),
            _ => Ok(Vec::new()),
        }
    }

    /// Number of handle cycles (2g) whose periods the flow constrains.
    pub fn handle_cycles(&self) -> usize {
        self.cycles.len()
    }

    /// One conformal Willmore step of size τ (flows-spec §4.3; τ ≈ 0.5 works best, τ < 1).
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
        let extra = self
            .period_basis()
            .map_err(|error| Self::fail(Some(tau), StepFailure::Solver { phase: "curvature", error }))?;
        let rho = willmore_rho_with(&self.h, &self.normals, &self.area, tau, self.options.project_constraints, &extra);
        mark(Phase::Curvature);
        self.transform(rho, Some(tau), mark)
    }

    /// One spin transformation with an explicit vertex curvature change ρ (flows-spec §4.2;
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

    fn fail(tau: Option<f64>, failure: StepFailure) -> ConformalError {
        ConformalError::StepFailed { tau, failure }
    }

    fn transform(
        &mut self,
        rho: Vec<f64>,
        tau: Option<f64>,
        mark: &mut dyn FnMut(Phase),
    ) -> Result<ConformalStepReport, ConformalError> {
        let n = self.mesh.n_vertices();
        // 2. assemble E(ρ) (flows-spec §4.2)
        assemble_dirac(&self.mesh, &self.positions, &rho, &self.pattern, self.k.values_mut());
        {
            let vals = self.k.values_mut();
            for i in 0..n {
                if !self.referenced[i] {
                    for &p in &self.diag_pos[i] {
                        vals[p] = 1.0;
                    }
                }
            }
        }
        mark(Phase::Assemble);

        // 3. factor K = E + σM_V, σ = ε·mean(diag E)/mean(A) (flows-spec §4.2)
        let (mut dsum, mut asum) = (0.0, 0.0);
        {
            let vals = self.k.values();
            for i in 0..n {
                if self.referenced[i] {
                    dsum += self.diag_pos[i].iter().map(|&p| vals[p]).sum::<f64>() / 4.0;
                    asum += self.area[i];
                }
            }
        }
        let scale = if asum > 0.0 { dsum / asum } else { 1.0 };
        let mut eps = self.options.eigen.shift_epsilon;
        let mut sigma = eps * scale;
        add_mass_shift(&mut self.k, &self.diag_pos, &self.area, sigma);
        let total_area: f64 = self.area.iter().sum();
        let res_scale = total_area / (4.0 * std::f64::consts::PI);
        let opts = self.options.eigen;
        // 3–4 (preconditioned): LOBPCG with the factored scalar part S of K
        // ([`crate::lobpcg`]); K itself is factored only if that does not converge
        let mut found = None;
        let mut prec_reused = false;
        if opts.method == EigenMethod::Preconditioned {
            scalar_part(&self.k, &self.pattern, &self.area, &mut self.s);
            let fail = |error| Self::fail(tau, StepFailure::Solver { phase: "factor", error });
            let before = self.prec.stats().analyses;
            self.prec.factor(&self.s).map_err(fail)?;
            prec_reused = self.prec.stats().analyses == before;
            mark(Phase::Factor);
            let kq = QuaternionMatrix::from_blocks(&self.k, &self.pattern);
            let r = lobpcg(
                &kq,
                sigma,
                &self.area,
                &mut self.prec,
                opts.tolerance,
                opts.preconditioned_max_iterations,
                res_scale,
            )
            .map_err(|error| Self::fail(tau, StepFailure::Solver { phase: "eigen", error }))?;
            if r.residual <= opts.tolerance {
                found = Some(r);
            } else {
                self.fallbacks += 1;
            }
        }
        let symbolic_reused;
        let eigen_method;
        let eig = match found {
            Some(r) => {
                symbolic_reused = prec_reused;
                eigen_method = EigenMethod::Preconditioned;
                r
            }
            None => {
                let analysed_before = self.eig.stats().analyses;
                let mut tries = 0;
                loop {
                    match self.eig.factor(&self.k) {
                        Ok(_) => break,
                        Err(SolveError::NotPositiveDefinite { .. }) if tries < 2 => {
                            tries += 1;
                            let new_sigma = sigma * 1e3;
                            add_mass_shift(&mut self.k, &self.diag_pos, &self.area, new_sigma - sigma);
                            sigma = new_sigma;
                            eps *= 1e3;
                        }
                        Err(error) => return Err(Self::fail(tau, StepFailure::Solver { phase: "factor", error })),
                    }
                }
                symbolic_reused = self.eig.stats().analyses == analysed_before;
                if opts.method != EigenMethod::Preconditioned {
                    mark(Phase::Factor);
                }
                // 4. inverse iteration (flows-spec §4.2)
                let direct = EigenOptions {
                    method: if opts.method == EigenMethod::Power { EigenMethod::Power } else { EigenMethod::Krylov },
                    ..opts
                };
                eigen_method = direct.method;
                smallest_eigenpair(&self.k, sigma, &self.area, &mut self.eig, &direct, res_scale)
                    .map_err(|error| Self::fail(tau, StepFailure::Solver { phase: "eigen", error }))?
            }
        };
        mark(Phase::Eigen);
        if !(eig.residual <= self.options.max_eigen_residual) {
            return Err(Self::fail(
                tau,
                StepFailure::EigenResidual { residual: eig.residual, limit: self.options.max_eigen_residual },
            ));
        }

        // 5. transformed edges (flows-spec §4.2)
        transformed_edges(&self.mesh, &self.positions, &eig.lambda, &mut self.et);
        mark(Phase::Edges);

        // 6. Poisson solve with the current cotan weights (flows-spec §4.2)
        let mut newp = std::mem::take(&mut self.newp);
        let misfit = self
            .poisson
            .solve(&self.mesh, &self.pattern, &self.positions, &self.et, &mut newp)
            .map_err(|error| Self::fail(tau, StepFailure::Solver { phase: "poisson", error }));
        let misfit = match misfit {
            Ok(m) => m,
            Err(e) => {
                self.newp = newp;
                return Err(e);
            }
        };
        for i in 0..n {
            if !self.referenced[i] {
                newp[i] = self.positions[i];
            }
        }
        mark(Phase::Poisson);

        // 7. normalisation (flows-spec §4.2, §4.7)
        if newp.iter().any(|q| q.iter().any(|x| !x.is_finite())) {
            self.newp = newp;
            return Err(Self::fail(tau, StepFailure::NonFinite));
        }
        let mut global_rot = nalgebra::Matrix3::<f64>::identity();
        if self.options.normalize || self.options.align_rotation {
            let fa = geometry::barycentric_vertex_areas(&self.mesh, &newp).expect("finite positions");
            let c = weighted_centroid(&newp, &fa);
            let a: f64 = fa.iter().sum();
            let s = if self.options.normalize && a > 0.0 { (self.a0 / a).sqrt() } else { 1.0 };
            let c = if self.options.normalize { c } else { [0.0; 3] };
            for (q, &r) in newp.iter_mut().zip(&self.referenced) {
                if r {
                    *q = [s * (q[0] - c[0]), s * (q[1] - c[1]), s * (q[2] - c[2])];
                }
            }
            if self.options.align_rotation {
                let w: Vec<f64> = self.area.clone();
                let rot = best_rotation(&newp, &self.positions, &w);
                global_rot = rot;
                let c = weighted_centroid(&newp, &fa);
                for (q, &r) in newp.iter_mut().zip(&self.referenced) {
                    if r {
                        let v = rot * Vector3::new(q[0] - c[0], q[1] - c[1], q[2] - c[2]);
                        *q = [c[0] + v[0], c[1] + v[1], c[2] + v[2]];
                    }
                }
            }
        }
        mark(Phase::Normalize);

        // 8. guards and the new state
        let fn_new = face_cross(&self.mesh, &newp);
        let mean_2a: f64 = fn_new.iter().map(|v| norm(*v)).sum::<f64>() / fn_new.len().max(1) as f64;
        let mut degenerate = 0usize;
        let (mut flipped, mut first) = (0usize, usize::MAX);
        for (fi, (a, b)) in self.fnormals.iter().zip(&fn_new).enumerate() {
            if !(norm(*b) > 1e-12 * mean_2a) {
                degenerate += 1;
            } else if self.options.check_inversions {
                // the spin transformation turns the face by λ_f (df̃ = λ̄ df λ): the expected
                // normal is R_global · (λ̄_f n_f λ_f); a realised face pointing against it is
                // inverted (a plain comparison with n_f would flag legitimate large turns)
                let f = self.mesh.faces()[fi];
                let mut q = Quaternion::ZERO;
                for &v in &f {
                    let v = v as usize;
                    q += Quaternion::from_array([
                        eig.lambda[4 * v],
                        eig.lambda[4 * v + 1],
                        eig.lambda[4 * v + 2],
                        eig.lambda[4 * v + 3],
                    ]);
                }
                let t = (q.conj() * Quaternion::imaginary(*a) * q).imag();
                let t = global_rot * Vector3::new(t[0], t[1], t[2]);
                if !(dot([t[0], t[1], t[2]], *b) > 0.0) {
                    flipped += 1;
                    first = first.min(fi);
                }
            }
        }
        if degenerate > 0 || flipped > 0 {
            self.newp = newp;
            return Err(Self::fail(
                tau,
                if flipped > 0 {
                    StepFailure::InvertedFaces { count: flipped, first }
                } else {
                    StepFailure::DegenerateFaces { count: degenerate }
                },
            ));
        }
        let (h, area, normals, w) = evaluate(&self.mesh, &newp);
        let limit = self.options.max_willmore_increase;
        if !w.is_finite() || (limit.is_finite() && w > self.willmore * (1.0 + limit)) {
            self.newp = newp;
            return Err(Self::fail(tau, StepFailure::WillmoreIncrease { before: self.willmore, after: w, limit }));
        }
        let max_displacement = newp.iter().zip(&self.positions).map(|(a, b)| norm(sub(*a, *b))).fold(0.0f64, f64::max);
        face_distortion(&self.mesh, &self.input, &newp, &mut self.distortion);
        let (qc_mean, qc_max) = mean_max(&self.distortion);
        let (am, ax) = angle_change_deg(&self.mesh, &self.input, &newp);
        let willmore_before = self.willmore;
        // commit
        self.newp = std::mem::replace(&mut self.positions, newp);
        (self.h, self.area, self.normals, self.willmore) = (h, area, normals, w);
        self.fnormals = fn_new;
        self.steps += 1;
        mark(Phase::Check);
        Ok(ConformalStepReport {
            step: self.steps,
            tau,
            willmore_before,
            willmore: w,
            eigenvalue: eig.eigenvalue,
            eigen_residual: eig.residual,
            eigen_iterations: eig.iterations,
            eigen_method,
            shift_epsilon: eps,
            poisson_misfit: misfit,
            qc_mean,
            qc_max,
            angle_change_mean_deg: am,
            angle_change_max_deg: ax,
            area: self.area.iter().sum(),
            max_displacement,
            symbolic_reused,
        })
    }
}
