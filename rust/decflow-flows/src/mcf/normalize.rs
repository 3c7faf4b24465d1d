//! Normalisation helpers (flows-spec §3.4): centroid of the referenced vertices and the
//! similarity x ↦ target + β (x − c) applied to them (unreferenced vertices never move).

/// Mean of the positions of the vertices with `referenced[i]` (origin if none).
pub(crate) fn centroid(p: &[[f64; 3]], referenced: &[bool]) -> [f64; 3] {
    let mut s = [0.0f64; 3];
    let mut k = 0usize;
    for (q, &r) in p.iter().zip(referenced) {
        if r {
            for c in 0..3 {
                s[c] += q[c];
            }
            k += 1;
        }
    }
    if k == 0 {
        return [0.0; 3];
    }
    [s[0] / k as f64, s[1] / k as f64, s[2] / k as f64]
}

/// x ← target + β (x − c) on the referenced vertices.
pub(crate) fn similarity(p: &mut [[f64; 3]], referenced: &[bool], c: [f64; 3], beta: f64, target: [f64; 3]) {
    for (q, &r) in p.iter_mut().zip(referenced) {
        if r {
            for k in 0..3 {
                q[k] = target[k] + beta * (q[k] - c[k]);
            }
        }
    }
}
