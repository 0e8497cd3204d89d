//! Trigonometric polynomials in angle variables, over polynomial
//! coefficients, in the complex-exponential basis:
//! `sum_k c_k exp(i k . angles)`. Products are convolutions, so the
//! product-to-sum formulas are exact by construction; the canonical form
//! (a map from frequency vector to coefficient, zeros dropped) makes
//! equality a comparison.

pub use super::cyclic::CyclicSumRule;
pub use super::freq::Freq;
use super::number::Cq;
use super::poly::Poly;
use super::symbol::Sym;
use std::collections::{BTreeMap, HashMap};
use std::ops::{Add, Mul, Neg, Sub};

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

    pub(super) fn add_term(&mut self, k: Freq, c: Poly) {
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
