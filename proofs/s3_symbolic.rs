//! The §3 setting in exact algebra: the absorber equation (16) as a
//! polynomial in the rotor and absorber coordinates and their time
//! derivatives (jets), and its substitution by trigonometric responses.
//!
//! The tuning order enters as `n_g^2` for `l_g / r_g` (the paper defines
//! `n_g = sqrt(l_g / r_g)` right after Eq. (17)), so that no division is
//! needed.

use super::s2_symbolic::theta;
use crate::algebra::{Clock, Freq, Poly, Sym, Trig};

/// The absorber's pivot angle.
pub fn beta() -> Sym {
    Sym::new(r"\beta")
}

/// The jet symbols of a coordinate: value, first and second derivative.
pub fn jet(name: &str) -> [Sym; 3] {
    [
        Sym::new(name),
        Sym::new(&format!(r"\dot{{{name}}}")),
        Sym::new(&format!(r"\ddot{{{name}}}")),
    ]
}

fn p(name: &str) -> Poly {
    Poly::sym(name)
}

/// `Omega^2`.
pub fn omega2() -> Poly {
    &p(r"\Omega") * &p(r"\Omega")
}

/// `n_g^2`.
pub fn n2() -> Poly {
    &p("n_g") * &p("n_g")
}

/// `l_g + r_g`.
pub fn l_plus_r() -> Poly {
    &p("l_g") + &p("r_g")
}

/// Which Eq. (16).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Eq16 {
    /// As printed: `(l_g + r_g) \ddot{u}` and a single dot on `s`.
    Printed,
    /// With `\ddot{\mu}` and `\ddot{s}`.
    Corrected,
}

/// Eq. (16) as a trigonometric polynomial in `beta` over the jets of
/// `x, y, mu, s`.
pub fn eq16(which: Eq16) -> Trig {
    let sb = Trig::sin(Freq::of(beta(), 1));
    let cb = Trig::cos(Freq::of(beta(), 1));
    let [x, xd, xdd] = jet("x").map(Poly::var);
    let [y, yd, ydd] = jet("y").map(Poly::var);
    let [_, _, mudd] = jet(r"\mu").map(Poly::var);
    let [s, sd, sdd] = jet("s").map(Poly::var);
    let (rot, arc) = match which {
        Eq16::Printed => (p(r"\ddot{u}"), sd),
        Eq16::Corrected => (mudd, sdd),
    };
    let two_omega = &Poly::int(2) * &p(r"\Omega");
    let mut e = Trig::zero();
    e += &sb.scale(&-&xdd);
    e += &cb.scale(&ydd);
    e += &Trig::constant(&l_plus_r() * &rot);
    e += &Trig::constant(arc);
    e += &cb.scale(&(&two_omega * &xd));
    e += &sb.scale(&(&two_omega * &yd));
    e += &sb.scale(&(&omega2() * &x));
    e += &cb.scale(&-&(&omega2() * &y));
    e += &Trig::constant(&(&omega2() * &n2()) * &s);
    e
}

/// Replace the jets of each named coordinate by a response and its
/// derivatives (a coordinate not given is set to zero).
pub fn substitute(equation: &Trig, responses: &[(&str, Trig)]) -> Trig {
    let clock = Clock::paper();
    let mut out = equation.clone();
    for name in ["x", "y", r"\mu", "s"] {
        let response = responses
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, r)| r.clone())
            .unwrap_or_default();
        let jets = jet(name);
        for (order, sym) in jets.iter().enumerate() {
            let value = response.derivative_n(&clock, order as u32);
            out = out.substitute(*sym, &value);
        }
    }
    out
}

/// `sin(k theta + b beta)`.
pub fn sin_tb(k: i64, b: i64) -> Trig {
    Trig::sin(Freq::from_pairs(&[(theta(), k), (beta(), b)]))
}

/// `cos(k theta + b beta)`.
pub fn cos_tb(k: i64, b: i64) -> Trig {
    Trig::cos(Freq::from_pairs(&[(theta(), k), (beta(), b)]))
}

/// An amplitude symbol such as `A_{2}`.
pub fn amp(name: &str, j: i64) -> Poly {
    Poly::var(Sym::indexed(name, j))
}

/// Eqs. (14a), (14b), (15) with harmonics `j = 1..=harmonics`:
/// `(x, y, s)` for the translational response.
pub fn translational_response(n: i64, harmonics: i64) -> (Trig, Trig, Trig) {
    let (mut x, mut y, mut s) = (Trig::zero(), Trig::zero(), Trig::zero());
    for j in 1..=harmonics {
        let (minus, plus) = (j * n - 1, j * n + 1);
        x += &cos_tb(minus, 0).scale(&amp("A", j));
        x += &cos_tb(plus, 0).scale(&amp("B", j));
        y += &sin_tb(minus, 0).scale(&amp("A", j));
        y += &sin_tb(plus, 0).scale(&-&amp("B", j));
        s += &sin_tb(minus, -1).scale(&amp("C", j));
        s += &sin_tb(plus, 1).scale(&amp("D", j));
    }
    (x, y, s)
}

/// The oscillating parts of Eqs. (21a)-(21b): `(mu, s)` for the
/// rotational response.
pub fn rotational_response(n: i64, harmonics: i64) -> (Trig, Trig) {
    let (mut mu, mut s) = (Trig::zero(), Trig::zero());
    for j in 1..=harmonics {
        mu += &sin_tb(j * n, 0).scale(&amp("E", j));
        s += &sin_tb(j * n, 0).scale(&amp("H", j));
    }
    (mu, s)
}

/// `(jN)^2` and friends as polynomials.
pub fn int(v: i64) -> Poly {
    Poly::int(v)
}
