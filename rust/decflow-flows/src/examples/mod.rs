//! Generated surfaces for the Surfaces lab and the benchmarks: all deterministic (seeded
//! xorshift), built on `decflow_dec::generate::surfaces`, faces outward CCW.
//!
//! * [`noisy_sphere`] — unit icosphere with radial noise of ± `amplitude`·h
//!   (h = mean edge length);
//! * [`noisy_torus`] — torus of revolution (R = 1, r = 0.4) with noise along the tube normal;
//! * [`bumpy_blob`] — unit icosphere displaced radially by smooth, asymmetric,
//!   low-frequency bumps (a sum of Gaussian caps);
//! * [`ellipsoid`] — icosphere scaled by the axes (flows-spec §3.3 "Modified MCF" test);
//! * [`benchmark_sphere`] — the solver benchmark input of solvers.md: icosphere level 5, 6, 7
//!   (10 242 / 40 962 / 163 842 vertices) with radial noise ± 0.3h.
//!
//! [`Example`] names the three lab examples for a UI or CLI.

use decflow_dec::generate::surfaces;
use decflow_dec::TriangleMesh;

/// Default noise amplitude of the lab examples, in units of the mean edge length h.
pub const DEFAULT_NOISE: f64 = 0.5;
/// Noise of the solver benchmark meshes (solvers.md: "radial noise ±0.3h").
pub const BENCHMARK_NOISE: f64 = 0.3;
/// Icosphere levels of the benchmark meshes: ≈ 10k, 41k, 164k vertices.
pub const BENCHMARK_LEVELS: [u32; 3] = [5, 6, 7];

/// xorshift64* generator (Vigna 2016): small, deterministic, identical on every target.
#[derive(Clone, Debug)]
pub struct XorShift64 {
    state: u64,
}

impl XorShift64 {
    /// Seeded generator (seed 0 is replaced by a fixed non-zero constant).
    pub fn new(seed: u64) -> Self {
        let s = seed ^ 0x9E37_79B9_7F4A_7C15;
        XorShift64 { state: if s == 0 { 0x2545_F491_4F6C_DD1D } else { s } }
    }
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.state;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.state = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    /// Uniform in [−1, 1).
    pub fn symmetric(&mut self) -> f64 {
        2.0 * self.next_f64() - 1.0
    }
}

fn mean_edge_length(mesh: &TriangleMesh, p: &[[f64; 3]]) -> f64 {
    decflow_dec::geometry::mean_edge_length(mesh, p).unwrap_or(0.0)
}

fn normalize(v: [f64; 3]) -> [f64; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if l > 0.0 {
        [v[0] / l, v[1] / l, v[2] / l]
    } else {
        [0.0; 3]
    }
}

/// Unit icosphere of `level` (V = 10·4^level + 2) with every vertex moved along its
/// radius by u·`amplitude`·h, u uniform in [−1, 1) from `seed`, h the mean edge length.
pub fn noisy_sphere(level: u32, amplitude: f64, seed: u64) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (mesh, mut p) = surfaces::icosphere(level);
    let h = mean_edge_length(&mesh, &p);
    let mut rng = XorShift64::new(seed);
    for q in &mut p {
        let r = 1.0 + amplitude * h * rng.symmetric();
        *q = [q[0] * r, q[1] * r, q[2] * r];
    }
    (mesh, p)
}

/// Torus of revolution, major radius 1, minor radius 0.4, `nu` × `nv` vertices
/// (each ≥ 3, raised to 3), every vertex moved along the tube normal by u·`amplitude`·h.
pub fn noisy_torus(nu: usize, nv: usize, amplitude: f64, seed: u64) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (big_r, r) = (1.0, 0.4);
    let (mesh, mut p) = surfaces::torus(big_r, r, nu.max(3), nv.max(3)).expect("nu, nv ≥ 3");
    let h = mean_edge_length(&mesh, &p);
    let mut rng = XorShift64::new(seed);
    for q in &mut p {
        // tube normal: from the nearest point of the core circle
        let rho = (q[0] * q[0] + q[1] * q[1]).sqrt();
        let core = [q[0] / rho * big_r, q[1] / rho * big_r, 0.0];
        let n = normalize([q[0] - core[0], q[1] - core[1], q[2] - core[2]]);
        let d = amplitude * h * rng.symmetric();
        *q = [q[0] + d * n[0], q[1] + d * n[1], q[2] + d * n[2]];
    }
    (mesh, p)
}

/// Torus of revolution, major radius 1, minor radius 0.5, `nu` × `nv` vertices, whose tube
/// radius carries smooth bumps: r(u, v) = 0.5·(1 + 0.15 sin 5u cos 3v) (u around the z-axis, v
/// around the tube). Genus 1 and low-frequency: the conformal flow smooths it back towards a
/// torus of revolution.
pub fn bumpy_torus(nu: usize, nv: usize) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (big_r, small) = (1.0, 0.5);
    let (mesh, mut p) = surfaces::torus(big_r, small, nu.max(3), nv.max(3)).expect("nu, nv ≥ 3");
    for q in &mut p {
        let u = q[1].atan2(q[0]);
        let v = q[2].atan2((q[0] * q[0] + q[1] * q[1]).sqrt() - big_r);
        let r = small * (1.0 + 0.15 * (5.0 * u).sin() * (3.0 * v).cos());
        let rr = big_r + r * v.cos();
        *q = [rr * u.cos(), rr * u.sin(), r * v.sin()];
    }
    (mesh, p)
}

/// Bump directions (not normalised here), amplitudes and widths of [`bumpy_blob`].
const BUMPS: [([f64; 3], f64, f64); 6] = [
    ([1.0, 0.2, 0.1], 0.35, 0.18),
    ([-0.3, 1.0, 0.4], 0.25, 0.25),
    ([0.1, -0.4, 1.0], 0.30, 0.12),
    ([-1.0, -0.6, -0.2], 0.20, 0.30),
    ([0.5, -1.0, -0.7], -0.15, 0.20),
    ([-0.2, 0.3, -1.0], 0.18, 0.15),
];

/// Unit icosphere of `level` with radius r(d) = 1 + Σ_k a_k exp(−(1 − d·d_k)/w_k)
/// (six fixed Gaussian caps, one of them a dent): smooth, asymmetric, low-frequency.
pub fn bumpy_blob(level: u32) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (mesh, mut p) = surfaces::icosphere(level);
    for q in &mut p {
        let mut r = 1.0;
        for (dir, a, w) in BUMPS {
            let d = normalize(dir);
            let c = q[0] * d[0] + q[1] * d[1] + q[2] * d[2];
            r += a * (-(1.0 - c) / w).exp();
        }
        *q = [q[0] * r, q[1] * r, q[2] * r];
    }
    (mesh, p)
}

/// Icosphere of `level` scaled by `axes` (e.g. (1, 0.7, 0.5), flows-spec §3.3).
pub fn ellipsoid(level: u32, axes: [f64; 3]) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (mesh, mut p) = surfaces::icosphere(level);
    for q in &mut p {
        *q = [q[0] * axes[0], q[1] * axes[1], q[2] * axes[2]];
    }
    (mesh, p)
}

/// The benchmark mesh of solvers.md: icosphere `level` (5, 6, 7 ≈ 10k, 41k, 164k
/// vertices) with radial noise ± 0.3h, seed 1.
pub fn benchmark_sphere(level: u32) -> (TriangleMesh, Vec<[f64; 3]>) {
    noisy_sphere(level, BENCHMARK_NOISE, 1)
}

/// The generated examples of the Surfaces lab.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Example {
    /// [`noisy_sphere`] with [`DEFAULT_NOISE`].
    NoisySphere,
    /// [`noisy_torus`] with [`DEFAULT_NOISE`].
    NoisyTorus,
    /// [`bumpy_blob`].
    BumpyBlob,
    /// [`bumpy_torus`].
    BumpyTorus,
}

impl Example {
    /// All examples, in menu order.
    pub const ALL: [Example; 4] = [Example::NoisySphere, Example::NoisyTorus, Example::BumpyBlob, Example::BumpyTorus];

    /// `"noisy-sphere"`, `"noisy-torus"`, `"bumpy-blob"`, `"bumpy-torus"`.
    pub fn name(self) -> &'static str {
        match self {
            Example::NoisySphere => "noisy-sphere",
            Example::NoisyTorus => "noisy-torus",
            Example::BumpyBlob => "bumpy-blob",
            Example::BumpyTorus => "bumpy-torus",
        }
    }

    /// Inverse of [`Self::name`].
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|e| e.name() == s)
    }

    /// The mesh at `resolution`, clamped to 0..=7: the icosphere level for the sphere
    /// and the blob (10·4^res + 2 vertices), and a 4·2^res × 2·2^res torus (comparable
    /// vertex counts). Seed 7 for the noise.
    pub fn generate(self, resolution: u32) -> (TriangleMesh, Vec<[f64; 3]>) {
        let res = resolution.min(7);
        match self {
            Example::NoisySphere => noisy_sphere(res, DEFAULT_NOISE, 7),
            Example::NoisyTorus => noisy_torus(4 << res, 2 << res, DEFAULT_NOISE, 7),
            Example::BumpyBlob => bumpy_blob(res),
            Example::BumpyTorus => bumpy_torus(4 << res, 2 << res),
        }
    }
}
