//! Named benchmark cases, shared by the native runner (`decflow-bench`) and the WASM facade so both
//! time exactly the same code. Set-up is untimed; `run` is one timed iteration.

use nalgebra::DVector;
use nalgebra_sparse::{CooMatrix, CscMatrix};

/// One prepared benchmark.
pub trait Bench {
    /// One timed iteration. Returns a checksum so the optimiser cannot drop the work.
    fn run(&mut self) -> f64;
}

/// A named case and its (untimed) set-up.
pub struct Case {
    pub name: &'static str,
    pub setup: fn() -> Box<dyn Bench>,
}

/// All cases, in table order.
pub static CASES: &[Case] = &[
    Case { name: "spmv graph-laplacian icosphere-5 (10k V)", setup: || Box::new(Spmv::new(5)) },
    Case { name: "spmv graph-laplacian icosphere-7 (164k V)", setup: || Box::new(Spmv::new(7)) },
];

/// y = L x with the graph Laplacian of an icosphere (a sparse matrix with ~7 nonzeros a row).
struct Spmv {
    l: CscMatrix<f64>,
    x: DVector<f64>,
}

impl Spmv {
    fn new(level: u32) -> Self {
        let (p, f) = crate::shapes::icosphere(level);
        let n = p.len();
        let mut coo = CooMatrix::new(n, n);
        for &[a, b, c] in &f {
            for (i, j) in [(a, b), (b, c), (c, a)] {
                let (i, j) = (i as usize, j as usize);
                // each undirected edge appears in two faces: weight 1/2 per appearance
                coo.push(i, j, -0.5);
                coo.push(j, i, -0.5);
                coo.push(i, i, 0.5);
                coo.push(j, j, 0.5);
            }
        }
        let x = DVector::from_iterator(n, p.iter().map(|v| v[0] + 2.0 * v[1] - v[2]));
        Spmv { l: CscMatrix::from(&coo), x }
    }
}

impl Bench for Spmv {
    fn run(&mut self) -> f64 {
        let y = &self.l * &self.x;
        y[0] + y[y.len() - 1]
    }
}
