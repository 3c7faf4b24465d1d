//! The wasm-bindgen facade: the `MeshViewer` class and the free functions the JS side calls
//! (`web/wasm/renderer.ts`). Thin: argument checks and error conversion, the work is in the modules.

use crate::{backend, shading, viewer};
use wasm_bindgen::prelude::*;

/// A viewer bound to one canvas.
#[wasm_bindgen]
pub struct MeshViewer {
    inner: viewer::Viewer,
}

fn js_err(msg: String) -> JsError {
    JsError::new(&msg)
}

#[wasm_bindgen]
impl MeshViewer {
    /// Create a viewer. `backend` is `"webgpu"` or `"webgl2"` (one this build carries, see
    /// `rendererBackends`), `reason` why it was chosen (shown to the user). Rejects with a
    /// readable message when the backend cannot draw on this canvas.
    pub async fn create(canvas: web_sys::HtmlCanvasElement, backend: String, reason: String) -> Result<MeshViewer, JsError> {
        let backend = backend::Backend::parse(&backend).map_err(js_err)?;
        let inner = viewer::Viewer::new(canvas, backend, reason).await.map_err(js_err)?;
        Ok(MeshViewer { inner })
    }

    /// `"WebGPU"` or `"WebGL2"`.
    #[wasm_bindgen(getter)]
    pub fn backend(&self) -> String {
        self.inner.backend.label().to_string()
    }

    /// Why this backend was chosen.
    #[wasm_bindgen(getter)]
    pub fn reason(&self) -> String {
        self.inner.reason.clone()
    }

    /// Adapter description (vendor, name, driver) where wgpu has one (WebGL2), else empty.
    #[wasm_bindgen(getter)]
    pub fn adapter(&self) -> String {
        self.inner.adapter().to_string()
    }

    /// Upload a mesh: `positions` xyz triples, `indices` triangles, `colors` rgb per vertex or
    /// empty (the base colour), `uvs` (u, v) per vertex or empty, in which case the texture
    /// patterns are a solid checker of these positions; `weld` (optional) the mesh vertex of each
    /// vertex, where a texture seam split mesh vertices into copies with their own uv
    /// (docs/conventions.md#conv-texture-seams): the copies share one normal and one wireframe edge.
    #[wasm_bindgen(js_name = setMesh)]
    pub fn set_mesh(
        &mut self,
        positions: &[f32],
        indices: &[u32],
        colors: &[f32],
        uvs: &[f32],
        weld: Option<Vec<u32>>,
    ) -> Result<(), JsError> {
        self.inner.set_mesh(positions, indices, colors, uvs, weld.as_deref().unwrap_or(&[])).map_err(js_err)
    }

    /// Update positions (and colours, if non-empty) of the current mesh; same vertex count. The
    /// texture coordinates are not touched.
    pub fn update(&mut self, positions: &[f32], colors: &[f32]) -> Result<(), JsError> {
        self.inner.update(positions, if colors.is_empty() { None } else { Some(colors) }).map_err(js_err)
    }

    /// Surface texture coordinates of the current mesh, (u, v) per vertex.
    #[wasm_bindgen(js_name = setUvs)]
    pub fn set_uvs(&mut self, uvs: &[f32]) -> Result<(), JsError> {
        self.inner.set_uvs(uvs).map_err(js_err)
    }

    /// Reference positions (xyz per vertex, e.g. the input of a flow) for the solid checker.
    #[wasm_bindgen(js_name = setSolidReference)]
    pub fn set_solid_reference(&mut self, positions: &[f32]) -> Result<(), JsError> {
        self.inner.set_solid_reference(positions).map_err(js_err)
    }

    /// `"uv"` or `"solid"`: the kind of texture coordinates the current mesh has.
    #[wasm_bindgen(getter, js_name = textureCoordinates)]
    pub fn texture_coordinates(&self) -> String {
        self.inner.texture_coordinates().to_string()
    }

    /// Shading mode: one of `shadingModes()` (`plain`, `colors`, `checker`, `grid`).
    #[wasm_bindgen(js_name = setShading)]
    pub fn set_shading(&mut self, mode: &str) -> Result<(), JsError> {
        self.inner.shading = shading::Shading::parse(mode).map_err(js_err)?;
        Ok(())
    }

    /// Checker cells (and grid lines) per unit of (u, v), or per bounding-box diagonal for the
    /// solid checker; a positive number.
    #[wasm_bindgen(js_name = setCheckerScale)]
    pub fn set_checker_scale(&mut self, scale: f32) -> Result<(), JsError> {
        self.inner.set_checker_scale(scale).map_err(js_err)
    }

    /// Draw the edges over the surface.
    #[wasm_bindgen(js_name = setWireframe)]
    pub fn set_wireframe(&mut self, on: bool) {
        self.inner.wireframe = on;
    }

    /// Frame the camera on these positions.
    pub fn fit(&mut self, positions: &[f32]) {
        self.inner.fit(positions);
    }

    /// Rotate the camera by (dx, dy) radians.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.inner.camera.orbit(dx, dy);
    }

    /// Multiply the camera distance by `factor`.
    pub fn zoom(&mut self, factor: f32) {
        self.inner.camera.zoom(factor);
    }

    /// Camera as `[target x, y, z, distance, yaw, pitch]`, so viewports can share one camera.
    #[wasm_bindgen(js_name = getCamera)]
    pub fn get_camera(&self) -> Vec<f32> {
        let c = &self.inner.camera;
        vec![c.target.x, c.target.y, c.target.z, c.distance, c.yaw, c.pitch]
    }

    #[wasm_bindgen(js_name = setCamera)]
    pub fn set_camera(&mut self, cam: &[f32]) -> Result<(), JsError> {
        if cam.len() != 6 || cam.iter().any(|x| !x.is_finite()) {
            return Err(JsError::new("camera must be 6 finite numbers"));
        }
        let c = &mut self.inner.camera;
        c.target = glam::Vec3::new(cam[0], cam[1], cam[2]);
        c.distance = cam[3].max(1e-4);
        c.yaw = cam[4];
        c.pitch = cam[5].clamp(-1.55, 1.55);
        Ok(())
    }

    /// Resize the drawing buffer (device pixels).
    pub fn resize(&mut self, width: u32, height: u32) {
        self.inner.resize(width, height);
    }

    /// Draw one frame.
    pub fn render(&mut self) -> Result<(), JsError> {
        self.inner.render().map_err(js_err)
    }
}

/// Version of this renderer crate.
#[wasm_bindgen(js_name = rendererVersion)]
pub fn renderer_version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// The backends this build carries (`"webgpu"`, `"webgl2"`).
#[wasm_bindgen(js_name = rendererBackends)]
pub fn renderer_backends() -> Vec<String> {
    backend::Backend::compiled_names()
}

/// The shading modes, by name.
#[wasm_bindgen(js_name = shadingModes)]
pub fn shading_modes() -> Vec<String> {
    shading::SHADING_MODES.iter().map(|(n, _)| n.to_string()).collect()
}
