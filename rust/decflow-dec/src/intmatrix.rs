//! Sparse integer matrices in compressed-column form: the exact form of the
//! boundary ∂ₖ and coboundary dₖ operators ([conv §3]).
//!
//! Entries are small integers (±1 for boundary matrices). [`IntMatrix::to_csc`]
//! converts to the `nalgebra_sparse::CscMatrix<f64>` used by the numerical code and
//! [`IntMatrix::triplets`] lists `(row, col, value)` exactly as the DDG fixtures do.

use nalgebra_sparse::CscMatrix;

/// A sparse integer matrix, column-compressed, rows sorted inside each column,
/// no stored zeros.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IntMatrix {
    nrows: usize,
    ncols: usize,
    col_ptr: Vec<usize>,
    rows: Vec<u32>,
    vals: Vec<i32>,
}

impl IntMatrix {
    /// Builds from triplets `(row, col, value)`; duplicates are summed and zeros dropped.
    ///
    /// Panics only on a programming error: a triplet outside `nrows × ncols`.
    pub fn from_triplets(nrows: usize, ncols: usize, triplets: &[(usize, usize, i32)]) -> Self {
        let mut t: Vec<(usize, usize, i32)> = triplets.to_vec();
        for &(r, c, _) in &t {
            assert!(r < nrows && c < ncols, "IntMatrix triplet ({r},{c}) out of {nrows}x{ncols}");
        }
        t.sort_unstable_by_key(|&(r, c, _)| (c, r));
        let mut col_ptr = vec![0usize; ncols + 1];
        let mut rows = Vec::with_capacity(t.len());
        let mut vals: Vec<i32> = Vec::with_capacity(t.len());
        let mut cols_of: Vec<usize> = Vec::with_capacity(t.len());
        let mut i = 0;
        while i < t.len() {
            let (r, c, mut v) = t[i];
            i += 1;
            while i < t.len() && t[i].0 == r && t[i].1 == c {
                v += t[i].2;
                i += 1;
            }
            if v != 0 {
                rows.push(r as u32);
                vals.push(v);
                cols_of.push(c);
            }
        }
        for &c in &cols_of {
            col_ptr[c + 1] += 1;
        }
        for c in 0..ncols {
            col_ptr[c + 1] += col_ptr[c];
        }
        IntMatrix { nrows, ncols, col_ptr, rows, vals }
    }

    /// Number of rows.
    pub fn nrows(&self) -> usize {
        self.nrows
    }
    /// Number of columns.
    pub fn ncols(&self) -> usize {
        self.ncols
    }
    /// Number of stored (non-zero) entries.
    pub fn nnz(&self) -> usize {
        self.vals.len()
    }
    /// Column `j` as `(rows, values)`, rows increasing.
    pub fn col(&self, j: usize) -> (&[u32], &[i32]) {
        let (a, b) = (self.col_ptr[j], self.col_ptr[j + 1]);
        (&self.rows[a..b], &self.vals[a..b])
    }
    /// All entries as `(row, col, value)`, column-major.
    pub fn triplets(&self) -> Vec<(usize, usize, i32)> {
        let mut out = Vec::with_capacity(self.nnz());
        for j in 0..self.ncols {
            let (r, v) = self.col(j);
            for k in 0..r.len() {
                out.push((r[k] as usize, j, v[k]));
            }
        }
        out
    }
    /// The transpose (dₖ = ∂ₖ₊₁ᵀ, [conv §3]).
    pub fn transpose(&self) -> IntMatrix {
        let t: Vec<(usize, usize, i32)> = self.triplets().into_iter().map(|(r, c, v)| (c, r, v)).collect();
        IntMatrix::from_triplets(self.ncols, self.nrows, &t)
    }
    /// Product `self · other` (exact integer arithmetic); used to check d∘d = 0.
    ///
    /// Panics if the inner dimensions differ (programming error).
    pub fn mul(&self, other: &IntMatrix) -> IntMatrix {
        assert_eq!(self.ncols, other.nrows, "IntMatrix::mul dimension mismatch");
        let mut t = Vec::new();
        for j in 0..other.ncols {
            let (ok, ov) = other.col(j);
            for (k, &m) in ok.iter().enumerate() {
                let (sr, sv) = self.col(m as usize);
                for (q, &r) in sr.iter().enumerate() {
                    t.push((r as usize, j, sv[q] * ov[k]));
                }
            }
        }
        IntMatrix::from_triplets(self.nrows, other.ncols, &t)
    }
    /// `y = self · x` for a real vector (length `ncols`; panics otherwise).
    pub fn mul_vec_f64(&self, x: &[f64]) -> Vec<f64> {
        assert_eq!(x.len(), self.ncols, "IntMatrix::mul_vec_f64 length mismatch");
        let mut y = vec![0.0; self.nrows];
        for j in 0..self.ncols {
            let (r, v) = self.col(j);
            for k in 0..r.len() {
                y[r[k] as usize] += v[k] as f64 * x[j];
            }
        }
        y
    }
    /// `y = self · x` for an integer vector (length `ncols`; panics otherwise).
    pub fn mul_vec_i64(&self, x: &[i64]) -> Vec<i64> {
        assert_eq!(x.len(), self.ncols, "IntMatrix::mul_vec_i64 length mismatch");
        let mut y = vec![0i64; self.nrows];
        for j in 0..self.ncols {
            let (r, v) = self.col(j);
            for k in 0..r.len() {
                y[r[k] as usize] += v[k] as i64 * x[j];
            }
        }
        y
    }
    /// `y = selfᵀ · x` for a real vector (length `nrows`; panics otherwise).
    pub fn tr_mul_vec_f64(&self, x: &[f64]) -> Vec<f64> {
        assert_eq!(x.len(), self.nrows, "IntMatrix::tr_mul_vec_f64 length mismatch");
        (0..self.ncols)
            .map(|j| {
                let (r, v) = self.col(j);
                r.iter().zip(v).map(|(&r, &v)| v as f64 * x[r as usize]).sum()
            })
            .collect()
    }
    /// Converts to `CscMatrix<f64>` with the same pattern.
    pub fn to_csc(&self) -> CscMatrix<f64> {
        CscMatrix::try_from_csc_data(
            self.nrows,
            self.ncols,
            self.col_ptr.clone(),
            self.rows.iter().map(|&r| r as usize).collect(),
            self.vals.iter().map(|&v| v as f64).collect(),
        )
        .expect("IntMatrix keeps a valid CSC structure")
    }
}
