//! Smallest eigenvector of the generalised problem E λ = γ M_V λ by shifted inverse power
//! iteration (docs/conformal.md#conformal-eigen).
//!
//! * K = E + σ M_V is factored **once** (sparse Cholesky, [`decflow_solve::CholeskySolver`];
//!   the symbolic analysis is kept across steps because the pattern is fixed). The shift
//!   is σ = ε·mean(diag E)/mean(A_i), so that the shift's diagonal σA_i averages
//!   ε·mean(diag E) (docs/conformal.md#conformal-eigen: "factor E + ε·mean(diag E)·M_V", made relative to
//!   the mass scale so it does not depend on the size of the mesh). E is exactly singular
//!   for ρ = 0 (kernel: constant quaternions), hence the shift.
//! * Start λ_i = (1, 0, 0, 0) (keeps the rotation gauge near the identity), then repeat
//!   `K λ' = M λ`, `λ ← λ'/√(λ'ᵀMλ')`.
//! * Rayleigh quotient γ = λᵀEλ (λᵀMλ = 1) and relative residual
//!   ‖Eλ − γMλ‖/‖Mλ‖ (docs/conformal.md#conformal-eigen), reported **in unit-sphere units**: multiplied by
//!   A_total/(4π), i.e. the value the spec's formula gives on the surface rescaled to area
//!   4π. E is scale-invariant and M scales with area, so this makes the number
//!   independent of the size of the input (on the unit sphere it is the spec's number).
//!
//! Iterations stop after at least `min_iterations` once the residual is ≤ `tolerance`, or
//! after `max_iterations`.
//!
//! # Krylov acceleration ([`EigenMethod::Krylov`], the default)
//! Plain inverse iteration converges like (γ₀/γ₄)^k (γ₄ the next quaternionic quadruple),
//! which is slow when ρ is far from integrable (e.g. spot at τ = 0.5: W = 133, residual still
//! 6e-4 after 40 iterations). [`smallest_eigenpair`] first runs `min_iterations` plain
//! inverse iterations (enough on smooth input); if those did not converge it keeps every
//! further iterate: the basis v₀ = λ (the inverse-iteration result), v_{k+1} = K⁻¹M v_k, M-orthonormalised (twice), and takes the Rayleigh–Ritz
//! vector of E in span(v₀ … v_k) (shift-invert Lanczos with full reorthogonalisation; one
//! solve per iteration with the same factorisation; restarted from the Ritz vector every
//! [`KRYLOV_BASIS`] vectors). Its iterate k is never worse than inverse iteration's, which
//! lies in the same space. E commutes with right multiplication by constant quaternions, so
//! each eigenspace meets the Krylov space of a single start vector in one real direction:
//! the quadruple multiplicity does not slow it down. Starting from λ = 1 keeps the gauge.

use crate::pattern::csc_mul;
use decflow_solve::{CholeskySolver, SolveError};
use nalgebra_sparse::CscMatrix;

decflow_core::named_choice! {
    /// Which iteration [`smallest_eigenpair`] runs.
    pub enum EigenMethod: () {
        what = "eigensolver", default = Preconditioned;
        /// LOBPCG preconditioned by the scalar part of E ([`crate::lobpcg`]), which factors a
        /// |V|×|V| matrix instead of the 4|V|×4|V| one; falls back to `Krylov` (factoring E) when
        /// it has not converged after `preconditioned_max_iterations`.
        Preconditioned { name: "preconditioned", label: "preconditioned (LOBPCG)",
            description: "LOBPCG preconditioned by the scalar part of the Dirac matrix, falling back to the factorisation when it does not converge.", spec: () },
        /// Inverse iteration with Rayleigh–Ritz on all iterates (module docs): the direct method.
        Krylov { name: "krylov", aliases: ["direct"], label: "direct (Cholesky + Krylov)",
            description: "One sparse Cholesky of E + σM and Krylov-accelerated inverse iteration.", spec: () },
        /// Plain shifted inverse power iteration.
        Power { name: "power", label: "inverse power iteration",
            description: "One sparse Cholesky of E + σM and plain shifted inverse iteration.", spec: () },
    }
}

/// Largest Krylov basis before a restart.
pub const KRYLOV_BASIS: usize = 24;

/// Settings of the eigensolver (serde: camelCase keys, each optional, unknown ones refused).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, rename_all = "camelCase", deny_unknown_fields)]
pub struct EigenOptions {
    /// Preconditioned (default), or direct: Power or Krylov-accelerated.
    pub method: EigenMethod,
    /// Relative shift ε (module docs). Default 1e-10.
    pub shift_epsilon: f64,
    /// Iterations always done. Default 3 (docs/conformal.md#conformal-eigen: 3 iterations reach ~3e-12).
    pub min_iterations: usize,
    /// Iteration (= solve) cap of the direct methods. Default 40.
    pub max_iterations: usize,
    /// Iteration cap of [`EigenMethod::Preconditioned`] before it falls back to the direct
    /// method. Default 150 (25 at τ = 0.5 on the bumpy blobs, 2.6k–41k V; on nefertiti a fallback
    /// costs about 60 iterations, its first factorisation of K far more).
    pub preconditioned_max_iterations: usize,
    /// With [`EigenMethod::Preconditioned`], LOBPCG pauses at this residual (unit-sphere units) to
    /// screen the step for inverted faces ([`crate::screening`]); 0 turns the screening off.
    /// Default 1e-2.
    pub screen_residual: f64,
    /// Stop once the residual (unit-sphere units) is ≤ this. Default 1e-10 (docs/checks.md#checks-conformal
    /// Flow 4 item 4; the rounding floor is ~2e-13 at 3k V and ~3e-12 at 41k V).
    pub tolerance: f64,
}

impl Default for EigenOptions {
    fn default() -> Self {
        EigenOptions {
            method: EigenMethod::Preconditioned,
            shift_epsilon: 1e-10,
            min_iterations: 3,
            max_iterations: 40,
            preconditioned_max_iterations: 150,
            screen_residual: 1e-2,
            tolerance: 1e-10,
        }
    }
}

/// What the inverse iteration returned.
#[derive(Clone, Debug, PartialEq)]
pub struct EigenResult {
    /// λ as 4|V| reals (w, x, y, z per vertex), normalised λᵀ M_V λ = 1.
    pub lambda: Vec<f64>,
    /// Rayleigh quotient γ = λᵀEλ / λᵀMλ (in the mesh's own units).
    pub eigenvalue: f64,
    /// Relative residual ‖Eλ − γMλ‖/‖Mλ‖ in unit-sphere units (module docs).
    pub residual: f64,
    /// Iterations done.
    pub iterations: usize,
}

/// Adds σ·A_i to the four diagonal entries of vertex i of the block matrix `k`
/// (`diag_pos[i]` = value positions of its 4 diagonal entries).
pub(crate) fn add_mass_shift(k: &mut CscMatrix<f64>, diag_pos: &[[usize; 4]], mass: &[f64], sigma: f64) {
    let v = k.values_mut();
    for (d, &a) in diag_pos.iter().zip(mass) {
        for &p in d {
            v[p] += sigma * a;
        }
    }
}

/// Shifted inverse iteration on a **factored** `solver` holding K = E + σM (module docs).
/// `k` is that same matrix (used for the residual, Eλ = Kλ − σMλ). `mass` = A_i per vertex;
/// `residual_scale` = A_total/(4π).
///
/// Errors: those of [`CholeskySolver::solve_in_place`].
pub fn inverse_iteration(
    k: &CscMatrix<f64>,
    sigma: f64,
    mass: &[f64],
    solver: &mut CholeskySolver,
    options: &EigenOptions,
    residual_scale: f64,
) -> Result<EigenResult, SolveError> {
    let n = mass.len();
    let m4 = |x: &[f64], out: &mut [f64]| {
        for i in 0..n {
            for c in 0..4 {
                out[4 * i + c] = mass[i] * x[4 * i + c];
            }
        }
    };
    let mnorm = |x: &[f64]| -> f64 {
        let mut s = 0.0;
        for i in 0..n {
            let q = &x[4 * i..4 * i + 4];
            s += mass[i] * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        }
        s.sqrt()
    };
    // docs/conformal.md#conformal-eigen: start from λ_i = (1, 0, 0, 0)
    let mut x = vec![0.0; 4 * n];
    for i in 0..n {
        x[4 * i] = 1.0;
    }
    let s = mnorm(&x);
    x.iter_mut().for_each(|v| *v /= s);
    let mut y = vec![0.0; 4 * n];
    let mut kx = vec![0.0; 4 * n];
    let mut mx = vec![0.0; 4 * n];
    let (mut gamma, mut residual, mut it) = (0.0, f64::INFINITY, 0);
    let max_it = options.max_iterations.max(options.min_iterations).max(1);
    while it < max_it {
        // docs/conformal.md#conformal-eigen: solve (E + σM) λ' = M λ, normalise λ ← λ'/√(λ'ᵀMλ')
        m4(&x, &mut y);
        solver.solve_in_place(&mut y, 1)?;
        let s = mnorm(&y);
        if !(s > 0.0 && s.is_finite()) {
            return Err(SolveError::NonFinite { what: "right-hand side", index: 0 });
        }
        for (xi, yi) in x.iter_mut().zip(&y) {
            *xi = yi / s;
        }
        it += 1;
        // Rayleigh quotient and residual: Eλ − γMλ = Kλ − (σ + γ)Mλ
        csc_mul(k, &x, &mut kx);
        m4(&x, &mut mx);
        let xkx: f64 = x.iter().zip(&kx).map(|(a, b)| a * b).sum();
        gamma = xkx - sigma; // λᵀMλ = 1
        let mut r2 = 0.0;
        let mut m2 = 0.0;
        for p in 0..4 * n {
            let r = kx[p] - (sigma + gamma) * mx[p];
            r2 += r * r;
            m2 += mx[p] * mx[p];
        }
        let prev = residual;
        residual = (r2.sqrt() / m2.sqrt()) * residual_scale;
        if it >= options.min_iterations && converged(residual, prev, options.tolerance) {
            break;
        }
    }
    Ok(EigenResult { lambda: x, eigenvalue: gamma, residual, iterations: it })
}

/// Stop test: below the tolerance.
fn converged(residual: f64, _previous: f64, tolerance: f64) -> bool {
    residual <= tolerance
}

/// M-weighted inner product of two 4|V| vectors.
pub(crate) fn mdot(mass: &[f64], x: &[f64], y: &[f64]) -> f64 {
    let mut s = 0.0;
    for (i, &m) in mass.iter().enumerate() {
        let (a, b) = (&x[4 * i..4 * i + 4], &y[4 * i..4 * i + 4]);
        s += m * (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
    }
    s
}

/// Smallest eigenpair of E λ = γ M λ with the method of `options` (module docs), on a
/// **factored** `solver` holding K = E + σM (`k` is the same matrix).
///
/// Errors: those of [`CholeskySolver::solve_in_place`].
pub fn smallest_eigenpair(
    k: &CscMatrix<f64>,
    sigma: f64,
    mass: &[f64],
    solver: &mut CholeskySolver,
    options: &EigenOptions,
    residual_scale: f64,
) -> Result<EigenResult, SolveError> {
    match options.method {
        EigenMethod::Power => inverse_iteration(k, sigma, mass, solver, options, residual_scale),
        EigenMethod::Krylov | EigenMethod::Preconditioned => {
            // plain inverse iteration for the first `min_iterations` (the spec's method,
            // enough on smooth input); Krylov from its iterate only if that did not converge
            let first = EigenOptions { max_iterations: options.min_iterations.max(1), ..*options };
            let r = inverse_iteration(k, sigma, mass, solver, &first, residual_scale)?;
            if r.residual <= options.tolerance || r.iterations >= options.max_iterations {
                return Ok(r);
            }
            let rest =
                EigenOptions { min_iterations: 1, max_iterations: options.max_iterations - r.iterations, ..*options };
            let mut s = krylov(k, sigma, mass, solver, &rest, residual_scale, r.lambda)?;
            s.iterations += r.iterations;
            Ok(s)
        }
    }
}

/// Krylov-accelerated inverse iteration from `start` (module docs, "Krylov acceleration"):
/// each iteration adds v_{k+1} = K⁻¹M v_k to the M-orthonormal basis, takes the Rayleigh–Ritz
/// vector of K in it and its residual; the basis restarts from the Ritz vector when it stops
/// growing or reaches [`KRYLOV_BASIS`]. Stops as [`inverse_iteration`] does.
///
/// Errors: those of [`CholeskySolver::solve_in_place`]; `NonFinite` when `start` has no
/// finite, nonzero M-norm.
fn krylov(
    k: &CscMatrix<f64>,
    sigma: f64,
    mass: &[f64],
    solver: &mut CholeskySolver,
    options: &EigenOptions,
    residual_scale: f64,
    start: Vec<f64>,
) -> Result<EigenResult, SolveError> {
    let max_it = options.max_iterations.max(options.min_iterations).max(1);
    let mut run = KrylovRun::new(k, mass, start.clone());
    let mut v0 = start;
    if !run.push(&mut v0) {
        return Err(SolveError::NonFinite { what: "right-hand side", index: 0 });
    }
    let (mut gamma, mut residual, mut it) = (0.0, f64::INFINITY, 0usize);
    while it < max_it {
        let grew = run.extend(solver)?;
        it += 1;
        let (theta, klam) = run.ritz();
        // residual Eλ − γMλ = Kλ − θMλ, γ = θ − σ
        gamma = theta - sigma;
        let prev = residual;
        residual = run.relative_residual(&klam, theta) * residual_scale;
        if it >= options.min_iterations && converged(residual, prev, options.tolerance) {
            break;
        }
        if (!grew || run.basis.len() >= KRYLOV_BASIS) && !run.restart() {
            break;
        }
    }
    Ok(EigenResult { lambda: run.lambda, eigenvalue: gamma, residual, iterations: it })
}

/// H = Vᵀ K V for the vectors V = `basis` and their images K V = `kbasis` (symmetric: the upper
/// triangle is computed and mirrored). With V M-orthonormal its eigenpairs are the Ritz pairs.
pub(crate) fn projected_matrix(basis: &[Vec<f64>], kbasis: &[Vec<f64>]) -> nalgebra::DMatrix<f64> {
    let m = basis.len();
    let mut h = nalgebra::DMatrix::<f64>::zeros(m, m);
    for a in 0..m {
        for b in a..m {
            let s: f64 = basis[a].iter().zip(&kbasis[b]).map(|(x, y)| x * y).sum();
            h[(a, b)] = s;
            h[(b, a)] = s;
        }
    }
    h
}

/// The state of one [`krylov`] run: K, the masses, the M-orthonormal Krylov basis and its
/// image under K, the Ritz vector λ and the solve's work vector.
struct KrylovRun<'a> {
    k: &'a CscMatrix<f64>,
    mass: &'a [f64],
    basis: Vec<Vec<f64>>,
    kbasis: Vec<Vec<f64>>,
    lambda: Vec<f64>,
    w: Vec<f64>,
}

impl<'a> KrylovRun<'a> {
    /// An empty basis; λ = `lambda` until the first Ritz vector.
    fn new(k: &'a CscMatrix<f64>, mass: &'a [f64], lambda: Vec<f64>) -> Self {
        let len = 4 * mass.len();
        KrylovRun { k, mass, basis: Vec::new(), kbasis: Vec::new(), lambda, w: vec![0.0; len] }
    }

    /// M-orthogonalises `v` twice against the basis, M-normalises it and appends it with K v
    /// (`v` is taken). Returns false (nothing appended) when its M-norm is 0 or not finite.
    fn push(&mut self, v: &mut Vec<f64>) -> bool {
        let mass = self.mass;
        for _pass in 0..2 {
            for b in self.basis.iter() {
                let c = mdot(mass, v, b);
                v.iter_mut().zip(b).for_each(|(x, y)| *x -= c * y);
            }
        }
        let nv = mdot(mass, v, v).sqrt();
        if !(nv > 0.0 && nv.is_finite()) {
            return false;
        }
        v.iter_mut().for_each(|x| *x /= nv);
        let mut kv = vec![0.0; v.len()];
        csc_mul(self.k, v, &mut kv);
        self.basis.push(std::mem::take(v));
        self.kbasis.push(kv);
        true
    }

    /// The next Krylov vector K⁻¹ M v_last (docs/conformal.md#conformal-eigen: solve
    /// (E + σM) λ' = M λ), pushed onto the basis; returns whether the basis grew.
    /// Errors: those of [`CholeskySolver::solve_in_place`].
    fn extend(&mut self, solver: &mut CholeskySolver) -> Result<bool, SolveError> {
        let last = self.basis.last().expect("basis is never empty");
        for i in 0..self.mass.len() {
            for c in 0..4 {
                self.w[4 * i + c] = self.mass[i] * last[4 * i + c];
            }
        }
        solver.solve_in_place(&mut self.w, 1)?;
        let mut v = self.w.clone();
        Ok(self.push(&mut v))
    }

    /// Rayleigh–Ritz on H = Vᵀ K V ([`projected_matrix`]): λ = the M-normalised Ritz vector of
    /// the smallest Ritz value θ (the first one on ties); returns θ and K λ.
    fn ritz(&mut self) -> (f64, Vec<f64>) {
        let m = self.basis.len();
        let eig = projected_matrix(&self.basis, &self.kbasis).symmetric_eigen();
        let (mut imin, mut theta) = (0usize, f64::INFINITY);
        for (i, &t) in eig.eigenvalues.iter().enumerate() {
            if t < theta {
                theta = t;
                imin = i;
            }
        }
        let y = eig.eigenvectors.column(imin);
        self.lambda.iter_mut().for_each(|x| *x = 0.0);
        let mut klam = vec![0.0; self.lambda.len()];
        for a in 0..m {
            let ya = y[a];
            self.lambda.iter_mut().zip(&self.basis[a]).for_each(|(x, b)| *x += ya * b);
            klam.iter_mut().zip(&self.kbasis[a]).for_each(|(x, b)| *x += ya * b);
        }
        let nl = mdot(self.mass, &self.lambda, &self.lambda).sqrt();
        self.lambda.iter_mut().for_each(|x| *x /= nl);
        klam.iter_mut().for_each(|x| *x /= nl);
        (theta, klam)
    }

    /// ‖Kλ − θMλ‖/‖Mλ‖ (Euclidean norms) for `klam` = K λ.
    fn relative_residual(&self, klam: &[f64], theta: f64) -> f64 {
        let (mut r2, mut m2) = (0.0, 0.0);
        for i in 0..self.mass.len() {
            for c in 0..4 {
                let p = 4 * i + c;
                let ml = self.mass[i] * self.lambda[p];
                let r = klam[p] - theta * ml;
                r2 += r * r;
                m2 += ml * ml;
            }
        }
        r2.sqrt() / m2.sqrt()
    }

    /// Restarts the basis from the Ritz vector λ; false when λ cannot be normalised.
    fn restart(&mut self) -> bool {
        self.basis.clear();
        self.kbasis.clear();
        let mut v = self.lambda.clone();
        self.push(&mut v)
    }
}
