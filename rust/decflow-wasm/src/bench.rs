//! Benchmark cases for `npm run bench`: the same Rust code the native runner times, timed here by
//! the JS harness with `performance.now()` around `run()`.

use wasm_bindgen::prelude::*;

/// Names of all benchmark cases, in table order.
#[wasm_bindgen(js_name = benchCases)]
pub fn bench_cases() -> Vec<String> {
    decflow_kernels::bench::CASES.iter().map(|c| c.name.to_string()).collect()
}

/// A prepared benchmark case: set-up happens in the constructor and is not timed.
#[wasm_bindgen]
pub struct BenchCase {
    inner: Box<dyn decflow_kernels::bench::Bench>,
}

#[wasm_bindgen]
impl BenchCase {
    #[wasm_bindgen(constructor)]
    pub fn new(name: &str) -> Result<BenchCase, JsError> {
        let case = decflow_kernels::bench::CASES
            .iter()
            .find(|c| c.name == name)
            .ok_or_else(|| JsError::new(&format!("unknown benchmark case '{name}'")))?;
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
        let mut last = crate::conformal::now_ms();
        let checksum = self.inner.run_marked(&mut |name| {
            let t = crate::conformal::now_ms();
            phases.insert(name.to_string(), serde_json::json!(t - last));
            last = t;
        });
        serde_json::json!({"checksum": checksum, "phases_ms": phases}).to_string()
    }
}
