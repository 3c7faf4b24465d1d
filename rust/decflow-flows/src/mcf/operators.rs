//! Fast assembly of the three (L, M) pairs of flows-spec §3.3 on a fixed pattern.
//!
//! The values equal those of `decflow_dec::operators::laplacian` (cotan d0ᵀ⋆1d0 built as
//! a sparse product there, umbrella, scale-dependent umbrella) and of
//! `decflow_dec::geometry::barycentric_vertex_areas`; the cotangents are clamped as in
//! conventions §7 but with one floor per face ([`face_cots`]), which keeps L PSD on nearly
//! degenerate faces (it equals decflow-dec's value wherever decflow-dec does not clamp). Here they are accumulated per
//! face / per edge straight into the value array of the fixed pattern, which is several
//! times faster than the product and lets the symbolic Cholesky analysis be reused.

use super::error::FlowError;
use super::options::Laplacian;
use super::pattern::SystemPattern;
use decflow_dec::geometry::{self, COT_EPS};
use decflow_dec::TriangleMesh;
use nalgebra_sparse::CscMatrix;

#[inline]
pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline]
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
#[inline]
fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

#[inline]
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Corner cotangents `[cot at i, cot at j, cot at k]` of the face (a, b, c) and its
/// doubled area 2A (flows-spec §0.2, conventions §7).
///
/// cot at a corner = (u·v)/|u×v| and |u×v| = 2A for all three corners, so one shared
/// denominator D = max(2A, ε·max_corner |u||v|), ε = [`COT_EPS`], is used. On every face
/// where `decflow_dec::geometry::cot_between` does not clamp (2A ≥ ε|u||v| at each
/// corner) this is the same value up to rounding; on nearly degenerate faces the shared
/// floor keeps the face's stiffness matrix (1/(2D))·Gram(edges) positive semidefinite,
/// whereas per-corner floors can make L indefinite (seen on `teapot.obj`), which the SPD
/// solvers cannot accept. |cot| ≤ 1/ε as in conventions §7; a face with 2A = 0 or a
/// zero-length side gives 0 (it contributes nothing).
#[inline]
pub(crate) fn face_cots(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> ([f64; 3], f64) {
    let (ab, ac, bc) = (sub(b, a), sub(c, a), sub(c, b));
    let twice_area = norm(cross(ab, ac));
    let (la, lb, lc) = (norm(bc), norm(ac), norm(ab)); // lengths opposite a, b, c
    if !(twice_area > 0.0) || la == 0.0 || lb == 0.0 || lc == 0.0 {
        return ([0.0; 3], if twice_area.is_finite() { twice_area } else { 0.0 });
    }
    let d = twice_area.max(COT_EPS * (lb * lc).max(la * lc).max(la * lb));
    // corner a: (b−a)·(c−a); corner b: (c−b)·(a−b); corner c: (a−c)·(b−c)
    let cots = [dot(ab, ac) / d, -dot(bc, ab) / d, dot(ac, bc) / d];
    if cots.iter().all(|x| x.is_finite()) {
        (cots, twice_area)
    } else {
        ([0.0; 3], twice_area)
    }
}

/// Cotan edge weights w_e = ⋆1 = Σ (cot of the opposite corner)/2 (flows-spec §0.2;
/// conventions §8: a boundary side contributes 0) and barycentric vertex areas
/// A_i = Σ_{f∋i} A_f/3 (flows-spec §0.2), in one pass over the faces. Cotangents as in
/// [`face_cots`]. `positions` must be valid (checked by the caller).
pub(crate) fn cotan_weights_and_areas(mesh: &TriangleMesh, p: &[[f64; 3]], w: &mut Vec<f64>, area: &mut Vec<f64>) {
    w.clear();
    w.resize(mesh.n_edges(), 0.0);
    area.clear();
    area.resize(mesh.n_vertices(), 0.0);
    for (f, fe) in mesh.faces().iter().zip(mesh.face_edges()) {
        let [i, j, k] = [f[0] as usize, f[1] as usize, f[2] as usize];
        let (cots, twice_area) = face_cots(p[i], p[j], p[k]);
        // halfedge n (corner n → n+1) is opposite corner n+2
        for n in 0..3 {
            w[fe[n].0 as usize] += 0.5 * cots[(n + 2) % 3];
        }
        let third = twice_area / 6.0;
        area[i] += third;
        area[j] += third;
        area[k] += third;
    }
}

/// Edge lengths (self-loops 0).
pub(crate) fn edge_lengths(mesh: &TriangleMesh, p: &[[f64; 3]], out: &mut Vec<f64>) {
    out.clear();
    out.extend(mesh.edges().iter().map(|&[a, b]| norm(sub(p[b as usize], p[a as usize]))));
}

/// Edge weights and mass diagonal of `laplacian` at positions `p` (flows-spec §3.3):
/// cotan (⋆1, barycentric ⋆0); umbrella (1, valence); scale-dependent umbrella
/// (1/|e| with the floored reciprocal of conventions §7, Σ|e|/2).
pub(crate) fn weights_and_mass(
    laplacian: Laplacian,
    mesh: &TriangleMesh,
    p: &[[f64; 3]],
    w: &mut Vec<f64>,
    mass: &mut Vec<f64>,
    scratch: &mut Vec<f64>,
) {
    match laplacian {
        Laplacian::Cotan => cotan_weights_and_areas(mesh, p, w, mass),
        Laplacian::Umbrella => {
            // flows-spec §3.3 umbrella: weights 1, mass D = diag(valence)
            w.clear();
            w.resize(mesh.n_edges(), 1.0);
            mass.clear();
            mass.resize(mesh.n_vertices(), 0.0);
            for &[a, b] in mesh.edges() {
                if a != b {
                    mass[a as usize] += 1.0;
                    mass[b as usize] += 1.0;
                }
            }
        }
        Laplacian::ScaleUmbrella => {
            // flows-spec §3.3 scale-dependent: W_ij = 1/|e_ij|, G = diag(E_i/2)
            edge_lengths(mesh, p, scratch);
            *w = geometry::safe_reciprocals(scratch);
            mass.clear();
            mass.resize(mesh.n_vertices(), 0.0);
            for (&[a, b], &l) in mesh.edges().iter().zip(scratch.iter()) {
                if a != b {
                    mass[a as usize] += l / 2.0;
                    mass[b as usize] += l / 2.0;
                }
            }
        }
    }
}

/// Mass diagonal only (for the fixed-Laplacian mode, which rebuilds M each step).
pub(crate) fn mass_only(laplacian: Laplacian, mesh: &TriangleMesh, p: &[[f64; 3]], mass: &mut Vec<f64>) {
    let (mut w, mut s) = (Vec::new(), Vec::new());
    match laplacian {
        Laplacian::Cotan => {
            mass.clear();
            mass.resize(mesh.n_vertices(), 0.0);
            for f in mesh.faces() {
                let [i, j, k] = [f[0] as usize, f[1] as usize, f[2] as usize];
                let third = 0.5 * norm(cross(sub(p[j], p[i]), sub(p[k], p[i]))) / 3.0;
                mass[i] += third;
                mass[j] += third;
                mass[k] += third;
            }
        }
        _ => weights_and_mass(laplacian, mesh, p, &mut w, mass, &mut s),
    }
}

/// The pair (L, M) of flows-spec §3.3 for `laplacian` at `positions`: L as a CSC matrix
/// with the full symmetric pattern (vertex adjacency + diagonal; PSD, rows sum to 0) and
/// M as its diagonal. For inspection and tests; [`super::ImplicitMcf`] assembles the same
/// values in place.
///
/// Errors: [`FlowError::Geometry`] (positions do not fit the mesh).
pub fn laplacian_and_mass(
    mesh: &TriangleMesh,
    positions: &[[f64; 3]],
    laplacian: Laplacian,
) -> Result<(CscMatrix<f64>, Vec<f64>), FlowError> {
    geometry::validate(mesh, positions)?;
    let pat = SystemPattern::new(mesh);
    let (mut w, mut m, mut s, mut vals) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    weights_and_mass(laplacian, mesh, positions, &mut w, &mut m, &mut s);
    pat.laplacian_values(&w, mesh, 0.0, &mut vals);
    Ok((pat.matrix(vals), m))
}
