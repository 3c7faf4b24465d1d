//! Benchmark cases for `npm run bench`: the same Rust code the native runner times
//! (`decflow-bench`), timed here by the JS harness with `performance.now()` around `run()`.

use decflow_wasm_mesh::error::{invalid, now_ms};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// What `runMarked` returns.
#[derive(Serialize)]
struct Marked {
    checksum: f64,
    phases_ms: serde_json::Map<String, serde_json::Value>,
}

/// Names of all benchmark cases, in table order.
#[wasm_bindgen(js_name = benchCases)]
pub fn bench_cases() -> Vec<String> {
    decflow_bench::CASES.iter().map(|c| c.name.to_string()).collect()
}

/// A prepared benchmark case: set-up happens in the constructor and is not timed.
#[wasm_bindgen]
pub struct BenchCase {
    inner: Box<dyn decflow_bench::Bench>,
}

#[wasm_bindgen]
impl BenchCase {
    #[wasm_bindgen(constructor)]
    pub fn new(name: &str) -> Result<BenchCase, JsValue> {
        let case = decflow_bench::CASES
            .iter()
            .find(|c| c.name == name)
            .ok_or_else(|| invalid(format!("unknown benchmark case '{name}'")))?;
        Ok(BenchCase { inner: (case.setup)() })
    }
    /// One timed iteration; returns a checksum so the work cannot be optimised away.
    pub fn run(&mut self) -> f64 {
        self.inner.run()
    }

    /// The same iteration with its phases timed by `performance.now()`: JSON `{"checksum", "phases_ms"}`.
    #[wasm_bindgen(js_name = runMarked)]
    pub fn run_marked(&mut self) -> String {
        let mut phases = serde_json::Map::new();
        let mut last = now_ms();
        let checksum = self.inner.run_marked(&mut |name| {
            let t = now_ms();
            phases.insert(name.to_string(), serde_json::Value::from(t - last));
            last = t;
        });
        serde_json::to_string(&Marked { checksum, phases_ms: phases }).expect("serialises")
    }
}
