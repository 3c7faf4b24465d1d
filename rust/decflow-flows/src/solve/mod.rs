//! Sparse symmetric positive definite solvers (flows-spec §0.4; solvers.md), shared by the
//! implicit mean curvature flow ([`crate::mcf`]) and, later, the conformal flow.
//!
//! * [`CholeskySolver`] — faer sparse Cholesky, AMD ordering, symbolic analysis reused per
//!   sparsity pattern, zero-copy view of nalgebra-sparse CSC arrays;
//! * [`Pcg`] — warm-started Jacobi-preconditioned CG, several right-hand sides;
//! * [`SolverChoice`] / [`choose_solver`] — the automatic choice between them;
//! * [`SolveError`] — what can go wrong.
//!
//! Matrices are nalgebra-sparse [`nalgebra_sparse::CscMatrix<f64>`] with the **full**
//! symmetric pattern (both triangles) and a stored diagonal. Right-hand sides are
//! column-major `n × k` slices (or [`nalgebra::DMatrix`]).

mod choice;
mod cholesky;
mod error;
mod pcg;

pub use choice::{choose_solver, SolverChoice, SolverKind, DEFAULT_CG_MAX_RATIO};
pub use cholesky::{CholeskySolver, CholeskyStats, FactorInfo};
pub use error::SolveError;
pub use pcg::{Pcg, PcgOptions, PcgReport, MAX_RESTARTS};
