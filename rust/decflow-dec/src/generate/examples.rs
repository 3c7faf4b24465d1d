//! Generated surfaces for the Surfaces lab, the API and the benchmarks: all deterministic (seeded
//! [`XorShift64`]), built on [`super::surfaces`], faces outward CCW.
//!
//! * [`noisy_sphere`] — unit icosphere with radial noise of ± `amplitude`·h (h = mean edge length);
//! * [`noisy_torus`] — torus of revolution (R = 1, r = 0.4) with noise along the tube normal;
//! * [`bumpy_torus`] — torus of revolution with smooth bumps on its tube radius (genus 1);
//! * [`bumpy_blob`] — unit icosphere displaced radially by smooth, asymmetric Gaussian caps;
//! * [`ellipsoid`] — icosphere scaled by its axes;
//! * [`benchmark_sphere`] — the solver benchmark input: icosphere level 5, 6, 7 (10 242 / 40 962 /
//!   163 842 vertices) with radial noise ± 0.3h.
//!
//! [`SurfaceExample`] is the named choice of the lab's menu (name, label, default resolution, and
//! the vertex count, computed from the shape).

use super::rng::XorShift64;
use super::surfaces;
use crate::mesh::TriangleMesh;
use crate::vec3::{normalize_or_zero, sub};
use decflow_core::ChoiceMetadata;
use serde_json::{Map, Value};

/// Default noise amplitude of the lab examples, in units of the mean edge length h.
pub const DEFAULT_NOISE: f64 = 0.5;
/// Noise of the solver benchmark meshes ("radial noise ±0.3h").
pub const BENCHMARK_NOISE: f64 = 0.3;
/// Icosphere levels of the benchmark meshes: ≈ 10k, 41k, 164k vertices.
pub const BENCHMARK_LEVELS: [u32; 3] = [5, 6, 7];
/// Seed of the lab examples' noise.
const EXAMPLE_SEED: u64 = 7;

fn mean_edge_length(mesh: &TriangleMesh, p: &[[f64; 3]]) -> f64 {
    crate::geometry::mean_edge_length(mesh, p).unwrap_or(0.0)
}

/// Unit icosphere of `level` (V = 10·4^level + 2) with every vertex moved along its radius by
/// u·`amplitude`·h, u uniform in [−1, 1) from `seed`, h the mean edge length.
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

/// Torus of revolution, major radius 1, minor radius 0.4, `nu` × `nv` vertices (each raised to
/// at least 3), every vertex moved along the tube normal by u·`amplitude`·h.
pub fn noisy_torus(nu: usize, nv: usize, amplitude: f64, seed: u64) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (big_r, r) = (1.0, 0.4);
    let (mesh, mut p) = surfaces::torus(big_r, r, nu.max(3), nv.max(3)).expect("nu, nv ≥ 3");
    let h = mean_edge_length(&mesh, &p);
    let mut rng = XorShift64::new(seed);
    for q in &mut p {
        // tube normal: from the nearest point of the core circle
        let rho = (q[0] * q[0] + q[1] * q[1]).sqrt();
        let n = normalize_or_zero(sub(*q, [q[0] / rho * big_r, q[1] / rho * big_r, 0.0]));
        let d = amplitude * h * rng.symmetric();
        *q = [q[0] + d * n[0], q[1] + d * n[1], q[2] + d * n[2]];
    }
    (mesh, p)
}

/// Torus of revolution, major radius 1, minor radius 0.5, `nu` × `nv` vertices, whose tube radius
/// carries smooth bumps: r(u, v) = 0.5·(1 + 0.15 sin 5u cos 3v) (u around the z-axis, v around
/// the tube). Genus 1 and low-frequency: the conformal flow smooths it back towards a torus of
/// revolution.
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

/// Unit icosphere of `level` with radius r(d) = 1 + Σ_k a_k exp(−(1 − d·d_k)/w_k) (six fixed
/// Gaussian caps, one of them a dent): smooth, asymmetric, low-frequency.
pub fn bumpy_blob(level: u32) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (mesh, mut p) = surfaces::icosphere(level);
    for q in &mut p {
        let mut r = 1.0;
        for (dir, a, w) in BUMPS {
            let d = normalize_or_zero(dir);
            let c = q[0] * d[0] + q[1] * d[1] + q[2] * d[2];
            r += a * (-(1.0 - c) / w).exp();
        }
        *q = [q[0] * r, q[1] * r, q[2] * r];
    }
    (mesh, p)
}

/// Icosphere of `level` scaled by `axes` (e.g. (1, 0.7, 0.5)).
pub fn ellipsoid(level: u32, axes: [f64; 3]) -> (TriangleMesh, Vec<[f64; 3]>) {
    let (mesh, mut p) = surfaces::icosphere(level);
    for q in &mut p {
        *q = [q[0] * axes[0], q[1] * axes[1], q[2] * axes[2]];
    }
    (mesh, p)
}

/// The benchmark mesh: icosphere `level` (5, 6, 7 ≈ 10k, 41k, 164k vertices) with radial noise
/// ± 0.3h, seed 1.
pub fn benchmark_sphere(level: u32) -> (TriangleMesh, Vec<[f64; 3]>) {
    noisy_sphere(level, BENCHMARK_NOISE, 1)
}

/// The generator behind a [`SurfaceExample`]; `resolution` is clamped to 0..=7.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// [`noisy_sphere`] of icosphere level `resolution`, noise [`DEFAULT_NOISE`].
    NoisySphere,
    /// [`noisy_torus`] with 4·2^res × 2·2^res vertices, noise [`DEFAULT_NOISE`].
    NoisyTorus,
    /// [`bumpy_blob`] of icosphere level `resolution`.
    BumpyBlob,
    /// [`bumpy_torus`] with 4·2^res × 2·2^res vertices.
    BumpyTorus,
    /// Smooth torus of revolution (R = 1, r = 0.4) with 6·2^res × 3·2^res vertices.
    SmoothTorus,
    /// [`super::genus2::bumpy_genus2`] with res + 2 cells per unit (88(res + 2)² − 2 vertices).
    BumpyGenus2,
}

impl Shape {
    fn grid(self, res: u32) -> (usize, usize) {
        match self {
            Shape::SmoothTorus => (6 << res, 3 << res),
            _ => (4 << res, 2 << res),
        }
    }

    /// The mesh at `resolution` (clamped to 0..=7).
    pub fn generate(self, resolution: u32) -> (TriangleMesh, Vec<[f64; 3]>) {
        let res = resolution.min(7);
        let (nu, nv) = self.grid(res);
        match self {
            Shape::NoisySphere => noisy_sphere(res, DEFAULT_NOISE, EXAMPLE_SEED),
            Shape::NoisyTorus => noisy_torus(nu, nv, DEFAULT_NOISE, EXAMPLE_SEED),
            Shape::BumpyBlob => bumpy_blob(res),
            Shape::BumpyTorus => bumpy_torus(nu, nv),
            Shape::SmoothTorus => surfaces::torus(1.0, 0.4, nu, nv).expect("nu, nv ≥ 3"),
            Shape::BumpyGenus2 => super::genus2::bumpy_genus2(res as usize + 2),
        }
    }

    /// Per-vertex texture coordinates (u, v) of the mesh `positions` that [`Self::generate`] made at
    /// `resolution`, where the shape has a natural parametrisation (docs/conformal.md#conformal-constraint-sets):
    ///
    /// * the sphere-based shapes (noisy sphere, bumpy blob): **spherical angles** of the vertex's
    ///   direction (noise and bumps move vertices along their radius, so this is the direction on
    ///   the unit icosphere they came from): u = (atan2(y, x) + π)/2π ∈ [0, 1) (longitude),
    ///   v = acos(z)/π ∈ [0, 1] (colatitude); singular at the poles;
    /// * the tori: the (u, v) of the revolution, u = i/n_u around the axis, v = j/n_v around the
    ///   tube, both in [0, 1) (noise and bumps move vertices within their (u, v) line);
    /// * genus 2: `None` (no natural chart, [`super::genus2`]).
    ///
    /// u (and on tori v) is **periodic** with period 1: a triangle across the seam has corners near
    /// 1 and near 0, so a renderer unwraps each triangle's corners (a difference above ½ is a wrap)
    /// before interpolating, which a checker with a whole number of squares per period allows.
    pub fn texture_coordinates(self, resolution: u32, positions: &[[f64; 3]]) -> Option<Vec<[f64; 2]>> {
        use std::f64::consts::PI;
        let (nu, nv) = self.grid(resolution.min(7));
        match self {
            Shape::NoisySphere | Shape::BumpyBlob => Some(
                positions
                    .iter()
                    .map(|q| {
                        let d = normalize_or_zero(*q);
                        (((d[1].atan2(d[0]) + PI) / (2.0 * PI)).rem_euclid(1.0), d[2].clamp(-1.0, 1.0).acos() / PI)
                    })
                    .map(|(u, v)| [u, v])
                    .collect(),
            ),
            Shape::NoisyTorus | Shape::BumpyTorus | Shape::SmoothTorus => {
                Some((0..nu * nv).map(|k| [(k / nv) as f64 / nu as f64, (k % nv) as f64 / nv as f64]).collect())
            }
            Shape::BumpyGenus2 => None,
        }
    }

    /// How the coordinates of [`Self::texture_coordinates`] wrap, for a renderer's seams
    /// (docs/conventions.md#conv-texture-seams): `"torus"` (u and v periodic with period 1),
    /// `"sphere"` (u periodic, v from pole to pole, u undefined at v = 0 and 1), `None` for a
    /// shape without texture coordinates.
    pub fn uv_chart(self) -> Option<&'static str> {
        match self {
            Shape::NoisySphere | Shape::BumpyBlob => Some("sphere"),
            Shape::NoisyTorus | Shape::BumpyTorus | Shape::SmoothTorus => Some("torus"),
            Shape::BumpyGenus2 => None,
        }
    }

    /// Vertex count at `resolution` (clamped), without generating the mesh.
    pub fn vertex_count(self, resolution: u32) -> usize {
        let res = resolution.min(7);
        match self {
            Shape::NoisySphere | Shape::BumpyBlob => 10 * 4usize.pow(res) + 2,
            Shape::BumpyGenus2 => super::genus2::vertex_count(res as usize + 2),
            _ => {
                let (nu, nv) = self.grid(res);
                nu * nv
            }
        }
    }
}

/// What a [`SurfaceExample`] is: a shape at a default resolution.
pub struct ExampleSpec {
    /// The generator.
    pub shape: Shape,
    /// Resolution used when none is given.
    pub default_resolution: u32,
}

/// "2.6k V", "512 V", "164k V": a vertex count for a menu.
pub fn size_label(vertices: usize) -> String {
    match vertices {
        v if v >= 10_000 => format!("{}k V", (v + 500) / 1000),
        v if v >= 1_000 => {
            let k = (v as f64 / 100.0).round() / 10.0;
            if k.fract() == 0.0 {
                format!("{k:.0}k V")
            } else {
                format!("{k:.1}k V")
            }
        }
        v => format!("{v} V"),
    }
}

impl ChoiceMetadata for ExampleSpec {
    fn metadata(&self) -> Map<String, Value> {
        let v = self.shape.vertex_count(self.default_resolution);
        let mut m = Map::new();
        m.insert("default_resolution".into(), Value::from(self.default_resolution));
        m.insert("vertices".into(), Value::from(v));
        m.insert("size".into(), Value::from(size_label(v)));
        m.insert("uv_chart".into(), self.shape.uv_chart().map_or(Value::Null, Value::from));
        m
    }
}

decflow_core::named_choice! {
    /// The generated example surfaces of the lab's menu and the API's `Mesh.example`.
    pub enum SurfaceExample: ExampleSpec {
        what = "example surface", default = NoisySphere;
        NoisySphere { name: "noisy-sphere", label: "noisy sphere",
            description: "A unit icosphere with radial noise of half the mean edge length.",
            spec: ExampleSpec { shape: Shape::NoisySphere, default_resolution: 4 } },
        NoisyTorus { name: "noisy-torus", label: "noisy torus",
            description: "A torus of revolution (R = 1, r = 0.4) with noise along the tube normal.",
            spec: ExampleSpec { shape: Shape::NoisyTorus, default_resolution: 3 } },
        BumpyBlobSmall { name: "bumpy-blob-small", label: "bumpy blob",
            description: "A unit sphere with six smooth Gaussian bumps and dents.",
            spec: ExampleSpec { shape: Shape::BumpyBlob, default_resolution: 4 } },
        BumpyBlob { name: "bumpy-blob", label: "bumpy blob",
            description: "A unit sphere with six smooth Gaussian bumps and dents, finer.",
            spec: ExampleSpec { shape: Shape::BumpyBlob, default_resolution: 5 } },
        NoisySphere41k { name: "noisy-sphere-41k", label: "noisy sphere",
            description: "The noisy sphere at icosphere level 6.",
            spec: ExampleSpec { shape: Shape::NoisySphere, default_resolution: 6 } },
        NoisySphere164k { name: "noisy-sphere-164k", label: "noisy sphere",
            description: "The noisy sphere at icosphere level 7.",
            spec: ExampleSpec { shape: Shape::NoisySphere, default_resolution: 7 } },
        SmoothTorus { name: "torus", label: "smooth torus",
            description: "A smooth torus of revolution (R = 1, r = 0.4).",
            spec: ExampleSpec { shape: Shape::SmoothTorus, default_resolution: 4 } },
        BumpyTorus { name: "bumpy-torus", label: "bumpy torus, genus 1",
            description: "A torus whose tube radius carries smooth bumps (genus 1).",
            spec: ExampleSpec { shape: Shape::BumpyTorus, default_resolution: 4 } },
        BumpyGenus2 { name: "bumpy-genus-2", label: "bumpy plate with two holes, genus 2",
            description: "A rounded plate with two holes and smooth bumps (genus 2).",
            spec: ExampleSpec { shape: Shape::BumpyGenus2, default_resolution: 4 } },
    }
}

impl SurfaceExample {
    /// The mesh at `resolution` (the default one when `None`; clamped to 0..=7).
    pub fn generate(self, resolution: Option<u32>) -> (TriangleMesh, Vec<[f64; 3]>) {
        let s = self.spec();
        s.shape.generate(resolution.unwrap_or(s.default_resolution))
    }

    /// [`Self::generate`] and the mesh's texture coordinates, where the shape has natural ones
    /// ([`Shape::texture_coordinates`]).
    pub fn generate_with_uv(self, resolution: Option<u32>) -> (TriangleMesh, Vec<[f64; 3]>, Option<Vec<[f64; 2]>>) {
        let s = self.spec();
        let res = resolution.unwrap_or(s.default_resolution);
        let (mesh, p) = s.shape.generate(res);
        let uv = s.shape.texture_coordinates(res, &p);
        (mesh, p, uv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use decflow_core::NamedChoice;

    #[test]
    fn texture_coordinates_follow_the_parametrisation() {
        use std::f64::consts::PI;
        for &ex in SurfaceExample::all() {
            let (m, p, uv) = ex.generate_with_uv(Some(2));
            assert_eq!(m.n_vertices(), ex.spec().shape.vertex_count(2), "{}", ex.name());
            assert_eq!(uv.is_some(), ex.spec().shape.uv_chart().is_some(), "{}: uv_chart", ex.name());
            let Some(uv) = uv else {
                assert_eq!(ex.spec().shape, Shape::BumpyGenus2);
                continue;
            };
            assert_eq!(uv.len(), p.len());
            assert!(uv.iter().all(|t| (0.0..=1.0).contains(&t[0]) && (0.0..=1.0).contains(&t[1])));
            for (q, t) in p.iter().zip(&uv) {
                let (a, b) = (2.0 * PI * t[0], 2.0 * PI * t[1]);
                match ex.spec().shape {
                    // the direction rebuilt from the spherical angles
                    Shape::NoisySphere | Shape::BumpyBlob => {
                        let (th, ph) = (PI * t[1], a - PI);
                        let d = [th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()];
                        let n = normalize_or_zero(*q);
                        assert!((0..3).all(|c| (d[c] - n[c]).abs() < 1e-9), "{}: {q:?} {t:?}", ex.name());
                    }
                    // the angle around the axis and the one around the tube
                    _ => {
                        let rho = (q[0] * q[0] + q[1] * q[1]).sqrt();
                        let wrap = |x: f64| (x + PI).rem_euclid(2.0 * PI) - PI;
                        assert!(wrap(q[1].atan2(q[0]) - a).abs() < 1e-9, "{}: u", ex.name());
                        assert!(wrap(q[2].atan2(rho - 1.0) - b).abs() < 1e-9, "{}: v", ex.name());
                    }
                }
            }
        }
    }
}
