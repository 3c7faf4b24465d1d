//! Diagonal Hodge stars on a triangle mesh ([conv §8]; DDG fixture README).
//!
//! * ⋆0: dual vertex areas, [`DualArea::Barycentric`] (Σ adjacent face areas / 3,
//!   the fixtures' and flows-spec §0.2 choice) or [`DualArea::Circumcentric`]
//!   ((1/8)Σ(cot α + cot β)ℓ², can be ≤ 0 on obtuse meshes).
//! * ⋆1: (cot α + cot β)/2 with α, β the angles opposite the edge; a boundary side
//!   contributes 0, an edge with > 2 faces sums all its opposite angles.
//! * ⋆2: 1/A_f; a zero-area face gets the finite value 1/floor ([conv §7],
//!   [`crate::geometry::safe_reciprocals`]).
//!
//! Inverses use [`crate::geometry::safe_reciprocals`] as well, so no value is ever ±∞.
//! Each star exists as a diagonal `Vec<f64>` and as a `CscMatrix<f64>`.

use super::diag_csc;
use crate::geometry::{self, GeometryError};
use crate::mesh::TriangleMesh;
use nalgebra_sparse::CscMatrix;

/// Which dual cell defines ⋆0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DualArea {
    /// A_i = (1/3) Σ_{f∋i} A_f (default; fixtures, flows-spec §0.2).
    #[default]
    Barycentric,
    /// A_i = (1/8) Σ_j (cot α_ij + cot β_ij) ℓ_ij².
    Circumcentric,
}

/// ⋆0 diagonal. Errors: those of [`geometry::validate`].
pub fn star0_diag(mesh: &TriangleMesh, p: &[[f64; 3]], kind: DualArea) -> Result<Vec<f64>, GeometryError> {
    match kind {
        DualArea::Barycentric => geometry::barycentric_vertex_areas(mesh, p),
        DualArea::Circumcentric => geometry::circumcentric_vertex_areas(mesh, p),
    }
}

/// ⋆1 diagonal: (cot α + cot β)/2 per edge (clamped cotangents, [conv §7]).
/// Errors: those of [`geometry::validate`].
pub fn star1_diag(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    let cots = geometry::corner_cotangents(mesh, p)?;
    let mut w = vec![0.0; mesh.n_edges()];
    for (fe, c) in mesh.face_edges().iter().zip(&cots) {
        // halfedge n (corner n → n+1) is opposite corner n+2
        for n in 0..3 {
            w[fe[n].0 as usize] += 0.5 * c[(n + 2) % 3];
        }
    }
    Ok(w)
}

/// ⋆2 diagonal: 1/A_f with the [conv §7] floor. Errors: those of [`geometry::validate`].
pub fn star2_diag(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    Ok(geometry::safe_reciprocals(&geometry::face_areas(mesh, p)?))
}

/// ⋆0⁻¹ diagonal (floored reciprocals). Errors: those of [`geometry::validate`].
pub fn star0_inv_diag(mesh: &TriangleMesh, p: &[[f64; 3]], kind: DualArea) -> Result<Vec<f64>, GeometryError> {
    Ok(geometry::safe_reciprocals(&star0_diag(mesh, p, kind)?))
}

/// ⋆1⁻¹ diagonal (floored reciprocals; ⋆1 may be 0 or negative).
/// Errors: those of [`geometry::validate`].
pub fn star1_inv_diag(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    Ok(geometry::safe_reciprocals(&star1_diag(mesh, p)?))
}

/// ⋆2⁻¹ diagonal = face areas (exact inverse of 1/A; 0 for a degenerate face).
/// Errors: those of [`geometry::validate`].
pub fn star2_inv_diag(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    geometry::face_areas(mesh, p)
}

/// ⋆0 as a sparse diagonal matrix. Errors: those of [`geometry::validate`].
pub fn star0(mesh: &TriangleMesh, p: &[[f64; 3]], kind: DualArea) -> Result<CscMatrix<f64>, GeometryError> {
    Ok(diag_csc(&star0_diag(mesh, p, kind)?))
}
/// ⋆1 as a sparse diagonal matrix. Errors: those of [`geometry::validate`].
pub fn star1(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<CscMatrix<f64>, GeometryError> {
    Ok(diag_csc(&star1_diag(mesh, p)?))
}
/// ⋆2 as a sparse diagonal matrix. Errors: those of [`geometry::validate`].
pub fn star2(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<CscMatrix<f64>, GeometryError> {
    Ok(diag_csc(&star2_diag(mesh, p)?))
}
/// ⋆0⁻¹ as a sparse diagonal matrix. Errors: those of [`geometry::validate`].
pub fn star0_inv(mesh: &TriangleMesh, p: &[[f64; 3]], kind: DualArea) -> Result<CscMatrix<f64>, GeometryError> {
    Ok(diag_csc(&star0_inv_diag(mesh, p, kind)?))
}
/// ⋆1⁻¹ as a sparse diagonal matrix. Errors: those of [`geometry::validate`].
pub fn star1_inv(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<CscMatrix<f64>, GeometryError> {
    Ok(diag_csc(&star1_inv_diag(mesh, p)?))
}
/// ⋆2⁻¹ as a sparse diagonal matrix. Errors: those of [`geometry::validate`].
pub fn star2_inv(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<CscMatrix<f64>, GeometryError> {
    Ok(diag_csc(&star2_inv_diag(mesh, p)?))
}
