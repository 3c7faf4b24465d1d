//! Inputs of the DEC commands (complex, cycles, hodge, poisson), as the JS CLI's
//! `cli/dec-input.mjs`: an OBJ mesh in its own numbering (docs/conventions.md#conv-numbering) or a
//! JSON complex (canonical numbering, docs/dec.md#dec-input); errors name the file.

use crate::io::{read_input, CliError};
use decflow_kernels::core::KernelError;
use decflow_kernels::dec::obj;
use decflow_kernels::hodge::lab::DecLab;
use decflow_kernels::hodge::lab_input;
use decflow_kernels::hodge::reports::{CyclesReport, HodgeResult, MeshTools, PoissonJson};
use decflow_kernels::hodge::InnerProduct;

/// An OBJ surface or a JSON complex (boxed: each is a large struct).
pub enum DecInput {
    Surface(Box<MeshTools>),
    Complex(Box<DecLab>),
}

/// True when the path names an OBJ file (`.obj`, any case).
pub fn is_obj(path: &str) -> bool {
    path.to_ascii_lowercase().ends_with(".obj")
}

/// `path: message` for a kernel error.
pub fn at(path: &str) -> impl Fn(KernelError) -> CliError + '_ {
    move |e| CliError::new(format!("{path}: {}", e.message))
}

/// A JSON complex as the DEC lab's object; errors name the file.
pub fn load_complex(path: &str) -> Result<DecLab, CliError> {
    let text = String::from_utf8_lossy(&read_input(path)?).into_owned();
    Ok(DecLab::new(lab_input::from_json(&text).map_err(at(path))?))
}

/// OBJ → mesh tools, anything else → a complex; no path is a usage error.
pub fn load_dec_input(path: Option<&str>) -> Result<(&str, DecInput), CliError> {
    let path = path.ok_or_else(|| CliError::usage("missing input: give an OBJ mesh or a JSON complex"))?;
    if !is_obj(path) {
        return Ok((path, DecInput::Complex(Box::new(load_complex(path)?))));
    }
    let bytes = read_input(path)?;
    let bad = |e: String| CliError::new(format!("{path}: {e}"));
    let data = obj::read_obj(&bytes).map_err(|e| bad(e.to_string()))?;
    let (mesh, p) = data.to_mesh().map_err(|e| bad(e.to_string()))?;
    Ok((path, DecInput::Surface(Box::new(MeshTools::new(mesh, p).map_err(at(path))?))))
}

impl DecInput {
    pub fn cycles(&self) -> Result<CyclesReport, KernelError> {
        match self {
            DecInput::Surface(t) => t.cycles(),
            DecInput::Complex(c) => c.cycles(),
        }
    }
    pub fn hodge(&mut self, w: &[f64], inner: InnerProduct) -> Result<HodgeResult, KernelError> {
        match self {
            DecInput::Surface(t) => t.hodge(w, inner),
            DecInput::Complex(c) => c.hodge(w, inner),
        }
    }
    pub fn poisson(&mut self, rho: &[f64]) -> Result<PoissonJson, KernelError> {
        match self {
            DecInput::Surface(t) => t.poisson(rho),
            DecInput::Complex(c) => c.poisson(rho),
        }
    }
}
