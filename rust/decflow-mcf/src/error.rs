//! Errors of the implicit mean curvature flow, each with a stable code ([`Coded`]).

use decflow_core::{Coded, ErrorCode};
use decflow_dec::geometry::GeometryError;
use decflow_dec::operators::laplacian::LaplacianError;
use decflow_solve::SolveError;
use std::fmt;

/// Why a flow could not be set up or a step failed. After a failed step the flow keeps
/// its last good positions.
#[derive(Clone, Debug, PartialEq)]
pub enum McfError {
    /// Positions do not fit the mesh (count, NaN/∞, |x| too large).
    Geometry(GeometryError),
    /// The mesh has no faces: there is no surface to flow.
    NoFaces,
    /// The Laplacian cannot be built on this mesh (intrinsic Delaunay on a non-manifold mesh).
    Laplacian(LaplacianError),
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
    /// [`crate::quality`]).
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
    /// The step raised the Willmore energy by more than `McfOptions::max_willmore_increase`.
    EnergyIncrease {
        /// W before the step.
        before: f64,
        /// W after it.
        after: f64,
        /// The allowed relative rise.
        limit: f64,
    },
    /// The step raised the number of sliver faces above the allowed share
    /// ([`crate::quality`]).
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

/// What the quality refusals say.
const KEPT: &str = "the last good mesh is kept";

impl fmt::Display for McfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            McfError::Geometry(e) => write!(f, "bad positions: {e}"),
            McfError::NoFaces => write!(f, "the mesh has no faces, there is no surface to flow"),
            McfError::Laplacian(e) => write!(f, "{e}"),
            McfError::InvalidStep { t } => {
                write!(f, "time step must be a finite number > 0, got {t}")
            }
            McfError::InvalidOption(m) => write!(f, "invalid option: {m}"),
            McfError::Solve(e) => write!(f, "linear solve failed: {e}"),
            McfError::NonFinite { vertex } => {
                write!(f, "the step produced a non-finite position at vertex {vertex}")
            }
            McfError::Degenerate(m) => write!(f, "the step produced a degenerate surface: {m}"),
            McfError::Crumpling { turned, faces, first, limit } => write!(
                f,
                "the surface is crumpling: {turned} of {faces} faces turned over in this step (more than {:.0} %, first face {first}); {KEPT}; a smaller step may get past it",
                limit * 100.0
            ),
            McfError::EnergyIncrease { before, after, limit } => write!(
                f,
                "the Willmore energy rose from {before:.6} to {after:.6} in this step (more than {:.1} %); {KEPT}; a smaller step may get past it",
                limit * 100.0
            ),
            McfError::Slivers { slivers, before, faces, first, limit } => write!(
                f,
                "the triangulation is degenerating: {slivers} of {faces} faces would have a corner angle below 1° (was {before}, limit {:.0} %, first face {first}); {KEPT}; a smaller step does not help here (the \
                 fixed-Laplacian mode and the umbrella operator keep triangles regular)",
                limit * 100.0
            ),
        }
    }
}

impl std::error::Error for McfError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            McfError::Geometry(e) => Some(e),
            McfError::Solve(e) => Some(e),
            McfError::Laplacian(e) => Some(e),
            _ => None,
        }
    }
}

impl From<GeometryError> for McfError {
    fn from(e: GeometryError) -> Self {
        McfError::Geometry(e)
    }
}

impl From<SolveError> for McfError {
    fn from(e: SolveError) -> Self {
        McfError::Solve(e)
    }
}

impl From<LaplacianError> for McfError {
    fn from(e: LaplacianError) -> Self {
        McfError::Laplacian(e)
    }
}

impl Coded for McfError {
    fn code(&self) -> ErrorCode {
        match self {
            McfError::Geometry(e) => e.code(),
            McfError::NoFaces => ErrorCode::NoFaces,
            McfError::Laplacian(e) => e.code(),
            McfError::InvalidStep { .. } => ErrorCode::InvalidStep,
            McfError::InvalidOption(_) => ErrorCode::InvalidOption,
            McfError::Solve(e) => e.code(),
            McfError::NonFinite { .. } => ErrorCode::NonFinite,
            McfError::Degenerate(_) => ErrorCode::DegenerateSurface,
            McfError::Crumpling { .. } => ErrorCode::Crumpling,
            McfError::Slivers { .. } => ErrorCode::Slivers,
            McfError::EnergyIncrease { .. } => ErrorCode::EnergyIncrease,
        }
    }
}
