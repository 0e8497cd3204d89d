//! §2 in exact algebra: the loads of Eq. (2) as trigonometric polynomials
//! in the rotor angle `theta = Omega t` and a substructure's spacing angle
//! `psi`, with the Fourier coefficients `P_i, Q_i, S_i, T_i` as symbols,
//! the reactions of Eq. (1), and the net loads by the cyclic-sum rule, each
//! step recorded as a certified derivation.

use crate::algebra::derivation::{Certificate, Derivation, abbreviate};
use crate::algebra::{Freq, Poly, Sym, Trig, q};

/// `theta = Omega t`.
pub fn theta() -> Sym {
    Sym::new(r"\theta")
}

/// A substructure's spacing angle.
pub fn psi() -> Sym {
    Sym::new(r"\psi")
}

/// The coefficient symbol `name_i` for `0 <= i <= truncation`, zero
/// outside (and `Q_0 = T_0 = 0`: Eq. (2) has no sine at order 0).
pub fn coefficient(name: &str, i: i64, truncation: i64) -> Poly {
    if i < 0 || i > truncation || (i == 0 && (name == "Q" || name == "T")) {
        Poly::zero()
    } else {
        Poly::var(Sym::indexed(name, i))
    }
}

/// `i theta + m psi`.
pub fn freq(i: i64, m: i64) -> Freq {
    Freq::from_pairs(&[(theta(), i), (psi(), m)])
}

/// Eq. (2): `(R_1, R_2)` of one substructure at `theta + psi`, harmonics
/// `0..=truncation`.
pub fn loads(truncation: i64) -> (Trig, Trig) {
    let mut r1 = Trig::constant(coefficient("P", 0, truncation));
    let mut r2 = Trig::constant(coefficient("S", 0, truncation));
    for i in 1..=truncation {
        let c = Trig::cos(freq(i, i));
        let s = Trig::sin(freq(i, i));
        r1 += &c.scale(&coefficient("P", i, truncation));
        r1 += &s.scale(&coefficient("Q", i, truncation));
        r2 += &c.scale(&coefficient("S", i, truncation));
        r2 += &s.scale(&coefficient("T", i, truncation));
    }
    (r1, r2)
}

/// Eq. (1) for one substructure at angle `psi`: `(F_xk, F_yk)`.
pub fn reaction(r1: &Trig, r2: &Trig) -> (Trig, Trig) {
    let c = Trig::cos(Freq::of(psi(), 1));
    let s = Trig::sin(Freq::of(psi(), 1));
    let fx = &(r1 * &c) + &(r2 * &s);
    let fy = &(r1 * &s) - &(r2 * &c);
    (fx, fy)
}

/// Which net load to derive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Net {
    /// `F_x`.
    Fx,
    /// `F_y`.
    Fy,
    /// The torque, from the cross product of the attachment point
    /// `L (cos psi, sin psi)` with the Eq. (1) force.
    Torque,
}

/// The net load over `N` substructures, derived from Eqs. (1)-(2) and the
/// cyclic-sum rule, with its derivation.
pub fn net(which: Net, n: u64, truncation: i64, record: bool) -> (Trig, Derivation) {
    let mut d = Derivation::new(match which {
        Net::Fx => "eq04",
        Net::Fy => "eq05",
        Net::Torque => "eq07",
    });
    let (r1, r2) = loads(truncation);
    let mut d = Recorder {
        d: &mut d,
        on: record,
    };
    d.step(
        format!(
            "Eq. (2), harmonics 0..={truncation}: R_1 at theta + psi ({} exponential terms)",
            r1.len()
        ),
        || abbreviate(&r1.latex()),
        || vec![Certificate::Given(vec![r1.clone(), r2.clone()])],
    );
    let (fx, fy) = reaction(&r1, &r2);
    let (c, s) = (Trig::cos(Freq::of(psi(), 1)), Trig::sin(Freq::of(psi(), 1)));
    // the pairs whose products sum to the load of one substructure
    let pairs = match which {
        Net::Fx => vec![(r1.clone(), c), (r2.clone(), s)],
        Net::Fy => vec![(r1.clone(), s), (r2.clone(), -&c)],
        Net::Torque => {
            let l = Poly::sym("L");
            // L (cos psi F_yk - sin psi F_xk), F_xk and F_yk by Eq. (1)
            let (cl, sl) = (c.scale(&l), s.scale(&l));
            vec![
                (r1.clone(), &(&cl * &s) - &(&sl * &c)),
                (r2.clone(), -&(&(&cl * &c) + &(&sl * &s))),
            ]
        }
    };
    let one = match which {
        Net::Fx => fx,
        Net::Fy => fy,
        Net::Torque => {
            let l = Poly::sym("L");
            let c = Trig::cos(Freq::of(psi(), 1)).scale(&l);
            let s = Trig::sin(Freq::of(psi(), 1)).scale(&l);
            &(&c * &fy) - &(&s * &fx)
        }
    };
    d.step(
        format!(
            "one substructure: {} by Eq. (1), products expanded exactly ({} terms)",
            match which {
                Net::Fx => "F_xk",
                Net::Fy => "F_yk",
                Net::Torque => "L e_r x F_k",
            },
            one.len()
        ),
        || abbreviate(&one.latex()),
        || {
            vec![Certificate::Products {
                took: pairs.clone(),
                gave: one.clone(),
            }]
        },
    );
    let sum = cyclic_sum_recorded(&one, n, d.d, d.on);
    (sum, derivation_of(d))
}

/// The sum over `psi_k = 2 pi (k-1) / n` by the cyclic-sum rule, with the
/// rule's step recorded in `derivation` when `record`.
pub fn cyclic_sum_recorded(
    per_k: &Trig,
    n: u64,
    derivation: &mut Derivation,
    record: bool,
) -> Trig {
    let (sum, rule) = per_k.cyclic_sum(psi(), n);
    if record {
        derivation.certified(
            format!(
                "cyclic-sum rule over psi_k = 2 pi (k-1)/{n}: sum_k e^(i m psi_k) = {n} if {n} | m, else 0 (kept {}, dropped {})",
                rule.kept, rule.dropped
            ),
            abbreviate(&sum.latex()),
            vec![Certificate::CyclicSum {
                angle: psi(),
                n,
                took: per_k.clone(),
                gave: sum.clone(),
            }],
        );
    }
    sum
}

/// Records steps only when on.
struct Recorder<'a> {
    d: &'a mut Derivation,
    on: bool,
}

impl Recorder<'_> {
    fn step(
        &mut self,
        rule: String,
        latex: impl FnOnce() -> String,
        certificate: impl FnOnce() -> Vec<Certificate>,
    ) {
        if self.on {
            self.d.certified(rule, latex(), certificate());
        }
    }
}

fn derivation_of(r: Recorder<'_>) -> Derivation {
    r.d.clone()
}

/// `c (a cos(n theta) + b sin(n theta))` for polynomials `a`, `b`.
pub fn harmonic(n: i64, a: &Poly, b: &Poly) -> Trig {
    let th = Freq::of(theta(), n);
    if n == 0 {
        return Trig::constant(a.clone());
    }
    &Trig::cos(th.clone()).scale(a) + &Trig::sin(th).scale(b)
}

/// `N / 2` as a polynomial.
pub fn half(n: u64) -> Poly {
    Poly::rational(q(n as i64, 2))
}

/// Coefficients `(P_i, Q_i, S_i, T_i)` of one order, as polynomials.
pub type SymbolicCoefficients = (Poly, Poly, Poly, Poly);

/// The coefficients of order `i` (zero outside `0..=truncation`).
pub fn coefficients(i: i64, truncation: i64) -> SymbolicCoefficients {
    (
        coefficient("P", i, truncation),
        coefficient("Q", i, truncation),
        coefficient("S", i, truncation),
        coefficient("T", i, truncation),
    )
}
