//! Choosing a wgpu backend in the browser, and saying why.
//!
//! WebGPU is preferred. It needs `navigator.gpu` *and* an adapter from `requestAdapter()`; a canvas
//! can only ever hold one kind of context, so the decision is made before the surface is created.
//! Otherwise wgpu's WebGL2 backend is used. The reason string is shown to the user verbatim.

use wasm_bindgen::{JsCast, JsValue};

/// What the caller asked for (`?backend=` in the app URL).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preference {
    Auto,
    WebGpu,
    WebGl2,
}

impl Preference {
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "" | "auto" => Ok(Self::Auto),
            "webgpu" => Ok(Self::WebGpu),
            "webgl2" | "webgl" | "gl" => Ok(Self::WebGl2),
            other => Err(format!("unknown backend preference '{other}' (use auto, webgpu or webgl2)")),
        }
    }
}

/// WebGPU detection: `Ok(description of the adapter)` if it can be used, or the reason it cannot.
/// Asks `navigator.gpu.requestAdapter()` itself so the adapter's `info` can be reported.
pub async fn detect_webgpu() -> Result<String, String> {
    let get = |o: &JsValue, k: &str| js_sys::Reflect::get(o, &JsValue::from_str(k)).unwrap_or(JsValue::UNDEFINED);
    let navigator = get(&js_sys::global(), "navigator");
    let gpu = get(&navigator, "gpu");
    if gpu.is_undefined() || gpu.is_null() {
        return Err("navigator.gpu is undefined (this browser or context has no WebGPU)".into());
    }
    let request = get(&gpu, "requestAdapter")
        .dyn_into::<js_sys::Function>()
        .map_err(|_| "navigator.gpu.requestAdapter is not a function".to_string())?;
    let promise = request
        .call0(&gpu)
        .map_err(|e| format!("requestAdapter() threw: {e:?}"))?
        .dyn_into::<js_sys::Promise>()
        .map_err(|_| "requestAdapter() did not return a promise".to_string())?;
    let adapter =
        wasm_bindgen_futures::JsFuture::from(promise).await.map_err(|e| format!("requestAdapter() failed: {e:?}"))?;
    if adapter.is_null() || adapter.is_undefined() {
        return Err("navigator.gpu.requestAdapter() returned no adapter".into());
    }
    let info = get(&adapter, "info");
    let field = |k: &str| get(&info, k).as_string().unwrap_or_default();
    let fallback = get(&adapter, "isFallbackAdapter").as_bool().unwrap_or(false)
        || get(&info, "isFallbackAdapter").as_bool().unwrap_or(false);
    let desc = [field("vendor"), field("architecture"), field("description")]
        .into_iter()
        .filter(|s| !s.is_empty())
        .collect::<Vec<_>>()
        .join(" ");
    Ok(format!(
        "{}{}",
        if desc.is_empty() { "unnamed adapter".into() } else { desc },
        if fallback { ", fallback adapter" } else { "" }
    ))
}
