//! OBJ reader/writer: accepted syntax, round trip, and malformed inputs.
mod common;
use decflow_dec::obj::{read_obj, read_obj_str, write_obj, ObjErrorKind};

#[test]
fn accepts_the_documented_syntax() {
    let text = "\u{feff}# comment\r\nmtllib x.mtl\r\no thing\r\nv 0 0 0 1\r\nv 1 0 0\r\nv 1 1 0 # trailing\r\nv 0 1 0\r\nvt 0 0\r\nvn 0 0 1\r\ng grp\r\ns off\r\nusemtl m\r\n\r\nf 1/1/1 2/1/1 3/1/1 4/1/1\r\nf -4//1 -2//1 -1//1\r\nl 1 2\r\np 1\r\nfoo bar\r\n";
    let d = read_obj_str(text).unwrap();
    assert_eq!(d.positions.len(), 4);
    assert_eq!(d.faces, vec![[0, 1, 2], [0, 2, 3], [0, 2, 3]]);
    assert_eq!(d.polygon_count, 2);
    assert_eq!(d.warning_count, 1);
    assert_eq!(d.warnings[0].line, 18);
    assert!(d.warnings[0].message.contains("foo"));
}

#[test]
fn round_trip_is_exact() {
    let mut r = common::Rng::new(5);
    let p: Vec<[f64; 3]> = (0..50).map(|_| [r.f64() * 1e-7, (r.f64() - 0.5) * 1e9, 1.0 / 3.0 + r.f64()]).collect();
    let f: Vec<[u32; 3]> = (0..40).map(|i| [i, i + 1, i + 2]).collect();
    let d = read_obj_str(&write_obj(&p, &f)).unwrap();
    assert_eq!(d.positions, p);
    assert_eq!(d.faces, f);
}

fn fails(text: &[u8], line: usize, kind: ObjErrorKind, words: &str) {
    let e = read_obj(text).expect_err("must fail");
    assert_eq!(e.line, line, "{e}");
    assert_eq!(e.kind, kind, "{e}");
    assert!(e.message.contains(words), "message '{}' should mention '{words}'", e.message);
    if line > 0 {
        assert!(e.to_string().contains(&format!("line {line}")));
    }
}

#[test]
fn malformed_inputs_name_line_and_problem() {
    fails(b"v 0 0 0\nv 1 0 x\nv 0 1 0\nf 1 2 3\n", 2, ObjErrorKind::BadNumber, "'x'");
    fails(b"v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n", 3, ObjErrorKind::BadNumber, "not finite");
    fails(b"v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n", 2, ObjErrorKind::BadNumber, "not finite");
    fails(b"v 0 0\n", 1, ObjErrorKind::BadVertex, "2 coordinates");
    fails(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4, ObjErrorKind::BadIndex, "out of range");
    fails(b"v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 0\n", 5, ObjErrorKind::BadIndex, "index 0");
    fails(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", 4, ObjErrorKind::BadIndex, "relative");
    fails(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", 4, ObjErrorKind::ShortFace, "2 vertices");
    fails(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 a\n", 4, ObjErrorKind::BadIndex, "'a'");
    fails(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n", 4, ObjErrorKind::BadIndex, "form");
    fails(b"v 0 0 0\n\xff\xfe\x00garbage\nf 1 1 1\n", 2, ObjErrorKind::NotText, "UTF-8");
    fails(b"v 0 0 0\nv 1 \x01\x02 0\n", 2, ObjErrorKind::NotText, "control");
    fails(b"", 0, ObjErrorKind::Empty, "empty");
    fails(b"# only a comment\n\n", 0, ObjErrorKind::Empty, "empty");
    fails(b"v 0 0 0\nv 1 0 0\n", 0, ObjErrorKind::NoFaces, "no faces");
}

#[test]
fn never_panics_on_garbage() {
    let mut r = common::Rng::new(99);
    let alphabet = b"vf /-0123456789.e#\n\r\t nanif\xff";
    for _ in 0..2000 {
        let len = r.range(200);
        let bytes: Vec<u8> = (0..len).map(|_| alphabet[r.range(alphabet.len())]).collect();
        let _ = read_obj(&bytes);
    }
}
