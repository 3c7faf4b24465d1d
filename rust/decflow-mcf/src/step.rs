//! One implicit step: assemble, solve (the automatic choice with its fall-backs), normalise,
//! guard, commit.

use crate::error::McfError;
use crate::report::{McfStepReport, Phase};
use crate::stepper::ImplicitMcf;
use decflow_dec::geometry::{self, MeshGeometry};
use decflow_solve::{choose_solver, SolveError, SolverChoice, SolverKind};

impl ImplicitMcf {
    /// One backward-Euler step of size `t` (world units, what the equation says; use
    /// `t = k · time_unit()` for k scale-free units). Same as [`Self::step_with_marks`] without a
    /// callback.
    ///
    /// Errors: as [`Self::step_with_marks`].
    pub fn step(&mut self, t: f64) -> Result<McfStepReport, McfError> {
        self.step_with_marks(t, &mut |_| {})
    }

    /// One step, calling `mark` at each [`Phase`] boundary so the caller can time assembly,
    /// analysis, factorisation, solve and normalisation separately.
    ///
    /// 1. assemble L and M at the current positions (M only in fixed-Laplacian mode), A = M + tL,
    ///    b = M f; held vertices (unreferenced, zero mass, fixed boundary) get identity rows with
    ///    their known values moved to the right-hand side;
    /// 2. solve A f' = b for x, y, z: sparse Cholesky (symbolic analysis reused) or warm-started
    ///    Jacobi-PCG, as chosen by [`decflow_solve::choose_solver`] (Auto falls back to the direct
    ///    solver if PCG does not converge, and to PCG if the factor does not fit in memory);
    /// 3. normalise, guard the mesh quality and commit.
    ///
    /// Errors (positions unchanged): [`McfError::InvalidStep`] (t not finite or ≤ 0);
    /// [`McfError::Laplacian`]; [`McfError::Solve`] (not positive definite, PCG not converged in
    /// forced-CG mode, non-finite matrix); [`McfError::NonFinite`]; [`McfError::Degenerate`]
    /// (area 0, volume of the wrong sign for volume normalisation); [`McfError::Crumpling`],
    /// [`McfError::Slivers`].
    pub fn step_with_marks(&mut self, t: f64, mark: &mut dyn FnMut(Phase)) -> Result<McfStepReport, McfError> {
        if !(t.is_finite() && t > 0.0) {
            return Err(McfError::InvalidStep { t });
        }
        let ratio = self.assemble(t)?;
        mark(Phase::Assembled);
        let mut report = self.empty_report(t, ratio);
        self.solve(&mut report, mark)?;
        let next = self.solved_positions()?;
        self.commit_step(next, &mut report)?;
        mark(Phase::Normalized);
        Ok(report)
    }

    /// The end of a step, implicit or explicit (`crate::explicit`): normalise `next`, refuse a
    /// collapsed area and a degenerate triangulation (the guards), then commit it and count the
    /// step. Fills `area`, `volume`, `max_displacement` and the guard counts of `report`.
    ///
    /// Errors (positions unchanged): [`McfError::Degenerate`], [`McfError::EnergyIncrease`] (when
    /// the option is on), [`McfError::Crumpling`], [`McfError::Slivers`], [`McfError::Geometry`].
    pub(crate) fn commit_step(&mut self, mut next: Vec<[f64; 3]>, report: &mut McfStepReport) -> Result<(), McfError> {
        self.normalize(&mut next, report)?;
        let g = MeshGeometry::new(&self.mesh, &next)?;
        let area = g.total_area();
        if self.a0 > 0.0 && !(area > 0.0) {
            return Err(McfError::Degenerate("the total area collapsed to zero".into()));
        }
        report.area = area;
        report.volume = g.enclosed_volume();
        if let Some(limit) = self.options.max_willmore_increase {
            let (before, after) = (self.willmore_energy(), g.willmore_energy());
            if after > before * (1.0 + limit) {
                return Err(McfError::EnergyIncrease { before, after, limit });
            }
        }
        self.check_quality(&next, report)?;
        report.max_displacement =
            next.iter().zip(&self.positions).map(|(p, q)| decflow_dec::vec3::distance(*p, *q)).fold(0.0, f64::max);
        self.positions = next;
        self.steps += 1;
        Ok(())
    }

    pub(crate) fn empty_report(&self, t: f64, step_ratio: f64) -> McfStepReport {
        McfStepReport {
            step: self.steps + 1,
            t,
            step_ratio,
            volume: 0.0,
            area: 0.0,
            willmore: None,
            solver: SolverKind::Direct,
            cg_iterations: 0,
            cg_residual: 0.0,
            cg_fallback: false,
            analysed: false,
            symbolic_reused: false,
            numeric_reused: false,
            normalization_applied: false,
            warning: None,
            held_vertices: self.n_held,
            max_displacement: 0.0,
            slivers: 0,
            turned_over: 0,
            quality_warning: None,
        }
    }

    /// The automatic choice and its fall-backs; the solution is left in `self.sol`.
    fn solve(&mut self, report: &mut McfStepReport, mark: &mut dyn FnMut(Phase)) -> Result<(), McfError> {
        let o = self.options;
        let reusable =
            self.direct.is_factored() && self.direct.same_pattern(&self.system) && self.direct_values_unchanged();
        let mut kind = choose_solver(o.solver, report.step_ratio, o.cg_max_ratio, reusable);
        report.solver = kind;
        if kind == SolverKind::Cg {
            match self.solve_cg(report) {
                Ok(()) => mark(Phase::Solved),
                Err(_) if o.solver == SolverChoice::Auto => {
                    report.cg_fallback = true;
                    kind = SolverKind::Direct;
                    report.solver = kind;
                }
                Err(e) => return Err(e.into()),
            }
        }
        if kind == SolverKind::Direct {
            match self.solve_direct(report, mark) {
                Ok(()) => {}
                // auto mode: a factor that does not fit in memory (a huge mesh in WASM) falls
                // back to PCG, which needs O(nnz) memory
                Err(SolveError::OutOfMemory { .. }) if o.solver == SolverChoice::Auto && !report.cg_fallback => {
                    self.direct.clear();
                    report.solver = SolverKind::Cg;
                    report.warning = Some("the direct solver's factor does not fit in memory: used PCG".into());
                    self.solve_cg(report)?;
                    mark(Phase::Solved);
                }
                Err(e) => return Err(e.into()),
            }
        }
        Ok(())
    }

    /// The new positions from `self.sol`; held vertices keep theirs exactly.
    fn solved_positions(&self) -> Result<Vec<[f64; 3]>, McfError> {
        let n = self.mesh.n_vertices();
        let mut next = self.positions.clone();
        for i in 0..n {
            if self.held[i] {
                continue;
            }
            let q = [self.sol[i], self.sol[n + i], self.sol[2 * n + i]];
            if !(q.iter().all(|v| v.is_finite() && v.abs() <= geometry::MAX_COORD)) {
                return Err(McfError::NonFinite { vertex: i });
            }
            next[i] = q;
        }
        Ok(next)
    }

    /// PCG on the assembled system, warm-started from the current positions, into `self.sol`.
    fn solve_cg(&mut self, report: &mut McfStepReport) -> Result<(), SolveError> {
        let n = self.mesh.n_vertices();
        for i in 0..n {
            for c in 0..3 {
                self.sol[c * n + i] = self.positions[i][c];
            }
        }
        let r = self.pcg.solve(&self.system, &self.rhs, &mut self.sol, 3, &self.options.pcg)?;
        report.cg_iterations = r.iterations;
        report.cg_residual = r.relative_residual;
        Ok(())
    }

    /// Sparse Cholesky of the assembled system (symbolic analysis reused), into `self.sol`.
    fn solve_direct(&mut self, report: &mut McfStepReport, mark: &mut dyn FnMut(Phase)) -> Result<(), SolveError> {
        if !self.direct.same_pattern(&self.system) {
            self.direct.analyse(&self.system)?;
            report.analysed = true;
            mark(Phase::Analysed);
        }
        let info = self.direct.factor(&self.system)?;
        report.symbolic_reused = !report.analysed && info.symbolic_reused;
        report.numeric_reused = info.numeric_reused;
        mark(Phase::Factored);
        self.sol.copy_from_slice(&self.rhs);
        self.direct.solve_in_place(&mut self.sol, 3)?;
        mark(Phase::Solved);
        Ok(())
    }

    /// Limit for the direct solver's factor (values plus workspace), in bytes; `None` leaves
    /// it to the allocator (the default). Above it the direct solver fails with
    /// [`SolveError::OutOfMemory`] and the auto choice falls back to PCG.
    pub fn set_direct_memory_limit(&mut self, bytes: Option<usize>) {
        self.direct.set_memory_limit(bytes);
    }

    fn direct_values_unchanged(&self) -> bool {
        self.direct.factored_values_equal(self.system.values())
    }
}
