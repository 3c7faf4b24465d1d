//! Curve flows across the boundary: points as Float64Array (x, y interleaved), reports as
//! Float64Array `[step, energy, total_length, closure_error, turning_number, turning_number_raw,
//! max_rel_length_change]` (see `REPORT_FIELDS`).

use decflow_kernels::curves::{
    presets, resample, FlowError, IsometricFlow, IsometricMode, Polygon, PositionFlow, StepReport,
};
use wasm_bindgen::prelude::*;

fn to_points(xy: &[f64]) -> Result<Vec<[f64; 2]>, JsError> {
    if xy.len() % 2 != 0 {
        return Err(JsError::new("points must be x, y pairs"));
    }
    Ok(xy.chunks_exact(2).map(|p| [p[0], p[1]]).collect())
}

fn flat(p: &[[f64; 2]]) -> Vec<f64> {
    p.iter().flatten().copied().collect()
}

fn report(r: &StepReport) -> Vec<f64> {
    vec![
        r.step as f64,
        r.energy,
        r.total_length,
        r.closure_error,
        r.turning_number as f64,
        r.turning_number_raw,
        r.max_rel_length_change,
    ]
}

fn polygon(xy: &[f64]) -> Result<Polygon, JsError> {
    Polygon::new(to_points(xy)?).map_err(|e| JsError::new(&e.to_string()))
}

/// Field names of a report array, in order.
#[wasm_bindgen(js_name = curveReportFields)]
pub fn curve_report_fields() -> Vec<String> {
    ["step", "energy", "length", "closure_error", "turning_number", "turning_number_raw", "max_edge_length_change"]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

enum Inner {
    Positions(PositionFlow),
    Isometric(IsometricFlow),
}

/// One curve flow. `flow` is `positions` (flow A), `isometric` (flow B unconstrained: the curve
/// opens), `isometric-closed` (constrained, with the exact-length closing correction),
/// `isometric-first-order` (constrained, no correction: closure drifts as O(τ²)) or
/// `isometric-poisson` (constrained, Poisson reconstruction).
#[wasm_bindgen]
pub struct CurveFlow {
    inner: Inner,
}

#[wasm_bindgen]
impl CurveFlow {
    #[wasm_bindgen(constructor)]
    pub fn new(points: &[f64], flow: &str) -> Result<CurveFlow, JsError> {
        let poly = polygon(points)?;
        let mode = |m| Inner::Isometric(IsometricFlow::new(&poly, m));
        let inner = match flow {
            "positions" => Inner::Positions(PositionFlow::new(&poly)),
            "isometric" => mode(IsometricMode::Unconstrained),
            "isometric-closed" => mode(IsometricMode::ConstrainedClosed),
            "isometric-first-order" => mode(IsometricMode::Constrained),
            "isometric-poisson" => mode(IsometricMode::Poisson),
            other => {
                return Err(JsError::new(&format!(
                    "unknown flow '{other}' (use positions, isometric, isometric-closed, isometric-first-order or isometric-poisson)"
                )))
            }
        };
        Ok(CurveFlow { inner })
    }

    /// One step of size `tau`. On a blow-up it throws and the state stays at the last good curve.
    pub fn step(&mut self, tau: f64) -> Result<Vec<f64>, JsError> {
        let r: Result<StepReport, FlowError> = match &mut self.inner {
            Inner::Positions(f) => f.step(tau),
            Inner::Isometric(f) => f.step(tau),
        };
        r.map(|r| report(&r)).map_err(|e| JsError::new(&e.to_string()))
    }

    /// Report of the current state.
    pub fn report(&self) -> Vec<f64> {
        match &self.inner {
            Inner::Positions(f) => report(&f.report()),
            Inner::Isometric(f) => report(&f.report()),
        }
    }

    /// Current points (x, y interleaved).
    pub fn points(&self) -> Vec<f64> {
        match &self.inner {
            Inner::Positions(f) => flat(f.points()),
            Inner::Isometric(f) => flat(f.points()),
        }
    }

    /// Estimated maximum stable step: 2/λ_max(Hess E) for the positions flow (flows-spec §1), 1 for
    /// the isometric flows (stable for τ < 1 at any resolution, §2).
    #[wasm_bindgen(js_name = tauMax)]
    pub fn tau_max(&self) -> f64 {
        match &self.inner {
            Inner::Positions(f) => f.tau_max().tau_max,
            Inner::Isometric(_) => 1.0,
        }
    }
}

/// A preset closed curve with `n` points: `circle`, `star`, `ellipse`, `figure-eight`,
/// `doubly-wound` or `noisy-circle`.
#[wasm_bindgen(js_name = curvePreset)]
pub fn curve_preset(name: &str, n: usize) -> Result<Vec<f64>, JsError> {
    if !(3..=1_000_000).contains(&n) {
        return Err(JsError::new("a preset needs between 3 and 1000000 points"));
    }
    let p = match name {
        "circle" => presets::regular(n, 1.0),
        "star" => presets::star(n, 5, 0.35),
        "ellipse" => presets::ellipse(n, 1.0, 0.55),
        "figure-eight" => presets::figure_eight(n),
        "doubly-wound" => presets::doubly_wound(n, 0.5),
        "noisy-circle" => presets::noisy_circle(n, 0.08, 7),
        other => {
            return Err(JsError::new(&format!(
                "unknown preset '{other}' (use circle, star, ellipse, figure-eight, doubly-wound or noisy-circle)"
            )))
        }
    };
    p.map(|p| flat(p.points())).map_err(|e| JsError::new(&e.to_string()))
}

/// Clean up a hand-drawn closed curve: drop duplicate and near-duplicate points (relative
/// tolerance `rel_tol` of the total length), then resample to `n` points equally spaced in arc
/// length. Throws with a readable message on degenerate input (fewer than 3 distinct points, zero
/// length, collinear points).
#[wasm_bindgen(js_name = curveFromSketch)]
pub fn curve_from_sketch(points: &[f64], n: usize, rel_tol: f64) -> Result<Vec<f64>, JsError> {
    let pts = to_points(points)?;
    resample::polygon_from_sketch(&pts, n, rel_tol).map(|p| flat(p.points())).map_err(|e| JsError::new(&e.to_string()))
}
