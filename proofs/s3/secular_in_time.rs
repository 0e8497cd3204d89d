//! §3.2, Eq. (21) in time: the steady torque on the nonlinear model.
//!
//! Claim eq21 checks the drift and offset of Eq. (21) on the rows of the
//! linear model. Here the same two numbers are measured on the nonlinear
//! model from the Lagrangian, integrated in time: substructures whose only
//! load is the steady tangential force `S_0` (so the only load on the
//! rotor is the steady torque `-N L S_0` of Eq. (7), summed blade by blade
//! at every instant), no drive torque, a start from rest. The rotor
//! accelerates; once the transients have died out (25 e-folds of the least
//! damped mode of the damped model), a least-squares fit over the last
//! four revolutions gives the rotation's `t^2` coefficient and each
//! absorber's constant offset. The printed (21a)-(21b) are compared with
//! them, and the corrected form of eq21 (`mu = -N L S_0 t^2 / (2 J_tot)`,
//! offset `+G_1`).
//!
//! The two sides share nothing but the layout: the simulation never forms
//! Eq. (8), Eq. (20) or Eq. (21); the candidate is the closed form.
//!
//! **Tolerance, fixed in advance.** The torque is scaled so that the speed
//! rises by at most [`RISE`] of itself over the run; the absorbers' offset
//! is held by the centrifugal field, `n^2 (Omega + mu')^2`, so it drifts
//! by twice the speed's share (the offset measured is the one at the
//! window's start); the rotor's inertia changes with the offset by its
//! square, `theta_0^2`, below `10^-8` here. Budget `4 RISE`; the
//! integration's global error, relative ([`Tolerance::integration`]) and
//! absolute (the integrator's absolute tolerance, whose floor is the
//! equations' own round-off `8 eps rho (1 + Omega)`, times the same stated
//! factor, over the offset `|G_1|`: the offsets are small, `RISE rho / (2
//! pi n^2)` over the run's revolutions); and what is left of the start's
//! transient, `e^{-25} / (2 zeta)` of the offset. Values are in units of
//! the corrected form's (the rotation's `t^2` coefficient over `|N L S_0 /
//! (2 J_tot)|`, each offset over `|G_1|`), so that both count alike.
//!
//! Cases: rotors of random mass, inertia and speed (5 to 100 rad/s, from
//! a tenth to nine tenths of the bearing critical speed: the runs are kept
//! to 50 revolutions, which the translational modes' settling does not
//! allow above it) with one group of two to six evenly spaced absorbers
//! (orders 1.5 to 6), viscous damping beyond the paper, ratios 0.03 to
//! 0.08, on the absorbers and the bearing (the bearing does not move: the
//! torque does not reach the translation; its damping lets the
//! translational modes settle), 2 to 8 substructures.

use crate::claim::*;
use crate::simulate::{
    FIT_REVOLUTIONS, RTOL, SETTLE, Start, absolute_tolerance, fit, settling_settings, simulate_from,
};
use crate::system::linear::{MU, S1};
use crate::system::strategy::{arb_angle, arb_magnitude};
use crate::system::{Substructures, System, SystemBuilder};
use proptest::prelude::*;
use serde::Serialize;
use std::f64::consts::TAU;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        WithoutHalf = "without-half": "the corrected drift without its 1/2: -N L S_0 t^2 / J_tot",
        PrintedOffsetSign = "printed-offset-sign": "the corrected drift with the printed offset -G_1",
        RotorInertia = "rotor-inertia": "the drift of the rotor alone, -N L S_0 t^2 / (2 J_r), the absorbers' inertia left out",
    }
}

static META: Meta = Meta {
    id: "s3-secular-in-time",
    title: "the steady torque on the nonlinear model: Eq. (21)'s drift and offset in time",
    source: Source {
        equation: "Eq. (21)",
        section: "§3.2",
    },
    statement: r"\text{under the steady torque } -NLS_0 \text{ alone the simulated rotor turns as } \mu = -\frac{NLS_0}{2 J_{tot}} t^2 + G_2 t + G_3 \text{ and each absorber settles at } +G_1",
    printed: r"\mu(t) = \frac{l_g}{r_g} (l_g + r_g) G_1 t^2 + G_2 t + G_3 + \sum_{j=1}^{\infty} E_j \sin(jN\Omega t), \quad (21a) \qquad \bar{s}_g(t) = -G_1 + \sum_{j=1}^{\infty} H_{g,j} \sin(jN\Omega t), \quad (21b) \qquad G_1 = \frac{NLS_0 r_g (l_g + r_g)}{\left[J_r + \sum_{g=1}^p N_g m_g (l_g + r_g)^2 \right] l_g \Omega^2} \quad (21c)",
    correction: Some(Correction {
        latex: r"\mu(t) = -\frac{N L S_0}{2\left[J_r + \sum_g N_g m_g (l_g+r_g)^2\right]} t^2 + \dots, \qquad \bar{s}_g(t) = +G_1 + \dots, \qquad G_1 \text{ as in (21c)}",
        why: "On the nonlinear model the rotor with its absorbers accelerates uniformly under the steady torque, at the torque over the total inertia, and each absorber is pushed back along its path by the angular acceleration until the centrifugal field holds it: at +G_1, not -G_1. The printed drift coefficient (l_g/r_g)(l_g + r_g) G_1 has the dimension of a length squared times an angle's, not of an angular acceleration (the same erratum as eq21, seen on the simulated motion).",
        kind: ErratumKind::Error,
        difference: r"\mu_{\text{printed}} - \mu = \left[\frac{l_g}{r_g}(l_g + r_g) + \frac{l_g\,\Omega^2}{2 r_g (l_g + r_g)}\right] G_1 t^2, \qquad \bar{s}_{g,\text{printed}} - \bar{s}_g = -2 G_1",
    }),
    reference: "the nonlinear model from the Lagrangian under the steady blade loads alone (no drive), from rest, settled for 25 e-folds of the least damped mode; the t^2 coefficient of mu and each absorber's constant offset fitted over the last 4 revolutions",
    candidate: "Eq. (21)'s t^2 coefficient and offset, in units of the corrected form's",
    mutations: Mutant::LIST,
};

/// The largest rise of the speed over the run, as a share of the speed.
pub const RISE: f64 = 1e-3;

/// The longest run drawn, in revolutions.
pub const MAX_REVOLUTIONS: usize = 50;

/// A rotor with one group under the steady blade loads alone.
#[derive(Clone, Debug, Serialize)]
pub struct SecularCase {
    /// The layout with its substructures (only `S_0` non-zero).
    pub system: System,
    /// The damping ratio of the absorbers.
    pub zeta: f64,
    /// The run's length in revolutions.
    pub revolutions: usize,
}

impl SecularCase {
    /// `N L S_0`, `J_tot`, and `G_1` of Eq. (21c) with the case's `l`, `r`.
    fn constants(&self) -> (f64, f64, f64, f64, f64) {
        let s = &self.system;
        let subs = s.substructures.as_ref().expect("the case has loads");
        let nls0 = f64::from(subs.n) * subs.radius * subs.s[0];
        let j = s.total_inertia();
        let a = &s.absorbers[0];
        let (l, r) = (a.pivot_radius, a.path_radius);
        let o2 = s.rotor.speed * s.rotor.speed;
        let g1 = nls0 * r * (l + r) / (j * l * o2);
        (nls0, j, l, r, g1)
    }
}

/// The rotor `(mass, inertia, speed, speed over the bearing critical)`.
type RotorDraw = (f64, f64, f64, f64);
/// The group `(count, mass over the rotor's, pivot, order, offset in rad)`.
type GroupDraw = (u32, f64, f64, f64, f64);

/// A case from its draw (`None` if the layout is invalid or would not
/// settle within [`MAX_REVOLUTIONS`]): the steady load scaled so that the
/// speed rises by [`RISE`] of itself over the run.
fn secular_case(
    (mass, inertia, speed, ratio): RotorDraw,
    (count, m, pivot, order, offset): GroupDraw,
    (zeta_a, zeta_b): (f64, f64),
    (blades, radius, sign): (u32, f64, bool),
) -> Option<SecularCase> {
    let m = m * mass;
    let m_tot = mass + f64::from(count) * m;
    let stiffness = m_tot * (speed / ratio).powi(2);
    let build = |s0: f64| {
        SystemBuilder::new(mass, inertia, stiffness, speed)
            .group(count, m, pivot, order, offset.to_degrees())
            .damping(
                2.0 * zeta_b * (stiffness * m_tot).sqrt(),
                2.0 * zeta_a * m * order * speed,
            )
            .substructures(Substructures {
                n: blades,
                radius,
                p: vec![0.0],
                q: vec![0.0],
                s: vec![s0],
                t: vec![0.0],
                deviations: Vec::new(),
            })
            .build()
            .ok()
    };
    let unit = build(1.0)?;
    let (_, _, revolutions) = settling_settings(&unit, FIT_REVOLUTIONS).ok()?;
    if revolutions > MAX_REVOLUTIONS {
        return None;
    }
    // the torque that raises the speed by RISE of itself over the run
    let t_end = revolutions as f64 * TAU / speed;
    let nl = f64::from(blades) * radius;
    let s0 = RISE * speed * unit.total_inertia() / (nl * t_end);
    Some(SecularCase {
        system: build(if sign { s0 } else { -s0 })?,
        zeta: zeta_a,
        revolutions,
    })
}

fn arb_case() -> impl Strategy<Value = SecularCase> {
    (
        (
            arb_magnitude(0.0, 3.0),
            arb_magnitude(-1.0, 2.0),
            5.0f64..100.0,
            0.1f64..0.9,
        ),
        (
            2u32..=6,
            arb_magnitude(-3.0, -1.0),
            0.1f64..1.0,
            1.5f64..6.0,
            arb_angle(),
        ),
        (0.03f64..0.08, 0.03f64..0.08),
        (2u32..=8, 0.2f64..1.0, any::<bool>()),
    )
        .prop_filter_map(
            "a valid layout that settles within the runs drawn",
            |(rotor, group, damping, loads)| secular_case(rotor, group, damping, loads),
        )
}

fn cases() -> BoxedStrategy<SecularCase> {
    arb_case().boxed()
}

fn counterexample() -> Option<SecularCase> {
    // a 10 kg rotor at 30 rad/s, half its bearing critical speed, four
    // absorbers of 50 g tuned to order 4, four blades at 0.5 m
    secular_case(
        (10.0, 1.0, 30.0, 0.5),
        (4, 0.005, 0.2, 4.0, 0.0),
        (0.05, 0.05),
        (4, 0.5, true),
    )
}

fn reference(case: &SecularCase) -> Result<Reference, Undecided> {
    let s = &case.system;
    let (settings, _, _) = settling_settings(s, FIT_REVOLUTIONS)?;
    let n = s.dof();
    let start = Start {
        q: vec![0.0; n],
        qd: vec![0.0; n],
        loads: s.substructures.as_ref(),
        drive: 0.0,
        governor: None,
    };
    let history = simulate_from(s, &start, &settings, &mut |_| {})?;
    let fitted = fit(&history, FIT_REVOLUTIONS, 2)?;
    let (nls0, j, _, _, g1) = case.constants();
    let mut values = vec![fitted.curvature[MU] / (nls0 / (2.0 * j)).abs()];
    values.extend((0..s.absorbers.len()).map(|k| fitted.mean[S1 + k] / g1.abs()));
    Ok(Reference { values, scale: 1.0 })
}

fn candidate(case: &SecularCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (nls0, j, l, r, g1) = case.constants();
    let o2 = case.system.rotor.speed * case.system.rotor.speed;
    let j_r = case.system.rotor.inertia;
    let (curvature, offset) = match form {
        // (21a)-(21b) as printed
        Form::Printed => (l / r * (l + r) * g1, -g1),
        Form::Mutant(Mutant::WithoutHalf) => (-nls0 / j, g1),
        Form::Mutant(Mutant::PrintedOffsetSign) => (-nls0 / (2.0 * j), -g1),
        Form::Mutant(Mutant::RotorInertia) => (-nls0 / (2.0 * j_r), g1),
        // corrected: -(l Omega^2 / (2 r (l + r))) G_1 = -N L S_0 / (2 J)
        _ => (-l * o2 / (2.0 * r * (l + r)) * g1, g1),
    };
    let mut values = vec![curvature / (nls0 / (2.0 * j)).abs()];
    values.extend(case.system.absorbers.iter().map(|_| offset / g1.abs()));
    Ok(Candidate::all(values, 1.0))
}

fn declared(case: &SecularCase) -> Result<Declared<f64>, Undecided> {
    // corrected minus printed, in closed form: the t^2 coefficient
    // -[(l/r)(l + r) + l Omega^2 / (2 r (l + r))] G_1, the offset +2 G_1
    let (nls0, j, l, r, g1) = case.constants();
    let o2 = case.system.rotor.speed * case.system.rotor.speed;
    let dc = -(l / r * (l + r) + l * o2 / (2.0 * r * (l + r))) * g1;
    let mut values = vec![dc / (nls0 / (2.0 * j)).abs()];
    values.extend(case.system.absorbers.iter().map(|_| 2.0 * g1 / g1.abs()));
    Ok(Declared::Difference(values))
}

fn tolerance(case: &SecularCase) -> Tolerance {
    // the speed's rise, the integration (relative and absolute), the
    // transient's remnant (see the module documentation)
    let s = &case.system;
    let start = Start {
        q: vec![0.0; s.dof()],
        qd: vec![0.0; s.dof()],
        loads: s.substructures.as_ref(),
        drive: 0.0,
        governor: None,
    };
    let (_, _, _, _, g1) = case.constants();
    let absolute = Tolerance::integration(absolute_tolerance(s, &start, RTOL)).rel / g1.abs();
    Tolerance::truncation(
        4.0 * RISE
            + Tolerance::integration(RTOL).rel
            + absolute
            + (-SETTLE).exp() / (2.0 * case.zeta),
    )
}

fn component(case: &SecularCase, index: usize) -> String {
    match index {
        0 => "t^2 coefficient of mu, over |N L S_0 / (2 J_tot)|".to_string(),
        k => format!(
            "offset of {}, over |G_1|",
            case.system.absorbers[k - 1].origin
        ),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<SecularCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(declared),
    tolerance,
    case_budget: Some(4),
    exact: None,
    component: Some(component),
};
