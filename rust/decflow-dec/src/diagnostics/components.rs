//! Components through shared vertices, their genus, and the homology of the generated complex
//! ([conv §11]).

use super::defects::repeats_vertex;
use super::ComponentInfo;
use crate::complex::SimplicialComplex;
use crate::mesh::TriangleMesh;
use crate::rank::UnionFind;

/// The defects found so far, by index.
pub(super) struct Defects<'a> {
    pub duplicate_faces: &'a [(u32, u32)],
    pub degenerate_faces: &'a [u32],
    pub non_manifold_edges: &'a [u32],
    pub non_manifold_vertices: &'a [u32],
    pub inconsistent_edges: &'a [u32],
}

/// Root of `x` in the forest `parent`, halving the path on the way.
fn root(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let up = parent[parent[x as usize] as usize];
        parent[x as usize] = up;
        x = up;
    }
    x
}

/// Joins the classes of `a` and `b` under the smaller root.
fn join(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (root(parent, a), root(parent, b));
    parent[ra.max(rb) as usize] = ra.min(rb);
}

/// Components of faces through shared vertices: the component of each vertex (`u32::MAX` when
/// unreferenced), numbered in order of their first face, and the number of components. A
/// union–find over the vertices, flattened once (every vertex under its root) before the faces
/// are numbered.
pub(super) fn vertex_components(mesh: &TriangleMesh) -> (Vec<u32>, usize) {
    let nv = mesh.n_vertices();
    let mut parent: Vec<u32> = (0..nv as u32).collect();
    for f in mesh.faces() {
        join(&mut parent, f[0], f[1]);
        join(&mut parent, f[0], f[2]);
    }
    for v in 0..nv as u32 {
        parent[v as usize] = root(&mut parent, v);
    }
    // an unreferenced vertex is a root of its own that no face names: it keeps u32::MAX
    let mut of_root = vec![u32::MAX; nv];
    let mut count = 0usize;
    for f in mesh.faces() {
        let r = parent[f[0] as usize] as usize;
        if of_root[r] == u32::MAX {
            of_root[r] = count as u32;
            count += 1;
        }
    }
    for p in parent.iter_mut() {
        *p = of_root[*p as usize];
    }
    (parent, count)
}

/// Per-component χ = V − E + F and faces: with one component the mesh's counts and all faces,
/// else one pass over the vertices, edges and faces each, using the component of each vertex.
fn euler_and_faces(mesh: &TriangleMesh, comp: &[u32], count: usize) -> (Vec<i64>, Vec<Vec<u32>>) {
    let faces = mesh.faces();
    if count == 1 {
        let referenced = comp.iter().filter(|&&c| c != u32::MAX).count();
        let chi = referenced as i64 - mesh.n_edges() as i64 + faces.len() as i64;
        return (vec![chi], vec![(0..faces.len() as u32).collect()]);
    }
    let mut chi = vec![0i64; count];
    for f in faces {
        chi[comp[f[0] as usize] as usize] += 1;
    }
    // chi holds the face counts now: each list gets its size up front
    let mut comp_faces: Vec<Vec<u32>> = chi.iter().map(|&n| Vec::with_capacity(n as usize)).collect();
    for (fi, f) in faces.iter().enumerate() {
        comp_faces[comp[f[0] as usize] as usize].push(fi as u32);
    }
    for &c in comp.iter().filter(|&&c| c != u32::MAX) {
        chi[c as usize] += 1;
    }
    for &[t, _] in mesh.edges() {
        chi[comp[t as usize] as usize] -= 1;
    }
    (chi, comp_faces)
}

/// Per-component χ, closedness, manifoldness, orientation and genus, using the component of each
/// vertex: each defect clears the flag of its component, each boundary edge the closedness of its
/// own (no sorting, no hashing).
pub(super) fn components(mesh: &TriangleMesh, d: &Defects<'_>, comp: &[u32], count: usize) -> Vec<ComponentInfo> {
    let (faces, edges) = (mesh.faces(), mesh.edges());
    let of_face = |f: u32| comp[faces[f as usize][0] as usize] as usize;
    let of_edge = |e: u32| comp[edges[e as usize][0] as usize] as usize;
    let (chi, comp_faces) = euler_and_faces(mesh, comp, count);
    let (mut closed, mut manifold, mut oriented) = (vec![true; count], vec![true; count], vec![true; count]);
    let repeating = d.degenerate_faces.iter().filter(|&&f| repeats_vertex(&faces[f as usize]));
    for f in d.duplicate_faces.iter().map(|&(f, _)| f).chain(repeating.copied()) {
        manifold[of_face(f)] = false;
    }
    for &e in d.non_manifold_edges {
        manifold[of_edge(e)] = false;
    }
    for &v in d.non_manifold_vertices {
        manifold[comp[v as usize] as usize] = false;
    }
    for &e in d.inconsistent_edges {
        oriented[of_edge(e)] = false;
    }
    let ef = mesh.edge_face_lists();
    for e in (0..edges.len() as u32).filter(|&e| ef.count(e as usize) == 1) {
        closed[of_edge(e)] = false;
    }
    comp_faces
        .into_iter()
        .enumerate()
        .map(|(c, cf)| {
            let genus = (closed[c] && manifold[c] && oriented[c]).then(|| (2 - chi[c]) / 2);
            ComponentInfo {
                faces: cf,
                euler_characteristic: chi[c],
                closed: closed[c],
                manifold: manifold[c],
                consistently_oriented: oriented[c],
                genus,
            }
        })
        .collect()
}

/// β₂ over ℚ when every edge has at most two faces and no face repeats a vertex or another face:
/// a 2-cycle is constant up to sign on each piece of faces joined through their two-face edges, so
/// β₂ counts the pieces with no boundary edge whose signs are consistent (orientable closed pieces).
fn beta2_two_face_edges(mesh: &TriangleMesh) -> usize {
    let nf = mesh.n_faces();
    let mut uf = UnionFind::new(nf);
    let mut conflict = Vec::new();
    let mut open = Vec::new();
    let sign = |f: u32, e: usize| mesh.face_edges()[f as usize].iter().find(|x| x.0 as usize == e).map_or(1, |x| x.1);
    for e in 0..mesh.n_edges() {
        match *mesh.edge_faces(e) {
            [f] => open.push(f),
            [f, g] => {
                // c_f s_f + c_g s_g = 0: c_g = −s_f s_g c_f, parity 1 when the signs agree
                let rel = u8::from(sign(f, e) == sign(g, e));
                if uf.union(f, g, rel).is_err() {
                    conflict.push(f);
                }
            }
            _ => {}
        }
    }
    let mut dead = vec![false; nf];
    for f in conflict.into_iter().chain(open) {
        dead[uf.find(f).0 as usize] = true;
    }
    (0..nf as u32).filter(|&f| uf.find(f).0 == f && !dead[f as usize]).count()
}

/// [`homology`] from the components and β₂ when the faces are a clean 2-complex (every edge in at
/// most two faces, no face repeating a vertex, no duplicate face): then the complex's cells are the
/// mesh's referenced vertices, edges and faces, χ = V − E + F, β₀ = components,
/// β₂ = [`beta2_two_face_edges`] and β₁ = β₀ + β₂ − χ. `None` otherwise. `closed_oriented`: on a
/// manifold, consistently oriented mesh the pieces joined through edges are the components, each
/// closed one carries one 2-cycle: β₂ is their number, given here to skip the union–find.
pub(super) fn homology_clean(
    mesh: &TriangleMesh,
    unreferenced: usize,
    components: usize,
    clean: bool,
    closed_oriented: Option<usize>,
) -> Option<([usize; 3], i64)> {
    if !clean {
        return None;
    }
    let chi = (mesh.n_vertices() - unreferenced) as i64 - mesh.n_edges() as i64 + mesh.n_faces() as i64;
    let b2 = closed_oriented.unwrap_or_else(|| beta2_two_face_edges(mesh));
    let (b0, b2) = (components as i64, b2 as i64);
    let b1 = b0 + b2 - chi;
    Some(([b0 as usize, b1 as usize, b2 as usize], chi))
}

/// (β0, β1, β2) and χ through the simplicial complex and the ranks of its boundary matrices (any faces).
pub(super) fn homology(mesh: &TriangleMesh, unreferenced: usize) -> ([usize; 3], i64) {
    let sets: Vec<Vec<u32>> = mesh
        .faces()
        .iter()
        .map(|f| {
            let mut s = f.to_vec();
            s.sort_unstable();
            s.dedup();
            s
        })
        .collect();
    match SimplicialComplex::with_vertex_count(mesh.n_vertices(), &sets) {
        Ok(cx) => {
            let b = cx.betti_numbers();
            let get = |k: usize| b.get(k).copied().unwrap_or(0);
            let chi = cx.euler_characteristic() - unreferenced as i64;
            ([get(0) - unreferenced, get(1), get(2)], chi)
        }
        Err(_) => ([0, 0, 0], 0), // unreachable: faces were validated by TriangleMesh
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::{complexes, rng::XorShift64, surfaces};

    fn mesh_of(cx: &SimplicialComplex) -> TriangleMesh {
        let f = (0..cx.count(2)).map(|i| {
            let s = cx.simplex(2, i);
            [s[0], s[1], s[2]]
        });
        TriangleMesh::new(cx.count(0), f.collect()).expect("mesh")
    }

    /// The clean path equals the rank computation on closed, open, non-orientable, inconsistently
    /// oriented and multi-component meshes with holes.
    #[test]
    fn clean_homology_matches_the_ranks() {
        let mut meshes: Vec<TriangleMesh> = vec![
            surfaces::torus(1.0, 0.4, 12, 9).expect("torus").0,
            surfaces::icosphere(2).0,
            surfaces::grid(5, 4).0,
            surfaces::disk(4).0,
            mesh_of(&complexes::klein_bottle(6, 5).expect("klein")),
            mesh_of(&complexes::projective_plane(1)),
            mesh_of(&complexes::torus(5, 4).expect("torus")),
        ];
        let mut r = XorShift64::new(3);
        for k in 0..meshes.len() {
            for _ in 0..6 {
                let m = &meshes[k];
                // drop faces, flip some orientations, add a far copy and unreferenced vertices
                let n = m.n_vertices() as u32;
                let mut f: Vec<[u32; 3]> = Vec::new();
                for &[a, b, c] in m.faces() {
                    match r.next_u64() % 10 {
                        0 => {}
                        1 | 2 => f.push([a, c, b]),
                        _ => f.push([a, b, c]),
                    }
                }
                if r.next_u64() % 2 == 0 {
                    f.extend(m.faces().iter().map(|t| t.map(|v| v + n + 2)));
                }
                meshes.push(TriangleMesh::new(2 * n as usize + 4, f).expect("mesh"));
            }
        }
        for m in &meshes {
            let unref = m.vertex_flags().referenced.iter().filter(|&&x| !x).count();
            let (_, count) = vertex_components(m);
            let clean = homology_clean(m, unref, count, true, None).expect("clean");
            assert_eq!(clean, homology(m, unref), "{} faces", m.n_faces());
            let info = crate::diagnostics::diagnose(m, None);
            assert_eq!((info.betti, info.euler_characteristic), clean, "{} faces", m.n_faces());
        }
    }
}
