//! The one tolerance type of the workbench.
//!
//! A numeric comparison passes when the residual `|reference - candidate|`
//! stays below `abs + rel * scale`, where `scale` is the magnitude of the
//! computation (the sum of the absolute values of the terms that were
//! added up, not the size of the result, which may cancel to zero) and
//! `rel` grows with the number of floating-point operations chained to
//! produce one value. No check writes its own `1e-9`.

use serde::Serialize;

/// Absolute and relative parts of an admissible residual.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tolerance {
    /// Residual admitted whatever the scale.
    pub abs: f64,
    /// Residual admitted per unit of scale.
    pub rel: f64,
}

/// Safety factor over the first-order round-off bound `ops * eps`.
const ROUNDOFF_FACTOR: f64 = 8.0;

/// Safety factor of [`Tolerance::integration`] over the local tolerance.
const INTEGRATION_FACTOR: f64 = 1000.0;

impl Tolerance {
    /// Round-off of a computation that chains `ops` floating-point
    /// operations per value: the classical bound `ops * eps * scale`, times a
    /// small safety factor. Worst case, not a statistical estimate.
    pub const fn roundoff(ops: usize) -> Self {
        let ops = if ops == 0 { 1 } else { ops };
        Tolerance {
            abs: 0.0,
            rel: ROUNDOFF_FACTOR * f64::EPSILON * (ops as f64),
        }
    }

    /// Global error of an adaptive time integration at local relative
    /// tolerance `rtol`: local errors add up over the steps of a run of a
    /// few revolutions, so the bound is a stated factor above `rtol`.
    pub fn integration(rtol: f64) -> Self {
        Tolerance {
            abs: 0.0,
            rel: INTEGRATION_FACTOR * rtol,
        }
    }

    /// The stopping rule of an iterative solve (Newton's method): the
    /// residual it may leave, per unit of the problem's force scale. Above
    /// round-off by design, so that the iteration ends in a few steps.
    pub const fn iterative(rel: f64) -> Self {
        Tolerance { abs: 0.0, rel }
    }

    /// The error of a first-order law: the neglected higher orders, a
    /// stated fraction `rel` of the value (chosen from the size of the
    /// perturbation, far above round-off).
    pub const fn truncation(rel: f64) -> Self {
        Tolerance { abs: 0.0, rel }
    }

    /// A bound the check computes on each case from its own error terms
    /// (for example a first-order law's second-order estimate plus the
    /// round-off of the solve it is compared with), whatever the scale.
    pub const fn absolute(abs: f64) -> Self {
        Tolerance { abs, rel: 0.0 }
    }

    /// Equality: for categorical values (counts, or categories coded as
    /// integers), which either agree or do not.
    pub const fn exact() -> Self {
        Tolerance { abs: 0.0, rel: 0.0 }
    }

    /// The same tolerance times `factor`: round-off amplified by a stated
    /// conditioning (for example `1 + k / |k - m w^2|` near a resonance).
    pub fn scaled(self, factor: f64) -> Self {
        Tolerance {
            abs: self.abs * factor,
            rel: self.rel * factor,
        }
    }

    /// The admissible residual for a computation of magnitude `scale`.
    pub fn bound(&self, scale: f64) -> f64 {
        self.abs + self.rel * scale.abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bound_grows_with_size_and_scale() {
        let small = Tolerance::roundoff(10);
        let large = Tolerance::roundoff(1000);
        assert!(large.bound(1.0) > small.bound(1.0));
        assert!(small.bound(100.0) > small.bound(1.0));
        assert_eq!(small.bound(0.0), 0.0);
        assert!(
            small.bound(1.0) < 1e-12,
            "a tolerance must not admit anything"
        );
    }
}
