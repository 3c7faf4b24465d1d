//! Surface flows across the boundary: implicit mean curvature flow (flows-spec §3) as a stepper
//! object; positions as Float64Array (xyz), reports as JSON (the CLI's `steps` keys).

use decflow_kernels::dec::TriangleMesh;
use decflow_kernels::flows::examples::Example;
use decflow_kernels::flows::{ImplicitMcf, Laplacian, McfOptions, McfStepReport, Normalization, SolverChoice};
use serde_json::json;
use wasm_bindgen::prelude::*;

use crate::MeshData;

fn err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

fn report_json(r: &McfStepReport, willmore: f64) -> String {
    json!({
        "step": r.step, "t": r.t, "t_over_h2": r.step_ratio, "volume": r.volume, "area": r.area,
        "willmore": willmore, "solver": r.solver.as_str(), "cg_iterations": r.cg_iterations,
        "cg_residual": r.cg_residual, "symbolic_reused": r.symbolic_reused, "analysed": r.analysed,
        "max_displacement": r.max_displacement, "normalization_applied": r.normalization_applied,
        "warning": r.warning, "slivers": r.slivers, "turned_over": r.turned_over,
        "quality_warning": r.quality_warning,
    })
    .to_string()
}

/// Implicit mean curvature flow on a triangle mesh. `laplacian`: `cotan`, `umbrella` or
/// `scale-umbrella`; `normalize`: `none`, `center`, `volume` or `area`; `solver`: `auto`,
/// `direct` or `cg`. Time steps are in world units (`h2()` gives the mean squared edge length).
#[wasm_bindgen]
pub struct SurfaceFlow {
    inner: ImplicitMcf,
}

#[wasm_bindgen]
impl SurfaceFlow {
    #[wasm_bindgen(constructor)]
    pub fn new(
        positions: &[f64],
        faces: &[u32],
        laplacian: &str,
        fixed_laplacian: bool,
        normalize: &str,
        fix_boundary: bool,
        solver: &str,
    ) -> Result<SurfaceFlow, JsError> {
        if positions.len() % 3 != 0 || faces.len() % 3 != 0 {
            return Err(JsError::new("positions and faces must come in triples"));
        }
        let lap = Laplacian::parse(laplacian).ok_or_else(|| {
            JsError::new(&format!("unknown laplacian '{laplacian}' (cotan, umbrella, scale-umbrella)"))
        })?;
        let normalization = Normalization::parse(normalize).ok_or_else(|| {
            JsError::new(&format!("unknown normalization '{normalize}' (none, center, volume, area)"))
        })?;
        let solver = match solver {
            "auto" | "" => SolverChoice::Auto,
            "direct" => SolverChoice::Direct,
            "cg" => SolverChoice::Cg,
            other => return Err(JsError::new(&format!("unknown solver '{other}' (auto, direct, cg)"))),
        };
        let p: Vec<[f64; 3]> = positions.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let f: Vec<[u32; 3]> = faces.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let mesh = TriangleMesh::new(p.len(), f).map_err(err)?;
        let mut options = McfOptions::with_laplacian(lap);
        options.fixed_laplacian = fixed_laplacian;
        options.normalization = normalization;
        options.fix_boundary = fix_boundary;
        options.solver = solver;
        Ok(SurfaceFlow { inner: ImplicitMcf::new(mesh, p, options).map_err(err)? })
    }

    /// Mean squared edge length of the input (the unit of the scale-free time step).
    pub fn h2(&self) -> f64 {
        self.inner.h2()
    }

    /// The operator's natural time unit: h² for the cotan and scale-dependent umbrella
    /// Laplacians, 1 for the (dimensionless) umbrella; scale-free steps are multiples of it.
    #[wasm_bindgen(js_name = timeUnit)]
    pub fn time_unit(&self) -> f64 {
        self.inner.time_unit()
    }

    /// One backward-Euler step of size `t` (world units). Returns the step report as JSON; on
    /// failure throws and keeps the last good positions.
    pub fn step(&mut self, t: f64) -> Result<String, JsError> {
        let r = self.inner.step(t).map_err(err)?;
        Ok(report_json(&r, self.inner.willmore_energy()))
    }

    /// Report of the current state as JSON (step 0 before any step).
    pub fn state(&self) -> String {
        let (v0, a0) = self.inner.initial_volume_area();
        let p = self.inner.positions();
        let m = self.inner.mesh();
        let vol = decflow_kernels::dec::geometry::enclosed_volume(m, p).unwrap_or(v0);
        let area = decflow_kernels::dec::geometry::total_area(m, p).unwrap_or(a0);
        json!({"step": self.inner.steps_taken(), "volume": vol, "area": area,
            "willmore": self.inner.willmore_energy(), "closed": self.inner.is_closed(), "h2": self.inner.h2()})
        .to_string()
    }

    /// Current positions, xyz interleaved.
    pub fn positions(&self) -> Vec<f64> {
        self.inner.positions().iter().flatten().copied().collect()
    }

    /// Signed mean curvature per vertex (sphere: H = 1/r > 0).
    #[wasm_bindgen(js_name = meanCurvature)]
    pub fn mean_curvature(&self) -> Vec<f64> {
        self.inner.mean_curvature()
    }

    /// Distance of each vertex from its input position.
    pub fn displacement(&self) -> Vec<f64> {
        self.inner.displacement_from_initial()
    }

    /// Back to the input positions.
    pub fn reset(&mut self) {
        self.inner.reset();
    }
}

/// A generated example surface: `noisy-sphere`, `noisy-torus` or `bumpy-blob` at `resolution`
/// (icosphere level for the sphere and blob).
#[wasm_bindgen(js_name = exampleSurface)]
pub fn example_surface(name: &str, resolution: u32) -> Result<MeshData, JsError> {
    let ex = Example::parse(name)
        .ok_or_else(|| JsError::new(&format!("unknown example '{name}' (noisy-sphere, noisy-torus, bumpy-blob)")))?;
    let (mesh, p) = ex.generate(resolution);
    Ok(MeshData::from_parts(&p, mesh.faces()))
}

/// The noisy benchmark sphere of `level` (icosphere, radial noise ±0.3h, seed 1: solvers.md's
/// workload), so reference tools can time exactly the meshes decflow's benchmark uses.
#[wasm_bindgen(js_name = benchmarkSphere)]
pub fn benchmark_sphere(level: u32) -> Result<MeshData, JsError> {
    if level > 8 {
        return Err(JsError::new("benchmarkSphere: level must be at most 8"));
    }
    let (mesh, p) = decflow_kernels::flows::examples::benchmark_sphere(level);
    Ok(MeshData::from_parts(&p, mesh.faces()))
}
