//! The common incidence interface of [`SimplicialComplex`] and [`TriangleMesh`]
//! (each with its own numbering and orientation, [conv §2–3]), used by typed
//! chains/cochains ([`crate::chain`]) and sub-complex operators ([`crate::subcomplex`]).

use crate::complex::SimplicialComplex;
use crate::intmatrix::IntMatrix;
use crate::mesh::TriangleMesh;

/// A finite oriented cell complex given by its signed facet incidences.
pub trait CellComplex {
    /// Top dimension (2 for a triangle mesh).
    fn top_dim(&self) -> usize;
    /// Number of k-cells (0 for k > top_dim).
    fn cell_count(&self, k: usize) -> usize;
    /// Signed facets `(index of (k−1)-cell, ±1)` of k-cell `i` (k ≥ 1).
    /// Panics if k = 0, k > top_dim or `i` out of range.
    fn facets_of(&self, k: usize, i: usize) -> Vec<(usize, i32)>;
    /// ∂ₖ as an exact integer matrix n_{k−1} × n_k (duplicates summed).
    fn boundary_matrix(&self, k: usize) -> IntMatrix {
        if k == 0 || k > self.top_dim() {
            return IntMatrix::from_triplets(self.cell_count(k.saturating_sub(1)), self.cell_count(k), &[]);
        }
        let mut t = Vec::new();
        for i in 0..self.cell_count(k) {
            for (f, s) in self.facets_of(k, i) {
                t.push((f, i, s));
            }
        }
        IntMatrix::from_triplets(self.cell_count(k - 1), self.cell_count(k), &t)
    }
}

impl CellComplex for SimplicialComplex {
    fn top_dim(&self) -> usize {
        self.dim()
    }
    fn cell_count(&self, k: usize) -> usize {
        self.count(k)
    }
    fn facets_of(&self, k: usize, i: usize) -> Vec<(usize, i32)> {
        self.facets(k, i)
    }
    fn boundary_matrix(&self, k: usize) -> IntMatrix {
        self.boundary_int(k)
    }
}

impl CellComplex for TriangleMesh {
    fn top_dim(&self) -> usize {
        2
    }
    fn cell_count(&self, k: usize) -> usize {
        match k {
            0 => self.n_vertices(),
            1 => self.n_edges(),
            2 => self.n_faces(),
            _ => 0,
        }
    }
    /// Edge e: `[(tail, −1), (head, +1)]`; face f: its `face_edges` signs ([conv §3]).
    fn facets_of(&self, k: usize, i: usize) -> Vec<(usize, i32)> {
        match k {
            1 => {
                let [t, h] = self.edges()[i];
                vec![(t as usize, -1), (h as usize, 1)]
            }
            2 => self.face_edges()[i].iter().map(|&(e, s)| (e as usize, s as i32)).collect(),
            _ => panic!("TriangleMesh has no facets in dimension {k}"),
        }
    }
}
