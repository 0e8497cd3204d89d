//! Beyond the paper: where the linear tuning stops. The paper's absorbers
//! are linear; on a circular path the restoring term is `n^2 Omega^2
//! sin(theta)`, so a group tuned exactly to the order it is to cancel
//! detunes as it swings (its order falls as `n (1 - theta^2 / 16)`, claim
//! x-circular-detuning), and the rotor vibration it removed comes back.
//! The claim: on the damped nonlinear model, the rotor's rotation at the
//! tuned order departs from the linear steady state as the first-order
//! detuning of the path predicts, applied at the swing it produces and at
//! the mean speed it produces ([`detuned_steady`] under [`Drive::Torque`]:
//! the simulation holds a constant drive torque, so the mean angular
//! momentum is kept and the speed rises as the swinging group's mean
//! inertia falls). To leading order ([`leading_departure`]) the departure
//! is `delta E = -(r / rho) Phi |Phi|^2 / 8 * (1 - s) / (1 + 2 i zeta
//! J_tot / (N_g m rho^2))`, `Phi` the group's complex swing, `r` its path
//! radius, `rho = l + r` its arm, `s = 8 N_g m l r / J_tot` the speed's
//! rise against the softening (4 % here; none under a governor), the last
//! factor the damping's (undamped at held speed, `-(r / rho) Phi |Phi|^2 /
//! 8`). Its share `f` of the rotation with the absorbers locked grows as
//! `|Phi|^2` (`E_locked` grows with the load as `Phi` does), so it reaches
//! `f` at `|Phi_f| = sqrt(8 f rho |1 + 2 i zeta J_tot / (N_g m rho^2)|
//! |E_locked / Phi| / (r (1 - s)))`. The check holds the solve, which never
//! forms that closed form; `tests/simulate.rs` holds the closed form
//! against the solve at small swings.
//!
//! Reference: the nonlinear equations from the Lagrangian driven by the
//! blade loads summed blade by blade, settled for 25 e-folds of the least
//! damped mode ([`steady_run`]), the rotation's harmonic at the tuned
//! order fitted over the last four revolutions; a case whose group does
//! not swing in unison at the order, or whose rotor translates, is
//! undecided (the candidate's premise fails: circular paths can lose their
//! unison at large swings). Candidate: the damped Eq. (8) at the load's
//! frequency and the risen mean speed, with the group's restoring
//! stiffness scaled by `(1 - theta^2 / 16)^2` at its own swing `theta` (a
//! fixed point). Both as complex amplitudes over `|E_locked|` (the same
//! rotor, absorbers locked, linear), so that a departure's size and phase
//! are both held.
//!
//! **Tolerance, fixed in advance** from the case and the candidate, as an
//! absolute bound on the rotation (so that it is the same for every form
//! compared). The candidate leaves linear two terms of the path of the
//! same order in the swing; their effect on the rotor is bounded by their
//! moduli: in the absorber's row the coupling to the rotor's acceleration,
//! `m l cos(theta) mu''`, whose part at the order is
//! `m l w^2 ((J_0 - 1) E - J_2 e^{2 i arg Phi} conj(E))`, at most `(3/8) |Phi|^2` of `m l w^2
//! |E|` (an absorber-row term acts on the rotation as `1 / (m rho w^2)` of
//! itself, like the detuning: `(3/8) (l / rho) |Phi|^2 |E|`); in the
//! rotor's row the absorbers' torque `m l r (sin theta)''`, whose part at
//! the order is `2 J_1(|Phi|) / |Phi|` of the linear one, `1 - |Phi|^2 /
//! 8`: the swing that balances the load grows by `(l / rho) |Phi|^2 / 8`
//! of itself, the damped residual with it (`(l / rho) |Phi|^2 |E_lin| /
//! 8`) and the departure, cubic in the swing, three times as fast (`(3/8)
//! (l / rho) |Phi|^2 |delta E|`). The rotor row's own terms of that order
//! (`2 m l r (cos theta - 1) mu''`, `2 m l r sin(theta) theta' mu'`) reach
//! the rotation through the absorbers' damping: `3 zeta (r / rho) (l /
//! rho) |Phi|^2 |E|`. Then the next order (the law's next term and the
//! describing function's, `|Phi|^2 / 96`, the third harmonic of the swing
//! fed back, `|Phi|^2 / 192`, the speed's rise beyond its leading order),
//! taken as `|Phi|^2 / 16` of the departure. The sum is multiplied by the
//! candidate's amplification where it exceeds 1 (its departure over the
//! leading order at the linear swing; cases are drawn where it is at most
//! 1.3, away from the jump), and a floor for the integration and what the
//! settling leaves is added.
//!
//! Cases ([`arb_swing_case`]): the book's four-bladed rotor with one group
//! of four at the blade order, loads of the fourth blade harmonic only
//! (for four blades the net force comes from the harmonics `jN -+ 1` and
//! vanishes; the group's uniform swing exerts no net force: the rotor
//! turns and does not translate), linear swings 0.05 to 0.2 rad, absorber
//! damping ratios 0.01 to 0.025. Each case integrates 40 to 105
//! revolutions.

use crate::claim::*;
use crate::numeric::Tolerance;
use crate::response::table::harmonics;
use crate::response::{Harmonic, Plant};
use crate::simulate::detuning::{
    Detuned, Drive, circular_order_ratio, detuned_steady, leading_departure,
};
use crate::simulate::strategy::{SWING_ORDER, SwingCase, arb_swing_case};
use crate::simulate::{RTOL, SETTLE, steady_run};
use crate::system::linear::{MU, S1};
use num_complex::Complex64 as C64;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        Linear = "linear": "no detuning: the linear steady state at every swing",
        Hardening = "hardening": "the path stiffening: the order rises as 1 + theta^2/16",
        Eighth = "eighth": "the order falling as 1 - theta^2/8 (the stiffness's coefficient taken for the order's)",
        Unsquared = "unsquared": "the stiffness scaled by the order's ratio instead of its square",
    }
}

static META: Meta = Meta {
    id: "x-large-amplitude",
    title: "at large swings the tuned rotor departs from the linear steady state as the path's detuning predicts",
    source: Source {
        equation: "Eq. (16)",
        section: "beyond §3.2",
    },
    statement: r"\text{a group tuned to the order on circular paths lets the rotation back as the path's first-order detuning predicts at the swing and mean speed it produces; to leading order } E - E_{\text{lin}} = -\frac{r}{\rho}\,\frac{\Phi\,|\Phi|^2}{8}\,\frac{1 - 8 N_g m l r / J_{tot}}{1 + 2 i \zeta J_{tot} / (N_g m \rho^2)}",
    printed: r"\text{(not in the paper: its absorbers are linear, and a group tuned to } jN \text{ leaves } E_j = 0 \text{ at any amplitude)}",
    correction: None,
    reference: "the damped nonlinear model from the Lagrangian driven by the blade loads summed blade by blade, settled for 25 e-folds of its least damped mode; the rotation's harmonic at the tuned order fitted over the last 4 revolutions, over the locked rotor's",
    candidate: "the damped Eq. (8) at the load's frequency and at the mean speed the swings raise (constant drive torque), the group's restoring stiffness scaled by (1 - theta^2/16)^2 at the swing theta the solve gives (fixed point), over the locked rotor's",
    mutations: Mutant::LIST,
};

/// The linear swings drawn (radians on the path).
pub const SWINGS: std::ops::Range<f64> = 0.05..0.2;

/// The absorber damping ratios drawn.
pub const DAMPING: std::ops::Range<f64> = 0.01..0.025;

/// The largest amplification of the candidate's departure over its leading
/// order ([`leading_departure`], with the damping's and the speed's
/// factors) drawn.
pub const AMPLIFICATION: f64 = 1.3;

/// The load's harmonic at the tuned order.
fn harmonic(case: &SwingCase) -> Result<Harmonic, String> {
    harmonics(&case.system)?
        .into_iter()
        .nth(SWING_ORDER - 1)
        .ok_or_else(|| "no harmonic at the tuned order".to_string())
}

/// What the linear model says of a case: its rotation at the order with
/// the absorbers locked and free, and the group's swing.
struct Linear {
    locked: C64,
    free: C64,
    swing: f64,
}

fn linear(case: &SwingCase) -> Result<Linear, String> {
    let h = harmonic(case)?;
    let plant = Plant::of(&case.system).map_err(|e| e.to_string())?;
    let locked = plant.locked(&h).map_err(|e| e.to_string())?[MU];
    let steady = plant.steady(&h).map_err(|e| e.to_string())?;
    let swing = steady.absorbers[0].norm() / case.system.absorbers[0].path_radius;
    Ok(Linear {
        locked,
        free: steady.rotor[MU],
        swing,
    })
}

/// The candidate under a law of the order's ratio.
fn detuned(case: &SwingCase, form: Form<Mutant>) -> Result<Detuned, String> {
    let law: &dyn Fn(f64) -> f64 = match form {
        Form::Mutant(Mutant::Linear) => &|_| 1.0,
        Form::Mutant(Mutant::Hardening) => &|t| 1.0 + t * t / 16.0,
        Form::Mutant(Mutant::Eighth) => &|t| 1.0 - t * t / 8.0,
        Form::Mutant(Mutant::Unsquared) => &|t| circular_order_ratio(t).sqrt(),
        _ => &circular_order_ratio,
    };
    detuned_steady(&case.system, &harmonic(case)?, law, Drive::Torque)
}

/// The candidate's departure over the leading order at the linear swing.
pub fn amplification(case: &SwingCase) -> Result<f64, String> {
    let lin = linear(case)?;
    let d = detuned(case, Form::Printed)?;
    let phi = C64::new(lin.swing, 0.0);
    let leading = leading_departure(&case.system, phi, Drive::Torque).norm();
    Ok((d.q[MU] - lin.free).norm() / leading)
}

/// How far the simulated group may stray from swinging in unison at the
/// order, and the rotor from standing still in the plane, before the case
/// leaves the claim's premise: a thousandth of the swing (the uniform
/// swing exerts no net force, so the translation and the spread are of the
/// integration's size, or the start of a loss of unison).
pub const UNISON: f64 = 1e-3;

fn arb_case() -> impl Strategy<Value = SwingCase> {
    arb_swing_case(SWINGS, DAMPING).prop_filter("away from the jump", |case| {
        amplification(case).is_ok_and(|a| a <= AMPLIFICATION)
    })
}

fn pair(v: C64, scale: f64) -> Vec<f64> {
    vec![v.re / scale, v.im / scale]
}

fn cases() -> BoxedStrategy<SwingCase> {
    arb_case().boxed()
}

fn reference(case: &SwingCase) -> Result<Reference, Undecided> {
    let lin = linear(case)?;
    let run = steady_run(&case.system, &mut |_| {})?;
    let at = |c: usize| run.fitted.amplitudes[c][SWING_ORDER - 1];
    let s = &case.system;
    let first = at(S1);
    let spread = (1..s.absorbers.len())
        .map(|k| (at(S1 + k) - first).norm())
        .fold(0.0f64, f64::max);
    let arm = s.absorbers[0].arm();
    let r = s.absorbers[0].path_radius;
    let translation = at(0).norm().max(at(1).norm()) / arm;
    if spread > UNISON * first.norm() || translation > UNISON * first.norm() / r {
        return Err(Undecided(format!(
            "the group does not swing in unison at the order (spread {:.1e} of its swing, translation {:.1e} of the arm): outside the claim",
            spread / first.norm(),
            translation
        )));
    }
    let simulated = at(MU);
    // the tolerance is absolute (see the module documentation)
    Ok(Reference {
        values: pair(simulated, lin.locked.norm()),
        scale: 0.0,
    })
}

fn candidate(case: &SwingCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let lin = linear(case)?;
    let d = detuned(case, form)?;
    let e = d.q[MU];
    let departure = (e - lin.free).norm() / lin.locked.norm();
    Ok(Candidate::all(pair(e, lin.locked.norm()), departure))
}

fn tolerance(case: &SwingCase) -> Tolerance {
    // see the module documentation; a case whose linear solve fails
    // is undecided in the reference, so the value here is not used
    let (Ok(lin), Ok(d), Ok(amplified)) = (
        linear(case),
        detuned(case, Form::Printed),
        amplification(case),
    ) else {
        return Tolerance::truncation(0.0);
    };
    let a = &case.system.absorbers[0];
    let (l, r, rho) = (a.pivot_radius, a.path_radius, a.arm());
    let p2 = d.swings[0].powi(2);
    let e = d.q[MU].norm().max(lin.free.norm());
    let departure = (d.q[MU] - lin.free).norm();
    let coupling = 3.0 / 8.0 * (l / rho) * p2 * e;
    let torque = (l / rho) * p2 * (lin.free.norm() / 8.0 + 3.0 / 8.0 * departure);
    let rotor_row = 3.0 * case.zeta * (r / rho) * (l / rho) * p2 * e;
    let next = p2 / 16.0 * departure;
    let bound = amplified.max(1.0) * (coupling + torque + rotor_row + next);
    let floor = Tolerance::integration(RTOL).rel + (-SETTLE).exp() / (2.0 * case.zeta);
    Tolerance {
        abs: bound / lin.locked.norm() + floor,
        rel: 0.0,
    }
}

fn component(_case: &SwingCase, index: usize) -> String {
    format!(
        "{} of mu at order {SWING_ORDER}, over the locked rotor's",
        ["Re", "Im"][index]
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<SwingCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample: || None,
    reference,
    candidate,
    declared: None,
    tolerance,
    case_budget: Some(4),
    exact: None,
    component: Some(component),
};
