//! Screening a step on a coarse eigenvector (docs/conformal.md#conformal-screening).
//!
//! A step whose τ is too large fails the inverted-face guard, and the adaptive step retries it
//! with τ halved. Finding that out used to cost a full eigensolve (often LOBPCG giving up and the
//! factorisation of K after it). The inverted faces are already visible on a coarse eigenvector:
//! measured on nefertiti, cheburashka and rocker-arm at τ = 0.5 … 0.0625, the count at residual
//! 1e-2 (unit-sphere units) is within 1 % of the count at 1e-10 (39 041 against 39 253, 1 510
//! against 1 500, 279 against 275, 1 against 1, 7 against 6), and every accept/refuse verdict is the same.
//! So LOBPCG pauses at [`crate::EigenOptions::screen_residual`], the step is integrated and its
//! faces tested; a step with many inverted faces ([`screen_refuses`]) is refused there, any other
//! goes on to the full tolerance from the same iterate (the iterates are those of one
//! uninterrupted run) and is decided by the guards as before. A step with a few inverted faces is
//! never refused on the coarse vector, so a borderline step gets the exact verdict.

/// Fewest inverted faces that refuse a step at the screening accuracy.
pub const SCREEN_MIN_INVERTED: usize = 4;

/// Whether `inverted` faces of `n_faces`, found on the coarse eigenvector, refuse the step: at
/// least [`SCREEN_MIN_INVERTED`] and at least one face in ten thousand — far from the borderline,
/// where the coarse count could differ from the exact one.
pub fn screen_refuses(inverted: usize, n_faces: usize) -> bool {
    inverted >= SCREEN_MIN_INVERTED && inverted * 10_000 >= n_faces
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn few_inverted_faces_are_left_to_the_full_solve() {
        assert!(!screen_refuses(0, 100));
        assert!(!screen_refuses(SCREEN_MIN_INVERTED - 1, 100));
        assert!(screen_refuses(SCREEN_MIN_INVERTED, 100));
        // one in ten thousand of a 1M-face mesh
        assert!(!screen_refuses(99, 1_000_000));
        assert!(screen_refuses(100, 1_000_000));
    }
}
