//! Explicit (forward Euler) MCF (docs/mcf.md#mcf-explicit): the power-iteration λ_max against a
//! dense eigen-solve, and the stability bound t_max = 2/λ_max seen from both sides — at 0.9 t_max
//! the flow stays bounded over many steps, at 1.8 t_max (the step doubled) it blows up.

use decflow_core::Coded;
use decflow_dec::generate::examples;
use decflow_dec::geometry::willmore_energy;
use decflow_dec::TriangleMesh;
use decflow_mcf::{ExplicitMcf, LaplacianKind, McfError, McfOptions, Normalization};
use nalgebra::{DMatrix, SymmetricEigen};

/// The quality guard off, so what is seen is the scheme's own (in)stability.
fn unguarded(laplacian: LaplacianKind) -> McfOptions {
    McfOptions { laplacian, max_flipped_fraction: 1.0, max_sliver_fraction: 1.0, ..Default::default() }
}

fn max_radius(p: &[[f64; 3]]) -> f64 {
    p.iter().map(|q| (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt()).fold(0.0, f64::max)
}

/// λ_max of M⁻¹L by a dense symmetric eigen-solve of M^{-1/2} L M^{-1/2}.
fn dense_lambda_max(mesh: &TriangleMesh, p: &[[f64; 3]], lap: LaplacianKind) -> f64 {
    let w = lap.weights(mesh, p).unwrap();
    let l = DMatrix::from(&w.laplacian(mesh));
    let s: Vec<f64> = w.mass.iter().map(|m| 1.0 / m.sqrt()).collect();
    let a = DMatrix::from_fn(l.nrows(), l.ncols(), |i, j| s[i] * l[(i, j)] * s[j]);
    SymmetricEigen::new(a).eigenvalues.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn power_iteration_finds_the_largest_eigenvalue_of_the_dense_solve() {
    for lap in [LaplacianKind::Cotan, LaplacianKind::Umbrella, LaplacianKind::ScaleUmbrella] {
        let (mesh, p) = examples::noisy_sphere(2, 0.4, 3);
        let want = dense_lambda_max(&mesh, &p, lap);
        let mut flow = ExplicitMcf::new(mesh, p, McfOptions::with_laplacian(lap)).unwrap();
        let (got, iterations) = flow.lambda_max().unwrap();
        // a Rayleigh quotient: never above the true value
        assert!(got <= want * (1.0 + 1e-12), "{lap:?}: {got} > {want}");
        assert!((want - got) / want < 1e-3, "{lap:?}: power {got} vs dense {want} ({iterations} iterations)");
    }
}

#[test]
fn the_step_is_the_fraction_of_the_stable_limit_and_the_limit_follows_the_mesh() {
    let (mesh, p) = examples::noisy_sphere(2, 0.4, 3);
    let want = dense_lambda_max(&mesh, &p, LaplacianKind::Cotan);
    let mut flow = ExplicitMcf::new(mesh.clone(), p, McfOptions::default()).unwrap();
    let r = flow.step(0.9).unwrap();
    assert!((r.t_max - 2.0 / want).abs() / (2.0 / want) < 1e-3, "t_max {} vs 2/λ {}", r.t_max, 2.0 / want);
    assert!((r.t - 0.9 * r.t_max).abs() <= 1e-15 * r.t);
    for _ in 0..20 {
        flow.step(0.9).unwrap();
    }
    // warm-started estimates stay on the dense value at the moved positions
    let moved = flow.positions().to_vec();
    let want = dense_lambda_max(&mesh, &moved, LaplacianKind::Cotan);
    let r = flow.step(0.9).unwrap();
    assert!((r.lambda_max - want).abs() / want < 1e-3, "{} vs {want}", r.lambda_max);
    assert!(r.power_iterations <= decflow_mcf::explicit::WARM_POWER_ITERATIONS);
}

/// Steps an unguarded flow `n` times at `fraction`: the largest relative rise of W in one step, the
/// faces turned over in all, the largest radius, the error that ended it early (if any) and W at
/// the end.
fn run(lap: LaplacianKind, fraction: f64, n: usize) -> (f64, usize, f64, Option<McfError>, f64) {
    let (mesh, p) = examples::noisy_sphere(3, examples::DEFAULT_NOISE, 7);
    let mut w = willmore_energy(&mesh, &p).unwrap();
    let mut flow = ExplicitMcf::new(mesh.clone(), p, unguarded(lap)).unwrap();
    let (mut rise, mut turned, mut radius) = (f64::NEG_INFINITY, 0, 0.0f64);
    for _ in 0..n {
        match flow.step(fraction) {
            Ok(r) => {
                let next = willmore_energy(&mesh, flow.positions()).unwrap();
                rise = rise.max(next / w - 1.0);
                w = next;
                turned += r.turned_over;
                radius = radius.max(max_radius(flow.positions()));
            }
            Err(e) => return (rise, turned, radius, Some(e), w),
        }
    }
    (rise, turned, radius, None, w)
}

const LAPLACIANS: [LaplacianKind; 3] = [LaplacianKind::Cotan, LaplacianKind::Umbrella, LaplacianKind::ScaleUmbrella];

#[test]
fn at_nine_tenths_of_the_limit_the_noisy_sphere_stays_bounded_and_smooths() {
    for lap in LAPLACIANS {
        let (mesh, p) = examples::noisy_sphere(3, examples::DEFAULT_NOISE, 7);
        let (r0, w0) = (max_radius(&p), willmore_energy(&mesh, &p).unwrap());
        let (rise, turned, radius, err, w) = run(lap, 0.9, 400);
        assert!(err.is_none(), "{lap:?}: {err:?}");
        // W never rises by more than 0.1 % in a step (measured: at most 5e-4, umbrella), no face turns over
        assert!(rise < 1e-3, "{lap:?}: W rose by {rise} in a step");
        assert_eq!(turned, 0, "{lap:?}");
        assert!(radius <= r0 * (1.0 + 1e-9), "{lap:?}: grew to {radius}");
        assert!(w < 0.2 * w0, "{lap:?}: W {w0} → {w}");
    }
}

#[test]
fn at_twice_that_step_the_flow_blows_up() {
    for lap in LAPLACIANS {
        let (mesh, p) = examples::noisy_sphere(3, examples::DEFAULT_NOISE, 7);
        let r0 = max_radius(&p);
        // within 20 steps the energy rises by more than 10 % in one step and faces turn over
        let (rise, turned, _, err, _) = run(lap, 1.8, 20);
        assert!(err.is_none(), "{lap:?}: {err:?}");
        assert!(rise > 0.1 && turned > 0, "{lap:?}: W rose by at most {rise}, {turned} faces turned over");
        let (_, _, radius, err, _) = run(lap, 1.8, 300);
        if lap == LaplacianKind::Umbrella {
            // the umbrella's λ_max does not depend on the geometry: the zig-zag mode grows geometrically
            // until a coordinate overflows
            assert!(matches!(err, Some(McfError::NonFinite { .. })) || radius > 1e3 * r0, "{err:?}, radius {radius}");
        }
        // with the energy guard on, the first step that raises W by more than 1 % is refused
        let o = McfOptions { max_willmore_increase: Some(0.01), ..unguarded(lap) };
        let mut flow = ExplicitMcf::new(mesh.clone(), p.clone(), o).unwrap();
        let refused = (0..20).find_map(|_| {
            let before = flow.positions().to_vec();
            flow.step(1.8).err().map(|e| (e, before))
        });
        let (err, before) = refused.expect("the energy guard refuses a step");
        assert!(matches!(err, McfError::EnergyIncrease { .. }), "{lap:?}: {err}");
        assert_eq!(flow.positions(), &before[..], "the last good mesh is kept");
        assert!(err.retry_smaller_step());
        // with the quality guard on (the defaults) the umbrella flows' crumpling is refused, the last good mesh kept
        if lap != LaplacianKind::Cotan {
            let mut flow = ExplicitMcf::new(mesh.clone(), p.clone(), McfOptions::with_laplacian(lap)).unwrap();
            let refused = (0..50).find_map(|_| {
                let before = flow.positions().to_vec();
                flow.step(1.8).err().map(|e| (e, before))
            });
            let (err, before) = refused.expect("the guard refuses a step");
            assert!(matches!(err, McfError::Crumpling { .. }), "{lap:?}: {err}");
            assert_eq!(flow.positions(), &before[..], "the last good mesh is kept");
        }
    }
}

#[test]
fn volume_normalisation_and_bad_fractions() {
    let (mesh, p) = examples::noisy_sphere(2, 0.3, 5);
    let o = McfOptions { normalization: Normalization::Volume, ..Default::default() };
    let mut flow = ExplicitMcf::new(mesh, p, o).unwrap();
    let v0 = flow.state().volume;
    for _ in 0..30 {
        flow.step(0.9).unwrap();
    }
    assert!((flow.state().volume - v0).abs() < 1e-10 * v0.abs());
    let before = flow.positions().to_vec();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(flow.step(bad), Err(McfError::InvalidStep { .. })));
    }
    assert_eq!(flow.positions(), &before[..]);
}
