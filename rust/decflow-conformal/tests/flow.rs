//! docs/checks.md#checks-conformal Flow 4: checkable properties of the conformal flow.

use decflow_conformal::dirac::{dirac_factors, dirac_matrix};
use decflow_conformal::direction::{constraint_basis, inner, orthonormalize};
use decflow_conformal::eigen::{inverse_iteration, EigenOptions};
use decflow_conformal::normalize::procrustes_align;
use decflow_conformal::*;
use decflow_dec::generate::surfaces::{grid, icosphere, torus};
use decflow_dec::geometry;
use decflow_dec::TriangleMesh;
use decflow_dec::generate::examples::{bumpy_blob, ellipsoid, noisy_sphere};
use decflow_solve::CholeskySolver;
use nalgebra::{DMatrix, Matrix3, Vector3};
use nalgebra_sparse::{CooMatrix, CscMatrix};

const ELLIPSOID: [f64; 3] = [1.0, 0.7, 0.5];

fn flow(m: &TriangleMesh, p: &[[f64; 3]]) -> ConformalFlow {
    ConformalFlow::new(m.clone(), p.to_vec(), ConformalOptions::default()).expect("supported mesh")
}

fn dense(a: &CscMatrix<f64>) -> DMatrix<f64> {
    let mut d = DMatrix::zeros(a.nrows(), a.ncols());
    for (r, c, v) in a.triplet_iter() {
        d[(r, c)] += *v;
    }
    d
}

fn max_abs(d: &DMatrix<f64>) -> f64 {
    d.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// Max vertex distance after the best similarity of `x` onto `y`, relative to the size of y.
fn similarity_distance(x: &[[f64; 3]], y: &[[f64; 3]]) -> f64 {
    let w = vec![1.0; x.len()];
    let a = procrustes_align(x, y, &w);
    let size = y.iter().map(|q| (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt()).fold(0.0f64, f64::max);
    a.iter()
        .zip(y)
        .map(|(a, b)| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt())
        .fold(0.0f64, f64::max)
        / size
}

fn reference_icosphere_willmore() -> f64 {
    let (m, p) = icosphere(4);
    flow(&m, &p).willmore()
}

/// A slightly irregular small mesh: level-1 ellipsoid with deterministic bumps.
fn small_mesh(level: u32) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (m, mut p) = ellipsoid(level, ELLIPSOID);
    for (i, q) in p.iter_mut().enumerate() {
        let s = 1.0 + 0.05 * ((i as f64) * 1.7).sin();
        *q = [q[0] * s, q[1] * s, q[2] * s];
    }
    (m, p)
}

#[test]
fn assembly_equals_explicit_product() {
    let (m, p) = small_mesh(1);
    let rho: Vec<f64> = (0..m.n_vertices()).map(|i| 0.3 * ((i as f64) * 0.9).cos()).collect();
    let e = dense(&dirac_matrix(&m, &p, &rho));
    let (d, r, af) = dirac_factors(&m, &p, &rho);
    let dr = &d - &r;
    let mut mf = CooMatrix::new(4 * af.len(), 4 * af.len());
    for (f, &a) in af.iter().enumerate() {
        for c in 0..4 {
            mf.push(4 * f + c, 4 * f + c, a);
        }
    }
    let mf = CscMatrix::from(&mf);
    let prod = &(&dr.transpose() * &mf) * &dr;
    let prod = dense(&prod);
    let scale = max_abs(&prod);
    let diff = max_abs(&(&e - &prod));
    assert!(diff <= 1e-12 * scale, "|E − (D−R)ᵀM_F(D−R)| = {diff:e}, scale {scale}");
    let asym = max_abs(&(&e - e.transpose()));
    assert!(asym <= 1e-14 * scale, "E not symmetric: {asym:e}");
    // D annihilates constants (edges of a face sum to zero)
    let ones: Vec<f64> = (0..4 * m.n_vertices()).map(|i| if i % 4 == 0 { 1.0 } else { 0.0 }).collect();
    let dd = dense(&d);
    let v = &dd * DMatrix::from_column_slice(ones.len(), 1, &ones);
    assert!(max_abs(&v) <= 1e-12 * max_abs(&dd));
}

#[test]
fn smallest_eigenvalue_has_multiplicity_four() {
    let (m, p) = small_mesh(2);
    let f = flow(&m, &p);
    let rho = f.willmore_rho(0.5);
    let e = dense(&dirac_matrix(&m, &p, &rho));
    let a = geometry::barycentric_vertex_areas(&m, &p).unwrap();
    let n = 4 * m.n_vertices();
    let mut c = e.clone();
    for i in 0..n {
        for j in 0..n {
            c[(i, j)] /= (a[i / 4] * a[j / 4]).sqrt();
        }
    }
    let mut ev: Vec<f64> = c.symmetric_eigen().eigenvalues.iter().cloned().collect();
    ev.sort_by(|x, y| x.partial_cmp(y).unwrap());
    println!("smallest eigenvalues: {:?}", &ev[..9]);
    assert!(ev[0] > -1e-10 * ev[n - 1], "E is PSD");
    for k in 1..4 {
        assert!((ev[k] - ev[0]).abs() <= 1e-8 * ev[4], "eigenvalue {k} = {} vs {}", ev[k], ev[0]);
    }
    assert!(ev[4] > 10.0 * ev[0] && ev[4] > ev[0] + 1e-6, "gap after the first quadruple");
    for k in 5..8 {
        assert!((ev[k] - ev[4]).abs() <= 1e-8 * ev[n - 1], "second quadruple");
    }
}

#[test]
fn inverse_iteration_converges_and_rho_zero_is_trivial() {
    let (m, p) = ellipsoid(4, ELLIPSOID);
    let f = flow(&m, &p);
    let a = geometry::barycentric_vertex_areas(&m, &p).unwrap();
    let total: f64 = a.iter().sum();
    for (rho, label) in [(f.willmore_rho(0.5), "willmore"), (vec![0.0; m.n_vertices()], "zero")] {
        let mut k = dirac_matrix(&m, &p, &rho);
        let mean_d: f64 =
            (0..k.nrows()).map(|i| k.get_entry(i, i).unwrap().into_value()).sum::<f64>() / k.nrows() as f64;
        let sigma = 1e-10 * mean_d / (total / a.len() as f64);
        for (i, &ai) in a.iter().enumerate() {
            for c in 0..4 {
                if let Some(nalgebra_sparse::SparseEntryMut::NonZero(v)) = k.get_entry_mut(4 * i + c, 4 * i + c) {
                    *v += sigma * ai;
                }
            }
        }
        let mut s = CholeskySolver::new();
        s.factor(&k).unwrap();
        let opts =
            EigenOptions { method: EigenMethod::Power, min_iterations: 1, tolerance: 1e-10, ..Default::default() };
        let r = inverse_iteration(&k, sigma, &a, &mut s, &opts, total / (4.0 * std::f64::consts::PI)).unwrap();
        println!("{label}: γ = {:.3e}, residual {:.2e} after {} iterations", r.eigenvalue, r.residual, r.iterations);
        assert!(r.residual < 1e-10 && r.iterations <= 3, "{label}: residual {:e} in {}", r.residual, r.iterations);
        if label == "zero" {
            assert!(r.eigenvalue.abs() < 1e-12, "γ(ρ=0) = {:e}", r.eigenvalue);
            // λ constant
            let l0 = &r.lambda[0..4];
            let norm0 = l0.iter().map(|x| x * x).sum::<f64>().sqrt();
            let spread = (0..m.n_vertices())
                .map(|i| (0..4).map(|c| (r.lambda[4 * i + c] - l0[c]).powi(2)).sum::<f64>().sqrt())
                .fold(0.0f64, f64::max);
            assert!(spread <= 1e-9 * norm0, "λ spread {spread:e}");
        } else {
            assert!(r.eigenvalue > 0.0);
        }
    }
}

#[test]
fn rho_zero_returns_input_up_to_similarity() {
    for (m, p) in [ellipsoid(3, ELLIPSOID), bumpy_blob(3), noisy_sphere(3, 0.3, 2)] {
        let mut f = flow(&m, &p);
        let r = f.spin_transform(&vec![0.0; m.n_vertices()]).unwrap();
        let d = similarity_distance(f.positions(), &p);
        println!(
            "ρ = 0: residual {:.2e} after {} iterations, γ {:.2e}, distance {d:.2e}",
            r.eigen_residual, r.eigen_iterations, r.eigenvalue
        );
        assert!(d <= 1e-10, "ρ = 0 moved the mesh by {d:e} (relative)");
        assert!(r.qc_max - 1.0 < 1e-9, "qc_max {}", r.qc_max);
        assert!((r.willmore - r.willmore_before).abs() <= 1e-9 * r.willmore);
    }
}

#[test]
fn sign_of_rho() {
    let (m, p) = ellipsoid(4, ELLIPSOID);
    let tau = 0.25;
    let mut down = flow(&m, &p);
    let w0 = down.willmore();
    let rho = down.willmore_rho(tau);
    let r = down.spin_transform(&rho).unwrap();
    assert!(r.willmore < w0 - 0.1, "ρ = −2τPH: {w0} → {}", r.willmore);
    let opts = ConformalOptions { max_willmore_increase: f64::INFINITY, ..Default::default() };
    let mut up = ConformalFlow::new(m.clone(), p.clone(), opts).unwrap();
    let neg: Vec<f64> = rho.iter().map(|x| -x).collect();
    let r = up.spin_transform(&neg).unwrap();
    assert!(r.willmore > w0 + 0.1, "ρ = +2τPH: {w0} → {}", r.willmore);
}

#[test]
fn projection_removes_constraints() {
    for (m, p) in [ellipsoid(4, ELLIPSOID), bumpy_blob(3), noisy_sphere(3, 0.5, 3)] {
        let f = flow(&m, &p);
        let rho = f.willmore_rho(1.0);
        let a = f.vertex_areas();
        let nr = inner(&rho, &rho, a).sqrt();
        assert!(nr > 0.0);
        for c in constraint_basis(f.vertex_normals()) {
            let nc = inner(&c, &c, a).sqrt();
            let ip = inner(&rho, &c, a);
            assert!(ip.abs() <= 1e-12 * nr * nc, "⟨ρ, c⟩ = {ip:e}, ‖ρ‖ {nr}, ‖c‖ {nc}");
        }
        // the orthonormal basis is orthonormal
        let onb = orthonormalize(&constraint_basis(f.vertex_normals()), a);
        assert_eq!(onb.len(), 4);
        for i in 0..4 {
            for j in 0..4 {
                let v = inner(&onb[i], &onb[j], a);
                assert!((v - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn willmore_decreases_monotonically() {
    let w_ref = reference_icosphere_willmore();
    assert!((w_ref - 12.55).abs() < 0.01, "icosphere-4 W = {w_ref}");
    for (name, (m, p)) in [("ellipsoid", ellipsoid(4, ELLIPSOID)), ("bumpy", bumpy_blob(4))] {
        for tau in [0.1, 0.25, 0.5, 0.75] {
            let mut f = flow(&m, &p);
            let mut w = f.willmore();
            let mut hist = vec![w];
            for _ in 0..4 {
                let r = f.step(tau).unwrap_or_else(|e| panic!("{name} τ={tau}: {e}"));
                assert!(r.willmore < w, "{name} τ={tau}: W rose {w} → {}", r.willmore);
                assert!(r.eigen_residual < 1e-10, "{name}: residual {}", r.eigen_residual);
                w = r.willmore;
                hist.push(w);
            }
            println!("{name} τ={tau}: {hist:.5?}");
            if tau == 0.5 {
                assert!((w - w_ref).abs() <= 0.005 * w_ref, "{name}: W after 4 steps {w} vs {w_ref}");
            }
        }
    }
}

#[test]
fn ellipsoid_run_is_conformal() {
    let (m, p) = ellipsoid(4, ELLIPSOID);
    let mut f = flow(&m, &p);
    let mut last = None;
    for _ in 0..3 {
        last = Some(f.step(0.5).unwrap());
    }
    let r = last.unwrap();
    println!(
        "QC {:.4}/{:.4}, angles {:.3}/{:.3} deg, W {:.5}",
        r.qc_mean, r.qc_max, r.angle_change_mean_deg, r.angle_change_max_deg, r.willmore
    );
    assert!(r.qc_mean <= 1.03 && r.qc_max <= 1.05, "QC {} / {}", r.qc_mean, r.qc_max);
    assert!(r.angle_change_mean_deg <= 1.0 && r.angle_change_max_deg <= 2.0);
    let d = f.face_distortion();
    assert_eq!(d.len(), m.n_faces());
    let mean = d.iter().sum::<f64>() / d.len() as f64;
    assert!((mean - r.qc_mean).abs() < 1e-12 && d.iter().all(|&x| x >= 1.0));
    assert!((r.area - f.target_area()).abs() <= 1e-10 * r.area, "area restored");
    let c = decflow_conformal::normalize::weighted_centroid(f.positions(), f.vertex_areas());
    assert!(c.iter().all(|x| x.abs() < 1e-12), "centroid at the origin: {c:?}");
}

#[test]
fn round_sphere_is_nearly_fixed() {
    let (m, p) = icosphere(3);
    let mut f = flow(&m, &p);
    let r = f.step(0.5).unwrap();
    let d = similarity_distance(f.positions(), &p);
    println!("icosphere-3: displacement {d:e}, W {} → {}", r.willmore_before, r.willmore);
    assert!(d <= 1e-3, "sphere moved by {d}");
}

#[test]
fn willmore_invariant_under_similarities() {
    let (m, p) = bumpy_blob(3);
    let rot = Matrix3::from(nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 2.0));
    let (s, t) = (3.7, Vector3::new(1.0, -2.0, 0.5));
    let q: Vec<[f64; 3]> = p
        .iter()
        .map(|x| {
            let v = s * (rot * Vector3::new(x[0], x[1], x[2])) + t;
            [v[0], v[1], v[2]]
        })
        .collect();
    let (mut a, mut b) = (flow(&m, &p), flow(&m, &q));
    assert!((a.willmore() - b.willmore()).abs() <= 1e-12 * a.willmore());
    let (ra, rb) = (a.step(0.5).unwrap(), b.step(0.5).unwrap());
    assert!((ra.willmore - rb.willmore).abs() <= 1e-9 * ra.willmore, "{} vs {}", ra.willmore, rb.willmore);
    assert!((ra.eigen_residual - rb.eigen_residual).abs() <= 1e-10, "residual is scale-invariant");
    // the flow commutes with similarities
    let d = similarity_distance(b.positions(), a.positions());
    assert!(d <= 1e-8, "flows differ by {d:e}");
}

/// `$DECFLOW_SHARED` (when set and not empty) or the folder `shared` beside the clone.
fn shared_dir() -> std::path::PathBuf {
    match std::env::var_os("DECFLOW_SHARED") {
        Some(d) if !d.is_empty() => d.into(),
        _ => std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared"),
    }
}

/// Ignored without ../shared (build.rs sets `cfg(decflow_shared)`); fails when
/// `DECFLOW_REQUIRE_SHARED=1` and the mesh is missing.
#[test]
#[cfg_attr(not(decflow_shared), ignore = "needs ../shared/meshes")]
fn spot_flows_without_inversions() {
    let path = shared_dir().join("meshes/spot.obj");
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("needs {}: {e}", path.display()));
    let (m, p) = decflow_dec::obj::read_obj(&bytes).unwrap().to_mesh().unwrap();
    let mut f = flow(&m, &p);
    let mut w = f.willmore();
    print!("spot ({} V): W {w:.4}", m.n_vertices());
    for _ in 0..3 {
        // the inversion guard (face normal vs previous step) is on by default: Ok means no flip
        let r = f.step(0.5).unwrap_or_else(|e| panic!("spot: {e}"));
        print!(
            " → {:.4} (QC {:.3}/{:.3}, res {:.1e}, {} {} it)",
            r.willmore,
            r.qc_mean,
            r.qc_max,
            r.eigen_residual,
            r.eigen_method.name(),
            r.eigen_iterations
        );
        assert!(r.willmore < w);
        w = r.willmore;
    }
    println!();
    // no face inverted relative to the input (after aligning rotation)
    let a = procrustes_align(f.positions(), &p, &vec![1.0; p.len()]);
    let (n0, n1) = (geometry::face_normals(&m, &p).unwrap(), geometry::face_normals(&m, &a).unwrap());
    let flipped = n0.iter().zip(&n1).filter(|(x, y)| x[0] * y[0] + x[1] * y[1] + x[2] * y[2] <= 0.0).count();
    println!("faces with normal turned > 90° vs input (large turns are legitimate): {flipped}");
    // an inverted triangle folds against its neighbours: count edges whose two faces point
    // against each other, before and after
    let folds = |q: &[[f64; 3]]| {
        let n = geometry::face_normals(&m, q).unwrap();
        (0..m.n_edges())
            .filter(|&e| {
                let f = m.edge_faces(e);
                f.len() == 2 && {
                    let (a, b) = (n[f[0] as usize], n[f[1] as usize]);
                    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 0.0
                }
            })
            .count()
    };
    let (f0, f1) = (folds(&p), folds(f.positions()));
    println!("folded edges: input {f0}, after 3 steps {f1}");
    assert!(f1 <= f0, "new folds appeared: {f0} → {f1}");
}

#[test]
fn unsupported_meshes_get_clear_errors() {
    // a torus flows with every constraint set (without {1, N} it keeps the handle conditions)
    let (m, p) = torus(1.0, 0.4, 24, 12).unwrap();
    let off = ConformalOptions { constraints: ConstraintSet::NoProjection, ..Default::default() };
    let mut t = ConformalFlow::new(m, p, ConformalOptions::default()).unwrap();
    assert_eq!(t.handle_cycles(), 2);
    t.set_options(off).unwrap();

    let (m, p) = grid(4, 4);
    let e = ConformalFlow::new(m, p, ConformalOptions::default()).err().expect("disc refused");
    assert!(e.to_string().contains("boundary"), "{e}");

    let (m1, p1) = icosphere(1);
    let nv = m1.n_vertices() as u32;
    let mut faces = m1.faces().to_vec();
    faces.extend(m1.faces().iter().map(|f| [f[0] + nv, f[1] + nv, f[2] + nv]));
    let mut p2 = p1.clone();
    p2.extend(p1.iter().map(|q| [q[0] + 3.0, q[1], q[2]]));
    let m2 = TriangleMesh::new(2 * nv as usize, faces).unwrap();
    let e = ConformalFlow::new(m2, p2, ConformalOptions::default()).err().expect("two spheres refused");
    assert!(e.to_string().contains("2 connected components"), "{e}");

    let (m, mut p) = icosphere(1);
    let f0 = m.faces()[0];
    p[f0[0] as usize] = p[f0[1] as usize];
    let e = ConformalFlow::new(m, p, ConformalOptions::default()).err().expect("degenerate refused");
    assert!(matches!(e, ConformalError::DegenerateInput { .. }), "{e}");
}

#[test]
fn failed_step_keeps_the_mesh_and_suggests_a_smaller_step() {
    let (m, p) = ellipsoid(3, ELLIPSOID);
    let opts = ConformalOptions { max_willmore_increase: 0.0, ..Default::default() };
    let mut f = ConformalFlow::new(m.clone(), p.clone(), opts).unwrap();
    // W must not grow at all: −τ turns the flow uphill
    let e = f.step(-0.5).expect_err("uphill step refused");
    assert!(matches!(e, ConformalError::StepFailed { failure: StepFailure::WillmoreIncrease { .. }, .. }), "{e}");
    assert!(e.to_string().contains("smaller step"), "{e}");
    assert_eq!(f.positions(), &p[..]);
    assert_eq!(f.steps(), 0);
    assert!(f.step(f64::NAN).is_err());
    // and the flow still works afterwards
    let r = f.step(0.5).unwrap();
    assert!(r.willmore < r.willmore_before);
}

#[test]
fn phases_marks_and_symbolic_reuse() {
    let (m, p) = bumpy_blob(3);
    let mut f = flow(&m, &p);
    let mut seen = Vec::new();
    let r1 = f.step_with_marks(0.5, &mut |ph| seen.push(ph)).unwrap();
    assert_eq!(seen, Phase::ALL.to_vec());
    assert!(!r1.symbolic_reused);
    let r2 = f.step(0.5).unwrap();
    assert!(r2.symbolic_reused);
    // the default eigensolver factors the scalar preconditioner, never the 4|V| matrix
    assert_eq!(r2.eigen_method, EigenMethod::Preconditioned);
    assert_eq!(f.preconditioner_stats().analyses, 1);
    assert_eq!(f.preconditioner_stats().factorizations, 2);
    assert_eq!(f.eigen_solver_stats().analyses, 0);
    assert_eq!(f.fallbacks(), 0);
    assert_eq!(f.poisson_solver_stats().analyses, 1);
    // the direct method analyses K once and reuses it
    let direct = ConformalOptions {
        eigen: EigenOptions { method: EigenMethod::Krylov, ..Default::default() },
        ..Default::default()
    };
    let mut g = ConformalFlow::new(m.clone(), p.clone(), direct).unwrap();
    assert!(!g.step(0.5).unwrap().symbolic_reused);
    let r = g.step(0.5).unwrap();
    assert!(r.symbolic_reused);
    assert_eq!(r.eigen_method, EigenMethod::Krylov);
    assert_eq!(g.eigen_solver_stats().analyses, 1);
    assert_eq!(g.preconditioner_stats().factorizations, 0);
    assert_eq!(r2.step, 2);
    f.reset();
    assert_eq!(f.positions(), &p[..]);
    assert_eq!(f.steps(), 0);
}

#[test]
fn unreferenced_vertices_stay_put() {
    let (m, mut p) = bumpy_blob(3);
    let n = m.n_vertices();
    p.push([5.0, 5.0, 5.0]);
    let m2 = TriangleMesh::new(n + 1, m.faces().to_vec()).unwrap();
    let mut f = flow(&m2, &p);
    let mut g = flow(&m, &p[..n]);
    let (r, s) = (f.step(0.5).unwrap(), g.step(0.5).unwrap());
    assert_eq!(f.positions()[n], [5.0, 5.0, 5.0]);
    assert!((r.willmore - s.willmore).abs() <= 1e-9 * s.willmore);
}

fn with_method(method: EigenMethod) -> ConformalOptions {
    ConformalOptions { eigen: EigenOptions { method, ..Default::default() }, ..Default::default() }
}

#[test]
fn quaternion_product_equals_block_matrix_product() {
    use decflow_conformal::lobpcg::QuaternionMatrix;
    use decflow_conformal::pattern::{csc_mul, VertexPattern};
    let (m, p) = small_mesh(2);
    let f = flow(&m, &p);
    let rho = f.willmore_rho(0.5);
    let pat = VertexPattern::new(&m);
    let mut k = pat.block_matrix();
    decflow_conformal::dirac::assemble_dirac(&m, &p, &rho, &pat, k.values_mut());
    let q = QuaternionMatrix::from_blocks(&k, &pat);
    let x: Vec<f64> = (0..4 * m.n_vertices()).map(|i| ((i as f64) * 0.37).sin()).collect();
    let (mut a, mut b) = (vec![0.0; x.len()], vec![0.0; x.len()]);
    csc_mul(&k, &x, &mut a);
    q.mul(&x, &mut b);
    let scale = a.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    let err = a.iter().zip(&b).fold(0.0f64, |s, (u, v)| s.max((u - v).abs()));
    assert!(scale > 1.0 && err <= 1e-12 * scale, "err {err} scale {scale}");
}

#[test]
fn preconditioned_and_direct_eigensolvers_give_the_same_step() {
    for (m, p) in [bumpy_blob(3), ellipsoid(3, ELLIPSOID)] {
        let mut a = ConformalFlow::new(m.clone(), p.clone(), with_method(EigenMethod::Preconditioned)).unwrap();
        let mut b = ConformalFlow::new(m.clone(), p.clone(), with_method(EigenMethod::Krylov)).unwrap();
        for _ in 0..3 {
            let (ra, rb) = (a.step(0.5).unwrap(), b.step(0.5).unwrap());
            assert_eq!(ra.eigen_method, EigenMethod::Preconditioned);
            assert!(ra.eigen_residual <= 1e-10, "{}", ra.eigen_residual);
            assert!((ra.eigenvalue - rb.eigenvalue).abs() <= 1e-8 * rb.eigenvalue.abs().max(1e-12));
            assert!((ra.willmore - rb.willmore).abs() <= 1e-8 * rb.willmore, "{} vs {}", ra.willmore, rb.willmore);
            // λ is unique up to a constant quaternion factor; the step's result is not
            let d = similarity_distance(a.positions(), b.positions());
            assert!(d <= 1e-7, "positions differ by {d}");
        }
    }
}

#[test]
fn preconditioned_falls_back_to_the_factorisation() {
    let (m, p) = bumpy_blob(3);
    let mut opts = with_method(EigenMethod::Preconditioned);
    opts.eigen.preconditioned_max_iterations = 2; // cannot converge in 2
    let mut f = ConformalFlow::new(m.clone(), p.clone(), opts).unwrap();
    let r = f.step(0.5).unwrap();
    assert_eq!(f.fallbacks(), 1);
    assert_eq!(r.eigen_method, EigenMethod::Krylov);
    assert!(r.eigen_residual <= 1e-10);
    assert_eq!(f.eigen_solver_stats().factorizations, 1);
    let mut g = ConformalFlow::new(m, p, with_method(EigenMethod::Krylov)).unwrap();
    let rg = g.step(0.5).unwrap();
    assert!((r.willmore - rg.willmore).abs() <= 1e-10 * rg.willmore);
}

// ---- genus ≥ 1: period constraints of the handles (decflow_conformal::periods) ----

/// Torus of revolution R = 1, r = 0.5 whose tube radius carries bumps r(1 + amp·sin 5u·cos 3v).
fn bumpy_torus(nu: usize, nv: usize, amp: f64) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (big, small) = (1.0, 0.5);
    let (m, mut p) = torus(big, small, nu, nv).unwrap();
    for q in p.iter_mut() {
        let u = q[1].atan2(q[0]);
        let v = q[2].atan2((q[0] * q[0] + q[1] * q[1]).sqrt() - big);
        let r = small * (1.0 + amp * (5.0 * u).sin() * (3.0 * v).cos());
        let rr = big + r * v.cos();
        *q = [rr * u.cos(), rr * u.sin(), r * v.sin()];
    }
    (m, p)
}

#[test]
fn tree_cotree_finds_a_homology_basis_of_the_torus() {
    use decflow_conformal::periods::handle_cycles;
    assert!(handle_cycles(&icosphere(2).0).is_empty());
    let (m, p) = torus(1.0, 0.4, 24, 12).unwrap();
    let cycles = handle_cycles(&m);
    assert_eq!(cycles.len(), 2);
    // each cycle is closed (every vertex has even degree in it) and the two windings around the
    // z-axis (u) and around the tube (v) form a unimodular matrix: a basis of H1 = Z²
    let angle = |q: [f64; 3]| (q[1].atan2(q[0]), q[2].atan2((q[0] * q[0] + q[1] * q[1]).sqrt() - 1.0));
    let wrap = |d: f64| (d + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
    let mut w = [[0.0f64; 2]; 2];
    for (ci, c) in cycles.iter().enumerate() {
        let mut degree = vec![0i32; m.n_vertices()];
        for &(e, s) in c {
            assert!(s == 1.0 || s == -1.0);
            let [a, b] = m.edges()[e];
            degree[a as usize] += 1;
            degree[b as usize] += 1;
            let (from, to) = if s > 0.0 { (a, b) } else { (b, a) };
            let (ua, va) = angle(p[from as usize]);
            let (ub, vb) = angle(p[to as usize]);
            w[ci][0] += wrap(ub - ua);
            w[ci][1] += wrap(vb - va);
        }
        assert!(degree.iter().all(|d| d % 2 == 0), "cycle {ci} is not closed");
    }
    let turns = w.map(|r| r.map(|x| (x / (2.0 * std::f64::consts::PI)).round() as i64));
    let det = turns[0][0] * turns[1][1] - turns[0][1] * turns[1][0];
    assert_eq!(det.abs(), 1, "windings {turns:?}");
}

#[test]
fn period_constraints_make_the_torus_steps_integrable() {
    // docs/conformal.md#conformal-periods measured the breakdown with {1, N} only (QC ≈ 400 on a torus); with the
    // linearised period conditions the transformed edges close up: the Poisson misfit (edges
    // the positions cannot realise) is an order of magnitude smaller at the same step
    let run = |handles: bool, tau: f64| {
        let (m, p) = bumpy_torus(64, 32, 0.15);
        let o = ConformalOptions { constraints: if handles { ConstraintSet::Constrained } else { ConstraintSet::NoHandles }, ..Default::default() };
        ConformalFlow::new(m, p, o).unwrap().step(tau).unwrap()
    };
    for tau in [0.1, 0.05] {
        let (with, without) = (run(true, tau), run(false, tau));
        assert!(
            without.poisson_misfit > 5.0 * with.poisson_misfit,
            "τ {tau}: {} vs {}",
            without.poisson_misfit,
            with.poisson_misfit
        );
        assert!(without.qc_mean - 1.0 > 4.0 * (with.qc_mean - 1.0));
    }
}

#[test]
fn bumpy_torus_flows_to_a_smooth_torus_and_stays_conformal() {
    let (m, p) = bumpy_torus(64, 32, 0.15);
    let mut f = flow(&m, &p);
    let w0 = f.willmore();
    let mut w = w0;
    let mut last = None;
    for s in 0..6 {
        let r = f.step(0.5).unwrap_or_else(|e| panic!("step {s}: {e}"));
        assert!(r.willmore < w, "step {s}: W {} → {}", w, r.willmore);
        assert!(r.qc_mean < 1.06 && r.qc_max < 1.2, "step {s}: QC {}/{}", r.qc_mean, r.qc_max);
        w = r.willmore;
        last = Some(r);
    }
    let r = last.unwrap();
    // W of a torus is at least 2π² (Marques–Neves); the smooth torus of revolution the bumps were
    // added to (R/r = a = 2) has W = π²a²/√(a² − 1) = 4π²/√3 ≈ 22.79 and is a rest point of the
    // flow (a constrained Willmore torus): six steps remove at least 98 % of the excess over it
    let pi = std::f64::consts::PI;
    let smooth = pi * pi * 4.0 / 3f64.sqrt();
    assert!(w0 - smooth > 10.0, "W {w0}");
    assert!((w - smooth) / (w0 - smooth) < 0.02 && w > 2.0 * pi * pi, "W {w0} → {w} (smooth torus {smooth})");
    assert!(r.poisson_misfit < 1e-3, "misfit {}", r.poisson_misfit);
    // without the handle constraints the same run breaks down (QC blows up or a step fails)
    let o = ConformalOptions { constraints: ConstraintSet::NoHandles, ..Default::default() };
    let mut g = ConformalFlow::new(m, p, o).unwrap();
    let mut worst = 1.0f64;
    for _ in 0..6 {
        match g.step(0.5) {
            Ok(r) => worst = worst.max(r.qc_max),
            Err(_) => break,
        }
    }
    assert!(worst > 5.0 || g.steps() < 6, "unconstrained: QC max {worst}, {} steps", g.steps());
}

/// The inverted-face count of a refused step (None for another outcome).
fn inverted(r: &Result<ConformalStepReport, ConformalError>) -> Option<usize> {
    match r {
        Err(ConformalError::StepFailed { failure: StepFailure::InvertedFaces { count, .. }, .. }) => Some(*count),
        _ => None,
    }
}

#[test]
fn screening_refuses_big_steps_early_with_the_same_verdicts_and_results() {
    // docs/conformal.md#conformal-screening: τ = 8, 4, 2, 1 on the bumpy blob (the adaptive
    // step's halvings): 8 and 4 flip triangles, 2 raises W, 1 is taken
    let (m, p) = bumpy_blob(3);
    let off = ConformalOptions { eigen: EigenOptions { screen_residual: 0.0, ..Default::default() }, ..Default::default() };
    let mut a = flow(&m, &p);
    let mut b = ConformalFlow::new(m.clone(), p.clone(), off).unwrap();
    for tau in [8.0, 4.0, 2.0, 1.0] {
        let (ra, rb) = (a.step(tau), b.step(tau));
        assert_eq!(ra.is_ok(), rb.is_ok(), "τ = {tau}: {ra:?} / {rb:?}");
        if let (Some(ca), Some(cb)) = (inverted(&ra), inverted(&rb)) {
            assert!(ca.abs_diff(cb) * 10 <= cb, "τ = {tau}: {ca} inverted faces screened, {cb} exactly");
        } else {
            assert_eq!(ra.as_ref().err().map(|e| e.to_string()), rb.as_ref().err().map(|e| e.to_string()));
        }
        if let (Ok(ra), Ok(rb)) = (&ra, &rb) {
            // stopped at the coarse residual and resumed: the iterates of one run
            assert_eq!((ra.eigen_method, ra.eigen_iterations), (rb.eigen_method, rb.eigen_iterations));
            assert_eq!(ra.willmore, rb.willmore);
        }
    }
    assert_eq!(a.screened_refusals(), 2, "τ = 8 and 4 refused on the coarse eigenvector");
    assert_eq!(b.screened_refusals(), 0);
    assert_eq!(a.steps(), 1);
    assert!((a.willmore() - b.willmore()).abs() <= 1e-8 * b.willmore(), "{} vs {}", a.willmore(), b.willmore());
    let d = similarity_distance(a.positions(), b.positions());
    assert!(d <= 1e-7, "positions differ by {d}");
}
