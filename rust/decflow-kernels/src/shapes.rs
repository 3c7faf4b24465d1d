//! Generated shapes for examples, tests and benchmarks (the project's own meshes).

/// Unit icosphere with `level` subdivisions (see `dec::generate::surfaces::icosphere`), as plain
/// positions and faces.
pub fn icosphere(level: u32) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let (mesh, p) = crate::dec::generate::surfaces::icosphere(level);
    (p, mesh.faces().to_vec())
}

/// A bumpy blob: the unit icosphere displaced radially by smooth, asymmetric low-frequency bumps,
/// r(x) = 1 + amplitude · (sin 3x·cos 2y + 0.6 sin(2z + 1) + 0.4 cos(4x + y)) / 2.
/// Used as the viewer's test mesh (a sphere looks the same from every side) and as an example.
pub fn bumpy_sphere(level: u32, amplitude: f64) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let (mut p, f) = icosphere(level);
    for v in &mut p {
        let [x, y, z] = *v;
        let bump = ((3.0 * x).sin() * (2.0 * y).cos() + 0.6 * (2.0 * z + 1.0).sin() + 0.4 * (4.0 * x + y).cos()) / 2.0;
        let r = 1.0 + amplitude * bump;
        *v = [x * r, y * r, z * r];
    }
    (p, f)
}
