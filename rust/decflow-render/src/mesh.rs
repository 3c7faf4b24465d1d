//! The GPU buffers of one mesh. Three vertex streams, so each is written only when it changes:
//! geometry (position + normal, every flow step), colours (when a colour map changes) and texture
//! coordinates (once per mesh: the pattern stays attached to the input as the positions move).

use crate::geometry::{edge_list, vertex_normals, Weld};
use crate::shading::{solid_coords, uv_coords, TexCoords};
use wgpu::util::DeviceExt;

/// The colour of `Shading::Plain` and of a mesh without per-vertex colours (linear RGB).
pub const BASE_COLOR: [f32; 3] = [0.80, 0.62, 0.38];

/// Vertex stream layouts, in the order of the shader's `@location`s: 0 position, 1 normal (stream
/// 0), 2 colour (stream 1), 3 texture coordinate (stream 2).
pub const STREAMS: [wgpu::VertexBufferLayout<'static>; 3] = [
    wgpu::VertexBufferLayout {
        array_stride: 24,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
    },
    wgpu::VertexBufferLayout {
        array_stride: 12,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![2 => Float32x3],
    },
    wgpu::VertexBufferLayout {
        array_stride: 12,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![3 => Float32x3],
    },
];

pub struct MeshBuffers {
    pub geometry: wgpu::Buffer,
    pub colors: wgpu::Buffer,
    pub texcoords: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
    /// The wireframe's line list and its index count, made on first use ([`Self::require_edges`]):
    /// most views never draw it, and for a 2M-triangle mesh it is 0.2 s of the main thread.
    edges: Option<(wgpu::Buffer, u32)>,
    pub tex: TexCoords,
    /// Kept for the normals of later position updates.
    triangles: Vec<u32>,
    /// Render vertices that copy one mesh vertex (a texture seam), for the normals.
    weld: Option<Weld>,
    pub n_vertices: usize,
}

/// Interleaved position + normal per vertex (normals summed over the copies of a welded vertex).
fn geometry(positions: &[f32], triangles: &[u32], weld: Option<&Weld>) -> Vec<f32> {
    let normals = weld.map_or_else(|| vertex_normals(positions, triangles), |w| w.normals(positions, triangles));
    positions
        .chunks_exact(3)
        .zip(normals.chunks_exact(3))
        .flat_map(|(p, n)| [p[0], p[1], p[2], n[0], n[1], n[2]])
        .collect()
}

/// The given colours, or the base colour for every vertex when `colors` is empty.
fn color_data(colors: &[f32], n: usize) -> Vec<f32> {
    if colors.is_empty() {
        BASE_COLOR.repeat(n)
    } else {
        colors.to_vec()
    }
}

/// Checks shared by every upload: `what` has `per` numbers per vertex (or is empty when `optional`).
pub fn check_len(data: &[f32], per: usize, n: usize, what: &str, optional: bool) -> Result<(), String> {
    if (optional && data.is_empty()) || data.len() == per * n {
        Ok(())
    } else {
        Err(format!("{what} must have {per} numbers per vertex ({} for {n} vertices), got {}", per * n, data.len()))
    }
}

impl MeshBuffers {
    /// New buffers for a mesh. `colors` rgb per vertex or empty; `uvs` (u, v) per vertex or empty,
    /// in which case the texture coordinates are the solid coordinates of `positions`; `weld` the
    /// mesh vertex of each vertex where a texture seam split vertices into copies, or empty.
    pub fn new(
        device: &wgpu::Device,
        positions: &[f32],
        indices: &[u32],
        colors: &[f32],
        uvs: &[f32],
        weld: &[u32],
    ) -> Result<Self, String> {
        if positions.len() % 3 != 0 || indices.len() % 3 != 0 {
            return Err("positions and indices must come in triples".into());
        }
        let n = positions.len() / 3;
        if let Some(bad) = indices.iter().find(|&&i| i as usize >= n) {
            return Err(format!("index {bad} out of range for {n} vertices"));
        }
        check_len(colors, 3, n, "colors", true)?;
        check_len(uvs, 2, n, "uvs", true)?;
        let (tex, coords) =
            if uvs.is_empty() { (TexCoords::Solid, solid_coords(positions)) } else { (TexCoords::Uv, uv_coords(uvs)) };
        let weld = Weld::new(weld, n)?;
        let buffer = |label: &str, contents: &[u8], usage: wgpu::BufferUsages| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
        };
        let vertex = wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST;
        Ok(MeshBuffers {
            geometry: buffer("geometry", bytemuck::cast_slice(&geometry(positions, indices, weld.as_ref())), vertex),
            colors: buffer("colors", bytemuck::cast_slice(&color_data(colors, n)), vertex),
            texcoords: buffer("texcoords", bytemuck::cast_slice(&coords), vertex),
            indices: buffer("indices", bytemuck::cast_slice(indices), wgpu::BufferUsages::INDEX),
            index_count: indices.len() as u32,
            edges: None,
            tex,
            triangles: indices.to_vec(),
            weld,
            n_vertices: n,
        })
    }

    /// Makes the wireframe's line list (each edge once, the copies of a welded vertex as one) if
    /// this is the first call.
    pub fn require_edges(&mut self, device: &wgpu::Device) {
        if self.edges.is_some() {
            return;
        }
        let edges = self.weld.as_ref().map_or_else(|| edge_list(&self.triangles), |w| w.edges(&self.triangles));
        let contents = bytemuck::cast_slice(&edges);
        let b = device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some("edges"), contents, usage: wgpu::BufferUsages::INDEX });
        self.edges = Some((b, edges.len() as u32));
    }

    /// The wireframe's line list and its index count, once [`Self::require_edges`] made it.
    pub fn edges(&self) -> Option<(&wgpu::Buffer, u32)> {
        self.edges.as_ref().map(|(b, n)| (b, *n))
    }

    /// New positions (same vertex count): rewrites the geometry stream only.
    pub fn set_positions(&self, queue: &wgpu::Queue, positions: &[f32]) -> Result<(), String> {
        check_len(positions, 3, self.n_vertices, "positions", false)?;
        queue.write_buffer(
            &self.geometry,
            0,
            bytemuck::cast_slice(&geometry(positions, &self.triangles, self.weld.as_ref())),
        );
        Ok(())
    }

    /// New colours (rgb per vertex; empty means the base colour).
    pub fn set_colors(&self, queue: &wgpu::Queue, colors: &[f32]) -> Result<(), String> {
        check_len(colors, 3, self.n_vertices, "colors", true)?;
        queue.write_buffer(&self.colors, 0, bytemuck::cast_slice(&color_data(colors, self.n_vertices)));
        Ok(())
    }

    /// Surface texture coordinates, (u, v) per vertex.
    pub fn set_uvs(&mut self, queue: &wgpu::Queue, uvs: &[f32]) -> Result<(), String> {
        check_len(uvs, 2, self.n_vertices, "uvs", false)?;
        queue.write_buffer(&self.texcoords, 0, bytemuck::cast_slice(&uv_coords(uvs)));
        self.tex = TexCoords::Uv;
        Ok(())
    }

    /// Solid texture coordinates from reference positions (xyz per vertex), e.g. the input mesh.
    pub fn set_solid_reference(&mut self, queue: &wgpu::Queue, positions: &[f32]) -> Result<(), String> {
        check_len(positions, 3, self.n_vertices, "reference positions", false)?;
        queue.write_buffer(&self.texcoords, 0, bytemuck::cast_slice(&solid_coords(positions)));
        self.tex = TexCoords::Solid;
        Ok(())
    }
}
