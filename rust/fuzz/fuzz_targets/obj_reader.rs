//! Any bytes → the OBJ reader; whatever parses goes through the mesh, diagnostics and operators,
//! which must return finite values or an error, never panic.
#![no_main]
use decflow_dec::{diagnostics, obj, operators};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(parsed) = obj::read_obj(data) else { return };
    let Ok((mesh, p)) = parsed.to_mesh() else { return };
    let info = diagnostics::diagnose(&mesh, Some(&p));
    assert_eq!(info.euler_characteristic, info.betti[0] as i64 - info.betti[1] as i64 + info.betti[2] as i64);
    if let Ok(l) = operators::laplacian::cotan_laplacian(&mesh, &p) {
        assert!(l.values().iter().all(|v| v.is_finite()));
    }
    if let Ok(s) = operators::hodge::star0_diag(&mesh, &p, operators::hodge::DualArea::Barycentric) {
        assert!(s.iter().all(|v| v.is_finite()));
    }
    let text = obj::write_obj(&p, mesh.faces());
    let again = obj::read_obj_str(&text).expect("written OBJ must read back");
    assert_eq!(again.faces, mesh.faces());
});
