//! §3.1: "In a numerical study of absorbers on a Sikorsky UH-60 helicopter
//! rotor \[5\], the translational rotor hub displacement is reduced by using
//! absorbers whose orders are tuned to N - 1 (or N + 1) only. ... Only one
//! group of absorbers was used in \[5\]. Better vibration reduction is
//! possible with two groups of absorbers tuned to the orders N ± 1."
//!
//! How much of the translation does a single group remove? At harmonic
//! `j = 1` the substructure loads drive the forward whirl at `N - 1` (the
//! paper's `A_1`) and the backward whirl at `N + 1` (`B_1`). A group of
//! three or more at `N - 1` removes the first (s3-translation-tuning) and,
//! off its order, changes the second by the law of s4-detuning-amplitude:
//! `B_1 = B_1^lock / (1 - t_B)`, `t_B = -N_g m_g N^3 Omega^2 / (8 Z_N)`,
//! `Z_N = k_r - m_tot N^2 Omega^2` (both whirls turn at `N Omega` in the
//! fixed frame); a group at `N + 1` removes `B_1` and leaves
//! `A_1 = A_1^lock / (1 - t_A)`, `t_A = +N_g m_g N^3 Omega^2 / (8 Z_N)`.
//! So the share of the harmonic's translation that remains is
//!
//! `R_1 = |B_1^lock| / |1 - t_B| / sqrt(|A_1^lock|^2 + |B_1^lock|^2)`,
//!
//! (or the same with `A_1` and `B_1` exchanged), with the locked whirls
//! `Phi / Z_N` of the load's whirls `Phi`. The other whirl is raised where
//! `0 < t < 2`, lowered elsewhere: a group at `N - 1` lowers `B_1` below
//! the whirl's critical speed (`Z_N > 0`, `t_B < 0`) and raises it above
//! (until `t_B > 2`); a group at `N + 1` does the reverse to `A_1`. Where
//! the loads put most of the harmonic in the other whirl and the group
//! raises it, one group leaves more translation than the locked rotor has
//! (`R_1 > 1`; a test counts such cases among those drawn). Two groups, at
//! `N - 1` and `N + 1`, leave none: the printed "better" holds whenever
//! the other whirl is forced.
//!
//! Reference: the full model's steady response ([`crate::response`]) to the
//! substructure loads of §2 at orders `N - 1` and `N + 1`: the translation
//! at harmonic 1, `sqrt(sum |x|^2 + |y|^2)` over both orders, with one
//! group and with the second group added, each over the same rotor's with
//! its absorbers locked. Candidate: `R_1` in closed form from the loads'
//! whirls and the layout, and 0 for two groups (the paper gives no share
//! for one group: `R_1` is the reading checked). Cases: `N` from 3 to 12,
//! one group of three to six absorbers at `N - 1` or `N + 1`, a second at
//! the other order (the same rotor at the same speed), random rotors at a tenth to five times the bearing
//! critical speed, substructure coefficients over six decades; cases
//! within `1e-3` of a coupled resonance left out.

use crate::claim::*;
use crate::proofs::s4::common::{law_conditioning, terms, whirl_row};
use crate::response::ResponseError;
use crate::response::strategy::{Role, TuningCase};
use crate::system::strategy::{arb_coefficient, arb_magnitude, rotor_at_ratio};
use crate::system::{Group, Substructures};
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        OtherUntouched = "other-untouched": "the single group leaves the other whirl at the locked rotor's value (t = 0)",
        BothRemoved = "both-removed": "the single group removes both whirls of harmonic 1",
        GapSign = "gap-sign": "the other whirl's coupling term with the gap (N + 1)^2 - (N - 1)^2 for (N - 1)^2 - (N + 1)^2",
    }
}

static META: Meta = Meta {
    id: "s3-single-group",
    title: "one group at N - 1 leaves the other whirl, changed; two groups remove harmonic 1",
    source: Source {
        equation: "after Eq. (18)",
        section: "§3.1",
    },
    statement: r"\text{one group at } N - 1 \text{ leaves } R_1 = \frac{|B_1^{lock}| / |1 - t_B|}{\sqrt{|A_1^{lock}|^2 + |B_1^{lock}|^2}},\ t_B = -\frac{N_g m_g N^3 \Omega^2}{8 (k_r - m_{tot} N^2 \Omega^2)} \text{, of the translation at harmonic 1 (a group at } N + 1 \text{: } A_1 \text{ and } B_1 \text{ exchanged, } t_A = -t_B\text{); two groups at } N \pm 1 \text{ leave none}",
    printed: r"\text{In a numerical study of absorbers on a Sikorsky UH-60 helicopter rotor [5], the translational rotor hub displacement is reduced by using absorbers whose orders are tuned to } N-1 \text{ (or } N+1\text{) only. This choice of } j=1 \text{ is because that is typically the dominant excitation order of vibration in most applications. The helicopter rotor translational vibration was reduced significantly. Only one group of absorbers was used in [5]. Better vibration reduction is possible with two groups of absorbers tuned to the orders } N \pm 1\text{.}",
    correction: None,
    reference: "the full model's steady response to the substructure loads of §2 at orders N - 1 and N + 1: the rotor's translation at harmonic 1 over both orders, with one group and with the second group added, each over the same rotor's with its absorbers locked",
    candidate: "R_1 in closed form from the loads' whirls and the layout (the paper gives no share: this is the reading checked), and 0 with two groups",
    mutations: Mutant::LIST,
};

/// One group at `N - 1` or `N + 1`, and the same layout with a second
/// group at the other order.
#[derive(Clone, Debug, Serialize)]
pub struct SingleGroupCase {
    /// One group.
    pub single: TuningCase,
    /// Both groups.
    pub both: TuningCase,
    /// Whether the single group is at `N - 1`.
    pub at_minus: bool,
}

impl SingleGroupCase {
    fn n(&self) -> f64 {
        f64::from(self.single.n())
    }

    /// The load's whirls at `N - 1` (forward) and `N + 1` (backward).
    fn whirls(&self) -> Result<[C64; 2], String> {
        let loads = self.single.loads()?;
        let n = self.single.n() as usize;
        let (forward, _) = self.single.harmonic(&loads, n - 1).whirls();
        let (_, backward) = self.single.harmonic(&loads, n + 1).whirls();
        Ok([forward, backward])
    }

    /// The single group's coupling term on the other whirl under a form.
    fn coupling(&self, form: Form<Mutant>) -> f64 {
        let n = self.n();
        let t = if self.at_minus {
            terms(&self.single.system, n + 1.0)[1][0]
        } else {
            terms(&self.single.system, n - 1.0)[0][0]
        };
        match form {
            Form::Mutant(Mutant::GapSign) => -t,
            Form::Mutant(Mutant::OtherUntouched) => 0.0,
            _ => t,
        }
    }

    /// The locked rotor's whirls at `N - 1` and `N + 1`: the load's whirl
    /// over `Z_N = k_r - m_tot N^2 Omega^2` (both whirl at `N Omega` in the
    /// fixed frame).
    fn locked(&self) -> Result<[C64; 2], String> {
        let r = &self.single.system.rotor;
        let n = self.n();
        let z = r.bearing_stiffness - self.single.system.total_mass() * n * n * r.speed * r.speed;
        Ok(self.whirls()?.map(|w| w / z))
    }
}

/// The translation at harmonic 1 (orders `N - 1` and `N + 1`) over the
/// locked rotor's, measured on the model.
pub fn measured(case: &TuningCase) -> Result<f64, String> {
    let loads = case.loads()?;
    let n = case.n() as usize;
    let (mut free, mut locked) = (0.0, 0.0);
    for order in [n - 1, n + 1] {
        let a = case
            .at(&loads, order)
            .map_err(|e: ResponseError| e.to_string())?;
        free += a.steady.translation().powi(2);
        locked += crate::response::translation(&a.locked).powi(2);
    }
    Ok((free / locked).sqrt())
}

fn arb_case() -> impl Strategy<Value = SingleGroupCase> {
    let group = || {
        (
            3u32..=6,
            arb_magnitude(-3.0, -1.0),
            0.1f64..1.0,
            0.0f64..360.0,
        )
    };
    (
        3u32..=12,
        any::<bool>(),
        (group(), group()),
        (
            arb_magnitude(0.0, 3.0),
            arb_magnitude(-1.0, 2.0),
            arb_magnitude(3.0, 7.0),
            arb_magnitude(-1.0, 0.7),
        ),
        (
            arb_magnitude(-1.0, 0.5),
            prop::collection::vec(arb_coefficient(), 4 * 14),
        ),
    )
        .prop_filter_map(
            "pivots apart, away from a coupled resonance",
            |(n, at_minus, (g1, g2), rotor, (radius, c))| {
                let (mass, inertia, bearing_stiffness, ratio) = rotor;
                let order = |minus: bool| f64::from(n) + if minus { -1.0 } else { 1.0 };
                let make = |(count, m, pivot_radius, offset_deg): (u32, f64, f64, f64),
                            minus: bool| {
                    Group::tuned(count, m * mass, pivot_radius, order(minus), offset_deg)
                };
                let len = n as usize + 2;
                let list = |k: usize| c[k * 14..k * 14 + len].to_vec();
                let (p, mut q, s, mut t) = (list(0), list(1), list(2), list(3));
                q[0] = 0.0;
                t[0] = 0.0;
                let subs = Substructures {
                    n,
                    radius,
                    p,
                    q,
                    s,
                    t,
                    deviations: Vec::new(),
                };
                let first = make(g1, at_minus);
                let second = make(g2, !at_minus);
                let roles = |minus: bool| if minus { Role::Minus } else { Role::Plus };
                let single = rotor_at_ratio(
                    mass,
                    inertia,
                    bearing_stiffness,
                    ratio,
                    vec![first.clone()],
                    Some(subs.clone()),
                )?;
                let mut both = rotor_at_ratio(
                    mass,
                    inertia,
                    bearing_stiffness,
                    ratio,
                    vec![first, second],
                    Some(subs),
                )?;
                // the same rotor at the same speed, with the group added
                both.rotor.speed = single.rotor.speed;
                let case = SingleGroupCase {
                    single: TuningCase {
                        system: single,
                        j: 1,
                        roles: vec![roles(at_minus)],
                    },
                    both: TuningCase {
                        system: both,
                        j: 1,
                        roles: vec![roles(at_minus), roles(!at_minus)],
                    },
                    at_minus,
                };
                ((1.0 - case.coupling(Form::Printed)).abs() > 1e-3).then_some(case)
            },
        )
}

fn cases() -> BoxedStrategy<SingleGroupCase> {
    arb_case().boxed()
}

fn reference(case: &SingleGroupCase) -> Result<Reference, Undecided> {
    let one = measured(&case.single)?;
    let two = measured(&case.both)?;
    if !(one.is_finite() && two.is_finite()) {
        return Err(Undecided(
            "the locked rotor does not translate at harmonic 1".into(),
        ));
    }
    Ok(Reference {
        values: vec![one, two],
        scale: 1.0f64.max(one),
    })
}

fn candidate(case: &SingleGroupCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let [a, b] = case.locked()?;
    let other = if case.at_minus { b } else { a };
    let one = match form {
        Form::Mutant(Mutant::BothRemoved) => Some(0.0),
        _ => Some(other.norm() / (1.0 - case.coupling(form)).abs() / a.norm().hypot(b.norm())),
    };
    let scale = 1.0f64.max(one.unwrap_or(0.0));
    Ok(Candidate {
        values: vec![one, Some(0.0)],
        scale,
    })
}

fn tolerance(case: &SingleGroupCase) -> Tolerance {
    // round-off of the solves and the loads' sums, amplified by the
    // law's denominator 1 - t and by the locked whirl's Z_N (terms over
    // value)
    let row = whirl_row(&case.single.system, case.n());
    let law = law_conditioning(&[case.coupling(Form::Printed)]);
    Tolerance::roundoff(64 * case.both.system.dof()).scaled(row * law)
}

fn component(_case: &SingleGroupCase, index: usize) -> String {
    match index {
        0 => "translation at harmonic 1 with one group, over the locked rotor's (R_1)".into(),
        _ => "translation at harmonic 1 with both groups, over the locked rotor's".into(),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<SingleGroupCase, Mutant> = Numeric {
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
