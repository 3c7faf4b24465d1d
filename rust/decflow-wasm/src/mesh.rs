//! Mesh data crossing the boundary: positions as Float64Array (xyz), faces as Uint32Array.

use wasm_bindgen::prelude::*;

#[wasm_bindgen]
pub struct MeshData {
    positions: Vec<f64>,
    faces: Vec<u32>,
}

#[wasm_bindgen]
impl MeshData {
    /// Vertex positions, xyz interleaved.
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Vec<f64> {
        self.positions.clone()
    }
    /// Triangles, three vertex indices each.
    #[wasm_bindgen(getter)]
    pub fn faces(&self) -> Vec<u32> {
        self.faces.clone()
    }
    #[wasm_bindgen(getter, js_name = vertexCount)]
    pub fn vertex_count(&self) -> usize {
        self.positions.len() / 3
    }
    #[wasm_bindgen(getter, js_name = faceCount)]
    pub fn face_count(&self) -> usize {
        self.faces.len() / 3
    }
}

impl MeshData {
    pub fn from_parts(positions: &[[f64; 3]], faces: &[[u32; 3]]) -> Self {
        MeshData {
            positions: positions.iter().flatten().copied().collect(),
            faces: faces.iter().flatten().copied().collect(),
        }
    }
}

/// A unit icosphere with `level` subdivisions (level 0 = icosahedron), faces outward CCW.
#[wasm_bindgen]
pub fn icosphere(level: u32) -> Result<MeshData, JsError> {
    if level > 8 {
        return Err(JsError::new("icosphere level must be at most 8 (655362 vertices)"));
    }
    let (p, f) = decflow_kernels::shapes::icosphere(level);
    Ok(MeshData::from_parts(&p, &f))
}

/// A torus of revolution (centre radius `big_r`, tube radius `r`, `nu` × `nv` quads split in two).
#[wasm_bindgen(js_name = torusMesh)]
pub fn torus_mesh(big_r: f64, r: f64, nu: usize, nv: usize) -> Result<MeshData, JsError> {
    if nu.saturating_mul(nv) > 4_000_000 {
        return Err(JsError::new("torusMesh: at most 4M vertices"));
    }
    let (mesh, p) = decflow_kernels::dec::generate::surfaces::torus(big_r, r, nu, nv)
        .ok_or_else(|| JsError::new("torusMesh: need 0 < r < R and nu, nv ≥ 3"))?;
    Ok(MeshData::from_parts(&p, mesh.faces()))
}
