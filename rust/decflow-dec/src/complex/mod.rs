//! Abstract simplicial complexes of dimension ≤ 3 (seed Def 1.4.1).
//!
//! A [`SimplicialComplex`] is built from a list of (maximal) simplices given as
//! vertex-index lists; every face of every simplex is added (Def 1.4.1 (1)).
//! Condition (2) of Def 1.4.1 (intersections are common faces) holds automatically
//! for abstract complexes: a simplex *is* its vertex set.
//!
//! **Canonical orientation** ([conv §2]): a k-simplex is stored as its vertices in
//! strictly increasing index order `[v0 < v1 < … < vk]`, and that order is its
//! orientation. The simplices of each dimension are sorted lexicographically; the
//! position in that list is the simplex index. (A [`crate::mesh::TriangleMesh`] uses a
//! different edge numbering/orientation — the DDG one — see [conv §3].)

mod boundary;
mod build;

pub use build::ComplexError;

/// A simplicial complex of dimension ≤ 3 with all faces present.
#[derive(Clone, Debug)]
pub struct SimplicialComplex {
    /// `simplices[k]` = flat list of (k+1)-tuples, lexicographically sorted.
    pub(crate) simplices: Vec<Vec<u32>>,
    /// number of vertices (the vertex set is `0..n_vertices`, all present).
    pub(crate) n_vertices: usize,
}

impl SimplicialComplex {
    /// Dimension = largest k with a k-simplex (0 for a complex of points only).
    pub fn dim(&self) -> usize {
        self.simplices.len() - 1
    }
    /// Number of k-simplices (0 for k > dim).
    pub fn count(&self, k: usize) -> usize {
        if k == 0 {
            return self.n_vertices;
        }
        self.simplices.get(k).map_or(0, |s| s.len() / (k + 1))
    }
    /// The f-vector (n₀, n₁, …, n_dim).
    pub fn f_vector(&self) -> Vec<usize> {
        (0..=self.dim()).map(|k| self.count(k)).collect()
    }
    /// Euler characteristic χ = Σ (−1)ᵏ nₖ.
    pub fn euler_characteristic(&self) -> i64 {
        self.f_vector().iter().enumerate().map(|(k, &n)| if k % 2 == 0 { n as i64 } else { -(n as i64) }).sum()
    }
    /// Vertices of k-simplex `i`, increasing (canonical orientation).
    ///
    /// Panics if `k > dim` or `i ≥ count(k)` (index out of range).
    pub fn simplex(&self, k: usize, i: usize) -> &[u32] {
        &self.simplices[k][i * (k + 1)..(i + 1) * (k + 1)]
    }
    /// Index of the simplex with the given vertex set (any order), or `None`.
    /// O(log nₖ) binary search.
    pub fn index_of(&self, vertices: &[u32]) -> Option<usize> {
        let k = vertices.len().checked_sub(1)?;
        if k > self.dim() {
            return None;
        }
        let mut key = [0u32; 4];
        key[..=k].copy_from_slice(vertices);
        key[..=k].sort_unstable();
        let list = &self.simplices[k];
        let n = list.len() / (k + 1);
        let (mut lo, mut hi) = (0usize, n);
        while lo < hi {
            let mid = (lo + hi) / 2;
            match list[mid * (k + 1)..(mid + 1) * (k + 1)].cmp(&key[..=k]) {
                std::cmp::Ordering::Less => lo = mid + 1,
                std::cmp::Ordering::Greater => hi = mid,
                std::cmp::Ordering::Equal => return Some(mid),
            }
        }
        None
    }
    /// Betti numbers β₀..β_dim over ℚ ([`crate::homology`]).
    pub fn betti_numbers(&self) -> Vec<usize> {
        let bs: Vec<_> = (1..=self.dim()).map(|k| self.boundary_int(k)).collect();
        crate::homology::betti_from_boundaries(&self.f_vector(), &bs)
    }
}
