//! Frequencies: integer multiples of angle symbols, such as
//! `3 theta - psi`, the exponents of [`super::Trig`]'s terms.
//!
//! Its own room so that frequencies whose multiples are polynomials in a
//! symbolic `N` and `j` can replace integer multiples later.

use super::symbol::Sym;
use std::collections::BTreeMap;

/// A frequency vector: integer multiples of angle symbols, sorted, no zeros.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Freq(pub Vec<(Sym, i64)>);

impl Freq {
    /// The zero frequency.
    pub fn zero() -> Self {
        Freq(Vec::new())
    }

    /// `k` times one angle.
    pub fn of(angle: Sym, k: i64) -> Self {
        Freq::from_pairs(&[(angle, k)])
    }

    /// From `(angle, multiple)` pairs (any order, repeats added).
    pub fn from_pairs(pairs: &[(Sym, i64)]) -> Self {
        let mut m: BTreeMap<Sym, i64> = BTreeMap::new();
        for (s, k) in pairs {
            *m.entry(*s).or_insert(0) += k;
        }
        Freq(m.into_iter().filter(|(_, k)| *k != 0).collect())
    }

    /// The sum of two frequencies.
    pub fn add(&self, o: &Freq) -> Freq {
        // merge of two sorted lists
        let mut out = Vec::with_capacity(self.0.len() + o.0.len());
        let (mut i, mut j) = (0, 0);
        while i < self.0.len() || j < o.0.len() {
            match (self.0.get(i), o.0.get(j)) {
                (Some(a), Some(b)) if a.0 == b.0 => {
                    if a.1 + b.1 != 0 {
                        out.push((a.0, a.1 + b.1));
                    }
                    i += 1;
                    j += 1;
                }
                (Some(a), Some(b)) if a.0 < b.0 => {
                    out.push(*a);
                    i += 1;
                }
                (Some(_), Some(b)) | (None, Some(b)) => {
                    out.push(*b);
                    j += 1;
                }
                (Some(a), None) => {
                    out.push(*a);
                    i += 1;
                }
                (None, None) => break,
            }
        }
        Freq(out)
    }

    /// The opposite frequency.
    pub fn neg(&self) -> Freq {
        Freq(self.0.iter().map(|(s, k)| (*s, -k)).collect())
    }

    /// The multiple of `angle`.
    pub fn get(&self, angle: Sym) -> i64 {
        self.0
            .iter()
            .find(|(s, _)| *s == angle)
            .map_or(0, |(_, k)| *k)
    }

    /// This frequency without `angle`.
    pub fn without(&self, angle: Sym) -> Freq {
        Freq(
            self.0
                .iter()
                .filter(|(s, _)| *s != angle)
                .copied()
                .collect(),
        )
    }

    /// Whether zero.
    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    /// Pairs sorted by angle name (for printing and for choosing the
    /// representative of `k` and `-k`).
    fn by_name(&self) -> Vec<(String, i64)> {
        let mut v: Vec<(String, i64)> = self.0.iter().map(|(s, k)| (s.name(), *k)).collect();
        v.sort();
        v
    }

    /// Whether this is the representative of `{k, -k}`: its first nonzero
    /// multiple, by angle name, is positive.
    pub fn is_positive(&self) -> bool {
        self.by_name().first().is_some_and(|(_, k)| *k > 0)
    }

    /// LaTeX, e.g. `3\theta - \beta`.
    pub fn latex(&self) -> String {
        let mut out = String::new();
        for (i, (name, k)) in self.by_name().iter().enumerate() {
            let sign = if *k < 0 { "-" } else { "+" };
            if i == 0 {
                if *k < 0 {
                    out.push('-');
                }
            } else {
                out.push_str(&format!(" {sign} "));
            }
            if k.abs() != 1 {
                out.push_str(&k.abs().to_string());
            }
            out.push_str(name);
        }
        out
    }
}
