//! Per-vertex normals for shading: area-weighted sum of face normals (the cross product's length is
//! twice the face area, so summing raw cross products weights by area). Rendering-only; the kernels
//! have their own normals for the flows.

pub fn vertex_normals(positions: &[f32], indices: &[u32]) -> Vec<f32> {
    let n = positions.len() / 3;
    let mut out = vec![0.0f32; n * 3];
    let p = |i: usize| [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]];
    for t in indices.chunks_exact(3) {
        let (a, b, c) = (t[0] as usize, t[1] as usize, t[2] as usize);
        if a >= n || b >= n || c >= n {
            continue;
        }
        let (pa, pb, pc) = (p(a), p(b), p(c));
        let u = [pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]];
        let v = [pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]];
        let cr = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        if !(cr[0].is_finite() && cr[1].is_finite() && cr[2].is_finite()) {
            continue;
        }
        for &i in &[a, b, c] {
            for k in 0..3 {
                out[3 * i + k] += cr[k];
            }
        }
    }
    for v in out.chunks_exact_mut(3) {
        let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if len > 0.0 && len.is_finite() {
            v.iter_mut().for_each(|x| *x /= len);
        } else {
            v.copy_from_slice(&[0.0, 0.0, 1.0]);
        }
    }
    out
}
