//! Metric quantities of a triangle mesh: positions are passed separately from the
//! connectivity ([conv §1]). Formulas follow flows-spec §0.2.
//!
//! All functions validate the positions ([`GeometryError`]) and never return NaN or
//! ±∞: degenerate (zero-area) triangles follow the clamping rules of [conv §7]
//! (zero normals, zero cotangents, floors for reciprocals).

use crate::mesh::TriangleMesh;
use std::fmt;

/// Largest accepted |coordinate| (keeps quartic quantities such as ℓ²·ℓ² finite).
pub const MAX_COORD: f64 = 1e75;

/// Relative clamp for cotangents: |cot| ≤ 1/[`COT_EPS`] ([conv §7]).
pub const COT_EPS: f64 = 1e-8;

/// Why positions were refused.
#[derive(Clone, Debug, PartialEq)]
pub enum GeometryError {
    /// `got` positions for a mesh with `expected` vertices.
    PositionCount { expected: usize, got: usize },
    /// Vertex `vertex` has a NaN/∞ coordinate or one with |x| > [`MAX_COORD`].
    BadCoordinate { vertex: usize },
}

impl fmt::Display for GeometryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GeometryError::PositionCount { expected, got } => {
                write!(f, "{got} positions given for a mesh with {expected} vertices")
            }
            GeometryError::BadCoordinate { vertex } => {
                write!(f, "vertex {vertex} has a non-finite or too large coordinate")
            }
        }
    }
}
impl std::error::Error for GeometryError {}

/// Checks `positions.len() == n_vertices` and every coordinate finite, |x| ≤ MAX_COORD.
///
/// Errors: [`GeometryError::PositionCount`], [`GeometryError::BadCoordinate`].
pub fn validate(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<(), GeometryError> {
    if positions.len() != mesh.n_vertices() {
        return Err(GeometryError::PositionCount { expected: mesh.n_vertices(), got: positions.len() });
    }
    for (i, p) in positions.iter().enumerate() {
        if p.iter().any(|x| !x.is_finite() || x.abs() > MAX_COORD) {
            return Err(GeometryError::BadCoordinate { vertex: i });
        }
    }
    Ok(())
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// cot of the angle between `u` and `v`: (u·v)/|u×v|, clamped as in [conv §7]:
/// the denominator is at least `COT_EPS·|u||v|` (so |cot| ≤ 10⁸), and a zero-area
/// corner (|u×v| = 0) or a zero-length side gives 0.
pub fn cot_between(u: [f64; 3], v: [f64; 3]) -> f64 {
    let c = norm(cross(u, v));
    let scale = norm(u) * norm(v);
    if c == 0.0 || scale == 0.0 || !scale.is_finite() {
        return 0.0;
    }
    let r = dot(u, v) / c.max(COT_EPS * scale);
    if r.is_finite() {
        r
    } else {
        0.0
    }
}

/// Cotangents of the three corner angles of face f, `[cot at i, cot at j, cot at k]`
/// (the angle at corner n is opposite halfedge n+1: corner i is opposite j→k).
fn face_cots(p: &[[f64; 3]], f: [u32; 3]) -> [f64; 3] {
    let [a, b, c] = [p[f[0] as usize], p[f[1] as usize], p[f[2] as usize]];
    [cot_between(sub(b, a), sub(c, a)), cot_between(sub(c, b), sub(a, b)), cot_between(sub(a, c), sub(b, c))]
}

/// Per-face corner cotangents (see [`cot_between`] for clamping).
///
/// Errors: those of [`validate`].
pub fn corner_cotangents(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<Vec<[f64; 3]>, GeometryError> {
    validate(mesh, positions)?;
    Ok(mesh.faces().iter().map(|&f| face_cots(positions, f)).collect())
}

/// Face areas A_f = |(f_j−f_i)×(f_k−f_i)|/2 (flows-spec §0.2). Degenerate → 0.
///
/// Errors: those of [`validate`].
pub fn face_areas(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    validate(mesh, positions)?;
    Ok(mesh.faces().iter().map(|&f| face_area_unchecked(positions, f)).collect())
}

pub(crate) fn face_area_unchecked(p: &[[f64; 3]], f: [u32; 3]) -> f64 {
    let [a, b, c] = [p[f[0] as usize], p[f[1] as usize], p[f[2] as usize]];
    0.5 * norm(cross(sub(b, a), sub(c, a)))
}

/// Unit face normals, orientation (f_j−f_i)×(f_k−f_i) (CCW seen from outside is
/// outward, flows-spec §0.2). A zero-area face gets `[0, 0, 0]`.
///
/// Errors: those of [`validate`].
pub fn face_normals(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<Vec<[f64; 3]>, GeometryError> {
    validate(mesh, positions)?;
    Ok(mesh
        .faces()
        .iter()
        .map(|&f| {
            let p = positions;
            let n = cross(sub(p[f[1] as usize], p[f[0] as usize]), sub(p[f[2] as usize], p[f[0] as usize]));
            normalize_or_zero(n)
        })
        .collect())
}

fn normalize_or_zero(n: [f64; 3]) -> [f64; 3] {
    let l = norm(n);
    if l > 0.0 && l.is_finite() {
        [n[0] / l, n[1] / l, n[2] / l]
    } else {
        [0.0; 3]
    }
}

/// Area-weighted unit vertex normals: normalize(Σ_{f∋i} A_f n_f) (= Σ of the face
/// cross products). Vertices with no (non-degenerate) face get `[0, 0, 0]`.
///
/// Errors: those of [`validate`].
pub fn vertex_normals(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<Vec<[f64; 3]>, GeometryError> {
    validate(mesh, positions)?;
    let mut acc = vec![[0.0f64; 3]; mesh.n_vertices()];
    for &f in mesh.faces() {
        let p = positions;
        let n = cross(sub(p[f[1] as usize], p[f[0] as usize]), sub(p[f[2] as usize], p[f[0] as usize]));
        for &v in &f {
            for c in 0..3 {
                acc[v as usize][c] += n[c];
            }
        }
    }
    Ok(acc.into_iter().map(normalize_or_zero).collect())
}

/// Barycentric vertex areas A_i = (1/3) Σ_{f∋i} A_f (flows-spec §0.2, ⋆0 of the
/// fixtures). A face listing a vertex twice adds its share once per listing.
/// Unreferenced vertices get 0.
///
/// Errors: those of [`validate`].
pub fn barycentric_vertex_areas(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    let areas = face_areas(mesh, positions)?;
    let mut a = vec![0.0; mesh.n_vertices()];
    for (f, &ar) in mesh.faces().iter().zip(&areas) {
        for &v in f {
            a[v as usize] += ar / 3.0;
        }
    }
    Ok(a)
}

/// Circumcentric (Voronoi) vertex areas A_i = (1/8) Σ_j (cot α_ij + cot β_ij) ℓ_ij²
/// (flows-spec §0.2); may be negative on obtuse meshes. Cotangents clamped as in
/// [`cot_between`].
///
/// Errors: those of [`validate`].
pub fn circumcentric_vertex_areas(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    validate(mesh, positions)?;
    let p = positions;
    let mut a = vec![0.0; mesh.n_vertices()];
    for &f in mesh.faces() {
        let cots = face_cots(p, f);
        for n in 0..3 {
            // corner n is opposite the side (n+1, n+2)
            let (i, j) = (f[(n + 1) % 3] as usize, f[(n + 2) % 3] as usize);
            let l2 = dot(sub(p[i], p[j]), sub(p[i], p[j]));
            let w = cots[n] * l2 / 8.0;
            a[i] += w;
            a[j] += w;
        }
    }
    Ok(a)
}

/// Total area Σ_f A_f.
///
/// Errors: those of [`validate`].
pub fn total_area(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<f64, GeometryError> {
    Ok(face_areas(mesh, positions)?.iter().sum())
}

/// Enclosed volume V = (1/6) Σ_{faces ijk} f_i·(f_j×f_k) (flows-spec §0.2;
/// meaningful for closed, consistently oriented meshes, positive for outward faces).
///
/// Errors: those of [`validate`].
pub fn enclosed_volume(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<f64, GeometryError> {
    validate(mesh, positions)?;
    let p = positions;
    Ok(mesh.faces().iter().map(|&f| dot(p[f[0] as usize], cross(p[f[1] as usize], p[f[2] as usize]))).sum::<f64>()
        / 6.0)
}

/// Edge lengths ℓ_e, in edge order ([conv §3]).
///
/// Errors: those of [`validate`].
pub fn edge_lengths(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    validate(mesh, positions)?;
    Ok(mesh.edges().iter().map(|&[t, h]| norm(sub(positions[h as usize], positions[t as usize]))).collect())
}

/// Mean edge length h (0 for a mesh without edges).
///
/// Errors: those of [`validate`].
pub fn mean_edge_length(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<f64, GeometryError> {
    let l = edge_lengths(mesh, positions)?;
    Ok(if l.is_empty() { 0.0 } else { l.iter().sum::<f64>() / l.len() as f64 })
}

/// Reciprocals that stay finite ([conv §7]): 1/x, with |x| raised to at least
/// `floor = 1e-12 · mean |x|` over the non-zero entries (floor = 1e-12 if all are 0);
/// the sign is kept (0 counts as +).
pub fn safe_reciprocals(x: &[f64]) -> Vec<f64> {
    let nz: Vec<f64> = x.iter().map(|v| v.abs()).filter(|&v| v > 0.0).collect();
    let mean = if nz.is_empty() { 1.0 } else { nz.iter().sum::<f64>() / nz.len() as f64 };
    let floor = (1e-12 * mean).max(f64::MIN_POSITIVE * 1e20);
    x.iter()
        .map(|&v| {
            let m = v.abs().max(floor);
            let r = if v < 0.0 { -1.0 / m } else { 1.0 / m };
            if r.is_finite() {
                r
            } else {
                0.0
            }
        })
        .collect()
}
