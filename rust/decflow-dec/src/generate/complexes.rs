//! Abstract simplicial complexes with known rational homology (for tests).
//!
//! | complex | χ | β over ℚ |
//! |---|---|---|
//! | [`torus`] | 0 | (1, 2, 1) |
//! | [`klein_bottle`] | 0 | (1, 1, 0) |
//! | [`projective_plane`] | 1 | (1, 0, 0) |
//! | [`sphere`] (boundary of a (d+1)-simplex) | 1 + (−1)^d | β₀ = β_d = 1 |
//! | [`octahedron`] | 2 | (1, 0, 1) |
//! | [`ball`] (n³ cubes, 6 tetrahedra each) | 1 | (1, 0, 0, 0) |

use crate::complex::SimplicialComplex;
use std::collections::HashMap;

fn build(tris: &[Vec<u32>]) -> SimplicialComplex {
    SimplicialComplex::new(tris).expect("generated simplices are valid")
}

fn periodic_grid(m: usize, n: usize, map: impl Fn(i64, i64) -> u32) -> Vec<Vec<u32>> {
    let mut t = Vec::with_capacity(2 * m * n);
    for i in 0..m as i64 {
        for j in 0..n as i64 {
            let (a, b, c, d) = (map(i, j), map(i + 1, j), map(i + 1, j + 1), map(i, j + 1));
            t.push(vec![a, b, c]);
            t.push(vec![a, c, d]);
        }
    }
    t
}

/// Torus: an `m × n` grid (m, n ≥ 3) with both sides identified. `None` if too small.
pub fn torus(m: usize, n: usize) -> Option<SimplicialComplex> {
    if m < 3 || n < 3 {
        return None;
    }
    let (mi, ni) = (m as i64, n as i64);
    Some(build(&periodic_grid(m, n, |i, j| (i.rem_euclid(mi) * ni + j.rem_euclid(ni)) as u32)))
}

/// Klein bottle: an `m × n` grid (m, n ≥ 4), i periodic, and crossing j = n flips i ↦ −i.
/// `None` if too small.
pub fn klein_bottle(m: usize, n: usize) -> Option<SimplicialComplex> {
    if m < 4 || n < 4 {
        return None;
    }
    let (mi, ni) = (m as i64, n as i64);
    Some(build(&periodic_grid(m, n, |i, j| {
        let (i, j) = if j >= ni { (-i, j - ni) } else { (i, j) };
        (i.rem_euclid(mi) * ni + j) as u32
    })))
}

/// The 6-vertex real projective plane RP² (hemi-icosahedron), `subdivisions` times
/// 1→4 subdivided ([`subdivide`]).
pub fn projective_plane(subdivisions: u32) -> SimplicialComplex {
    let t: Vec<Vec<u32>> =
        [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1], [1, 2, 4], [2, 3, 5], [3, 4, 1], [4, 5, 2], [5, 1, 3]]
            .iter()
            .map(|x| x.to_vec())
            .collect();
    let mut cx = build(&t);
    for _ in 0..subdivisions {
        cx = subdivide(&cx);
    }
    cx
}

/// The d-sphere as the boundary of the (d+1)-simplex, d = 0..=3 (`None` otherwise).
pub fn sphere(d: usize) -> Option<SimplicialComplex> {
    if d > 3 {
        return None;
    }
    let verts: Vec<u32> = (0..=(d as u32 + 1)).collect();
    let facets: Vec<Vec<u32>> =
        (0..verts.len()).map(|skip| verts.iter().copied().filter(|&v| v != skip as u32).collect()).collect();
    Some(build(&facets))
}

/// The octahedron surface (a 2-sphere with 6 vertices).
pub fn octahedron() -> SimplicialComplex {
    let t: Vec<Vec<u32>> = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]]
        .iter()
        .map(|x| x.to_vec())
        .collect();
    build(&t)
}

/// Solid cube as a 3-ball: `n³` unit cubes (n ≥ 1), each split into the 6 Kuhn
/// tetrahedra along its main diagonal (a consistent triangulation).
pub fn ball(n: usize) -> SimplicialComplex {
    let n = n.max(1);
    let id = |x: usize, y: usize, z: usize| ((x * (n + 1) + y) * (n + 1) + z) as u32;
    let perms = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];
    let mut tets = Vec::new();
    for x in 0..n {
        for y in 0..n {
            for z in 0..n {
                for p in perms {
                    let mut c = [x, y, z];
                    let mut t = vec![id(c[0], c[1], c[2])];
                    for &axis in &p {
                        c[axis] += 1;
                        t.push(id(c[0], c[1], c[2]));
                    }
                    tets.push(t);
                }
            }
        }
    }
    build(&tets)
}

/// 1→4 midpoint subdivision of a pure 2-complex (keeps the topology). Lower-
/// dimensional maximal simplices are dropped.
pub fn subdivide(cx: &SimplicialComplex) -> SimplicialComplex {
    let nv = cx.count(0) as u32;
    let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
    for e in 0..cx.count(1) {
        let s = cx.simplex(1, e);
        let k = nv + mid.len() as u32;
        mid.insert((s[0], s[1]), k);
    }
    let m = |a: u32, b: u32| mid[&(a.min(b), a.max(b))];
    let mut t = Vec::new();
    for f in 0..cx.count(2) {
        let s = cx.simplex(2, f);
        let (a, b, c) = (s[0], s[1], s[2]);
        let (ab, bc, ca) = (m(a, b), m(b, c), m(c, a));
        t.extend([vec![a, ab, ca], vec![b, bc, ab], vec![c, ca, bc], vec![ab, bc, ca]]);
    }
    build(&t)
}
