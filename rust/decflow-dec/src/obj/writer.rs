//! OBJ writer: `v x y z` with Rust's shortest round-trip `f64` formatting (`{:?}`,
//! so reading the file back gives bit-identical coordinates), then `f a b c` with
//! 1-based indices ([conv §10]).

/// Writes positions and triangles as OBJ text.
pub fn write_obj(positions: &[[f64; 3]], faces: &[[u32; 3]]) -> String {
    use std::fmt::Write;
    let mut s = String::with_capacity(positions.len() * 40 + faces.len() * 20);
    s.push_str("# written by decflow-dec\n");
    for p in positions {
        let _ = writeln!(s, "v {:?} {:?} {:?}", p[0], p[1], p[2]);
    }
    for f in faces {
        let _ = writeln!(s, "f {} {} {}", f[0] as u64 + 1, f[1] as u64 + 1, f[2] as u64 + 1);
    }
    s
}
