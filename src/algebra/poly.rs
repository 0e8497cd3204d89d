//! Multivariate polynomials with coefficients in `Q(i)`.

#[allow(unused_imports)]
use super::number::Q;
use super::number::{Cq, latex_q};
use super::symbol::Sym;
use num_traits::{One, Zero};
use std::collections::{BTreeMap, HashMap};
use std::ops::{Add, Mul, Neg, Sub};

/// A product of powers of symbols, sorted by symbol, no zero powers.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Monomial(pub Vec<(Sym, u32)>);

impl Monomial {
    /// The monomial 1.
    pub fn one() -> Self {
        Monomial(Vec::new())
    }

    /// One symbol to the first power.
    pub fn var(s: Sym) -> Self {
        Monomial(vec![(s, 1)])
    }

    /// The product of two monomials.
    pub fn mul(&self, o: &Monomial) -> Monomial {
        let mut out: Vec<(Sym, u32)> = Vec::with_capacity(self.0.len() + o.0.len());
        let (mut i, mut j) = (0, 0);
        while i < self.0.len() || j < o.0.len() {
            match (self.0.get(i), o.0.get(j)) {
                (Some(a), Some(b)) if a.0 == b.0 => {
                    out.push((a.0, a.1 + b.1));
                    i += 1;
                    j += 1;
                }
                (Some(a), Some(b)) if a.0 < b.0 => {
                    out.push(*a);
                    i += 1;
                }
                (Some(_), Some(b)) => {
                    out.push(*b);
                    j += 1;
                }
                (Some(a), None) => {
                    out.push(*a);
                    i += 1;
                }
                (None, Some(b)) => {
                    out.push(*b);
                    j += 1;
                }
                (None, None) => unreachable!(),
            }
        }
        Monomial(out)
    }

    /// `self / o`, when `o` divides `self` (every power of `o` at most that
    /// of `self`).
    pub fn divide(&self, o: &Monomial) -> Option<Monomial> {
        let mut out = self.0.clone();
        for (s, e) in &o.0 {
            let slot = out.iter_mut().find(|(x, _)| x == s)?;
            slot.1 = slot.1.checked_sub(*e)?;
        }
        out.retain(|(_, e)| *e > 0);
        Some(Monomial(out))
    }

    /// The power of `s` in this monomial.
    pub fn degree(&self, s: Sym) -> u32 {
        self.0.iter().find(|(x, _)| *x == s).map_or(0, |(_, e)| *e)
    }

    /// This monomial without `s`.
    pub fn without(&self, s: Sym) -> Monomial {
        Monomial(self.0.iter().filter(|(x, _)| *x != s).copied().collect())
    }

    /// LaTeX, symbols sorted by name so the output does not depend on the
    /// order in which symbols were created.
    pub fn latex(&self) -> String {
        let mut parts: Vec<(String, u32)> = self.0.iter().map(|(s, e)| (s.name(), *e)).collect();
        parts.sort();
        parts
            .iter()
            .map(|(n, e)| {
                if *e == 1 {
                    n.clone()
                } else {
                    format!("{{{n}}}^{{{e}}}")
                }
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// A polynomial: monomials with non-zero coefficients in `Q(i)`.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Poly {
    terms: BTreeMap<Monomial, Cq>,
}

impl Poly {
    /// Zero.
    pub fn zero() -> Self {
        Poly::default()
    }

    /// A constant.
    pub fn constant(c: Cq) -> Self {
        Poly::term(Monomial::one(), c)
    }

    /// An integer constant.
    pub fn int(n: i64) -> Self {
        Poly::constant(Cq::int(n))
    }

    /// A rational constant.
    pub fn rational(r: Q) -> Self {
        Poly::constant(Cq::real(r))
    }

    /// One symbol.
    pub fn var(s: Sym) -> Self {
        Poly::term(Monomial::var(s), Cq::one())
    }

    /// The symbol with this name.
    pub fn sym(name: &str) -> Self {
        Poly::var(Sym::new(name))
    }

    /// `c m`.
    pub fn term(m: Monomial, c: Cq) -> Self {
        let mut terms = BTreeMap::new();
        if !c.is_zero() {
            terms.insert(m, c);
        }
        Poly { terms }
    }

    /// `self / (c m)`, when the monomial `m` divides every term and `c` is
    /// not zero; `None` otherwise (a quotient that is no polynomial).
    pub fn divide_by_term(&self, m: &Monomial, c: &Cq) -> Option<Poly> {
        let inv = c.inv()?;
        let mut terms = BTreeMap::new();
        for (k, v) in &self.terms {
            terms.insert(k.divide(m)?, v * &inv);
        }
        Some(Poly { terms })
    }

    /// The single term `(m, c)` of a one-term polynomial.
    pub fn single_term(&self) -> Option<(&Monomial, &Cq)> {
        let mut it = self.terms.iter();
        match (it.next(), it.next()) {
            (Some(t), None) => Some(t),
            _ => None,
        }
    }

    /// Whether zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The terms.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &Cq)> {
        self.terms.iter()
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether there are no terms.
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    fn add_term(&mut self, m: Monomial, c: Cq) {
        if c.is_zero() {
            return;
        }
        match self.terms.get_mut(&m) {
            Some(v) => {
                *v = &*v + &c;
                if v.is_zero() {
                    self.terms.remove(&m);
                }
            }
            None => {
                self.terms.insert(m, c);
            }
        }
    }

    /// `c * self`.
    pub fn scale(&self, c: &Cq) -> Poly {
        if c.is_zero() {
            return Poly::zero();
        }
        Poly {
            terms: self.terms.iter().map(|(m, v)| (m.clone(), v * c)).collect(),
        }
    }

    /// The complex conjugate (symbols are real).
    pub fn conj(&self) -> Poly {
        Poly {
            terms: self
                .terms
                .iter()
                .map(|(m, v)| (m.clone(), v.conj()))
                .collect(),
        }
    }

    /// `d/ds`.
    pub fn derivative(&self, s: Sym) -> Poly {
        let mut out = Poly::zero();
        for (m, c) in &self.terms {
            let e = m.degree(s);
            if e == 0 {
                continue;
            }
            let mut rest = m.without(s);
            if e > 1 {
                rest = rest.mul(&Monomial(vec![(s, e - 1)]));
            }
            out.add_term(rest, c * &Cq::int(i64::from(e)));
        }
        out
    }

    /// Replace symbol `s` by the polynomial `by`.
    pub fn substitute(&self, s: Sym, by: &Poly) -> Poly {
        let mut out = Poly::zero();
        for (m, c) in &self.terms {
            let e = m.degree(s);
            let mut t = Poly::term(m.without(s), c.clone());
            for _ in 0..e {
                t = &t * by;
            }
            out += &t;
        }
        out
    }

    /// The symbols that occur.
    pub fn symbols(&self) -> Vec<Sym> {
        let mut v: Vec<Sym> = self
            .terms
            .keys()
            .flat_map(|m| m.0.iter().map(|(s, _)| *s))
            .collect();
        v.sort();
        v.dedup();
        v
    }

    /// The constant, if the polynomial has no symbol.
    pub fn as_constant(&self) -> Option<Cq> {
        match self.terms.len() {
            0 => Some(Cq::zero()),
            1 => self.terms.get(&Monomial::one()).cloned(),
            _ => None,
        }
    }

    /// Evaluate with floating-point values of the symbols.
    pub fn eval(&self, values: &HashMap<Sym, f64>) -> Result<(f64, f64), Sym> {
        let (mut re, mut im) = (0.0, 0.0);
        for (m, c) in &self.terms {
            let mut v = 1.0;
            for (s, e) in &m.0 {
                let x = *values.get(s).ok_or(*s)?;
                v *= x.powi(*e as i32);
            }
            let (cr, ci) = c.to_f64();
            re += cr * v;
            im += ci * v;
        }
        Ok((re, im))
    }

    /// Whether every coefficient is real.
    pub fn is_real(&self) -> bool {
        self.terms.values().all(|c| c.im.is_zero())
    }

    /// LaTeX, terms sorted by their printed monomial.
    pub fn latex(&self) -> String {
        if self.terms.is_empty() {
            return "0".to_string();
        }
        let mut parts: Vec<(String, &Cq)> =
            self.terms.iter().map(|(m, c)| (m.latex(), c)).collect();
        parts.sort_by(|a, b| a.0.cmp(&b.0));
        let mut out = String::new();
        for (k, (m, c)) in parts.iter().enumerate() {
            let (text, negative) = coefficient_latex(c, m.is_empty());
            if k == 0 {
                if negative {
                    out.push('-');
                }
            } else {
                out.push_str(if negative { " - " } else { " + " });
            }
            out.push_str(&text);
            if !m.is_empty() {
                if !text.is_empty() {
                    out.push(' ');
                }
                out.push_str(m);
            }
        }
        out
    }
}

/// A coefficient's LaTeX without its sign, and whether it is negative. A
/// unit coefficient in front of a monomial prints as nothing.
fn coefficient_latex(c: &Cq, alone: bool) -> (String, bool) {
    if c.im.is_zero() {
        let negative = c.re.is_negative();
        let a = c.re.abs();
        if a.is_one() && !alone {
            (String::new(), negative)
        } else {
            (latex_q(&a), negative)
        }
    } else if c.re.is_zero() {
        let negative = c.im.is_negative();
        let a = c.im.abs();
        if a.is_one() {
            ("i".to_string(), negative)
        } else {
            (format!("{}\\,i", latex_q(&a)), negative)
        }
    } else {
        (
            format!("\\left({} + {}\\,i\\right)", latex_q(&c.re), latex_q(&c.im)),
            false,
        )
    }
}

impl Add for &Poly {
    type Output = Poly;
    fn add(self, o: &Poly) -> Poly {
        let mut out = self.clone();
        out += o;
        out
    }
}

impl std::ops::AddAssign<&Poly> for Poly {
    fn add_assign(&mut self, o: &Poly) {
        for (m, c) in &o.terms {
            self.add_term(m.clone(), c.clone());
        }
    }
}

impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, o: &Poly) -> Poly {
        let mut out = self.clone();
        for (m, c) in &o.terms {
            out.add_term(m.clone(), -c);
        }
        out
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        self.scale(&Cq::int(-1))
    }
}

impl Mul for &Poly {
    type Output = Poly;
    fn mul(self, o: &Poly) -> Poly {
        let mut out = Poly::zero();
        for (ma, ca) in &self.terms {
            for (mb, cb) in &o.terms {
                out.add_term(ma.mul(mb), ca * cb);
            }
        }
        out
    }
}
