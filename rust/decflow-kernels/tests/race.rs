//! The race of the seed's Figure 3 (docs/flows.md#flows-figure-3): the entries, the step policy
//! (halve a refused step, keep the one that worked, grow it back, stop on a final refusal), the
//! explicit step within a factor 2 of the stable limit (doubling it blows up), and the native race.

use decflow_kernels::core::{ErrorCode, KernelError, SurfaceField, SurfaceStepper};
use decflow_kernels::dec::generate::{examples, surfaces};
use decflow_kernels::dec::operators::laplacian::LaplacianKind;
use decflow_kernels::mcf::{ExplicitMcf, McfError, McfOptions, Normalization};
use decflow_kernels::race::{keep_stepping, race, RaceEntry, RaceFlow, StepPolicy, IMPLICIT_START};
use serde_json::{json, Value};

#[test]
fn entries_parse_to_their_flows_and_unknown_ones_are_refused() {
    use LaplacianKind::*;
    for (s, want, name) in [
        ("cotan", RaceEntry::Implicit(Cotan), "cotan"),
        ("umbrella", RaceEntry::Implicit(Umbrella), "umbrella"),
        ("mcf:scale-umbrella", RaceEntry::Implicit(ScaleUmbrella), "scale-umbrella"),
        ("mcf", RaceEntry::Implicit(Cotan), "cotan"),
        ("conformal", RaceEntry::Conformal, "conformal"),
        ("explicit-mcf", RaceEntry::Explicit(Cotan), "explicit-mcf"),
        ("explicit-mcf:umbrella", RaceEntry::Explicit(Umbrella), "explicit-mcf:umbrella"),
    ] {
        let e = RaceEntry::parse(s).unwrap();
        assert_eq!(e, want, "{s}");
        assert_eq!(e.name(), name);
        assert_eq!(RaceEntry::parse(&e.name()).unwrap(), e);
    }
    for bad in ["willmore", "conformal:cotan", "explicit-mcf:cotangent", "", "cotan:umbrella"] {
        let e = RaceEntry::parse(bad).unwrap_err();
        assert_eq!(e.code, ErrorCode::InvalidOption, "{bad}");
    }
    let e = RaceEntry::parse("willmore").unwrap_err();
    assert!(
        e.message.contains("cotan, umbrella, scale-umbrella, intrinsic-delaunay") && e.message.contains("explicit-mcf"),
        "{e}"
    );
}

/// Refuses (with `code`) every step above its limit, which is `limits[k]` from step `k` on.
struct Mock {
    limits: Vec<(usize, f64)>,
    code: ErrorCode,
    steps: usize,
    tried: Vec<f64>,
    p: Vec<[f64; 3]>,
}

impl Mock {
    fn limit(&self) -> f64 {
        self.limits.iter().filter(|(from, _)| *from <= self.steps).map(|l| l.1).last().unwrap()
    }
}

impl SurfaceStepper for Mock {
    fn step_marked(&mut self, dt: f64, _: &mut dyn FnMut(&'static str)) -> Result<Value, KernelError> {
        self.tried.push(dt);
        if dt > self.limit() {
            return Err(KernelError::new(self.code, "refused"));
        }
        self.steps += 1;
        Ok(json!({ "willmore": 10.0 / self.steps as f64, "volume": 1.0, "area": 2.0, "qc_mean": 1.5 }))
    }
    fn state(&self) -> Value {
        json!({})
    }
    fn positions(&self) -> &[[f64; 3]] {
        &self.p
    }
    fn reset(&mut self) {}
    fn time_unit(&self) -> f64 {
        1.0
    }
    fn field(&self, _: SurfaceField) -> Option<Vec<f64>> {
        None
    }
}

fn mock_race(limits: Vec<(usize, f64)>, code: ErrorCode) -> RaceFlow {
    let (mesh, p) = surfaces::icosphere(1);
    let mock = Mock { limits, code, steps: 0, tried: Vec::new(), p: p.clone() };
    let policy = StepPolicy { start: 1.0, max_halvings: 10, grow_after: 3 };
    RaceFlow::from_parts("mock".into(), mesh, p, Some(Box::new(mock)), policy).unwrap()
}

#[test]
fn the_policy_halves_a_refused_step_keeps_the_one_that_worked_and_grows_it_back() {
    // the limit is 0.3 for six steps, then 1
    let mut flow = mock_race(vec![(0, 0.3), (6, 1.0)], ErrorCode::Crumpling);
    let reports: Vec<_> = (0..16).map(|_| flow.step().unwrap()).collect();
    let sizes: Vec<f64> = reports.iter().map(|r| r.step_used).collect();
    // 1 → 0.5 → 0.25; kept; after three clean steps 0.5 is tried, refused, 0.25 again
    assert_eq!(&sizes[..6], &[0.25; 6]);
    assert_eq!(reports[0].halvings, 2);
    assert_eq!(reports[4].halvings, 1);
    // once the limit is 1 the step doubles back to the start and stays there, never above
    assert_eq!(sizes[15], 1.0);
    assert!(sizes.iter().all(|&s| s <= 1.0));
    assert!(sizes.windows(2).all(|w| w[1] == w[0] || w[1] == 2.0 * w[0] || w[1] == 0.5 * w[0]), "{sizes:?}");
    let s = flow.summary(1.5);
    assert_eq!((s.steps, s.step_sizes.clone(), s.seconds), (16, sizes, 1.5));
    assert_eq!((s.willmore, s.volume, s.area, s.qc_mean), (10.0 / 16.0, 1.0, 2.0, 1.5));
    assert!(s.stopped.is_none());
}

#[test]
fn a_refusal_no_smaller_step_fixes_stops_the_flow_with_its_reason() {
    // from step 2 on every step is refused with a final code (slivers)
    let mut flow = mock_race(vec![(0, 1.0), (2, 0.0)], ErrorCode::Slivers);
    flow.step().unwrap();
    flow.step().unwrap();
    let e = flow.step().unwrap_err();
    assert_eq!(e.code, ErrorCode::Slivers);
    assert!(flow.stopped().unwrap().contains("step 3"), "{:?}", flow.stopped());
    assert!(flow.step().is_err(), "a stopped flow stays stopped");
    let s = flow.summary(0.1);
    assert_eq!(s.steps, 2);
    assert!(s.stopped.is_some());
    let v = serde_json::to_value(&s).unwrap();
    let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    keys.sort_unstable();
    assert_eq!(keys, ["area", "flow", "qc_mean", "seconds", "step_sizes", "steps", "stopped", "volume", "willmore"]);
}

/// Steps an unguarded explicit flow (the quality guard off) `n` times at `fraction`; whether it
/// blew up: W rose by more than 10 % in one step, or the positions overflowed (the measured
/// behaviour of docs/mcf.md#mcf-explicit: at 0.9 t_max W never rises by more than 5e-4 in a step).
fn explicit_blows_up(fraction: f64, n: usize) -> bool {
    let (mesh, p) = examples::noisy_sphere(3, examples::DEFAULT_NOISE, 7);
    let o = McfOptions {
        normalization: Normalization::Volume,
        max_flipped_fraction: 1.0,
        max_sliver_fraction: 1.0,
        ..Default::default()
    };
    let mut flow = ExplicitMcf::new(mesh.clone(), p, o).unwrap();
    let mut w = flow.implicit().willmore_energy();
    for _ in 0..n {
        match flow.step(fraction) {
            Ok(_) => {
                let next = flow.implicit().willmore_energy();
                if next > 1.1 * w {
                    return true;
                }
                w = next;
            }
            Err(McfError::NonFinite { .. } | McfError::Degenerate(_)) => return true,
            Err(e) => panic!("{e}"),
        }
    }
    false
}

#[test]
fn the_explicit_step_is_within_a_factor_two_of_the_largest_stable_one() {
    let (mesh, p) = examples::noisy_sphere(3, examples::DEFAULT_NOISE, 7);
    let mut flow = RaceFlow::new(mesh, p, "explicit-mcf").unwrap();
    let mut fraction = 0.0;
    for _ in 0..30 {
        let r = flow.step().unwrap();
        let t_max = r.t_max.expect("explicit MCF reports its limit");
        assert!((r.step_used - 0.9 * t_max).abs() <= 1e-12 * t_max, "{} vs {t_max}", r.step_used);
        assert_eq!(r.halvings, 0);
        fraction = r.step_scale_free;
    }
    assert_eq!(fraction, 0.9);
    // the race's step stays bounded, twice it blows up
    assert!(!explicit_blows_up(fraction, 300), "0.9 t_max blew up");
    assert!(explicit_blows_up(2.0 * fraction, 300), "1.8 t_max stayed bounded");
}

#[test]
fn implicit_mcf_and_the_conformal_flow_lower_willmore_at_their_large_steps() {
    let (mesh, p) = examples::noisy_sphere(3, examples::DEFAULT_NOISE, 7);
    let w0 = RaceFlow::new(mesh.clone(), p.clone(), "cotan").unwrap().summary(0.0).willmore;
    assert!(w0 > 100.0, "{w0}");
    for (entry, most) in [("cotan", f64::INFINITY), ("umbrella", IMPLICIT_START), ("conformal", 1.0)] {
        let mut flow = RaceFlow::new(mesh.clone(), p.clone(), entry).unwrap();
        let mut last = w0;
        for i in 0..4 {
            let r = flow.step().unwrap_or_else(|e| panic!("{entry} step {i}: {e}"));
            // implicit MCF at 1000 h² reaches W ≈ 4π in a step, then may drift up a little as its
            // triangles degrade; the conformal flow refuses a rise above 1 %
            assert!(r.willmore < w0, "{entry} step {i}: W {w0} → {}", r.willmore);
            if entry == "conformal" {
                assert!(r.willmore < 1.01 * last, "{entry} step {i}: W {last} → {}", r.willmore);
            }
            assert!(r.step_scale_free <= IMPLICIT_START.min(most) && r.step_used > 0.0);
            assert!(r.qc_mean >= 1.0 && r.qc_mean.is_finite(), "{entry}: {}", r.qc_mean);
            last = r.willmore;
        }
        assert!(last < 0.5 * w0, "{entry}: W {w0} → {last} in 4 steps");
        let s = flow.summary(1.0);
        assert_eq!((s.steps, s.willmore), (4, last));
        assert!(s.volume > 0.0 && s.area > 0.0);
    }
}

#[test]
fn a_flow_that_refuses_the_mesh_starts_stopped_with_the_input_state() {
    let (mesh, p) = surfaces::grid(4, 4);
    let mut flow = RaceFlow::new(mesh, p.clone(), "conformal").unwrap();
    assert!(flow.stopped().unwrap().starts_with("set-up failed"), "{:?}", flow.stopped());
    assert!(flow.step().is_err());
    assert_eq!(flow.positions(), &p[..]);
    let s = flow.summary(0.0);
    assert_eq!(s.steps, 0);
    assert_eq!(s.qc_mean, 1.0);
    let (mesh, p) = surfaces::icosphere(1);
    let e = RaceFlow::new(mesh, p[..5].to_vec(), "cotan").err().expect("too few positions");
    assert_eq!(e.code, ErrorCode::BadPositions);
}

#[test]
fn keep_stepping_stays_within_ten_percent_of_the_budget() {
    assert!(keep_stepping(5.0, 100.0, 1.0, 0), "every flow takes a step");
    assert!(keep_stepping(0.5, 0.1, 1.0, 3));
    assert!(!keep_stepping(1.0, 0.01, 1.0, 3), "budget spent");
    assert!(!keep_stepping(0.95, 0.2, 1.0, 3), "the next step would end at 1.15");
    assert!(keep_stepping(0.95, 0.15, 1.0, 3));
}

#[test]
fn the_native_race_runs_each_flow_for_its_budget() {
    let (mesh, p) = examples::noisy_sphere(3, examples::DEFAULT_NOISE, 7);
    let s = 1.0;
    let out = race(&mesh, &p, &["cotan", "explicit-mcf", "conformal"], s).unwrap();
    assert_eq!(out.iter().map(|r| r.flow.as_str()).collect::<Vec<_>>(), ["cotan", "explicit-mcf", "conformal"]);
    for r in &out {
        assert!(r.steps >= 1 && r.step_sizes.len() == r.steps, "{r:?}");
        assert!(r.stopped.is_some() || (r.seconds - s).abs() <= 0.1 * s, "{}: {} s", r.flow, r.seconds);
    }
    assert!(race(&mesh, &p, &["cotan", "nope"], s).is_err());
}
