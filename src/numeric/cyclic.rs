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
        // 4e18 + 1 is 1 mod 4: a quarter turn, cos 0 and sin 1 (unreduced,
        // the f64 argument 2 pi (4e18 + 1) / 4 has lost every digit)
        let (c, s) = reduced_cos_sin(4_000_000_000_000_000_001, 4);
        assert!(c.abs() < 1e-15, "cos {c}");
        assert!((s - 1.0).abs() < 1e-15, "sin {s}");
        // 3 mod 4 from a huge negative index: three quarters, sin -1
        let (c, s) = reduced_cos_sin(-4_000_000_000_000_000_001, 4);
        assert!(c.abs() < 1e-15 && (s + 1.0).abs() < 1e-15, "({c}, {s})");
        // the same angle without the reduction is far off
        let naive = (TAU * 4_000_000_000_000_000_001f64 / 4.0).sin();
        assert!((naive - 1.0).abs() > 1e-3, "the reduction matters: {naive}");
    }

    #[test]
    fn table_holds_the_roots_of_unity() {
        // against values known exactly, not the formula that made the table
        let t = AngleTable::new(12);
        let half = 0.5;
        let root3 = 3f64.sqrt() / 2.0;
        let exact = [
            (1.0, 0.0),
            (root3, half),
            (half, root3),
            (0.0, 1.0),
            (-half, root3),
            (-root3, half),
            (-1.0, 0.0),
            (-root3, -half),
            (-half, -root3),
            (0.0, -1.0),
            (half, -root3),
            (root3, -half),
        ];
        for r in -30i128..30 {
            let (c, s) = t.cos_sin(r);
            let (ec, es) = exact[r.rem_euclid(12) as usize];
            assert!(
                (c - ec).abs() < 1e-15 && (s - es).abs() < 1e-15,
                "r = {r}: ({c}, {s}) vs ({ec}, {es})"
            );
        }
        // and every entry lies on the unit circle, for a large table too
        let t = AngleTable::new(1 << 12);
        for r in 0..(1i128 << 12) {
            let (c, s) = t.cos_sin(r);
            assert!((c * c + s * s - 1.0).abs() < 4.0 * f64::EPSILON);
        }
    }

    #[test]
    fn direct_sums_are_n_at_multiples_and_zero_elsewhere() {
        for n in 1u64..=12 {
            for i in -30i64..=30 {
                let (c, s) = direct_cyclic_sums(n, i);
                let expected = if i.rem_euclid(n as i64) == 0 {
                    n as f64
                } else {
                    0.0
                };
                assert!(
                    (c - expected).abs() < 1e-13,
                    "N = {n}, i = {i}: cos sum {c}"
                );
                assert!(s.abs() < 1e-13, "N = {n}, i = {i}: sin sum {s}");
            }
        }
    }
}
