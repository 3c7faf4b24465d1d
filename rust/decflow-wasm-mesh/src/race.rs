//! The race of the seed's Figure 3 across the boundary (docs/flows.md#flows-figure-3): one class
//! over the kernels' `RaceFlow` (one flow at its own largest stable step). There is no clock in
//! wasm32: the caller times the steps (`performance.now()`) and passes the seconds to
//! `summaryJson`.

use crate::error::{invalid, js_error};
use crate::Mesh;
use decflow_kernels::race::RaceFlow as KernelRace;
use wasm_bindgen::prelude::*;

/// One flow of the race (module docs).
#[wasm_bindgen]
pub struct RaceFlow {
    inner: KernelRace,
}

#[wasm_bindgen]
impl RaceFlow {
    /// The race entry `entry` (a Laplacian's name for implicit MCF, `conformal`, `explicit-mcf`;
    /// `mcf:NAME` and `explicit-mcf:NAME` too) on `mesh`'s connectivity at `positions` (xyz, one
    /// triple per vertex of `mesh`). Throws `invalid-option` for an unknown entry and
    /// `bad-positions` for positions that do not fit; a flow that refuses the mesh does not throw:
    /// it starts stopped (`stopped` says why, `step` throws it).
    #[wasm_bindgen(constructor)]
    pub fn new(mesh: &Mesh, positions: &[f64], entry: &str) -> Result<RaceFlow, JsValue> {
        if positions.len() % 3 != 0 {
            return Err(invalid("positions must come in triples"));
        }
        let p = positions.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let inner = KernelRace::new(mesh.triangle_mesh().clone(), p, entry).map_err(|e| js_error(&e))?;
        Ok(RaceFlow { inner })
    }

    /// The entry's canonical name (`cotan`, `conformal`, `explicit-mcf`, …).
    #[wasm_bindgen(getter)]
    pub fn flow(&self) -> String {
        self.inner.name().to_string()
    }

    /// Why the flow stopped (its last good state is kept), or `undefined` while it runs.
    #[wasm_bindgen(getter)]
    pub fn stopped(&self) -> Option<String> {
        self.inner.stopped().map(str::to_string)
    }

    /// One step at the flow's largest stable step: the JSON report `{flow, step, step_used,
    /// step_scale_free, halvings, willmore, volume, area, qc_mean, t_max?, report}`. Throws the
    /// refusal (with `code`) that stopped the flow; the state stays the last good one.
    pub fn step(&mut self) -> Result<String, JsValue> {
        let r = self.inner.step().map_err(|e| js_error(&e))?;
        Ok(serde_json::to_string(&r).expect("reports serialise"))
    }

    /// Current positions, xyz interleaved.
    pub fn positions(&self) -> Vec<f64> {
        self.inner.positions().iter().flatten().copied().collect()
    }

    /// `{flow, steps, step_sizes, seconds, willmore, volume, area, qc_mean, stopped?}` now, with
    /// `seconds` the wall time the caller measured.
    #[wasm_bindgen(js_name = summaryJson)]
    pub fn summary_json(&self, seconds: f64) -> String {
        serde_json::to_string(&self.inner.summary(seconds)).expect("summaries serialise")
    }
}
