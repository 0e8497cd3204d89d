//! Beyond the paper: a circular path detunes with amplitude. The paper's
//! tuning is linear: an absorber on a circular path of radius `r` about a
//! pivot at `l` from the centre has the order `n = sqrt(l / r)` for small
//! swings. On a rotor turning steadily its swing angle `theta` on the path
//! obeys the pendulum equation `theta'' + n^2 Omega^2 sin(theta) = 0`, so its
//! frequency falls with the amplitude `theta_0` (softening): the effective
//! order is `n (1 - theta_0^2 / 16 + theta_0^4 / 3072 + ...)`, the
//! classical result for a pendulum (the period's series is `1 + theta_0^2 /
//! 16 + 11 theta_0^4 / 3072`; the frequency is its reciprocal). This is why the
//! tuning of circular-path absorbers is usually set a little above the
//! order they are to cancel, and why epicycloidal or tautochronic paths
//! are used at large amplitude (not modelled here: the model's paths are
//! circles).
//!
//! Reference: the free motion of the nonlinear model from the Lagrangian,
//! integrated for at least eight periods from a group of absorbers all
//! released at the angle `theta_0` on their paths, on a rotor so heavy and stiff
//! (`10^9` times the group's mass and inertia) that it stays still; the
//! period from the upward zero crossings of the first absorber's arc
//! (each on the Hermite cubic of its sample interval), as a frequency over
//! `n Omega`. Candidate: `1 - theta_0^2 / 16`. Tolerance, each part
//! stated: four times the next term, `theta_0^4 / 768`; the rotor's own
//! motion (its rotation couples the group's swing to it: the linear
//! frequency rises by `sqrt(J_tot / J_r) - 1`, `5e-10` at a rotor `1e9`
//! times heavier; budget `1 / HEAVY`); the crossings' interpolation (the
//! Hermite cubic's error at a crossing, `(omega h)^5 / 1000` of the period
//! with 64 samples a period, below `1e-9`; budget `1e-9`); and the
//! integration's global error.
//! Cases: groups of 2 or 3 absorbers (the group's size does not enter: the
//! rotor stays still; the cost of the integration grows as its cube) of
//! orders 1.5 to 6 at speeds of 5 to 100 rad/s, amplitudes `0.02` to `0.3`
//! rad.

use crate::claim::*;
use crate::simulate::{Settings, Start, simulate_from, upward_crossings};
use crate::system::strategy::arb_magnitude;
use crate::system::{Group, Rotor, System, SystemSpec};
use proptest::prelude::*;
use std::f64::consts::TAU;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        Hardening = "hardening": "the order rises with the amplitude: 1 + theta_0^2 / 16",
        Linear = "linear": "no detuning: the linear order at every amplitude",
        Eighth = "eighth": "the detuning coefficient 1/8 (the square of the frequency's, taken for the frequency's)",
        PeriodSeries = "period-series": "the period's series inverted term by term: 1 - theta_0^2 / 16 - 11 theta_0^4 / 3072",
    }
}

static META: Meta = Meta {
    id: "x-circular-detuning",
    title: "a circular-path absorber's order falls with its amplitude",
    source: Source {
        equation: "Eq. (16)",
        section: "beyond §3",
    },
    statement: r"\tilde n = n \left(1 - \frac{\theta_0^2}{16}\right) + O(\theta_0^4) \text{ for a circular-path absorber swinging with amplitude } \theta_0 \text{ on its path (softening)}",
    printed: r"\text{(not in the paper: its absorber equation, Eq. (16), is linearized)}",
    correction: None,
    reference: "the free nonlinear model from the Lagrangian, a group released at theta_0 on a rotor that stays still (10^9 times heavier): the period from the upward zero crossings of the first absorber's arc over eight periods, as a frequency over n Omega",
    candidate: "the first-order detuning of a pendulum, 1 - theta_0^2 / 16",
    mutations: Mutant::LIST,
};

/// A group released at an angle on a rotor that stays still.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ReleasedGroup {
    /// The layout.
    pub system: System,
    /// The release angle `theta_0` on the path, radians.
    pub angle: f64,
}

/// Absorber periods integrated.
pub const PERIODS: usize = 8;

/// Samples per absorber period.
pub const SAMPLES: usize = 64;

/// The integrator's local tolerance.
pub const RTOL: f64 = 1e-12;

/// How much heavier than the group the rotor is.
pub const HEAVY: f64 = 1e9;

/// The budget for locating the crossings on the Hermite cubic of each
/// sample interval, relative to the period (the cubic's error at a
/// crossing is about `(2 pi / SAMPLES)^5 / 1000`, `3e-10`, averaged down
/// over the periods).
pub const INTERPOLATION: f64 = 1e-9;

fn arb_released_group() -> impl Strategy<Value = ReleasedGroup> {
    (
        2u32..=3,
        arb_magnitude(-2.0, 0.0),
        0.05f64..0.5,
        1.5f64..6.0,
        5.0f64..100.0,
        0.02f64..0.3,
    )
        .prop_filter_map(
            "a valid layout",
            |(count, mass, pivot, order, speed, angle)| {
                let r = pivot / (order * order);
                let arm = pivot + r;
                let group_mass = f64::from(count) * mass;
                let system = System::from_spec(SystemSpec {
                    rotor: Rotor {
                        mass: HEAVY * group_mass,
                        inertia: HEAVY * group_mass * arm * arm,
                        bearing_stiffness: HEAVY * group_mass * (3.0 * speed).powi(2),
                        speed,
                        bearing_damping: 0.0,
                    },
                    groups: vec![Group::tuned(count, mass, pivot, order, 0.0)],
                    absorbers: Vec::new(),
                    substructures: None,
                })
                .ok()?;
                Some(ReleasedGroup { system, angle })
            },
        )
}

/// The frequency of the first absorber's swing over `n Omega`, from the
/// simulated free motion.
pub fn measured_ratio(case: &ReleasedGroup) -> Result<f64, String> {
    let s = &case.system;
    let a = &s.absorbers[0];
    let n = a.order();
    let omega = s.rotor.speed;
    let dof = s.dof();
    let mut q = vec![0.0; dof];
    for k in 0..s.absorbers.len() {
        q[3 + k] = case.angle * s.absorbers[k].path_radius;
    }
    let start = Start {
        q,
        qd: vec![0.0; dof],
        loads: None,
        drive: 0.0,
        governor: None,
    };
    // the revolutions that hold PERIODS absorber periods and a little more,
    // sampled SAMPLES times per absorber period
    let per = (SAMPLES as f64 * n).ceil() as usize;
    let settings = Settings {
        revolutions: (PERIODS as f64 + 0.5) / n,
        samples_per_revolution: per,
        rtol: RTOL,
        ..Settings::default()
    };
    let history = simulate_from(s, &start, &settings, &mut |_| {}).map_err(|e| e.to_string())?;
    let up = upward_crossings(&history, 3);
    if up.len() < 2 {
        return Err(format!("{} upward crossings", up.len()));
    }
    let period = (up[up.len() - 1] - up[0]) / (up.len() - 1) as f64;
    Ok(TAU / period / (n * omega))
}

fn cases() -> BoxedStrategy<ReleasedGroup> {
    arb_released_group().boxed()
}

fn reference(case: &ReleasedGroup) -> Result<Reference, Undecided> {
    Ok(Reference {
        values: vec![measured_ratio(case)?],
        scale: 1.0,
    })
}

fn candidate(case: &ReleasedGroup, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let t2 = case.angle * case.angle;
    let value = match form {
        Form::Mutant(Mutant::Hardening) => 1.0 + t2 / 16.0,
        Form::Mutant(Mutant::Linear) => 1.0,
        Form::Mutant(Mutant::Eighth) => 1.0 - t2 / 8.0,
        Form::Mutant(Mutant::PeriodSeries) => 1.0 - t2 / 16.0 - 11.0 * t2 * t2 / 3072.0,
        _ => 1.0 - t2 / 16.0,
    };
    Ok(Candidate::all(vec![value], 1.0))
}

fn tolerance(case: &ReleasedGroup) -> Tolerance {
    // the next term four times over, the rotor's motion, the crossings'
    // interpolation, the integration (see the module documentation)
    let next = case.angle.powi(4) / 768.0;
    Tolerance::truncation(next + 1.0 / HEAVY + INTERPOLATION + Tolerance::integration(RTOL).rel)
}

fn component(_case: &ReleasedGroup, _index: usize) -> String {
    "the swing's frequency over n Omega".to_string()
}

/// The catalogue entry.
pub static CLAIM: Numeric<ReleasedGroup, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample: || None,
    reference,
    candidate,
    declared: None,
    tolerance,
    case_budget: Some(8),
    exact: None,
    component: Some(component),
};
