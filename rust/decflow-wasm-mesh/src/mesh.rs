//! Mesh data crossing the boundary (positions as Float64Array, faces as Uint32Array) and the
//! generated meshes.

use crate::error::invalid;
use decflow_kernels::core::NamedChoice;
use decflow_kernels::dec::generate::{examples, surfaces};
use decflow_kernels::dec::TriangleMesh;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
pub struct MeshData {
    positions: Vec<f64>,
    faces: Vec<u32>,
    uvs: Option<Vec<f64>>,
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
    /// Per-vertex texture coordinates (u, v) interleaved, for the examples with a natural
    /// parametrisation (`Shape::texture_coordinates` in the kernels: spherical angles on the
    /// sphere-based shapes, the revolution's (u, v) on the tori, periodic with period 1); undefined
    /// otherwise (the genus-2 plate, the plain generators).
    #[wasm_bindgen(getter)]
    pub fn uvs(&self) -> Option<Vec<f64>> {
        self.uvs.clone()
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
    fn from_mesh((mesh, p): (TriangleMesh, Vec<[f64; 3]>)) -> Self {
        MeshData {
            positions: p.iter().flatten().copied().collect(),
            faces: mesh.faces().iter().flatten().copied().collect(),
            uvs: None,
        }
    }
}

/// A unit icosphere with `level` subdivisions (level 0 = icosahedron), faces outward CCW.
#[wasm_bindgen]
pub fn icosphere(level: u32) -> Result<MeshData, JsValue> {
    if level > 8 {
        return Err(invalid("icosphere level must be at most 8 (655362 vertices)"));
    }
    Ok(MeshData::from_mesh(surfaces::icosphere(level)))
}

/// A torus of revolution (centre radius `big_r`, tube radius `r`, `nu` × `nv` quads split in two).
#[wasm_bindgen(js_name = torusMesh)]
pub fn torus_mesh(big_r: f64, r: f64, nu: usize, nv: usize) -> Result<MeshData, JsValue> {
    if nu.saturating_mul(nv) > 4_000_000 {
        return Err(invalid("torusMesh: at most 4M vertices"));
    }
    surfaces::torus(big_r, r, nu, nv)
        .map(MeshData::from_mesh)
        .ok_or_else(|| invalid("torusMesh: need 0 < r < R and nu, nv ≥ 3"))
}

/// The generated example surface `name` (a `surface_example` choice) at `resolution` (its default
/// resolution when omitted; clamped to 0..=7).
#[wasm_bindgen(js_name = exampleSurface)]
pub fn example_surface(name: &str, resolution: Option<u32>) -> Result<MeshData, JsValue> {
    let ex = examples::SurfaceExample::from_name_or_message(name).map_err(invalid)?;
    let (mesh, p, uv) = ex.generate_with_uv(resolution);
    let mut data = MeshData::from_mesh((mesh, p));
    data.uvs = uv.map(|uv| uv.iter().flatten().copied().collect());
    Ok(data)
}

/// The noisy benchmark sphere of `level` (icosphere, radial noise ±0.3h, seed 1), so reference
/// tools can time exactly the meshes decflow's benchmark uses.
#[wasm_bindgen(js_name = benchmarkSphere)]
pub fn benchmark_sphere(level: u32) -> Result<MeshData, JsValue> {
    if level > 8 {
        return Err(invalid("benchmarkSphere: level must be at most 8"));
    }
    Ok(MeshData::from_mesh(examples::benchmark_sphere(level)))
}
