//! Warm-started Jacobi-preconditioned conjugate gradients for SPD systems with several
//! right-hand sides (solvers.md: "Jacobi-PCG warm-started", iterations ≈ 25·√(t/h²),
//! independent of mesh size at fixed t/h²).
//!
//! Each column is an independent CG run (its own α, β); the sparse matrix–vector product
//! is fused over the active columns so the matrix is streamed once per iteration.
//! Column-major storage, as in [`super::CholeskySolver::solve_in_place`].
//!
//! Stopping rule: ‖b − Ax‖₂ ≤ tol·‖b‖₂ per column. When the recurrence residual says
//! "converged", the true residual is recomputed; if it is still above the tolerance the
//! column restarts from its current x (at most [`MAX_RESTARTS`] times), so the reported
//! residual is always a true one.

use super::error::{check_finite, SolveError};
use nalgebra_sparse::CscMatrix;

/// Restarts allowed per column after the recurrence residual drifted from the true one.
pub const MAX_RESTARTS: usize = 3;

/// Parameters of [`Pcg::solve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PcgOptions {
    /// Relative tolerance on ‖b − Ax‖₂/‖b‖₂, per column (default 1e-10).
    pub tolerance: f64,
    /// Iteration limit per column (default 10 000); exceeding it is
    /// [`SolveError::NotConverged`].
    pub max_iterations: usize,
}

impl Default for PcgOptions {
    fn default() -> Self {
        PcgOptions { tolerance: 1e-10, max_iterations: 10_000 }
    }
}

/// What a PCG solve did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PcgReport {
    /// Largest iteration count over the columns.
    pub iterations: usize,
    /// Iterations of each column.
    pub column_iterations: Vec<usize>,
    /// Largest final true relative residual ‖b − Ax‖/‖b‖ over the columns.
    pub relative_residual: f64,
}

/// Jacobi-PCG with reusable work vectors (allocation only when the size grows).
#[derive(Clone, Debug, Default)]
pub struct Pcg {
    r: Vec<f64>,
    z: Vec<f64>,
    p: Vec<f64>,
    q: Vec<f64>,
    inv_diag: Vec<f64>,
}

/// y[c] = A x[c] for the columns c with `active[c]` (A symmetric, full pattern: row j of A
/// is column j, so each output entry is a gather over one CSC column).
fn spmv_active(a: &CscMatrix<f64>, x: &[f64], y: &mut [f64], active: &[bool]) {
    let n = a.nrows();
    let (cp, ri, v) = (a.col_offsets(), a.row_indices(), a.values());
    let k = active.len();
    if k == 3 && active.iter().all(|&b| b) {
        let (x0, rest) = x.split_at(n);
        let (x1, x2) = rest.split_at(n);
        for j in 0..n {
            let (mut s0, mut s1, mut s2) = (0.0, 0.0, 0.0);
            for idx in cp[j]..cp[j + 1] {
                let (i, a) = (ri[idx], v[idx]);
                s0 += a * x0[i];
                s1 += a * x1[i];
                s2 += a * x2[i];
            }
            y[j] = s0;
            y[n + j] = s1;
            y[2 * n + j] = s2;
        }
        return;
    }
    for c in 0..k {
        if !active[c] {
            continue;
        }
        let xc = &x[c * n..(c + 1) * n];
        let yc = &mut y[c * n..(c + 1) * n];
        for j in 0..n {
            let mut s = 0.0;
            for idx in cp[j]..cp[j + 1] {
                s += v[idx] * xc[ri[idx]];
            }
            yc[j] = s;
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl Pcg {
    /// Empty workspace.
    pub fn new() -> Self {
        Self::default()
    }

    /// Solves A X = B for `ncols` columns (column-major, `b.len() == x.len() == n·ncols`),
    /// starting from the values already in `x` (warm start; put zeros there for a cold
    /// start). A must be symmetric positive definite with its full pattern stored and a
    /// stored, positive diagonal (the Jacobi preconditioner is diag(A)⁻¹).
    ///
    /// Errors: [`SolveError::DimensionMismatch`]; [`SolveError::NonFinite`] (matrix, RHS
    /// or initial guess); [`SolveError::NotPositiveDefinite`] (a diagonal entry ≤ 0 or
    /// missing, `pivot` = its row); [`SolveError::CgBreakdown`] (pᵀAp ≤ 0);
    /// [`SolveError::NotConverged`] (iteration limit; `x` then holds the last iterate).
    pub fn solve(
        &mut self,
        a: &CscMatrix<f64>,
        b: &[f64],
        x: &mut [f64],
        ncols: usize,
        options: &PcgOptions,
    ) -> Result<PcgReport, SolveError> {
        let n = a.nrows();
        if a.ncols() != n {
            return Err(SolveError::DimensionMismatch { expected: n, got: a.ncols() });
        }
        if b.len() != n * ncols {
            return Err(SolveError::DimensionMismatch { expected: n * ncols, got: b.len() });
        }
        if x.len() != n * ncols {
            return Err(SolveError::DimensionMismatch { expected: n * ncols, got: x.len() });
        }
        check_finite("matrix", a.values())?;
        check_finite("right-hand side", b)?;
        check_finite("initial guess", x)?;
        let tol = options.tolerance;
        // Jacobi preconditioner
        self.inv_diag.clear();
        self.inv_diag.resize(n, 0.0);
        for j in 0..n {
            let d = a.col(j).get_entry(j).map(|e| e.into_value()).unwrap_or(0.0);
            if d <= 0.0 {
                return Err(SolveError::NotPositiveDefinite { pivot: j });
            }
            self.inv_diag[j] = 1.0 / d;
        }
        let len = n * ncols;
        for v in [&mut self.r, &mut self.z, &mut self.p, &mut self.q] {
            v.clear();
            v.resize(len, 0.0);
        }
        let mut active = vec![true; ncols];
        let mut iters = vec![0usize; ncols];
        let mut restarts = vec![0usize; ncols];
        let mut bnorm = vec![0.0; ncols];
        let mut rz = vec![0.0; ncols];
        let mut final_res = vec![0.0; ncols];
        for c in 0..ncols {
            bnorm[c] = dot(&b[c * n..(c + 1) * n], &b[c * n..(c + 1) * n]).sqrt();
            if bnorm[c] == 0.0 {
                x[c * n..(c + 1) * n].iter_mut().for_each(|v| *v = 0.0);
                active[c] = false;
            }
        }
        // r = b − A x, z = M⁻¹ r, p = z
        let restart = |pcg: &mut Pcg, x: &[f64], act: &[bool], rz: &mut [f64]| {
            spmv_active(a, x, &mut pcg.q, act);
            for c in 0..ncols {
                if !act[c] {
                    continue;
                }
                let s = c * n..(c + 1) * n;
                for i in s.clone() {
                    pcg.r[i] = b[i] - pcg.q[i];
                    pcg.z[i] = pcg.r[i] * pcg.inv_diag[i - c * n];
                    pcg.p[i] = pcg.z[i];
                }
                rz[c] = dot(&pcg.r[s.clone()], &pcg.z[s]);
            }
        };
        restart(self, x, &active, &mut rz);
        // columns already converged by the warm start
        for c in 0..ncols {
            if active[c] {
                let rn = dot(&self.r[c * n..(c + 1) * n], &self.r[c * n..(c + 1) * n]).sqrt() / bnorm[c];
                if rn <= tol {
                    active[c] = false;
                    final_res[c] = rn;
                }
            }
        }
        while active.iter().any(|&a| a) {
            // q = A p
            spmv_active(a, &self.p, &mut self.q, &active);
            let mut need_check = vec![false; ncols];
            for c in 0..ncols {
                if !active[c] {
                    continue;
                }
                let s = c * n..(c + 1) * n;
                let pq = dot(&self.p[s.clone()], &self.q[s.clone()]);
                if pq <= 0.0 || !pq.is_finite() {
                    return Err(SolveError::CgBreakdown { iteration: iters[c] });
                }
                let alpha = rz[c] / pq;
                let mut rr = 0.0;
                for i in s.clone() {
                    x[i] += alpha * self.p[i];
                    self.r[i] -= alpha * self.q[i];
                    rr += self.r[i] * self.r[i];
                }
                iters[c] += 1;
                if rr.sqrt() <= tol * bnorm[c] {
                    need_check[c] = true;
                    continue;
                }
                let mut rz_new = 0.0;
                for i in s.clone() {
                    let zi = self.r[i] * self.inv_diag[i - c * n];
                    self.z[i] = zi;
                    rz_new += self.r[i] * zi;
                }
                let beta = rz_new / rz[c];
                rz[c] = rz_new;
                for i in s {
                    self.p[i] = self.z[i] + beta * self.p[i];
                }
            }
            if need_check.iter().any(|&v| v) {
                // true residual of the columns that claim convergence
                spmv_active(a, x, &mut self.q, &need_check);
                let mut again = vec![false; ncols];
                for c in 0..ncols {
                    if !need_check[c] {
                        continue;
                    }
                    let s = c * n..(c + 1) * n;
                    let rr: f64 = s.clone().map(|i| (b[i] - self.q[i]).powi(2)).sum();
                    let rel = rr.sqrt() / bnorm[c];
                    if rel <= tol || restarts[c] >= MAX_RESTARTS {
                        if rel > tol {
                            return Err(SolveError::NotConverged {
                                iterations: iters[c],
                                relative_residual: rel,
                                tolerance: tol,
                            });
                        }
                        active[c] = false;
                        final_res[c] = rel;
                    } else {
                        restarts[c] += 1;
                        again[c] = true;
                    }
                }
                if again.iter().any(|&v| v) {
                    restart(self, x, &again, &mut rz);
                }
            }
            for c in 0..ncols {
                if active[c] && iters[c] >= options.max_iterations {
                    let s = c * n..(c + 1) * n;
                    let rel = dot(&self.r[s.clone()], &self.r[s]).sqrt() / bnorm[c];
                    return Err(SolveError::NotConverged { iterations: iters[c], relative_residual: rel, tolerance: tol });
                }
            }
        }
        Ok(PcgReport {
            iterations: iters.iter().copied().max().unwrap_or(0),
            relative_residual: final_res.iter().copied().fold(0.0, f64::max),
            column_iterations: iters,
        })
    }
}
