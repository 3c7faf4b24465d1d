//! Native runner for decflow's benchmark cases: `decflow-bench [--reps N] [--filter S] [--json]`.
//! Prints one JSON line per case (name, reps, median/min ms) for `npm run bench` to tabulate.

use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).cloned();
    let reps: usize = value("--reps").and_then(|s| s.parse().ok()).unwrap_or(7).max(1);
    let filter = value("--filter").unwrap_or_default();
    if let Some(n) = value("--threads").and_then(|s| s.parse().ok()) {
        decflow_kernels::solve::parallel::set_threads(n);
    }
    for case in decflow_bench::CASES.iter().filter(|c| c.name.contains(&filter)) {
        let mut b = (case.setup)();
        let warm = b.run(); // warm-up iteration, not timed
        let mut phases: std::collections::BTreeMap<&'static str, Vec<f64>> = Default::default();
        let mut times: Vec<f64> = (0..reps)
            .map(|_| {
                let t = Instant::now();
                let mut last = t;
                std::hint::black_box(b.run_marked(&mut |name| {
                    let now = Instant::now();
                    phases.entry(name).or_default().push((now - last).as_secs_f64() * 1e3);
                    last = now;
                }));
                t.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        times.sort_by(|a, b| a.total_cmp(b));
        let phase_medians: serde_json::Map<String, serde_json::Value> = phases
            .into_iter()
            .map(|(k, mut v)| {
                v.sort_by(|a, b| a.total_cmp(b));
                (k.to_string(), serde_json::json!(v[v.len() / 2]))
            })
            .collect();
        let line = serde_json::json!({
            "name": case.name, "reps": reps, "median_ms": times[reps / 2], "min_ms": times[0], "checksum": warm,
            "phases_ms": phase_medians,
        });
        println!("{line}");
    }
}
