//! The DEC operators of a mesh and the abstract simplicial complexes across the boundary: the
//! full kernels' part of the DEC core, left out of the Surfaces lab's module
//! (`decflow-wasm-surfaces`, docs/building.md#build-surfaces). Operators as JSON or typed-array
//! triplets, complexes as their counts and Betti numbers; the JSON is the kernels' serde output
//! (the CLI's `ops` and `complex` keys).

use decflow_kernels::core::NamedChoice;
use decflow_kernels::dec::geometry::{DualArea, MeshGeometry};
use decflow_kernels::dec::operators::export::{operator_by_name, operators_report, triplets};
use decflow_kernels::dec::operators::laplacian::LaplacianKind;
use decflow_kernels::dec::SimplicialComplex;
use decflow_wasm_base::{coded, invalid, js_error};
use decflow_wasm_mesh::Mesh;
use wasm_bindgen::prelude::*;

/// The DEC operators of `mesh` as JSON: `edges`, `hodge0`, `hodge1`, `hodge2` (diagonals), `d0`, `d1` and the
/// PSD `laplacian` of kind `laplacian` (default cotan), triplets `[row, col, value]` in
/// row-major order. `dual` (a `dual_area` name, default barycentric) picks ⋆0.
#[wasm_bindgen(js_name = meshOperatorsJson)]
pub fn mesh_operators_json(mesh: &Mesh, dual: &str, laplacian: Option<String>) -> Result<String, JsValue> {
    let dual =
        if dual.is_empty() { DualArea::default() } else { DualArea::from_name_or_message(dual).map_err(invalid)? };
    let kind = match laplacian.as_deref() {
        None | Some("") => LaplacianKind::default(),
        Some(k) => LaplacianKind::from_name_or_message(k).map_err(invalid)?,
    };
    let r = operators_report(mesh.triangle_mesh(), mesh.vertex_positions(), dual, kind).map_err(|e| js_error(&e))?;
    Ok(serde_json::to_string(&r).expect("reports serialise"))
}

/// One operator of `mesh` as typed-array triplets (row-major): a `mesh_operator` name (`d0`, `d1`,
/// `hodge0`…, `hodge0_inv`…, `laplacian` (cotan), `umbrella`, `scale_umbrella`) or
/// `laplacian:KIND` for any Laplacian kind (`laplacian:intrinsic-delaunay`).
#[wasm_bindgen(js_name = meshOperator)]
pub fn mesh_operator(mesh: &Mesh, name: &str) -> Result<Triplets, JsValue> {
    let g = MeshGeometry::new(mesh.triangle_mesh(), mesh.vertex_positions()).map_err(coded)?;
    let mat = operator_by_name(&g, name).map_err(|e| js_error(&e))?;
    let t = triplets(&mat);
    Ok(Triplets {
        nrows: mat.nrows(),
        ncols: mat.ncols(),
        rows: t.iter().map(|x| x.0 as u32).collect(),
        cols: t.iter().map(|x| x.1 as u32).collect(),
        values: t.iter().map(|x| x.2).collect(),
    })
}

/// An abstract simplicial complex of dimension ≤ 3 from its maximal simplices, given flat:
/// `sizes[i]` vertices each, concatenated in `vertices`. Returns JSON `dimension`, `f_vector`,
/// `euler_characteristic`, `betti`.
#[wasm_bindgen(js_name = complexJson)]
pub fn complex_json(sizes: &[u32], vertices: &[u32]) -> Result<String, JsValue> {
    let cx = SimplicialComplex::from_flat(sizes, vertices).map_err(|e| js_error(&e))?;
    Ok(serde_json::to_string(&cx.report()).expect("reports serialise"))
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
