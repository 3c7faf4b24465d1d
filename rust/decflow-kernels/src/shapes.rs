//! Generated shapes for examples, tests and benchmarks (the project's own meshes).

use std::collections::HashMap;

/// Unit icosphere: an icosahedron with `level` rounds of 1→4 subdivision, projected to the sphere.
/// Faces are counter-clockwise seen from outside (outward normals, docs/conventions.md).
/// Vertex count 10·4^level + 2.
pub fn icosphere(level: u32) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut p: Vec<[f64; 3]> = [
        [-1.0, t, 0.0], [1.0, t, 0.0], [-1.0, -t, 0.0], [1.0, -t, 0.0],
        [0.0, -1.0, t], [0.0, 1.0, t], [0.0, -1.0, -t], [0.0, 1.0, -t],
        [t, 0.0, -1.0], [t, 0.0, 1.0], [-t, 0.0, -1.0], [-t, 0.0, 1.0],
    ]
    .iter()
    .map(|v| normalize(*v))
    .collect();
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
        [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
        [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
        [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
    ];
    for _ in 0..level {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut midpoint = |a: u32, b: u32, p: &mut Vec<[f64; 3]>| -> u32 {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let (x, y) = (p[a as usize], p[b as usize]);
                p.push(normalize([x[0] + y[0], x[1] + y[1], x[2] + y[2]]));
                (p.len() - 1) as u32
            })
        };
        let mut next = Vec::with_capacity(f.len() * 4);
        for &[a, b, c] in &f {
            let ab = midpoint(a, b, &mut p);
            let bc = midpoint(b, c, &mut p);
            let ca = midpoint(c, a, &mut p);
            next.extend_from_slice(&[[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        f = next;
    }
    (p, f)
}

fn normalize(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / n, v[1] / n, v[2] / n]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn icosphere_counts_and_outward_orientation() {
        for level in 0..4 {
            let (p, f) = icosphere(level);
            assert_eq!(p.len(), 10 * 4usize.pow(level) + 2);
            assert_eq!(f.len(), 20 * 4usize.pow(level));
            for v in &p {
                assert!(((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - 1.0).abs() < 1e-12);
            }
            // Outward: (pj − pi) × (pk − pi) points away from the origin for every face.
            for &[i, j, k] in &f {
                let (a, b, c) = (p[i as usize], p[j as usize], p[k as usize]);
                let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                let n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
                assert!(n[0] * a[0] + n[1] * a[1] + n[2] * a[2] > 0.0);
            }
        }
    }
}

/// A bumpy blob: the unit icosphere displaced radially by smooth, asymmetric low-frequency bumps,
/// r(x) = 1 + amplitude · (sin 3x·cos 2y + 0.6 sin(2z + 1) + 0.4 cos(4x + y)) / 2.
/// Used as the viewer's test mesh (a sphere looks the same from every side) and as an example.
pub fn bumpy_sphere(level: u32, amplitude: f64) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let (mut p, f) = icosphere(level);
    for v in &mut p {
        let [x, y, z] = *v;
        let bump = ((3.0 * x).sin() * (2.0 * y).cos() + 0.6 * (2.0 * z + 1.0).sin() + 0.4 * (4.0 * x + y).cos()) / 2.0;
        let r = 1.0 + amplitude * bump;
        *v = [x * r, y * r, z * r];
    }
    (p, f)
}
