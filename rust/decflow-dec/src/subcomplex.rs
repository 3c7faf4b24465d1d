//! Sub-complex operators on index sets: star, closure, link, boundary,
//! is_complex, is_pure_complex (DDG course conventions, as in the fixture
//! `simplicial_complex_operators.json`; [conv §6]).
//!
//! * St(S) — all simplices containing some simplex of S (S included);
//! * Cl(S) — the smallest sub-complex containing S;
//! * Lk(S) = Cl(St(S)) \ St(Cl(S));
//! * S is a complex iff Cl(S) = S (Def 1.4.1 (1));
//! * S is a pure k-complex iff it is a complex and every simplex is a face of some
//!   k-simplex of S (k = the top dimension present);
//! * ∂S of a pure k-complex = Cl of the (k−1)-simplices that are faces of exactly one
//!   k-simplex of S (∂ of a pure 0-complex is empty).
//!
//! Works on any [`CellComplex`] (mesh numbering for a [`crate::mesh::TriangleMesh`]).
//! All operators are O(size of the complex) with boolean masks.

use crate::cells::CellComplex;

/// A set of cells by dimension: `cells[k]` = sorted, de-duplicated k-cell indices.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct SimplexSet {
    /// `cells[k]` = indices of the k-cells in the set (sorted, unique).
    pub cells: Vec<Vec<usize>>,
}

impl SimplexSet {
    /// From vertex, edge and face index lists (any order, duplicates allowed).
    pub fn new(vertices: &[usize], edges: &[usize], faces: &[usize]) -> Self {
        Self::from_cells(vec![vertices.to_vec(), edges.to_vec(), faces.to_vec()])
    }
    /// From per-dimension lists (sorted and de-duplicated here).
    pub fn from_cells(mut cells: Vec<Vec<usize>>) -> Self {
        for c in &mut cells {
            c.sort_unstable();
            c.dedup();
        }
        SimplexSet { cells }
    }
    /// k-cells of the set (empty slice if none).
    pub fn get(&self, k: usize) -> &[usize] {
        self.cells.get(k).map_or(&[], |v| v.as_slice())
    }
    fn masks(&self, cx: &impl CellComplex) -> Result<Vec<Vec<bool>>, SubsetError> {
        let mut m: Vec<Vec<bool>> = (0..=cx.top_dim()).map(|k| vec![false; cx.cell_count(k)]).collect();
        for (k, list) in self.cells.iter().enumerate() {
            for &i in list {
                if k > cx.top_dim() || i >= cx.cell_count(k) {
                    return Err(SubsetError::OutOfRange { dim: k, index: i });
                }
                m[k][i] = true;
            }
        }
        Ok(m)
    }
    fn from_masks(m: &[Vec<bool>]) -> Self {
        SimplexSet {
            cells: m.iter().map(|v| v.iter().enumerate().filter(|(_, &b)| b).map(|(i, _)| i).collect()).collect(),
        }
    }
}

/// An index in a [`SimplexSet`] that does not exist in the complex.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SubsetError {
    /// `index` ≥ number of `dim`-cells (or `dim` > top dimension).
    OutOfRange { dim: usize, index: usize },
}

impl std::fmt::Display for SubsetError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let SubsetError::OutOfRange { dim, index } = self;
        write!(f, "{dim}-cell index {index} is not in the complex")
    }
}
impl std::error::Error for SubsetError {}

fn star_masks(cx: &impl CellComplex, mut m: Vec<Vec<bool>>) -> Vec<Vec<bool>> {
    for k in 1..=cx.top_dim() {
        for i in 0..cx.cell_count(k) {
            if !m[k][i] && cx.facets_of(k, i).iter().any(|&(f, _)| m[k - 1][f]) {
                m[k][i] = true;
            }
        }
    }
    m
}

fn closure_masks(cx: &impl CellComplex, mut m: Vec<Vec<bool>>) -> Vec<Vec<bool>> {
    for k in (1..=cx.top_dim()).rev() {
        for i in 0..cx.cell_count(k) {
            if m[k][i] {
                for (f, _) in cx.facets_of(k, i) {
                    m[k - 1][f] = true;
                }
            }
        }
    }
    m
}

/// St(S). Errors: [`SubsetError::OutOfRange`].
pub fn star(cx: &impl CellComplex, s: &SimplexSet) -> Result<SimplexSet, SubsetError> {
    Ok(SimplexSet::from_masks(&star_masks(cx, s.masks(cx)?)))
}

/// Cl(S). Errors: [`SubsetError::OutOfRange`].
pub fn closure(cx: &impl CellComplex, s: &SimplexSet) -> Result<SimplexSet, SubsetError> {
    Ok(SimplexSet::from_masks(&closure_masks(cx, s.masks(cx)?)))
}

/// Lk(S) = Cl(St(S)) \ St(Cl(S)). Errors: [`SubsetError::OutOfRange`].
pub fn link(cx: &impl CellComplex, s: &SimplexSet) -> Result<SimplexSet, SubsetError> {
    let m = s.masks(cx)?;
    let a = closure_masks(cx, star_masks(cx, m.clone()));
    let b = star_masks(cx, closure_masks(cx, m));
    let d: Vec<Vec<bool>> = a.iter().zip(&b).map(|(x, y)| x.iter().zip(y).map(|(&p, &q)| p && !q).collect()).collect();
    Ok(SimplexSet::from_masks(&d))
}

/// True iff Cl(S) = S. Errors: [`SubsetError::OutOfRange`].
pub fn is_complex(cx: &impl CellComplex, s: &SimplexSet) -> Result<bool, SubsetError> {
    let m = s.masks(cx)?;
    Ok(closure_masks(cx, m.clone()) == m)
}

/// `Some(k)` if S is a pure k-complex, `None` otherwise (the fixture's −1; the
/// empty set is not pure). Errors: [`SubsetError::OutOfRange`].
pub fn is_pure_complex(cx: &impl CellComplex, s: &SimplexSet) -> Result<Option<usize>, SubsetError> {
    let m = s.masks(cx)?;
    if closure_masks(cx, m.clone()) != m {
        return Ok(None);
    }
    let Some(k) = (0..m.len()).rev().find(|&k| m[k].iter().any(|&b| b)) else {
        return Ok(None);
    };
    let mut top: Vec<Vec<bool>> = m.iter().map(|v| vec![false; v.len()]).collect();
    top[k] = m[k].clone();
    Ok(if closure_masks(cx, top) == m { Some(k) } else { None })
}

/// ∂S of a pure complex; `Ok(None)` if S is not a pure complex.
/// Errors: [`SubsetError::OutOfRange`].
pub fn boundary(cx: &impl CellComplex, s: &SimplexSet) -> Result<Option<SimplexSet>, SubsetError> {
    let Some(k) = is_pure_complex(cx, s)? else {
        return Ok(None);
    };
    let m = s.masks(cx)?;
    let mut out: Vec<Vec<bool>> = m.iter().map(|v| vec![false; v.len()]).collect();
    if k > 0 {
        let mut count = vec![0u32; cx.cell_count(k - 1)];
        for i in 0..cx.cell_count(k) {
            if m[k][i] {
                for (f, _) in cx.facets_of(k, i) {
                    count[f] += 1;
                }
            }
        }
        for (f, &c) in count.iter().enumerate() {
            out[k - 1][f] = c == 1;
        }
    }
    Ok(Some(SimplexSet::from_masks(&closure_masks(cx, out))))
}
