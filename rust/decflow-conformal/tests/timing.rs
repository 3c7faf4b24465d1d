//! Native timings (ignored; run with `cargo test --release -p decflow-conformal --test timing -- --ignored --nocapture`).
use decflow_conformal::bench::{ConformalStepBench, CONFORMAL_CASES};
use decflow_conformal::Phase;
use std::time::Instant;

#[test]
#[ignore]
fn native_step_timings() {
    for (name, level) in CONFORMAL_CASES {
        let t0 = Instant::now();
        let mut b = ConformalStepBench::new(level);
        println!("{name}: V = {}, set-up {:.3} s", b.n_vertices(), t0.elapsed().as_secs_f64());
        for run in 0..3 {
            let mut last = Instant::now();
            let start = last;
            let mut phases: Vec<(Phase, f64)> = Vec::new();
            let c = b.run_with_marks(&mut |p| {
                let now = Instant::now();
                phases.push((p, (now - last).as_secs_f64()));
                last = now;
            });
            let total = start.elapsed().as_secs_f64();
            let r = b.last_report().unwrap();
            print!(
                "  run {run}: {total:.3} s (checksum {c:.4}, W {:.4}, it {}, res {:.1e}):",
                r.willmore, r.eigen_iterations, r.eigen_residual
            );
            for (p, t) in phases {
                print!(" {} {:.1} ms", p.name(), 1e3 * t);
            }
            println!();
        }
        let s = b.flow().eigen_solver_stats();
        println!(
            "  dirac cholesky: n {} nnz {} factor_len {} supernodal {}",
            s.n, s.matrix_nnz, s.factor_len, s.supernodal
        );
    }
}
