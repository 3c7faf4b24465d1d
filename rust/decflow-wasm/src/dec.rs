//! The DEC core across the boundary: meshes from OBJ text or bytes, their diagnostics as JSON,
//! operators as triplet arrays, abstract simplicial complexes and their Betti numbers.
//! JSON keys here are the CLI's fixed keys (`decflow info`, `decflow ops`, `decflow complex`).

use decflow_kernels::dec::diagnostics::{diagnose, MeshInfo};
use decflow_kernels::dec::operators::{exterior, hodge, laplacian};
use decflow_kernels::dec::{obj, SimplicialComplex, TriangleMesh};
use nalgebra_sparse::CscMatrix;
use serde_json::{json, Value};
use wasm_bindgen::prelude::*;

fn err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// A triangle mesh: connectivity plus positions, as read from an OBJ file.
#[wasm_bindgen]
pub struct Mesh {
    mesh: TriangleMesh,
    positions: Vec<[f64; 3]>,
    polygons: usize,
    warnings: Vec<(usize, String)>,
    warning_count: usize,
}

fn triplets_json(m: &CscMatrix<f64>) -> Value {
    let mut out: Vec<(usize, usize, f64)> = m.triplet_iter().map(|(i, j, v)| (i, j, *v)).collect();
    out.sort_by_key(|&(i, j, _)| (i, j));
    Value::Array(out.into_iter().map(|(i, j, v)| json!([i, j, v])).collect())
}

fn problems(info: &MeshInfo, mesh: &TriangleMesh) -> Vec<Value> {
    let mut p = Vec::new();
    let edge_verts = |es: &[u32]| -> Vec<u32> {
        let mut v: Vec<u32> = es.iter().flat_map(|&e| mesh.edges()[e as usize]).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let edge_faces = |es: &[u32]| -> Vec<u32> {
        let mut f: Vec<u32> = es.iter().flat_map(|&e| mesh.edge_faces(e as usize).to_vec()).collect();
        f.sort_unstable();
        f.dedup();
        f
    };
    if !info.unreferenced_vertices.is_empty() {
        p.push(json!({"kind": "unreferenced_vertices", "count": info.unreferenced_vertices.len(),
            "vertices": info.unreferenced_vertices}));
    }
    if !info.non_manifold_edges.is_empty() {
        p.push(json!({"kind": "non_manifold_edges", "count": info.non_manifold_edges.len(),
            "edges": info.non_manifold_edges, "vertices": edge_verts(&info.non_manifold_edges),
            "faces": edge_faces(&info.non_manifold_edges)}));
    }
    if !info.non_manifold_vertices.is_empty() {
        p.push(json!({"kind": "non_manifold_vertices", "count": info.non_manifold_vertices.len(),
            "vertices": info.non_manifold_vertices}));
    }
    if !info.inconsistent_edges.is_empty() {
        p.push(json!({"kind": "inconsistent_orientation", "count": info.inconsistent_edges.len(),
            "edges": info.inconsistent_edges, "vertices": edge_verts(&info.inconsistent_edges),
            "faces": edge_faces(&info.inconsistent_edges)}));
    }
    if !info.degenerate_faces.is_empty() {
        p.push(json!({"kind": "degenerate_faces", "count": info.degenerate_faces.len(),
            "faces": info.degenerate_faces}));
    }
    if !info.duplicate_faces.is_empty() {
        let pairs: Vec<Value> = info.duplicate_faces.iter().map(|&(f, g)| json!([f, g])).collect();
        let mut faces: Vec<u32> = info.duplicate_faces.iter().flat_map(|&(f, g)| [f, g]).collect();
        faces.sort_unstable();
        faces.dedup();
        p.push(json!({"kind": "duplicate_faces", "count": pairs.len(), "pairs": pairs, "faces": faces}));
    }
    p
}

#[wasm_bindgen]
impl Mesh {
    /// Parse OBJ bytes (a file's contents). Throws `OBJ line N: …` on malformed input.
    #[wasm_bindgen(js_name = fromObjBytes)]
    pub fn from_obj_bytes(bytes: &[u8]) -> Result<Mesh, JsError> {
        let data = obj::read_obj(bytes).map_err(err)?;
        let (mesh, positions) = data.to_mesh().map_err(err)?;
        Ok(Mesh {
            mesh,
            positions,
            polygons: data.polygon_count,
            warnings: data.warnings.iter().map(|w| (w.line, w.message.clone())).collect(),
            warning_count: data.warning_count,
        })
    }

    /// A mesh from flat positions (xyz) and triangles.
    #[wasm_bindgen(js_name = fromArrays)]
    pub fn from_arrays(positions: &[f64], faces: &[u32]) -> Result<Mesh, JsError> {
        if positions.len() % 3 != 0 || faces.len() % 3 != 0 {
            return Err(JsError::new("positions and faces must come in triples"));
        }
        let p: Vec<[f64; 3]> = positions.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let f: Vec<[u32; 3]> = faces.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let n = f.len();
        let mesh = TriangleMesh::new(p.len(), f).map_err(err)?;
        Ok(Mesh { mesh, positions: p, polygons: n, warnings: vec![], warning_count: 0 })
    }

    #[wasm_bindgen(getter, js_name = vertexCount)]
    pub fn vertex_count(&self) -> usize {
        self.mesh.n_vertices()
    }
    #[wasm_bindgen(getter, js_name = edgeCount)]
    pub fn edge_count(&self) -> usize {
        self.mesh.n_edges()
    }
    #[wasm_bindgen(getter, js_name = faceCount)]
    pub fn face_count(&self) -> usize {
        self.mesh.n_faces()
    }
    /// xyz interleaved.
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Vec<f64> {
        self.positions.iter().flatten().copied().collect()
    }
    /// Triangles (after fan triangulation of polygons), three indices each.
    #[wasm_bindgen(getter)]
    pub fn faces(&self) -> Vec<u32> {
        self.mesh.faces().iter().flatten().copied().collect()
    }
    /// Edges `[tail, head]` in the documented numbering (docs/conventions.md).
    #[wasm_bindgen(getter)]
    pub fn edges(&self) -> Vec<u32> {
        self.mesh.edges().iter().flatten().copied().collect()
    }

    /// Topology and diagnostics as JSON: `vertices`, `edges`, `faces`, `euler_characteristic`,
    /// `components`, `boundary_loops`, `betti`, `manifold`, `problems` (+ details).
    #[wasm_bindgen(js_name = infoJson)]
    pub fn info_json(&self) -> String {
        let info = diagnose(&self.mesh, Some(&self.positions));
        let loops: Vec<Value> =
            info.boundary_loops.iter().map(|l| json!({"vertices": l.vertices.len(), "closed": l.closed})).collect();
        json!({
            "vertices": info.n_vertices,
            "edges": info.n_edges,
            "faces": info.n_faces,
            "euler_characteristic": info.euler_characteristic,
            "components": info.components.len(),
            "boundary_loops": info.boundary_loops.len(),
            "betti": info.betti,
            "manifold": info.manifold,
            "problems": problems(&info, &self.mesh),
            "closed": info.closed,
            "consistently_oriented": info.consistently_oriented,
            "genus": info.genus,
            "polygons": self.polygons,
            "boundary_loop_sizes": loops,
            "boundary_touch_vertices": info.boundary_touch_vertices.len(),
            "component_genus": info.components.iter().map(|c| c.genus).collect::<Vec<_>>(),
            "warnings": self.warning_count,
            "warning_examples": self.warnings.iter().take(5).map(|(l, m)| json!({"line": l, "message": m})).collect::<Vec<_>>(),
        })
        .to_string()
    }

    /// DEC operators as JSON: `edges`, `hodge0`, `hodge1`, `hodge2` (diagonals), `d0`, `d1` and the
    /// PSD cotan `laplacian` (triplets `[row, col, value]`, row-major order). `dual` is
    /// `barycentric` or `circumcentric` (for ⋆0).
    #[wasm_bindgen(js_name = operatorsJson)]
    pub fn operators_json(&self, dual: &str) -> Result<String, JsError> {
        let kind = match dual {
            "" | "barycentric" => hodge::DualArea::Barycentric,
            "circumcentric" => hodge::DualArea::Circumcentric,
            other => return Err(JsError::new(&format!("unknown dual area '{other}' (barycentric or circumcentric)"))),
        };
        let (m, p) = (&self.mesh, &self.positions);
        Ok(json!({
            "edges": m.edges(),
            "hodge0": hodge::star0_diag(m, p, kind).map_err(err)?,
            "hodge1": hodge::star1_diag(m, p).map_err(err)?,
            "hodge2": hodge::star2_diag(m, p).map_err(err)?,
            "d0": triplets_json(&exterior::d0(m)),
            "d1": triplets_json(&exterior::d1(m)),
            "laplacian": triplets_json(&laplacian::cotan_laplacian(m, p).map_err(err)?),
        })
        .to_string())
    }

    /// One operator as typed-array triplets: `d0`, `d1`, `hodge0`, `hodge1`, `hodge2` (diagonal
    /// matrices), their inverses `hodge0_inv`… and `laplacian` (PSD cotan), `umbrella`,
    /// `scale_umbrella`. Row-major order.
    pub fn operator(&self, name: &str) -> Result<Triplets, JsError> {
        let (m, p) = (&self.mesh, &self.positions);
        let bary = hodge::DualArea::Barycentric;
        let mat = match name {
            "d0" => exterior::d0(m),
            "d1" => exterior::d1(m),
            "hodge0" => hodge::star0(m, p, bary).map_err(err)?,
            "hodge1" => hodge::star1(m, p).map_err(err)?,
            "hodge2" => hodge::star2(m, p).map_err(err)?,
            "hodge0_inv" => hodge::star0_inv(m, p, bary).map_err(err)?,
            "hodge1_inv" => hodge::star1_inv(m, p).map_err(err)?,
            "hodge2_inv" => hodge::star2_inv(m, p).map_err(err)?,
            "laplacian" => laplacian::cotan_laplacian(m, p).map_err(err)?,
            "umbrella" => laplacian::umbrella_laplacian(m),
            "scale_umbrella" => laplacian::scale_dependent_laplacian(m, p).map_err(err)?,
            other => return Err(JsError::new(&format!("unknown operator '{other}'"))),
        };
        let mut t: Vec<(usize, usize, f64)> = mat.triplet_iter().map(|(i, j, v)| (i, j, *v)).collect();
        t.sort_by_key(|&(i, j, _)| (i, j));
        Ok(Triplets {
            nrows: mat.nrows(),
            ncols: mat.ncols(),
            rows: t.iter().map(|x| x.0 as u32).collect(),
            cols: t.iter().map(|x| x.1 as u32).collect(),
            values: t.iter().map(|x| x.2).collect(),
        })
    }

    /// Write as OBJ text at full precision.
    #[wasm_bindgen(js_name = toObj)]
    pub fn to_obj(&self) -> String {
        obj::write_obj(&self.positions, self.mesh.faces())
    }
}

/// An abstract simplicial complex of dimension ≤ 3 from its maximal simplices, given flat:
/// `sizes[i]` vertices each, concatenated in `vertices`. Returns JSON `f_vector`,
/// `euler_characteristic`, `betti`.
#[wasm_bindgen(js_name = complexJson)]
pub fn complex_json(sizes: &[u32], vertices: &[u32]) -> Result<String, JsError> {
    let total: usize = sizes.iter().map(|&s| s as usize).sum();
    if total != vertices.len() {
        return Err(JsError::new(&format!("sizes add up to {total} but {} vertices were given", vertices.len())));
    }
    let mut simplices = Vec::with_capacity(sizes.len());
    let mut at = 0;
    for &s in sizes {
        simplices.push(vertices[at..at + s as usize].to_vec());
        at += s as usize;
    }
    let cx = SimplicialComplex::new(&simplices).map_err(err)?;
    Ok(json!({
        "dimension": cx.dim(),
        "f_vector": cx.f_vector(),
        "euler_characteristic": cx.euler_characteristic(),
        "betti": cx.betti_numbers(),
    })
    .to_string())
}

/// A sparse matrix as triplets (typed arrays).
#[wasm_bindgen]
pub struct Triplets {
    #[wasm_bindgen(readonly)]
    pub nrows: usize,
    #[wasm_bindgen(readonly)]
    pub ncols: usize,
    rows: Vec<u32>,
    cols: Vec<u32>,
    values: Vec<f64>,
}

#[wasm_bindgen]
impl Triplets {
    #[wasm_bindgen(getter)]
    pub fn rows(&self) -> Vec<u32> {
        self.rows.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn cols(&self) -> Vec<u32> {
        self.cols.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn values(&self) -> Vec<f64> {
        self.values.clone()
    }
}
