//! The DEC lab across the boundary (`docs/dec.md#dec-wasm`): thin bindings over
//! `decflow_kernels::hodge::lab::DecLab` (canonical numbering) and `reports::MeshTools` (the mesh
//! numbering of OBJ files, for the CLI). Typed arrays in and out; results are the kernels' serde
//! reports as JSON; names are parsed by the kernels' named choices (`builtin_complex`,
//! `cochain_operator`, `dual_area`, `inner_product` in `choicesJson()`); errors are JS `Error`s
//! with the kernels' `code` (`decflow_wasm_base`).

use decflow_kernels::core::{KernelError, NamedChoice};
use decflow_kernels::dec::geometry::DualArea;
use decflow_kernels::dec::obj;
use decflow_kernels::hodge::lab::{CochainOp, DecLab};
use decflow_kernels::hodge::lab_input;
use decflow_kernels::hodge::reports::MeshTools;
use decflow_kernels::hodge::InnerProduct;
use decflow_wasm_base::{coded, invalid, js_error};
use serde::Serialize;
use wasm_bindgen::prelude::*;

fn kernel(e: KernelError) -> JsValue {
    js_error(&e)
}

fn to_json(v: &impl Serialize) -> Result<String, JsValue> {
    serde_json::to_string(v).map_err(|e| invalid(e.to_string()))
}

fn chain(c: &[i32]) -> Vec<i64> {
    c.iter().map(|&x| x as i64).collect()
}

/// The named choice `name` of kind `C`, its default when absent (`invalid-option` if unknown).
fn choice<C: NamedChoice>(name: Option<String>) -> Result<C, JsValue> {
    name.map_or(Ok(C::default_choice()), |s| C::from_name_or_message(&s).map_err(invalid))
}

/// A simplicial complex of dimension ≤ 3 for the DEC lab (canonical numbering and orientation).
#[wasm_bindgen]
pub struct DecComplex {
    lab: DecLab,
}

#[wasm_bindgen]
impl DecComplex {
    /// From `{"simplices": [...], "vertices": [...]}`; errors (`bad-complex`) name the key and index.
    #[wasm_bindgen(js_name = fromJson)]
    pub fn from_json(text: &str) -> Result<DecComplex, JsValue> {
        Ok(DecComplex { lab: DecLab::new(lab_input::from_json(text).map_err(kernel)?) })
    }
    /// From OBJ bytes (the triangles; unreferenced vertices left out, faces repeating a vertex skipped).
    #[wasm_bindgen(js_name = fromObj)]
    pub fn from_obj(bytes: &[u8]) -> Result<DecComplex, JsValue> {
        Ok(DecComplex { lab: DecLab::new(lab_input::from_obj(bytes).map_err(kernel)?) })
    }
    /// A built-in complex by name (`choicesJson().builtin_complex`).
    pub fn builtin(name: &str) -> Result<DecComplex, JsValue> {
        Ok(DecComplex { lab: DecLab::new(lab_input::from_builtin(name).map_err(kernel)?) })
    }
    /// Top dimension.
    #[wasm_bindgen(getter)]
    pub fn dimension(&self) -> usize {
        self.lab.complex().dim()
    }
    /// Number of k-simplices.
    pub fn count(&self, k: usize) -> usize {
        self.lab.complex().count(k)
    }
    /// The k-simplices, k + 1 sorted vertex indices each (their order is the orientation).
    pub fn simplices(&self, k: usize) -> Vec<u32> {
        self.lab.simplices(k)
    }
    /// xyz per vertex (empty without positions).
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Vec<f64> {
        self.lab.positions().map_or(Vec::new(), |p| p.iter().flatten().copied().collect())
    }
    /// The input's number of each vertex.
    #[wasm_bindgen(getter)]
    pub fn labels(&self) -> Vec<u32> {
        self.lab.labels().to_vec()
    }
    /// OBJ faces skipped because they repeat a vertex.
    #[wasm_bindgen(getter, js_name = skippedFaces)]
    pub fn skipped_faces(&self) -> usize {
        self.lab.skipped_faces()
    }
    /// Why ⋆, δ, Δ, formulas, Hodge and Poisson are unavailable, or `undefined`.
    #[wasm_bindgen(js_name = metricProblem)]
    pub fn metric_problem(&self) -> Option<String> {
        self.lab.metric_problem()
    }
    /// ∂ of an integer k-chain.
    pub fn boundary(&self, k: usize, c: &[i32]) -> Result<Vec<i32>, JsValue> {
        let b = self.lab.boundary(k, &chain(c)).map_err(kernel)?;
        b.into_iter().map(|x| i32::try_from(x).map_err(|e| invalid(e.to_string()))).collect()
    }
    /// `{cycle, boundary, denominator, boundary_of, chain_boundary, method}` for a k-chain.
    #[wasm_bindgen(js_name = testChainJson)]
    pub fn test_chain_json(&self, k: usize, c: &[i32]) -> Result<String, JsValue> {
        to_json(&self.lab.test_chain(k, &chain(c)).map_err(kernel)?)
    }
    /// A k-cochain from a formula (`docs/dec.md#dec-formulas`).
    #[wasm_bindgen(js_name = cochainFromFormula)]
    pub fn cochain_from_formula(&self, k: usize, formula: &str) -> Result<Vec<f64>, JsValue> {
        self.lab.cochain_from_formula(k, formula).map_err(kernel)
    }
    /// A seeded random k-cochain, uniform in [−1, 1).
    #[wasm_bindgen(js_name = randomCochain)]
    pub fn random_cochain(&self, k: usize, seed: u32) -> Result<Vec<f64>, JsValue> {
        self.lab.random_cochain(k, seed as u64).map_err(kernel)
    }
    /// `op` (a `cochain_operator` name) on a k-cochain, stars of `dual` (a `dual_area` name,
    /// default barycentric).
    pub fn apply(&mut self, op: &str, k: usize, values: &[f64], dual: Option<String>) -> Result<Vec<f64>, JsValue> {
        let op = CochainOp::from_name_or_message(op).map_err(invalid)?;
        self.lab.apply(op, k, values, choice::<DualArea>(dual)?).map_err(kernel)
    }
    /// Stokes' two numbers `[⟨dω, c⟩, ⟨ω, ∂c⟩]` for a k-cochain and a (k+1)-chain.
    pub fn stokes(&self, k: usize, cochain: &[f64], c: &[i32]) -> Result<Vec<f64>, JsValue> {
        let (a, b) = self.lab.stokes(k, cochain, &chain(c)).map_err(kernel)?;
        Ok(vec![a, b])
    }
    /// `{rational, z2, euler_characteristic, f_vector}`.
    #[wasm_bindgen(js_name = bettiJson)]
    pub fn betti_json(&self) -> Result<String, JsValue> {
        to_json(&self.lab.betti())
    }
    /// Generators of H_k over ℚ: `[[[index, coefficient], …], …]`.
    #[wasm_bindgen(js_name = generatorsJson)]
    pub fn generators_json(&self, k: usize) -> Result<String, JsValue> {
        to_json(&self.lab.generators(k).map_err(kernel)?)
    }
    /// The `decflow cycles` report (edges, faces, h1, h2 in the input's labels).
    #[wasm_bindgen(js_name = cyclesJson)]
    pub fn cycles_json(&self) -> Result<String, JsValue> {
        to_json(&self.lab.cycles().map_err(kernel)?)
    }
    /// `{dual, primal, dual_volumes, star}` (per degree) for `dual` (default barycentric).
    #[wasm_bindgen(js_name = starsJson)]
    pub fn stars_json(&mut self, dual: Option<String>) -> Result<String, JsValue> {
        to_json(self.lab.stars(choice::<DualArea>(dual)?).map_err(kernel)?)
    }
    /// The `decflow complex` report; with `dual` also `simplices_by_dim` and the stars.
    #[wasm_bindgen(js_name = complexJson)]
    pub fn complex_json(&mut self, dual: Option<String>) -> Result<String, JsValue> {
        let d = dual.map(|s| DualArea::from_name_or_message(&s).map_err(invalid)).transpose()?;
        to_json(&self.lab.complex_report(d).map_err(kernel)?)
    }
    /// Hodge decomposition of a 1-form: `{report, parts}` (`decflow hodge` keys; complex numbering).
    #[wasm_bindgen(js_name = hodgeJson)]
    pub fn hodge_json(&mut self, values: &[f64], inner: Option<String>) -> Result<String, JsValue> {
        to_json(&self.lab.hodge(values, choice::<InnerProduct>(inner)?).map_err(kernel)?)
    }
    /// An orthonormal basis of harmonic 1-forms: `[[per edge], …]`.
    #[wasm_bindgen(js_name = harmonicBasisJson)]
    pub fn harmonic_basis_json(&mut self, inner: Option<String>) -> Result<String, JsValue> {
        to_json(&self.lab.harmonic_basis(choice::<InnerProduct>(inner)?).map_err(kernel)?)
    }
    /// Δφ = ρ − ρ̄: `{phi, rho_mean, residual}`.
    #[wasm_bindgen(js_name = poissonJson)]
    pub fn poisson_json(&mut self, rho: &[f64]) -> Result<String, JsValue> {
        to_json(&self.lab.poisson(rho).map_err(kernel)?)
    }
    /// A 1-form as one vector per triangle (its Whitney interpolant at the barycentre), xyz flat.
    #[wasm_bindgen(js_name = faceVectors)]
    pub fn face_vectors(&self, values: &[f64]) -> Result<Vec<f64>, JsValue> {
        self.lab.face_vectors(values).map_err(kernel)
    }
    /// `{manifold, has_boundary, dimension, problems: [[dim, index, reason], …]}`.
    #[wasm_bindgen(js_name = manifoldJson)]
    pub fn manifold_json(&self) -> Result<String, JsValue> {
        to_json(&self.lab.manifold())
    }
    /// `{shape, reason, simplices}` of the link of vertex `v`.
    #[wasm_bindgen(js_name = vertexLinkJson)]
    pub fn vertex_link_json(&self, v: usize) -> Result<String, JsValue> {
        to_json(&self.lab.vertex_link(v).map_err(kernel)?)
    }
}

/// A triangle mesh in the OBJ's own numbering (`docs/conventions.md#conv-numbering`), for
/// `decflow cycles | hodge | poisson`.
#[wasm_bindgen]
pub struct DecSurface {
    tools: MeshTools,
}

#[wasm_bindgen]
impl DecSurface {
    /// From OBJ bytes. Throws `line N: …` (`bad-obj`) on malformed input.
    #[wasm_bindgen(js_name = fromObj)]
    pub fn from_obj(bytes: &[u8]) -> Result<DecSurface, JsValue> {
        let (mesh, p) = obj::read_obj(bytes).map_err(coded)?.to_mesh().map_err(coded)?;
        Ok(DecSurface { tools: MeshTools::new(mesh, p).map_err(kernel)? })
    }
    /// Edges `[tail, head]`, flat.
    #[wasm_bindgen(getter)]
    pub fn edges(&self) -> Vec<u32> {
        self.tools.mesh.edges().iter().flatten().copied().collect()
    }
    /// Faces, flat.
    #[wasm_bindgen(getter)]
    pub fn faces(&self) -> Vec<u32> {
        self.tools.mesh.faces().iter().flatten().copied().collect()
    }
    /// `{betti, betti_z2, euler_characteristic, edges, faces, h1, h2, methods}`.
    #[wasm_bindgen(js_name = cyclesJson)]
    pub fn cycles_json(&self) -> Result<String, JsValue> {
        to_json(&self.tools.cycles().map_err(kernel)?)
    }
    /// Hodge decomposition `{report, parts}` of a 1-form in the mesh edge order and orientation.
    #[wasm_bindgen(js_name = hodgeJson)]
    pub fn hodge_json(&mut self, values: &[f64], inner: Option<String>) -> Result<String, JsValue> {
        to_json(&self.tools.hodge(values, choice::<InnerProduct>(inner)?).map_err(kernel)?)
    }
    /// Δφ = ρ − ρ̄ with ρ per vertex: `{phi, rho_mean, residual}`.
    #[wasm_bindgen(js_name = poissonJson)]
    pub fn poisson_json(&self, rho: &[f64]) -> Result<String, JsValue> {
        to_json(&self.tools.poisson(rho).map_err(kernel)?)
    }
}
