//! Vertex Laplacians, all positive semidefinite ([conv §9]; flows-spec §0.2, §3.3).
//!
//! * cotan: L = d0ᵀ ⋆1 d0, built literally as that sparse product. Diagonal +Σw,
//!   off-diagonal −w_ij, w = (cot α + cot β)/2; L = −C of flows-spec §0.2 (C is NSD).
//!   Mass: ⋆0 ([`super::hodge::star0`]). Rows sum to 0, constants are in the kernel.
//! * umbrella (graph Laplacian): L = D − A (A = vertex adjacency through the mesh
//!   edges, self-loops ignored, D = diag(valence)); mass D (flows-spec §3.3).
//! * scale-dependent umbrella: W_ij = 1/|e_ij|, L = diag(W·1) − W, mass
//!   G = diag(E_i/2) with E_i = Σ_j |e_ij| (flows-spec §3.3). A zero-length edge uses
//!   the floored reciprocal of [conv §7].
//!
//! The flow step of flows-spec §3.3 is then (M + τL) f' = M f with the pair (L, M).

use super::{diag_csc, exterior, hodge};
use crate::geometry::{self, GeometryError};
use crate::mesh::TriangleMesh;
use nalgebra_sparse::{CooMatrix, CscMatrix};

/// Cotan Laplacian d0ᵀ⋆1d0 (PSD sign). Errors: those of [`geometry::validate`].
pub fn cotan_laplacian(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<CscMatrix<f64>, GeometryError> {
    let d0 = exterior::d0(mesh);
    let s1 = hodge::star1(mesh, p)?;
    let d0t = d0.transpose();
    Ok(&(&d0t * &s1) * &d0)
}

fn edge_weight_laplacian(mesh: &TriangleMesh, w: &[f64]) -> CscMatrix<f64> {
    let n = mesh.n_vertices();
    let mut coo = CooMatrix::new(n, n);
    let mut diag = vec![0.0; n];
    for (&[a, b], &we) in mesh.edges().iter().zip(w) {
        if a == b {
            continue;
        }
        let (a, b) = (a as usize, b as usize);
        coo.push(a, b, -we);
        coo.push(b, a, -we);
        diag[a] += we;
        diag[b] += we;
    }
    for (i, &d) in diag.iter().enumerate() {
        coo.push(i, i, d);
    }
    CscMatrix::from(&coo)
}

/// Umbrella (graph) Laplacian D − A. Topological: needs no positions.
pub fn umbrella_laplacian(mesh: &TriangleMesh) -> CscMatrix<f64> {
    edge_weight_laplacian(mesh, &vec![1.0; mesh.n_edges()])
}

/// Umbrella mass D = diag(valence) (number of distinct non-loop edges at i).
pub fn umbrella_mass_diag(mesh: &TriangleMesh) -> Vec<f64> {
    let mut d = vec![0.0; mesh.n_vertices()];
    for &[a, b] in mesh.edges() {
        if a != b {
            d[a as usize] += 1.0;
            d[b as usize] += 1.0;
        }
    }
    d
}

/// Umbrella mass as a sparse diagonal matrix.
pub fn umbrella_mass(mesh: &TriangleMesh) -> CscMatrix<f64> {
    diag_csc(&umbrella_mass_diag(mesh))
}

/// Scale-dependent umbrella L = diag(W·1) − W, W_ij = 1/|e_ij|.
/// Errors: those of [`geometry::validate`].
pub fn scale_dependent_laplacian(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<CscMatrix<f64>, GeometryError> {
    let l = geometry::edge_lengths(mesh, p)?;
    Ok(edge_weight_laplacian(mesh, &geometry::safe_reciprocals(&l)))
}

/// Scale-dependent mass G = diag(Σ_j |e_ij| / 2). Errors: those of [`geometry::validate`].
pub fn scale_dependent_mass_diag(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<Vec<f64>, GeometryError> {
    let l = geometry::edge_lengths(mesh, p)?;
    let mut g = vec![0.0; mesh.n_vertices()];
    for (&[a, b], &le) in mesh.edges().iter().zip(&l) {
        if a != b {
            g[a as usize] += le / 2.0;
            g[b as usize] += le / 2.0;
        }
    }
    Ok(g)
}

/// G as a sparse diagonal matrix. Errors: those of [`geometry::validate`].
pub fn scale_dependent_mass(mesh: &TriangleMesh, p: &[[f64; 3]]) -> Result<CscMatrix<f64>, GeometryError> {
    Ok(diag_csc(&scale_dependent_mass_diag(mesh, p)?))
}
