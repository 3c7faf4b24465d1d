//! # decflow-solve — the linear algebra under the flows
//!
//! * [`CholeskySolver`] — faer sparse Cholesky, AMD ordering, symbolic analysis reused per
//!   sparsity pattern, zero-copy view of nalgebra-sparse CSC arrays, fallible allocation
//!   ([`SolveError::OutOfMemory`]);
//! * [`Pcg`] — warm-started Jacobi-preconditioned CG, several right-hand sides;
//! * [`SolverChoice`] / [`choose_solver`] — the automatic choice between them (a named choice);
//! * [`gram_schmidt`] — weighted (diagonal-metric) Gram–Schmidt and projection, for the
//!   constraints of the isometric curve flow and of the conformal flow;
//! * [`SolveError`] — what can go wrong, each with a stable code.
//!
//! Matrices are nalgebra-sparse [`nalgebra_sparse::CscMatrix<f64>`] with the **full** symmetric
//! pattern (both triangles) and a stored diagonal. Right-hand sides are column-major `n × k`
//! slices (or [`nalgebra::DMatrix`]).

#![allow(clippy::needless_range_loop)] // index loops are intentional in the numeric code
#![allow(clippy::neg_cmp_op_on_partial_ord)] // `!(x > 0.0)` is meant to be true for NaN

mod choice;
pub mod parallel;
mod cholesky;
mod error;
pub mod gram_schmidt;
mod pcg;

pub use choice::{choose_solver, SolverChoice, SolverKind, DEFAULT_CG_MAX_RATIO};
pub use cholesky::{CholeskySolver, CholeskyStats, FactorInfo};
pub use error::SolveError;
pub use pcg::{Pcg, PcgOptions, PcgReport, MAX_RESTARTS};
