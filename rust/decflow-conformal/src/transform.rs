//! One spin transformation of the current surface by a curvature change ρ (steps 2–8 of
//! [`crate::ConformalFlow`]'s module docs): assemble E(ρ), find its smallest eigenvector λ,
//! integrate the transformed edges by a cotan Poisson solve, normalise, guard, commit.

use crate::dirac::assemble_dirac;
use crate::distortion::{angle_change_deg, face_distortion, mean_max};
use crate::edges::transformed_edges;
use crate::eigen::{add_mass_shift, smallest_eigenpair, EigenMethod, EigenOptions, EigenResult};
use crate::error::{ConformalError, StepFailure};
use crate::flow::{evaluate, face_cross, ConformalFlow};
use crate::lobpcg::{scalar_part, Lobpcg, QuaternionMatrix, Stop};
use crate::screening::screen_refuses;
use crate::normalize::{best_rotation, weighted_centroid};
use crate::quaternion::Quaternion;
use crate::report::{ConformalStepReport, Phase};
use decflow_dec::geometry;
use decflow_dec::vec3::{dot, norm, sub};
use decflow_solve::SolveError;
use nalgebra::{Matrix3, Vector3};

/// The eigenpair of a step and how it was found.
struct Eigen {
    result: EigenResult,
    method: EigenMethod,
    symbolic_reused: bool,
    epsilon: f64,
}

fn fail(tau: Option<f64>, failure: StepFailure) -> ConformalError {
    ConformalError::StepFailed { tau, failure }
}

fn solver(tau: Option<f64>, phase: &'static str) -> impl Fn(SolveError) -> ConformalError {
    move |error| fail(tau, StepFailure::Solver { phase, error })
}

impl ConformalFlow {
    /// The transformation by `rho` (module docs); on failure the mesh is kept.
    pub(crate) fn transform(
        &mut self,
        rho: Vec<f64>,
        tau: Option<f64>,
        mark: &mut dyn FnMut(Phase),
    ) -> Result<ConformalStepReport, ConformalError> {
        self.assemble_k(&rho);
        mark(Phase::Assemble);
        let eig = self.eigenpair(tau, mark)?;
        mark(Phase::Eigen);
        if !(eig.result.residual <= self.options.max_eigen_residual) {
            let limit = self.options.max_eigen_residual;
            return Err(fail(tau, StepFailure::EigenResidual { residual: eig.result.residual, limit }));
        }
        let (newp, rotation, misfit) = self.positions_from(&eig.result.lambda, tau, mark)?;
        let report = self.check_and_commit(newp, rotation, tau, &eig, misfit)?;
        mark(Phase::Check);
        Ok(report)
    }

    /// The new positions for `lambda`: transformed edges, the cotan Poisson solve, then the
    /// normalisation (steps 5–7 of [`crate::ConformalFlow`]'s module docs). Returns them, the
    /// alignment rotation and the Poisson misfit.
    ///
    /// Errors: a failed Poisson solve, non-finite positions.
    fn positions_from(
        &mut self,
        lambda: &[f64],
        tau: Option<f64>,
        mark: &mut dyn FnMut(Phase),
    ) -> Result<(Vec<[f64; 3]>, Matrix3<f64>, f64), ConformalError> {
        transformed_edges(&self.mesh, &self.positions, lambda, &mut self.et);
        mark(Phase::Edges);
        let (newp, misfit) = self.poisson_positions(tau)?;
        mark(Phase::Poisson);
        if newp.iter().any(|q| q.iter().any(|x| !x.is_finite())) {
            self.newp = newp;
            return Err(fail(tau, StepFailure::NonFinite));
        }
        let (newp, rotation) = self.normalized(newp);
        mark(Phase::Normalize);
        Ok((newp, rotation, misfit))
    }

    /// The screening of a coarse eigenvector (docs/conformal.md#conformal-screening): the
    /// positions `lambda` would give and their inverted faces; refuses the step when
    /// [`screen_refuses`] says so, else lets the full solve decide (also when the positions
    /// cannot be made).
    ///
    /// Errors: [`StepFailure::InvertedFaces`] with the count found at the coarse accuracy.
    fn screen(&mut self, lambda: &[f64], tau: Option<f64>) -> Result<(), ConformalError> {
        let Ok((newp, rotation, _)) = self.positions_from(lambda, tau, &mut |_| {}) else {
            return Ok(());
        };
        let fn_new = face_cross(&self.mesh, &newp);
        let (_, flipped, first) = self.face_guards(&fn_new, lambda, rotation);
        self.newp = newp;
        if screen_refuses(flipped, self.mesh.n_faces()) {
            self.screened_refusals += 1;
            return Err(fail(tau, StepFailure::InvertedFaces { count: flipped, first }));
        }
        Ok(())
    }

    /// E(ρ) into `k`, identity blocks for unreferenced vertices.
    fn assemble_k(&mut self, rho: &[f64]) {
        assemble_dirac(&self.mesh, &self.positions, rho, &self.pattern, self.k.values_mut());
        let vals = self.k.values_mut();
        for i in 0..self.mesh.n_vertices() {
            if !self.flags.referenced[i] {
                for &p in &self.diag_pos[i] {
                    vals[p] = 1.0;
                }
            }
        }
    }

    /// K = E + σM_V with σ = ε·mean(diag E)/mean(A), and the residual scale A_total/(4π).
    fn shift_k(&mut self) -> (f64, f64) {
        let (mut dsum, mut asum) = (0.0, 0.0);
        let vals = self.k.values();
        for i in 0..self.mesh.n_vertices() {
            if self.flags.referenced[i] {
                dsum += self.diag_pos[i].iter().map(|&p| vals[p]).sum::<f64>() / 4.0;
                asum += self.area[i];
            }
        }
        let scale = if asum > 0.0 { dsum / asum } else { 1.0 };
        let sigma = self.options.eigen.shift_epsilon * scale;
        add_mass_shift(&mut self.k, &self.diag_pos, &self.area, sigma);
        let total_area: f64 = self.area.iter().sum();
        (sigma, total_area / (4.0 * std::f64::consts::PI))
    }

    /// The smallest eigenpair: LOBPCG preconditioned by the factored scalar part S of K
    /// ([`crate::lobpcg`]), or (direct methods, or LOBPCG not converged) the factorisation of K
    /// and inverse iteration ([`crate::eigen`]).
    fn eigenpair(&mut self, tau: Option<f64>, mark: &mut dyn FnMut(Phase)) -> Result<Eigen, ConformalError> {
        let (sigma, res_scale) = self.shift_k();
        let opts = self.options.eigen;
        if opts.method == EigenMethod::Preconditioned {
            scalar_part(&self.k, &self.pattern, &self.area, &mut self.s);
            let before = self.prec.stats().analyses;
            self.prec.factor(&self.s).map_err(solver(tau, "factor"))?;
            let prec_reused = self.prec.stats().analyses == before;
            mark(Phase::Factor);
            let kq = QuaternionMatrix::from_blocks(&self.k, &self.pattern);
            let mass = self.area.clone();
            let mut run = Lobpcg::new(&kq, &mass);
            let stop = Stop { tolerance: opts.tolerance, max_iterations: opts.preconditioned_max_iterations };
            if self.screens(tau) {
                // docs/conformal.md#conformal-screening: stop at the coarse residual, test the step
                run.iterate(&mut self.prec, Stop { tolerance: opts.screen_residual, ..stop }, res_scale)
                    .map_err(solver(tau, "eigen"))?;
                if run.residual() <= opts.screen_residual {
                    self.screen(run.lambda(), tau)?;
                }
            }
            run.iterate(&mut self.prec, stop, res_scale).map_err(solver(tau, "eigen"))?;
            let r = run.result(sigma);
            if r.residual <= opts.tolerance {
                let epsilon = opts.shift_epsilon;
                return Ok(Eigen { result: r, method: EigenMethod::Preconditioned, symbolic_reused: prec_reused, epsilon });
            }
            self.fallbacks += 1;
        }
        self.direct_eigenpair(tau, sigma, res_scale, mark)
    }

    /// Whether this step screens LOBPCG's coarse iterate (docs/conformal.md#conformal-screening):
    /// a step of the flow (not an explicit ρ), inversions checked, a screening residual above
    /// the tolerance.
    fn screens(&self, tau: Option<f64>) -> bool {
        let e = &self.options.eigen;
        tau.is_some() && self.options.check_inversions && e.screen_residual > e.tolerance
    }

    /// Factor K (raising the shift ×1000 up to twice if a pivot fails), then inverse iteration.
    fn direct_eigenpair(
        &mut self,
        tau: Option<f64>,
        mut sigma: f64,
        res_scale: f64,
        mark: &mut dyn FnMut(Phase),
    ) -> Result<Eigen, ConformalError> {
        let opts = self.options.eigen;
        let mut epsilon = opts.shift_epsilon;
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
                    epsilon *= 1e3;
                }
                Err(error) => return Err(fail(tau, StepFailure::Solver { phase: "factor", error })),
            }
        }
        let symbolic_reused = self.eig.stats().analyses == analysed_before;
        if opts.method != EigenMethod::Preconditioned {
            mark(Phase::Factor);
        }
        let method = if opts.method == EigenMethod::Power { EigenMethod::Power } else { EigenMethod::Krylov };
        let direct = EigenOptions { method, ..opts };
        let result = smallest_eigenpair(&self.k, sigma, &self.area, &mut self.eig, &direct, res_scale)
            .map_err(solver(tau, "eigen"))?;
        Ok(Eigen { result, method, symbolic_reused, epsilon })
    }

    /// New positions from the transformed edges (cotan Poisson solve with the current weights);
    /// unreferenced vertices keep theirs. Returns them and the mean misfit.
    fn poisson_positions(&mut self, tau: Option<f64>) -> Result<(Vec<[f64; 3]>, f64), ConformalError> {
        let mut newp = std::mem::take(&mut self.newp);
        let misfit = match self.poisson.solve(&self.mesh, &self.pattern, &self.positions, &self.et, &mut newp) {
            Ok(m) => m,
            Err(error) => {
                self.newp = newp;
                return Err(fail(tau, StepFailure::Solver { phase: "poisson", error }));
            }
        };
        for (i, q) in newp.iter_mut().enumerate() {
            if !self.flags.referenced[i] {
                *q = self.positions[i];
            }
        }
        Ok((newp, misfit))
    }

    /// Centroid to the origin and area back to A0 (`normalize`), then the rotation onto the
    /// previous positions (`align_rotation`). Returns the positions and that rotation.
    fn normalized(&self, mut newp: Vec<[f64; 3]>) -> (Vec<[f64; 3]>, Matrix3<f64>) {
        let mut global_rot = Matrix3::<f64>::identity();
        if !(self.options.normalize || self.options.align_rotation) {
            return (newp, global_rot);
        }
        let fa = geometry::barycentric_vertex_areas(&self.mesh, &newp).expect("finite positions");
        let c = weighted_centroid(&newp, &fa);
        let a: f64 = fa.iter().sum();
        let s = if self.options.normalize && a > 0.0 { (self.a0 / a).sqrt() } else { 1.0 };
        let c = if self.options.normalize { c } else { [0.0; 3] };
        for (q, &r) in newp.iter_mut().zip(&self.flags.referenced) {
            if r {
                *q = [s * (q[0] - c[0]), s * (q[1] - c[1]), s * (q[2] - c[2])];
            }
        }
        if self.options.align_rotation {
            let rot = best_rotation(&newp, &self.positions, &self.area);
            global_rot = rot;
            let c = weighted_centroid(&newp, &fa);
            for (q, &r) in newp.iter_mut().zip(&self.flags.referenced) {
                if r {
                    let v = rot * Vector3::new(q[0] - c[0], q[1] - c[1], q[2] - c[2]);
                    *q = [c[0] + v[0], c[1] + v[1], c[2] + v[2]];
                }
            }
        }
        (newp, global_rot)
    }

    /// Faces collapsed to zero area, and faces inverted against the normal the spin
    /// transformation prescribes (R_global · λ̄_f n_f λ_f, module docs): (collapsed, flipped, first).
    fn face_guards(&self, fn_new: &[[f64; 3]], lambda: &[f64], rot: Matrix3<f64>) -> (usize, usize, usize) {
        let mean_2a: f64 = fn_new.iter().map(|v| norm(*v)).sum::<f64>() / fn_new.len().max(1) as f64;
        let (mut degenerate, mut flipped, mut first) = (0usize, 0usize, usize::MAX);
        for (fi, (a, b)) in self.fnormals.iter().zip(fn_new).enumerate() {
            if !(norm(*b) > 1e-12 * mean_2a) {
                degenerate += 1;
            } else if self.options.check_inversions {
                let mut q = Quaternion::ZERO;
                for &v in &self.mesh.faces()[fi] {
                    let v = 4 * v as usize;
                    q += Quaternion::from_array([lambda[v], lambda[v + 1], lambda[v + 2], lambda[v + 3]]);
                }
                let t = (q.conj() * Quaternion::imaginary(*a) * q).imag();
                let t = rot * Vector3::new(t[0], t[1], t[2]);
                if !(dot([t[0], t[1], t[2]], *b) > 0.0) {
                    flipped += 1;
                    first = first.min(fi);
                }
            }
        }
        (degenerate, flipped, first)
    }

    /// Guards (collapsed or inverted faces, Willmore increase), then the new state (H, N, A, W,
    /// distortion) and the report; the positions are committed only if every guard passes.
    fn check_and_commit(
        &mut self,
        newp: Vec<[f64; 3]>,
        rotation: Matrix3<f64>,
        tau: Option<f64>,
        eig: &Eigen,
        misfit: f64,
    ) -> Result<ConformalStepReport, ConformalError> {
        let fn_new = face_cross(&self.mesh, &newp);
        let (degenerate, flipped, first) = self.face_guards(&fn_new, &eig.result.lambda, rotation);
        if degenerate > 0 || flipped > 0 {
            self.newp = newp;
            return Err(fail(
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
            return Err(fail(tau, StepFailure::WillmoreIncrease { before: self.willmore, after: w, limit }));
        }
        let max_displacement = newp.iter().zip(&self.positions).map(|(a, b)| norm(sub(*a, *b))).fold(0.0f64, f64::max);
        face_distortion(&self.mesh, &self.input, &newp, &mut self.distortion);
        let (qc_mean, qc_max) = mean_max(&self.distortion);
        let (am, ax) = angle_change_deg(&self.mesh, &self.input, &newp);
        let willmore_before = self.willmore;
        let volume = geometry::enclosed_volume_of(&self.mesh, &newp);
        self.newp = std::mem::replace(&mut self.positions, newp);
        self.period_basis = None;
        (self.h, self.area, self.normals, self.willmore) = (h, area, normals, w);
        self.fnormals = fn_new;
        self.steps += 1;
        Ok(ConformalStepReport {
            step: self.steps,
            tau,
            willmore_before,
            willmore: w,
            eigenvalue: eig.result.eigenvalue,
            eigen_residual: eig.result.residual,
            eigen_iterations: eig.result.iterations,
            eigen_method: eig.method,
            shift_epsilon: eig.epsilon,
            poisson_misfit: misfit,
            qc_mean,
            qc_max,
            angle_change_mean_deg: am,
            angle_change_max_deg: ax,
            area: self.area.iter().sum(),
            volume,
            max_displacement,
            symbolic_reused: eig.symbolic_reused,
        })
    }
}
