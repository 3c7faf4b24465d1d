//! The curve flows across the boundary: one class over the curves' `CurveStepper` (the flow picked
//! by `options.flow`); points as Float64Array (x, y interleaved), reports as the kernels' JSON.

use crate::error::{coded, invalid, js_error};
use decflow_kernels::core::{ErrorCode, KernelError, NamedChoice};
use decflow_kernels::curves::{resample, CurveOptions, CurvePreset, CurveStepper, Polygon};
use wasm_bindgen::prelude::*;

fn to_points(xy: &[f64]) -> Result<Vec<[f64; 2]>, JsValue> {
    if xy.len() % 2 != 0 {
        return Err(invalid("points must be x, y pairs"));
    }
    Ok(xy.chunks_exact(2).map(|p| [p[0], p[1]]).collect())
}

fn flat(p: &[[f64; 2]]) -> Vec<f64> {
    p.iter().flatten().copied().collect()
}

/// One curve flow (module docs).
#[wasm_bindgen]
pub struct CurveFlow {
    inner: Box<dyn CurveStepper>,
}

#[wasm_bindgen]
impl CurveFlow {
    /// The flow named by `options` (JSON `{"flow": "positions" | "isometric" | …, "limits": {…}}`,
    /// see the kernels' `CurveOptions`) on the closed polygon `points`.
    #[wasm_bindgen(constructor)]
    pub fn new(points: &[f64], options: &str) -> Result<CurveFlow, JsValue> {
        let poly = Polygon::new(to_points(points)?).map_err(coded)?;
        let o: CurveOptions = serde_json::from_str(if options.trim().is_empty() { "{}" } else { options })
            .map_err(|e| js_error(&KernelError::new(ErrorCode::InvalidOption, format!("invalid options: {e}"))))?;
        Ok(CurveFlow { inner: o.stepper(&poly) })
    }

    /// One step of size `tau`; the report as JSON. On a blow-up it throws (with the kernel's code)
    /// and the state stays at the last good curve.
    pub fn step(&mut self, tau: f64) -> Result<String, JsValue> {
        let r = self.inner.step(tau).map_err(coded)?;
        Ok(serde_json::to_string(&r).expect("reports serialise"))
    }

    /// Report of the current state as JSON.
    pub fn report(&self) -> String {
        serde_json::to_string(&self.inner.report()).expect("reports serialise")
    }

    /// Current points (x, y interleaved).
    pub fn points(&self) -> Vec<f64> {
        flat(self.inner.points())
    }

    /// Estimated maximum stable step (1 for the isometric flows).
    #[wasm_bindgen(js_name = tauMax)]
    pub fn tau_max(&self) -> f64 {
        self.inner.tau_max()
    }
}

/// The preset closed curve `name` (a `curve_preset` choice) with `n` points.
#[wasm_bindgen(js_name = curvePreset)]
pub fn curve_preset(name: &str, n: usize) -> Result<Vec<f64>, JsValue> {
    let preset = CurvePreset::from_name_or_message(name).map_err(invalid)?;
    preset.generate(n).map(|p| flat(p.points())).map_err(coded)
}

/// Clean up a hand-drawn closed curve: drop duplicate and near-duplicate points (relative
/// tolerance `rel_tol` of the total length), then resample to `n` points equally spaced in arc
/// length. Throws with a readable message on degenerate input.
#[wasm_bindgen(js_name = curveFromSketch)]
pub fn curve_from_sketch(points: &[f64], n: usize, rel_tol: f64) -> Result<Vec<f64>, JsValue> {
    let pts = to_points(points)?;
    resample::polygon_from_sketch(&pts, n, rel_tol).map(|p| flat(p.points())).map_err(coded)
}
