//! What the §3 checks for every `N` and `j` share (Eqs. (18), (22), (23)):
//! Eq. (16) with the responses of Eqs. (14)-(15) or (21) substituted as
//! waves over a symbolic `j` ([`crate::algebra::balance`],
//! [`crate::system::exact::general::absorber_substituted`]), the part of it
//! a claim compares (the whole, or its part at the orders `N j + c`), the
//! regimes of `N`, and the cross-checks against the concrete algebra at
//! every `N` up to 64.

use crate::algebra::Trig;
use crate::algebra::balance::Balance;
use crate::algebra::derivation::Derivation;
use crate::algebra::series::Regime;
use crate::claim::exact::{Derived, ExactReport, judge};
use crate::claim::{Declared, Form, Meta, Mutations};
use crate::system::exact::absorber::{
    absorber_equation, amp, beta, equation_ratios, rotational_response, substitute,
    substituted_with,
};
use crate::system::exact::general::{absorber_substituted, theta};

/// A part a §3 check compares: a balance compared as an identity (the
/// difference must vanish), or as an equation `= 0` at each order (each
/// side may carry its own non-zero factor there,
/// [`Balance::equation_mismatches`]); a comparison's outcome.
#[derive(Clone, Debug)]
pub enum Part {
    /// Compared as an identity.
    Identity(Balance),
    /// Compared as an equation at each order.
    Equation(Balance),
    /// Where two equations differ (empty: the same equations).
    Mismatch(Vec<String>),
}

impl Part {
    /// The balance inside (none for a comparison's outcome).
    pub fn balance(&self) -> Option<&Balance> {
        match self {
            Part::Identity(b) | Part::Equation(b) => Some(b),
            Part::Mismatch(_) => None,
        }
    }
}

impl crate::claim::exact::Expression for Part {
    fn minus(&self, other: &Self) -> Result<Self, String> {
        match (self, other) {
            (Part::Identity(a), Part::Identity(b)) => Ok(Part::Identity(a.minus(b)?)),
            (Part::Equation(a), Part::Equation(b)) => Ok(Part::Mismatch(a.equation_mismatches(b)?)),
            _ => Err("an identity compared with an equation".into()),
        }
    }
    fn plus(&self, other: &Self) -> Result<Self, String> {
        match (self, other) {
            (Part::Identity(a), Part::Identity(b)) => Ok(Part::Identity(a.plus(b)?)),
            _ => Err("equations are not added".into()),
        }
    }
    fn vanishes(&self) -> Result<bool, String> {
        match self {
            Part::Identity(b) | Part::Equation(b) => b.is_zero(),
            Part::Mismatch(m) => Ok(m.is_empty()),
        }
    }
    fn to_latex(&self) -> String {
        match self {
            Part::Identity(b) | Part::Equation(b) => {
                b.latex().unwrap_or_else(|e| format!(r"\text{{{e}}}"))
            }
            Part::Mismatch(m) => format!(r"\text{{different equations: {}}}", m.join("; ")),
        }
    }
}

/// How far the cross-checks go.
pub const UP_TO: u64 = 64;

/// A claim's forms for every `N`: its parts in a regime (`None` where the
/// form says nothing).
pub type BalanceForm<M> = fn(Regime, Form<M>) -> Result<Vec<Option<Part>>, String>;

/// The same forms in the concrete algebra at `N = n` with `harmonics`
/// amplitudes, gathered as the general parts are.
pub type ConcreteForm<M> = fn(i64, Form<M>) -> Vec<Option<Trig>>;

/// What a correction declares in a regime.
pub type BalanceDeclared = fn(Regime) -> Result<Declared<Part>, String>;

/// What a §3 check for every `N` compares.
pub struct BalanceCheck<M> {
    /// The rotational response (Eq. (21)) or the translational one (Eqs.
    /// (14)-(15)).
    pub rotation: bool,
    /// The parts: `None` the whole substituted equation; else its part at
    /// the orders `N j + c` for each `c` listed. Each an identity.
    pub slices: Option<&'static [i64]>,
    /// Compare the whole also as an equation at each order (a second part).
    pub as_equation: bool,
    /// The amplitudes of the concrete algebra's responses, `j = 1..=harmonics`.
    pub harmonics: i64,
    /// The forms.
    pub closed: BalanceForm<M>,
    /// The same in the concrete algebra.
    pub concrete: ConcreteForm<M>,
    /// What a correction declares in a regime.
    pub declared: Option<BalanceDeclared>,
}

fn parts_of<M>(whole: &Balance, check: &BalanceCheck<M>) -> Result<Vec<Part>, String> {
    let mut parts: Vec<Part> = match check.slices {
        None => vec![Part::Identity(whole.clone())],
        Some(cs) => cs
            .iter()
            .map(|&c| whole.slice(c).map(Part::Identity))
            .collect::<Result<_, _>>()?,
    };
    if check.as_equation {
        parts.push(Part::Equation(whole.clone()));
    }
    Ok(parts)
}

/// The concrete substituted equation's part at the orders `n j + c`,
/// `j >= 1` (every order it reaches).
fn concrete_slice(whole: &Trig, n: i64, c: i64, top: i64) -> Trig {
    let mut out = Trig::zero();
    let mut j = 1;
    while j * n + c <= top {
        if j * n + c >= 0 {
            out += &whole.slice(theta(), j * n + c);
        }
        j += 1;
    }
    out
}

/// Run the check for every `N` and `j` of a §3 claim.
pub fn general_balance_check<M: Mutations>(
    meta: &Meta,
    what: &str,
    check: &BalanceCheck<M>,
) -> ExactReport {
    let forms = match crate::claim::forms::<M>(meta) {
        Ok(forms) => forms,
        Err(e) => {
            return ExactReport {
                error: Some(e),
                ..ExactReport::empty(what)
            };
        }
    };
    // the bound from which every comparison is decided: the threshold of
    // everything compared, taken together
    let probe = Regime::AtLeast(1);
    let mut all =
        absorber_substituted(probe, check.rotation).unwrap_or(Balance::new(probe, vec![]));
    for f in &forms {
        if let Ok(parts) = (check.closed)(probe, *f) {
            for p in parts.iter().flatten().filter_map(Part::balance) {
                all.waves.extend(p.waves.iter().cloned());
            }
        }
    }
    let regimes = Regime::split(all.threshold());
    let cross = || -> Result<usize, String> {
        let mut checked = 0;
        for &r in &regimes {
            let whole = absorber_substituted(r, check.rotation)?;
            let parts = parts_of(&whole, check)?;
            for n in (1..=UP_TO).filter(|n| r.contains(*n)) {
                let ni = n as i64;
                let h = check.harmonics;
                let at = |b: &Balance| b.instantiate(n, h, (theta(), beta()), amp);
                let concrete_whole = if check.rotation {
                    let (mu, s) = rotational_response(ni, h);
                    substitute(&absorber_equation(), &[(r"\mu", mu), ("s", s)])
                } else {
                    substituted_with(ni, h)
                };
                let mut concrete_parts: Vec<Trig> = match check.slices {
                    None => vec![concrete_whole.clone()],
                    Some(cs) => cs
                        .iter()
                        .map(|&c| concrete_slice(&concrete_whole, ni, c, h * ni + 2))
                        .collect(),
                };
                if check.as_equation {
                    concrete_parts.push(concrete_whole.clone());
                }
                if parts.len() != concrete_parts.len() {
                    return Err(format!(
                        "{} parts derived, {} in the concrete algebra",
                        parts.len(),
                        concrete_parts.len()
                    ));
                }
                for (p, want) in parts.iter().zip(&concrete_parts) {
                    let p = p.balance().expect("a derived part");
                    if !(&at(p)? - want).is_zero() {
                        return Err(format!(
                            "{}: the derivation taken at N = {n} differs from the concrete one",
                            r.label()
                        ));
                    }
                }
                for f in &forms {
                    let Ok(cand) = (check.closed)(r, *f) else {
                        continue;
                    };
                    let concrete = (check.concrete)(ni, *f);
                    if cand.len() != parts.len() || concrete.len() != parts.len() {
                        return Err(format!(
                            "{}: the {f:?} form has {} parts, the concrete one {}, the derivation {}",
                            r.label(),
                            cand.len(),
                            concrete.len(),
                            parts.len()
                        ));
                    }
                    for (k, (c, want)) in cand.iter().zip(&concrete).enumerate() {
                        let (c, want) = match (c, want) {
                            (None, None) => continue,
                            (Some(Part::Identity(c) | Part::Equation(c)), Some(want)) => (c, want),
                            _ => {
                                return Err(format!(
                                    "{}: part {} of the {f:?} form is stated in one algebra only at N = {n}",
                                    r.label(),
                                    k + 1
                                ));
                            }
                        };
                        let got = at(c)?;
                        if !(&got - want).is_zero() {
                            return Err(format!(
                                "{}: part {} of the {f:?} form taken at N = {n} differs from the concrete one",
                                r.label(),
                                k + 1
                            ));
                        }
                        let derived = match &parts[k] {
                            Part::Identity(d) => d,
                            Part::Equation(d) => {
                                // the verdict as equations against the concrete
                                // algebra's equation ratios at this N
                                let same = d.equation_mismatches(c).map(|m| m.is_empty());
                                let ratios = |t: &Trig| equation_ratios(t, ni, h);
                                let concrete_same = match (ratios(&at(d)?), ratios(&got)) {
                                    (Ok(a), Ok(b)) => Some(
                                        a.len() == b.len()
                                            && a.iter().zip(&b).all(|(x, y)| (x - y).is_zero()),
                                    ),
                                    _ => None,
                                };
                                let disagree = match (same, concrete_same) {
                                    (Ok(true), Some(false)) => true,
                                    (Ok(false), Some(true)) => matches!(r, Regime::Exactly(_)),
                                    _ => false,
                                };
                                if disagree {
                                    return Err(format!(
                                        "{}: part {} of the {f:?} form compared as equations: the canonical form and the concrete ratios at N = {n} disagree",
                                        r.label(),
                                        k + 1
                                    ));
                                }
                                continue;
                            }
                            Part::Mismatch(_) => continue,
                        };
                        let zero = derived.minus(c).and_then(|d| d.is_zero());
                        let concrete_zero = (&at(derived)? - &got).is_zero();
                        if zero == Ok(true) && !concrete_zero {
                            return Err(format!(
                                "{}: the canonical form finds part {} of the {f:?} form equal to the derivation, the concrete algebra not at N = {n}",
                                r.label(),
                                k + 1
                            ));
                        }
                        // for one N the other way too (a difference that the
                        // concrete truncation hides is reported, not assumed)
                        if matches!(r, Regime::Exactly(_)) && zero == Ok(false) && concrete_zero {
                            return Err(format!(
                                "{}: the canonical form finds part {} of the {f:?} form different from the derivation, the concrete algebra not",
                                r.label(),
                                k + 1
                            ));
                        }
                    }
                }
                checked += 1;
            }
        }
        Ok(checked)
    };
    let crossed = cross();
    let mut report = judge(
        meta,
        &format!(
            "{what}, for every N and j (waves over a symbolic j, nothing truncated), in the regimes {} (each regime cross-checked at every N <= {UP_TO} in it against the concrete algebra: the derivation, each form and each zero found)",
            regimes
                .iter()
                .map(Regime::label)
                .collect::<Vec<_>>()
                .join(", ")
        ),
        &regimes,
        Regime::label,
        |&r, record| {
            let whole = absorber_substituted(r, check.rotation)?;
            let parts = parts_of(&whole, check)?;
            let mut derivation = Derivation::new(meta.id);
            if record {
                record_steps(&mut derivation, check, &regimes);
            }
            Ok(Derived { parts, derivation })
        },
        |&r, form| (check.closed)(r, form),
        |&r| match check.declared {
            Some(d) => d(r),
            None => crate::claim::exact::undeclared(&r),
        },
    );
    report.close_general(crossed, UP_TO);
    report
}

fn record_steps<M>(d: &mut Derivation, check: &BalanceCheck<M>, regimes: &[Regime]) {
    d.step(
        if check.rotation {
            "the oscillating parts of Eq. (21): mu = sum_{j >= 1} E_j sin(jN theta), s = sum_{j >= 1} H_j sin(jN theta), x = y = 0, as waves over a symbolic j"
        } else {
            "Eqs. (14a), (14b), (15): x, y, s as waves over a symbolic j >= 1 at the orders jN -+ 1, with the pivot angle beta"
        },
        if check.rotation {
            r"\mu = \sum_{j \ge 1} E_j \sin(jN\theta), \quad s = \sum_{j \ge 1} H_j \sin(jN\theta)"
        } else {
            r"x = \sum_{j \ge 1} [A_j \cos(jN-1)\theta + B_j \cos(jN+1)\theta], \quad y = \sum_{j \ge 1} [A_j \sin(jN-1)\theta - B_j \sin(jN+1)\theta], \quad s = \sum_{j \ge 1} [C_j \sin((jN-1)\theta - \beta) + D_j \sin((jN+1)\theta + \beta)]"
        },
    );
    d.step(
        "Eq. (16) (corrected, claim eq16); each jet replaced by the response's time derivatives (each wave times i alpha Omega (N j + c)), each cos beta, sin beta multiplied out",
        absorber_equation().latex(),
    );
    for &r in regimes {
        let text = absorber_substituted(r, check.rotation)
            .and_then(|w| parts_of(&w, check))
            .and_then(|parts| {
                parts
                    .iter()
                    .filter_map(Part::balance)
                    .take(check.slices.map_or(1, <[i64]>::len))
                    .map(Balance::latex)
                    .collect::<Result<Vec<_>, _>>()
            });
        match text {
            Ok(parts) => d.step(
                format!(
                    "{}: {} (canonical, gathered by order)",
                    r.label(),
                    match check.slices {
                        None => "the substituted equation".to_string(),
                        Some(cs) => format!(
                            "its parts at the orders {}",
                            cs.iter()
                                .map(|c| match c {
                                    0 => "jN".to_string(),
                                    c if *c > 0 => format!("jN + {c}"),
                                    c => format!("jN - {}", -c),
                                })
                                .collect::<Vec<_>>()
                                .join(" and ")
                        ),
                    }
                ),
                parts.join(r" \quad ; \quad "),
            ),
            Err(e) => d.step(
                format!("{}: not derived", r.label()),
                format!(r"\text{{{e}}}"),
            ),
        }
    }
}

/// The harmonics of the rotational response the exact checks of Eqs.
/// (22)-(23) substitute (`j = 1, 2`).
pub const ROTATIONAL_HARMONICS: i64 = 2;

/// The oscillating parts of Eqs. (21a)-(21b), `mu = sum_j E_j sin(jN Omega
/// t)`, `s = sum_j H_j sin(jN Omega t)`, `x = y = 0`, substituted into Eq.
/// (16) (corrected), at `N = n`: what eq22 and eq23 derive.
pub fn rotational_substituted(n: i64) -> crate::algebra::Trig {
    use crate::system::exact::absorber::{absorber_equation, rotational_response, substitute};
    let (mu, s) = rotational_response(n, ROTATIONAL_HARMONICS);
    substitute(&absorber_equation(), &[(r"\mu", mu), ("s", s)])
}

/// The arm `l_g + r_g` (or 1, the slip `no-arm` of eq22 and eq23) and
/// `(jN)^2` for every `N`.
pub fn arm_and_square(no_arm: bool) -> (crate::algebra::Poly, crate::algebra::Poly) {
    use crate::algebra::Poly;
    use crate::algebra::balance::j_symbol;
    use crate::algebra::series::big_n;
    use crate::system::exact::absorber::{int, l_plus_r};
    let jn = &Poly::var(j_symbol()) * &Poly::var(big_n());
    let arm = if no_arm { int(1) } else { l_plus_r() };
    (arm, &jn * &jn)
}
