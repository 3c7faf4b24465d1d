//! Errors across the boundary: a JS `Error` whose `message` is the kernel's message, with the
//! kernel's stable `code` (`error.code`, e.g. `"has-boundary"`) and `retrySmallerStep` (true where
//! halving the step is the fix).

use decflow_kernels::core::{Coded, KernelError};
use wasm_bindgen::prelude::*;

/// `e` as a JS `Error` with `code` and `retrySmallerStep`.
pub fn js_error(e: &KernelError) -> JsValue {
    let err = js_sys::Error::new(&e.message);
    let _ = js_sys::Reflect::set(&err, &"code".into(), &e.code.name().into());
    let _ = js_sys::Reflect::set(&err, &"retrySmallerStep".into(), &e.retry_smaller_step.into());
    err.into()
}

/// Any coded error as a JS `Error` ([`js_error`]).
pub fn coded(e: impl Coded) -> JsValue {
    js_error(&e.kernel_error())
}

/// A bad argument (`invalid-option`).
pub fn invalid(message: impl Into<String>) -> JsValue {
    js_error(&KernelError::new(decflow_kernels::core::ErrorCode::InvalidOption, message))
}
