//! Imbalance, for engineers: a tuned group with one absorber a little
//! heavier, or a little off its place, unbalances the layout. The rotor
//! then rests off centre (its relative equilibrium), and about that offset
//! the group is no longer tuned exactly. What survives of the cancellation
//! depends on the parity of the group.
//!
//! The offset `c0` is proportional to the error `eps`. About it an
//! absorber's stiffness along its path, `K_b - Omega^2 K_Omega`, gains `m
//! Omega^2 (c0 . e_i) / r_i` ([`crate::system::linear::entries_at`]): to
//! first order the group is detuned by `delta(n_i^2) = (c0 . e_i) / r_i`,
//! a pattern of the first harmonic around the group, `cos(beta_i - arg
//! c0)`. At exact tuning a group of `N_g` absorbers has `N_g - 3` absorber
//! modes at the order that exert nothing on the rotor (the patterns of
//! harmonics 2 to `N_g - 2` around the group). The detuning moves them, at
//! first order, by the first-harmonic pattern taken between them: it joins
//! harmonic `h` to `h -+ 1` only, a chain of `N_g - 3` harmonics (`N_g -
//! 4` links) with nothing on its diagonal, singular exactly when `N_g - 3`
//! is odd, whatever `arg c0`. The phase the error gives `c0` leaves some
//! absorbers with no first-order detuning at all (an angle error moves
//! `c0` across the absorber that is off; a mass error, when four divides
//! `N_g`, leaves two absorbers across it), which the argument does not
//! need and the check does not exclude. For an even group one of these
//! modes stays at the order to first order while the imbalance couples it
//! to the rotor: it is driven at resonance, its amplitude grows as `1 /
//! eps`, and the force it exerts on the rotor stays finite. So the rotor's
//! translation at the order tends to a non-zero limit as the error
//! vanishes. For an odd group every such mode moves away and the residual
//! is first order in `eps`. A group tuned to `jN` cancels the rotation,
//! which the first-harmonic pattern reaches only through the translation:
//! an odd group's residual there is second order, where `jN` is no
//! translation order (`N >= 2`). At `N = 1` it is one (`j = (j - 1) + 1`):
//! the group's motion at exact tuning carries the first-harmonic patterns
//! of the translation's forcing, and the detuning's first-harmonic pattern
//! times those reaches the rotation at first order. For an even group at
//! `jN` the mode left at the order couples to the rotation at second order
//! and is detuned from it at second order too, so the rotation's residual
//! rests on a ratio of second-order quantities: on drawn cases (seeds 9
//! and 19 at 128 cases) it fell by factors from 2 to 2000 per half decade
//! of the error, with no law found. Those cases are not drawn.
//!
//! Reference: the full model's steady response to the substructure loads
//! at the group's order, about the relative equilibrium of the layout with
//! the error (`cpva response` solves the same), at errors `eps` and `2
//! eps`: the ratio of the residuals (translation at `jN -+ 1`, rotation at
//! `jN`, each over the locked rotor's). The error is sized in each case so
//! that the first-order detuning it causes, `|c0| / (r n^2)`, is a
//! thousandth of the case's first-order scale (x-mistuning's: the group's
//! detuned stiffness against the rotor's dynamic stiffness), small enough
//! for the first order to dominate; cases where that detuning would be
//! below `1e-6` (its square, on which the even groups' limit depends, not
//! well above round-off) or the error above `3e-3` are not drawn.
//! Candidate: 2 for an odd group at `jN -+ 1`, 1 for an even one, 4 at
//! `jN` (2 at `N = 1`). Tolerance: the neglected orders, a stated twentieth of the larger
//! of the two ratios (the three values are a factor 2 apart).

use super::mistuning::first_order_scale;
use crate::claim::*;
use crate::response::strategy::{Role, TuningCase, arb_tuning_case, role_order};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        FirstOrder = "first-order": "a small imbalance costs in proportion, as a small order spread does (ratio 2 for every group and order)",
        ParityReversed = "parity-reversed": "the odd groups keep the limit and the even ones degrade linearly",
        RotationFirstOrder = "rotation-first-order": "the rotation's residual is first order too (ratio 2 at jN)",
    }
}

static META: Meta = Meta {
    id: "x-imbalance",
    title: "imbalance: an even group does not recover its cancellation as the error vanishes",
    source: Source {
        equation: "extends Eqs. (18), (23)",
        section: "beyond",
    },
    statement: r"\text{a group of } N_g \ge 3 \text{ tuned to } n, \text{ one absorber's mass times } (1 + \varepsilon) \text{ or its angle } + \varepsilon\text{: about the offset equilibrium the residual at } n = jN \mp 1 \text{ is } O(\varepsilon) \text{ for odd } N_g \text{ and tends to a non-zero limit for even } N_g; \text{ at } n = jN \text{ it is } O(\varepsilon^2) \text{ for odd } N_g \text{ and } N \ge 2\text{, } O(\varepsilon) \text{ at } N = 1",
    printed: r"\text{(not in the paper: its groups are balanced)}",
    correction: None,
    reference: "the full model's steady response at the group's order about the relative equilibrium of the layout with one absorber's mass times (1 + eps) or its angle + eps rad, at eps and 2 eps, eps sized so that the detuning the offset causes, |c0| / (r n^2), is 1e-3 of the case's first-order scale: the ratio of the residuals (translation at jN -+ 1, rotation at jN, over the locked rotor's)",
    candidate: "2 for an odd group at jN -+ 1 (first order), 1 for an even one (a non-zero limit), 4 for an odd group at jN (second order), 2 there at N = 1 (where jN is a translation order too)",
    mutations: Mutant::LIST,
};

/// Which property of one absorber is off.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Error {
    /// Its mass, times `1 + eps`.
    Mass,
    /// Its pivot angle, `+ eps` radians.
    Angle,
}

/// A tuning case, the group, the absorber in it and the error.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ImbalanceCase {
    /// The case (balanced, undamped).
    pub case: TuningCase,
    /// The group (index into the file's groups) tuned to `jN - 1` or `jN +
    /// 1` with three absorbers or more, or to `jN` with an odd number.
    pub group: usize,
    /// The absorber of the group that is off (index within the group).
    pub member: usize,
    /// What is off.
    pub error: Error,
    /// The size of the error ([`ImbalanceCase::sized`]).
    pub eps: f64,
}

/// The first-order detuning the error is sized to, as a fraction of the
/// case's first-order scale (x-mistuning's: the detuned group's stiffness
/// against the rotor's dynamic stiffness at the order).
const FRACTION: f64 = 1e-3;

/// The smallest first-order detuning a case may have: the even groups'
/// limit depends on the second order, its square, which must stand well
/// above the round-off of the absorbers' diagonal (`1e-16` of it).
const SMALLEST_DETUNING: f64 = 1e-6;

/// The largest error (of the mass, or radians) a case may need.
const LARGEST_ERROR: f64 = 3e-3;

/// The trial error the size is found from.
const TRIAL: f64 = 1e-3;

impl ImbalanceCase {
    /// The group's order.
    pub fn order(&self) -> Option<f64> {
        let c = &self.case;
        role_order(c.roles[self.group], c.n(), c.j)
    }

    /// The case with the error `eps`.
    pub fn with_error(&self, eps: f64) -> TuningCase {
        let mut c = self.case.clone();
        let i = c.system.groups()[self.group][self.member];
        let a = &mut c.system.absorbers[i];
        match self.error {
            Error::Mass => a.mass *= 1.0 + eps,
            Error::Angle => a.angle += eps,
        }
        c
    }

    /// The first-order detuning `|c0| / (r n^2)` the error `eps` causes.
    fn detuning(&self, eps: f64) -> Option<f64> {
        let c = self.with_error(eps);
        let (q0, _) = crate::system::lagrangian::relative_equilibrium(&c.system).ok()?;
        let order = self.order()?;
        let i = c.system.groups()[self.group][self.member];
        let r = c.system.absorbers[i].path_radius;
        Some(q0[0].hypot(q0[1]) / (r * order * order))
    }

    /// The error whose first-order detuning is a thousandth of the case's
    /// first-order scale; `None` where that detuning would be below `1e-6`
    /// or the error above `3e-3` (the case has no window where the first
    /// order dominates and the second is resolved).
    pub fn sized(&self) -> Option<f64> {
        let order = self.order()?;
        let scale = first_order_scale(&self.case.system, self.group, order);
        let target = FRACTION * scale;
        let per_unit = self.detuning(TRIAL)? / TRIAL;
        let eps = target / per_unit;
        (target >= SMALLEST_DETUNING && eps.is_finite() && eps > 0.0 && eps <= LARGEST_ERROR)
            .then_some(eps)
    }
}

/// The rotor's residual at the group's order (translation, or rotation at
/// `jN`) over the locked rotor's, with the error `eps`, about the
/// relative equilibrium: the data of the book's imbalance figure.
pub fn residual_with_error(m: &ImbalanceCase, eps: f64) -> Result<f64, Undecided> {
    residual_at_order(&m.with_error(eps), m.group)
}

/// The rotor's residual at the order of group `group` of a tuning case
/// (translation, or rotation at `jN`) over the locked rotor's, about the
/// case's relative equilibrium.
pub fn residual_at_order(c: &TuningCase, group: usize) -> Result<f64, Undecided> {
    let order = role_order(c.roles[group], c.n(), c.j).ok_or(Undecided("no order".into()))?;
    let loads = c.loads()?;
    let at = c.at(&loads, order as usize)?;
    let value = if c.roles[group] == Role::Rotation {
        at.rotation()
    } else {
        at.translation()
    };
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Undecided("no locked amplitude at the order".into()))
    }
}

/// Tuning cases with a group of three or more at `jN - 1` or `jN + 1`, or
/// of an odd number at `jN` (none at order 1), one of its absorbers, and the error.
pub fn arb_imbalance_case() -> impl Strategy<Value = ImbalanceCase> {
    (
        arb_tuning_case(),
        any::<prop::sample::Index>(),
        any::<prop::sample::Index>(),
        any::<bool>(),
    )
        .prop_filter_map(
            "a tuned group of three or more, with a window for the first order",
            |(case, pick, member, mass)| {
                let groups = case.system.groups();
                // not at order 1: there the rotor keeps the j = 0 term's
                // static deflection whatever the tuning (x-order-one)
                let candidates = case.groups_where(|role, size| {
                    size >= 3
                        && role_order(role, case.n(), case.j) != Some(1.0)
                        && match role {
                            Role::Minus | Role::Plus => true,
                            Role::Rotation => size % 2 == 1,
                            _ => false,
                        }
                });
                if candidates.is_empty() {
                    return None;
                }
                let group = candidates[pick.index(candidates.len())];
                let mut m = ImbalanceCase {
                    member: member.index(groups[group].len()),
                    group,
                    case,
                    error: if mass { Error::Mass } else { Error::Angle },
                    eps: 0.0,
                };
                m.eps = m.sized()?;
                Some(m)
            },
        )
}

fn cases() -> BoxedStrategy<ImbalanceCase> {
    arb_imbalance_case().boxed()
}

fn reference(m: &ImbalanceCase) -> Result<Reference, Undecided> {
    let small = residual_with_error(m, m.eps)?;
    let large = residual_with_error(m, 2.0 * m.eps)?;
    if small == 0.0 {
        return Err(Undecided("no residual at the smaller error".into()));
    }
    Ok(Reference {
        values: vec![large / small],
        scale: large / small,
    })
}

fn candidate(m: &ImbalanceCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let rotation = m.case.roles[m.group] == Role::Rotation;
    let odd = m.case.system.groups()[m.group].len() % 2 == 1;
    let value = match (form, rotation) {
        (Form::Mutant(Mutant::FirstOrder), _) => 2.0,
        (Form::Mutant(Mutant::RotationFirstOrder), true) => 2.0,
        // at N = 1 the order jN is a translation order too: the
        // group's motion has the first-harmonic patterns of the
        // translation's forcing, and the detuning's pattern times
        // them reaches the rotation at first order
        (_, true) if m.case.n() == 1 => 2.0,
        (_, true) => 4.0,
        (Form::Mutant(Mutant::ParityReversed), false) => {
            if odd {
                1.0
            } else {
                2.0
            }
        }
        (_, false) => {
            if odd {
                2.0
            } else {
                1.0
            }
        }
    };
    Ok(Candidate::all(vec![value], value))
}

fn tolerance(_m: &ImbalanceCase) -> Tolerance {
    // the neglected orders are of the error (at most 3e-3) times the
    // case's own constants (an even group approaches its limit as 1 + a
    // eps / L) and of the detuning over the first-order scale (1e-3);
    // seeds 1-20 at 128 cases: within 3.1e-2 of the larger ratio. The
    // three candidates are a factor 2 apart
    Tolerance::truncation(5e-2)
}

fn component(_m: &ImbalanceCase, _index: usize) -> String {
    "residual at error 2 eps over residual at eps".into()
}

/// The catalogue entry.
pub static CLAIM: Numeric<ImbalanceCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample: || None,
    reference,
    candidate,
    declared: None,
    tolerance,
    case_budget: None,
    exact: None,
    component: Some(component),
};
