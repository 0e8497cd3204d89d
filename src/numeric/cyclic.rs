//! Angles `2 pi r / D` for integer `r`, with `r` reduced modulo `D` in
//! integers before any trigonometric call (the cosine of a huge argument is
//! wrong in its fourth digit), and the direct cyclic sums
//! `sum_k cos(i psi_k)`, `sum_k sin(i psi_k)`, `psi_k = 2 pi (k - 1) / N`.

use std::f64::consts::TAU;

/// cos and sin of `2 pi r / D` for `r = 0..D`, tabulated once.
#[derive(Clone, Debug)]
pub struct AngleTable {
    denominator: u64,
    cos: Vec<f64>,
    sin: Vec<f64>,
}

impl AngleTable {
    /// Tabulate the `D`-th roots of unity.
    pub fn new(denominator: u64) -> Self {
        assert!(
            denominator > 0,
            "an angle table needs a positive denominator"
        );
        let (cos, sin) = (0..denominator)
            .map(|r| {
                let a = TAU * (r as f64) / (denominator as f64);
                (a.cos(), a.sin())
            })
            .unzip();
        AngleTable {
            denominator,
            cos,
            sin,
        }
    }

    /// The denominator `D`.
    pub fn denominator(&self) -> u64 {
        self.denominator
    }

    /// cos and sin of `2 pi r / D` for any integer `r`.
    pub fn cos_sin(&self, r: i128) -> (f64, f64) {
        let i = r.rem_euclid(i128::from(self.denominator)) as usize;
        (self.cos[i], self.sin[i])
    }
}

/// cos and sin of `2 pi r / d`, reducing `r` modulo `d` in integers first.
pub fn reduced_cos_sin(r: i128, d: u64) -> (f64, f64) {
    let r = r.rem_euclid(i128::from(d));
    let a = TAU * (r as f64) / (d as f64);
    (a.cos(), a.sin())
}

/// The direct sums `(sum_k cos(i psi_k), sum_k sin(i psi_k))` over the `N`
/// substructure angles `psi_k = 2 pi (k - 1) / N`, term by term, with
/// `i (k - 1)` reduced modulo `N` in integers. Costs `N` trigonometric calls.
pub fn direct_cyclic_sums(n: u64, i: i64) -> (f64, f64) {
    let step = i128::from(i).rem_euclid(i128::from(n));
    let (mut c, mut s) = (0.0, 0.0);
    let mut r: i128 = 0;
    for _ in 0..n {
        let (ck, sk) = reduced_cos_sin(r, n);
        c += ck;
        s += sk;
        r = (r + step) % i128::from(n);
    }
    (c, s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduction_handles_negative_and_huge_indices() {
        let (c, s) = reduced_cos_sin(-1, 4);
        assert_eq!((c, s), reduced_cos_sin(3, 4));
        let (c, _) = reduced_cos_sin(4_000_000_000_000_000_001, 4);
        assert!((c - 0.0).abs() < 1e-15);
    }

    #[test]
    fn table_agrees_with_reduced_calls() {
        let t = AngleTable::new(12);
        for r in -30..30 {
            assert_eq!(t.cos_sin(r), reduced_cos_sin(r, 12));
        }
    }
}
