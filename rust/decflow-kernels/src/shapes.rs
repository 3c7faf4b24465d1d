//! Generated shapes for examples, tests and benchmarks (the project's own meshes).

/// Unit icosphere with `level` subdivisions (see `dec::generate::surfaces::icosphere`), as plain
/// positions and faces.
pub fn icosphere(level: u32) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let (mesh, p) = crate::dec::generate::surfaces::icosphere(level);
    (p, mesh.faces().to_vec())
}
