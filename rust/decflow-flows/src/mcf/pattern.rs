//! The fixed sparsity pattern of the MCF system (flows-spec §3.3: "the vertex adjacency
//! plus the diagonal"; the symbolic factorisation is reused because it never changes).
//!
//! Column j holds row j and the rows of j's neighbours through non-loop mesh edges,
//! sorted — the full symmetric pattern, every diagonal entry stored (also for unreferenced
//! vertices, which get identity rows). For each mesh edge the two value slots (b, a) and
//! (a, b) are precomputed, so assembling L or M + tL after the first step only overwrites
//! values in place (no triplets, no sorting).

use decflow_dec::adjacency::AdjacencyPattern;
use decflow_dec::TriangleMesh;
use nalgebra_sparse::CscMatrix;

/// Slot value for a self-loop edge (no matrix entry).
pub(crate) const NO_SLOT: usize = usize::MAX;

/// CSC pattern plus per-edge and per-vertex value positions.
#[derive(Clone, Debug)]
pub(crate) struct SystemPattern {
    pub col_ptr: Vec<usize>,
    pub row_idx: Vec<usize>,
    /// `diag[i]` = position of (i, i) in the values array.
    pub diag: Vec<usize>,
    /// `edge[e] = [pos of (head, tail), pos of (tail, head)]`, or [`NO_SLOT`] for a loop.
    pub edge: Vec<[usize; 2]>,
}

impl SystemPattern {
    pub fn new(mesh: &TriangleMesh) -> Self {
        let p = AdjacencyPattern::new(mesh);
        let edge = mesh
            .edges()
            .iter()
            .map(|&[a, b]| {
                let (a, b) = (a as usize, b as usize);
                if a == b {
                    [NO_SLOT, NO_SLOT]
                } else {
                    [p.position(b, a), p.position(a, b)]
                }
            })
            .collect();
        SystemPattern { col_ptr: p.col_ptr, row_idx: p.row_idx, diag: p.diag, edge }
    }

    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// A CSC matrix with this pattern and the given values.
    pub fn matrix(&self, values: Vec<f64>) -> CscMatrix<f64> {
        let n = self.diag.len();
        CscMatrix::try_from_csc_data(n, n, self.col_ptr.clone(), self.row_idx.clone(), values)
            .expect("pattern is a valid sorted CSC pattern")
    }

    /// L values from per-edge weights: (L)_ab = (L)_ba = −w_e, (L)_ii = Σ w + `shift`
    /// (conventions §9: diagonal +Σw, off-diagonal −w).
    pub fn laplacian_values(&self, w: &[f64], mesh: &TriangleMesh, shift: f64, out: &mut Vec<f64>) {
        out.clear();
        out.resize(self.nnz(), 0.0);
        for &d in &self.diag {
            out[d] = shift;
        }
        for ((slots, &we), &[a, b]) in self.edge.iter().zip(w).zip(mesh.edges()) {
            if slots[0] == NO_SLOT {
                continue;
            }
            out[slots[0]] = -we;
            out[slots[1]] = -we;
            out[self.diag[a as usize]] += we;
            out[self.diag[b as usize]] += we;
        }
    }
}
