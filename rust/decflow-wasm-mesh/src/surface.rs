//! The surface flows across the boundary: one class over the kernels' `SurfaceStepper` (implicit
//! MCF or the conformal flow, picked by `options.flow`); positions as Float64Array (xyz), reports
//! and states as the kernels' JSON, each step's phases timed with `performance.now()`.

use crate::error::{coded, js_error, triples};
use decflow_kernels::adaptive::{adaptive_step, MAX_HALVINGS};
use decflow_kernels::core::{NamedChoice, SurfaceField, SurfaceStepper};
use decflow_kernels::dec::TriangleMesh;
use decflow_kernels::phases::PhaseTimes;
use decflow_kernels::surface::{surface_stepper, SurfaceOptions};
use serde_json::Value;
use wasm_bindgen::prelude::*;

/// A surface flow (module docs).
#[wasm_bindgen]
pub struct SurfaceFlow {
    inner: Box<dyn SurfaceStepper>,
}

/// Times the phases of `f`'s step (the kernels' `PhaseTimes`: a phase of several tries gets their
/// sum) and adds them (seconds) to its report as `phases`.
fn timed(f: impl FnOnce(&mut dyn FnMut(&'static str)) -> Result<Value, JsValue>) -> Result<String, JsValue> {
    let seconds = || crate::error::now_ms() / 1000.0;
    let mut times = PhaseTimes::new(seconds());
    let mut report = f(&mut |phase| times.mark(phase, seconds()))?;
    if let Value::Object(m) = &mut report {
        m.insert("phases".into(), times.into_json());
    }
    Ok(report.to_string())
}

#[wasm_bindgen]
impl SurfaceFlow {
    /// The flow named by `options` (a JSON object: `{"flow": "mcf", "laplacian": "cotan", …}` or
    /// `{"flow": "conformal", …}`; see the kernels' `SurfaceOptions`) on the mesh `positions`
    /// (xyz) / `faces`. Throws with the kernel's code for bad options or a mesh the flow refuses.
    #[wasm_bindgen(constructor)]
    pub fn new(positions: &[f64], faces: &[u32], options: &str) -> Result<SurfaceFlow, JsValue> {
        let (p, f) = triples(positions, faces)?;
        let mesh = TriangleMesh::new(p.len(), f).map_err(coded)?;
        let options = SurfaceOptions::from_json(options).map_err(|e| js_error(&e))?;
        Ok(SurfaceFlow { inner: surface_stepper(mesh, p, options).map_err(|e| js_error(&e))? })
    }

    /// The flow's natural step unit now: h² (mean squared edge length) or 1 (dimensionless
    /// Laplacians, the conformal τ).
    #[wasm_bindgen(js_name = timeUnit)]
    pub fn time_unit(&self) -> f64 {
        self.inner.time_unit()
    }

    /// One step of `dt` (world units for MCF, τ for the conformal flow). Returns the report as
    /// JSON (with `phases` in seconds); on a refusal throws and keeps the last good positions.
    pub fn step(&mut self, dt: f64) -> Result<String, JsValue> {
        let inner = &mut self.inner;
        timed(|mark| inner.step_marked(dt, mark).map_err(|e| js_error(&e)))
    }

    /// One step of `dt`, halved (at most `maxHalvings` times, default 4) while the refusal says a
    /// smaller step is the fix; the report adds `step_used` and `halvings`.
    #[wasm_bindgen(js_name = adaptiveStep)]
    pub fn adaptive_step(&mut self, dt: f64, max_halvings: Option<u32>) -> Result<String, JsValue> {
        let inner = &mut self.inner;
        timed(|mark| {
            let r = adaptive_step(&mut **inner, dt, max_halvings.unwrap_or(MAX_HALVINGS), mark)
                .map_err(|e| js_error(&e))?;
            Ok(serde_json::to_value(r).expect("reports serialise"))
        })
    }

    /// The current state as JSON (step, volume, area, Willmore energy, …).
    pub fn state(&self) -> String {
        self.inner.state().to_string()
    }

    /// Current positions, xyz interleaved.
    pub fn positions(&self) -> Vec<f64> {
        self.inner.positions().iter().flatten().copied().collect()
    }

    /// A per-vertex field by name (`mean-curvature`, `displacement`, `distortion`), or `undefined`
    /// when the flow has none.
    pub fn field(&self, name: &str) -> Result<Option<Vec<f64>>, JsValue> {
        let f = SurfaceField::from_name_or_message(name).map_err(crate::error::invalid)?;
        Ok(self.inner.field(f))
    }

    /// Back to the input positions.
    pub fn reset(&mut self) {
        self.inner.reset();
    }
}
