//! Trigonometric polynomials in angle variables, over polynomial
//! coefficients, in the complex-exponential basis:
//! `sum_k c_k exp(i k . angles)`. Products are convolutions, so the
//! product-to-sum formulas are exact by construction; the canonical form
//! (a map from frequency vector to coefficient, zeros dropped) makes
//! equality a comparison.

use super::number::Cq;
use super::poly::Poly;
use super::symbol::Sym;
use std::collections::{BTreeMap, HashMap};
use std::ops::{Add, Mul, Neg, Sub};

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

/// A trigonometric polynomial.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Trig {
    terms: BTreeMap<Freq, Poly>,
}

impl Trig {
    /// Zero.
    pub fn zero() -> Self {
        Trig::default()
    }

    /// A polynomial (frequency zero).
    pub fn constant(p: Poly) -> Self {
        Trig::exp(Freq::zero(), p)
    }

    /// `c exp(i k . angles)`.
    pub fn exp(k: Freq, c: Poly) -> Self {
        let mut terms = BTreeMap::new();
        if !c.is_zero() {
            terms.insert(k, c);
        }
        Trig { terms }
    }

    /// `cos(k . angles)`.
    pub fn cos(k: Freq) -> Self {
        let half = Poly::rational(super::number::q(1, 2));
        &Trig::exp(k.clone(), half.clone()) + &Trig::exp(k.neg(), half)
    }

    /// `sin(k . angles) = (e^{ik} - e^{-ik}) / (2i)`.
    pub fn sin(k: Freq) -> Self {
        let minus_half_i = Poly::constant(Cq::new(super::number::q(0, 1), super::number::q(-1, 2)));
        let half_i = Poly::constant(Cq::new(super::number::q(0, 1), super::number::q(1, 2)));
        &Trig::exp(k.clone(), minus_half_i) + &Trig::exp(k.neg(), half_i)
    }

    /// Whether zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The terms, by frequency.
    pub fn terms(&self) -> impl Iterator<Item = (&Freq, &Poly)> {
        self.terms.iter()
    }

    /// Number of exponential terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether there are no terms.
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The coefficient of `exp(i k . angles)`.
    pub fn coefficient(&self, k: &Freq) -> Poly {
        self.terms.get(k).cloned().unwrap_or_default()
    }

    fn add_term(&mut self, k: Freq, c: Poly) {
        if c.is_zero() {
            return;
        }
        match self.terms.get_mut(&k) {
            Some(v) => {
                *v += &c;
                if v.is_zero() {
                    self.terms.remove(&k);
                }
            }
            None => {
                self.terms.insert(k, c);
            }
        }
    }

    /// `p * self` for a polynomial `p`.
    pub fn scale(&self, p: &Poly) -> Trig {
        let mut out = Trig::zero();
        for (k, c) in &self.terms {
            out.add_term(k.clone(), c * p);
        }
        out
    }

    /// The time derivative: each angle turns at its rate, and `clock.time`
    /// (the symbol `t` of secular terms) has rate one.
    pub fn derivative(&self, clock: &Clock) -> Trig {
        let mut out = Trig::zero();
        for (k, c) in &self.terms {
            let mut rate = Poly::zero();
            for (angle, m) in &k.0 {
                if let Some(r) = clock.rates.get(angle) {
                    rate = &rate + &r.scale(&Cq::int(*m));
                }
            }
            let spin = (&rate * c).scale(&Cq::i());
            let secular = c.derivative(clock.time);
            out.add_term(k.clone(), &spin + &secular);
        }
        out
    }

    /// The `n`-th time derivative.
    pub fn derivative_n(&self, clock: &Clock, n: u32) -> Trig {
        (0..n).fold(self.clone(), |f, _| f.derivative(clock))
    }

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
        for (k, c) in &self.terms {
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

    /// Replace the symbol `s` in every coefficient by the trigonometric
    /// polynomial `by`.
    pub fn substitute(&self, s: Sym, by: &Trig) -> Trig {
        let mut out = Trig::zero();
        for (k, c) in &self.terms {
            for (m, v) in c.terms() {
                let e = m.degree(s);
                let mut t = Trig::exp(k.clone(), Poly::term(m.without(s), v.clone()));
                for _ in 0..e {
                    t = &t * by;
                }
                out += &t;
            }
        }
        out
    }

    /// Replace a symbol by a polynomial in every coefficient.
    pub fn substitute_poly(&self, s: Sym, by: &Poly) -> Trig {
        let mut out = Trig::zero();
        for (k, c) in &self.terms {
            out.add_term(k.clone(), c.substitute(s, by));
        }
        out
    }

    /// `self / by` for a single exponential term `by = c m exp(i k . angles)`
    /// (one frequency, one monomial): every frequency shifted by `-k`,
    /// every coefficient divided by `c m`. `None` when `by` is not such a
    /// term or `m` does not divide a coefficient.
    pub fn divide_by_term(&self, by: &Trig) -> Option<Trig> {
        let (k, c) = by.single_term()?;
        let (m, cq) = c.single_term()?;
        let shift = k.neg();
        let mut out = Trig::zero();
        for (f, v) in &self.terms {
            out.add_term(f.add(&shift), v.divide_by_term(m, cq)?);
        }
        Some(out)
    }

    /// The single term of a one-term trigonometric polynomial.
    pub fn single_term(&self) -> Option<(&Freq, &Poly)> {
        let mut it = self.terms.iter();
        match (it.next(), it.next()) {
            (Some(t), None) => Some(t),
            _ => None,
        }
    }

    /// The complex conjugate, for real angles and symbols: every frequency
    /// negated, every coefficient conjugated.
    pub fn conj(&self) -> Trig {
        let mut out = Trig::zero();
        for (k, c) in &self.terms {
            out.add_term(k.neg(), c.conj());
        }
        out
    }

    /// The derivative with respect to a coefficient symbol `s` (the
    /// coefficients' partial derivative; the angles are left alone).
    pub fn coefficient_derivative(&self, s: Sym) -> Trig {
        let mut out = Trig::zero();
        for (k, c) in &self.terms {
            out.add_term(k.clone(), c.derivative(s));
        }
        out
    }

    /// The complex amplitude at frequency `f >= 0` of `angle`: the terms
    /// whose multiple of `angle` is exactly `f`, with `angle` removed, so
    /// that the slice at `f` is `X e^{i f angle} + conj` (for `f > 0`) or `X`
    /// (for `f = 0`).
    pub fn phasor(&self, angle: Sym, f: i64) -> Trig {
        let mut out = Trig::zero();
        for (k, c) in &self.terms {
            if k.get(angle) == f {
                out.add_term(k.without(angle), c.clone());
            }
        }
        out
    }

    /// The part at one frequency `f` of `angle`: every term whose multiple
    /// of `angle` is `f` or `-f` (whatever the other angles), so the part is
    /// real when the whole is.
    pub fn slice(&self, angle: Sym, f: i64) -> Trig {
        Trig {
            terms: self
                .terms
                .iter()
                .filter(|(k, _)| k.get(angle).abs() == f.abs())
                .map(|(k, c)| (k.clone(), c.clone()))
                .collect(),
        }
    }

    /// Evaluate in floating point at the given angles and symbol values.
    pub fn eval(&self, values: &HashMap<Sym, f64>) -> Result<(f64, f64), Sym> {
        let (mut re, mut im) = (0.0, 0.0);
        for (k, c) in &self.terms {
            let mut phase = 0.0;
            for (a, m) in &k.0 {
                phase += (*m as f64) * values.get(a).ok_or(*a)?;
            }
            let (cr, ci) = c.eval(values)?;
            let (s, co) = phase.sin_cos();
            re += cr * co - ci * s;
            im += cr * s + ci * co;
        }
        Ok((re, im))
    }

    /// Whether the polynomial is real: `c_{-k} = conj(c_k)` for every `k`.
    pub fn is_real(&self) -> bool {
        self.terms
            .iter()
            .all(|(k, c)| self.coefficient(&k.neg()) == c.conj())
    }

    /// The real form: `(k, a_k, b_k)` with
    /// `a_0 + sum_k a_k cos(k . angles) + b_k sin(k . angles)`, one entry
    /// per representative frequency (see [`Freq::is_positive`]).
    pub fn real_form(&self) -> Vec<(Freq, Poly, Poly)> {
        let mut keys: Vec<Freq> = self
            .terms
            .keys()
            .map(|k| {
                if k.is_zero() || k.is_positive() {
                    k.clone()
                } else {
                    k.neg()
                }
            })
            .collect();
        keys.sort_by_key(|k| k.latex());
        keys.dedup();
        keys.into_iter()
            .map(|k| {
                let plus = self.coefficient(&k);
                if k.is_zero() {
                    return (k, plus, Poly::zero());
                }
                let minus = self.coefficient(&k.neg());
                let a = &plus + &minus;
                let b = (&plus - &minus).scale(&Cq::i());
                (k, a, b)
            })
            .collect()
    }

    /// LaTeX of the real form.
    pub fn latex(&self) -> String {
        let mut parts = Vec::new();
        for (k, a, b) in self.real_form() {
            if k.is_zero() {
                parts.push(paren(&a.latex()));
                continue;
            }
            if !a.is_zero() {
                parts.push(format!("{} \\cos({})", paren(&a.latex()), k.latex()));
            }
            if !b.is_zero() {
                parts.push(format!("{} \\sin({})", paren(&b.latex()), k.latex()));
            }
        }
        if parts.is_empty() {
            "0".to_string()
        } else {
            parts.join(" + ")
        }
    }
}

fn paren(s: &str) -> String {
    if s.contains(' ') || s.starts_with('-') {
        format!("\\left({s}\\right)")
    } else {
        s.to_string()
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

/// The rates at which the angles turn, and the time symbol.
#[derive(Clone, Debug)]
pub struct Clock {
    /// The symbol `t` for secular terms.
    pub time: Sym,
    /// `d(angle)/dt` for every angle that turns.
    pub rates: HashMap<Sym, Poly>,
}

impl Clock {
    /// The paper's clock: `theta = Omega t` turns at `Omega`; the spacing
    /// angles `psi` and `beta` are constant.
    pub fn paper() -> Self {
        let mut rates = HashMap::new();
        rates.insert(Sym::new(r"\theta"), Poly::sym(r"\Omega"));
        Clock {
            time: Sym::new("t"),
            rates,
        }
    }
}

impl Add for &Trig {
    type Output = Trig;
    fn add(self, o: &Trig) -> Trig {
        let mut out = self.clone();
        out += o;
        out
    }
}

impl std::ops::AddAssign<&Trig> for Trig {
    fn add_assign(&mut self, o: &Trig) {
        for (k, c) in &o.terms {
            self.add_term(k.clone(), c.clone());
        }
    }
}

impl Sub for &Trig {
    type Output = Trig;
    fn sub(self, o: &Trig) -> Trig {
        self + &(-o)
    }
}

impl Neg for &Trig {
    type Output = Trig;
    fn neg(self) -> Trig {
        self.scale(&Poly::int(-1))
    }
}

impl Mul for &Trig {
    type Output = Trig;
    fn mul(self, o: &Trig) -> Trig {
        let mut out = Trig::zero();
        for (ka, ca) in &self.terms {
            for (kb, cb) in &o.terms {
                out.add_term(ka.add(kb), ca * cb);
            }
        }
        out
    }
}
