//! The flow direction in curvature space (flows-spec §4.1, §4.3 steps 1–4, §4.4).
//!
//! * Willmore flow: ρ̇ = −2H (flows-spec §4.1), H the signed vertex mean curvature of
//!   flows-spec §0.2 (round sphere H = 1/r > 0), from
//!   [`decflow_flows::mcf::mean_curvature_and_area`];
//! * constraints (flows-spec §4.4, genus 0): Gram–Schmidt of {1, N_x, N_y, N_z} in the
//!   inner product ⟨u, v⟩_A = Σ_i u_i v_i A_i (A_i barycentric), then ρ̇ is projected onto
//!   their orthogonal complement. N_i are the **area-weighted** unit vertex normals of the
//!   face orientation ([`decflow_dec::geometry::vertex_normals`], the same normals the
//!   curvature H uses);
//! * ρ = τ ρ̇ (flows-spec §4.3 step 4).

/// ⟨u, v⟩_A = Σ_i u_i v_i A_i (flows-spec §4.4).
pub fn inner(u: &[f64], v: &[f64], area: &[f64]) -> f64 {
    u.iter().zip(v).zip(area).map(|((a, b), m)| a * b * m).sum()
}

/// The constraint functions {1, N_x, N_y, N_z} of flows-spec §4.4 (genus 0).
pub fn constraint_basis(normals: &[[f64; 3]]) -> Vec<Vec<f64>> {
    let mut basis = vec![vec![1.0; normals.len()]];
    for c in 0..3 {
        basis.push(normals.iter().map(|n| n[c]).collect());
    }
    basis
}

/// A-orthonormal basis of span(`basis`) by modified Gram–Schmidt with one
/// re-orthogonalisation pass (flows-spec §4.3 step 3). Functions that are (numerically)
/// dependent on the earlier ones are dropped.
pub fn orthonormalize(basis: &[Vec<f64>], area: &[f64]) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = Vec::with_capacity(basis.len());
    for b in basis {
        let n0 = inner(b, b, area).sqrt();
        let mut v = b.clone();
        for _pass in 0..2 {
            for q in &out {
                let c = inner(&v, q, area);
                v.iter_mut().zip(q).for_each(|(x, y)| *x -= c * y);
            }
        }
        let n = inner(&v, &v, area).sqrt();
        if n > 1e-10 * n0 && n > 0.0 {
            v.iter_mut().for_each(|x| *x /= n);
            out.push(v);
        }
    }
    out
}

/// Projects `rho` onto the A-orthogonal complement of span(`onb`) (an A-orthonormal set),
/// twice for accuracy (flows-spec §4.3 step 3).
pub fn project_off(rho: &mut [f64], onb: &[Vec<f64>], area: &[f64]) {
    for _pass in 0..2 {
        for q in onb {
            let c = inner(rho, q, area);
            rho.iter_mut().zip(q).for_each(|(x, y)| *x -= c * y);
        }
    }
}

/// ρ = τ·P(−2H) (flows-spec §4.3 steps 2–4): Willmore direction −2H, projected off
/// {1, N_x, N_y, N_z} when `constrain`, times τ.
pub fn willmore_rho(h: &[f64], normals: &[[f64; 3]], area: &[f64], tau: f64, constrain: bool) -> Vec<f64> {
    willmore_rho_with(h, normals, area, tau, constrain, &[])
}

/// [`willmore_rho`] with `extra` constraint functions beside {1, N} (the period constraints
/// of handles, [`crate::periods`]).
pub fn willmore_rho_with(
    h: &[f64],
    normals: &[[f64; 3]],
    area: &[f64],
    tau: f64,
    constrain: bool,
    extra: &[Vec<f64>],
) -> Vec<f64> {
    // flows-spec §4.1: ρ̇ = −2H
    let mut rho: Vec<f64> = h.iter().map(|h| -2.0 * h).collect();
    if constrain {
        let mut basis = constraint_basis(normals);
        basis.extend_from_slice(extra);
        let onb = orthonormalize(&basis, area);
        project_off(&mut rho, &onb, area);
    }
    rho.iter_mut().for_each(|r| *r *= tau);
    rho
}
