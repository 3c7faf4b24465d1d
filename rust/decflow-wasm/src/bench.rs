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
}
