//! §3, after Eq. (13): the modal decoupling "gives a trivial equation for
//! the rigid body rotational mode associated with `a_1`, and thus the rigid
//! body mode response must be treated separately."
//!
//! The rigid-body rotation is `u_1 = (lambda_1 phi_1, phi_1) = (0, e_mu)`
//! with `lambda_1 = 0` (about `q = 0`, a balanced layout). Premultiplying
//! `A z' + B z = (F, 0)` by `conj(u_1)^T` gives `conj(u_1)^T A u_1 a_1' +
//! conj(u_1)^T B u_1 a_1 = conj(u_1)^T (F, 0)`, and each of the three is
//! zero: `e_mu^T K e_mu = 0` (no torsional stiffness), `B u_1 = (K e_mu, 0)
//! = 0`, and the forcing's top block meets `lambda_1 phi_1 = 0`. The
//! equation is `0 = 0`, whatever the torque. And the rest of the modes do
//! not make up for it: Eq. (13)'s superposition over `i >= 2` misses the
//! rotor's steady rotation under a harmonic torque (the rigid rotation's
//! Jordan chain carries it), so that response must come from elsewhere
//! (the paper's Eqs. (19)-(21)).
//!
//! Reference: on the model, `|conj(u_1)^T A u_1| = |phi_1^T K phi_1|` and
//! `|B u_1| = |K phi_1|` over `|K| |phi_1|^2` (Frobenius), with `K` the model's
//! stiffness and `phi_1` the modal solve's rigid rotation (the forcing
//! `conj(u_1)^T (F, 0) = conj(lambda_1 phi_1)^T F` is zero by `lambda_1 =
//! 0` alone, a definition, not computed); and whether the energy-signed superposition of
//! Eq. (13) over every other mode (eq13's corrected form) misses the
//! rotation of the model's steady response to a torque `T` at a drawn
//! order by more than [`MISSED`] of it (1 if so). Candidate: the sentence,
//! `[0, 0, 1]`. The cases are eq13's (balanced layouts whose modes are
//! resolved and do not flutter, an order between two mode frequencies) with
//! a torque of modulus 0.1 to 1 besides the in-plane force. What it does
//! not check: how the rigid-body response is then found (claims eq20,
//! eq21 and s3-secular-in-time).

use super::eq13::{self as eq13, ForcedCase, solve_with_torque};
use crate::claim::*;
use crate::modal::{self, C64};
use crate::system::Linear;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        Normalizable = "normalizable": "the rigid pair normalized like the other modes, conj(u_1)^T A u_1 = 1 (a usable equation)",
        OthersSuffice = "others-suffice": "the other modes' superposition gives the rotation under a torque, so nothing is left to treat separately",
    }
}

static META: Meta = Meta {
    id: "s3-rigid-body-mode",
    title: "the rigid-body rotation's modal equation is trivial",
    source: Source {
        equation: "after Eq. (13)",
        section: "§3",
    },
    statement: r"\bar{\mathbf u}_1^T\mathbf A\mathbf u_1 = \bar{\mathbf u}_1^T\mathbf B\mathbf u_1 = \bar{\mathbf u}_1^T(\mathbf F, \mathbf 0)^T = 0 \text{ for } \mathbf u_1 = (0, \mathbf e_\mu)\text{, and } \textstyle\sum_{i \ge 2} \text{ of Eq. (13) misses the rotation a torque drives}",
    printed: r"\text{This diagonalization by modal analysis gives a trivial equation for the rigid body rotational mode associated with } a_1 \text{, and thus the rigid body mode response must be treated separately.}",
    correction: None,
    reference: "on the model: |conj(u_1)^T A u_1| = |phi_1^T K phi_1| and |B u_1| = |K phi_1| over the size of their terms, phi_1 the modal solve's rigid rotation (the forcing, conj(lambda_1 phi_1)^T F, is zero by lambda_1 = 0 alone); and whether Eq. (13)'s energy-signed superposition over every other mode misses the steady rotation under a harmonic torque by more than a thousandth of it (1) or not (0)",
    candidate: "the sentence: the three are zero (the equation of a_1 is 0 = 0) and the response must be found another way (1)",
    mutations: Mutant::LIST,
};

/// How much of the steady rotation the superposition over the other modes
/// must miss to count as missing it (its own error is the cluster
/// tolerance of the modal solve).
pub const MISSED: f64 = 1e-3;

/// A case of eq13 with a torque `[re, im]` beside its in-plane force.
#[derive(Clone, Debug, serde::Serialize)]
pub struct TorqueCase {
    /// Eq. (13)'s case: layout, order, in-plane force.
    pub forced: ForcedCase,
    /// The torque on the rotor.
    pub torque: [f64; 2],
}

fn cases() -> BoxedStrategy<TorqueCase> {
    (
        eq13::CLAIM.cases(),
        (0.1f64..1.0, 0.0f64..std::f64::consts::TAU),
    )
        .prop_map(|(forced, (size, phase))| TorqueCase {
            forced,
            torque: [size * phase.cos(), size * phase.sin()],
        })
        .boxed()
}

fn reference(case: &TorqueCase) -> Result<Reference, Undecided> {
    let system = &case.forced.system;
    let omega = system.rotor.speed;
    let modes = modal::of(system)?;
    let lin = Linear::of(system);
    let k = lin.stiffness(omega);
    let phi = &modes.rigid;
    // conj(u_1)^T A u_1 = phi_1^T K phi_1 (the top block lambda_1 phi_1
    // is zero), and B u_1 = (K phi_1, 0): both rest on K phi_1
    // relative to the stiffness's size (its entries cancel along
    // e_mu only to the round-off of their terms)
    let size = k.norm() * phi.norm() * phi.norm();
    let form = (phi.transpose() * &k * phi)[(0, 0)].abs();
    let b_u = (&k * phi).norm() * phi.norm();
    let b_size = size;
    let torque = C64::new(case.torque[0], case.torque[1]);
    let solved = solve_with_torque(&case.forced, torque)?;
    let rotation = solved.reference[2];
    let modal = solved.superposition(omega)[2];
    let missed = (rotation - modal).norm() > MISSED * rotation.norm();
    Ok(Reference {
        values: vec![
            form / size.max(f64::MIN_POSITIVE),
            b_u / b_size.max(f64::MIN_POSITIVE),
            f64::from(u8::from(missed)),
        ],
        scale: 1.0,
    })
}

fn candidate(_case: &TorqueCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let values = match form {
        Form::Mutant(Mutant::Normalizable) => vec![1.0, 0.0, 1.0],
        Form::Mutant(Mutant::OthersSuffice) => vec![0.0, 0.0, 0.0],
        _ => vec![0.0, 0.0, 1.0],
    };
    Ok(Candidate::all(values, 1.0))
}

fn tolerance(case: &TorqueCase) -> Tolerance {
    // the forms are sums of 2n products each, relative to their terms
    Tolerance::roundoff(4 * case.forced.system.dof())
}

fn component(_case: &TorqueCase, index: usize) -> String {
    [
        "|conj(u_1)^T A u_1| = |phi_1^T K phi_1| over its terms",
        "|B u_1| = |K phi_1| over its terms",
        "Eq. (13) over the other modes misses the rotation under a torque (1) or not (0)",
    ]
    .get(index)
    .copied()
    .unwrap_or("?")
    .to_string()
}

/// The catalogue entry.
pub static CLAIM: Numeric<TorqueCase, Mutant> = Numeric {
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
