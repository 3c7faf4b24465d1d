use decflow_conformal::*;
use decflow_flows::examples::{bumpy_blob, ellipsoid};

#[test]
#[ignore]
fn explore() {
    for (name, (m, p)) in [("ellipsoid", ellipsoid(4, [1.0, 0.7, 0.5])), ("blob", bumpy_blob(4))] {
        for tau in [0.25, 0.5, 0.75] {
            let mut f = ConformalFlow::new(m.clone(), p.clone(), ConformalOptions::default()).unwrap();
            print!("{name} tau={tau}: W {:.5}", f.willmore());
            for _ in 0..5 {
                match f.step(tau) {
                    Ok(r) => print!(" -> {:.5} (res {:.1e} it {} qc {:.4}/{:.4} ang {:.2}/{:.2} mis {:.1e} g {:.2e})", r.willmore, r.eigen_residual, r.eigen_iterations, r.qc_mean, r.qc_max, r.angle_change_mean_deg, r.angle_change_max_deg, r.poisson_misfit, r.eigenvalue),
                    Err(e) => { print!(" ERR {e}"); break; }
                }
            }
            println!();
        }
    }
}

#[test]
#[ignore]
fn explore_spot() {
    let bytes = std::fs::read("/work/shared/meshes/spot.obj").unwrap();
    let (m, p) = decflow_dec::obj::read_obj(&bytes).unwrap().to_mesh().unwrap();
    let info = decflow_dec::diagnostics::diagnose(&m, Some(&p));
    println!("genus {:?} closed {} V {} F {}", info.genus, info.closed, m.n_vertices(), m.n_faces());
    for tau in [0.5, 0.25, 0.1] {
        let mut o = ConformalOptions::default();
        o.eigen.max_iterations = 40;
        o.eigen.min_iterations = 1;
        let mut f = ConformalFlow::new(m.clone(), p.clone(), o).unwrap();
        print!("spot tau={tau}: W {:.5}", f.willmore());
        for _ in 0..3 {
            match f.step(tau) {
                Ok(r) => print!(" -> {:.5} (res {:.1e} it {} qc {:.4}/{:.4} g {:.2e} eps {:e})", r.willmore, r.eigen_residual, r.eigen_iterations, r.qc_mean, r.qc_max, r.eigenvalue, r.shift_epsilon),
                Err(e) => { print!(" ERR {e}"); break; }
            }
        }
        println!();
    }
}
