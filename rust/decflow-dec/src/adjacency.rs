//! The vertex adjacency of a triangle mesh as a CSC sparsity pattern: column v holds v and its
//! neighbours through non-loop edges, sorted, every diagonal stored. It is the pattern of every
//! vertex-based operator (Laplacians, M + tL, the 4×4-block Dirac matrix); the flows build their
//! value slots on it and reuse the symbolic factorisation because it depends on connectivity only.

use crate::TriangleMesh;

/// Full symmetric CSC pattern (both triangles) of the vertex adjacency plus the diagonal.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AdjacencyPattern {
    /// CSC column pointers (|V| + 1).
    pub col_ptr: Vec<usize>,
    /// CSC row indices, sorted per column.
    pub row_idx: Vec<usize>,
    /// `diag[v]` = position of (v, v).
    pub diag: Vec<usize>,
}

impl AdjacencyPattern {
    /// The pattern of `mesh` (self-loop edges add nothing).
    pub fn new(mesh: &TriangleMesh) -> Self {
        let n = mesh.n_vertices();
        let mut col_ptr = Vec::with_capacity(n + 1);
        col_ptr.push(0usize);
        let mut row_idx = Vec::with_capacity(n + 2 * mesh.n_edges());
        let mut diag = vec![0usize; n];
        let mut col: Vec<usize> = Vec::new();
        for v in 0..n {
            col.clear();
            col.push(v);
            for &e in mesh.vertex_edges(v) {
                let [a, b] = mesh.edges()[e as usize];
                if a != b {
                    col.push(if a as usize == v { b as usize } else { a as usize });
                }
            }
            col.sort_unstable();
            col.dedup();
            let start = row_idx.len();
            diag[v] = start + col.binary_search(&v).expect("diagonal is in its column");
            row_idx.extend_from_slice(&col);
            col_ptr.push(row_idx.len());
        }
        AdjacencyPattern { col_ptr, row_idx, diag }
    }

    /// Position of entry (`row`, `col`); panics if it is not in the pattern.
    pub fn position(&self, row: usize, col: usize) -> usize {
        let s = self.col_ptr[col];
        s + self.row_idx[s..self.col_ptr[col + 1]].binary_search(&row).expect("entry is in the pattern")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn icosphere_pattern_is_symmetric_with_every_diagonal() {
        let (m, _) = crate::generate::surfaces::icosphere(2);
        let p = AdjacencyPattern::new(&m);
        assert_eq!(p.row_idx.len(), m.n_vertices() + 2 * m.n_edges());
        for v in 0..m.n_vertices() {
            assert_eq!(p.row_idx[p.diag[v]], v);
            let col = &p.row_idx[p.col_ptr[v]..p.col_ptr[v + 1]];
            assert!(col.windows(2).all(|w| w[0] < w[1]));
            for &r in col {
                assert_eq!(p.row_idx[p.position(v, r)], v); // (v, r) exists: symmetric
            }
        }
    }
}
