//! Face, edge and vertex defects of a mesh ([conv §11]).

use crate::mesh::TriangleMesh;
use crate::vec3::{cross, norm, norm2, sub};

/// The face repeats a vertex index.
pub(super) fn repeats_vertex(f: &[u32; 3]) -> bool {
    f[0] == f[1] || f[1] == f[2] || f[0] == f[2]
}

/// `f64::max` (a NaN loses) as comparisons: in WASM `max` is a call to `fmax`.
fn larger(a: f64, b: f64) -> f64 {
    if a >= b || b.is_nan() {
        a
    } else {
        b
    }
}

/// Faces repeating a vertex, or (with positions) of zero area: 2A ≤ 1e-12 · (longest side)².
pub(super) fn degenerate_faces(mesh: &TriangleMesh, positions: Option<&[[f64; 3]]>) -> Vec<u32> {
    let zero_area = |f: &[u32; 3]| {
        positions.is_some_and(|p| {
            let [a, b, c] = [p[f[0] as usize], p[f[1] as usize], p[f[2] as usize]];
            let l2 = larger(larger(norm2(sub(b, a)), norm2(sub(c, b))), norm2(sub(a, c)));
            norm(cross(sub(b, a), sub(c, a))) <= 1e-12 * l2
        })
    };
    let faces = mesh.faces().iter().enumerate();
    faces.filter(|(_, f)| repeats_vertex(f) || zero_area(f)).map(|(fi, _)| fi as u32).collect()
}

/// The vertices of a face in increasing order (its vertex multiset), by three compare-exchanges.
fn sorted_face(f: &[u32; 3]) -> [u32; 3] {
    let [a, b, c] = *f;
    let (a, b) = (a.min(b), a.max(b));
    let (b, c) = (b.min(c), b.max(c));
    [a.min(b), a.max(b), c]
}

/// `(face, earlier face with the same vertex set)` pairs, the earlier face being the first with
/// that set. Faces with the same vertex multiset have the same vertex pairs, so all of them are on
/// the edge of the face's first halfedge: the candidates are that edge's (few) faces, in increasing
/// order, up to the face itself. No hashing.
pub(super) fn duplicate_faces(mesh: &TriangleMesh) -> Vec<(u32, u32)> {
    let (faces, ef) = (mesh.faces(), mesh.edge_face_lists());
    let mut out = Vec::new();
    for (fi, (f, fe)) in faces.iter().zip(mesh.face_edges()).enumerate() {
        let mut earlier = ef.get(fe[0].0 as usize).iter().take_while(|&&g| (g as usize) < fi).peekable();
        if earlier.peek().is_none() {
            continue; // the face comes first on its edge: no earlier face can share its vertices
        }
        let k = sorted_face(f);
        if let Some(&g) = earlier.find(|&&g| sorted_face(&faces[g as usize]) == k) {
            out.push((fi as u32, g));
        }
    }
    out
}

/// (edges with more than two faces, edges traversed twice in the same direction). The halfedges
/// of all faces are counted per edge and direction in one pass (counts saturate at 2).
pub(super) fn bad_edges(mesh: &TriangleMesh) -> (Vec<u32>, Vec<u32>) {
    let mut uses = vec![[0u8; 2]; mesh.n_edges()];
    for &(e, s) in mesh.face_edges().iter().flatten() {
        let u = &mut uses[e as usize][usize::from(s < 0)];
        *u = (*u + 1).min(2);
    }
    let ef = mesh.edge_face_lists();
    let non_manifold = (0..mesh.n_edges() as u32).filter(|&e| ef.count(e as usize) > 2).collect();
    let inconsistent = (0..mesh.n_edges() as u32).filter(|&e| uses[e as usize].contains(&2)).collect();
    (non_manifold, inconsistent)
}

/// Referenced vertices (`comp[v]` set: [`super::components::vertex_components`]) whose link is not
/// one cycle or one simple path: by walking each vertex's fan ([`super::fans`]), with the test on
/// the gathered link for the vertices where the walk cannot decide.
pub(super) fn non_manifold_vertices(mesh: &TriangleMesh, comp: &[u32]) -> Vec<u32> {
    let fans = super::fans::Fans::new(mesh);
    let mut scratch = LinkScratch::default();
    let referenced = (0..mesh.n_vertices() as u32).filter(|&v| comp[v as usize] != u32::MAX);
    referenced.filter(|&v| !fans.is_manifold(v).unwrap_or_else(|| scratch.is_manifold(mesh, v))).collect()
}

/// Buffers reused from vertex to vertex by the link test.
#[derive(Default)]
pub(super) struct LinkScratch {
    link: Vec<(u32, u32)>,
    /// Link edges reached so far, and a reached flag per link edge.
    nodes: Vec<u32>,
    parent: Vec<u8>,
}

impl LinkScratch {
    /// Link of `v`: one cycle or one simple path (module docs).
    pub(super) fn is_manifold(&mut self, mesh: &TriangleMesh, v: u32) -> bool {
        self.link.clear();
        for &f in mesh.vertex_faces(v as usize) {
            let t = mesh.faces()[f as usize];
            if repeats_vertex(&t) {
                continue;
            }
            let k = t.iter().position(|&x| x == v).unwrap_or(0);
            self.link.push((t[(k + 1) % 3], t[(k + 2) % 3]));
        }
        self.small_link()
    }

    /// The test on the link edges in `self.link`.
    fn small_link(&mut self) -> bool {
        if self.link.is_empty() {
            return false;
        }
        let k = self.link.len();
        if k > 24 {
            return link_is_manifold_sorted(&self.link);
        }
        // degree ≤ 2: no vertex of the link may occur more than twice (quadratic: k is small)
        let ends = |i: usize| [self.link[i].0, self.link[i].1];
        for i in 0..k {
            for x in ends(i) {
                let count: usize = (0..k).map(|j| ends(j).iter().filter(|&&y| y == x).count()).sum();
                if count > 2 {
                    return false;
                }
            }
        }
        // connected: grow the component of link edge 0 (degrees ≤ 2 keep this short)
        self.nodes.clear();
        self.nodes.push(0);
        self.parent.clear();
        self.parent.resize(k, 0);
        self.parent[0] = 1; // in the component
        let mut at = 0;
        while at < self.nodes.len() {
            let [a, b] = ends(self.nodes[at] as usize);
            at += 1;
            for j in 0..k {
                if self.parent[j] == 0 && ends(j).iter().any(|&y| y == a || y == b) {
                    self.parent[j] = 1;
                    self.nodes.push(j as u32);
                }
            }
        }
        self.nodes.len() == k
    }
}

/// The link test for large links: sorted node list, then a union–find over it.
fn link_is_manifold_sorted(link: &[(u32, u32)]) -> bool {
    let mut nodes: Vec<u32> = link.iter().flat_map(|&(a, b)| [a, b]).collect();
    nodes.sort_unstable();
    if nodes.windows(3).any(|w| w[0] == w[2]) {
        return false;
    }
    nodes.dedup();
    let local = |x: u32| nodes.binary_search(&x).unwrap_or(0) as u32;
    let mut uf = crate::rank::UnionFind::new(nodes.len());
    for &(a, b) in link {
        let _ = uf.union(local(a), local(b), 0);
    }
    let root = uf.find(0).0;
    (0..nodes.len() as u32).all(|i| uf.find(i).0 == root)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The duplicates and bad edges by their definitions: candidates around the smallest vertex,
    /// and per edge the directions of its faces' halfedges.
    #[test]
    fn duplicates_and_bad_edges_match_their_definitions() {
        for m in super::super::fans::tests::broken_meshes() {
            let key = |f: &[u32; 3]| {
                let mut k = *f;
                k.sort_unstable();
                k
            };
            let mut dup = Vec::new();
            for (fi, f) in m.faces().iter().enumerate() {
                let k = key(f);
                assert_eq!(sorted_face(f), k);
                let first = m.vertex_faces(k[0] as usize).iter().find(|&&g| key(&m.faces()[g as usize]) == k);
                dup.extend(first.filter(|&&g| g as usize != fi).map(|&g| (fi as u32, g)));
            }
            assert_eq!(duplicate_faces(&m), dup);
            let (mut nm, mut inc) = (Vec::new(), Vec::new());
            for e in 0..m.n_edges() {
                let ef = m.edge_faces(e);
                let sides = ef.iter().flat_map(|&f| m.face_edges()[f as usize]).filter(|x| x.0 as usize == e);
                let plus = sides.clone().filter(|x| x.1 > 0).count();
                nm.extend((ef.len() > 2).then_some(e as u32));
                inc.extend((plus > 1 || sides.count() - plus > 1).then_some(e as u32));
            }
            assert_eq!(bad_edges(&m), (nm, inc));
        }
    }

    #[test]
    fn small_and_large_link_tests_agree() {
        let mut r = crate::generate::rng::XorShift64::new(5);
        let mut s = LinkScratch::default();
        for _ in 0..20_000 {
            let k = 1 + (r.next_u64() % 8) as usize;
            let span = 2 + r.next_u64() % 9;
            s.link = (0..k).map(|_| ((r.next_u64() % span) as u32, (r.next_u64() % span) as u32 + 20)).collect();
            if r.next_u64() % 2 == 0 {
                // a cycle or a path, shuffled
                let n = 3 + (r.next_u64() % 6) as u32;
                s.link = (0..n).map(|i| (i, (i + 1) % n)).collect();
                if r.next_u64() % 2 == 0 {
                    s.link.pop();
                }
                let m = s.link.len();
                s.link.swap(0, (r.next_u64() % m as u64) as usize);
            }
            let want = link_is_manifold_sorted(&s.link);
            assert_eq!(s.small_link(), want, "{:?}", s.link);
        }
    }
}
