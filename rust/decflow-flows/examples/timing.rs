use decflow_flows::bench::McfStepBench;
use decflow_flows::{Phase, SolverChoice};
use std::time::Instant;

fn main() {
    let levels: Vec<u32> = std::env::args().nth(1).map(|s| s.split(',').map(|x| x.parse().unwrap()).collect()).unwrap_or(vec![5, 6, 7]);
    for &level in &levels {
        for &(r, s) in &[(1.0, SolverChoice::Auto), (1.0, SolverChoice::Direct), (100.0, SolverChoice::Auto), (100.0, SolverChoice::Cg)] {
            let t0 = Instant::now();
            let mut b = McfStepBench::new(level, r, s);
            let setup = t0.elapsed().as_secs_f64();
            for it in 0..3 {
                let mut marks: Vec<(Phase, f64)> = Vec::new();
                let start = Instant::now();
                let c = b.run_with_marks(&mut |p| marks.push((p, start.elapsed().as_secs_f64())));
                let total = start.elapsed().as_secs_f64();
                let rep = b.last_report().unwrap();
                let mut prev = 0.0;
                let mut parts = String::new();
                for (p, t) in &marks { parts += &format!("{:?}={:.1} ", p, (t - prev) * 1e3); prev = *t; }
                println!("L{level} V={} t={r}h² {:?} it{it}: total {:.1} ms [{parts}] solver={} cg_it={} sym_reused={} setup {:.0}ms chk={c:.6}",
                    b.n_vertices(), s, total * 1e3, rep.solver, rep.cg_iterations, rep.symbolic_reused, setup*1e3);
            }
        }
    }
}
