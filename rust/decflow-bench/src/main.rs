//! Native runner for decflow's benchmark cases: `decflow-bench [--reps N] [--filter S] [--json]`.
//! Prints one JSON line per case (name, reps, median/min ms) for `npm run bench` to tabulate.
//! The native-only cases ([`decflow_bench::NATIVE_ONLY`]) run only when `--filter` names them, once
//! by default (`--reps` still applies), and add `peak_rss_mb`: the process's peak resident memory
//! (VmHWM, reset before each of them) after the case, set-up included, and `first_ms`: the untimed first run (a first step:
//! the symbolic analysis included). `--threads N` lets faer's Cholesky use N threads (built
//! with the `parallel` feature only; docs/solvers.md#solve-threads).

use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).cloned();
    let reps: usize = value("--reps").and_then(|s| s.parse().ok()).unwrap_or(7).max(1);
    let filter = value("--filter").unwrap_or_default();
    if let Some(n) = value("--threads").and_then(|s| s.parse().ok()) {
        decflow_kernels::solve::parallel::set_threads(n);
    }
    let native_only = decflow_bench::NATIVE_ONLY.iter().filter(|c| !filter.is_empty() && c.name.contains(&filter));
    for (case, big) in decflow_bench::CASES
        .iter()
        .filter(|c| c.name.contains(&filter))
        .map(|c| (c, false))
        .chain(native_only.map(|c| (c, true)))
    {
        let reps = if big { value("--reps").and_then(|s| s.parse().ok()).unwrap_or(1).max(1) } else { reps };
        if big {
            reset_peak_rss();
        }
        let mut b = (case.setup)();
        let first = Instant::now();
        let warm = b.run(); // warm-up iteration, not timed (its time is reported for the native-only rows)
        let first_ms = first.elapsed().as_secs_f64() * 1e3;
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
        let mut line = serde_json::json!({
            "name": case.name, "reps": reps, "median_ms": times[reps / 2], "min_ms": times[0], "checksum": warm,
            "phases_ms": phase_medians,
        });
        if big {
            line["first_ms"] = serde_json::json!(first_ms);
        }
        if let (true, Some(mb)) = (big, peak_rss_mb()) {
            line["peak_rss_mb"] = serde_json::json!(mb);
        }
        println!("{line}");
    }
}

/// Starts the peak resident memory (VmHWM) afresh, so that each native-only row reports its own
/// (Linux: writing 5 to /proc/self/clear_refs; elsewhere nothing happens and the peak is the process's).
fn reset_peak_rss() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// Peak resident memory of this process in MB (VmHWM of /proc/self/status), where Linux says it.
fn peak_rss_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb: f64 =
        status.lines().find_map(|l| l.strip_prefix("VmHWM:"))?.trim().trim_end_matches("kB").trim().parse().ok()?;
    Some((kb / 1024.0).round())
}
