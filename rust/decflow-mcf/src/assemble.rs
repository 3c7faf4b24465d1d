//! Assembly of the implicit step's system (M + tL) f' = M f at the current positions, from the
//! Laplacian's vertex-pair weights, with held vertices eliminated symmetrically.

use crate::error::McfError;
use crate::stepper::ImplicitMcf;
use decflow_dec::adjacency::PairPattern;

impl ImplicitMcf {
    /// Makes `pattern` (and the system matrix) the pattern of the current weights' pairs, if it
    /// is not already (the mesh-edge kinds keep theirs; the intrinsic Delaunay pairs may change).
    pub(crate) fn use_pattern_of_weights(&mut self) {
        if self.pattern_pairs == self.weights.pairs {
            return;
        }
        self.pattern = PairPattern::new(self.mesh.n_vertices(), self.weights.pairs(&self.mesh));
        self.pattern_pairs = self.weights.pairs.clone();
        self.system = self.pattern.matrix(vec![0.0; self.pattern.nnz()]);
    }

    /// Assembles A = M + tL and b = M f at the current positions (L frozen in fixed-Laplacian
    /// mode, M always current), eliminates held vertices symmetrically. Returns t / time unit.
    ///
    /// Errors: [`McfError::Laplacian`].
    pub(crate) fn assemble(&mut self, t: f64) -> Result<f64, McfError> {
        self.assemble_laplacian()?;
        let n = self.mesh.n_vertices();
        let lap = self.fixed_lap.as_ref().unwrap_or(&self.lap);
        let (mass, p) = (&self.weights.mass, &self.positions);
        let vals = self.system.values_mut();
        for (v, &l) in vals.iter_mut().zip(lap) {
            *v = t * l;
        }
        for i in 0..n {
            vals[self.pattern.diag[i]] += mass[i];
        }
        for i in 0..n {
            let m = if self.held[i] { 1.0 } else { mass[i] };
            for c in 0..3 {
                self.rhs[c * n + i] = m * p[i][c];
            }
        }
        if self.n_held > 0 {
            self.eliminate_held();
        }
        let unit = self.time_unit();
        Ok(if unit > 0.0 { t / unit } else { f64::INFINITY })
    }

    /// L (on `pattern`, or the frozen L of the input in fixed-Laplacian mode) and M at the current
    /// positions, and the held vertices: what both the implicit step and the explicit one
    /// (`crate::explicit`) need. Read them back with [`Self::current_laplacian`].
    ///
    /// Errors: [`McfError::Laplacian`].
    pub(crate) fn assemble_laplacian(&mut self) -> Result<(), McfError> {
        let o = self.options;
        o.laplacian.weights_into(&self.mesh, &self.positions, &mut self.weights)?;
        if self.fixed_lap.is_none() {
            self.use_pattern_of_weights();
            self.pattern.laplacian_values(&self.weights.weights, o.laplacian_shift, &mut self.lap);
        }
        self.mark_held();
        Ok(())
    }

    /// The L values of the last [`Self::assemble_laplacian`], one per entry of `pattern`.
    pub(crate) fn current_laplacian(&self) -> &[f64] {
        self.fixed_lap.as_ref().unwrap_or(&self.lap)
    }

    /// Held vertices: unreferenced, zero (or non-finite) mass, fixed boundary.
    fn mark_held(&mut self) {
        let fix = self.options.fix_boundary;
        self.n_held = 0;
        for i in 0..self.mesh.n_vertices() {
            let h = !self.flags.referenced[i] || !(self.weights.mass[i] > 0.0) || (fix && self.flags.boundary[i]);
            self.held[i] = h;
            self.n_held += h as usize;
        }
    }

    /// Symmetric elimination: moves the known values of held vertices to the right-hand side of
    /// the free rows, then makes their rows and columns identity (pattern unchanged).
    fn eliminate_held(&mut self) {
        let n = self.mesh.n_vertices();
        let (cp, ri) = (&self.pattern.col_ptr, &self.pattern.row_idx);
        let p = &self.positions;
        let vals = self.system.values_mut();
        for j in 0..n {
            let hj = self.held[j];
            for idx in cp[j]..cp[j + 1] {
                let i = ri[idx];
                if i == j {
                    if hj {
                        vals[idx] = 1.0;
                    }
                    continue;
                }
                if hj && !self.held[i] {
                    for c in 0..3 {
                        self.rhs[c * n + i] -= vals[idx] * p[j][c];
                    }
                }
                if hj || self.held[i] {
                    vals[idx] = 0.0;
                }
            }
        }
    }
}
