//! The kernels' surface-flow constructor and the adaptive step.

use decflow_kernels::adaptive::{adaptive_step, MAX_HALVINGS, REFUSED_PHASE};
use decflow_kernels::core::ErrorCode;
use decflow_kernels::dec::generate::{examples, surfaces};
use decflow_kernels::surface::{surface_stepper, SurfaceFlowKind, SurfaceOptions};

#[test]
fn options_parse_with_the_flow_default_and_refuse_unknown_keys_and_names() {
    let o =
        SurfaceOptions::from_json(r#"{"laplacian": "umbrella", "normalize": "volume", "fixBoundary": true}"#).unwrap();
    let SurfaceOptions::Mcf(m) = o else { panic!("mcf is the default flow") };
    assert_eq!(m.laplacian.name(), "umbrella");
    assert!(m.fix_boundary);
    assert_eq!(SurfaceOptions::from_json("").unwrap().kind(), SurfaceFlowKind::Mcf);
    let c = SurfaceOptions::from_json(r#"{"flow": "conformal", "eigen": {"method": "direct"}}"#).unwrap();
    let SurfaceOptions::Conformal(c) = c else { panic!() };
    assert_eq!(c.eigen.method.name(), "krylov"); // "direct" is the alias of the Krylov method
    for bad in [
        r#"{"laplacian": "cotangent"}"#,
        r#"{"flow": "conformal", "laplacian": "cotan"}"#,
        r#"{"normalise": "volume"}"#,
        r#"{"flow": "willmore"}"#,
        "[1, 2]",
    ] {
        let e = SurfaceOptions::from_json(bad).unwrap_err();
        assert_eq!(e.code, ErrorCode::InvalidOption, "{bad}: {e}");
    }
    let e = SurfaceOptions::from_json(r#"{"laplacian": "cotangent"}"#).unwrap_err();
    assert!(
        e.message.contains("unknown Laplacian 'cotangent' (use cotan, umbrella, scale-umbrella, intrinsic-delaunay)"),
        "{e}"
    );
}

#[test]
fn setup_refusals_carry_codes_without_retry() {
    let (m, p) = surfaces::grid(4, 4);
    let e = surface_stepper(m, p, SurfaceOptions::from_json(r#"{"flow": "conformal"}"#).unwrap()).err().unwrap();
    assert_eq!(e.code, ErrorCode::HasBoundary);
    assert!(!e.retry_smaller_step);
}

#[test]
fn adaptive_step_halves_a_refused_step_and_reports_it() {
    // a conformal step far too large for the bumpy blob: refused (flipped or collapsed triangles,
    // or a Willmore increase), then accepted at a halved τ
    let (m, p) = examples::bumpy_blob(3);
    let o = SurfaceOptions::from_json(r#"{"flow": "conformal"}"#).unwrap();
    let mut flow = surface_stepper(m.clone(), p.clone(), o).unwrap();
    let direct = flow.step(8.0);
    let e = direct.expect_err("τ = 8 is refused");
    assert!(e.retry_smaller_step, "{e}");
    assert_eq!(flow.positions(), &p[..], "a refusal keeps the mesh");
    let mut marks = Vec::new();
    let r = adaptive_step(&mut *flow, 8.0, MAX_HALVINGS, &mut |p| marks.push(p)).unwrap();
    assert!(r.halvings >= 1 && r.halvings <= MAX_HALVINGS);
    // every refused try is closed by its own mark, so its time is not counted as the retry's
    assert_eq!(marks.iter().filter(|&&p| p == REFUSED_PHASE).count(), r.halvings as usize, "{marks:?}");
    assert_ne!(marks.last(), Some(&REFUSED_PHASE));
    assert_eq!(r.step_used, 8.0 / 2f64.powi(r.halvings as i32));
    assert_eq!(r.report["tau"], r.step_used);
    // a step that succeeds is not halved
    let mut f2 = surface_stepper(m, p, o).unwrap();
    let r = adaptive_step(&mut *f2, 0.1, MAX_HALVINGS, &mut |_| {}).unwrap();
    assert_eq!((r.halvings, r.step_used), (0, 0.1));
}

#[test]
fn explicit_mcf_takes_the_mcf_options_and_steps_a_fraction_of_its_stable_limit() {
    let o = SurfaceOptions::from_json(r#"{"flow": "explicit-mcf", "laplacian": "umbrella", "normalize": "volume"}"#)
        .unwrap();
    assert_eq!(o.kind(), SurfaceFlowKind::ExplicitMcf);
    let SurfaceOptions::ExplicitMcf(m) = o else { panic!() };
    assert_eq!(m.laplacian.name(), "umbrella");
    assert!(SurfaceOptions::from_json(r#"{"flow": "explicit-mcf", "eigen": {}}"#).is_err());
    let (mesh, p) = examples::noisy_sphere(2, 0.3, 4);
    let mut flow = surface_stepper(mesh, p, o).unwrap();
    assert_eq!(flow.time_unit(), 1.0, "the step is a fraction of t_max");
    let r = flow.step(0.9).unwrap();
    let (t, t_max) = (r["t"].as_f64().unwrap(), r["t_max"].as_f64().unwrap());
    assert!((t - 0.9 * t_max).abs() <= 1e-15 * t_max && r["willmore"].as_f64().unwrap() > 0.0, "{r}");
    let e = flow.step(-1.0).unwrap_err();
    assert_eq!(e.code, ErrorCode::InvalidStep);
}
