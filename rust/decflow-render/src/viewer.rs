//! The mesh viewer: one wgpu surface on one canvas, a lit smooth-shaded mesh coloured by a
//! [`Shading`] mode, an orbit camera. Data comes in as flat typed arrays (positions xyz, triangle
//! indices, optional colours rgb, optional texture coordinates uv).

use crate::backend::Backend;
use crate::camera::OrbitCamera;
use crate::gpu::{self, Gpu};
use crate::mesh::MeshBuffers;
use crate::pipelines::{depth_view, Pipelines};
use crate::shading::{params, Globals, Shading, TexCoords};
use glam::Vec3;
use web_sys::HtmlCanvasElement;

/// Checker cells per unit of texture coordinate unless told otherwise (per unit of (u, v), or
/// per bounding-box diagonal for the solid checker).
pub const DEFAULT_CHECKER_SCALE: f32 = 12.0;

pub struct Viewer {
    gpu: Gpu,
    pipelines: Pipelines,
    depth: wgpu::TextureView,
    mesh: Option<MeshBuffers>,
    pub wireframe: bool,
    pub shading: Shading,
    checker_scale: f32,
    pub camera: OrbitCamera,
    pub backend: Backend,
    pub reason: String,
    /// Background colour, sRGB.
    pub clear: [f64; 3],
}

fn no_mesh() -> String {
    "no mesh: call setMesh first".into()
}

impl Viewer {
    /// Create a viewer on `canvas` with `backend`; `reason` says why that backend (shown to the
    /// user, and part of every error message). Errors are readable strings.
    pub async fn new(canvas: HtmlCanvasElement, backend: Backend, reason: String) -> Result<Viewer, String> {
        let gpu = gpu::open(canvas, backend, &reason).await?;
        let pipelines = Pipelines::new(&gpu.device, gpu.config.format);
        let depth = depth_view(&gpu.device, gpu.config.width, gpu.config.height);
        Ok(Viewer {
            gpu,
            pipelines,
            depth,
            mesh: None,
            wireframe: false,
            shading: Shading::Colors,
            checker_scale: DEFAULT_CHECKER_SCALE,
            camera: OrbitCamera::default(),
            backend,
            reason,
            clear: [0.07, 0.08, 0.10],
        })
    }

    pub fn adapter(&self) -> &str {
        &self.gpu.adapter
    }

    /// Upload a mesh (see [`MeshBuffers::new`] for the arrays).
    pub fn set_mesh(
        &mut self,
        positions: &[f32],
        indices: &[u32],
        colors: &[f32],
        uvs: &[f32],
        weld: &[u32],
    ) -> Result<(), String> {
        self.mesh = Some(MeshBuffers::new(&self.gpu.device, positions, indices, colors, uvs, weld)?);
        Ok(())
    }

    /// Update positions, and colours if given, of the current mesh (same vertex count); the
    /// texture coordinates stay as they are.
    pub fn update(&mut self, positions: &[f32], colors: Option<&[f32]>) -> Result<(), String> {
        let mesh = self.mesh.as_ref().ok_or_else(no_mesh)?;
        mesh.set_positions(&self.gpu.queue, positions)?;
        if let Some(c) = colors {
            mesh.set_colors(&self.gpu.queue, c)?;
        }
        Ok(())
    }

    pub fn set_uvs(&mut self, uvs: &[f32]) -> Result<(), String> {
        self.mesh.as_mut().ok_or_else(no_mesh)?.set_uvs(&self.gpu.queue, uvs)
    }

    pub fn set_solid_reference(&mut self, positions: &[f32]) -> Result<(), String> {
        self.mesh.as_mut().ok_or_else(no_mesh)?.set_solid_reference(&self.gpu.queue, positions)
    }

    /// Cells of the checker (and grid lines) per unit of texture coordinate; finite and > 0.
    pub fn set_checker_scale(&mut self, scale: f32) -> Result<(), String> {
        if !(scale.is_finite() && scale > 0.0) {
            return Err(format!("checker scale must be a positive number, got {scale}"));
        }
        self.checker_scale = scale;
        Ok(())
    }

    /// `"uv"` or `"solid"`: what the current mesh's texture coordinates are (`""` without a mesh).
    pub fn texture_coordinates(&self) -> &'static str {
        match self.mesh.as_ref().map(|m| m.tex) {
            Some(TexCoords::Uv) => "uv",
            Some(TexCoords::Solid) => "solid",
            None => "",
        }
    }

    /// Frame the camera on a bounding sphere of `positions` (box centre, largest distance from it;
    /// non-finite coordinates ignored).
    pub fn fit(&mut self, positions: &[f32]) {
        let finite = || positions.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2])).filter(|p| p.is_finite());
        let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
        for p in finite() {
            lo = lo.min(p);
            hi = hi.max(p);
        }
        if lo.x <= hi.x {
            let c = (lo + hi) * 0.5;
            let r = finite().map(|p| (p - c).length()).fold(0.0f32, f32::max);
            let aspect = self.gpu.config.width as f32 / self.gpu.config.height.max(1) as f32;
            self.camera.fit(c, r, aspect);
        }
    }

    pub fn resize(&mut self, w: u32, h: u32) {
        let (w, h) = (w.max(1), h.max(1));
        let config = &mut self.gpu.config;
        if w == config.width && h == config.height {
            return;
        }
        config.width = w;
        config.height = h;
        self.gpu.surface.configure(&self.gpu.device, config);
        self.depth = depth_view(&self.gpu.device, w, h);
    }

    fn globals(&self) -> Globals {
        let config = &self.gpu.config;
        let aspect = config.width as f32 / config.height as f32;
        let eye = self.camera.eye();
        let to_eye = (eye - self.camera.target).normalize_or_zero();
        let right = Vec3::Y.cross(to_eye).normalize_or_zero();
        let light = (to_eye * 0.6 + right * 0.8 + Vec3::Y * 0.9).normalize_or_zero();
        let tex = self.mesh.as_ref().map_or(TexCoords::Solid, |m| m.tex);
        Globals {
            view_proj: self.camera.view_proj(aspect).to_cols_array_2d(),
            eye: [eye.x, eye.y, eye.z, 1.0],
            light_dir: [light.x, light.y, light.z, 0.0],
            params: params(self.gpu.shader_srgb, self.shading, self.checker_scale, tex),
        }
    }

    /// The clear colour for the swapchain: given in sRGB; an sRGB swapchain expects linear values.
    fn clear_color(&self) -> wgpu::Color {
        let srgb = self.gpu.shader_srgb;
        let [r, g, b] = self.clear.map(|c| if srgb { c } else { ((c + 0.055) / 1.055).powf(2.4) });
        wgpu::Color { r, g, b, a: 1.0 }
    }

    pub fn render(&mut self) -> Result<(), String> {
        let frame = match self.gpu.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.gpu.surface.configure(&self.gpu.device, &self.gpu.config);
                return Ok(());
            }
            _ => return Ok(()),
        };
        self.gpu.queue.write_buffer(&self.pipelines.globals, 0, bytemuck::bytes_of(&self.globals()));
        if let (Some(mesh), true) = (&mut self.mesh, self.wireframe) {
            mesh.require_edges(&self.gpu.device);
        }
        let view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());
        let mut encoder =
            self.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("mesh pass"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Clear(self.clear_color()), store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.depth,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            if let Some(mesh) = &self.mesh {
                pass.set_pipeline(&self.pipelines.surface);
                pass.set_bind_group(0, &self.pipelines.bind_group, &[]);
                pass.set_vertex_buffer(0, mesh.geometry.slice(..));
                pass.set_vertex_buffer(1, mesh.colors.slice(..));
                pass.set_vertex_buffer(2, mesh.texcoords.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, 0..1);
                if let Some((buf, count)) = mesh.edges().filter(|_| self.wireframe) {
                    pass.set_pipeline(&self.pipelines.lines);
                    pass.set_index_buffer(buf.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..count, 0, 0..1);
                }
            }
        }
        self.gpu.queue.submit(Some(encoder.finish()));
        self.gpu.queue.present(frame);
        Ok(())
    }
}
