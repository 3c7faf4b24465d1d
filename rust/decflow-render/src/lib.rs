//! decflow-render: a wgpu mesh viewer for the browser (WebGPU, with WebGL2 as the fallback).
//!
//! The JS side owns the canvas and the pointer events; this crate owns the GPU state. Everything
//! crosses the boundary as typed arrays and numbers. Errors come back as JS `Error`s with a message.

mod backend;
mod camera;
mod normals;
mod viewer;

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
    /// Create a viewer. `backend` is `"auto"`, `"webgpu"` or `"webgl2"`. Rejects with a readable
    /// message when no backend works.
    pub async fn create(canvas: web_sys::HtmlCanvasElement, backend: String) -> Result<MeshViewer, JsError> {
        let pref = backend::Preference::parse(&backend).map_err(js_err)?;
        let inner = viewer::Viewer::new(canvas, pref).await.map_err(js_err)?;
        Ok(MeshViewer { inner })
    }

    /// `"WebGPU"` or `"WebGL2"`.
    #[wasm_bindgen(getter)]
    pub fn backend(&self) -> String {
        self.inner.backend.to_string()
    }

    /// Why this backend was chosen.
    #[wasm_bindgen(getter)]
    pub fn reason(&self) -> String {
        self.inner.reason.clone()
    }

    /// Adapter description (vendor, name, driver).
    #[wasm_bindgen(getter)]
    pub fn adapter(&self) -> String {
        self.inner.adapter.clone()
    }

    /// Upload a mesh: `positions` xyz triples, `indices` triangles, `colors` rgb per vertex or empty.
    #[wasm_bindgen(js_name = setMesh)]
    pub fn set_mesh(&mut self, positions: &[f32], indices: &[u32], colors: &[f32]) -> Result<(), JsError> {
        self.inner.set_mesh(positions, indices, colors).map_err(js_err)
    }

    /// Update positions (and colours, if non-empty) of the current mesh; same vertex count.
    pub fn update(&mut self, positions: &[f32], colors: &[f32]) -> Result<(), JsError> {
        self.inner.update(positions, if colors.is_empty() { None } else { Some(colors) }).map_err(js_err)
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
