//! Meshes across the boundary: from OBJ text or bytes, their diagnostics (the kernels'
//! `MeshReport`), back to OBJ text. The JSON is the kernels' serde output (the CLI's `info` keys).
//! The operators as triplets and the abstract simplicial complexes are the full kernels' alone
//! (`decflow-wasm`, its `ops` module).

use crate::error::{coded, invalid, triples};
use decflow_kernels::dec::diagnostics::report::{MeshReport, SourceInfo};
use decflow_kernels::dec::obj::TexCoords;
use decflow_kernels::dec::{obj, TriangleMesh};
use wasm_bindgen::prelude::*;

/// A triangle mesh: connectivity plus positions, as read from an OBJ file, and its texture
/// coordinates when the file has them.
#[wasm_bindgen]
pub struct Mesh {
    mesh: TriangleMesh,
    positions: Vec<[f64; 3]>,
    source: SourceInfo,
    tex: Option<TexCoords>,
}

/// Zeroed bytes in WASM memory for JS to fill in place (a file read straight into them, at
/// [`ObjBuffer::ptr`]) before [`Mesh::from_obj_buffer`]: the file is not copied into WASM memory
/// from a JS buffer of its own.
#[wasm_bindgen]
pub struct ObjBuffer {
    bytes: Vec<u8>,
}

#[wasm_bindgen]
impl ObjBuffer {
    /// `len` zero bytes.
    #[wasm_bindgen(constructor)]
    pub fn new(len: usize) -> ObjBuffer {
        ObjBuffer { bytes: vec![0; len] }
    }

    /// Where the bytes start in WASM memory (a byte offset into its buffer).
    #[wasm_bindgen(getter)]
    pub fn ptr(&self) -> usize {
        self.bytes.as_ptr() as usize
    }
}

#[wasm_bindgen]
impl Mesh {
    /// Parse OBJ bytes (a file's contents). Throws `OBJ line N: …` (code `bad-obj`) on malformed input.
    /// Builds the connectivity too; the diagnostics wait for [`Mesh::info_json`]. The bytes are
    /// taken (the copy in WASM memory) and freed once read, so that the connectivity's buffers
    /// reuse that memory instead of growing it.
    #[wasm_bindgen(js_name = fromObjBytes)]
    pub fn from_obj_bytes(bytes: Vec<u8>) -> Result<Mesh, JsValue> {
        let data = obj::read_obj(&bytes).map_err(coded)?;
        drop(bytes);
        let source = SourceInfo::from_obj(&data);
        let (mesh, positions, tex) = data.into_mesh().map_err(coded)?;
        Ok(Mesh { mesh, positions, source, tex })
    }

    /// [`Mesh::from_obj_bytes`] on the bytes of an [`ObjBuffer`] (taken: the buffer is used up).
    #[wasm_bindgen(js_name = fromObjBuffer)]
    pub fn from_obj_buffer(buffer: ObjBuffer) -> Result<Mesh, JsValue> {
        Mesh::from_obj_bytes(buffer.bytes)
    }

    /// A mesh from flat positions (xyz) and triangles.
    #[wasm_bindgen(js_name = fromArrays)]
    pub fn from_arrays(positions: &[f64], faces: &[u32]) -> Result<Mesh, JsValue> {
        let (p, f) = triples(positions, faces)?;
        let source = SourceInfo { polygons: f.len(), ..Default::default() };
        let mesh = TriangleMesh::new(p.len(), f).map_err(coded)?;
        Ok(Mesh { mesh, positions: p, source, tex: None })
    }

    /// The cheap part of [`Mesh::info_json`], as JSON: `vertices`, `edges`, `faces`,
    /// `v_minus_e_plus_f` (all vertices counted: `info`'s `euler_characteristic` excludes
    /// unreferenced vertices and merges duplicate faces), `polygons`, `warnings`,
    /// `warning_examples` and `uv` when the file has `vt` lines — what a page can show at once,
    /// before the diagnostics finish.
    #[wasm_bindgen(js_name = quickInfo)]
    pub fn quick_info(&self) -> String {
        #[derive(serde::Serialize)]
        struct Quick<'a> {
            vertices: usize,
            edges: usize,
            faces: usize,
            v_minus_e_plus_f: i64,
            #[serde(flatten)]
            source: &'a SourceInfo,
        }
        let m = &self.mesh;
        let chi = m.n_vertices() as i64 - m.n_edges() as i64 + m.n_faces() as i64;
        let q = Quick {
            vertices: m.n_vertices(),
            edges: m.n_edges(),
            faces: m.n_faces(),
            v_minus_e_plus_f: chi,
            source: &self.source,
        };
        serde_json::to_string(&q).expect("reports serialise")
    }

    /// Positions as 32-bit floats, xyz interleaved (for a GPU buffer; `positions` is exact).
    #[wasm_bindgen(getter, js_name = positionsF32)]
    pub fn positions_f32(&self) -> Vec<f32> {
        self.positions.iter().flatten().map(|&x| x as f32).collect()
    }

    /// True when the file's texture coordinates were kept (every face corner has a valid `vt`).
    #[wasm_bindgen(getter, js_name = hasUvs)]
    pub fn has_uvs(&self) -> bool {
        self.tex.is_some()
    }
    /// One (u, v) per vertex, interleaved, when every corner of each vertex has the same (u, v);
    /// `undefined` without texture coordinates or when the texture has seams (then use `cornerUvs`).
    #[wasm_bindgen(getter)]
    pub fn uvs(&self) -> Option<Vec<f64>> {
        let t = self.tex.as_ref()?;
        let per = t.per_vertex(self.mesh.n_vertices(), self.mesh.faces()).ok()?;
        Some(per.into_iter().flatten().collect())
    }
    /// (u, v) of each triangle corner, 6 numbers a triangle (`undefined` without texture coordinates).
    #[wasm_bindgen(getter, js_name = cornerUvs)]
    pub fn corner_uvs(&self) -> Option<Vec<f64>> {
        self.tex.as_ref().map(TexCoords::corner_values)
    }
    /// The file's `vt` list, (u, v) interleaved (`undefined` without texture coordinates).
    #[wasm_bindgen(getter)]
    pub fn texcoords(&self) -> Option<Vec<f64>> {
        self.tex.as_ref().map(|t| t.uvs.iter().flatten().copied().collect())
    }
    /// Per triangle, the `texcoords` index of each corner, 3 a triangle (`undefined` without them).
    #[wasm_bindgen(getter, js_name = texcoordCorners)]
    pub fn texcoord_corners(&self) -> Option<Vec<u32>> {
        self.tex.as_ref().map(|t| t.corners.iter().flatten().copied().collect())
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

    /// Topology and diagnostics as JSON (the kernels' `MeshReport`): counts, χ, components,
    /// boundary loops, Betti numbers, genus, manifold, problems with their indices, OBJ warnings.
    #[wasm_bindgen(js_name = infoJson)]
    pub fn info_json(&self) -> String {
        let r = MeshReport::new(&self.mesh, &self.positions, self.source.clone());
        serde_json::to_string(&r).expect("reports serialise")
    }

    /// Write as OBJ text at full precision (with the texture coordinates, when kept).
    #[wasm_bindgen(js_name = toObj)]
    pub fn to_obj(&self) -> String {
        obj::write_obj_textured(&self.positions, self.mesh.faces(), self.tex.as_ref())
    }
}

impl Mesh {
    /// The connectivity, for the classes that run flows on a mesh (`RaceFlow`) and the full
    /// kernels' operator exports (`decflow-wasm`).
    pub fn triangle_mesh(&self) -> &TriangleMesh {
        &self.mesh
    }

    /// The vertex positions (for the full kernels' operator exports).
    pub fn vertex_positions(&self) -> &[[f64; 3]] {
        &self.positions
    }
}

/// An OBJ file parsed without building the connectivity: flat typed arrays for a Worker to post
/// (transferable) and the reader's counts. `Mesh.fromArrays(positions, faces)` builds the mesh.
#[wasm_bindgen]
pub struct ParsedObj {
    data: obj::ObjData,
}

/// Parse OBJ bytes into [`ParsedObj`] (the reader only: no edges, no diagnostics). Throws like
/// `Mesh.fromObjBytes`.
#[wasm_bindgen(js_name = parseObj)]
pub fn parse_obj(bytes: &[u8]) -> Result<ParsedObj, JsValue> {
    Ok(ParsedObj { data: obj::read_obj(bytes).map_err(coded)? })
}

#[wasm_bindgen]
impl ParsedObj {
    /// xyz interleaved.
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Vec<f64> {
        self.data.positions.iter().flatten().copied().collect()
    }
    /// Triangles after fan triangulation, three indices each.
    #[wasm_bindgen(getter)]
    pub fn faces(&self) -> Vec<u32> {
        self.data.faces.iter().flatten().copied().collect()
    }
    #[wasm_bindgen(getter, js_name = vertexCount)]
    pub fn vertex_count(&self) -> usize {
        self.data.positions.len()
    }
    #[wasm_bindgen(getter, js_name = faceCount)]
    pub fn face_count(&self) -> usize {
        self.data.faces.len()
    }
    /// `polygons`, `warnings`, `warning_examples` and `uv` (as in `Mesh.quickInfo`), JSON.
    #[wasm_bindgen(js_name = sourceJson)]
    pub fn source_json(&self) -> String {
        serde_json::to_string(&SourceInfo::from_obj(&self.data)).expect("reports serialise")
    }
    /// The `vt` list, (u, v) interleaved, when kept (`undefined` otherwise).
    #[wasm_bindgen(getter)]
    pub fn texcoords(&self) -> Option<Vec<f64>> {
        self.data.texcoords.as_ref().map(|t| t.uvs.iter().flatten().copied().collect())
    }
    /// The `texcoords` index of each triangle corner, when kept.
    #[wasm_bindgen(getter, js_name = texcoordCorners)]
    pub fn texcoord_corners(&self) -> Option<Vec<u32>> {
        self.data.texcoords.as_ref().map(|t| t.corners.iter().flatten().copied().collect())
    }
}

/// OBJ text at full precision from flat positions (xyz) and triangles, with texture coordinates
/// when both `texcoords` ((u, v) interleaved) and `corners` (3 `texcoords` indices a triangle) are
/// given — what `Mesh.texcoords` / `Mesh.texcoordCorners` return, so a flow's output keeps the
/// input's uvs bit for bit.
#[wasm_bindgen(js_name = objText)]
pub fn obj_text(
    positions: &[f64],
    faces: &[u32],
    texcoords: Option<Vec<f64>>,
    corners: Option<Vec<u32>>,
) -> Result<String, JsValue> {
    let (p, f) = triples(positions, faces)?;
    let tex = match (texcoords, corners) {
        (Some(uv), Some(c)) => {
            if uv.len() % 2 != 0 || c.len() != faces.len() || c.iter().any(|&k| k as usize >= uv.len() / 2) {
                return Err(invalid("texcoords must be (u, v) pairs and corners 3 valid indices a triangle"));
            }
            Some(TexCoords {
                uvs: uv.chunks_exact(2).map(|x| [x[0], x[1]]).collect(),
                corners: c.chunks_exact(3).map(|x| [x[0], x[1], x[2]]).collect(),
            })
        }
        _ => None,
    };
    Ok(obj::write_obj_textured(&p, &f, tex.as_ref()))
}
