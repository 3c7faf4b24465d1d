//! Typed chains and cochains (seed Def 1.4.3 and 1.4.4; [conv §4]).
//!
//! * [`Chain<K>`]: a k-chain, an integer coefficient per oriented k-cell
//!   (Def 1.4.3: c(σ̄) = −c(σ) is implied by storing one value per cell in its
//!   canonical orientation).
//! * [`Cochain<K>`]: a real-valued k-cochain, the dual object (Def 1.4.4, G = ℝ),
//!   a discrete k-form.
//!
//! The degree is a const generic, so adding a 1-cochain to a 2-cochain does not
//! compile. `d` maps `Cochain<K> → Cochain<K+1>` and `boundary` maps
//! `Chain<K> → Chain<K−1>` (impls written out for K = 0, 1, 2 / K = 1, 2, 3 because
//! `K + 1` in a const generic needs an unstable feature). Stokes:
//! ⟨dω, c⟩ = ⟨ω, ∂c⟩ ([`pair`]).
//!
//! Chains and cochains do not remember their complex; operations taking a
//! `cx: &impl CellComplex` panic if the length differs from the number of cells.

use crate::cells::CellComplex;
use std::ops::{Add, Mul, Neg, Sub};

/// An integer k-chain: `coeffs[i]` is the coefficient of k-cell i.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Chain<const K: usize> {
    /// One coefficient per k-cell.
    pub coeffs: Vec<i64>,
}

/// A real k-cochain: `values[i]` = ω(k-cell i).
#[derive(Clone, Debug, PartialEq)]
pub struct Cochain<const K: usize> {
    /// One value per k-cell.
    pub values: Vec<f64>,
}

impl<const K: usize> Chain<K> {
    /// The zero chain on `cx`.
    pub fn zeros(cx: &impl CellComplex) -> Self {
        Chain { coeffs: vec![0; cx.cell_count(K)] }
    }
    /// Wraps coefficients; `None` if the length is not the number of K-cells.
    pub fn from_vec(cx: &impl CellComplex, coeffs: Vec<i64>) -> Option<Self> {
        (coeffs.len() == cx.cell_count(K)).then_some(Chain { coeffs })
    }
    /// The elementary chain 1·σᵢ. Panics if `i` is out of range.
    pub fn basis(cx: &impl CellComplex, i: usize) -> Self {
        let mut c = Self::zeros(cx);
        c.coeffs[i] = 1;
        c
    }
}

impl<const K: usize> Cochain<K> {
    /// The zero cochain on `cx`.
    pub fn zeros(cx: &impl CellComplex) -> Self {
        Cochain { values: vec![0.0; cx.cell_count(K)] }
    }
    /// Wraps values; `None` if the length is not the number of K-cells.
    pub fn from_vec(cx: &impl CellComplex, values: Vec<f64>) -> Option<Self> {
        (values.len() == cx.cell_count(K)).then_some(Cochain { values })
    }
}

/// The pairing ⟨ω, c⟩ = Σᵢ ω(σᵢ)·c(σᵢ) (Def 1.4.4: a cochain evaluated on a chain).
/// Panics if the lengths differ.
pub fn pair<const K: usize>(w: &Cochain<K>, c: &Chain<K>) -> f64 {
    assert_eq!(w.values.len(), c.coeffs.len(), "pairing of cochain and chain of different sizes");
    w.values.iter().zip(&c.coeffs).map(|(&a, &b)| a * b as f64).sum()
}

fn check_len(n: usize, cx: &impl CellComplex, k: usize) {
    assert_eq!(n, cx.cell_count(k), "{k}-(co)chain length differs from the number of {k}-cells");
}

macro_rules! impl_d {
    ($k:literal, $k1:literal) => {
        impl Cochain<$k> {
            /// Coboundary d: (dω)(σ) = Σ_{facets τ of σ} [σ:τ] ω(τ), i.e. dₖ = ∂ₖ₊₁ᵀ
            /// ([conv §3]). Panics if the length is not n_k; returns a zero cochain of
            /// length 0 above the top dimension.
            pub fn d(&self, cx: &impl CellComplex) -> Cochain<$k1> {
                check_len(self.values.len(), cx, $k);
                let n = if $k1 > cx.top_dim() { 0 } else { cx.cell_count($k1) };
                let values = (0..n)
                    .map(|i| cx.facets_of($k1, i).iter().map(|&(f, s)| s as f64 * self.values[f]).sum())
                    .collect();
                Cochain { values }
            }
        }
    };
}
impl_d!(0, 1);
impl_d!(1, 2);
impl_d!(2, 3);

macro_rules! impl_boundary {
    ($k:literal, $k0:literal) => {
        impl Chain<$k> {
            /// Boundary ∂c = Σᵢ cᵢ ∂σᵢ ([conv §3]). Panics if the length is not n_k.
            pub fn boundary(&self, cx: &impl CellComplex) -> Chain<$k0> {
                check_len(self.coeffs.len(), cx, $k);
                let mut out = vec![0i64; cx.cell_count($k0)];
                for (i, &c) in self.coeffs.iter().enumerate() {
                    if c != 0 {
                        for (f, s) in cx.facets_of($k, i) {
                            out[f] += s as i64 * c;
                        }
                    }
                }
                Chain { coeffs: out }
            }
        }
    };
}
impl_boundary!(1, 0);
impl_boundary!(2, 1);
impl_boundary!(3, 2);

impl<const K: usize> Add for Chain<K> {
    type Output = Chain<K>;
    /// Panics if the lengths differ.
    fn add(self, o: Self) -> Self {
        assert_eq!(self.coeffs.len(), o.coeffs.len());
        Chain { coeffs: self.coeffs.iter().zip(&o.coeffs).map(|(a, b)| a + b).collect() }
    }
}
impl<const K: usize> Sub for Chain<K> {
    type Output = Chain<K>;
    fn sub(self, o: Self) -> Self {
        self + (-o)
    }
}
impl<const K: usize> Neg for Chain<K> {
    type Output = Chain<K>;
    fn neg(self) -> Self {
        Chain { coeffs: self.coeffs.iter().map(|a| -a).collect() }
    }
}
impl<const K: usize> Mul<Chain<K>> for i64 {
    type Output = Chain<K>;
    fn mul(self, c: Chain<K>) -> Chain<K> {
        Chain { coeffs: c.coeffs.iter().map(|a| self * a).collect() }
    }
}
impl<const K: usize> Add for Cochain<K> {
    type Output = Cochain<K>;
    /// Panics if the lengths differ.
    fn add(self, o: Self) -> Self {
        assert_eq!(self.values.len(), o.values.len());
        Cochain { values: self.values.iter().zip(&o.values).map(|(a, b)| a + b).collect() }
    }
}
impl<const K: usize> Sub for Cochain<K> {
    type Output = Cochain<K>;
    fn sub(self, o: Self) -> Self {
        self + (-o)
    }
}
impl<const K: usize> Neg for Cochain<K> {
    type Output = Cochain<K>;
    fn neg(self) -> Self {
        Cochain { values: self.values.iter().map(|a| -a).collect() }
    }
}
impl<const K: usize> Mul<Cochain<K>> for f64 {
    type Output = Cochain<K>;
    fn mul(self, c: Cochain<K>) -> Cochain<K> {
        Cochain { values: c.values.iter().map(|a| self * a).collect() }
    }
}
