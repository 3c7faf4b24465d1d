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
