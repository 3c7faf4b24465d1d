//! Conformality measures of the flow (flows-spec §8 Flow 4 item 8; issue 6 "relative to the
//! input").
//!
//! * **Quasi-conformal distortion** of face f: σ_max/σ_min of the affine map J taking the
//!   **input** triangle onto the **current** triangle (each in its own plane). With the
//!   edge Gram matrices G = [u_a·u_b] (input, edges u_1 = f_j − f_i, u_2 = f_k − f_i) and
//!   G̃ (current), σ₁², σ₂² are the eigenvalues of G⁻¹G̃: with t = tr(G⁻¹G̃),
//!   d = det G̃/det G, σ²_{1,2} = (t ± √(t² − 4d))/2. 1 for a similarity; ∞ for a
//!   degenerate current face.
//! * **Corner-angle change**: |θ̃ − θ| per corner, current vs input, in degrees.

use crate::dirac::{cross, dot, norm, sub};
use decflow_dec::TriangleMesh;

/// σ_max/σ_min of the affine map from triangle (a, b, c) to (ã, b̃, c̃) (module docs).
pub fn triangle_qc(from: [[f64; 3]; 3], to: [[f64; 3]; 3]) -> f64 {
    let (u1, u2) = (sub(from[1], from[0]), sub(from[2], from[0]));
    let (v1, v2) = (sub(to[1], to[0]), sub(to[2], to[0]));
    let (g11, g12, g22) = (dot(u1, u1), dot(u1, u2), dot(u2, u2));
    let (h11, h12, h22) = (dot(v1, v1), dot(v1, v2), dot(v2, v2));
    let det_g = g11 * g22 - g12 * g12;
    let det_h = h11 * h22 - h12 * h12;
    if !(det_g > 0.0) || !(det_h > 0.0) {
        return f64::INFINITY;
    }
    // tr(G⁻¹ H) with G⁻¹ = [g22 −g12; −g12 g11]/det G
    let t = (g22 * h11 - 2.0 * g12 * h12 + g11 * h22) / det_g;
    let d = det_h / det_g;
    let disc = (t * t - 4.0 * d).max(0.0).sqrt();
    let s1 = 0.5 * (t + disc);
    let s2 = 0.5 * (t - disc);
    if !(s2 > 0.0) {
        return f64::INFINITY;
    }
    (s1 / s2).sqrt().max(1.0)
}

/// Per-face QC distortion of `current` relative to `input` (module docs).
pub fn face_distortion(mesh: &TriangleMesh, input: &[[f64; 3]], current: &[[f64; 3]], out: &mut Vec<f64>) {
    out.clear();
    out.extend(mesh.faces().iter().map(|f| {
        let g = |p: &[[f64; 3]]| [p[f[0] as usize], p[f[1] as usize], p[f[2] as usize]];
        triangle_qc(g(input), g(current))
    }));
}

/// The three corner angles (radians) of face f.
pub fn corner_angles(p: &[[f64; 3]], f: [u32; 3]) -> [f64; 3] {
    let mut out = [0.0; 3];
    for n in 0..3 {
        let a = p[f[n] as usize];
        let (u, v) = (sub(p[f[(n + 1) % 3] as usize], a), sub(p[f[(n + 2) % 3] as usize], a));
        out[n] = norm(cross(u, v)).atan2(dot(u, v));
    }
    out
}

/// (mean, max) |corner angle change| in degrees, `current` vs `input`.
pub fn angle_change_deg(mesh: &TriangleMesh, input: &[[f64; 3]], current: &[[f64; 3]]) -> (f64, f64) {
    let (mut s, mut m, mut k) = (0.0f64, 0.0f64, 0usize);
    for &f in mesh.faces() {
        let (a, b) = (corner_angles(input, f), corner_angles(current, f));
        for n in 0..3 {
            let d = (b[n] - a[n]).abs().to_degrees();
            s += d;
            m = m.max(d);
            k += 1;
        }
    }
    (if k > 0 { s / k as f64 } else { 0.0 }, m)
}

/// (mean, max) of finite values; non-finite values make the max ∞ and count as such.
pub fn mean_max(v: &[f64]) -> (f64, f64) {
    if v.is_empty() {
        return (1.0, 1.0);
    }
    let s: f64 = v.iter().sum();
    let m = v.iter().cloned().fold(0.0f64, f64::max);
    (s / v.len() as f64, m)
}
