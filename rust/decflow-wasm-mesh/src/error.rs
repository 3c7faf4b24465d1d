//! Errors across the boundary: the JS `Error` of a kernel error (with its `code` and
//! `retrySmallerStep`) is `decflow_wasm_base`'s, shared with the Curves lab's module; here the
//! helpers of the mesh facade (also used by the full kernels' own exports, `decflow-wasm`).

pub use decflow_wasm_base::{coded, invalid, js_error};
use wasm_bindgen::prelude::*;

/// Positions and triangles.
pub type Triples = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// Flat xyz → points, or `invalid-option`.
pub fn triples(positions: &[f64], faces: &[u32]) -> Result<Triples, JsValue> {
    if positions.len() % 3 != 0 || faces.len() % 3 != 0 {
        return Err(invalid("positions and faces must come in triples"));
    }
    let p = positions.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let f = faces.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    Ok((p, f))
}

/// Milliseconds from the host's `performance.now()` (0 if there is none).
pub fn now_ms() -> f64 {
    let perf = js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("performance")).unwrap_or(JsValue::UNDEFINED);
    js_sys::Reflect::get(&perf, &JsValue::from_str("now"))
        .ok()
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok())
        .and_then(|f| f.call0(&perf).ok())
        .and_then(|v| v.as_f64())
        .unwrap_or(0.0)
}
