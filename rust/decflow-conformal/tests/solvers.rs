//! The iterative paths give the direct paths' results (docs/conformal.md#conformal-lobpcg,
//! docs/conformal.md#conformal-periods): the period conditions by PCG with the scalar
//! preconditioner against the Cholesky of E₀, and whole flows of surfaces with handles with the
//! default (preconditioned) eigensolver against the direct one.

use decflow_conformal::pattern::VertexPattern;
use decflow_conformal::periods::{handle_cycles, period_constraints, PeriodSystem};
use decflow_conformal::*;
use decflow_dec::generate::examples::SurfaceExample;
use decflow_dec::geometry::MeshGeometry;

#[test]
fn the_period_functions_by_pcg_equal_the_direct_ones() {
    for (ex, res) in [(SurfaceExample::BumpyTorus, 3), (SurfaceExample::BumpyGenus2, 1)] {
        let (m, p) = ex.generate(Some(res));
        let pattern = VertexPattern::new(&m);
        let n = m.n_vertices();
        let diag_pos: Vec<[usize; 4]> = (0..n)
            .map(|i| {
                let (base, stride) = pattern.block_offset(pattern.pairs.diag[i], i);
                [base, base + stride + 1, base + 2 * stride + 2, base + 3 * stride + 3]
            })
            .collect();
        let area = MeshGeometry::new(&m, &p).unwrap().require_cotan().mass.clone();
        let cycles = handle_cycles(&m);
        let run = |direct: bool| {
            let mut sys = PeriodSystem::new(&pattern).unwrap();
            let c = period_constraints(&m, &p, &pattern, &diag_pos, &cycles, &area, &mut sys, direct).unwrap();
            (c, sys.last_iterations, sys.factorizations)
        };
        let (a, it_a, f_a) = run(false);
        let (b, it_b, f_b) = run(true);
        assert_eq!(a.len(), 3 * cycles.len());
        assert!(it_a > 0 && f_a == 0, "{ex}: PCG {it_a} iterations, {f_a} factorisations");
        assert!(it_b == 0 && f_b == 1);
        for (x, y) in a.iter().zip(&b) {
            let scale = y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            let err = x.iter().zip(y).fold(0.0f64, |s, (u, v)| s.max((u - v).abs()));
            assert!(err <= 1e-9 * scale, "{ex}: {err:e} of {scale:e}");
        }
    }
}

/// Five steps of τ = 0.5 (adaptive off) on the bumpy torus and two on the genus-2 plate: the
/// default path (LOBPCG, PCG periods) and the direct one (Cholesky + Krylov, Cholesky periods)
/// agree to W 1e-8 relative and positions 1e-7 relative to the mesh's size.
#[test]
fn surfaces_with_handles_flow_the_same_on_the_iterative_and_the_direct_path() {
    for (ex, res, steps) in [(SurfaceExample::BumpyTorus, 3, 5), (SurfaceExample::BumpyGenus2, 1, 2)] {
        let (m, p) = ex.generate(Some(res));
        let mut fast = ConformalFlow::new(m.clone(), p.clone(), ConformalOptions::default()).unwrap();
        let mut o = ConformalOptions::default();
        o.eigen.method = EigenMethod::Krylov;
        let mut direct = ConformalFlow::new(m, p, o).unwrap();
        for s in 0..steps {
            let a = fast.step(0.5).unwrap_or_else(|e| panic!("{ex} step {s}: {e}"));
            let b = direct.step(0.5).unwrap();
            assert!((a.willmore - b.willmore).abs() <= 1e-8 * b.willmore, "{ex} step {s}: W {} vs {}", a.willmore, b.willmore);
        }
        let size = direct.positions().iter().fold(0.0f64, |s, q| s.max(q.iter().fold(0.0f64, |t, x| t.max(x.abs()))));
        let err = fast
            .positions()
            .iter()
            .zip(direct.positions())
            .fold(0.0f64, |s, (a, b)| (0..3).fold(s, |t, c| t.max((a[c] - b[c]).abs())));
        assert!(err <= 1e-7 * size, "{ex}: positions differ by {err:e} (size {size})");
        assert_eq!(fast.period_solver_stats().1, 0, "{ex}: the default path factored E₀");
    }
}

/// A refused step's retry reuses the period functions of the same state (they do not depend on
/// τ): one period solve for both tries, and the same step as a flow that never tried the big τ.
#[test]
fn a_retry_reuses_the_period_functions() {
    let (m, p) = SurfaceExample::BumpyTorus.generate(Some(3));
    let mut f = ConformalFlow::new(m.clone(), p.clone(), ConformalOptions::default()).unwrap();
    assert!(f.step(8.0).is_err(), "τ = 8 is refused on the bumpy torus");
    let a = f.step(0.5).unwrap();
    assert_eq!(f.period_solves(), 1);
    let mut g = ConformalFlow::new(m, p, ConformalOptions::default()).unwrap();
    let b = g.step(0.5).unwrap();
    assert_eq!(a.willmore, b.willmore);
    assert_eq!(f.positions(), g.positions());
    g.step(0.5).unwrap();
    assert_eq!(g.period_solves(), 2, "a new state needs a new solve");
}
