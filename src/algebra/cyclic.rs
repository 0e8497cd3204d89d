//! The cyclic-sum rule: the sum over `N` evenly spaced angles
//! `psi_k = 2 pi (k - 1) / N` of `exp(i m psi_k)` is `N` when `N` divides
//! `m`, else zero (the root-of-unity lemma), applied term by term to a
//! trigonometric polynomial.
//!
//! Its own room so that the rule can become a rewrite on index sets (a
//! symbolic `m` affine in a summation index) later.

use super::poly::Poly;
use super::symbol::Sym;
use super::trig::Trig;

impl Trig {
    /// The cyclic sum over `psi_k = 2 pi (k - 1) / n`, `k = 1..=n`, of a
    /// trigonometric polynomial in the angle `psi`, by the root-of-unity
    /// lemma: `sum_k exp(i m psi_k) = n` if `n | m`, else `0`. Returns the
    /// sum and how often each branch of the rule applied.
    pub fn cyclic_sum(&self, psi: Sym, n: u64) -> (Trig, CyclicSumRule) {
        let mut out = Trig::zero();
        let mut rule = CyclicSumRule {
            n,
            kept: 0,
            dropped: 0,
        };
        let n_poly = Poly::int(n as i64);
        for (k, c) in self.terms() {
            let m = k.get(psi);
            if m.rem_euclid(n as i64) == 0 {
                rule.kept += 1;
                out.add_term(k.without(psi), c * &n_poly);
            } else {
                rule.dropped += 1;
            }
        }
        (out, rule)
    }
}

/// How often the root-of-unity lemma kept or dropped a term.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CyclicSumRule {
    /// The number of angles `N`.
    pub n: u64,
    /// Terms whose multiple of `psi` is divisible by `N` (kept, times `N`).
    pub kept: usize,
    /// Terms dropped.
    pub dropped: usize,
}
