//! Exact numbers: rationals and the Gaussian rationals `Q(i)` that the
//! complex-exponential basis of trigonometric polynomials needs.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// A rational number (arbitrary precision).
pub type Q = BigRational;

/// The rational `n / d`.
pub fn q(n: i64, d: i64) -> Q {
    Q::new(BigInt::from(n), BigInt::from(d))
}

/// `a + b i` with `a, b` rational.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cq {
    /// Real part.
    pub re: Q,
    /// Imaginary part.
    pub im: Q,
}

impl Cq {
    /// `re + im i`.
    pub fn new(re: Q, im: Q) -> Self {
        Cq { re, im }
    }
    /// A rational.
    pub fn real(re: Q) -> Self {
        Cq { re, im: Q::zero() }
    }
    /// An integer.
    pub fn int(n: i64) -> Self {
        Cq::real(q(n, 1))
    }
    /// `i`.
    pub fn i() -> Self {
        Cq::new(Q::zero(), Q::one())
    }
    /// Zero.
    pub fn zero() -> Self {
        Cq::int(0)
    }
    /// One.
    pub fn one() -> Self {
        Cq::int(1)
    }
    /// Whether zero.
    pub fn is_zero(&self) -> bool {
        self.re.is_zero() && self.im.is_zero()
    }
    /// The complex conjugate.
    pub fn conj(&self) -> Self {
        Cq::new(self.re.clone(), -self.im.clone())
    }
    /// The inverse, for a non-zero number.
    pub fn inv(&self) -> Option<Self> {
        let d = &self.re * &self.re + &self.im * &self.im;
        if d.is_zero() {
            return None;
        }
        Some(Cq::new(&self.re / &d, -&self.im / &d))
    }
    /// Nearest `(re, im)` in floating point.
    pub fn to_f64(&self) -> (f64, f64) {
        (
            self.re.to_f64().unwrap_or(f64::NAN),
            self.im.to_f64().unwrap_or(f64::NAN),
        )
    }
}

impl Add for &Cq {
    type Output = Cq;
    fn add(self, o: &Cq) -> Cq {
        Cq::new(&self.re + &o.re, &self.im + &o.im)
    }
}

impl Sub for &Cq {
    type Output = Cq;
    fn sub(self, o: &Cq) -> Cq {
        Cq::new(&self.re - &o.re, &self.im - &o.im)
    }
}

impl Mul for &Cq {
    type Output = Cq;
    fn mul(self, o: &Cq) -> Cq {
        Cq::new(
            &self.re * &o.re - &self.im * &o.im,
            &self.re * &o.im + &self.im * &o.re,
        )
    }
}

impl Neg for &Cq {
    type Output = Cq;
    fn neg(self) -> Cq {
        Cq::new(-self.re.clone(), -self.im.clone())
    }
}

fn fmt_q(x: &Q) -> String {
    if x.denom().is_one() {
        x.numer().to_string()
    } else {
        format!("{}/{}", x.numer(), x.denom())
    }
}

impl fmt::Display for Cq {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.re.is_zero(), self.im.is_zero()) {
            (_, true) => write!(f, "{}", fmt_q(&self.re)),
            (true, false) => write!(f, "{}i", fmt_q(&self.im)),
            (false, false) => {
                let sign = if self.im.is_negative() { "-" } else { "+" };
                write!(f, "({} {sign} {}i)", fmt_q(&self.re), fmt_q(&self.im.abs()))
            }
        }
    }
}

/// LaTeX of a rational: `\frac{a}{b}` or an integer.
pub fn latex_q(x: &Q) -> String {
    if x.denom().is_one() {
        x.numer().to_string()
    } else {
        let sign = if x.is_negative() { "-" } else { "" };
        format!("{sign}\\frac{{{}}}{{{}}}", x.numer().abs(), x.denom())
    }
}
