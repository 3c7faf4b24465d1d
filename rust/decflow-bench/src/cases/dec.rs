//! DEC core cases on a 250 × 200 torus of revolution (50k vertices, 100k faces), the intrinsic
//! Delaunay flips on a flattened ellipsoid, and a sparse matrix–vector product.

use crate::Bench;
use decflow_kernels::dec;
use decflow_kernels::dec::generate::examples;
use decflow_kernels::dec::operators::laplacian::intrinsic_delaunay::{flip_budget, IntrinsicTriangulation};
use nalgebra::DVector;
use nalgebra_sparse::{CooMatrix, CscMatrix};

/// DEC core operations on a 250 × 200 torus of revolution (50k vertices, 100k faces).
pub struct DecCase {
    op: DecOp,
    mesh: dec::TriangleMesh,
    p: Vec<[f64; 3]>,
    obj: String,
}

pub enum DecOp {
    Exterior,
    Hodge,
    Cotan,
    Betti,
    Diagnose,
    ObjParse,
    /// Build the intrinsic triangulation of a flattened ellipsoid (icosphere level 6 scaled by
    /// 1, 1, 0.1: about 16k non-Delaunay edges) and flip it to Delaunay (checksum: the flips).
    IntrinsicFlips,
}

impl DecCase {
    pub fn new(op: DecOp) -> Self {
        let (mesh, p) = match op {
            DecOp::IntrinsicFlips => examples::ellipsoid(6, [1.0, 1.0, 0.1]),
            _ => dec::generate::surfaces::torus(1.0, 0.4, 250, 200).expect("torus"),
        };
        let obj = if matches!(op, DecOp::ObjParse) { dec::obj::write_obj(&p, mesh.faces()) } else { String::new() };
        DecCase { op, mesh, p, obj }
    }
}

impl Bench for DecCase {
    fn run(&mut self) -> f64 {
        use dec::operators::{exterior, hodge, laplacian};
        let (m, p) = (&self.mesh, &self.p);
        match self.op {
            DecOp::Exterior => (exterior::d0(m).nnz() + exterior::d1(m).nnz()) as f64,
            DecOp::Hodge => {
                let s0 = hodge::star0_diag(m, p, hodge::DualArea::Barycentric).expect("star0");
                let s1 = hodge::star1_diag(m, p).expect("star1");
                let s2 = hodge::star2_diag(m, p).expect("star2");
                s0[0] + s1[0] + s2[0]
            }
            DecOp::Cotan => laplacian::cotan_laplacian(m, p).expect("cotan").values()[0],
            DecOp::Betti => {
                // From the faces: build the edges, ∂1 = d0ᵀ and ∂2 = d1ᵀ, then the ranks mod p.
                let fresh = dec::TriangleMesh::new(m.n_vertices(), m.faces().to_vec()).expect("mesh");
                let f = [fresh.n_vertices(), fresh.n_edges(), fresh.n_faces()];
                let b1 = exterior::d0_int(&fresh).transpose();
                let b2 = exterior::d1_int(&fresh).transpose();
                let b = dec::homology::betti_from_boundaries(&f, &[b1, b2]);
                (b[0] * 100 + b[1] * 10 + b[2]) as f64
            }
            DecOp::Diagnose => {
                let fresh = dec::TriangleMesh::new(m.n_vertices(), m.faces().to_vec()).expect("mesh");
                dec::diagnostics::diagnose(&fresh, Some(p)).euler_characteristic as f64
            }
            DecOp::ObjParse => dec::obj::read_obj_str(&self.obj).expect("obj").faces.len() as f64,
            DecOp::IntrinsicFlips => {
                let mut t = IntrinsicTriangulation::new(m, p).expect("manifold");
                t.flip_to_delaunay(flip_budget(m.n_edges())).expect("flips") as f64
            }
        }
    }
}

/// y = L x with the graph Laplacian of an icosphere (a sparse matrix with ~7 nonzeros a row).
pub struct Spmv {
    l: CscMatrix<f64>,
    x: DVector<f64>,
}

impl Spmv {
    pub fn new(level: u32) -> Self {
        let (mesh, p) = dec::generate::surfaces::icosphere(level);
        let f = mesh.faces();
        let n = p.len();
        let mut coo = CooMatrix::new(n, n);
        for &[a, b, c] in f {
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
