//! What the §2 claims share: the tolerance of a load computation, the
//! directly computed (reference) loads, the harmonic orders of the printed
//! and corrected force formulas (`ForceForm`, `branch`), and their closed
//! forms of Eqs. (4)-(5) assembled in floating point
//! (`closed_form_spectrum`) and in exact algebra (`closed_form`), with the
//! exact check that Eqs. (4), (5) and (7) share (`exact_closed_form`).

use crate::algebra::{Poly, Trig};
use crate::claim::{Form, Tolerance, Undecided};
use crate::system::NetLoads;
use crate::system::exact::loads::{Net, SymbolicCoefficients, coefficients, harmonic, net};
use crate::system::strategy::{LoadCase, arb_load_case};
use proptest::prelude::*;

/// Round-off of a §2 load computation: a sum over `N` substructures of `I`
/// harmonics whose arguments `i theta` reach `2 pi I`, then a projection
/// over `M` samples.
pub fn load_tolerance(case: &LoadCase) -> Tolerance {
    let i = case.loads.truncation();
    let n = case.loads.n as usize;
    let m = case.loads.samples_needed();
    Tolerance::roundoff(8 * (i + 1) + n + 2 * m)
}

/// The net loads summed directly over the substructures from geometry.
pub fn net_loads(case: &LoadCase) -> Result<NetLoads, Undecided> {
    case.loads.net_loads(case.theta).map_err(Undecided)
}

/// Which branch of the closed forms of Eqs. (4)-(5) an order belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Branch {
    /// `n = jN - 1`: forward whirl in the rotor frame.
    Minus,
    /// `n = jN + 1`: backward whirl in the rotor frame.
    Plus,
    /// Both (possible only for `N <= 2`).
    Both,
    /// Neither.
    None,
}

/// The branch of order `n` when the sums run over `j >= j_min`. With
/// `j_min = 1` this is the printed range; the corrected range lets the `+`
/// branch start at `j = 0` (order 1) and leaves order 0 to neither.
pub fn branch(n: usize, big_n: u32, j_min_plus: u64) -> Branch {
    let n = n as u64;
    let big_n = u64::from(big_n);
    let minus = (n + 1).is_multiple_of(big_n) && (n + 1) / big_n >= 1;
    let plus = n >= 1 && (n - 1).is_multiple_of(big_n) && (n - 1) / big_n >= j_min_plus;
    match (minus, plus) {
        (true, true) => Branch::Both,
        (true, false) => Branch::Minus,
        (false, true) => Branch::Plus,
        (false, false) => Branch::None,
    }
}

/// Component names for interleaved `[cos 0, sin 0, cos 1, ...]` spectra.
pub fn spectrum_component(signal: &str, index: usize) -> String {
    let trig = if index.is_multiple_of(2) {
        "cos"
    } else {
        "sin"
    };
    format!("{signal}, order {}, {trig}", index / 2)
}

/// Coefficients `(P_i, Q_i, S_i, T_i)` of one order.
pub type Coefficients = (f64, f64, f64, f64);

/// How the closed forms of Eqs. (4)-(5) are assembled: the printed form,
/// the corrected one, and the mutations differ only in these settings and
/// in the two coefficient maps.
#[derive(Clone, Copy, Debug)]
pub struct ForceForm {
    /// The factor in front of the sum (`N / 2` as printed).
    pub factor: f64,
    /// First `j` of the `jN - 1` branch (1 as printed and corrected).
    pub j_min_minus: u64,
    /// First `j` of the `jN + 1` branch (1 as printed, 0 corrected).
    pub j_min_plus: u64,
    /// Leave out the `jN - 1` term that lands on order 0 (`N = 1`,
    /// `j = 1`), which the corrected form replaces by the steady term.
    pub skip_order_zero: bool,
    /// Where the `jN - 1` branch is placed: `jN + shift` (`-1` as printed).
    pub minus_shift: i64,
}

impl ForceForm {
    /// The settings as printed.
    pub fn printed(n: u32) -> Self {
        ForceForm {
            factor: f64::from(n) / 2.0,
            j_min_minus: 1,
            j_min_plus: 1,
            skip_order_zero: false,
            minus_shift: -1,
        }
    }

    /// The settings of the corrected form.
    pub fn corrected(n: u32) -> Self {
        ForceForm {
            j_min_plus: 0,
            skip_order_zero: true,
            ..Self::printed(n)
        }
    }
}

/// The spectrum `(cos, sin)` of a closed form
/// `factor sum_j {minus(c_{jN-1}) at order jN-1 + plus(c_{jN+1}) at jN+1}`.
pub fn closed_form_spectrum(
    loads: &crate::system::Substructures,
    form: ForceForm,
    minus: impl Fn(Coefficients) -> (f64, f64),
    plus: impl Fn(Coefficients) -> (f64, f64),
) -> crate::numeric::Spectrum {
    let max = loads.truncation() + 1;
    let mut out = crate::numeric::Spectrum::zeros(max);
    let n = i64::from(loads.n);
    let mut j: i64 = 0;
    while j * n - 1 <= max as i64 {
        if j >= form.j_min_minus as i64 {
            let order = j * n + form.minus_shift;
            if !(form.skip_order_zero && j * n - 1 == 0) && (0..=max as i64).contains(&order) {
                let (a, b) = minus(loads.coefficients(j * n - 1));
                // sin(0 Omega t) = 0: a coefficient written on it (the
                // printed j = 1 term at N = 1) contributes nothing
                let b = if order == 0 { 0.0 } else { b };
                out.add(order as usize, form.factor * a, form.factor * b);
            }
        }
        if j >= form.j_min_plus as i64 && j * n < max as i64 {
            let (a, b) = plus(loads.coefficients(j * n + 1));
            out.add((j * n + 1) as usize, form.factor * a, form.factor * b);
        }
        j += 1;
    }
    out
}

/// A slip in the assembly of Eqs. (4)-(5), shared by eq04 and eq05: each
/// maps its own mutations onto these (eq04 and eq05 name the coefficient
/// each sign slip flips). `OrderJn` places the `jN - 1` branch at order
/// `jN`, `FactorN` uses the factor `N` in place of `N / 2`,
/// `MinusFromTwo` starts the `jN - 1` branch at `j = 2` (an off-by-one in
/// an index range), `MinusSign` and `PlusSign` flip the sign of one
/// coefficient of the `jN - 1` and `jN + 1` branches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForceSlip {
    /// The `jN - 1` branch at order `jN`.
    OrderJn,
    /// The factor `N` in place of `N / 2`.
    FactorN,
    /// The `jN - 1` branch from `j = 2`.
    MinusFromTwo,
    /// One coefficient of the `jN - 1` branch with the wrong sign.
    MinusSign,
    /// One coefficient of the `jN + 1` branch with the wrong sign.
    PlusSign,
}

/// The settings of a form of Eqs. (4)-(5), shared by both: the assembly
/// (as printed, else corrected, with the slip if any), and the signs
/// `(minus, plus)` (each `1` or `-1`) of the coefficient a sign slip flips.
pub fn force_settings(n: u32, printed: bool, slip: Option<ForceSlip>) -> (ForceForm, f64, f64) {
    let mut settings = if printed {
        ForceForm::printed(n)
    } else {
        ForceForm::corrected(n)
    };
    match slip {
        Some(ForceSlip::OrderJn) => settings.minus_shift = 0,
        Some(ForceSlip::FactorN) => settings.factor = f64::from(n),
        Some(ForceSlip::MinusFromTwo) => settings.j_min_minus = 2,
        _ => {}
    }
    let minus = if slip == Some(ForceSlip::MinusSign) {
        -1.0
    } else {
        1.0
    };
    let plus = if slip == Some(ForceSlip::PlusSign) {
        -1.0
    } else {
        1.0
    };
    (settings, minus, plus)
}

/// The closed forms of Eqs. (4)-(5) in exact algebra, assembled exactly as
/// [`closed_form_spectrum`] assembles the numeric ones.
pub fn closed_form(
    n: u64,
    truncation: i64,
    form: ForceForm,
    minus: impl Fn(SymbolicCoefficients) -> (Poly, Poly),
    plus: impl Fn(SymbolicCoefficients) -> (Poly, Poly),
) -> Trig {
    let factor = Poly::rational(crate::algebra::number::Q::new(
        num_bigint::BigInt::from((form.factor * 2.0).round() as i64),
        num_bigint::BigInt::from(2),
    ));
    let max = truncation + 1;
    let n = n as i64;
    let mut out = Trig::zero();
    let mut j: i64 = 0;
    while j * n - 1 <= max {
        if j >= form.j_min_minus as i64 {
            let order = j * n + form.minus_shift;
            if !(form.skip_order_zero && j * n - 1 == 0) && (0..=max).contains(&order) {
                let (a, b) = minus(coefficients(j * n - 1, truncation));
                out += &harmonic(order, &(&a * &factor), &(&b * &factor));
            }
        }
        if j >= form.j_min_plus as i64 && j * n < max {
            let (a, b) = plus(coefficients(j * n + 1, truncation));
            out += &harmonic(j * n + 1, &(&a * &factor), &(&b * &factor));
        }
        j += 1;
    }
    out
}

/// The exact check of a closed form of §2 (Eqs. (4), (5), (7)): the net
/// load derived from Eqs. (1)-(2) with the cyclic-sum rule for every
/// `N = 1..=64` at `I = 3N + 2`, against `closed(N, form)`.
pub fn exact_closed_form<M: crate::claim::Mutations>(
    meta: &crate::claim::Meta,
    which: Net,
    closed: fn(u64, crate::claim::Form<M>) -> Trig,
    declared: Option<fn(u64) -> Trig>,
) -> crate::claim::exact::ExactReport {
    let what = match which {
        Net::Fx | Net::Fy => "Eqs. (1)-(2) with symbolic coefficients",
        Net::Torque => "the torque L e_r x F_k of the Eq. (1) force with symbolic Eq. (2) loads",
    };
    let instances: Vec<u64> = (1..=64).collect();
    crate::claim::exact::judge(
        meta,
        &format!(
            "{what}, summed over k by the cyclic-sum rule, against the closed form; N = 1..=64, I = 3N + 2"
        ),
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let (part, derivation) = net(which, n, 3 * n as i64 + 2, record);
            Ok(crate::claim::exact::Derived {
                parts: vec![part],
                derivation,
            })
        },
        |&n, form| Ok(vec![Some(closed(n, form))]),
        |&n| match declared {
            Some(d) => Ok(crate::claim::Declared::Difference(vec![d(n)])),
            None => crate::claim::exact::undeclared(&n),
        },
    )
}

/// The letters of Eq. (2) and the placeholder symbols the coefficient maps
/// of the closed forms are read through.
const LETTERS: [&str; 4] = ["P", "Q", "S", "T"];

fn placeholders() -> SymbolicCoefficients {
    (
        Poly::sym("P"),
        Poly::sym("Q"),
        Poly::sym("S"),
        Poly::sym("T"),
    )
}

/// `factor sum_{j in range} [a cos(x theta) + b sin(x theta)]` with `a`,
/// `b` linear in the letters of `u = N j + offset` and `x = u + shift`, as
/// families in exponential form (`cos x = (e^{ix} + e^{-ix}) / 2`,
/// `sin x = (e^{ix} - e^{-ix}) / 2i`).
pub fn real_families(
    (a, b): (Poly, Poly),
    factor: &Poly,
    offset: i64,
    from: i64,
    to: Option<i64>,
    shift: i64,
) -> Vec<crate::algebra::series::Family> {
    use crate::algebra::number::{Cq, q};
    let mut out = Vec::new();
    for letter in LETTERS {
        let s = crate::algebra::Sym::new(letter);
        let (al, bl) = (a.derivative(s), b.derivative(s));
        if al.is_zero() && bl.is_zero() {
            continue;
        }
        for sign in [1i64, -1] {
            // (a -+ i b) / 2 on e^{+-ix}
            let w = &al.scale(&Cq::real(q(1, 2))) - &bl.scale(&Cq::new(q(0, 1), q(sign, 2)));
            out.push(crate::algebra::series::Family {
                weight: factor * &w,
                letter,
                offset,
                from,
                to,
                alpha: sign,
                beta: sign * shift,
            });
        }
    }
    out
}

/// A constant `w X_u` (the steady term, `u = 0`).
pub fn steady_family(letter: &'static str, weight: Poly) -> crate::algebra::series::Family {
    crate::algebra::series::Family {
        weight,
        letter,
        offset: 0,
        from: 0,
        to: Some(0),
        alpha: 0,
        beta: 0,
    }
}

/// The closed forms of Eqs. (4)-(5) for every `N` of a regime, assembled
/// as the formula reads (the same settings and coefficient maps as
/// [`closed_form`]), nothing truncated: `factor sum_{j >= j_min} {minus at
/// jN - 1 + plus at jN + 1}`, where `factor` is `N / 2` (or `N`). The
/// corrected form's side condition `jN - 1 >= 1` starts the `jN - 1`
/// branch at `j = 2` for `N = 1`.
pub fn general_closed_form(
    regime: crate::algebra::series::Regime,
    form: ForceForm,
    minus: impl Fn(SymbolicCoefficients) -> (Poly, Poly),
    plus: impl Fn(SymbolicCoefficients) -> (Poly, Poly),
) -> Result<crate::algebra::series::Series, String> {
    use crate::algebra::series::{Regime, Series, big_n};
    // the factor is N/2 or N: its multiple of N, read at N = 1
    let factor = &Poly::var(big_n())
        * &Poly::rational(crate::algebra::q((form.factor * 2.0).round() as i64, 2));
    let mut from_minus = form.j_min_minus as i64;
    if form.skip_order_zero {
        // the first j >= j_min with jN - 1 >= 1
        match regime {
            Regime::Exactly(n) => {
                while from_minus * n as i64 - 1 < 1 {
                    from_minus += 1;
                }
            }
            Regime::AtLeast(t) if t >= 2 || from_minus >= 2 => {}
            Regime::AtLeast(t) => {
                return Err(format!(
                    "N >= {t} does not decide whether jN - 1 >= 1 at j = {from_minus}"
                ));
            }
        }
    }
    let mut families = real_families(
        minus(placeholders()),
        &factor,
        -1,
        from_minus,
        None,
        form.minus_shift + 1,
    );
    families.extend(real_families(
        plus(placeholders()),
        &factor,
        1,
        form.j_min_plus as i64,
        None,
        0,
    ));
    Ok(Series::new(regime, families))
}

/// A closed form for every `N` of a regime, in a form.
pub type GeneralForm<M> = fn(
    crate::algebra::series::Regime,
    crate::claim::Form<M>,
) -> Result<crate::algebra::series::Series, String>;

/// What a correction declares for every `N` of a regime.
pub type GeneralDeclared =
    fn(crate::algebra::series::Regime) -> Result<crate::algebra::series::Series, String>;

/// The check of a closed form of §2 (Eqs. (4), (5), (7)) for every `N`
/// and `j`: the net load derived from Eqs. (1)-(2) with the cyclic-sum
/// rule as a rewrite on index sets, in each regime of `N` (`N = 1`, ...,
/// `N >= t`, the bound `t` that decides every comparison made), against
/// `closed(regime, form)`. Cross-checked at every `N <= 64` of each regime
/// against the concrete algebra: the derived series against the concrete
/// derivation, each form's series against the same form in the concrete
/// algebra (`concrete`), and each zero the canonical form decides against
/// the concrete difference; a disagreement is an error (undecided).
pub fn general_check<M: crate::claim::Mutations>(
    meta: &crate::claim::Meta,
    which: Net,
    closed: GeneralForm<M>,
    concrete: fn(u64, crate::claim::Form<M>) -> Trig,
    declared: Option<GeneralDeclared>,
) -> crate::claim::exact::ExactReport {
    use crate::algebra::series::Regime;
    use crate::system::exact::general::{General, RangeRule, theta};
    use crate::system::exact::loads::{coefficient, net};
    let general = General::new(which);
    let forms = match crate::claim::forms::<M>(meta) {
        Ok(forms) => forms,
        Err(e) => {
            return crate::claim::exact::ExactReport {
                error: Some(e),
                ..crate::claim::exact::ExactReport::empty(meta.id)
            };
        }
    };
    // the bound from which the rewrite and every comparison are decided:
    // the threshold of all the series compared, taken together
    let mut t = general.threshold;
    loop {
        let r = Regime::AtLeast(t);
        let mut all = general
            .net(r, RangeRule::Ceiling)
            .unwrap_or_else(|_| crate::algebra::series::Series::zero(r));
        for f in &forms {
            if let Ok(s) = closed(r, *f) {
                all.families.extend(s.families);
            }
        }
        if let Some(Ok(s)) = declared.map(|d| d(r)) {
            all.families.extend(s.families);
        }
        let need = all.threshold().max(t);
        if need <= t {
            break;
        }
        t = need;
    }
    let regimes = Regime::split(t);
    // the cross-checks against the concrete algebra, N = 1..=64
    const UP_TO: u64 = 64;
    let nets: Vec<Trig> = (1..=UP_TO)
        .map(|n| net(which, n, 3 * n as i64 + 2, false).0)
        .collect();
    let cross = || -> Result<usize, String> {
        let mut checked = 0;
        for &r in &regimes {
            let derived = general.net(r, RangeRule::Ceiling)?;
            for n in (1..=UP_TO).filter(|n| r.contains(*n)) {
                let i = 3 * n as i64 + 2;
                let at = |s: &crate::algebra::series::Series| {
                    s.instantiate(n, i, theta(), |l, u| coefficient(l, u, i))
                };
                if !(&at(&derived)? - &nets[n as usize - 1]).is_zero() {
                    return Err(format!(
                        "{}: the series taken at N = {n} differs from the concrete derivation",
                        r.label()
                    ));
                }
                for f in &forms {
                    let Ok(cand) = closed(r, *f) else { continue };
                    let concrete_form = concrete(n, *f);
                    if !(&at(&cand)? - &concrete_form).is_zero() {
                        return Err(format!(
                            "{}: the {f:?} form taken at N = {n} differs from the concrete one",
                            r.label()
                        ));
                    }
                    let zero = derived.minus(&cand).and_then(|d| d.is_zero());
                    if zero == Ok(true) && !(&nets[n as usize - 1] - &concrete_form).is_zero() {
                        return Err(format!(
                            "{}: the canonical form finds the {f:?} form equal to the derivation, the concrete algebra not at N = {n}",
                            r.label()
                        ));
                    }
                }
                checked += 1;
            }
        }
        Ok(checked)
    };
    let crossed = cross();
    let mut report = crate::claim::exact::judge(
        meta,
        &format!(
            "Eqs. (1)-(2) as infinite series, summed over k by the cyclic-sum rule as a rewrite on index sets, against the closed form for every N and j, in the regimes {} (each regime cross-checked at every N <= {UP_TO} in it: the derivation, each form and each zero found against the concrete algebra)",
            regimes
                .iter()
                .map(Regime::label)
                .collect::<Vec<_>>()
                .join(", ")
        ),
        &regimes,
        Regime::label,
        |&r, record| {
            Ok(crate::claim::exact::Derived {
                parts: vec![general.net(r, RangeRule::Ceiling)?],
                derivation: if record {
                    general.derivation(which, &regimes)
                } else {
                    crate::algebra::derivation::Derivation::new(meta.id)
                },
            })
        },
        |&r, form| Ok(vec![Some(closed(r, form)?)]),
        |&r| match declared {
            Some(d) => Ok(crate::claim::Declared::Difference(vec![d(r)?])),
            None => crate::claim::exact::undeclared(&r),
        },
    );
    report.close_general(crossed, UP_TO);
    report
}

/// The cases of the sentences after Eqs. (4)-(5): drawn loads.
pub fn sentence_cases() -> BoxedStrategy<LoadCase> {
    arb_load_case().boxed()
}

/// The range of the `+` branch of Eqs. (4)-(5) a form states: from `j = 1`
/// as printed, from `j = 0` corrected (the sentences' correction).
pub fn j_min_plus<M: PartialEq>(form: Form<M>) -> u64 {
    if form == Form::Printed { 1 } else { 0 }
}

/// The amplitudes of `F_x` and `F_y` at each order, interleaved.
pub fn amplitudes(net: &NetLoads) -> Vec<f64> {
    (0..=net.fx.max_order())
        .flat_map(|n| [net.fx.amplitude(n), net.fy.amplitude(n)])
        .collect()
}
