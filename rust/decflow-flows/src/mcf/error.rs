//! Errors of the implicit mean curvature flow.

use crate::solve::SolveError;
use decflow_dec::geometry::GeometryError;
use std::fmt;

/// Why a flow could not be set up or a step failed. After a failed step the flow keeps
/// its last good positions.
#[derive(Clone, Debug, PartialEq)]
pub enum FlowError {
    /// Positions do not fit the mesh (count, NaN/∞, |x| too large).
    Geometry(GeometryError),
    /// The mesh has no faces: there is no surface to flow.
    NoFaces,
    /// The time step is not a finite number > 0.
    InvalidStep {
        /// The value given.
        t: f64,
    },
    /// An option is out of range (e.g. a negative or non-finite Laplacian shift).
    InvalidOption(&'static str),
    /// The linear solve failed (not positive definite, no convergence, non-finite).
    Solve(SolveError),
    /// The step produced NaN/∞ at a vertex.
    NonFinite {
        /// First vertex with a non-finite coordinate.
        vertex: usize,
    },
    /// The step produced a degenerate surface (area collapsed to 0, volume changed sign,
    /// ...); the message says which.
    Degenerate(String),
}

impl fmt::Display for FlowError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FlowError::Geometry(e) => write!(f, "bad positions: {e}"),
            FlowError::NoFaces => write!(f, "the mesh has no faces, there is no surface to flow"),
            FlowError::InvalidStep { t } => {
                write!(f, "time step must be a finite number > 0, got {t}")
            }
            FlowError::InvalidOption(m) => write!(f, "invalid option: {m}"),
            FlowError::Solve(e) => write!(f, "linear solve failed: {e}"),
            FlowError::NonFinite { vertex } => {
                write!(f, "the step produced a non-finite position at vertex {vertex}")
            }
            FlowError::Degenerate(m) => write!(f, "the step produced a degenerate surface: {m}"),
        }
    }
}

impl std::error::Error for FlowError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            FlowError::Geometry(e) => Some(e),
            FlowError::Solve(e) => Some(e),
            _ => None,
        }
    }
}

impl From<GeometryError> for FlowError {
    fn from(e: GeometryError) -> Self {
        FlowError::Geometry(e)
    }
}

impl From<SolveError> for FlowError {
    fn from(e: SolveError) -> Self {
        FlowError::Solve(e)
    }
}
