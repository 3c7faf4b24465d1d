//! Integrability around handles (genus g ≥ 1): the period conditions of a spin transformation,
//! linearised, as extra constraints on ρ (docs/conformal.md#conformal-periods; our own derivation, the
//! 2013 paper's §6.2 was not available).
//!
//! On a closed surface of genus g the transformed edges ẽ ([`crate::edges`]) must also have
//! zero sum around each of the 2g handle cycles γ, or no surface realises them (the Poisson
//! solve then smears the mismatch, and the flow breaks down: docs/conformal.md#conformal-periods measured QC ≈ 400 on
//! a torus with {1, N} only). The conditions are imposed to first order in ρ, like {1, N}:
//!
//! * **Response of λ to ρ.** At ρ = 0 the eigenvector is λ = 1 (E₀ = DᵀM_F D kills constants).
//!   Writing λ = 1 + μ, first-order perturbation of E(ρ) = (D − R)ᵀM_F(D − R) gives
//!   E₀ μ = DᵀM_F (R1) (R1 = the face averages of ρ as real quaternions), so μ = E₀⁺DᵀM_F R1.
//! * **Response of a period.** With λ = 1 + μ, μ = s + u (real s, imaginary u), the edge formula
//!   of [`crate::edges`] gives δẽ_ab = Σ_{v ∈ {a, b}} (s_v e + e × u_v) (e = f_b − f_a), so each
//!   period P_γ = Σ_{(e, σ) ∈ γ} σ δẽ_e is linear in μ: P_γ,k = g_γ,kᵀ μ (k = x, y, z).
//! * **Constraint on ρ.** P_γ,k = g_γ,kᵀ E₀⁺ DᵀM_F R1 = Σ_v ρ_v c_v with
//!   c_v = Σ_{f ∋ v} A_f Re(D y)_f / 3, y = E₀⁺ g_γ,k. Hence ρ must be Euclidean-orthogonal to c,
//!   i.e. A-orthogonal to c/A ([`crate::direction::inner`]): 6g functions beside {1, N}.
//!   g ⊥ constants (a closed cycle sums e to zero), so E₀y = g is solvable; (E₀ + σM_V) y = g is
//!   solved by PCG with the scalar preconditioner ([`crate::qpcg`]; the shift does not change
//!   D y), or, with the direct eigensolvers or when PCG does not converge, by one Cholesky of it.
//!
//! Handle cycles: tree–cotree (Eppstein 2003): a BFS spanning tree T of the vertices, a BFS
//! spanning tree of the faces across edges not in T; the 2g edges in neither close one cycle
//! each (the edge plus the two tree paths to the root).
//! This is deliberately not the homology module's tree–cotree (`docs/dec.md#dec-generators`, a
//! shortest-loop greedy cotree): the linearised period of a face boundary is not zero (the
//! first-order edge change δẽ does not close around a triangle), so the constraint space depends
//! on the representatives, not only on their homology classes, and other loops change the flow —
//! measured with that cotree: bumpy torus W after two steps of τ = 0.5 23.130 → 23.189,
//! rocker-arm 80.100 → 80.712.

use crate::dirac::{assemble_dirac, face_edges_and_area};
use crate::eigen::add_mass_shift;
use crate::lobpcg::{scalar_part, QuaternionMatrix};
use crate::quaternion::Quaternion;
use crate::pattern::VertexPattern;
use crate::qpcg;
use decflow_dec::TriangleMesh;
use decflow_solve::{CholeskySolver, SolveError};
use nalgebra_sparse::CscMatrix;
use std::collections::VecDeque;

/// One cycle as (edge index, +1 along `mesh.edges()[e]` = tail → head, −1 against).
pub type Cycle = Vec<(usize, f64)>;

/// 2g handle cycles of a closed connected orientable mesh by tree–cotree (module docs); empty
/// for genus 0: each edge in neither the primal tree nor the dual cotree closes one cycle.
pub fn handle_cycles(mesh: &TriangleMesh) -> Vec<Cycle> {
    if mesh.n_faces() == 0 {
        return Vec::new();
    }
    let tree = SpanningTree::new(mesh);
    let in_cotree = dual_tree(mesh, &tree.in_tree);
    let edges = mesh.edges();
    let mut cycles = Vec::new();
    for e in 0..mesh.n_edges() {
        if tree.in_tree[e] || in_cotree[e] {
            continue;
        }
        let [a, b] = edges[e];
        // a → b along e, b → root, root → a
        let mut c: Cycle = vec![(e, 1.0)];
        tree.path_up(edges, b as usize, 1.0, &mut c);
        tree.path_up(edges, a as usize, -1.0, &mut c);
        cycles.push(cancel_repeated(c));
    }
    cycles
}

/// The primal BFS spanning tree of the vertices from the first vertex of face 0: per vertex
/// the edge to its parent (`usize::MAX` at the root and on vertices it does not reach), per
/// edge whether it is in the tree.
struct SpanningTree {
    root: usize,
    parent_edge: Vec<usize>,
    in_tree: Vec<bool>,
}

impl SpanningTree {
    /// The BFS tree of `mesh` (at least one face).
    fn new(mesh: &TriangleMesh) -> Self {
        let edges = mesh.edges();
        let nv = mesh.n_vertices();
        let root = mesh.faces()[0][0] as usize;
        let mut parent_edge = vec![usize::MAX; nv];
        let mut seen = vec![false; nv];
        let mut in_tree = vec![false; mesh.n_edges()];
        let mut queue = VecDeque::from([root]);
        seen[root] = true;
        while let Some(v) = queue.pop_front() {
            for &e in mesh.vertex_edges(v) {
                let [a, b] = edges[e as usize];
                let w = if a as usize == v { b as usize } else { a as usize };
                if !seen[w] {
                    seen[w] = true;
                    parent_edge[w] = e as usize;
                    in_tree[e as usize] = true;
                    queue.push_back(w);
                }
            }
        }
        SpanningTree { root, parent_edge, in_tree }
    }

    /// Appends the tree path from `v` to the root to `out` as signed edges (`sign` times +1 where
    /// the walk v → parent follows the stored direction of `edges[e]`, −1 against); stops at a
    /// vertex the tree did not reach (another component).
    fn path_up(&self, edges: &[[u32; 2]], mut v: usize, sign: f64, out: &mut Cycle) {
        while v != self.root {
            let e = self.parent_edge[v];
            if e == usize::MAX {
                break;
            }
            let [a, b] = edges[e];
            let (s, next) = if a as usize == v { (1.0, b as usize) } else { (-1.0, a as usize) };
            out.push((e, sign * s));
            v = next;
        }
    }
}

/// The dual BFS spanning tree of the faces from face 0 across the edges not in the primal tree
/// (`in_tree`): per edge whether it is in this cotree.
fn dual_tree(mesh: &TriangleMesh, in_tree: &[bool]) -> Vec<bool> {
    let mut fseen = vec![false; mesh.n_faces()];
    let mut in_cotree = vec![false; mesh.n_edges()];
    let mut fq = VecDeque::from([0usize]);
    fseen[0] = true;
    while let Some(f) = fq.pop_front() {
        for &(e, _) in &mesh.face_edges()[f] {
            let e = e as usize;
            if in_tree[e] {
                continue;
            }
            for &g in mesh.edge_faces(e) {
                let g = g as usize;
                if !fseen[g] {
                    fseen[g] = true;
                    in_cotree[e] = true;
                    fq.push_back(g);
                }
            }
        }
    }
    in_cotree
}

/// The cycle `c` sorted by edge with the signs of a repeated edge summed; edges walked both
/// ways (sum 0) cancel.
fn cancel_repeated(mut c: Cycle) -> Cycle {
    c.sort_by_key(|&(e, _)| e);
    let mut merged: Cycle = Vec::with_capacity(c.len());
    for (e, s) in c {
        match merged.last_mut() {
            Some((le, ls)) if *le == e => *ls += s,
            _ => merged.push((e, s)),
        }
    }
    merged.retain(|&(_, s)| s != 0.0);
    merged
}

/// Relative residual at which the period PCG stops ([`crate::qpcg`]).
pub const PERIOD_PCG_TOLERANCE: f64 = 1e-12;
/// Iteration cap of the period PCG before the Cholesky fallback.
pub const PERIOD_PCG_MAX_ITERATIONS: usize = 400;

/// The matrices and solvers of the period system E₀ + σM_V (kept across steps: patterns and
/// symbolic analyses are reused).
pub struct PeriodSystem {
    /// E₀ + σM_V in the block pattern.
    pub k0: CscMatrix<f64>,
    /// Its scalar part plus σ_T M and that factorisation (the PCG preconditioner).
    s0: CscMatrix<f64>,
    prec: CholeskySolver,
    /// The Cholesky of `k0` (direct eigensolvers, and the fallback).
    pub direct: CholeskySolver,
    /// PCG iterations of the last solve (0 when it was direct).
    pub last_iterations: usize,
    /// Factorisations of E₀ so far.
    pub factorizations: usize,
    /// Period solves so far (one per call of [`period_constraints`] on a surface with handles).
    pub solves: usize,
}

impl PeriodSystem {
    /// Empty solvers on the patterns of `pattern`; `None` when the block matrix cannot be allocated.
    pub fn new(pattern: &VertexPattern) -> Option<Self> {
        Some(PeriodSystem {
            k0: pattern.try_block_matrix()?,
            s0: pattern.scalar_matrix(vec![0.0; pattern.nnz()]),
            prec: CholeskySolver::new(),
            direct: CholeskySolver::new(),
            last_iterations: 0,
            factorizations: 0,
            solves: 0,
        })
    }
}

/// The 6g period-constraint functions c/A (module docs) at positions `p`, for the cycles of
/// [`handle_cycles`]: `sys.k0` is overwritten with E₀ + σM_V ([`shifted_dirac_zero`]), and
/// E₀ y = g solved once per cycle ([`solve_periods`]).
///
/// Errors: those of [`CholeskySolver::factor`] / `solve_in_place`.
pub fn period_constraints(
    mesh: &TriangleMesh,
    p: &[[f64; 3]],
    pattern: &VertexPattern,
    diag_pos: &[[usize; 4]],
    cycles: &[Cycle],
    area: &[f64],
    sys: &mut PeriodSystem,
    direct: bool,
) -> Result<Vec<Vec<f64>>, SolveError> {
    let n = mesh.n_vertices();
    if cycles.is_empty() {
        return Ok(Vec::new());
    }
    shifted_dirac_zero(mesh, p, pattern, diag_pos, area, &mut sys.k0);
    let mut rhs = period_rhs(mesh.edges(), p, cycles, n);
    debug_assert!(right_multiples_hold(&rhs, n, cycles.len()));
    solve_periods(sys, pattern, area, n, cycles.len(), &mut rhs, direct)?;
    sys.solves += 1;
    Ok(rhs.chunks_exact(4 * n).map(|y| constraint_function(mesh, p, area, y)).collect())
}

/// `k0` = E₀ + σM (E₀ = E(ρ = 0); σ = 1e-8·mean(diag E₀)/mean(A), docs/conformal.md#conformal-eigen
/// shift), with identity blocks on unreferenced vertices (zero area).
fn shifted_dirac_zero(
    mesh: &TriangleMesh,
    p: &[[f64; 3]],
    pattern: &VertexPattern,
    diag_pos: &[[usize; 4]],
    area: &[f64],
    k0: &mut CscMatrix<f64>,
) {
    let n = mesh.n_vertices();
    let zero = vec![0.0; n];
    assemble_dirac(mesh, p, &zero, pattern, k0.values_mut());
    let (mut dsum, mut asum) = (0.0, 0.0);
    let vals = k0.values_mut();
    for i in 0..n {
        if area[i] > 0.0 {
            dsum += diag_pos[i].iter().map(|&q| vals[q]).sum::<f64>() / 4.0;
            asum += area[i];
        } else {
            for &q in &diag_pos[i] {
                vals[q] = 1.0;
            }
        }
    }
    let sigma = 1e-8 * if asum > 0.0 { dsum / asum } else { 1.0 };
    add_mass_shift(k0, diag_pos, area, sigma);
}

/// The right-hand sides g_γ,k (module docs), 3 per cycle (k = x, y, z), column-major, 4n each:
/// g_γ,k = ∂P_γ,k/∂μ with δẽ_ab = Σ_{v ∈ {a, b}} (s_v e + e × u_v) summed with the cycle's signs.
fn period_rhs(edges: &[[u32; 2]], p: &[[f64; 3]], cycles: &[Cycle], n: usize) -> Vec<f64> {
    let mut rhs = vec![0.0; 4 * n * 3 * cycles.len()];
    for (ci, cycle) in cycles.iter().enumerate() {
        for &(e, sign) in cycle {
            let [a, b] = edges[e];
            let ev = {
                let (pa, pb) = (p[a as usize], p[b as usize]);
                [pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]]
            };
            for k in 0..3 {
                let col = &mut rhs[(3 * ci + k) * 4 * n..(3 * ci + k + 1) * 4 * n];
                for v in [a as usize, b as usize] {
                    // ∂(s e + e × u)_k/∂s = e_k; ∂(e × u)_k/∂u_j = ε_kij e_i
                    col[4 * v] += sign * ev[k];
                    let (i1, i2) = ((k + 1) % 3, (k + 2) % 3);
                    // (e × u)_k = e_{k+1} u_{k+2} − e_{k+2} u_{k+1}
                    col[4 * v + 1 + i2] += sign * ev[i1];
                    col[4 * v + 1 + i1] -= sign * ev[i2];
                }
            }
        }
    }
    rhs
}

/// One constraint function c/A from the solution `y` (4n) of E₀ y = g: c_v = Σ_{f ∋ v} A_f Re(D y)_f / 3
/// with Re(D y)_f = (1/(2A_f)) Σ_j e_j · Im(y_j), divided by A_v (0 where A_v = 0) so that the
/// Euclidean cᵀρ is ⟨c/A, ρ⟩_A. Degenerate faces (A_f ≤ 0) contribute nothing.
fn constraint_function(mesh: &TriangleMesh, p: &[[f64; 3]], area: &[f64], y: &[f64]) -> Vec<f64> {
    let mut c = vec![0.0; mesh.n_vertices()];
    for f in mesh.faces() {
        let (e, af) = face_edges_and_area(p, *f);
        if !(af > 0.0) {
            continue;
        }
        let mut re = 0.0;
        for j in 0..3 {
            let v = f[j] as usize;
            // Re(e_j y_j) = −e_j · Im(y_j); (D y)_f = −(1/(2A)) Σ e_j y_j
            re += e[j][0] * y[4 * v + 1] + e[j][1] * y[4 * v + 2] + e[j][2] * y[4 * v + 3];
        }
        re /= 2.0 * af;
        for &v in f {
            c[v as usize] += af * re / 3.0;
        }
    }
    for (x, &a) in c.iter_mut().zip(area) {
        *x = if a > 0.0 { *x / a } else { 0.0 };
    }
    c
}

/// Right multiplication of every vertex quaternion of `x` (4n interleaved) by `q`, into `out`.
fn right_multiply(x: &[f64], q: Quaternion, out: &mut [f64]) {
    for (a, b) in x.chunks_exact(4).zip(out.chunks_exact_mut(4)) {
        b.copy_from_slice(&(Quaternion::from_array([a[0], a[1], a[2], a[3]]) * q).to_array());
    }
}

/// The period functionals of one cycle are the components of one quaternion-valued functional:
/// P_γ = Im ℓ(μ), ℓ(μ) = Σ_v G_v μ_v with G_v = Σ σ e over the cycle's edges at v (the edge
/// formula's first-order change is Im(e μ_v) = s_v e + e × u_v). ℓ is right-ℍ-linear, so
/// P_k(μ) = Re(ℓ(μ) ē_k) = Re ℓ(μ ē_k) and the representers are g_k = g₀·e_k (right products per
/// vertex; e_k = i, j, k), hence g_y = −g_x·k and g_z = g_x·j. E₀ + σM commutes with right
/// multiplication by a constant quaternion ([`crate::dirac`]: its blocks are left multiplications,
/// M is real), so y_y = −y_x·k and y_z = y_x·j: one solve per cycle instead of three.
const TO_Y: Quaternion = Quaternion::new(0.0, 0.0, 0.0, -1.0);
const TO_Z: Quaternion = Quaternion::new(0.0, 0.0, 1.0, 0.0);

/// Whether the right-hand sides satisfy the relations of [`TO_Y`] / [`TO_Z`] (a debug check).
fn right_multiples_hold(rhs: &[f64], n: usize, cycles: usize) -> bool {
    let len = 4 * n;
    let mut t = vec![0.0; len];
    (0..cycles).all(|c| {
        let x = &rhs[3 * c * len..(3 * c + 1) * len];
        [(TO_Y, 1), (TO_Z, 2)].iter().all(|&(q, k)| {
            right_multiply(x, q, &mut t);
            let col = &rhs[(3 * c + k) * len..(3 * c + k + 1) * len];
            t.iter().zip(col).all(|(a, b)| (a - b).abs() <= 1e-12 * (1.0 + b.abs()))
        })
    })
}

/// (E₀ + σM) y = g for the 3·`cycles` columns of `rhs` (in place): the x column of each cycle is
/// solved, the y and z columns follow by right multiplication ([`TO_Y`]). The solve is PCG with
/// the scalar preconditioner ([`crate::qpcg`]; no factorisation of the 4|V|×4|V| matrix), or the
/// Cholesky of `sys.k0` when `direct` or when PCG has not converged after
/// [`PERIOD_PCG_MAX_ITERATIONS`].
///
/// Errors: those of the factorisations and solves.
pub fn solve_periods(
    sys: &mut PeriodSystem,
    pattern: &VertexPattern,
    area: &[f64],
    n: usize,
    cycles: usize,
    rhs: &mut [f64],
    direct: bool,
) -> Result<(), SolveError> {
    let len = 4 * n;
    let mut g = vec![0.0; len * cycles];
    for c in 0..cycles {
        g[c * len..(c + 1) * len].copy_from_slice(&rhs[3 * c * len..(3 * c + 1) * len]);
    }
    sys.last_iterations = 0;
    // from zero: starting from the previous step's solution was measured slower (rocker-arm,
    // τ = 0.1: 57/50/44 iterations against 52/44/40), its near-kernel part no longer fits
    let mut y = vec![0.0; g.len()];
    let mut solved = false;
    if !direct {
        scalar_part(&sys.k0, pattern, area, &mut sys.s0);
        sys.prec.factor(&sys.s0)?;
        let kq = QuaternionMatrix::from_blocks(&sys.k0, pattern);
        let mut cols = vec![0.0; len * cycles];
        let prec = &mut sys.prec;
        let mut precond = |r: &[f64], w: &mut [f64]| qpcg::scalar_preconditioner(prec, n, cycles, r, w, &mut cols);
        let r = qpcg::solve(&kq, n, &g, &mut y, cycles, PERIOD_PCG_TOLERANCE, PERIOD_PCG_MAX_ITERATIONS, &mut precond)?;
        sys.last_iterations = r.iterations;
        solved = r.converged;
    }
    if !solved {
        y.copy_from_slice(&g);
        sys.direct.factor(&sys.k0)?;
        sys.factorizations += 1;
        sys.direct.solve_in_place(&mut y, cycles)?;
    }
    for c in 0..cycles {
        let x = &y[c * len..(c + 1) * len];
        rhs[3 * c * len..(3 * c + 1) * len].copy_from_slice(x);
        right_multiply(x, TO_Y, &mut rhs[(3 * c + 1) * len..(3 * c + 2) * len]);
        right_multiply(x, TO_Z, &mut rhs[(3 * c + 2) * len..(3 * c + 3) * len]);
    }
    Ok(())
}
