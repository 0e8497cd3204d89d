//! §3 in exact algebra: the absorber equation (16) as a polynomial in the
//! rotor and absorber coordinates and their time derivatives (jets), the
//! responses of Eqs. (14)-(15) and (21), their substitution (certified, for
//! a replay), and the harmonic balance that follows: coefficient ratios and
//! determinants at each order.
//!
//! The tuning order enters as `n_g^2` for `l_g / r_g` (the paper defines
//! `n_g = sqrt(l_g / r_g)` right after Eq. (17)), so that no division is
//! needed.

use super::loads::theta;
use crate::algebra::derivation::{Certificate, Derivation, Operation};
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

/// The absorber equation, Eq. (16) with `\ddot{\mu}` and `\ddot{s}` (the
/// claim eq16 checks it against the model's own rows and reports the printed
/// form's slips), as a trigonometric polynomial in `beta` over the jets of
/// `x, y, mu, s`.
pub fn absorber_equation() -> Trig {
    let sb = Trig::sin(Freq::of(beta(), 1));
    let cb = Trig::cos(Freq::of(beta(), 1));
    let [x, xd, xdd] = jet("x").map(Poly::var);
    let [y, yd, ydd] = jet("y").map(Poly::var);
    let [_, _, mudd] = jet(r"\mu").map(Poly::var);
    let [s, _, sdd] = jet("s").map(Poly::var);
    let (rot, arc) = (mudd, sdd);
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
    jets_of(responses)
        .iter()
        .fold(equation.clone(), |out, (sym, value)| {
            out.substitute(*sym, value)
        })
}

/// [`substitute`] with the certificates of its rules, for a replay: each
/// response's time derivatives, then the substitution of every jet.
pub fn substitute_certified(
    equation: &Trig,
    responses: &[(&str, Trig)],
) -> (Trig, Vec<Certificate>) {
    let jets = jets_of(responses);
    let mut certificates = Vec::new();
    // three jets per coordinate: value, first and second derivative
    for jet in jets.chunks(3) {
        for pair in jet.windows(2) {
            certificates.push(Certificate::Apply {
                name: "time derivative, theta = Omega t".to_string(),
                operation: Operation::new(time_derivative),
                took: vec![pair[0].1.clone()],
                gave: pair[1].1.clone(),
            });
        }
    }
    let result = jets.iter().fold(equation.clone(), |out, (sym, value)| {
        out.substitute(*sym, value)
    });
    certificates.push(Certificate::Substitution {
        took: equation.clone(),
        by: jets,
        gave: result.clone(),
    });
    (result, certificates)
}

/// Record, certified, the translational responses (Eqs. (14a), (14b),
/// (15)) with harmonics `1..=harmonics`, Eq. (16) corrected, and their
/// substitution: the first steps of the §3.1 derivations. Returns the
/// substituted equation (what [`substituted_with`] gives).
pub fn record_translational(derivation: &mut Derivation, n: i64, harmonics: i64) -> Trig {
    let (x, y, s) = translational_response(n, harmonics);
    let j = (1..=harmonics)
        .map(|j| j.to_string())
        .collect::<Vec<_>>()
        .join(", ");
    derivation.certified(
        format!("Eqs. (14a)-(14b), j = {j} (x shown)"),
        x.latex(),
        vec![Certificate::Given(vec![x.clone(), y.clone()])],
    );
    derivation.certified(
        format!("Eq. (15), j = {j}"),
        s.latex(),
        vec![Certificate::Given(vec![s.clone()])],
    );
    record_substitution(derivation, n, &[("x", x), ("y", y), ("s", s)])
}

/// Record, certified, the oscillating parts of Eqs. (21a)-(21b) with
/// harmonics `1..=harmonics`, Eq. (16) corrected, and their substitution.
pub fn record_rotational(derivation: &mut Derivation, n: i64, harmonics: i64) -> Trig {
    let (mu, s) = rotational_response(n, harmonics);
    let j = (1..=harmonics)
        .map(|j| j.to_string())
        .collect::<Vec<_>>()
        .join(", ");
    derivation.certified(
        format!("Eqs. (21a)-(21b), oscillating parts, j = {j} (mu shown)"),
        mu.latex(),
        vec![Certificate::Given(vec![mu.clone(), s.clone()])],
    );
    record_substitution(derivation, n, &[(r"\mu", mu), ("s", s)])
}

fn record_substitution(derivation: &mut Derivation, n: i64, responses: &[(&str, Trig)]) -> Trig {
    let equation = absorber_equation();
    derivation.certified(
        "Eq. (16), corrected",
        equation.latex(),
        vec![Certificate::Given(vec![equation.clone()])],
    );
    let (result, certificates) = substitute_certified(&equation, responses);
    derivation.certified(
        format!("responses and their exact time derivatives substituted, N = {n}"),
        result.latex(),
        certificates,
    );
    result
}

fn time_derivative(t: &[Trig]) -> Trig {
    t[0].derivative(&Clock::paper())
}

/// Each coordinate's jet symbols with the response and its derivatives, in
/// the order value, first, second derivative.
fn jets_of(responses: &[(&str, Trig)]) -> Vec<(Sym, Trig)> {
    let clock = Clock::paper();
    let mut out = Vec::new();
    for name in ["x", "y", r"\mu", "s"] {
        let response = responses
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, r)| r.clone())
            .unwrap_or_default();
        let mut value = response;
        for sym in jet(name) {
            let next = value.derivative(&clock);
            out.push((sym, value));
            value = next;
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

/// Eq. (16) (corrected) with the translational response of harmonics
/// `j = 1..=harmonics` (Eqs. (14a), (14b), (15)) substituted: what Eqs.
/// (17) and (18) are derived from.
pub fn substituted_with(n: i64, harmonics: i64) -> Trig {
    let (x, y, s) = translational_response(n, harmonics);
    substitute(&absorber_equation(), &[("x", x), ("y", y), ("s", s)])
}

/// The distinct orders (multiples of `Omega t`) the translational response
/// of harmonics `1..=harmonics` reaches, in increasing order.
pub fn response_orders(n: i64, harmonics: i64) -> Vec<i64> {
    let mut orders: Vec<i64> = (1..=harmonics)
        .flat_map(|j| [j * n - 1, j * n + 1])
        .collect();
    orders.sort_unstable();
    orders.dedup();
    orders
}

/// The amplitudes of Eqs. (14)-(15) at order `f`: `A_j, C_j` where
/// `jN - 1 = f`, then `B_j, D_j` where `jN + 1 = f`.
pub fn amplitudes_at(n: i64, harmonics: i64, f: i64) -> Vec<Sym> {
    let mut out = Vec::new();
    for j in 1..=harmonics {
        if j * n - 1 == f {
            out.extend([Sym::indexed("A", j), Sym::indexed("C", j)]);
        }
    }
    for j in 1..=harmonics {
        if j * n + 1 == f {
            out.extend([Sym::indexed("B", j), Sym::indexed("D", j)]);
        }
    }
    out
}

/// The complex coefficient of amplitude `z` in the balance of `expr` at
/// order `f`: the part of `expr` at `f Omega t` is `X e^{i f theta} + conj`,
/// `X` linear in the amplitudes; this is `dX / dz`, a trigonometric
/// polynomial in `beta`. At `f = 0` the part is real and depends on `beta`
/// through `sin beta` alone; its `e^{-i beta}` half stands for it.
fn balance_coefficient(expr: &Trig, f: i64, z: Sym) -> Trig {
    let x = expr.phasor(theta(), f).coefficient_derivative(z);
    if f == 0 { x.phasor(beta(), -1) } else { x }
}

/// The balance of `expr = 0` at every order of the response, as the ratios
/// of each amplitude's coefficient to the first one's at that order. Two
/// expressions with the same ratios give the same equation at every order
/// (each is the other times a non-zero factor there), whatever the factor.
pub fn equation_ratios(expr: &Trig, n: i64, harmonics: i64) -> Result<Vec<Trig>, String> {
    let mut out = Vec::new();
    for f in response_orders(n, harmonics) {
        let amplitudes = amplitudes_at(n, harmonics, f);
        let pivot = balance_coefficient(expr, f, amplitudes[0]);
        if pivot.is_zero() {
            // no ratio to a vanishing first coefficient: the ratios to the
            // first non-zero one, each times a marker naming it (and 0 = 0
            // a marker of its own), which no equation with a non-zero first
            // coefficient carries
            let coefficients: Vec<Trig> = amplitudes
                .iter()
                .map(|z| balance_coefficient(expr, f, *z))
                .collect();
            let Some(p) = coefficients.iter().position(|c| !c.is_zero()) else {
                let marker = Poly::sym(r"\text{[0 = 0]}");
                out.extend((1..amplitudes.len()).map(|_| Trig::constant(marker.clone())));
                continue;
            };
            let marker = Poly::sym(&format!(r"\text{{[ratios to {}]}}", amplitudes[p].name()));
            for c in &coefficients[1..] {
                let ratio = c.divide_by_term(&coefficients[p]).ok_or_else(|| {
                    format!(
                        "order {f}: the coefficient of {} is not a single term",
                        amplitudes[p].name()
                    )
                })?;
                out.push(ratio.scale(&marker));
            }
            continue;
        }
        for z in &amplitudes[1..] {
            let ratio = balance_coefficient(expr, f, *z)
                .divide_by_term(&pivot)
                .ok_or_else(|| {
                    format!(
                        "order {f}: the coefficient of {} is not a single term: {}",
                        amplitudes[0].name(),
                        pivot.latex()
                    )
                })?;
            out.push(ratio);
        }
    }
    Ok(out)
}

/// The determinant of the two real equations that the balance of
/// `expr = 0` at order `f > 0` gives in the amplitudes `u` and `v`:
/// `Re X = 0` and `Im X = 0` with `X = X_u u + X_v v + ...`, so
/// `Re X_u Im X_v - Im X_u Re X_v = Im(conj(X_u) X_v)`.
pub fn balance_determinant(expr: &Trig, f: i64, u: Sym, v: Sym) -> Trig {
    let xu = balance_coefficient(expr, f, u);
    let xv = balance_coefficient(expr, f, v);
    let z = &xu.conj() * &xv;
    let minus_half_i = Poly::constant(crate::algebra::number::Cq::new(
        crate::algebra::q(0, 1),
        crate::algebra::q(-1, 2),
    ));
    (&z - &z.conj()).scale(&minus_half_i)
}
