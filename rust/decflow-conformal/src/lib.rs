//! Conformal curvature flow (in progress).
