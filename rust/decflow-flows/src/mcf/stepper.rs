//! The implicit MCF stepper (flows-spec §3.2–3.4): backward Euler in the symmetric SPD
//! form (M + tL) f' = M f, three right-hand sides (x, y, z) with one matrix.

use super::error::FlowError;
use super::normalize::{centroid, similarity};
use super::operators::{mass_only, weights_and_mass};
use super::options::{Laplacian, McfOptions, Normalization, QUALITY_WARNING_FRACTION};
use super::pattern::SystemPattern;
use super::quality;
use crate::solve::{choose_solver, CholeskySolver, CholeskyStats, Pcg, SolveError, SolverChoice, SolverKind};
use decflow_dec::geometry;
use decflow_dec::TriangleMesh;
use nalgebra_sparse::CscMatrix;

/// Phase boundaries reported to the callback of [`ImplicitMcf::step_with_marks`], each
/// right after the phase finished. Time them on the caller's side (`performance.now()` in
/// the browser, `Instant` natively): the crate reads no clock.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// L, M, the system M + tL and the right-hand sides are assembled.
    Assembled,
    /// Symbolic analysis done (direct solver, first step or new pattern only).
    Analysed,
    /// Numeric Cholesky done (or found reusable) (direct solver only).
    Factored,
    /// The linear solve is done (triangular solves, or PCG).
    Solved,
    /// Normalisation done and the new positions committed: the step is complete.
    Normalized,
}

/// What one step did (the CLI's JSON `steps` entries use `step`, `volume`, `area`,
/// `solver`; the caller adds `seconds` from its own timing).
#[derive(Clone, Debug, PartialEq)]
pub struct McfStepReport {
    /// 1-based number of this step since construction / [`ImplicitMcf::reset`].
    pub step: usize,
    /// The time step t (world units).
    pub t: f64,
    /// t / [`ImplicitMcf::time_unit`] at the start of the step (t/h² for cotan and
    /// scale-dependent umbrella, t for the umbrella).
    pub step_ratio: f64,
    /// Enclosed volume after the step (flows-spec §0.2; meaningful for closed meshes).
    pub volume: f64,
    /// Total area after the step.
    pub area: f64,
    /// Solver used ("direct" / "cg" via [`SolverKind::as_str`]).
    pub solver: SolverKind,
    /// PCG iterations (largest over x, y, z), 0 for the direct solver.
    pub cg_iterations: usize,
    /// Final PCG relative residual (largest over x, y, z), 0 for the direct solver.
    pub cg_residual: f64,
    /// Auto mode: PCG failed to converge and the direct solver was used instead.
    pub cg_fallback: bool,
    /// Direct solver: a symbolic analysis was computed in this step.
    pub analysed: bool,
    /// Direct solver: the stored symbolic analysis was reused.
    pub symbolic_reused: bool,
    /// Direct solver: the matrix equalled the last factored one, no refactorisation.
    pub numeric_reused: bool,
    /// The normalisation of the options was applied (false when `None` or skipped).
    pub normalization_applied: bool,
    /// Why a normalisation was skipped, if it was.
    pub warning: Option<String>,
    /// Vertices held in place by identity rows (unreferenced, zero mass, fixed boundary).
    pub held_vertices: usize,
    /// Largest vertex displacement in this step (after normalisation).
    pub max_displacement: f64,
    /// Faces with a corner angle below 1° after the step ([`super::quality`]).
    pub slivers: usize,
    /// Faces whose normal turned by more than 90° in this step ([`super::quality`]).
    pub turned_over: usize,
    /// Set when the triangulation is degrading but not yet refused: more than
    /// [`super::options::QUALITY_WARNING_FRACTION`] of the faces turned over, or slivers
    /// above that share and growing.
    pub quality_warning: Option<String>,
}

/// Implicit mean curvature flow / implicit fairing of a triangle mesh
/// (Desbrun et al. 1999; flows-spec §3). See the [module docs](super) for the model.
///
/// Vertices in no face are ignored: they keep their positions (identity rows). Meshes
/// with boundary, several components and non-manifold parts flow without NaN (a vertex
/// whose mass is 0, e.g. with only zero-area faces, is held as well). A failed step
/// returns an error and leaves the positions as they were.
pub struct ImplicitMcf {
    mesh: TriangleMesh,
    positions: Vec<[f64; 3]>,
    initial: Vec<[f64; 3]>,
    options: McfOptions,
    pattern: SystemPattern,
    system: CscMatrix<f64>,
    lap: Vec<f64>,
    fixed_lap: Option<Vec<f64>>,
    mass: Vec<f64>,
    weights: Vec<f64>,
    scratch: Vec<f64>,
    referenced: Vec<bool>,
    boundary: Vec<bool>,
    held: Vec<bool>,
    n_held: usize,
    closed: bool,
    has_boundary: bool,
    v0: f64,
    a0: f64,
    c0: [f64; 3],
    rhs: Vec<f64>,
    sol: Vec<f64>,
    direct: CholeskySolver,
    pcg: Pcg,
    steps: usize,
}

fn validate_options(o: &McfOptions) -> Result<(), FlowError> {
    if !(o.laplacian_shift.is_finite() && o.laplacian_shift >= 0.0) {
        return Err(FlowError::InvalidOption("laplacian_shift must be finite and ≥ 0"));
    }
    if o.cg_max_ratio.is_nan() {
        return Err(FlowError::InvalidOption("cg_max_ratio must not be NaN"));
    }
    if !(o.pcg.tolerance.is_finite() && o.pcg.tolerance > 0.0) {
        return Err(FlowError::InvalidOption("PCG tolerance must be finite and > 0"));
    }
    if o.pcg.max_iterations == 0 {
        return Err(FlowError::InvalidOption("PCG max_iterations must be ≥ 1"));
    }
    if !(o.max_flipped_fraction >= 0.0) || !(o.max_sliver_fraction >= 0.0) {
        return Err(FlowError::InvalidOption("max_flipped_fraction and max_sliver_fraction must be ≥ 0"));
    }
    Ok(())
}

/// Mean squared edge length over the non-loop edges (0 without edges).
pub(crate) fn mean_squared_edge_length(mesh: &TriangleMesh, p: &[[f64; 3]]) -> f64 {
    let mut s = 0.0;
    let mut k = 0usize;
    for &[a, b] in mesh.edges() {
        if a != b {
            let (u, v) = (p[a as usize], p[b as usize]);
            s += (u[0] - v[0]).powi(2) + (u[1] - v[1]).powi(2) + (u[2] - v[2]).powi(2);
            k += 1;
        }
    }
    if k == 0 {
        0.0
    } else {
        s / k as f64
    }
}

impl ImplicitMcf {
    /// Sets up the flow: validates the positions, builds the fixed sparsity pattern,
    /// finds referenced and boundary vertices, records V0, A0 and the initial centroid
    /// (for normalisation) and, in fixed-Laplacian mode, L of the input.
    ///
    /// * `mesh` — connectivity (faces oriented CCW seen from outside for the sign of
    ///   volume and curvature, flows-spec §0.2);
    /// * `positions` — one per vertex of `mesh`;
    /// * `options` — see [`McfOptions`].
    ///
    /// Errors: [`FlowError::Geometry`] (count, NaN/∞), [`FlowError::NoFaces`],
    /// [`FlowError::InvalidOption`].
    pub fn new(mesh: TriangleMesh, positions: Vec<[f64; 3]>, options: McfOptions) -> Result<Self, FlowError> {
        geometry::validate(&mesh, &positions)?;
        validate_options(&options)?;
        if mesh.n_faces() == 0 {
            return Err(FlowError::NoFaces);
        }
        let n = mesh.n_vertices();
        let mut referenced = vec![false; n];
        for f in mesh.faces() {
            for &v in f {
                referenced[v as usize] = true;
            }
        }
        let mut boundary = vec![false; n];
        let mut has_boundary = false;
        for e in 0..mesh.n_edges() {
            let [a, b] = mesh.edges()[e];
            if a != b && mesh.edge_faces(e).len() == 1 {
                boundary[a as usize] = true;
                boundary[b as usize] = true;
                has_boundary = true;
            }
        }
        let pattern = SystemPattern::new(&mesh);
        let system = pattern.matrix(vec![0.0; pattern.nnz()]);
        let v0 = geometry::enclosed_volume(&mesh, &positions)?;
        let a0 = geometry::total_area(&mesh, &positions)?;
        let c0 = centroid(&positions, &referenced);
        let mut flow = ImplicitMcf {
            initial: positions.clone(),
            positions,
            options,
            system,
            lap: Vec::new(),
            fixed_lap: None,
            mass: Vec::new(),
            weights: Vec::new(),
            scratch: Vec::new(),
            held: vec![false; n],
            n_held: 0,
            referenced,
            boundary,
            closed: !has_boundary,
            has_boundary,
            v0,
            a0,
            c0,
            rhs: vec![0.0; 3 * n],
            sol: vec![0.0; 3 * n],
            direct: CholeskySolver::new(),
            pcg: Pcg::new(),
            steps: 0,
            pattern,
            mesh,
        };
        flow.refresh_fixed_laplacian();
        Ok(flow)
    }

    fn refresh_fixed_laplacian(&mut self) {
        self.fixed_lap = if self.options.fixed_laplacian {
            // Kazhdan et al. 2012 (flows-spec §3.3 "Modified MCF"): L from the input mesh
            let mut m = Vec::new();
            weights_and_mass(
                self.options.laplacian,
                &self.mesh,
                &self.initial,
                &mut self.weights,
                &mut m,
                &mut self.scratch,
            );
            let mut l = Vec::new();
            self.pattern.laplacian_values(&self.weights, &self.mesh, self.options.laplacian_shift, &mut l);
            Some(l)
        } else {
            None
        };
    }

    /// Current positions.
    pub fn positions(&self) -> &[[f64; 3]] {
        &self.positions
    }
    /// Positions given to [`Self::new`].
    pub fn initial_positions(&self) -> &[[f64; 3]] {
        &self.initial
    }
    /// The connectivity.
    pub fn mesh(&self) -> &TriangleMesh {
        &self.mesh
    }
    /// The options in use.
    pub fn options(&self) -> &McfOptions {
        &self.options
    }
    /// Steps taken since construction or [`Self::reset`].
    pub fn steps_taken(&self) -> usize {
        self.steps
    }
    /// No edge has exactly one face (volume normalisation applies).
    pub fn is_closed(&self) -> bool {
        self.closed
    }
    /// `true` for vertices on an edge with exactly one face.
    pub fn boundary_vertices(&self) -> &[bool] {
        &self.boundary
    }
    /// `true` for vertices in at least one face.
    pub fn referenced_vertices(&self) -> &[bool] {
        &self.referenced
    }
    /// Enclosed volume V0 and total area A0 of the input (normalisation targets).
    pub fn initial_volume_area(&self) -> (f64, f64) {
        (self.v0, self.a0)
    }
    /// Counters of the direct solver (analyses, factorisations, reuses, solves).
    pub fn solver_stats(&self) -> CholeskyStats {
        self.direct.stats()
    }

    /// h² = mean of the squared edge lengths of the current mesh (non-loop edges), so
    /// that a caller can give t in multiples of h² (solvers.md: the same slider then means
    /// the same smoothing on any mesh).
    pub fn h2(&self) -> f64 {
        mean_squared_edge_length(&self.mesh, &self.positions)
    }

    /// Natural time unit of the operator: [`Self::h2`] for the cotan and scale-dependent
    /// Laplacians (t has units of length² there), 1 for the umbrella (whose M⁻¹L is
    /// dimensionless: its t is the paper's λdt).
    pub fn time_unit(&self) -> f64 {
        match self.options.laplacian {
            Laplacian::Umbrella => 1.0,
            _ => self.h2(),
        }
    }

    /// Replaces the options (e.g. another normalisation or solver between steps);
    /// switching the operator or the fixed-Laplacian mode recomputes the frozen L from
    /// the input positions.
    ///
    /// Errors: [`FlowError::InvalidOption`].
    pub fn set_options(&mut self, options: McfOptions) -> Result<(), FlowError> {
        validate_options(&options)?;
        let refresh = options.laplacian != self.options.laplacian
            || options.fixed_laplacian != self.options.fixed_laplacian
            || options.laplacian_shift != self.options.laplacian_shift;
        self.options = options;
        if refresh {
            self.refresh_fixed_laplacian();
        }
        Ok(())
    }

    /// Back to the input positions (keeps the symbolic analysis: same pattern).
    pub fn reset(&mut self) {
        self.positions.clone_from(&self.initial);
        self.steps = 0;
    }

    /// Signed mean curvature per vertex at the current positions ([`super::curvature`]).
    pub fn mean_curvature(&self) -> Vec<f64> {
        super::curvature::mean_curvature(&self.mesh, &self.positions).expect("positions stay valid")
    }

    /// Willmore energy W = Σ H_i² A_i at the current positions, the smoothness measure
    /// ([`super::curvature`]).
    pub fn willmore_energy(&self) -> f64 {
        super::curvature::willmore_energy(&self.mesh, &self.positions).expect("positions stay valid")
    }

    /// |current − input| per vertex (for the displacement colour map).
    pub fn displacement_from_initial(&self) -> Vec<f64> {
        self.positions
            .iter()
            .zip(&self.initial)
            .map(|(p, q)| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt())
            .collect()
    }

    /// The system matrix M + tL of the last assembled step (identity rows for held
    /// vertices), full symmetric pattern.
    pub fn system_matrix(&self) -> &CscMatrix<f64> {
        &self.system
    }

    /// L (values of the last assembled step, or of the input in fixed-Laplacian mode) as
    /// a CSC matrix; `None` before the first step.
    pub fn laplacian_matrix(&self) -> Option<CscMatrix<f64>> {
        let l = self.fixed_lap.as_ref().unwrap_or(&self.lap);
        if l.len() == self.pattern.nnz() {
            Some(self.pattern.matrix(l.clone()))
        } else {
            None
        }
    }

    /// Mass diagonal M of the last assembled step (empty before the first step).
    pub fn mass_diag(&self) -> &[f64] {
        &self.mass
    }

    /// One backward-Euler step of size `t` (world units, what the equation says; use
    /// `t = k · h2()` for k multiples of h²). Same as [`Self::step_with_marks`] without
    /// a callback.
    ///
    /// Errors: as [`Self::step_with_marks`].
    pub fn step(&mut self, t: f64) -> Result<McfStepReport, FlowError> {
        self.step_with_marks(t, &mut |_| {})
    }

    /// Assembles (M + tL) and M f at the current positions (flows-spec §3.3), eliminates
    /// held vertices symmetrically. Returns t / time unit.
    fn assemble(&mut self, t: f64) -> f64 {
        let o = self.options;
        let p = &self.positions;
        match &self.fixed_lap {
            Some(_) => mass_only(o.laplacian, &self.mesh, p, &mut self.mass),
            None => {
                weights_and_mass(o.laplacian, &self.mesh, p, &mut self.weights, &mut self.mass, &mut self.scratch);
                self.pattern.laplacian_values(&self.weights, &self.mesh, o.laplacian_shift, &mut self.lap);
            }
        }
        let lap = self.fixed_lap.as_ref().unwrap_or(&self.lap);
        let n = self.mesh.n_vertices();
        // held vertices: unreferenced, zero (or non-finite) mass, fixed boundary
        self.n_held = 0;
        for i in 0..n {
            let h = !self.referenced[i] || !(self.mass[i] > 0.0) || (o.fix_boundary && self.boundary[i]);
            self.held[i] = h;
            self.n_held += h as usize;
        }
        // flows-spec §3.3: A = M + tL, b = M f (per coordinate)
        let vals = self.system.values_mut();
        for (v, &l) in vals.iter_mut().zip(lap) {
            *v = t * l;
        }
        for i in 0..n {
            vals[self.pattern.diag[i]] += self.mass[i];
        }
        for i in 0..n {
            let m = if self.held[i] { 1.0 } else { self.mass[i] };
            for c in 0..3 {
                self.rhs[c * n + i] = m * p[i][c];
            }
        }
        if self.n_held > 0 {
            // symmetric elimination: move known values of held vertices to the RHS of the
            // free rows, then make their rows and columns identity (pattern unchanged)
            let (cp, ri) = (&self.pattern.col_ptr, &self.pattern.row_idx);
            for j in 0..n {
                let hj = self.held[j];
                for idx in cp[j]..cp[j + 1] {
                    let i = ri[idx];
                    if i == j {
                        if hj {
                            vals[idx] = 1.0;
                        }
                        continue;
                    }
                    if hj && !self.held[i] {
                        for c in 0..3 {
                            self.rhs[c * n + i] -= vals[idx] * p[j][c];
                        }
                    }
                    if hj || self.held[i] {
                        vals[idx] = 0.0;
                    }
                }
            }
        }
        let unit = match o.laplacian {
            Laplacian::Umbrella => 1.0,
            _ => mean_squared_edge_length(&self.mesh, p),
        };
        if unit > 0.0 {
            t / unit
        } else {
            f64::INFINITY
        }
    }

    /// One step, calling `mark` at each [`Phase`] boundary so the caller can time
    /// assembly, analysis, factorisation, solve and normalisation separately.
    ///
    /// 1. assemble L and M at the current positions (or M only, fixed-Laplacian mode),
    ///    A = M + tL, b = M f; held vertices (unreferenced, zero mass, fixed boundary) get
    ///    identity rows with their known values moved to the right-hand side;
    /// 2. solve A f' = b for x, y, z: sparse Cholesky (symbolic analysis reused) or
    ///    warm-started Jacobi-PCG, as chosen by [`crate::solve::choose_solver`] (Auto
    ///    falls back to the direct solver if PCG does not converge);
    /// 3. normalise (flows-spec §3.4) and commit.
    ///
    /// Errors (positions unchanged): [`FlowError::InvalidStep`] (t not finite or ≤ 0);
    /// [`FlowError::Solve`] (not positive definite, PCG not converged in forced-CG mode,
    /// non-finite matrix); [`FlowError::NonFinite`]; [`FlowError::Degenerate`] (area 0,
    /// volume of the wrong sign for volume normalisation).
    pub fn step_with_marks(&mut self, t: f64, mark: &mut dyn FnMut(Phase)) -> Result<McfStepReport, FlowError> {
        if !(t.is_finite() && t > 0.0) {
            return Err(FlowError::InvalidStep { t });
        }
        let ratio = self.assemble(t);
        mark(Phase::Assembled);
        let n = self.mesh.n_vertices();
        let o = self.options;
        let reusable =
            self.direct.is_factored() && self.direct.same_pattern(&self.system) && self.direct_values_unchanged();
        let mut kind = choose_solver(o.solver, ratio, o.cg_max_ratio, reusable);
        let mut report = McfStepReport {
            step: self.steps + 1,
            t,
            step_ratio: ratio,
            volume: 0.0,
            area: 0.0,
            solver: kind,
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
        };
        if kind == SolverKind::Cg {
            match self.solve_cg(&mut report) {
                Ok(()) => mark(Phase::Solved),
                Err(e) => {
                    if o.solver == SolverChoice::Auto {
                        report.cg_fallback = true;
                        kind = SolverKind::Direct;
                        report.solver = kind;
                    } else {
                        return Err(e.into());
                    }
                }
            }
        }
        if kind == SolverKind::Direct {
            match self.solve_direct(&mut report, mark) {
                Ok(()) => {}
                // auto mode: a factor that does not fit in memory (a huge mesh in WASM) falls
                // back to PCG, which needs O(nnz) memory
                Err(SolveError::OutOfMemory { .. }) if o.solver == SolverChoice::Auto && !report.cg_fallback => {
                    self.direct.clear();
                    report.solver = SolverKind::Cg;
                    report.warning = Some("the direct solver's factor does not fit in memory: used PCG".into());
                    self.solve_cg(&mut report)?;
                    mark(Phase::Solved);
                }
                Err(e) => return Err(e.into()),
            }
        }
        // new positions; held vertices keep theirs exactly
        let mut next = self.positions.clone();
        for i in 0..n {
            if self.held[i] {
                continue;
            }
            let q = [self.sol[i], self.sol[n + i], self.sol[2 * n + i]];
            if !(q.iter().all(|v| v.is_finite() && v.abs() <= geometry::MAX_COORD)) {
                return Err(FlowError::NonFinite { vertex: i });
            }
            next[i] = q;
        }
        self.normalize(&mut next, &mut report)?;
        let area = geometry::total_area(&self.mesh, &next)?;
        if self.a0 > 0.0 && !(area > 0.0) {
            return Err(FlowError::Degenerate("the total area collapsed to zero".into()));
        }
        report.area = area;
        report.volume = geometry::enclosed_volume(&self.mesh, &next)?;
        self.check_quality(&next, &mut report)?;
        report.max_displacement = next
            .iter()
            .zip(&self.positions)
            .map(|(p, q)| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt())
            .fold(0.0, f64::max);
        self.positions = next;
        self.steps += 1;
        mark(Phase::Normalized);
        Ok(report)
    }

    /// The mesh-quality guard ([`super::quality`]) of the step from the current positions to
    /// `next`; fills `slivers` and `turned_over` of the report.
    fn check_quality(&self, next: &[[f64; 3]], report: &mut McfStepReport) -> Result<(), FlowError> {
        let faces = self.mesh.n_faces();
        let share = |count: usize, fraction: f64| fraction < 1.0 && count as f64 > fraction * faces as f64;
        let (turned, first) = quality::turned_over_count(&self.mesh, &self.positions, next);
        let (slivers, first_sliver) = quality::sliver_count(&self.mesh, next);
        report.turned_over = turned;
        report.slivers = slivers;
        let o = &self.options;
        if share(turned, o.max_flipped_fraction) {
            return Err(FlowError::Crumpling { turned, faces, first, limit: o.max_flipped_fraction });
        }
        let warn = QUALITY_WARNING_FRACTION;
        if share(slivers, warn.min(o.max_sliver_fraction)) {
            let (before, _) = quality::sliver_count(&self.mesh, &self.positions);
            if slivers > before {
                if share(slivers, o.max_sliver_fraction) {
                    return Err(FlowError::Slivers {
                        slivers,
                        before,
                        faces,
                        first: first_sliver,
                        limit: o.max_sliver_fraction,
                    });
                }
                report.quality_warning = Some(format!(
                    "the triangulation is degrading: {slivers} of {faces} faces have a corner angle below 1° (was \
                     {before}); the flow stops above {:.0} %",
                    o.max_sliver_fraction * 100.0
                ));
            }
        }
        if report.quality_warning.is_none() && share(turned, warn) {
            report.quality_warning = Some(format!(
                "{turned} of {faces} faces turned over in this step; the flow stops above {:.0} %",
                o.max_flipped_fraction * 100.0
            ));
        }
        Ok(())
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

    /// flows-spec §3.4 normalisation of `p` (the new positions).
    fn normalize(&self, p: &mut [[f64; 3]], report: &mut McfStepReport) -> Result<(), FlowError> {
        let mode = self.options.normalization;
        if mode == Normalization::None {
            return Ok(());
        }
        if self.options.fix_boundary && self.has_boundary {
            report.warning =
                Some(format!("{} normalisation skipped: it would move the fixed boundary vertices", mode.as_str()));
            return Ok(());
        }
        let refd = &self.referenced;
        let c = centroid(p, refd);
        match mode {
            Normalization::None => {}
            Normalization::Center => {
                similarity(p, refd, c, 1.0, [0.0; 3]);
            }
            Normalization::Volume => {
                if !self.closed || self.v0 == 0.0 {
                    report.warning = Some(if !self.closed {
                        "volume normalisation skipped: the mesh has boundary (closed meshes only)".into()
                    } else {
                        "volume normalisation skipped: the initial enclosed volume is 0".into()
                    });
                    return Ok(());
                }
                let v = geometry::enclosed_volume(&self.mesh, p)?;
                let ratio = self.v0 / v;
                if !(ratio.is_finite() && ratio > 0.0) {
                    return Err(FlowError::Degenerate(format!(
                        "enclosed volume went from {:.6e} to {:.6e}",
                        self.v0, v
                    )));
                }
                // flows-spec §3.4: β = (V0/V)^{1/3}, about the centroid, centroid restored
                similarity(p, refd, c, ratio.cbrt(), self.c0);
            }
            Normalization::Area => {
                let a = geometry::total_area(&self.mesh, p)?;
                let ratio = self.a0 / a;
                if !(ratio.is_finite() && ratio > 0.0) {
                    return Err(FlowError::Degenerate(format!("total area went from {:.6e} to {:.6e}", self.a0, a)));
                }
                // flows-spec §3.3/§3.4: area-preserving scaling plus recentring
                similarity(p, refd, c, ratio.sqrt(), self.c0);
            }
        }
        report.normalization_applied = true;
        Ok(())
    }
}
