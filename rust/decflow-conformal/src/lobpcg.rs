//! Smallest eigenvector of E λ = γ M_V λ **without factoring E**: LOBPCG (Knyazev 2001,
//! "Toward the optimal preconditioned eigensolver: locally optimal block preconditioned
//! conjugate gradient method", block size 1) preconditioned by the scalar part of E.
//!
//! * **Preconditioner.** Every 4×4 block of E is the left-multiplication matrix of a
//!   quaternion q_ab ([`crate::dirac`]); its real part is
//!   `Re q_ab = e_a·e_b/(4A_f) + A_f ρ_a ρ_b/9` summed over faces, i.e. the cotan Laplacian
//!   plus the curvature mass term — a real symmetric |V|×|V| matrix S. T = (S + σ_T M_V)⁻¹
//!   applied to each of the four components (S ⊗ I₄ is the part of E that does not mix
//!   quaternion components) is spectrally close to E⁻¹ away from E's near-kernel, and S
//!   costs 1/64 of E to factor (|V| instead of 4|V| rows, scalar instead of 4×4 blocks).
//!   σ_T = ε_T·mean(diag S)/mean(A) with ε_T = [`PRECONDITIONER_SHIFT`] keeps T bounded for
//!   ρ = 0 (constants are in the kernel of S).
//! * **Iteration.** x₀ = start (the spec's λ_i = 1); then with r = Kx − θMx, w = T r, the
//!   Rayleigh–Ritz vector of K in span{x, w, p} (M-orthonormalised twice, directions that
//!   vanish dropped), p = its (w, p) part. θ = xᵀKx, γ = θ − σ.
//! * **Residual.** Exactly the one of [`crate::eigen`]: ‖Kx − θMx‖/‖Mx‖ in unit-sphere
//!   units, with Kx recomputed from x (no recurrence drift) every iteration.
//!
//! It is a pure function of (K, σ, M, the factored S); the caller falls back to the direct
//! method ([`crate::eigen::smallest_eigenpair`]) when it has not converged within
//! `max_iterations` (the step then costs what it did before).

use crate::eigen::{mdot, projected_matrix, EigenResult};
use crate::pattern::VertexPattern;
use decflow_solve::{CholeskySolver, SolveError};
use nalgebra::DVector;
use nalgebra_sparse::CscMatrix;

/// Iterations over which the convergence rate is measured for the early stop of [`lobpcg`].
pub const RATE_WINDOW: usize = 10;

/// ε_T of the preconditioner shift (module docs).
pub const PRECONDITIONER_SHIFT: f64 = 1e-6;

/// S = the real parts of the 4×4 blocks of `k` (module docs), into `s` (the scalar matrix
/// of `pattern`), plus σ_T·A_i on the diagonal. Returns σ_T.
pub fn scalar_part(k: &CscMatrix<f64>, pattern: &VertexPattern, mass: &[f64], s: &mut CscMatrix<f64>) -> f64 {
    let kv = k.values();
    let n = pattern.n();
    let sv = s.values_mut();
    for b in 0..n {
        for pos in pattern.pairs.col_ptr[b]..pattern.pairs.col_ptr[b + 1] {
            // entry (4a, 4b) of block (a, b) = Re q_ab (left-multiplication matrix, docs/conventions.md#conv-quaternions)
            sv[pos] = kv[pattern.block_offset(pos, b).0];
        }
    }
    let (mut dsum, mut asum) = (0.0, 0.0);
    for v in 0..n {
        dsum += sv[pattern.pairs.diag[v]];
        asum += mass[v];
    }
    let sigma = if asum > 0.0 && dsum > 0.0 { PRECONDITIONER_SHIFT * dsum / asum } else { PRECONDITIONER_SHIFT };
    for v in 0..n {
        sv[pattern.pairs.diag[v]] += sigma * mass[v];
    }
    sigma
}

/// K in quaternion form: one quaternion q_ab per entry of the scalar vertex pattern (the
/// block of K at (a, b) is its left-multiplication matrix, [`crate::dirac`]), so that
/// (Kλ)_a = Σ_b q_ab λ_b. A quarter of the memory traffic of the 4|V|×4|V| CSC product.
pub struct QuaternionMatrix {
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    q: Vec<[f64; 4]>,
}

impl QuaternionMatrix {
    /// The quaternions of the block matrix `k` laid out by `pattern` ([`crate::pattern`]).
    pub fn from_blocks(k: &CscMatrix<f64>, pattern: &VertexPattern) -> Self {
        let kv = k.values();
        let n = pattern.n();
        let mut q = Vec::with_capacity(pattern.nnz());
        for b in 0..n {
            for pos in pattern.pairs.col_ptr[b]..pattern.pairs.col_ptr[b + 1] {
                // column 0 of the left-multiplication matrix is (w, x, y, z) (docs/conventions.md#conv-quaternions)
                let base = pattern.block_offset(pos, b).0;
                q.push([kv[base], kv[base + 1], kv[base + 2], kv[base + 3]]);
            }
        }
        QuaternionMatrix { col_ptr: pattern.pairs.col_ptr.clone(), row_idx: pattern.pairs.row_idx.clone(), q }
    }

    /// y = K x for interleaved 4|V| vectors (Hamilton products, docs/conventions.md#conv-quaternions).
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        let n = self.col_ptr.len() - 1;
        for b in 0..n {
            let (bw, bx, by, bz) = (x[4 * b], x[4 * b + 1], x[4 * b + 2], x[4 * b + 3]);
            for p in self.col_ptr[b]..self.col_ptr[b + 1] {
                let [w, u0, u1, u2] = self.q[p];
                let a = self.row_idx[p];
                let o = &mut y[4 * a..4 * a + 4];
                o[0] += w * bw - (u0 * bx + u1 * by + u2 * bz);
                o[1] += w * bx + bw * u0 + (u1 * bz - u2 * by);
                o[2] += w * by + bw * u1 + (u2 * bx - u0 * bz);
                o[3] += w * bz + bw * u2 + (u0 * by - u1 * bx);
            }
        }
    }
}

/// LOBPCG for the smallest eigenpair of K x = θ M x (module docs), K = E + σM assembled
/// (not factored), `prec` = the factored S + σ_T M ([`scalar_part`]).
/// Stops once the residual (unit-sphere units, scaled by `residual_scale`) is ≤
/// `tolerance`, or after `max_iterations` preconditioner applications, or earlier when the
/// rate of the last [`RATE_WINDOW`] iterations says the tolerance is out of reach within
/// `max_iterations` (the result then has a residual above `tolerance`).
///
/// Errors: those of [`CholeskySolver::solve_in_place`]; `NonFinite` when the iterate
/// stops being finite.
pub fn lobpcg(
    k: &QuaternionMatrix,
    sigma: f64,
    mass: &[f64],
    prec: &mut CholeskySolver,
    tolerance: f64,
    max_iterations: usize,
    residual_scale: f64,
) -> Result<EigenResult, SolveError> {
    let mut run = Lobpcg::new(k, mass);
    run.iterate(prec, Stop { tolerance, max_iterations }, residual_scale)?;
    Ok(run.result(sigma))
}

/// When [`Lobpcg::iterate`] stops ([`lobpcg`]'s rules): at a residual ≤ `tolerance`, after
/// `max_iterations` iterations in all, or when the rate says `tolerance` is out of reach within them.
#[derive(Clone, Copy, Debug)]
pub struct Stop {
    pub tolerance: f64,
    pub max_iterations: usize,
}

/// A [`lobpcg`] run that can stop at a coarser tolerance and go on from there to a finer one
/// (docs/conformal.md#conformal-screening), with the same iterates as one run to the finer
/// tolerance as long as that one would not have given up earlier.
pub struct Lobpcg<'a> {
    run: LobpcgRun<'a>,
    /// Whether `run` holds the measurement (Kx, θ, r, residual) of its current x.
    measured: bool,
    /// The search space stopped growing: no further iterate can be better.
    stalled: bool,
}

impl<'a> Lobpcg<'a> {
    /// x₀ = λ_i = (1, 0, 0, 0), M-normalised (module docs).
    pub fn new(k: &'a QuaternionMatrix, mass: &'a [f64]) -> Self {
        Lobpcg { run: LobpcgRun::new(k, mass), measured: false, stalled: false }
    }

    /// Iterates until `stop` (see [`Stop`]). Errors: as [`lobpcg`].
    pub fn iterate(&mut self, prec: &mut CholeskySolver, stop: Stop, residual_scale: f64) -> Result<(), SolveError> {
        let run = &mut self.run;
        while !self.stalled {
            if !self.measured {
                run.measure(residual_scale)?;
                self.measured = true;
            }
            if run.residual <= stop.tolerance
                || run.it >= stop.max_iterations
                || run.out_of_reach(stop.tolerance, stop.max_iterations)
            {
                return Ok(());
            }
            run.precondition(prec)?;
            run.it += 1;
            let (basis, kbasis) = run.search_basis();
            if basis.len() == 1 {
                self.stalled = true; // nothing new to search: x is as good as this preconditioner gets
                break;
            }
            let y = smallest_ritz_vector(&basis, &kbasis);
            run.step(&y, &basis, &kbasis)?;
            self.measured = false;
        }
        Ok(())
    }

    /// The current iterate x (M-normalised, 4|V| reals).
    pub fn lambda(&self) -> &[f64] {
        &self.run.x
    }

    /// The residual of the current iterate (unit-sphere units).
    pub fn residual(&self) -> f64 {
        self.run.residual
    }

    /// The current iterate as a result (γ = θ − `sigma`).
    pub fn result(self, sigma: f64) -> EigenResult {
        let r = self.run;
        EigenResult { lambda: r.x, eigenvalue: r.theta - sigma, residual: r.residual, iterations: r.it }
    }
}

/// The error of an iterate that stopped being finite.
fn nonfinite() -> SolveError {
    SolveError::NonFinite { what: "eigenvector iterate", index: 0 }
}

/// The state of one [`lobpcg`] run: the M-normalised iterate x and Kx, the previous search
/// direction p with Kp, the residual r (then T r) in `w`, the scratch of the scalar solve,
/// θ = xᵀKx, the residual in unit-sphere units, the iteration count and the residual before
/// each iteration (for the rate test).
struct LobpcgRun<'a> {
    k: &'a QuaternionMatrix,
    mass: &'a [f64],
    x: Vec<f64>,
    kx: Vec<f64>,
    p: Option<(Vec<f64>, Vec<f64>)>,
    w: Vec<f64>,
    cols: Vec<f64>,
    theta: f64,
    residual: f64,
    it: usize,
    history: Vec<f64>,
}

impl<'a> LobpcgRun<'a> {
    /// x₀: λ_i = (1, 0, 0, 0) (docs/conformal.md#conformal-eigen), M-normalised; no p yet.
    fn new(k: &'a QuaternionMatrix, mass: &'a [f64]) -> Self {
        let n = mass.len();
        let len = 4 * n;
        let mut x = vec![0.0; len];
        for i in 0..n {
            x[4 * i] = 1.0;
        }
        let s = mdot(mass, &x, &x).sqrt();
        x.iter_mut().for_each(|v| *v /= s);
        LobpcgRun {
            k,
            mass,
            x,
            kx: vec![0.0; len],
            p: None,
            w: vec![0.0; len],
            cols: vec![0.0; len],
            theta: 0.0,
            residual: f64::INFINITY,
            it: 0,
            history: Vec::new(),
        }
    }

    /// Kx recomputed from x, θ = xᵀKx, r = Kx − θMx into `w`, and the residual
    /// ‖r‖/‖Mx‖·`residual_scale` (unit-sphere units, as [`crate::eigen`]).
    /// Errors: `NonFinite` when the residual is not finite.
    fn measure(&mut self, residual_scale: f64) -> Result<(), SolveError> {
        self.k.mul(&self.x, &mut self.kx);
        let theta = self.x.iter().zip(&self.kx).map(|(a, b)| a * b).sum::<f64>();
        self.theta = theta;
        let (mut r2, mut m2) = (0.0, 0.0);
        for i in 0..self.mass.len() {
            for c in 0..4 {
                let q = 4 * i + c;
                let mx = self.mass[i] * self.x[q];
                let r = self.kx[q] - theta * mx;
                self.w[q] = r;
                r2 += r * r;
                m2 += mx * mx;
            }
        }
        self.residual = (r2.sqrt() / m2.sqrt()) * residual_scale;
        if !self.residual.is_finite() {
            return Err(nonfinite());
        }
        Ok(())
    }

    /// Records the residual and says whether the rate ρ = (r_it / r_{it−W})^{1/W} of the last
    /// W = [`RATE_WINDOW`] iterations (tested every W iterations from 2W on) needs more than
    /// `max_iterations` in all to reach `tolerance`: then the caller's direct fallback is cheaper.
    fn out_of_reach(&mut self, tolerance: f64, max_iterations: usize) -> bool {
        let (residual, it) = (self.residual, self.it);
        if self.history.len() == it {
            self.history.push(residual); // once per iteration, also when a resumed run asks again
        }
        if it >= 2 * RATE_WINDOW && it % RATE_WINDOW == 0 {
            let rate = (residual / self.history[it - RATE_WINDOW]).powf(1.0 / RATE_WINDOW as f64);
            let needed = if rate < 1.0 { (tolerance / residual).ln() / rate.ln() } else { f64::INFINITY };
            if it as f64 + needed > max_iterations as f64 {
                return true;
            }
        }
        false
    }

    /// w = T r: the four quaternion components of r as four right-hand sides of the scalar
    /// solve with `prec`. Errors: those of [`CholeskySolver::solve_in_place`].
    fn precondition(&mut self, prec: &mut CholeskySolver) -> Result<(), SolveError> {
        let n = self.mass.len();
        for i in 0..n {
            for c in 0..4 {
                self.cols[c * n + i] = self.w[4 * i + c];
            }
        }
        prec.solve_in_place(&mut self.cols, 4)?;
        for i in 0..n {
            for c in 0..4 {
                self.w[4 * i + c] = self.cols[c * n + i];
            }
        }
        Ok(())
    }

    /// The M-orthonormal basis [x, w, p] and its image under K: w and p (taken from the run)
    /// are M-orthogonalised against the earlier vectors ([`orthonormalise`]); a direction whose
    /// norm collapses is dropped.
    fn search_basis(&mut self) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let mut basis: Vec<Vec<f64>> = vec![self.x.clone()];
        let mut kbasis: Vec<Vec<f64>> = vec![self.kx.clone()];
        let mut candidates: Vec<(Vec<f64>, Option<Vec<f64>>)> = vec![(self.w.clone(), None)];
        if let Some((pv, kp)) = self.p.take() {
            candidates.push((pv, Some(kp)));
        }
        for (v, kv) in candidates {
            if let Some((v, kv)) = orthonormalise(self.k, self.mass, v, kv, &basis, &kbasis) {
                basis.push(v);
                kbasis.push(kv);
            }
        }
        (basis, kbasis)
    }

    /// With `y` the Ritz coefficients over `basis`: p = the (w, p) part Σ_{a≥1} y_a v_a (and
    /// Kp alike), x = y₀ v₀ + p, M-normalised. Errors: `NonFinite` when ‖x‖_M is 0 or not finite.
    fn step(&mut self, y: &DVector<f64>, basis: &[Vec<f64>], kbasis: &[Vec<f64>]) -> Result<(), SolveError> {
        let len = self.x.len();
        let mut pv = vec![0.0; len];
        let mut kp = vec![0.0; len];
        for a in 1..basis.len() {
            let ya = y[a];
            pv.iter_mut().zip(&basis[a]).for_each(|(u, v)| *u += ya * v);
            kp.iter_mut().zip(&kbasis[a]).for_each(|(u, v)| *u += ya * v);
        }
        let y0 = y[0];
        for q in 0..len {
            self.x[q] = y0 * basis[0][q] + pv[q];
        }
        let nx = mdot(self.mass, &self.x, &self.x).sqrt();
        if !(nx > 0.0 && nx.is_finite()) {
            return Err(nonfinite());
        }
        self.x.iter_mut().for_each(|a| *a /= nx);
        self.p = Some((pv, kp));
        Ok(())
    }
}

/// The candidate `v` (with K v when known, else computed) M-orthogonalised twice against the
/// M-orthonormal `basis` (K v updated alongside from `kbasis`) and M-normalised; `None` when
/// ‖v‖_M is 0 or not finite, or collapses below 1e-12 of its first value.
fn orthonormalise(
    k: &QuaternionMatrix,
    mass: &[f64],
    mut v: Vec<f64>,
    kv: Option<Vec<f64>>,
    basis: &[Vec<f64>],
    kbasis: &[Vec<f64>],
) -> Option<(Vec<f64>, Vec<f64>)> {
    let n0 = mdot(mass, &v, &v).sqrt();
    if !(n0 > 0.0 && n0.is_finite()) {
        return None;
    }
    let mut kv = match kv {
        Some(kv) => kv,
        None => {
            let mut t = vec![0.0; v.len()];
            k.mul(&v, &mut t);
            t
        }
    };
    for _pass in 0..2 {
        for (b, kb) in basis.iter().zip(kbasis) {
            let c = mdot(mass, &v, b);
            v.iter_mut().zip(b).for_each(|(a, y)| *a -= c * y);
            kv.iter_mut().zip(kb).for_each(|(a, y)| *a -= c * y);
        }
    }
    let nv = mdot(mass, &v, &v).sqrt();
    if !(nv > 1e-12 * n0 && nv.is_finite()) {
        return None;
    }
    v.iter_mut().for_each(|a| *a /= nv);
    kv.iter_mut().for_each(|a| *a /= nv);
    Some((v, kv))
}

/// Rayleigh–Ritz: the eigenvector of H = Vᵀ K V (V = `basis`, M-orthonormal; K V = `kbasis`)
/// of the smallest eigenvalue (the first one on ties), as coefficients over `basis`.
fn smallest_ritz_vector(basis: &[Vec<f64>], kbasis: &[Vec<f64>]) -> DVector<f64> {
    let m = basis.len();
    let eig = projected_matrix(basis, kbasis).symmetric_eigen();
    let imin = (0..m).min_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b])).expect("m ≥ 1");
    eig.eigenvectors.column(imin).into_owned()
}
