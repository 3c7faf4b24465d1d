//! How many threads faer's sparse Cholesky may use (docs/solvers.md#solve-threads): one by default
//! (the WASM build is single-threaded and every result is then bit-for-bit the same); with the
//! `parallel` feature a native caller may raise it with [`set_threads`], and faer then runs the
//! dense supernodal blocks on a rayon pool of that size.

use faer::Par;
use std::sync::atomic::{AtomicUsize, Ordering};

static THREADS: AtomicUsize = AtomicUsize::new(1);

/// Use `n` threads (≥ 1) in later factorisations and solves. Without the `parallel` feature
/// every value acts as 1.
pub fn set_threads(n: usize) {
    THREADS.store(n.max(1), Ordering::Relaxed);
}

/// faer's parallelism for the configured thread count.
pub fn par() -> Par {
    match THREADS.load(Ordering::Relaxed) {
        #[cfg(feature = "parallel")]
        n if n > 1 => Par::rayon(n),
        _ => Par::Seq,
    }
}
