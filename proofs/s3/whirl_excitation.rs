//! §3.1, after Eq. (13): each circular component of the in-plane force
//! excites only the translational modes that whirl its own way. "When
//! considering a translational mode whose two rotor translational modal
//! deflections are -90 deg out-of-phase, the right-hand side of the first
//! equality of Eq. (13) vanishes when calculated for the F_x and F_y
//! components that are 90 deg out-of-phase. Thus, these components of F_x
//! and F_y cannot excite these modes. They do, however, excite the
//! translational modes where the x and y translations are 90 deg
//! out-of-phase."
//!
//! The sentence pairs a force component with the modes of the same label,
//! and labels forces and modes by the same relation between `x` and `y`
//! (their complex amplitudes): read with the book's convention it says a
//! force with `F_x = tau i F_y` gives no modal forcing to a mode with `x =
//! -tau i y` and does drive the modes with `x = tau i y`. The pairing does
//! not depend on which of the two labels is called +90 deg (the slip of
//! the labels is item s3-phase-labels of the coverage map).
//!
//! Reference, two computations: (1) the modes of Eq. (11)
//! ([`crate::modal`]), classified, and the modal forcing `conj(phi)^T F`
//! of each isolated translational mode (unit kinetic norm) by the two unit
//! circular forces and the in-plane force along a line
//! ([`crate::modal::excite::forcing`]), `sigma` being the sign for which
//! `x = sigma i y` fits the shape best, and of every isolated rotational
//! and absorber mode by the two circular forces; (2) without the modes,
//! the direct steady solve of the forced model ([`crate::response`]) at an
//! order between the modes under each unit circular force, and the whirl
//! defect `|x - tau i y| / (|x| + |y|)` of the rotor's response, zero when
//! only modes of the force's own whirl answer. Candidate: the sentence: the
//! force with `tau = -sigma` gives a translational mode zero, the one with
//! `tau = sigma` gives it `sqrt 2` times what the force along a line gives
//! (the sentence's "they do, however, excite", as a value: with `x = sigma
//! i y` the two are `|conj y| |1 + 1|` and `|conj y| |1 - sigma i|`, so a
//! forcing that reached no mode at all fails), neither
//! circular force reaches the other modes, and the response whirls the
//! force's way; the force along a line is not stated on (its control shows
//! it does reach the translational modes). Modes of a cluster of close
//! eigenvalues are one subspace, their basis arbitrary: not measured one
//! by one.
//!
//! Part (1) is the mode shape read through Eq. (13): with `x = sigma i y`
//! the zero is arithmetic, and the opposite-whirl forcing is the whirl
//! defect claim s3-mode-shapes measures, scaled. It is computed as the
//! paper states it, so a slip of a conjugate or a sign in the forcing
//! would show. Part (2) is the evidence that does not lean on the modes.
//! With a pair of absorbers no translational mode whirls circularly (claim
//! s3-mode-shapes): the sentence's premise fails, and so does its
//! conclusion, since the opposite circular force reaches every
//! translational mode and the response to a circular force is elliptical.
//! This is the same limit of validity as s3-mode-shapes', seen in the
//! forcing.

use crate::claim::*;
use crate::modal::classify::Kind;
use crate::modal::excite::{order_between_modes, survey};
use crate::modal::strategy::{arb_resolved_system, elliptical_layout, has_pair};
use crate::modal::{self};
use crate::response::probe::probe;
use crate::system::System;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        OppositeWhirl = "opposite-whirl": "the force of the mode's own whirl gives zero (the labels paired crosswise)",
        LineForceSilent = "line-force-silent": "an in-plane force along a line (F_x, F_y in phase) excites no translational mode",
    }
}

static META: Meta = Meta {
    id: "s3-whirl-excitation",
    title: "a circular force drives only the translational modes of its own whirl",
    source: Source {
        equation: "after Eq. (13)",
        section: "§3.1",
    },
    statement: r"\bar\phi_i^T \mathbf F = 0 \text{ for a translational mode with } x_i = -\tau i y_i \text{ and a force with } F_x = \tau i F_y\text{; with } x_i = \tau i y_i \text{ it is } \sqrt 2 \text{ times the forcing by the force along the line } F_x = F_y",
    printed: r"\text{When considering a translational mode whose two rotor translational modal deflections are } -90^\circ \text{ out-of-phase, the right-hand side of the first equality of Eq. (13) vanishes when calculated for the } F_x \text{ and } F_y \text{ components that are } 90^\circ \text{ out-of-phase. Thus, these components of } F_x \text{ and } F_y \text{ cannot excite these modes. They do, however, excite the translational modes where the x and y translations are } 90^\circ \text{ out-of-phase.}",
    correction: Some(Correction {
        latex: r"\text{the same, for layouts whose groups all have } N_g \ge 3 \text{ absorbers}",
        why: "The modal forcing of a translational mode by F_x = tau i F_y is conj(y) F_y (1 + sigma tau) when x = sigma i y exactly, zero for tau = -sigma. The circular whirl needs every group isotropic, three or more evenly spaced absorbers (claim s3-mode-shapes): a pair pushes the rotor along its own line, no translational mode of a layout with a pair whirls circularly, so the sentence's premise fails, and so does its conclusion: both circular components of the force reach every translational mode, and the steady response to a circular force is elliptical. The same limit of validity as the circular whirl's (claim s3-mode-shapes), seen in the forcing.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed selectivity fails exactly on layouts with a group of two absorbers}",
    }),
    reference: "the modes of Eq. (11), classified; for each isolated translational mode of unit kinetic norm, the modulus of its modal forcing conj(phi)^T F by the unit circular forces F_x = -sigma i F_y and F_x = sigma i F_y and by the unit force along the line F_x = F_y, and the own whirl's over the line's; for each isolated rotational and absorber mode, by the two circular forces; and, without the modes, the whirl defect |x - tau i y| / (|x| + |y|) of the direct steady response to each unit circular force F_x = tau i F_y at an order between the modes",
    candidate: "the sentence: zero for the circular force of the opposite whirl, and for its own whirl sqrt 2 times the forcing along a line (they do excite them: with x = sigma i y the two are |conj y| |1 + 1| and |conj y| |1 - sigma i|), zero for both circular forces on the other modes, a response that whirls the force's way (corrected: nothing on the translational modes and the response of layouts with a pair); nothing about the rest",
    mutations: Mutant::LIST,
};

/// One measured mode: whether it is translational, its three forcings, and
/// (a translational mode's) the own whirl's forcing over the line's.
type Row = (bool, [f64; 4]);

/// The own whirl's forcing over the line force's on a mode with `x = sigma
/// i y` exactly: `|conj(y)| |1 + 1|` against `|conj(y)| |1 - sigma i|`.
/// The positive half of the sentence ("they do, however, excite") as a
/// value, so that a forcing that reached no mode at all would fail.
const OWN_OVER_LINE: f64 = std::f64::consts::SQRT_2;

/// Per isolated mode: whether it is translational, and the three
/// forcings (a translational mode's ordered by its sign `sigma`: opposite
/// whirl, own whirl, line; another mode's `tau = +1`, `tau = -1`, line)
/// with, fourth, a translational mode's own over line forcing (0 for the
/// others, not compared); and the largest separation of the layout's
/// clusters.
fn measure(system: &System) -> Result<(Vec<Row>, [f64; 2], f64), Undecided> {
    let modes = modal::of(system)?;
    let separation = (0..modes.clusters.len())
        .map(|c| modes.separation(c))
        .fold(1.0, f64::max);
    let defect = probe(system, order_between_modes(&modes))?.whirl_defect;
    let rows = survey(system, &modes)
        .into_iter()
        .filter(|m| m.isolated && m.kind != Kind::Mixed)
        .map(|m| {
            let f = m.forcing;
            if m.kind == Kind::Translational {
                let own = f.circular(m.sigma);
                let ratio = if f.line > 0.0 { own / f.line } else { 0.0 };
                (true, [f.circular(-m.sigma), own, f.line, ratio])
            } else {
                (false, [f.plus, f.minus, f.line, 0.0])
            }
        })
        .collect();
    Ok((rows, defect, separation))
}

fn cases() -> BoxedStrategy<System> {
    arb_resolved_system().boxed()
}

fn counterexample() -> Option<System> {
    elliptical_layout()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let (rows, defect, separation) = measure(system)?;
    let mut values: Vec<f64> = rows.into_iter().flat_map(|(_, v)| v).collect();
    values.extend(defect);
    Ok(Reference {
        values,
        scale: separation,
    })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (rows, _, _) = measure(system)?;
    let silent = form == Form::Corrected && has_pair(system);
    let mut values: Vec<Option<f64>> = rows
        .iter()
        .flat_map(|(translational, _)| match form {
            // a circular force reaches no rotational or absorber mode;
            // the force along a line is claim s3-mode-excitation's
            _ if !translational => [Some(0.0), Some(0.0), None, None],
            _ if silent => [None, None, None, None],
            Form::Mutant(Mutant::OppositeWhirl) => [None, Some(0.0), None, Some(0.0)],
            Form::Mutant(Mutant::LineForceSilent) => {
                [Some(0.0), None, Some(0.0), Some(OWN_OVER_LINE)]
            }
            _ => [Some(0.0), None, None, Some(OWN_OVER_LINE)],
        })
        .collect();
    // the forced response to a circular force whirls the force's way
    // (the opposite-whirl control says the other way: nothing stated)
    values.extend(match form {
        _ if silent => [None, None],
        Form::Mutant(Mutant::OppositeWhirl) => [None, None],
        _ => [Some(0.0), Some(0.0)],
    });
    Ok(Candidate { values, scale: 1.0 })
}

fn declared(system: &System) -> Result<Declared<f64>, Undecided> {
    Ok(Declared::Fails(has_pair(system)))
}

fn tolerance(system: &System) -> Tolerance {
    // the round-off of a shape's absent parts (as claim s3-mode-shapes)
    Tolerance::roundoff(16 * system.dof() * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let rows = measure(system).map_or(Vec::new(), |m| m.0);
    if index >= 4 * rows.len() {
        let tau = ["+1", "-1"][(index - 4 * rows.len()).min(1)];
        return format!(
            "forced response to F_x = tau i F_y, tau = {tau}: whirl defect |x - tau i y| / (|x| + |y|)"
        );
    }
    let translational = rows.get(index / 4).is_none_or(|r| r.0);
    if index % 4 == 3 {
        return format!(
            "mode {} (translational): forcing by F_x = sigma i F_y over forcing by F_x = F_y (sqrt 2 for a circular whirl)",
            index / 4 + 1
        );
    }
    let loads = if translational {
        [
            "F_x = -sigma i F_y (opposite whirl)",
            "F_x = sigma i F_y (own whirl)",
            "F_x = F_y (along a line)",
        ]
    } else {
        ["F_x = i F_y", "F_x = -i F_y", "F_x = F_y (along a line)"]
    };
    let kind = if translational {
        "translational"
    } else {
        "rotational or absorber"
    };
    format!(
        "mode {} ({kind}): forcing by {}",
        index / 4 + 1,
        loads[index % 4]
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<System, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(declared),
    tolerance,
    case_budget: None,
    exact: None,
    component: Some(component),
};
