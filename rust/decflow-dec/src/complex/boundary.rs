//! Boundary ∂ₖ and coboundary dₖ of a [`SimplicialComplex`] ([conv §3]).
//!
//! For the canonical oriented simplex [v0 < … < vk],
//! ∂[v0,…,vk] = Σᵢ (−1)ⁱ [v0,…,v̂ᵢ,…,vk]   (seed §1.4, Def 1.4.3 and the boundary
//! operator of [Desbrun et al. 2008]). For an edge [a<b]: ∂ = b − a, so
//! d₀ = ∂₁ᵀ has −1 at the tail a and +1 at the head b, as in the DDG fixtures.

use super::SimplicialComplex;
use crate::intmatrix::IntMatrix;
use nalgebra_sparse::CscMatrix;

impl SimplicialComplex {
    /// Signed facets of k-simplex `i` (k ≥ 1): `(index of (k−1)-face, ±1)`,
    /// face i omitted ↦ sign (−1)ⁱ. Panics if k = 0 or out of range.
    pub fn facets(&self, k: usize, i: usize) -> Vec<(usize, i32)> {
        let s = self.simplex(k, i);
        (0..=k)
            .map(|omit| {
                let mut f = [0u32; 3];
                let mut t = 0;
                for (q, &v) in s.iter().enumerate() {
                    if q != omit {
                        f[t] = v;
                        t += 1;
                    }
                }
                let idx = self.index_of(&f[..k]).expect("faces are present (Def 1.4.1)");
                (idx, if omit % 2 == 0 { 1 } else { -1 })
            })
            .collect()
    }

    /// ∂ₖ as an exact integer matrix, n_{k−1} × n_k (k = 1..=dim; for k = 0 or
    /// k > dim an empty matrix of the right shape).
    pub fn boundary_int(&self, k: usize) -> IntMatrix {
        if k == 0 || k > self.dim() {
            return IntMatrix::from_triplets(self.count(k.saturating_sub(1)), self.count(k), &[]);
        }
        let mut t = Vec::with_capacity(self.count(k) * (k + 1));
        for i in 0..self.count(k) {
            for (f, s) in self.facets(k, i) {
                t.push((f, i, s));
            }
        }
        IntMatrix::from_triplets(self.count(k - 1), self.count(k), &t)
    }

    /// ∂ₖ as `CscMatrix<f64>` (entries ±1).
    pub fn boundary(&self, k: usize) -> CscMatrix<f64> {
        self.boundary_int(k).to_csc()
    }

    /// Coboundary dₖ = ∂ₖ₊₁ᵀ, n_{k+1} × n_k, exact.
    pub fn coboundary_int(&self, k: usize) -> IntMatrix {
        self.boundary_int(k + 1).transpose()
    }

    /// Coboundary dₖ = ∂ₖ₊₁ᵀ as `CscMatrix<f64>`.
    pub fn coboundary(&self, k: usize) -> CscMatrix<f64> {
        self.coboundary_int(k).to_csc()
    }
}
