//! Clean-up and resampling of hand-drawn closed curves.

use crate::error::PolygonError;
use crate::polygon::Polygon;
use crate::vec2::{add, norm, scale, sub, V2};

fn check_finite(points: &[V2]) -> Result<(), PolygonError> {
    match points.iter().position(|p| !(p[0].is_finite() && p[1].is_finite())) {
        Some(index) => Err(PolygonError::NonFinite { index }),
        None => Ok(()),
    }
}

fn closed_length(points: &[V2]) -> f64 {
    let n = points.len();
    (0..n).map(|k| norm(sub(points[(k + 1) % n], points[k]))).sum()
}

/// Removes duplicate and near-duplicate points of a closed curve.
///
/// A point is dropped when it lies within `rel_tol × (closed length of the input)` of the last
/// kept point; afterwards trailing points that are that close to the first point are dropped too
/// (so a sketch that repeats its start point at the end is handled). `rel_tol = 0` removes exact
/// duplicates only. Typical sketch value: 1e-3.
///
/// # Errors
/// `NonFinite` for NaN/inf coordinates; `InvalidParameter` if `rel_tol` is negative or not finite.
pub fn remove_near_duplicates(points: &[V2], rel_tol: f64) -> Result<Vec<V2>, PolygonError> {
    check_finite(points)?;
    if !(rel_tol >= 0.0 && rel_tol.is_finite()) {
        return Err(PolygonError::InvalidParameter("the tolerance must be finite and ≥ 0"));
    }
    let Some(&first) = points.first() else {
        return Ok(Vec::new());
    };
    let tol = rel_tol * closed_length(points);
    let mut out = vec![first];
    for &p in &points[1..] {
        if norm(sub(p, *out.last().unwrap())) > tol {
            out.push(p);
        }
    }
    while out.len() > 1 && norm(sub(*out.last().unwrap(), first)) <= tol {
        out.pop();
    }
    Ok(out)
}

/// Resamples a closed curve to `n` points equally spaced in arc length along the closed polyline
/// through `points` (including the closing segment), starting at `points[0]`:
/// sample j sits at arc length `s_j = j Λ / n`, Λ = total length, by linear interpolation.
///
/// # Errors
/// `InvalidParameter` if `n < 3`; `NonFinite` for NaN/inf coordinates; `ZeroLength` if the curve
/// has zero length (including an empty input).
pub fn resample_closed(points: &[V2], n: usize) -> Result<Vec<V2>, PolygonError> {
    if n < 3 {
        return Err(PolygonError::InvalidParameter("resampling needs at least 3 points"));
    }
    check_finite(points)?;
    let total = closed_length(points);
    if points.is_empty() || total <= 0.0 {
        return Err(PolygonError::ZeroLength);
    }
    let m = points.len();
    let mut out = Vec::with_capacity(n);
    let (mut k, mut s_start) = (0usize, 0.0f64); // current segment and its start arc length
    for j in 0..n {
        let s = total * j as f64 / n as f64;
        let mut seg = norm(sub(points[(k + 1) % m], points[k]));
        while s_start + seg < s && k + 1 < m {
            s_start += seg;
            k += 1;
            seg = norm(sub(points[(k + 1) % m], points[k]));
        }
        let t = if seg > 0.0 { ((s - s_start) / seg).clamp(0.0, 1.0) } else { 0.0 };
        let a = points[k];
        out.push(add(a, scale(sub(points[(k + 1) % m], a), t)));
    }
    Ok(out)
}

/// Sketch → polygon: [`remove_near_duplicates`] with `rel_tol`, then [`resample_closed`] to `n`
/// points, then validation.
///
/// # Errors
/// Any error of the two helpers, or of [`Polygon::new`] (e.g. `Collinear` for a straight stroke).
pub fn polygon_from_sketch(points: &[V2], n: usize, rel_tol: f64) -> Result<Polygon, PolygonError> {
    let clean = remove_near_duplicates(points, rel_tol)?;
    crate::polygon::validate(&clean)?;
    Polygon::new(resample_closed(&clean, n)?)
}
