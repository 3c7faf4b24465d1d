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
    /// The step turned more than the allowed share of faces over (crumpling,
    /// [`super::quality`]).
    Crumpling {
        /// Faces whose normal turned by more than 90° in this step.
        turned: usize,
        /// Number of faces.
        faces: usize,
        /// First such face.
        first: usize,
        /// The allowed share.
        limit: f64,
    },
    /// The step raised the number of sliver faces above the allowed share
    /// ([`super::quality`]).
    Slivers {
        /// Sliver faces after the step.
        slivers: usize,
        /// Sliver faces before the step.
        before: usize,
        /// Number of faces.
        faces: usize,
        /// First sliver face.
        first: usize,
        /// The allowed share.
        limit: f64,
    },
}

/// What the quality refusals suggest.
const QUALITY_HINT: &str = "the last good mesh is kept; the umbrella operator or the fixed-Laplacian cotan mode keep \
     triangles regular, a smaller step helps only with crumpling";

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
            FlowError::Crumpling { turned, faces, first, limit } => write!(
                f,
                "the surface is crumpling: {turned} of {faces} faces turned over in this step (more than {:.0} %, first face {first}); {QUALITY_HINT}",
                limit * 100.0
            ),
            FlowError::Slivers { slivers, before, faces, first, limit } => write!(
                f,
                "the triangulation is degenerating: {slivers} of {faces} faces would have a corner angle below 1° (was {before}, limit {:.0} %, first face {first}); {QUALITY_HINT}",
                limit * 100.0
            ),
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
