//! Mean curvature per vertex and Willmore energy, for colouring and the "smoothness"
//! plot (flows-spec §0.2).
//!
//! * (Lf)_i = Σ_j w_ij (f_i − f_j) with the cotan weights w (L = −C, so (Cf)_i = −(Lf)_i);
//! * H_i = −⟨N_i, (Cf)_i⟩/(2A_i) = ⟨N_i, (Lf)_i⟩/(2A_i) (flows-spec §0.2 sign: a round
//!   sphere of radius r has H = 1/r > 0 with outward CCW faces), A_i barycentric, N_i the
//!   area-weighted vertex normal of the same face orientation
//!   ([`decflow_dec::geometry::vertex_normals`]);
//! * W = Σ_i H_i² A_i (flows-spec §0.2: 4π for a round sphere, ≈ 12.55 on a level-4
//!   icosphere). W is the **smoothness measure** of the Surfaces lab: scale-invariant,
//!   ≥ 4π on closed surfaces, decreasing under the flows.
//!
//! The cotan operator is used whatever Laplacian drives the flow, so H is the geometric
//! mean curvature. Vertices with A_i = 0 (unreferenced, or only degenerate faces) get
//! H = 0 and contribute nothing. On boundary vertices H is still ⟨N, Lf⟩/(2A), which
//! includes the boundary's in-plane term projected on N (0 for a flat boundary).

use super::operators::cotan_weights_and_areas;
use decflow_dec::geometry::{self, GeometryError};
use decflow_dec::TriangleMesh;

/// Signed mean curvature H_i per vertex (module docs).
///
/// Errors: [`GeometryError`] (positions do not fit the mesh).
pub fn mean_curvature(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    Ok(mean_curvature_and_area(mesh, positions)?.0)
}

/// (H_i, barycentric A_i) per vertex.
///
/// Errors: [`GeometryError`].
pub fn mean_curvature_and_area(
    mesh: &TriangleMesh,
    positions: &[[f64; 3]],
) -> Result<(Vec<f64>, Vec<f64>), GeometryError> {
    let normals = geometry::vertex_normals(mesh, positions)?;
    let (mut w, mut area) = (Vec::new(), Vec::new());
    cotan_weights_and_areas(mesh, positions, &mut w, &mut area);
    let p = positions;
    let mut lf = vec![[0.0f64; 3]; mesh.n_vertices()];
    for (&[a, b], &we) in mesh.edges().iter().zip(&w) {
        if a == b {
            continue;
        }
        let (a, b) = (a as usize, b as usize);
        for c in 0..3 {
            let d = we * (p[a][c] - p[b][c]);
            lf[a][c] += d;
            lf[b][c] -= d;
        }
    }
    let h = (0..mesh.n_vertices())
        .map(|i| {
            if area[i] > 0.0 {
                let n = normals[i];
                // flows-spec §0.2: H_i = −⟨N_i, (C f)_i⟩ / (2 A_i), C = −L
                let v = (n[0] * lf[i][0] + n[1] * lf[i][1] + n[2] * lf[i][2]) / (2.0 * area[i]);
                if v.is_finite() {
                    v
                } else {
                    0.0
                }
            } else {
                0.0
            }
        })
        .collect();
    Ok((h, area))
}

/// Discrete Willmore energy W = Σ_i H_i² A_i (flows-spec §0.2).
///
/// Errors: [`GeometryError`].
pub fn willmore_energy(mesh: &TriangleMesh, positions: &[[f64; 3]]) -> Result<f64, GeometryError> {
    let (h, a) = mean_curvature_and_area(mesh, positions)?;
    Ok(h.iter().zip(&a).map(|(h, a)| h * h * a).sum())
}
