//! B-orthogonal projection of a curvature change off a set of constraint directions
//! (flows-spec §2 "Constraints" and step 3), with `⟨u, v⟩_B = Σ_i u_i v_i L_i`, B = diag(L_i).

use crate::vec2::V2;

/// `⟨u, v⟩_B = Σ_i u_i v_i w_i` with weights `w = (L_i)` (flows-spec §0.1).
pub fn b_inner(u: &[f64], v: &[f64], w: &[f64]) -> f64 {
    u.iter().zip(v).zip(w).map(|((a, b), c)| a * b * c).sum()
}

/// Orthonormalises any number of constraint vectors in `⟨·,·⟩_B` by modified Gram–Schmidt,
/// each vector orthogonalised twice ("twice is enough") for accuracy (flows-spec §2 step 3).
/// A vector whose remainder is below 1e-10 × its own norm is linearly dependent and dropped.
///
/// * `vectors` — constraint directions c_m (each of length n); `w` — the weights L_i.
pub fn b_orthonormalize(vectors: &[Vec<f64>], w: &[f64]) -> Vec<Vec<f64>> {
    let mut basis: Vec<Vec<f64>> = Vec::with_capacity(vectors.len());
    for c in vectors {
        let norm0 = b_inner(c, c, w).sqrt();
        let mut v = c.clone();
        for _ in 0..2 {
            for q in &basis {
                let p = b_inner(&v, q, w);
                v.iter_mut().zip(q).for_each(|(x, y)| *x -= p * y);
            }
        }
        let nv = b_inner(&v, &v, w).sqrt();
        if nv > 1e-10 * norm0 && nv > 0.0 {
            v.iter_mut().for_each(|x| *x /= nv);
            basis.push(v);
        }
    }
    basis
}

/// `v ← v − Σ_m ⟨v, ĉ_m⟩_B ĉ_m` for a B-orthonormal basis ĉ (flows-spec §2 step 3).
/// Applied sequentially (modified Gram–Schmidt order) and twice for accuracy.
pub fn b_project_out(v: &mut [f64], basis: &[Vec<f64>], w: &[f64]) {
    for _ in 0..2 {
        for q in basis {
            let p = b_inner(v, q, w);
            v.iter_mut().zip(q).for_each(|(x, y)| *x -= p * y);
        }
    }
}

/// The closure constraint directions `{1, γ_x, γ_y}` at the vertices (flows-spec §2 "Constraints").
/// Coordinates are taken relative to the centroid, which spans the same space and is better
/// conditioned for curves far from the origin.
pub fn closure_constraints(points: &[V2]) -> Vec<Vec<f64>> {
    let c = crate::quantities::centroid(points);
    vec![
        vec![1.0; points.len()],
        points.iter().map(|p| p[0] - c[0]).collect(),
        points.iter().map(|p| p[1] - c[1]).collect(),
    ]
}
