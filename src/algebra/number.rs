//! Exact numbers: rationals and the Gaussian rationals `Q(i)` that the
//! complex-exponential basis of trigonometric polynomials needs.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A rational number, exact at any size: held in machine integers while
/// its numerator and denominator fit in 64 bits (the numbers of the
/// paper's algebra nearly always do), in arbitrary precision beyond.
///
/// One number has one representation (lowest terms, positive denominator,
/// the machine form whenever it fits), so equality and hashing compare the
/// representation; the order is the numeric one.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Q(Repr);

#[derive(Clone, PartialEq, Eq, Hash)]
enum Repr {
    /// `n / d` in lowest terms, `d > 0`.
    Small(i64, i64),
    /// A rational whose numerator or denominator does not fit in `i64`.
    Big(BigRational),
}

fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl Q {
    /// `n / d` from big integers (`d` non-zero).
    ///
    /// # Panics
    /// If `d` is zero, as division by zero does.
    pub fn new(n: BigInt, d: BigInt) -> Self {
        Q::from_big(BigRational::new(n, d))
    }

    /// The rational `r`, in its one representation.
    pub fn from_big(r: BigRational) -> Self {
        match (r.numer().to_i64(), r.denom().to_i64()) {
            (Some(n), Some(d)) => Q(Repr::Small(n, d)),
            _ => Q(Repr::Big(r)),
        }
    }

    /// `n / d` from 128-bit integers (`d` non-zero), reduced.
    fn wide(n: i128, d: i128) -> Self {
        assert!(d != 0, "rational with zero denominator");
        let g = gcd_u128(n.unsigned_abs(), d.unsigned_abs()) as i128;
        let (mut n, mut d) = (n / g, d / g);
        if d < 0 {
            (n, d) = (-n, -d);
        }
        match (i64::try_from(n), i64::try_from(d)) {
            (Ok(n), Ok(d)) => Q(Repr::Small(n, d)),
            _ => Q(Repr::Big(BigRational::new(
                BigInt::from(n),
                BigInt::from(d),
            ))),
        }
    }

    fn big(&self) -> BigRational {
        match &self.0 {
            Repr::Small(n, d) => BigRational::new_raw(BigInt::from(*n), BigInt::from(*d)),
            Repr::Big(r) => r.clone(),
        }
    }

    /// The numerator (in lowest terms; it carries the sign).
    pub fn numer(&self) -> BigInt {
        match &self.0 {
            Repr::Small(n, _) => BigInt::from(*n),
            Repr::Big(r) => r.numer().clone(),
        }
    }

    /// The denominator (in lowest terms, positive).
    pub fn denom(&self) -> BigInt {
        match &self.0 {
            Repr::Small(_, d) => BigInt::from(*d),
            Repr::Big(r) => r.denom().clone(),
        }
    }

    /// Whether below zero.
    pub fn is_negative(&self) -> bool {
        match &self.0 {
            Repr::Small(n, _) => *n < 0,
            Repr::Big(r) => r.is_negative(),
        }
    }

    /// Whether above zero.
    pub fn is_positive(&self) -> bool {
        match &self.0 {
            Repr::Small(n, _) => *n > 0,
            Repr::Big(r) => r.is_positive(),
        }
    }

    /// The absolute value.
    pub fn abs(&self) -> Self {
        if self.is_negative() {
            -self
        } else {
            self.clone()
        }
    }

    /// Whether an integer.
    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Repr::Small(_, d) => *d == 1,
            Repr::Big(r) => r.is_integer(),
        }
    }
}

impl Zero for Q {
    fn zero() -> Self {
        Q(Repr::Small(0, 1))
    }
    fn is_zero(&self) -> bool {
        matches!(self.0, Repr::Small(0, _))
    }
}

impl One for Q {
    fn one() -> Self {
        Q(Repr::Small(1, 1))
    }
}

impl ToPrimitive for Q {
    fn to_i64(&self) -> Option<i64> {
        match &self.0 {
            Repr::Small(n, 1) => Some(*n),
            Repr::Small(..) => None,
            Repr::Big(r) => r.to_i64(),
        }
    }
    fn to_u64(&self) -> Option<u64> {
        self.to_i64().and_then(|n| u64::try_from(n).ok())
    }
    fn to_f64(&self) -> Option<f64> {
        self.big().to_f64()
    }
}

impl PartialOrd for Q {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for Q {
    fn cmp(&self, o: &Self) -> Ordering {
        match (&self.0, &o.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => {
                (i128::from(*a) * i128::from(*d)).cmp(&(i128::from(*c) * i128::from(*b)))
            }
            _ => self.big().cmp(&o.big()),
        }
    }
}

impl fmt::Debug for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", fmt_q(self))
    }
}

impl Neg for &Q {
    type Output = Q;
    fn neg(self) -> Q {
        match &self.0 {
            Repr::Small(n, d) => match n.checked_neg() {
                Some(m) => Q(Repr::Small(m, *d)),
                None => Q::wide(-i128::from(*n), i128::from(*d)),
            },
            Repr::Big(r) => Q::from_big(-r),
        }
    }
}

impl Neg for Q {
    type Output = Q;
    fn neg(self) -> Q {
        -&self
    }
}

impl Add for &Q {
    type Output = Q;
    fn add(self, o: &Q) -> Q {
        match (&self.0, &o.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => {
                let (a, b, c, d) = (
                    i128::from(*a),
                    i128::from(*b),
                    i128::from(*c),
                    i128::from(*d),
                );
                if b == d {
                    Q::wide(a + c, b)
                } else {
                    Q::wide(a * d + c * b, b * d)
                }
            }
            _ => Q::from_big(self.big() + o.big()),
        }
    }
}

impl Sub for &Q {
    type Output = Q;
    fn sub(self, o: &Q) -> Q {
        match (&self.0, &o.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => {
                let (a, b, c, d) = (
                    i128::from(*a),
                    i128::from(*b),
                    i128::from(*c),
                    i128::from(*d),
                );
                if b == d {
                    Q::wide(a - c, b)
                } else {
                    Q::wide(a * d - c * b, b * d)
                }
            }
            _ => Q::from_big(self.big() - o.big()),
        }
    }
}

impl Mul for &Q {
    type Output = Q;
    fn mul(self, o: &Q) -> Q {
        match (&self.0, &o.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => Q::wide(
                i128::from(*a) * i128::from(*c),
                i128::from(*b) * i128::from(*d),
            ),
            _ => Q::from_big(self.big() * o.big()),
        }
    }
}

impl Div for &Q {
    type Output = Q;
    /// # Panics
    /// On division by zero.
    fn div(self, o: &Q) -> Q {
        match (&self.0, &o.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => Q::wide(
                i128::from(*a) * i128::from(*d),
                i128::from(*b) * i128::from(*c),
            ),
            _ => Q::from_big(self.big() / o.big()),
        }
    }
}

macro_rules! by_value {
    ($($tr:ident $f:ident),*) => {$(
        impl $tr for Q {
            type Output = Q;
            fn $f(self, o: Q) -> Q {
                (&self).$f(&o)
            }
        }
        impl $tr<&Q> for Q {
            type Output = Q;
            fn $f(self, o: &Q) -> Q {
                (&self).$f(o)
            }
        }
        impl $tr<Q> for &Q {
            type Output = Q;
            fn $f(self, o: Q) -> Q {
                self.$f(&o)
            }
        }
    )*};
}
by_value!(Add add, Sub sub, Mul mul, Div div);

macro_rules! assign {
    ($($tr:ident $f:ident $op:ident),*) => {$(
        impl $tr<&Q> for Q {
            fn $f(&mut self, o: &Q) {
                *self = (&*self).$op(o);
            }
        }
        impl $tr for Q {
            fn $f(&mut self, o: Q) {
                *self = (&*self).$op(&o);
            }
        }
    )*};
}
assign!(AddAssign add_assign add, SubAssign sub_assign sub, MulAssign mul_assign mul);

impl std::iter::Sum for Q {
    fn sum<I: Iterator<Item = Q>>(it: I) -> Q {
        it.fold(Q::zero(), |a, b| a + b)
    }
}

impl<'a> std::iter::Sum<&'a Q> for Q {
    fn sum<I: Iterator<Item = &'a Q>>(it: I) -> Q {
        it.fold(Q::zero(), |a, b| a + b)
    }
}

/// The rational `n / d`.
pub fn q(n: i64, d: i64) -> Q {
    Q::wide(i128::from(n), i128::from(d))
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
    match &x.0 {
        Repr::Small(n, 1) => n.to_string(),
        Repr::Small(n, d) => format!("{n}/{d}"),
        Repr::Big(r) if r.denom().is_one() => r.numer().to_string(),
        Repr::Big(r) => format!("{}/{}", r.numer(), r.denom()),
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
