//! Drawing-only geometry of a triangle list: per-vertex normals for shading and the edge list of
//! the wireframe. The kernels have their own normals and edges for the flows.

/// Per-vertex normals: the area-weighted sum of face normals (a cross product's length is twice
/// the face area, so summing raw cross products weights by area), normalised; +z where the sum
/// vanishes or is not finite. Triangles with an out-of-range index are skipped.
pub fn vertex_normals(positions: &[f32], indices: &[u32]) -> Vec<f32> {
    let n = positions.len() / 3;
    let mut out = vec![0.0f32; n * 3];
    let p = |i: usize| [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]];
    for t in indices.chunks_exact(3) {
        let (a, b, c) = (t[0] as usize, t[1] as usize, t[2] as usize);
        if a >= n || b >= n || c >= n {
            continue;
        }
        let (pa, pb, pc) = (p(a), p(b), p(c));
        let u = [pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]];
        let v = [pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]];
        let cr = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        if !(cr[0].is_finite() && cr[1].is_finite() && cr[2].is_finite()) {
            continue;
        }
        for &i in &[a, b, c] {
            for k in 0..3 {
                out[3 * i + k] += cr[k];
            }
        }
    }
    for v in out.chunks_exact_mut(3) {
        let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if len > 0.0 && len.is_finite() {
            v.iter_mut().for_each(|x| *x /= len);
        } else {
            v.copy_from_slice(&[0.0, 0.0, 1.0]);
        }
    }
    out
}

/// Unique undirected edges of a triangle list, as a line-list index buffer (sorted pairs).
pub fn edge_list(indices: &[u32]) -> Vec<u32> {
    let mut e: Vec<(u32, u32)> = indices
        .chunks_exact(3)
        .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
        .map(|(a, b)| (a.min(b), a.max(b)))
        .collect();
    e.sort_unstable();
    e.dedup();
    e.into_iter().flat_map(|(a, b)| [a, b]).collect()
}

/// Render vertices that are copies of one mesh vertex: a texture seam splits a vertex into copies
/// with their own texture coordinates (docs/conventions.md#conv-texture-seams). Normals are summed
/// over the faces of every copy and each edge is drawn once, so a seam leaves no crease in the
/// lighting and no doubled line in the wireframe.
#[derive(Debug)]
pub struct Weld {
    /// Per render vertex, its group (the mesh vertex, renumbered 0..groups).
    group: Vec<u32>,
    /// Per group, its first render vertex.
    first: Vec<u32>,
}

impl Weld {
    /// The weld of `ids` (the mesh vertex of each of the `n` render vertices); `None` when `ids` is
    /// empty (every render vertex its own). Errors when `ids` does not have one entry per vertex.
    pub fn new(ids: &[u32], n: usize) -> Result<Option<Weld>, String> {
        if ids.is_empty() {
            return Ok(None);
        }
        if ids.len() != n {
            return Err(format!("the vertex map must have one entry per vertex ({n}), got {}", ids.len()));
        }
        let mut index = std::collections::HashMap::with_capacity(n);
        let mut first = Vec::new();
        let group = ids
            .iter()
            .enumerate()
            .map(|(i, id)| {
                *index.entry(*id).or_insert_with(|| {
                    first.push(i as u32);
                    first.len() as u32 - 1
                })
            })
            .collect();
        Ok(Some(Weld { group, first }))
    }

    /// [`vertex_normals`] summed per group: every copy of a vertex gets the same normal.
    pub fn normals(&self, positions: &[f32], indices: &[u32]) -> Vec<f32> {
        let mut p = vec![0.0f32; 3 * self.first.len()];
        for (g, &i) in self.first.iter().enumerate() {
            p[3 * g..3 * g + 3].copy_from_slice(&positions[3 * i as usize..3 * i as usize + 3]);
        }
        let welded: Vec<u32> =
            indices.iter().map(|&i| self.group.get(i as usize).copied().unwrap_or(u32::MAX)).collect();
        let n = vertex_normals(&p, &welded);
        self.group.iter().flat_map(|&g| n[3 * g as usize..3 * g as usize + 3].to_vec()).collect()
    }

    /// [`edge_list`] with the copies of a vertex as one: each edge once, between first copies.
    pub fn edges(&self, indices: &[u32]) -> Vec<u32> {
        let welded: Vec<u32> = indices.iter().map(|&i| self.group[i as usize]).collect();
        edge_list(&welded).into_iter().map(|g| self.first[g as usize]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normals_of_a_unit_square_point_up_and_weigh_by_area() {
        // Two triangles in z = 0, counter-clockwise seen from +z.
        let p = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0];
        let n = vertex_normals(&p, &[0, 1, 2, 0, 2, 3]);
        for v in n.chunks_exact(3) {
            assert_eq!(v, [0.0, 0.0, 1.0]);
        }
        // At vertex 0: a triangle of area 1/2 with normal +z and one of area 50 with normal +x;
        // the sum (100, 0, 1) weighs them by area.
        let q = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 10.0, 0.0, 10.0, 0.0];
        let n = vertex_normals(&q, &[0, 1, 2, 0, 4, 3]);
        assert!((n[2] / n[0] - 0.01).abs() < 1e-6 && n[1] == 0.0, "{:?}", &n[..3]);
        assert_eq!(&n[3..6], [0.0, 0.0, 1.0]);
        // A vertex on no face gets the default.
        let n = vertex_normals(&[0.0; 6], &[]);
        assert_eq!(n, [0.0, 0.0, 1.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn edges_of_two_triangles_sharing_one() {
        assert_eq!(edge_list(&[0, 1, 2, 2, 1, 3]), [0, 1, 0, 2, 1, 2, 1, 3, 2, 3]);
        assert_eq!(edge_list(&[]), Vec::<u32>::new());
    }

    #[test]
    fn a_welded_seam_has_one_normal_per_vertex_and_no_doubled_edge() {
        // A bent strip of two squares, x from 0 to 2, folded up at x = 1, drawn with the middle
        // column split (render vertices 2, 3 copy 6, 7): welded, the copies share the normal of the
        // whole fan; unwelded, each copy has only its side's normal.
        let p = [
            0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, // left square
            2.0, 0.0, 1.0, 2.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, // right square, copies last
        ];
        let tri = [0, 2, 3, 0, 3, 1, 6, 4, 5, 6, 5, 7];
        let ids = [0, 1, 2, 3, 4, 5, 2, 3];
        let weld = Weld::new(&ids, 8).unwrap().unwrap();
        let n = weld.normals(&p, &tri);
        let plain = vertex_normals(&p, &tri);
        assert_ne!(plain[6..9], plain[18..21], "unwelded, the seam copies differ");
        assert_eq!(n[6..9], n[18..21]);
        assert_eq!(n[9..12], n[21..24]);
        let welded_plain = vertex_normals(&p[..18], &[0, 2, 3, 0, 3, 1, 2, 4, 5, 2, 5, 3]);
        for k in 0..18 {
            assert!((n[k] - welded_plain[k]).abs() < 1e-6, "{k}: {} vs {}", n[k], welded_plain[k]);
        }
        // the seam edge (2, 3) and its copy (6, 7) are one line
        assert_eq!(edge_list(&tri).len() / 2, 10);
        assert_eq!(weld.edges(&tri).len() / 2, 9);
        assert!(Weld::new(&[], 8).unwrap().is_none());
        assert!(Weld::new(&ids[..7], 8).unwrap_err().contains("one entry per vertex (8)"));
    }
}
