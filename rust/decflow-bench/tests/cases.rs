//! The benchmark cases run and report what they claim; ad-hoc native timings (ignored).

use decflow_bench::cases::conformal::{ConformalStepBench, CONFORMAL_CASES};
use decflow_bench::cases::mcf::{case_name, McfStepBench, MCF_CASES};
use decflow_bench::CASES;
use decflow_kernels::conformal::Phase as ConformalPhase;
use decflow_kernels::mcf::Phase;
use decflow_kernels::solve::{SolverChoice, SolverKind};
use std::time::Instant;

#[test]
fn case_names_are_unique_and_the_flip_case_flips() {
    let mut names: Vec<&str> = CASES.iter().map(|c| c.name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), CASES.len());
    let c = CASES.iter().find(|c| c.name.contains("intrinsic delaunay")).unwrap();
    let flips = (c.setup)().run();
    assert!(flips > 10_000.0, "{flips} flips");
}

#[test]
fn benchmark_case_runs_and_reports_symbolic_reuse() {
    let mut b = McfStepBench::new(3, 100.0, SolverChoice::Auto);
    let c1 = b.run();
    assert!(c1.is_finite());
    assert!(b.last_report().unwrap().analysed);
    let c2 = b.run();
    assert!(c2.is_finite());
    let r = b.last_report().unwrap();
    assert!(r.symbolic_reused && r.solver == SolverKind::Direct);
    let mut c = McfStepBench::new(3, 1.0, SolverChoice::Auto);
    for _ in 0..25 {
        assert!(c.run().is_finite());
    }
    assert_eq!(c.last_report().unwrap().solver, SolverKind::Cg);
    assert_eq!(case_name(7, 1.0, SolverChoice::Auto), "mcf cotan step icosphere-7 (164k V) t=1h² auto");
    assert_eq!(MCF_CASES.len(), 6);
}

/// Ad-hoc native timing of one step per benchmark size (not a test of correctness):
/// `cargo test --release -p decflow-bench --test cases -- --ignored --nocapture timing`
/// (`DECFLOW_TIMING_LEVELS=5,6` to choose icosphere levels).
#[test]
#[ignore]
fn timing_one_step_per_benchmark_size() {
    let levels: Vec<u32> = std::env::var("DECFLOW_TIMING_LEVELS")
        .map(|s| s.split(',').map(|x| x.trim().parse().unwrap()).collect())
        .unwrap_or_else(|_| vec![5, 6, 7]);
    for &level in &levels {
        for (ratio, solver) in [
            (1.0, SolverChoice::Auto),
            (1.0, SolverChoice::Direct),
            (100.0, SolverChoice::Auto),
            (100.0, SolverChoice::Cg),
        ] {
            let mut b = McfStepBench::new(level, ratio, solver);
            for it in 0..3 {
                let mut marks: Vec<(Phase, f64)> = Vec::new();
                let start = Instant::now();
                let c = b.run_with_marks(&mut |p| marks.push((p, start.elapsed().as_secs_f64())));
                let total = start.elapsed().as_secs_f64();
                assert!(c.is_finite());
                let r = b.last_report().unwrap();
                let mut prev = 0.0;
                let parts: Vec<String> = marks
                    .iter()
                    .map(|(p, t)| {
                        let s = format!("{p:?} {:.1}", (t - prev) * 1e3);
                        prev = *t;
                        s
                    })
                    .collect();
                eprintln!(
                    "level {level} ({} V) t = {ratio}h² {solver:?} run {it}: {:.1} ms [{}] solver {} cg_it {} symbolic_reused {}",
                    b.n_vertices(),
                    total * 1e3,
                    parts.join(", "),
                    r.solver,
                    r.cg_iterations,
                    r.symbolic_reused
                );
            }
        }
    }
}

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
            let mut phases: Vec<(ConformalPhase, f64)> = Vec::new();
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

#[test]
fn native_only_cases_are_opt_in() {
    // the runner adds NATIVE_ONLY only when --filter names them: every name says `native-big`, and
    // no case of the shared table (which the WASM runner times too) does
    for c in decflow_bench::NATIVE_ONLY {
        assert!(c.name.starts_with("native-big "), "{}", c.name);
    }
    assert!(CASES.iter().all(|c| !c.name.contains("native-big")));
}
