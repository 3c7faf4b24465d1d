//! Exterior derivative on a triangle mesh, DDG conventions ([conv §3]).
//!
//! * d0 (|E|×|V|): row e has −1 at `edges[e][0]` (tail) and +1 at `edges[e][1]` (head);
//!   (d0 φ)_e = φ(head) − φ(tail) — the coboundary of seed §1.4 (Stokes on an edge).
//! * d1 (|F|×|E|): row f has the signs s of `face_edges[f]` (+1 where the face's
//!   halfedge runs tail→head of the edge).
//! * d1·d0 = 0 exactly (each face boundary is a closed loop), checked in tests with
//!   exact integer products ([`IntMatrix::mul`]).
//!
//! These equal ∂₁ᵀ and ∂₂ᵀ of the mesh as a [`crate::cells::CellComplex`].

use crate::intmatrix::IntMatrix;
use crate::mesh::TriangleMesh;
use nalgebra_sparse::CscMatrix;

/// d0 as exact integers. A self-loop edge (repeated vertex in a face) has a zero row.
pub fn d0_int(mesh: &TriangleMesh) -> IntMatrix {
    let mut t = Vec::with_capacity(2 * mesh.n_edges());
    for (e, &[a, b]) in mesh.edges().iter().enumerate() {
        t.push((e, a as usize, -1));
        t.push((e, b as usize, 1));
    }
    IntMatrix::from_triplets(mesh.n_edges(), mesh.n_vertices(), &t)
}

/// d1 as exact integers (a face using an edge twice gets the summed sign).
pub fn d1_int(mesh: &TriangleMesh) -> IntMatrix {
    let mut t = Vec::with_capacity(3 * mesh.n_faces());
    for (f, fe) in mesh.face_edges().iter().enumerate() {
        for &(e, s) in fe {
            t.push((f, e as usize, s as i32));
        }
    }
    IntMatrix::from_triplets(mesh.n_faces(), mesh.n_edges(), &t)
}

/// d0 as `CscMatrix<f64>`.
pub fn d0(mesh: &TriangleMesh) -> CscMatrix<f64> {
    d0_int(mesh).to_csc()
}

/// d1 as `CscMatrix<f64>`.
pub fn d1(mesh: &TriangleMesh) -> CscMatrix<f64> {
    d1_int(mesh).to_csc()
}
