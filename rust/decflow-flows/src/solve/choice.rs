//! Choosing between the direct solver and PCG (solvers.md, "What follows from it").
//!
//! Measured on this kind of machine (solvers.md): warm-started Jacobi-PCG needs
//! ≈ 25·√(t/h²) iterations, independent of the mesh size, and beats faer's
//! analyse + factor + solve below t/h² ≈ 25 natively and ≈ 75 in wasm; the direct solver
//! wins for larger steps and whenever one factorisation serves many solves. One documented
//! threshold is used for both targets: [`DEFAULT_CG_MAX_RATIO`] = 30 (a caller may change
//! it, e.g. to 75 in wasm).

/// Default largest t/(time unit) for which [`SolverChoice::Auto`] picks PCG.
pub const DEFAULT_CG_MAX_RATIO: f64 = 30.0;

/// Which linear solver a flow uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SolverChoice {
    /// PCG for small steps, direct otherwise ([`choose_solver`]).
    #[default]
    Auto,
    /// Always the sparse Cholesky ([`super::CholeskySolver`]).
    Direct,
    /// Always Jacobi-PCG ([`super::Pcg`]); non-convergence is an error.
    Cg,
}

/// The solver actually used for one solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolverKind {
    /// Sparse Cholesky.
    Direct,
    /// Jacobi-PCG.
    Cg,
}

impl SolverKind {
    /// `"direct"` or `"cg"` (the names of the CLI's JSON output).
    pub fn as_str(self) -> &'static str {
        match self {
            SolverKind::Direct => "direct",
            SolverKind::Cg => "cg",
        }
    }
}

impl std::fmt::Display for SolverKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The rule behind [`SolverChoice::Auto`]:
/// * `Direct` / `Cg` are obeyed;
/// * `Auto` picks [`SolverKind::Direct`] when `factor_reusable` (the system matrix equals
///   the one factored last time, so a solve costs only two triangular sweeps: e.g. the
///   umbrella operator, whose L and M are topological, at a constant t), or when
///   `step_ratio ≥ cg_max_ratio`; otherwise [`SolverKind::Cg`].
///
/// `step_ratio` = t / (time unit of the operator), i.e. t/h² for the cotan and
/// scale-dependent Laplacians (solvers.md's t/h²) and t for the umbrella.
pub fn choose_solver(choice: SolverChoice, step_ratio: f64, cg_max_ratio: f64, factor_reusable: bool) -> SolverKind {
    match choice {
        SolverChoice::Direct => SolverKind::Direct,
        SolverChoice::Cg => SolverKind::Cg,
        SolverChoice::Auto => {
            if factor_reusable || !(step_ratio < cg_max_ratio) {
                SolverKind::Direct
            } else {
                SolverKind::Cg
            }
        }
    }
}
