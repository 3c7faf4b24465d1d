//! The race of the seed's Figure 3 (docs/flows.md#flows-figure-3): several flows on the same mesh
//! for the same wall-clock budget, **each at its own largest stable step**.
//!
//! A [`RaceEntry`] names a flow: a Laplacian's name (`cotan`, `umbrella`, …; also `mcf:NAME`) is
//! implicit MCF with it [Desbrun99], `conformal` the conformal flow [Crane13], `explicit-mcf` (or
//! `explicit-mcf:NAME`, cotan by default) forward Euler MCF (docs/mcf.md#mcf-explicit). A
//! [`RaceFlow`] steps one entry under one **step policy** ([`StepPolicy`]), in the flow's scale-free
//! unit (multiples of h² for MCF, τ for the conformal flow, the fraction of 2/λ_max for explicit
//! MCF):
//!
//! * start at the entry's largest step ([`RaceEntry::policy`]): implicit MCF
//!   [`IMPLICIT_START`] = 1000 h² (unconditionally stable: only its quality guard limits it), the
//!   conformal flow τ = 1 (the edge of its stability range, docs/conformal.md#conformal-time-step),
//!   explicit MCF 0.9 of its power-iteration limit;
//! * a step refused with a code whose fix is a smaller step (crumpling, flipped triangles, a
//!   Willmore increase, …; [`decflow_core::ErrorCode::retry_smaller_step`]) is retried halved, up to
//!   [`RACE_MAX_HALVINGS`] times ([`crate::adaptive`]), and **the step that worked is kept**;
//! * after [`GROW_AFTER`] steps in a row that succeeded at the first try the step is **doubled
//!   again**, never above the start (so a flow whose limit was a passing state gets its large step
//!   back, and one at its limit spends at most one refused try in four steps);
//! * a refusal a smaller step cannot fix (slivers, a topology the flow refuses) or one left after
//!   the halvings **stops** the flow: it keeps its last good state and says why (`stopped`).
//!
//! MCF, implicit and explicit, runs with volume normalisation (the surfaces keep their size, so W,
//! which is scale-invariant, and the QC distortion compare; a mesh with boundary skips it) and
//! with its guard against a rise of W by more than [`MAX_WILLMORE_INCREASE`] (1 %, the conformal
//! flow's default): an implicit step of 1000 h² is "stable" (finite, bounded) but on a nearly round
//! blob it raises W from 14 to 48 in six steps (the surface collapses onto the lowest eigenmodes of
//! L and is rescaled), which is not the smoothing the race compares. After
//! each step a [`RaceStepReport`]: the step used (world units for MCF, τ for the conformal flow), W,
//! volume, area and the mean QC distortion against the input
//! ([`decflow_conformal::distortion`], docs/checks.md#checks-conformal). [`race`] runs the
//! entries one after another natively, timing with `std::time::Instant`; in wasm (no clock) the
//! caller steps and times ([`RaceFlow::summary`] takes the seconds).

use crate::adaptive::adaptive_step;
use crate::surface::{surface_stepper, SurfaceFlowKind, SurfaceOptions};
use decflow_conformal::distortion::{face_distortion, mean_max};
use decflow_conformal::ConformalOptions;
use decflow_core::{ErrorCode, KernelError, NamedChoice, SurfaceStepper};
use decflow_dec::geometry::MeshGeometry;
use decflow_dec::operators::laplacian::LaplacianKind;
use decflow_dec::TriangleMesh;
use decflow_mcf::{McfOptions, Normalization, DEFAULT_EXPLICIT_FRACTION};
use serde::Serialize;
use serde_json::Value;

/// Implicit MCF's first step in the race, in units of h² (module docs).
pub const IMPLICIT_START: f64 = 1000.0;
/// The conformal flow's first τ in the race.
pub const CONFORMAL_START: f64 = 1.0;
/// Halvings of one step before its refusal stops the flow.
pub const RACE_MAX_HALVINGS: u32 = 10;
/// Clean steps in a row after which the step is doubled again (up to the start).
pub const GROW_AFTER: u32 = 3;
/// MCF in the race refuses (and so halves) a step that raises W by more than this share, as the
/// conformal flow does by default: "stable" as docs/flows.md#time-steps defines it.
pub const MAX_WILLMORE_INCREASE: f64 = 0.01;

/// One flow of the race (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RaceEntry {
    /// Implicit MCF with this Laplacian.
    Implicit(LaplacianKind),
    /// The conformal flow.
    Conformal,
    /// Explicit MCF with this Laplacian.
    Explicit(LaplacianKind),
}

/// How a [`RaceFlow`] chooses its steps (module docs), in the flow's scale-free unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepPolicy {
    /// The first step and the largest one ever tried.
    pub start: f64,
    /// Halvings of one step before its refusal is final.
    pub max_halvings: u32,
    /// Clean steps in a row before the step is doubled (0: never grows).
    pub grow_after: u32,
}

fn invalid(m: String) -> KernelError {
    KernelError::new(ErrorCode::InvalidOption, m)
}

impl RaceEntry {
    /// `cotan` / `mcf:cotan` (any Laplacian name or alias), `conformal`, `explicit-mcf` /
    /// `explicit-mcf:umbrella`.
    ///
    /// Errors: `invalid-option` naming the entry and the names allowed.
    pub fn parse(name: &str) -> Result<Self, KernelError> {
        let (flow, lap) = match name.split_once(':') {
            Some((f, l)) => (f, Some(l)),
            None => (name, None),
        };
        let laplacian = |l: Option<&str>| match l {
            None => Ok(LaplacianKind::default()),
            Some(l) => LaplacianKind::from_name_or_message(l).map_err(|m| invalid(format!("race entry '{name}': {m}"))),
        };
        match SurfaceFlowKind::parse(flow) {
            Some(SurfaceFlowKind::Mcf) => return Ok(RaceEntry::Implicit(laplacian(lap)?)),
            Some(SurfaceFlowKind::ExplicitMcf) => return Ok(RaceEntry::Explicit(laplacian(lap)?)),
            Some(SurfaceFlowKind::Conformal) if lap.is_none() => return Ok(RaceEntry::Conformal),
            _ => {}
        }
        match (LaplacianKind::parse(name), lap) {
            (Some(l), None) => Ok(RaceEntry::Implicit(l)),
            _ => Err(invalid(format!(
                "unknown race entry '{name}' (use a Laplacian for implicit MCF: {}; or {}, {})",
                LaplacianKind::ALL.iter().map(|l| l.name()).collect::<Vec<_>>().join(", "),
                SurfaceFlowKind::Conformal.name(),
                SurfaceFlowKind::ExplicitMcf.name()
            ))),
        }
    }

    /// The canonical name: the Laplacian's for implicit MCF, `conformal`, `explicit-mcf` (with
    /// `:NAME` for another Laplacian than cotan).
    pub fn name(&self) -> String {
        match self {
            RaceEntry::Implicit(l) => l.name().to_string(),
            RaceEntry::Conformal => SurfaceFlowKind::Conformal.name().to_string(),
            RaceEntry::Explicit(l) if *l == LaplacianKind::default() => SurfaceFlowKind::ExplicitMcf.name().to_string(),
            RaceEntry::Explicit(l) => format!("{}:{}", SurfaceFlowKind::ExplicitMcf.name(), l.name()),
        }
    }

    /// The flow's options in the race (MCF with volume normalisation, the rest defaults).
    pub fn options(&self) -> SurfaceOptions {
        let mcf = |laplacian| McfOptions {
            laplacian,
            normalization: Normalization::Volume,
            max_willmore_increase: Some(MAX_WILLMORE_INCREASE),
            ..Default::default()
        };
        match *self {
            RaceEntry::Implicit(l) => SurfaceOptions::Mcf(mcf(l)),
            RaceEntry::Conformal => SurfaceOptions::Conformal(ConformalOptions::default()),
            RaceEntry::Explicit(l) => SurfaceOptions::ExplicitMcf(mcf(l)),
        }
    }

    /// The entry's step policy (module docs).
    pub fn policy(&self) -> StepPolicy {
        let start = match self {
            RaceEntry::Implicit(_) => IMPLICIT_START,
            RaceEntry::Conformal => CONFORMAL_START,
            RaceEntry::Explicit(_) => DEFAULT_EXPLICIT_FRACTION,
        };
        StepPolicy { start, max_halvings: RACE_MAX_HALVINGS, grow_after: GROW_AFTER }
    }
}

/// What one race step reports.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RaceStepReport {
    /// The entry's name.
    pub flow: String,
    /// 1-based step number.
    pub step: usize,
    /// The step taken: world units for MCF (t), τ for the conformal flow.
    pub step_used: f64,
    /// The same in the flow's scale-free unit (t/h², τ, the fraction of t_max).
    pub step_scale_free: f64,
    /// Halvings this step needed.
    pub halvings: u32,
    /// Willmore energy after the step.
    pub willmore: f64,
    /// Enclosed volume after the step.
    pub volume: f64,
    /// Total area after the step.
    pub area: f64,
    /// Mean QC distortion of the faces against the input (1: conformal).
    pub qc_mean: f64,
    /// Explicit MCF: its stable limit 2/λ_max in world units.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub t_max: Option<f64>,
    /// The flow's own step report.
    pub report: Value,
}

/// Where a flow stands after its race (the JSON of `decflow race`, one flow).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RaceSummary {
    /// The entry's name.
    pub flow: String,
    /// Steps taken.
    pub steps: usize,
    /// The step of each, as [`RaceStepReport::step_used`].
    pub step_sizes: Vec<f64>,
    /// The wall time spent (given by the caller: set-up and steps).
    pub seconds: f64,
    /// Willmore energy at the end.
    pub willmore: f64,
    /// Enclosed volume at the end.
    pub volume: f64,
    /// Total area at the end.
    pub area: f64,
    /// Mean QC distortion against the input at the end.
    pub qc_mean: f64,
    /// Why the flow stopped before its time was up, if it did (its last good state is kept).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped: Option<String>,
}

/// One flow of the race under its step policy (module docs).
pub struct RaceFlow {
    name: String,
    flow: Option<Box<dyn SurfaceStepper>>,
    mesh: TriangleMesh,
    input: Vec<[f64; 3]>,
    policy: StepPolicy,
    /// The next step, scale-free.
    step: f64,
    clean: u32,
    step_sizes: Vec<f64>,
    now: Quantities,
    stopped: Option<String>,
    qc: Vec<f64>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Quantities {
    willmore: f64,
    volume: f64,
    area: f64,
    qc_mean: f64,
}

impl RaceFlow {
    /// The entry `entry` ([`RaceEntry::parse`]) on `mesh` at `positions`. A flow that refuses the
    /// mesh (the conformal flow on a surface with boundary, …) is not an error here: the race flow
    /// starts stopped, with the reason, and its summary is the input's.
    ///
    /// Errors: `invalid-option` (an unknown entry), `bad-positions` (count, NaN/∞).
    pub fn new(mesh: TriangleMesh, positions: Vec<[f64; 3]>, entry: &str) -> Result<Self, KernelError> {
        let entry = RaceEntry::parse(entry)?;
        let (flow, refused) = match surface_stepper(mesh.clone(), positions.clone(), entry.options()) {
            Ok(f) => (Some(f), None),
            Err(e) => (None, Some(format!("set-up failed: {}", e.message))),
        };
        let mut race = Self::from_parts(entry.name(), mesh, positions, flow, entry.policy())?;
        if refused.is_some() {
            race.stopped = refused;
        }
        Ok(race)
    }

    /// A race flow over any stepper (`None`: stopped before it started) with its policy.
    ///
    /// Errors: `bad-positions` (count, NaN/∞).
    pub fn from_parts(
        name: String,
        mesh: TriangleMesh,
        positions: Vec<[f64; 3]>,
        flow: Option<Box<dyn SurfaceStepper>>,
        policy: StepPolicy,
    ) -> Result<Self, KernelError> {
        let g = MeshGeometry::new(&mesh, &positions)
            .map_err(|e| KernelError::new(ErrorCode::BadPositions, e.to_string()))?;
        let now = Quantities {
            willmore: g.willmore_energy(),
            volume: g.enclosed_volume(),
            area: g.total_area(),
            qc_mean: 1.0,
        };
        let stopped = flow.is_none().then(|| "no flow".to_string());
        Ok(RaceFlow {
            name,
            flow,
            mesh,
            input: positions,
            step: policy.start,
            policy,
            clean: 0,
            step_sizes: Vec::new(),
            now,
            stopped,
            qc: Vec::new(),
        })
    }

    /// The entry's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Current positions (the input's while no step has succeeded).
    pub fn positions(&self) -> &[[f64; 3]] {
        self.flow.as_ref().map_or(&self.input, |f| f.positions())
    }
    /// Why the flow stopped, if it did.
    pub fn stopped(&self) -> Option<&str> {
        self.stopped.as_deref()
    }
    /// The next step it will try, scale-free.
    pub fn next_step(&self) -> f64 {
        self.step
    }

    /// One step under the policy (module docs).
    ///
    /// Errors: the refusal that stopped the flow (this one, or an earlier one: a stopped flow
    /// stays stopped), with its code; the state is the last good one.
    pub fn step(&mut self) -> Result<RaceStepReport, KernelError> {
        if let Some(why) = &self.stopped {
            return Err(KernelError::new(ErrorCode::InvalidStep, format!("{} has stopped: {why}", self.name)));
        }
        let flow = self.flow.as_mut().expect("a flow that has not stopped has a stepper");
        let unit = flow.time_unit();
        let r = match adaptive_step(&mut **flow, self.step * unit, self.policy.max_halvings, &mut |_| {}) {
            Ok(r) => r,
            Err(e) => {
                self.stopped = Some(format!("step {}: {}", self.step_sizes.len() + 1, e.message));
                return Err(e);
            }
        };
        // the step that worked, scale-free: the try halved `halvings` times (exact, no division by the unit)
        let used = self.step / 2f64.powi(r.halvings as i32);
        self.step = used;
        self.clean = if r.halvings == 0 { self.clean + 1 } else { 0 };
        if self.policy.grow_after > 0 && self.clean >= self.policy.grow_after && self.step < self.policy.start {
            self.step = (2.0 * self.step).min(self.policy.start);
            self.clean = 0;
        }
        let report = Value::Object(r.report);
        let t_max = report.get("t_max").and_then(Value::as_f64);
        // world units: explicit MCF's t, implicit MCF's dt, τ
        let step_used = report.get("t").and_then(Value::as_f64).filter(|_| t_max.is_some()).unwrap_or(r.step_used);
        self.now = self.quantities(&report);
        self.step_sizes.push(step_used);
        let q = self.now;
        Ok(RaceStepReport {
            flow: self.name.clone(),
            step: self.step_sizes.len(),
            step_used,
            step_scale_free: used,
            halvings: r.halvings,
            willmore: q.willmore,
            volume: q.volume,
            area: q.area,
            qc_mean: q.qc_mean,
            t_max,
            report,
        })
    }

    /// W, V, A from the flow's report where it has them (else the geometry layer), QC mean against
    /// the input.
    fn quantities(&mut self, report: &Value) -> Quantities {
        let p = self.flow.as_ref().expect("a stepping flow").positions();
        let geometry = MeshGeometry::new(&self.mesh, p).ok();
        let get = |key: &str, f: fn(&MeshGeometry) -> f64| {
            report.get(key).and_then(Value::as_f64).or_else(|| geometry.as_ref().map(f)).unwrap_or(f64::NAN)
        };
        let (willmore, volume, area) = (
            get("willmore", |g| g.willmore_energy()),
            get("volume", |g| g.enclosed_volume()),
            get("area", |g| g.total_area()),
        );
        let qc_mean = match report.get("qc_mean").and_then(Value::as_f64) {
            Some(q) => q,
            None => {
                face_distortion(&self.mesh, &self.input, p, &mut self.qc);
                mean_max(&self.qc).0
            }
        };
        Quantities { willmore, volume, area, qc_mean }
    }

    /// The summary after `seconds` of wall time (measured by the caller).
    pub fn summary(&self, seconds: f64) -> RaceSummary {
        let q = self.now;
        RaceSummary {
            flow: self.name.clone(),
            steps: self.step_sizes.len(),
            step_sizes: self.step_sizes.clone(),
            seconds,
            willmore: q.willmore,
            volume: q.volume,
            area: q.area,
            qc_mean: q.qc_mean,
            stopped: self.stopped.clone(),
        }
    }
}

/// Whether a flow whose clock reads `elapsed`, its last step having taken `last` seconds, takes
/// another step in a budget of `seconds`: while the budget is not spent, and not when the next
/// step, if it took as long as the last, would end more than 10 % past it. Every flow takes at
/// least one step. (The last step, not the slowest: a flow's first steps are often its slowest —
/// the conformal flow's first step falls back to a direct factorisation, and a step from τ = 1
/// may be refused twice — so predicting with the slowest would stop it seconds early.)
pub fn keep_stepping(elapsed: f64, last: f64, seconds: f64, steps: usize) -> bool {
    steps == 0 || (elapsed < seconds && elapsed + last <= 1.1 * seconds)
}

/// The race natively: each entry in turn on `mesh` at `positions`, for `seconds` of wall time
/// counted from before its set-up, stepping while [`keep_stepping`] says so. A flow that stops
/// early keeps its last state and says why in its summary.
///
/// Errors: the first entry that does not parse, bad positions.
#[cfg(not(target_arch = "wasm32"))]
pub fn race(
    mesh: &TriangleMesh,
    positions: &[[f64; 3]],
    entries: &[&str],
    seconds: f64,
) -> Result<Vec<RaceSummary>, KernelError> {
    use std::time::Instant;
    for e in entries {
        RaceEntry::parse(e)?;
    }
    let mut out = Vec::with_capacity(entries.len());
    for e in entries {
        let start = Instant::now();
        let mut flow = RaceFlow::new(mesh.clone(), positions.to_vec(), e)?;
        let mut last = 0.0;
        while flow.stopped().is_none()
            && keep_stepping(start.elapsed().as_secs_f64(), last, seconds, flow.step_sizes.len())
        {
            let t = Instant::now();
            if flow.step().is_err() {
                break;
            }
            last = t.elapsed().as_secs_f64();
        }
        out.push(flow.summary(start.elapsed().as_secs_f64()));
    }
    Ok(out)
}
