//! §4, last paragraph: "More generally, the absorbers can be designed to
//! counteract vibrations resulting from periodic external forces and
//! torques not arising from cyclically symmetric substructures. These
//! forces and torques should first be expressed in the rotating basis ...
//! The subsequent derivations of the optimal absorber tuning order are
//! identical."
//!
//! On the full model the rule is: a group of three or more absorbers tuned
//! to an order `n` holds the rotor still at `n Omega` (rotating frame)
//! whatever the force and torque at that order, both whirls and the
//! torque: its rows are three independent constraints on `x, y, mu` there
//! (`e^{i beta} (n - 1)^2 w_- + e^{-i beta} (n + 1)^2 w_+ - 2 n^2 (l + r) mu
//! = 0` over its angles). The exception is order 1, where the factor `(n -
//! 1)^2` vanishes: the backward whirl, a force fixed in space, is not
//! reached (claim x-order-one).
//!
//! Reference: the full model's steady response ([`crate::response`]) to a
//! harmonic of random complex `F_x, F_y, T` at a random integer order `n`
//! from 2 to 12 (no substructures), with a group tuned to `n`: the rotor's
//! translation and rotation, relative to the locked rotor's. Candidate: the
//! paragraph read on the model: zero. Cases: balanced layouts of one to
//! three groups, the first of three to six absorbers tuned to `n`, speeds
//! on both sides of the bearing critical speed.

use crate::claim::*;
use crate::response::{Harmonic, Plant};
use crate::system::strategy::{arb_magnitude, rotor_at_ratio};
use crate::system::{Group, System};
use num_complex::Complex64 as C64;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        OneWhirl = "one-whirl": "the group removes only the whirl its order names (the forward one, as for A_j), the other stays as with the absorbers locked",
        TranslationOnly = "translation-only": "the group removes the translation but not the rotation at its order",
    }
}

static META: Meta = Meta {
    id: "s4-general-forces",
    title: "any force at a tuned order is cancelled",
    source: Source {
        equation: "after Eq. (23)",
        section: "§4",
    },
    statement: r"\text{a group of } N_g \ge 3 \text{ tuned to an order } n \ge 2 \text{ holds the rotor still at } n\Omega \text{ for any } F_x, F_y, T \text{ at that order}",
    printed: r"\text{More generally, the absorbers can be designed to counteract vibrations resulting from periodic external forces and torques not arising from cyclically symmetric substructures. These forces and torques should first be expressed in the rotating basis } \{\mathbf{e}_1^0, \mathbf{e}_2^0\} \text{ as done in Eqs. (1a), (1b), (2a), (2b), (3), (4), (5). The subsequent derivations of the optimal absorber tuning order are identical.}",
    correction: None,
    reference: "the full model's steady response to a random harmonic of F_x, F_y, T (complex, no substructures) at an integer order n from 2 to 12, with a group of three to six absorbers tuned to n: the rotor's translation and rotation relative to the locked rotor's; the verdict rests on the tuned group's own rows of Eq. (8) (three independent constraints on the rotor at its order, whatever forces the rotor), and does not test the rest of the model: its terms are claims eq08 and eq16",
    candidate: "the paragraph read on the model: the group tuned to the forcing order leaves no rotor motion at it",
    mutations: Mutant::LIST,
};

/// A layout with its first group tuned to `order`, and the forcing.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ForcedOrder {
    /// The layout.
    pub system: System,
    /// The order the first group is tuned to and the force acts at.
    pub order: u32,
    /// `F_x, F_y, T` as `[re, im]`.
    pub force: [[f64; 2]; 3],
}

impl ForcedOrder {
    fn harmonic(&self) -> Harmonic {
        let c = |k: usize| C64::new(self.force[k][0], self.force[k][1]);
        Harmonic {
            order: f64::from(self.order),
            fx: c(0),
            fy: c(1),
            torque: c(2),
        }
    }
}

/// The whirls and rotation of a rotor response, relative to the locked
/// rotor's translation (whirls) and rotation.
fn measured(case: &ForcedOrder, form: Option<Form<Mutant>>) -> Result<Vec<f64>, Undecided> {
    let plant = Plant::of(&case.system)?;
    let h = case.harmonic();
    let locked = plant.locked(&h)?;
    let i = C64::i();
    let translation = crate::response::translation(&locked);
    let rotation = locked[2].norm();
    if translation == 0.0 || rotation == 0.0 {
        return Err(Undecided("the locked rotor does not move".into()));
    }
    let locked_whirls = [
        (locked[0] + i * locked[1]).norm() / 2.0 / translation,
        (locked[0] - i * locked[1]).norm() / 2.0 / translation,
        1.0,
    ];
    Ok(match form {
        None => {
            let s = plant.steady(&h)?;
            vec![
                s.forward().norm() / translation,
                s.backward().norm() / translation,
                s.rotation() / rotation,
            ]
        }
        Some(Form::Mutant(Mutant::OneWhirl)) => vec![0.0, locked_whirls[1], 0.0],
        Some(Form::Mutant(Mutant::TranslationOnly)) => vec![0.0, 0.0, locked_whirls[2]],
        Some(_) => vec![0.0, 0.0, 0.0],
    })
}

fn cases() -> BoxedStrategy<ForcedOrder> {
    let group = (
        2u32..=6,
        arb_magnitude(-3.0, -1.0),
        0.1f64..1.0,
        0.5f64..14.0,
        0.0f64..360.0,
    );
    (
        2u32..=12,
        3u32..=6,
        prop::collection::vec(group, 0..=2),
        (
            arb_magnitude(0.0, 3.0),
            arb_magnitude(-1.0, 2.0),
            arb_magnitude(3.0, 7.0),
            arb_magnitude(-1.0, 0.7),
            arb_magnitude(-3.0, -1.0),
            0.1f64..1.0,
        ),
        prop::array::uniform3(prop::array::uniform2(-1.0f64..1.0)),
    )
        .prop_filter_map(
            "pivots must not coincide",
            |(order, count, others, (mass, inertia, k, ratio, m_g, l_g), force)| {
                let mut groups = vec![Group::tuned(count, m_g * mass, l_g, f64::from(order), 0.0)];
                for (c, m, l, n, offset) in others {
                    groups.push(Group::tuned(c, m * mass, l, n, offset));
                }
                let system = rotor_at_ratio(mass, inertia, k, ratio, groups, None)?;
                Some(ForcedOrder {
                    system,
                    order,
                    force,
                })
            },
        )
        .boxed()
}

fn reference(case: &ForcedOrder) -> Result<Reference, Undecided> {
    Ok(Reference {
        values: measured(case, None)?,
        scale: 1.0,
    })
}

fn candidate(case: &ForcedOrder, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    Ok(Candidate::all(measured(case, Some(form))?, 1.0))
}

fn tolerance(case: &ForcedOrder) -> Tolerance {
    Tolerance::roundoff(16 * case.system.dof())
}

fn component(_case: &ForcedOrder, index: usize) -> String {
    [
        "forward whirl at the tuned order, relative to the locked rotor's translation",
        "backward whirl at the tuned order, relative to the locked rotor's translation",
        "rotation at the tuned order, relative to the locked rotor's",
    ][index.min(2)]
    .to_string()
}

/// The catalogue entry.
pub static CLAIM: Numeric<ForcedOrder, Mutant> = Numeric {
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
