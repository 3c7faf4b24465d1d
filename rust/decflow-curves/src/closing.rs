//! Exact-length closing correction for the constrained isometric flow (drift removal).
//!
//! The projected flow keeps the curve closed only to first order (flows-spec §2 "Discrete
//! check"): after a step the closing vector `C(φ) = Σ_k ℓ_k e^{iθ_k}` is O(τ²), and it would
//! accumulate over many steps. We remove it with a few Newton steps on the curvature alone, so
//! the edge lengths stay exact (they only enter through T_k = ℓ_k e^{iθ_k}).
//!
//! **Linearisation.** With θ_0 fixed and θ_k = θ_0 + Σ_{1≤j≤k} φ_j,
//! `∂C/∂φ_j = i Σ_{k≥j} T_k = i S_j` for j ≥ 1 (S_j = γ_n − γ_j, the tail of the chain), and
//! `∂C/∂φ_0 = 0`. In real form, row x: `−S_j.y`, row y: `S_j.x`. Keeping Σφ exact (turning number)
//! adds the row `Σ_j δφ_j = 0`. Near closure `S_j ≈ γ_0 − γ_j`, so these three rows are exactly the
//! constraint directions {1, γ_x, γ_y} of §2 ("Constraints"), i.e. the correction lives in the
//! span of the directions the flow was projected off.
//!
//! **Step.** Among all δφ solving the linearised system `⟨r_m, δκ⟩_B = b_m` (m = 0, x, y;
//! b = (0, −C_x, −C_y); δκ = δφ/L) take the one of least B-norm `Σ δφ_j²/L_j`:
//! δκ = Σ_m μ_m r_m with the 3×3 Gram system `G μ = b`, `G_ab = ⟨r_a, r_b⟩_B`. Iterate (Newton,
//! quadratic convergence) with step halving if |C| does not decrease.

use crate::constraints::b_inner;
use crate::reconstruct::{tangent_angles, tangents};
use crate::vec2::{norm, V2};

/// Outcome of [`close_curvature`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosingResult {
    /// Newton iterations used.
    pub iterations: usize,
    /// Final closure error |C| = |Σ_k T_k| (absolute).
    pub residual: f64,
}

/// Closing vector `C = Σ_k ℓ_k (cos θ_k, sin θ_k)` and tails `S_j = Σ_{k≥j} T_k`.
fn closure_and_tails(theta0: f64, phi: &[f64], lengths: &[f64]) -> (V2, Vec<V2>) {
    let t = tangents(&tangent_angles(theta0, phi), lengths);
    let mut tails = vec![[0.0; 2]; t.len()];
    let mut s = [0.0, 0.0];
    for k in (0..t.len()).rev() {
        s = [s[0] + t[k][0], s[1] + t[k][1]];
        tails[k] = s;
    }
    (s, tails)
}

/// Solves a small dense system by Gaussian elimination with partial pivoting (None if singular).
fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    for c in 0..3 {
        let p = (c..3).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c] == 0.0 {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..3 {
            let f = a[r][c] / a[c][c];
            let pivot = a[c];
            a[r][c..].iter_mut().zip(&pivot[c..]).for_each(|(x, y)| *x -= f * y);
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; 3];
    for r in (0..3).rev() {
        let s: f64 = (r + 1..3).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Adjusts the exterior angles `phi` in place so that the chain with tangent angles seeded by
/// `theta0` and edge lengths `lengths` closes, keeping Σφ and all lengths exact (see module docs).
///
/// * `dual` — the weights L_i of ⟨·,·⟩_B; `tol` — absolute target for |C|; `max_iter` — Newton
///   iterations (3–4 suffice after an ordinary step; 10 is a safe cap).
///
/// Never fails: returns the final residual, which the caller compares with its own threshold.
pub fn close_curvature(
    phi: &mut [f64],
    theta0: f64,
    lengths: &[f64],
    dual: &[f64],
    tol: f64,
    max_iter: usize,
) -> ClosingResult {
    let n = phi.len();
    let (mut c, mut tails) = closure_and_tails(theta0, phi, lengths);
    let mut res = norm(c);
    let mut iterations = 0;
    while res > tol && iterations < max_iter {
        iterations += 1;
        // Rows r_0 = 1, r_x = −S_j.y, r_y = S_j.x (j ≥ 1; zero at j = 0), as functions of δκ.
        let r0 = vec![1.0; n];
        let rx: Vec<f64> = (0..n).map(|j| if j == 0 { 0.0 } else { -tails[j][1] }).collect();
        let ry: Vec<f64> = (0..n).map(|j| if j == 0 { 0.0 } else { tails[j][0] }).collect();
        let rows = [&r0, &rx, &ry];
        let mut g = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                g[a][b] = b_inner(rows[a], rows[b], dual);
            }
        }
        let Some(mu) = solve3(g, [0.0, -c[0], -c[1]]) else { break };
        // δφ_j = L_j δκ_j, δκ = Σ_m μ_m r_m.
        let dphi: Vec<f64> =
            (0..n).map(|j| dual[j] * (mu[0] * r0[j] + mu[1] * rx[j] + mu[2] * ry[j])).collect();
        let mut alpha = 1.0;
        let mut improved = false;
        for _ in 0..20 {
            let trial: Vec<f64> = phi.iter().zip(&dphi).map(|(p, d)| p + alpha * d).collect();
            let (c2, t2) = closure_and_tails(theta0, &trial, lengths);
            if norm(c2) < res {
                phi.copy_from_slice(&trial);
                (c, tails, res) = (c2, t2, norm(c2));
                improved = true;
                break;
            }
            alpha *= 0.5;
        }
        if !improved {
            break;
        }
    }
    ClosingResult { iterations, residual: res }
}
