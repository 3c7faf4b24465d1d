//! Panic capture: the message of the last panic, kept for the JS side to read after the trap.
//!
//! The hook runs before the panic ends: the wasm builds use `panic = "abort"` (docs/building.md#build-renderer),
//! so the panic traps (`unreachable`) right after the hook has stored its message, and nothing
//! here relies on unwinding. Each cdylib installs the hook from its `#[wasm_bindgen(start)]`.

use std::sync::Mutex;
use wasm_bindgen::prelude::*;

static LAST_PANIC: Mutex<Option<String>> = Mutex::new(None);

/// Record every panic's message and location in [`take_last_panic`]'s slot.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = match info.payload().downcast_ref::<&str>() {
            Some(s) => s.to_string(),
            None => info.payload().downcast_ref::<String>().cloned().unwrap_or_else(|| "panic".into()),
        };
        let at = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
        if let Ok(mut slot) = LAST_PANIC.lock() {
            *slot = Some(format!("{msg}{at}"));
        }
    }));
}

/// The message of the last Rust panic (cleared by reading), or `undefined`.
#[wasm_bindgen(js_name = takeLastPanic)]
pub fn take_last_panic() -> Option<String> {
    LAST_PANIC.lock().ok().and_then(|mut s| s.take())
}

/// Deliberately panics: lets tests check that a panic reaches JS as an Error with this message.
#[wasm_bindgen(js_name = debugPanic)]
pub fn debug_panic(message: &str) {
    panic!("{message}");
}
