//! Triangle-mesh *connectivity* (the topological half of the DEC split, [conv §1]).
//!
//! A [`TriangleMesh`] holds a vertex count and faces `[i, j, k]` (0-based, file
//! order) — no positions: metric functions take `positions: &[[f64; 3]]` separately.
//!
//! **Edge numbering** ([conv §3], identical to the DDG fixtures and geometry-central):
//! walk the faces in order and, inside face (i, j, k), the halfedges i→j, j→k, k→i.
//! An edge gets the next index the first time its unordered pair appears; its
//! orientation `edges[e] = [tail, head]` is that first halfedge.
//! `face_edges[f][n] = (e, s)` for the n-th halfedge of f, with s = +1 when the halfedge
//! runs tail→head of `edges[e]`, −1 otherwise.
//!
//! Derived incidences (vertex→faces, edge→faces, vertex→edges) are computed on the
//! first request and cached (`OnceCell`).
//!
//! Faces with a repeated vertex index (e.g. `[a, a, b]`) are *kept* (diagnostics
//! reports them as degenerate); the pair (a, a) becomes a self-loop edge whose d₀
//! row is zero, so d₁·d₀ = 0 still holds exactly.

use decflow_core::{Coded, ErrorCode};
use std::cell::OnceCell;
use std::fmt;

/// Why a face list was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MeshError {
    /// Face `face` uses vertex `vertex` ≥ `n_vertices`.
    VertexOutOfRange { face: usize, vertex: u32, n_vertices: usize },
    /// More than u32::MAX − 1 vertices or edges.
    TooLarge,
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshError::VertexOutOfRange { face, vertex, n_vertices } => {
                write!(f, "face {face} uses vertex {vertex} but the mesh has {n_vertices} vertices")
            }
            MeshError::TooLarge => write!(f, "mesh too large for 32-bit indices"),
        }
    }
}

impl std::error::Error for MeshError {}

impl Coded for MeshError {
    fn code(&self) -> ErrorCode {
        ErrorCode::BadMesh
    }
}

/// Per-vertex flags of a mesh that the flows need: which vertices are in a face, which are on the
/// boundary (on an edge with exactly one face, loops excluded).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexFlags {
    /// `referenced[v]`: v is in at least one face.
    pub referenced: Vec<bool>,
    /// `boundary[v]`: v is on an edge with exactly one face.
    pub boundary: Vec<bool>,
    /// Some edge has exactly one face.
    pub has_boundary: bool,
}

/// Compressed adjacency lists: `items[ptr[i]..ptr[i+1]]` belong to element i.
#[derive(Clone, Debug, Default)]
pub struct Adjacency {
    ptr: Vec<usize>,
    items: Vec<u32>,
}

impl Adjacency {
    fn build(n: usize, pairs: impl Iterator<Item = (u32, u32)> + Clone) -> Self {
        let mut ptr = vec![0usize; n + 1];
        for (a, _) in pairs.clone() {
            ptr[a as usize + 1] += 1;
        }
        for i in 0..n {
            ptr[i + 1] += ptr[i];
        }
        let mut fill = ptr.clone();
        let mut items = vec![0u32; ptr[n]];
        for (a, b) in pairs {
            items[fill[a as usize]] = b;
            fill[a as usize] += 1;
        }
        Adjacency { ptr, items }
    }
    /// Items adjacent to element `i` (increasing order of the source list).
    pub fn get(&self, i: usize) -> &[u32] {
        &self.items[self.ptr[i]..self.ptr[i + 1]]
    }
    /// Number of items adjacent to element `i`.
    pub fn count(&self, i: usize) -> usize {
        self.ptr[i + 1] - self.ptr[i]
    }
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.ptr.len() - 1
    }
    /// True when there are no elements.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Triangle-mesh connectivity with DDG edge numbering (module docs).
#[derive(Clone, Debug)]
pub struct TriangleMesh {
    n_vertices: usize,
    faces: Vec<[u32; 3]>,
    edges: Vec<[u32; 2]>,
    face_edges: Vec<[(u32, i8); 3]>,
    vertex_faces: OnceCell<Adjacency>,
    edge_faces: OnceCell<Adjacency>,
    vertex_edges: OnceCell<Adjacency>,
}

impl TriangleMesh {
    /// Builds the connectivity; numbers the edges ([conv §3]). Linear expected time.
    ///
    /// Errors: [`MeshError::VertexOutOfRange`], [`MeshError::TooLarge`].
    pub fn new(n_vertices: usize, faces: Vec<[u32; 3]>) -> Result<Self, MeshError> {
        if n_vertices >= u32::MAX as usize || faces.len() >= (u32::MAX as usize) / 3 {
            return Err(MeshError::TooLarge);
        }
        for (fi, f) in faces.iter().enumerate() {
            if let Some(&v) = f.iter().find(|&&v| v as usize >= n_vertices) {
                return Err(MeshError::VertexOutOfRange { face: fi, vertex: v, n_vertices });
            }
        }
        let (edges, face_edges) = number_edges(n_vertices, &faces);
        Ok(TriangleMesh {
            n_vertices,
            faces,
            edges,
            face_edges,
            vertex_faces: OnceCell::new(),
            edge_faces: OnceCell::new(),
            vertex_edges: OnceCell::new(),
        })
    }

    /// Number of vertices (including unreferenced ones).
    pub fn n_vertices(&self) -> usize {
        self.n_vertices
    }
    /// Number of edges.
    pub fn n_edges(&self) -> usize {
        self.edges.len()
    }
    /// Number of faces.
    pub fn n_faces(&self) -> usize {
        self.faces.len()
    }
    /// Faces `[i, j, k]`, in input order.
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }
    /// `edges[e] = [tail, head]` ([conv §3]).
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }
    /// `face_edges[f] = [(e, s); 3]` for halfedges i→j, j→k, k→i ([conv §3]).
    pub fn face_edges(&self) -> &[[(u32, i8); 3]] {
        &self.face_edges
    }
    /// Index of the edge joining `a` and `b` (either order), by scanning the faces
    /// around `a` (uses the cached incidences).
    pub fn edge_between(&self, a: u32, b: u32) -> Option<usize> {
        if a as usize >= self.n_vertices || b as usize >= self.n_vertices {
            return None;
        }
        self.vertex_edges(a as usize).iter().map(|&e| e as usize).find(|&e| {
            let [t, h] = self.edges[e];
            (t == a && h == b) || (t == b && h == a)
        })
    }

    /// True when some face repeats a vertex index (its incidence lists are deduplicated).
    fn has_repeats(&self) -> bool {
        self.faces.iter().any(|f| f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
    }
    /// The faces of every vertex (each once, increasing), built on the first request; each
    /// incidence list is built on its own, so asking for the edges' faces does not build this one.
    pub fn vertex_face_lists(&self) -> &Adjacency {
        self.vertex_faces.get_or_init(|| {
            let vf = self.faces.iter().enumerate().flat_map(|(fi, f)| f.iter().map(move |&v| (v, fi as u32)));
            let mut a = Adjacency::build(self.n_vertices, vf);
            // a face listing the same vertex twice (repeated vertex) appears once
            if self.has_repeats() {
                dedup_lists(&mut a);
            }
            a
        })
    }
    /// The faces of every edge (each once, increasing), built on the first request.
    pub fn edge_face_lists(&self) -> &Adjacency {
        self.edge_faces.get_or_init(|| {
            let ef =
                self.face_edges.iter().enumerate().flat_map(|(fi, fe)| fe.iter().map(move |&(e, _)| (e, fi as u32)));
            let mut a = Adjacency::build(self.edges.len(), ef);
            // a face listing the same edge twice (repeated vertex) appears once
            if self.has_repeats() {
                dedup_lists(&mut a);
            }
            a
        })
    }
    /// Faces containing vertex `v` (each once, increasing). Cached.
    pub fn vertex_faces(&self, v: usize) -> &[u32] {
        self.vertex_face_lists().get(v)
    }
    /// Faces containing edge `e` (each once, increasing). Cached.
    pub fn edge_faces(&self, e: usize) -> &[u32] {
        self.edge_face_lists().get(e)
    }
    /// Edges incident to vertex `v` (increasing). Cached.
    pub fn vertex_edges(&self, v: usize) -> &[u32] {
        self.vertex_edges
            .get_or_init(|| {
                let ve = self.edges.iter().enumerate().flat_map(|(ei, &[t, h])| {
                    let second = if t != h { Some((h, ei as u32)) } else { None };
                    std::iter::once((t, ei as u32)).chain(second)
                });
                Adjacency::build(self.n_vertices, ve)
            })
            .get(v)
    }
    /// Number of faces containing each edge.
    pub fn edge_face_counts(&self) -> Vec<usize> {
        (0..self.n_edges()).map(|e| self.edge_faces(e).len()).collect()
    }

    /// Referenced and boundary vertices ([`VertexFlags`]).
    pub fn vertex_flags(&self) -> VertexFlags {
        let n = self.n_vertices();
        let mut referenced = vec![false; n];
        for f in self.faces() {
            for &v in f {
                referenced[v as usize] = true;
            }
        }
        let mut boundary = vec![false; n];
        let mut has_boundary = false;
        for (e, &[a, b]) in self.edges().iter().enumerate() {
            if a != b && self.edge_faces(e).len() == 1 {
                boundary[a as usize] = true;
                boundary[b as usize] = true;
                has_boundary = true;
            }
        }
        VertexFlags { referenced, boundary, has_boundary }
    }
}

/// The edge numbering of [conv §3] without hashing: the halfedges are bucketed by their smaller
/// vertex (in halfedge order), so the first slot of a bucket holding the other vertex is the first
/// appearance of the edge; buckets hold about six slots.
#[allow(clippy::type_complexity)]
fn number_edges(n_vertices: usize, faces: &[[u32; 3]]) -> (Vec<[u32; 2]>, Vec<[(u32, i8); 3]>) {
    const UNSET: u32 = u32::MAX;
    let mut ptr = vec![0u32; n_vertices + 1];
    for f in faces {
        for n in 0..3 {
            ptr[f[n].min(f[(n + 1) % 3]) as usize + 1] += 1;
        }
    }
    for i in 0..n_vertices {
        ptr[i + 1] += ptr[i];
    }
    let mut fill = ptr.clone();
    let mut other = vec![0u32; 3 * faces.len()];
    for f in faces {
        for n in 0..3 {
            let (a, b) = (f[n], f[(n + 1) % 3]);
            let slot = &mut fill[a.min(b) as usize];
            other[*slot as usize] = a.max(b);
            *slot += 1;
        }
    }
    drop(fill);
    let mut id = vec![UNSET; other.len()];
    let mut edges: Vec<[u32; 2]> = Vec::with_capacity(faces.len() * 3 / 2 + 1);
    let mut face_edges = Vec::with_capacity(faces.len());
    for f in faces {
        let mut fe = [(0u32, 1i8); 3];
        for (n, slot) in fe.iter_mut().enumerate() {
            let (a, b) = (f[n], f[(n + 1) % 3]);
            let (lo, hi) = (a.min(b) as usize, a.max(b));
            let bucket = ptr[lo] as usize..ptr[lo + 1] as usize;
            // the bucket holds this halfedge, so the search always succeeds
            let k = bucket.start + other[bucket].iter().position(|&x| x == hi).unwrap_or(0);
            if id[k] == UNSET {
                id[k] = edges.len() as u32;
                edges.push([a, b]);
            }
            let e = id[k];
            *slot = (e, if edges[e as usize][0] == a { 1 } else { -1 });
        }
        face_edges.push(fe);
    }
    (edges, face_edges)
}

fn dedup_lists(a: &mut Adjacency) {
    let mut ptr = vec![0usize; a.ptr.len()];
    let mut items = Vec::with_capacity(a.items.len());
    for i in 0..a.len() {
        let start = items.len();
        for &x in a.get(i) {
            if !items[start..].contains(&x) {
                items.push(x);
            }
        }
        ptr[i + 1] = items.len();
    }
    a.ptr = ptr;
    a.items = items;
}
