//! Conformal curvature flow (Crane, Pinkall, Schröder 2013; flows-spec §4) across the boundary:
//! a stepper object, reports as JSON with the time of each phase (read from `performance.now()`,
//! which Workers, pages and Node all have).

use decflow_kernels::conformal::{ConformalFlow, ConformalOptions, ConformalStepReport, EigenMethod};
use decflow_kernels::dec::TriangleMesh;
use serde_json::{json, Map, Value};
use wasm_bindgen::prelude::*;

fn err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// Milliseconds from the host's `performance.now()` (0 if there is none).
pub(crate) fn now_ms() -> f64 {
    let perf = js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("performance")).unwrap_or(JsValue::UNDEFINED);
    js_sys::Reflect::get(&perf, &JsValue::from_str("now"))
        .ok()
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok())
        .and_then(|f| f.call0(&perf).ok())
        .and_then(|v| v.as_f64())
        .unwrap_or(0.0)
}

fn report_json(r: &ConformalStepReport, phases: Map<String, Value>) -> String {
    json!({
        "step": r.step, "tau": r.tau, "willmore": r.willmore, "willmore_before": r.willmore_before,
        "eigenvalue": r.eigenvalue, "eigen_residual": r.eigen_residual, "eigen_iterations": r.eigen_iterations,
        "eigen_method": r.eigen_method.name(),
        "qc_mean": r.qc_mean, "qc_max": r.qc_max, "angle_change_mean_deg": r.angle_change_mean_deg,
        "angle_change_max_deg": r.angle_change_max_deg, "area": r.area, "poisson_misfit": r.poisson_misfit,
        "max_displacement": r.max_displacement, "symbolic_reused": r.symbolic_reused, "phases": phases,
    })
    .to_string()
}

/// Conformal Willmore flow of a closed, connected, oriented surface of any genus (handles get the
/// period constraints). The constructor throws a readable error for other surfaces (boundary,
/// several components, non-manifold, inconsistent orientation).
#[wasm_bindgen]
pub struct ConformalSurfaceFlow {
    inner: ConformalFlow,
}

#[wasm_bindgen]
impl ConformalSurfaceFlow {
    #[wasm_bindgen(constructor)]
    pub fn new(positions: &[f64], faces: &[u32]) -> Result<ConformalSurfaceFlow, JsError> {
        if positions.len() % 3 != 0 || faces.len() % 3 != 0 {
            return Err(JsError::new("positions and faces must come in triples"));
        }
        let p: Vec<[f64; 3]> = positions.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let f: Vec<[u32; 3]> = faces.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let mesh = TriangleMesh::new(p.len(), f).map_err(err)?;
        Ok(ConformalSurfaceFlow { inner: ConformalFlow::new(mesh, p, ConformalOptions::default()).map_err(err)? })
    }

    /// Chooses the eigensolver: "preconditioned" (default: LOBPCG with the scalar part of E,
    /// falling back to the factorisation when it does not converge) or "direct" (one sparse
    /// Cholesky of E + σM and Krylov-accelerated inverse iteration, flows-spec §4.2).
    #[wasm_bindgen(js_name = setEigenMethod)]
    pub fn set_eigen_method(&mut self, name: &str) -> Result<(), JsError> {
        let method = match name {
            "preconditioned" => EigenMethod::Preconditioned,
            "direct" => EigenMethod::Krylov,
            other => {
                return Err(JsError::new(&format!("unknown eigensolver '{other}' (use preconditioned or direct)")))
            }
        };
        let mut o = *self.inner.options();
        o.eigen.method = method;
        self.inner.set_options(o).map_err(err)
    }

    /// One step of size `tau` in curvature space (stable for τ < 1; 0.5 is a large step). Returns
    /// the report as JSON (`willmore`, `eigen_residual`, `qc_mean`, `qc_max`, `phases` in seconds, …);
    /// on failure throws and keeps the last good mesh.
    pub fn step(&mut self, tau: f64) -> Result<String, JsError> {
        let mut phases = Map::new();
        let mut last = now_ms();
        let r = self
            .inner
            .step_with_marks(tau, &mut |phase| {
                let t = now_ms();
                phases.insert(phase.name().to_string(), json!((t - last) / 1000.0));
                last = t;
            })
            .map_err(err)?;
        let volume = decflow_kernels::dec::geometry::enclosed_volume(self.inner.mesh(), self.inner.positions())
            .unwrap_or(f64::NAN);
        let mut v: Value = serde_json::from_str(&report_json(&r, phases)).expect("own JSON");
        v["volume"] = json!(volume);
        Ok(v.to_string())
    }

    /// The current state as JSON (`step`, `willmore`, `area`).
    pub fn state(&self) -> String {
        let volume = decflow_kernels::dec::geometry::enclosed_volume(self.inner.mesh(), self.inner.positions())
            .unwrap_or(f64::NAN);
        json!({"step": self.inner.steps(), "willmore": self.inner.willmore(), "area": self.inner.target_area(),
            "volume": volume, "qc_mean": 1.0, "qc_max": 1.0, "handle_cycles": self.inner.handle_cycles()})
        .to_string()
    }

    pub fn positions(&self) -> Vec<f64> {
        self.inner.positions().iter().flatten().copied().collect()
    }

    #[wasm_bindgen(js_name = meanCurvature)]
    pub fn mean_curvature(&self) -> Vec<f64> {
        self.inner.mean_curvature().to_vec()
    }

    /// Per-face quasi-conformal distortion σ_max/σ_min relative to the input.
    #[wasm_bindgen(js_name = faceDistortion)]
    pub fn face_distortion(&self) -> Vec<f64> {
        self.inner.face_distortion().to_vec()
    }

    pub fn willmore(&self) -> f64 {
        self.inner.willmore()
    }

    pub fn reset(&mut self) {
        self.inner.reset();
    }
}
