//! The link test of a vertex by walking its fan: from one of its faces, across the edges at the
//! vertex, to the neighbouring face, until the walk comes back (a closed fan) or meets a boundary
//! edge on both sides (an open fan). Where every edge met has one or two faces, none of them
//! degenerate, the walk visits exactly the link component of its first face, every link vertex it
//! meets has degree ≤ 2, and the link is one cycle or one path iff the walk visits every
//! non-degenerate face of the vertex. Elsewhere the walk does not decide ([conv §11]).

use super::defects::repeats_vertex;
use crate::mesh::{Adjacency, TriangleMesh};

/// Not a face index: a vertex without non-degenerate faces.
const NONE: u32 = u32::MAX;

/// What lies across an edge of the walk.
enum Step {
    /// The other face of a two-face edge (not degenerate).
    Face(u32),
    /// A boundary edge: one face.
    Boundary,
    /// More than two faces, or a degenerate face: the walk cannot decide.
    Unsure,
}

/// The walk's view of a mesh: faces, their edges and the edges' faces, and per vertex the number of
/// its non-degenerate faces and one of them.
pub(super) struct Fans<'a> {
    faces: &'a [[u32; 3]],
    face_edges: &'a [[(u32, i8); 3]],
    edge_faces: &'a Adjacency,
    count: Vec<u32>,
    start: Vec<u32>,
}

impl<'a> Fans<'a> {
    /// The counts and start faces, from one pass over the faces.
    pub(super) fn new(mesh: &'a TriangleMesh) -> Self {
        let (mut count, mut start) = (vec![0u32; mesh.n_vertices()], vec![NONE; mesh.n_vertices()]);
        for (fi, f) in mesh.faces().iter().enumerate().filter(|(_, f)| !repeats_vertex(f)) {
            for &v in f {
                count[v as usize] += 1;
                start[v as usize] = fi as u32;
            }
        }
        Fans { faces: mesh.faces(), face_edges: mesh.face_edges(), edge_faces: mesh.edge_face_lists(), count, start }
    }

    /// Whether the link of the referenced vertex `v` is one cycle or one simple path; `None` when
    /// the walk cannot decide (module docs).
    pub(super) fn is_manifold(&self, v: u32) -> Option<bool> {
        let (f0, count) = (self.start[v as usize], self.count[v as usize] as usize);
        if f0 == NONE {
            return Some(false); // only degenerate faces: the link is empty
        }
        let (after, before) = self.corner_edges(f0, v);
        let seen = match self.walk(v, f0, after, count)? {
            (n, true) => n,
            (n, false) => match self.walk(v, f0, before, count)? {
                (m, false) => n + m,
                (_, true) => return None, // not possible when the walk decides
            },
        };
        Some(seen + 1 == count)
    }

    /// The edges of the non-degenerate face `f` at its corner `v`: the one after `v` (halfedge
    /// from `v`) and the one before (halfedge into `v`).
    fn corner_edges(&self, f: u32, v: u32) -> (u32, u32) {
        let (t, fe) = (&self.faces[f as usize], &self.face_edges[f as usize]);
        let k = t.iter().position(|&x| x == v).unwrap_or(0);
        (fe[k].0, fe[(k + 2) % 3].0)
    }

    /// What lies across edge `e` of face `f`.
    fn cross(&self, f: u32, e: u32) -> Step {
        match *self.edge_faces.get(e as usize) {
            [_] => Step::Boundary,
            [a, b] => {
                let g = if a == f { b } else { a };
                if repeats_vertex(&self.faces[g as usize]) {
                    Step::Unsure
                } else {
                    Step::Face(g)
                }
            }
            _ => Step::Unsure,
        }
    }

    /// From `f0` across its edge `e`, each face left through its other edge at `v`: the number of
    /// faces met after `f0`, and whether the walk came back to `f0` (else it met a boundary edge).
    /// `None` where it cannot decide, or after more than `limit` faces (not possible then).
    fn walk(&self, v: u32, f0: u32, mut e: u32, limit: usize) -> Option<(usize, bool)> {
        let (mut f, mut n) = (f0, 0usize);
        loop {
            match self.cross(f, e) {
                Step::Boundary => return Some((n, false)),
                Step::Unsure => return None,
                Step::Face(g) if g == f0 => return Some((n, true)),
                Step::Face(g) => {
                    n += 1;
                    if n > limit {
                        return None;
                    }
                    let (a, b) = self.corner_edges(g, v);
                    e = if a == e { b } else { a };
                    f = g;
                }
            }
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::super::defects::LinkScratch;
    use super::*;
    use crate::generate::{rng::XorShift64, surfaces};

    /// Random defects on a torus and a grid: vertices glued together (non-manifold and degenerate
    /// faces), faces repeated (permuted, flipped), extra faces, faces dropped.
    pub(in crate::diagnostics) fn broken_meshes() -> Vec<TriangleMesh> {
        let bases = [surfaces::torus(1.0, 0.4, 7, 6).expect("torus").0, surfaces::grid(5, 4).0];
        let mut r = XorShift64::new(11);
        let mut out = Vec::new();
        for base in &bases {
            let n = base.n_vertices() as u32;
            for _ in 0..150 {
                let mut glue: Vec<u32> = (0..n).collect();
                for _ in 0..r.next_u64() % 4 {
                    glue[(r.next_u64() % n as u64) as usize] = (r.next_u64() % n as u64) as u32;
                }
                let mut faces = Vec::new();
                for f in base.faces() {
                    let f = f.map(|v| glue[v as usize]);
                    match r.next_u64() % 40 {
                        0 => {}
                        1 => faces.extend([f, [f[1], f[2], f[0]]]),
                        2 => faces.extend([f, [f[0], f[2], f[1]]]),
                        3 => faces.extend([f, [f[0], f[1], (r.next_u64() % n as u64) as u32]]),
                        _ => faces.push(f),
                    }
                }
                out.push(TriangleMesh::new(n as usize, faces).expect("mesh"));
            }
        }
        out
    }

    /// Where the walk decides, it agrees with the test on the gathered link.
    #[test]
    fn fan_walk_agrees_with_the_link_test() {
        let (mut decided, mut unsure, mut bad) = (0, 0, 0);
        for m in broken_meshes() {
            let fans = Fans::new(&m);
            let mut s = LinkScratch::default();
            for v in (0..m.n_vertices() as u32).filter(|&v| !m.vertex_faces(v as usize).is_empty()) {
                match fans.is_manifold(v) {
                    Some(ok) => {
                        decided += 1;
                        bad += usize::from(!ok);
                        assert_eq!(ok, s.is_manifold(&m, v), "vertex {v}");
                    }
                    None => unsure += 1,
                }
            }
        }
        assert!(decided > unsure && unsure > 0 && bad > 0, "{decided} decided ({bad} not manifold), {unsure} not");
    }
}
