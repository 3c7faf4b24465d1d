//! Sparse SPD direct solver: faer's sparse Cholesky LLᵀ (AMD ordering, supernodal or
//! simplicial chosen by faer), with the symbolic analysis computed once per sparsity
//! pattern and reused by every numeric refactorisation (docs/solvers.md#solver-cholesky: "analyse once per
//! connectivity, refactor each step with the saved symbolic"; docs/solvers.md#solver-systems, docs/mcf.md#mcf-system).
//!
//! # Hand-off from nalgebra-sparse to faer (no copy)
//! The matrix lives in a nalgebra-sparse [`CscMatrix<f64>`] holding the *full* symmetric
//! pattern (both triangles, sorted row indices, as nalgebra-sparse guarantees). Its three
//! CSC arrays (`col_offsets`, `row_indices`, `values`, all `usize` / `f64`) are wrapped
//! as a faer `SymbolicSparseColMatRef<usize>` / `SparseColMatRef<usize, f64>` view:
//! **no copy is made on our side**. We pass `Side::Lower`: faer reads only the entries
//! with row ≥ column and ignores the strict upper triangle (faer's "only the provided side
//! is accessed"). Because of the AMD permutation faer itself writes the permuted lower
//! triangle into its scratch buffer inside each numeric factorisation — that is part of
//! faer's algorithm, not a conversion of ours.
//!
//! The factor values, the factorisation scratch and the solve scratch are kept between
//! calls, so a refactorisation allocates nothing after the first one.
//!
//! # Counters (for "symbolic reused" in step reports)
//! [`CholeskySolver::stats`] counts analyses, numeric factorisations, numeric reuses
//! (same pattern *and* same values as the last factorisation: nothing to do) and solves;
//! [`FactorInfo`] says what one [`CholeskySolver::factor`] call did. Timing is left to the
//! caller (no `std::time` on wasm32-unknown-unknown): call [`CholeskySolver::analyse`],
//! [`CholeskySolver::factor`] and [`CholeskySolver::solve_in_place`] separately and time
//! them.

use super::error::{check_finite, SolveError};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltError;
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky, SymbolicCholeskyRaw,
    SymmetricOrdering,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Side};
use nalgebra::DMatrix;
use nalgebra_sparse::CscMatrix;

/// What one [`CholeskySolver::factor`] call did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FactorInfo {
    /// A new symbolic analysis (AMD ordering + elimination tree + supernodes) was computed:
    /// first call, or the sparsity pattern changed.
    pub analysed: bool,
    /// The saved symbolic analysis was reused (= `!analysed`).
    pub symbolic_reused: bool,
    /// Pattern and values equal those of the last successful factorisation, so the
    /// numeric factor was kept as it is (no work).
    pub numeric_reused: bool,
}

/// Running totals of a [`CholeskySolver`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CholeskyStats {
    /// Symbolic analyses computed.
    pub analyses: usize,
    /// Numeric factorisations computed.
    pub factorizations: usize,
    /// `factor` calls that found nothing to do (same pattern and values).
    pub numeric_reuses: usize,
    /// Solve calls (each may have several right-hand sides).
    pub solves: usize,
    /// faer chose the supernodal (true) or simplicial (false) code for the current pattern.
    pub supernodal: bool,
    /// Stored values of the factor L (fill-in included) for the current pattern.
    pub factor_len: usize,
    /// Order n of the current pattern.
    pub n: usize,
    /// Stored entries of the analysed matrix (both triangles).
    pub matrix_nnz: usize,
}

/// Sparse SPD direct solver (module docs): analyse once per pattern, refactor per step.
#[derive(Default)]
pub struct CholeskySolver {
    symbolic: Option<SymbolicCholesky<usize>>,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    factored_values: Vec<f64>,
    l_values: Vec<f64>,
    factor_mem: Option<MemBuffer>,
    solve_mem: Option<(usize, MemBuffer)>,
    factored: bool,
    stats: CholeskyStats,
    /// Refuse factors (values plus faer's workspace) larger than this many bytes.
    memory_limit: Option<usize>,
}

/// Vec of `len` zeros, or [`SolveError::OutOfMemory`] when the allocator says no (on wasm32:
/// the 4 GiB linear memory cannot grow that far) instead of aborting.
fn try_zeros(len: usize, what: &'static str) -> Result<Vec<f64>, SolveError> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| SolveError::OutOfMemory { what, bytes: len.saturating_mul(8) })?;
    v.resize(len, 0.0);
    Ok(v)
}

impl std::fmt::Debug for CholeskySolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CholeskySolver").field("factored", &self.factored).field("stats", &self.stats).finish()
    }
}

fn symbolic_view(a: &CscMatrix<f64>) -> SymbolicSparseColMatRef<'_, usize> {
    // nalgebra-sparse guarantees sorted, unique, in-range row indices per column, which is
    // exactly faer's invariant; `new_checked` verifies it in O(nnz) (no copy).
    SymbolicSparseColMatRef::new_checked(a.nrows(), a.ncols(), a.col_offsets(), None, a.row_indices())
}

impl CholeskySolver {
    /// An empty solver (nothing analysed yet).
    pub fn new() -> Self {
        Self::default()
    }

    /// Refuse, with [`SolveError::OutOfMemory`], any factor whose values plus workspace
    /// exceed `bytes` (`None`: only the allocator decides, the default).
    pub fn set_memory_limit(&mut self, bytes: Option<usize>) {
        self.memory_limit = bytes;
    }

    /// Running totals (module docs).
    pub fn stats(&self) -> CholeskyStats {
        self.stats
    }

    /// True when a symbolic analysis is stored.
    pub fn is_analysed(&self) -> bool {
        self.symbolic.is_some()
    }

    /// True when a numeric factor is ready for [`Self::solve_in_place`].
    pub fn is_factored(&self) -> bool {
        self.factored
    }

    /// True when `a` has exactly the sparsity pattern of the stored analysis.
    pub fn same_pattern(&self, a: &CscMatrix<f64>) -> bool {
        self.symbolic.is_some() && self.col_ptr == a.col_offsets() && self.row_idx == a.row_indices()
    }

    /// True when a factor is stored and `values` equal the values it was computed from.
    pub fn factored_values_equal(&self, values: &[f64]) -> bool {
        self.factored && self.factored_values == values
    }

    /// True when [`Self::factor`] on `a` would do no work (same pattern and values).
    pub fn would_reuse(&self, a: &CscMatrix<f64>) -> bool {
        self.same_pattern(a) && self.factored_values_equal(a.values())
    }

    /// Forgets the analysis and the factor (the next `factor` analyses again).
    pub fn clear(&mut self) {
        let stats = self.stats;
        *self = Self::default();
        self.stats = CholeskyStats { supernodal: false, factor_len: 0, n: 0, matrix_nnz: 0, ..stats };
    }

    /// Symbolic analysis of the pattern of `a` (AMD fill-reducing ordering, elimination
    /// tree, supernodal/simplicial choice). Reads only the pattern; the values are not used.
    /// Replaces any earlier analysis and invalidates the numeric factor.
    ///
    /// Errors: [`SolveError::DimensionMismatch`] (not square), [`SolveError::Analysis`]
    /// (faer ran out of memory or indices overflowed).
    pub fn analyse(&mut self, a: &CscMatrix<f64>) -> Result<(), SolveError> {
        if a.nrows() != a.ncols() {
            return Err(SolveError::DimensionMismatch { expected: a.nrows(), got: a.ncols() });
        }
        self.factored = false;
        self.symbolic = None;
        let sym = factorize_symbolic_cholesky(
            symbolic_view(a),
            Side::Lower,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| SolveError::Analysis(format!("{e:?}")))?;
        let req = sym.factorize_numeric_llt_scratch::<f64>(crate::parallel::par(), Default::default());
        // the factor is the big allocation (1.3 GB for a 2.1M-vertex cotan system): release the
        // old one first, then allocate fallibly so that a mesh too large for the memory left
        // gets an error, not an abort
        self.factor_mem = None;
        self.solve_mem = None;
        self.l_values = Vec::new();
        let bytes = sym.len_val().saturating_mul(8).saturating_add(req.size_bytes());
        if let Some(limit) = self.memory_limit {
            if bytes > limit {
                return Err(SolveError::OutOfMemory { what: "the Cholesky factor", bytes });
            }
        }
        self.factor_mem = Some(
            MemBuffer::try_new(req).map_err(|_| SolveError::OutOfMemory { what: "the Cholesky workspace", bytes })?,
        );
        self.l_values = try_zeros(sym.len_val(), "the Cholesky factor")?;
        self.col_ptr.clear();
        self.col_ptr.extend_from_slice(a.col_offsets());
        self.row_idx.clear();
        self.row_idx.extend_from_slice(a.row_indices());
        self.factored_values.clear();
        self.stats.analyses += 1;
        self.stats.supernodal = matches!(sym.raw(), SymbolicCholeskyRaw::Supernodal(_));
        self.stats.factor_len = sym.len_val();
        self.stats.n = a.nrows();
        self.stats.matrix_nnz = a.nnz();
        self.symbolic = Some(sym);
        Ok(())
    }

    /// Numeric Cholesky factorisation A = LLᵀ of the SPD matrix `a` (full symmetric
    /// pattern; only the lower triangle is read, module docs). Analyses first when no
    /// analysis is stored or the pattern differs from the stored one; when pattern and
    /// values equal those of the last successful factorisation nothing is recomputed.
    ///
    /// Errors: [`SolveError::DimensionMismatch`], [`SolveError::NonFinite`] (a value is
    /// NaN/∞), [`SolveError::NotPositiveDefinite`] (a pivot ≤ 0; the solver then holds no
    /// factor until the next successful call), [`SolveError::Analysis`].
    pub fn factor(&mut self, a: &CscMatrix<f64>) -> Result<FactorInfo, SolveError> {
        if a.nrows() != a.ncols() {
            return Err(SolveError::DimensionMismatch { expected: a.nrows(), got: a.ncols() });
        }
        check_finite("matrix", a.values())?;
        let mut info = FactorInfo::default();
        if self.same_pattern(a) {
            info.symbolic_reused = true;
            if self.factored && self.factored_values == a.values() {
                info.numeric_reused = true;
                self.stats.numeric_reuses += 1;
                return Ok(info);
            }
        } else {
            self.analyse(a)?;
            info.analysed = true;
        }
        self.factored = false;
        let sym = self.symbolic.as_ref().expect("analysed above");
        let mem = self.factor_mem.as_mut().expect("allocated with the analysis");
        let mat = SparseColMatRef::new(symbolic_view(a), a.values());
        let res = sym.factorize_numeric_llt::<f64>(
            &mut self.l_values,
            mat,
            Side::Lower,
            LltRegularization::default(),
            crate::parallel::par(),
            MemStack::new(mem),
            Default::default(),
        );
        match res {
            Ok(_) => {}
            Err(LltError::NonPositivePivot { index }) => {
                return Err(SolveError::NotPositiveDefinite { pivot: index });
            }
        }
        // a zero/NaN pivot can slip through as a non-finite factor value: treat as not PD
        if let Some(i) = self.l_values.iter().position(|v| !v.is_finite()) {
            return Err(SolveError::NotPositiveDefinite { pivot: i });
        }
        self.factored_values.clear();
        self.factored_values.extend_from_slice(a.values());
        self.factored = true;
        self.stats.factorizations += 1;
        Ok(info)
    }

    /// Solves A X = B in place for `ncols` right-hand sides stored column-major in `rhs`
    /// (`rhs.len() == n·ncols`; column c is `rhs[c·n..(c+1)·n]`, e.g. x, y, z).
    ///
    /// Errors: [`SolveError::NotFactored`], [`SolveError::DimensionMismatch`],
    /// [`SolveError::NonFinite`] (the right-hand side has NaN/∞).
    pub fn solve_in_place(&mut self, rhs: &mut [f64], ncols: usize) -> Result<(), SolveError> {
        if !self.factored {
            return Err(SolveError::NotFactored);
        }
        let sym = self.symbolic.as_ref().ok_or(SolveError::NotFactored)?;
        let n = sym.nrows();
        if rhs.len() != n * ncols {
            return Err(SolveError::DimensionMismatch { expected: n * ncols, got: rhs.len() });
        }
        check_finite("right-hand side", rhs)?;
        if ncols == 0 || n == 0 {
            return Ok(());
        }
        let need_new = !matches!(&self.solve_mem, Some((k, _)) if *k == ncols);
        if need_new {
            let req = sym.solve_in_place_scratch::<f64>(ncols, crate::parallel::par());
            let buf = MemBuffer::try_new(req).map_err(|_| SolveError::OutOfMemory {
                what: "the Cholesky solve workspace",
                bytes: req.size_bytes(),
            })?;
            self.solve_mem = Some((ncols, buf));
        }
        let (_, mem) = self.solve_mem.as_mut().expect("allocated above");
        let x = MatMut::from_column_major_slice_mut(rhs, n, ncols);
        LltRef::new(sym, &self.l_values).solve_in_place_with_conj(Conj::No, x, crate::parallel::par(), MemStack::new(mem));
        self.stats.solves += 1;
        Ok(())
    }

    /// [`Self::solve_in_place`] on a column-major nalgebra matrix (one column per RHS).
    ///
    /// Errors: as [`Self::solve_in_place`].
    pub fn solve_dmatrix(&mut self, b: &mut DMatrix<f64>) -> Result<(), SolveError> {
        let k = b.ncols();
        self.solve_in_place(b.as_mut_slice(), k)
    }

    /// Factor (if needed) and solve in one call: returns what [`Self::factor`] did.
    ///
    /// Errors: those of [`Self::factor`] and [`Self::solve_in_place`].
    pub fn factor_and_solve(
        &mut self,
        a: &CscMatrix<f64>,
        rhs: &mut [f64],
        ncols: usize,
    ) -> Result<FactorInfo, SolveError> {
        let info = self.factor(a)?;
        self.solve_in_place(rhs, ncols)?;
        Ok(info)
    }
}
