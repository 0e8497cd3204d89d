//! §2 for every `N`: the net loads of Eqs. (4), (5) and (7) derived from
//! Eqs. (1)-(2) without truncation, the cyclic-sum rule applied as a
//! rewrite on index sets (see [`crate::algebra::series`]).
//!
//! One substructure's load is a finite sum of terms
//! `w X_i exp(i (a i + b) theta) exp(i (a' i + b') psi)` over `i >= 1` (a
//! harmonic of Eq. (2)) or at `i = 0` (its steady part), built from Eq. (2)
//! and Eq. (1) by exact products. The sum over `psi_k = 2 pi (k - 1) / N`
//! keeps a term, times `N`, exactly where `N` divides its multiple of
//! `psi`: for `m = +-i + b` on `i >= i_0` that is the sub-progression
//! `i = jN - +b` with `j >= ceil((i_0 +- b) / N)`. The first `j` is derived
//! here, for each `N`: it is constant from a bound on, and the values of
//! `N` below the bound are regimes of their own. A steady term's multiple
//! `m` is a number: it survives where `N` divides it (`N = 1` for
//! `m = +-1`).

use crate::algebra::derivation::Derivation;
use crate::algebra::number::{Cq, q};
use crate::algebra::series::{Family, Regime, Series, big_n};
use crate::algebra::{Poly, Sym};

use super::loads::Net;

/// Where a term of one substructure's load lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Index {
    /// The harmonics `i >= from`.
    From(i64),
    /// The single index `i = at` (the steady part, `at = 0`).
    At(i64),
}

/// `weight X_i exp(i (theta.0 i + theta.1) theta) exp(i (psi.0 i + psi.1) psi)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// The weight (a number, or a parameter such as `L`).
    pub weight: Poly,
    /// The coefficient letter, subscript `i`.
    pub letter: &'static str,
    /// The index set.
    pub index: Index,
    /// The exponent of `theta`, `(multiple of i, constant)`.
    pub theta: (i64, i64),
    /// The exponent of `psi`, `(multiple of i, constant)`.
    pub psi: (i64, i64),
}

/// How the first `j` of a kept sub-progression is found: by the ceiling
/// (right), or by the floor, an off-by-one planted so that the negative
/// control of the rewrite itself can show it is caught.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RangeRule {
    /// `j >= ceil((i_0 - c) / N)`.
    Ceiling,
    /// `j >= floor((i_0 - c) / N)`: wrong wherever `N` does not divide
    /// (it lets in subscripts below `i_0`).
    PlantedFloor,
    /// `j >= 1` whatever the progression, the range assumed rather than
    /// derived (the printed Eqs. (4)-(5) read so).
    AssumedFromOne,
}

/// A finite trigonometric polynomial in `psi` alone: `(weight, multiple)`.
type PsiFactor = Vec<(Poly, i64)>;

fn cos_psi(scale: &Poly) -> PsiFactor {
    let h = scale.scale(&Cq::real(q(1, 2)));
    vec![(h.clone(), 1), (h, -1)]
}

fn sin_psi(scale: &Poly) -> PsiFactor {
    // sin x = (e^{ix} - e^{-ix}) / (2i)
    vec![
        (scale.scale(&Cq::new(q(0, 1), q(-1, 2))), 1),
        (scale.scale(&Cq::new(q(0, 1), q(1, 2))), -1),
    ]
}

/// Eq. (2) for one substructure, `(R_1, R_2)` at `theta + psi`: the steady
/// part and the harmonics `i >= 1`, in exponential form.
pub fn loads() -> (Vec<Term>, Vec<Term>) {
    let series = |steady: &'static str, cos: &'static str, sin: &'static str| {
        let mut out = vec![Term {
            weight: Poly::int(1),
            letter: steady,
            index: Index::At(0),
            theta: (0, 0),
            psi: (0, 0),
        }];
        for s in [1i64, -1] {
            // cos x = (e^{ix} + e^{-ix}) / 2, sin x = (e^{ix} - e^{-ix}) / (2i)
            out.push(Term {
                weight: Poly::rational(q(1, 2)),
                letter: cos,
                index: Index::From(1),
                theta: (s, 0),
                psi: (s, 0),
            });
            out.push(Term {
                weight: Poly::constant(Cq::new(q(0, 1), q(-s, 2))),
                letter: sin,
                index: Index::From(1),
                theta: (s, 0),
                psi: (s, 0),
            });
        }
        out
    };
    (series("P", "P", "Q"), series("S", "S", "T"))
}

/// `sum_k terms_k f_k` with like terms collected.
fn products(pairs: &[(&[Term], PsiFactor)]) -> Vec<Term> {
    let mut out: Vec<Term> = Vec::new();
    for (terms, factor) in pairs {
        for t in terms.iter() {
            for (w, m) in factor {
                let new = Term {
                    weight: &t.weight * w,
                    psi: (t.psi.0, t.psi.1 + m),
                    ..t.clone()
                };
                match out.iter_mut().find(|o| {
                    (o.letter, o.index, o.theta, o.psi)
                        == (new.letter, new.index, new.theta, new.psi)
                }) {
                    Some(o) => o.weight = &o.weight + &new.weight,
                    None => out.push(new),
                }
            }
        }
    }
    out.retain(|t| !t.weight.is_zero());
    out
}

/// Product of two factors in `psi`.
fn times(a: &PsiFactor, b: &PsiFactor) -> PsiFactor {
    let mut out: PsiFactor = Vec::new();
    for (wa, ma) in a {
        for (wb, mb) in b {
            out.push((wa * wb, ma + mb));
        }
    }
    out
}

/// One substructure's load, by Eq. (1) (and for the torque the moment
/// `L e_r x F_k` of its force about the centre), before the sum over `k`.
pub fn one_substructure(which: Net) -> Vec<Term> {
    let (r1, r2) = loads();
    let one = Poly::int(1);
    let (c, s) = (cos_psi(&one), sin_psi(&one));
    let neg = |f: &PsiFactor| -> PsiFactor { f.iter().map(|(w, m)| (-w, *m)).collect() };
    match which {
        // F_xk = R_1 cos psi + R_2 sin psi
        Net::Fx => products(&[(&r1, c), (&r2, s)]),
        // F_yk = R_1 sin psi - R_2 cos psi
        Net::Fy => products(&[(&r1, s), (&r2, neg(&c))]),
        // L (cos psi F_yk - sin psi F_xk)
        Net::Torque => {
            let l = Poly::sym("L");
            let (cl, sl) = (cos_psi(&l), sin_psi(&l));
            let r1_factor: PsiFactor = [times(&cl, &s), neg(&times(&sl, &c))].concat();
            let r2_factor: PsiFactor = [neg(&times(&cl, &c)), neg(&times(&sl, &s))].concat();
            products(&[(&r1, r1_factor), (&r2, r2_factor)])
        }
    }
}

/// The least `N` from which the rewrite of every term has the same form
/// (the same first `j`, the same steady terms kept).
pub fn threshold(terms: &[Term]) -> u64 {
    terms
        .iter()
        .map(|t| match (t.index, t.psi.0) {
            (Index::At(i), a) => constant_threshold(a * i + t.psi.1),
            (Index::From(_), 0) => constant_threshold(t.psi.1),
            (Index::From(i0), a) => {
                let d = i0 + a * t.psi.1;
                match d.signum() {
                    1 => d as u64,
                    0 => 1,
                    _ => (-d) as u64 + 1,
                }
            }
        })
        .max()
        .unwrap_or(1)
}

/// From which `N` on `N` does not divide `m` (every `N` divides 0).
fn constant_threshold(m: i64) -> u64 {
    if m == 0 { 1 } else { m.unsigned_abs() + 1 }
}

/// The cyclic sum over `psi_k = 2 pi (k - 1) / N`, `k = 1..=N`, of one
/// substructure's load, for the values of `N` in `regime`.
pub fn cyclic_sum(terms: &[Term], regime: Regime, rule: RangeRule) -> Result<Series, String> {
    let n_poly = Poly::var(big_n());
    let mut families = Vec::new();
    for t in terms {
        let w = &t.weight * &n_poly;
        let (a, b) = t.psi;
        let i0 = match t.index {
            Index::At(i) => {
                let m = a * i + b;
                let kept = match regime {
                    Regime::Exactly(n) => m.rem_euclid(n as i64) == 0,
                    Regime::AtLeast(n0) => {
                        if n0 < constant_threshold(m) {
                            return Err(format!("N >= {n0} does not decide whether N divides {m}"));
                        }
                        m == 0
                    }
                };
                if kept {
                    families.push(Family {
                        weight: w,
                        letter: t.letter,
                        offset: i,
                        from: 0,
                        to: Some(0),
                        alpha: 0,
                        beta: t.theta.0 * i + t.theta.1,
                    });
                }
                continue;
            }
            Index::From(i0) => i0,
        };
        match a {
            1 | -1 => {
                // a i + b = 0 (mod N)  <=>  i = N j + c, c = -a b
                let c = -a * b;
                let (offset, from) = match regime {
                    Regime::Exactly(n) => {
                        let n = n as i64;
                        let r = c.rem_euclid(n);
                        let d = i0 - r;
                        let j0 = match rule {
                            RangeRule::Ceiling => (d + n - 1).div_euclid(n),
                            RangeRule::PlantedFloor => d.div_euclid(n),
                            // j >= 1 in the numbering i = jN + c, before reduction
                            RangeRule::AssumedFromOne => 1 + c.div_euclid(n),
                        };
                        (r, j0)
                    }
                    Regime::AtLeast(n0) => {
                        // ceil(d / N) for N >= n0: 1 if 0 < d <= N, 0 if -N < d <= 0
                        let d = i0 - c;
                        let need = threshold(std::slice::from_ref(t));
                        if n0 < need {
                            return Err(format!(
                                "N >= {n0} does not decide the first j of i = jN + {c}, i >= {i0}"
                            ));
                        }
                        let j0 = match (rule, d.signum()) {
                            (RangeRule::Ceiling, 1) => 1,
                            (RangeRule::Ceiling, _) => 0,
                            (RangeRule::PlantedFloor, -1) => -1,
                            (RangeRule::PlantedFloor, _) => 0,
                            (RangeRule::AssumedFromOne, _) => 1,
                        };
                        (c, j0)
                    }
                };
                families.push(Family {
                    weight: w,
                    letter: t.letter,
                    offset,
                    from,
                    to: None,
                    alpha: t.theta.0,
                    beta: t.theta.1,
                });
            }
            _ => {
                return Err(format!(
                    "multiple {a} of i in the exponent of psi: the rewrite takes +-1"
                ));
            }
        }
    }
    Ok(Series::new(regime, families))
}

/// The net load for every `N`: the regimes (`N = 1, ..., N >= t`, with `t`
/// the rewrite's [`threshold`], or a larger bound the caller needs) and
/// the series in each, with the derivation's steps.
pub struct General {
    /// One substructure's load.
    pub one: Vec<Term>,
    /// The bound from which the rewrite has one form.
    pub threshold: u64,
}

impl General {
    /// Derive one substructure's load.
    pub fn new(which: Net) -> Self {
        let one = one_substructure(which);
        let threshold = threshold(&one);
        General { one, threshold }
    }

    /// The net load in one regime.
    pub fn net(&self, regime: Regime, rule: RangeRule) -> Result<Series, String> {
        cyclic_sum(&self.one, regime, rule)
    }

    /// The steps, for the regimes judged.
    pub fn derivation(&self, which: Net, regimes: &[Regime]) -> Derivation {
        let id = match which {
            Net::Fx => "eq04",
            Net::Fy => "eq05",
            Net::Torque => "eq07",
        };
        let mut d = Derivation::new(id);
        d.step(
            "Eq. (2), identical substructures: R_1, R_2 at theta + psi as infinite series over i >= 1 plus their steady parts, in exponential form (no truncation)",
            r"R_1 = P_0 + \sum_{i \ge 1} \left[ P_i \cos i(\theta + \psi) + Q_i \sin i(\theta + \psi) \right], \quad R_2 = S_0 + \sum_{i \ge 1} \left[ S_i \cos i(\theta + \psi) + T_i \sin i(\theta + \psi) \right]",
        );
        d.step(
            format!(
                "one substructure by Eq. (1){}: products expanded exactly, {} terms X_i e^(+-i i theta) e^(i m psi), m = +-i + b or a number",
                if which == Net::Torque {
                    ", its moment L e_r x F_k"
                } else {
                    ""
                },
                self.one.len()
            ),
            terms_latex(&self.one),
        );
        d.step(
            format!(
                "cyclic-sum rule as a rewrite on index sets: sum_k e^(i m psi_k) = N where N | m, else 0; for m = a i + b (a = +-1) on i >= i_0 the kept set is i = jN - a b, j >= ceil((i_0 + a b)/N), constant for N >= {}; a steady term's m is a number (kept where N divides it)",
                self.threshold
            ),
            rewrite_latex(&self.one),
        );
        for &r in regimes {
            match self.net(r, RangeRule::Ceiling).and_then(|s| s.latex()) {
                Ok(l) => d.step(format!("{}: the net load", r.label()), l),
                Err(e) => d.step(
                    format!("{}: not derived", r.label()),
                    format!(r"\text{{{e}}}"),
                ),
            }
        }
        d
    }
}

fn letter_latex(t: &Term) -> String {
    match t.index {
        Index::At(i) => format!("{}_{{{i}}}", t.letter),
        Index::From(_) => format!("{}_i", t.letter),
    }
}

fn affine(a: i64, b: i64, var: &str) -> String {
    let lead = match a {
        0 => String::new(),
        1 => var.to_string(),
        -1 => format!("-{var}"),
        a => format!("{a}{var}"),
    };
    match (lead.is_empty(), b) {
        (true, b) => b.to_string(),
        (false, 0) => lead,
        (false, b) if b > 0 => format!("{lead}+{b}"),
        (false, b) => format!("{lead}-{}", -b),
    }
}

fn terms_latex(terms: &[Term]) -> String {
    terms
        .iter()
        .map(|t| {
            let range = match t.index {
                Index::From(i0) => format!(r"\sum_{{i \ge {i0}}} "),
                Index::At(_) => String::new(),
            };
            let exp = |(a, b): (i64, i64), angle: &str| match affine(a, b, "i").as_str() {
                "0" => String::new(),
                "1" => format!(r" e^{{i\{angle}}}"),
                "-1" => format!(r" e^{{-i\{angle}}}"),
                x if x.contains(['+', '-']) => format!(r" e^{{i({x})\{angle}}}"),
                x => format!(r" e^{{i {x}\{angle}}}"),
            };
            format!(
                r"{range}\left({}\right) {}{}{}",
                t.weight.latex(),
                letter_latex(t),
                exp(t.theta, "theta"),
                exp(t.psi, "psi")
            )
        })
        .collect::<Vec<_>>()
        .join(" + ")
}

fn rewrite_latex(terms: &[Term]) -> String {
    let mut seen: Vec<String> = Vec::new();
    for t in terms {
        let line = match (t.index, t.psi.0) {
            (Index::From(i0), a) if a != 0 => {
                let c = -a * t.psi.1;
                format!(
                    r"\sum_{{i \ge {i0}}} \sum_k e^{{i({})\psi_k}} (\cdot) = N \sum_{{j \ge \lceil {}/N \rceil}} (\cdot)_{{i = {}}}",
                    affine(a, t.psi.1, "i"),
                    i0 - c,
                    affine(1, c, "jN")
                )
            }
            (Index::At(i), a) => format!(
                r"\sum_k e^{{i({})\psi_k}} = N \text{{ if }} N \mid {}",
                a * i + t.psi.1,
                (a * i + t.psi.1).abs()
            ),
            _ => continue,
        };
        if !seen.contains(&line) {
            seen.push(line);
        }
    }
    seen.join(r", \quad ")
}

/// The symbol `theta` of the concrete algebra.
pub fn theta() -> Sym {
    super::loads::theta()
}

/// Cross-check: the series of `regime`, taken at every `N <= up_to` in it
/// and truncated at `I = 3N + 2`, against the concrete derivation of
/// [`super::loads::net`] (the cyclic sum of a truncated polynomial for one
/// number `N`). Returns how many values of `N` agreed; the first that does
/// not is an error.
pub fn cross_check(which: Net, series: &Series, up_to: u64) -> Result<usize, String> {
    let mut checked = 0;
    for n in 1..=up_to {
        if !series.regime.contains(n) {
            continue;
        }
        let i = 3 * n as i64 + 2;
        let got = series
            .instantiate(n, i, theta(), |l, u| super::loads::coefficient(l, u, i))
            .map_err(|e| {
                format!(
                    "the series for {} taken at N = {n}: {e}",
                    series.regime.label()
                )
            })?;
        let (want, _) = super::loads::net(which, n, i, false);
        let diff = &got - &want;
        if !diff.is_zero() {
            return Err(format!(
                "the series for {} taken at N = {n} differs from the concrete derivation by {}",
                series.regime.label(),
                crate::algebra::derivation::abbreviate(&diff.latex())
            ));
        }
        checked += 1;
    }
    Ok(checked)
}

/// §3 for every `N` and `j`: the responses of Eqs. (14)-(15) (`rotation`
/// false) or the oscillating parts of Eq. (21) (`rotation` true) as waves
/// over `j >= 1` at the orders `N j -+ 1` (or `N j`), substituted into the
/// absorber equation (16) (corrected; [`super::absorber::absorber_equation`])
/// term by term: each coordinate's jet replaced by the response's time
/// derivatives, each `cos beta`, `sin beta` factor multiplied out.
pub fn absorber_substituted(
    regime: Regime,
    rotation: bool,
) -> Result<crate::algebra::balance::Balance, String> {
    use super::absorber::{absorber_equation, jet};
    use crate::algebra::balance::{Balance, Wave};
    let wave = |letter, sign: i64, c, b, sine| Wave::real(letter, &Poly::int(sign), c, b, sine);
    let responses: Vec<(&str, Vec<Wave>)> = if rotation {
        vec![
            (r"\mu", wave("E", 1, 0, 0, true)),
            ("s", wave("H", 1, 0, 0, true)),
        ]
    } else {
        vec![
            (
                "x",
                [wave("A", 1, -1, 0, false), wave("B", 1, 1, 0, false)].concat(),
            ),
            (
                "y",
                [wave("A", 1, -1, 0, true), wave("B", -1, 1, 0, true)].concat(),
            ),
            (
                "s",
                [wave("C", 1, -1, -1, true), wave("D", 1, 1, 1, true)].concat(),
            ),
        ]
    };
    let equation = absorber_equation();
    let mut out = Balance::new(regime, Vec::new());
    for (name, waves) in &responses {
        let value = Balance::new(regime, waves.clone());
        let first = value.derivative();
        let second = first.derivative();
        for (sym, response) in jet(name).into_iter().zip([value, first, second]) {
            for (freq, coefficient) in equation.terms() {
                let c = coefficient.derivative(sym);
                if c.is_zero() {
                    continue;
                }
                // the equation's terms are e^{i m beta} times the jets
                let m = freq.get(super::absorber::beta());
                if !freq.without(super::absorber::beta()).is_zero() {
                    return Err("a term of Eq. (16) in an angle other than beta".into());
                }
                out = out.plus(&response.times(&c, m))?;
            }
        }
    }
    // a jet the responses leave out (x, y for the rotation) is zero
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_absorber_equation_for_every_n_is_the_concrete_substitution() {
        use crate::system::exact::absorber::{
            absorber_equation, amp, beta, rotational_response, substitute, substituted_with,
        };
        for n in 1..=7u64 {
            let r = Regime::Exactly(n);
            let t = absorber_substituted(r, false).unwrap();
            let got = t.instantiate(n, 3, (theta(), beta()), amp).unwrap();
            assert!((&got - &substituted_with(n as i64, 3)).is_zero(), "N = {n}");
            let rot = absorber_substituted(r, true).unwrap();
            let got = rot.instantiate(n, 2, (theta(), beta()), amp).unwrap();
            let (mu, s) = rotational_response(n as i64, 2);
            let want = substitute(&absorber_equation(), &[(r"\mu", mu), ("s", s)]);
            assert!((&got - &want).is_zero(), "rotation, N = {n}");
        }
    }

    #[test]
    fn every_regime_agrees_with_the_concrete_derivation() {
        for which in [Net::Fx, Net::Fy, Net::Torque] {
            let g = General::new(which);
            let mut checked = 0;
            for r in Regime::split(g.threshold) {
                let s = g.net(r, RangeRule::Ceiling).unwrap();
                checked += cross_check(which, &s, 12).unwrap();
            }
            assert_eq!(checked, 12);
        }
    }

    #[test]
    fn an_off_by_one_in_the_first_j_is_caught_by_the_cross_check() {
        for rule in [RangeRule::PlantedFloor, RangeRule::AssumedFromOne] {
            for which in [Net::Fx, Net::Fy] {
                let g = General::new(which);
                let caught = Regime::split(g.threshold).into_iter().any(|r| {
                    let s = g.net(r, rule).unwrap();
                    cross_check(which, &s, 12).is_err()
                });
                assert!(caught, "{rule:?} {which:?}");
            }
        }
    }
}
