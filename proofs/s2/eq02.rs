//! §2, Eq. (2): identical substructures carry one load history, shifted by
//! their angle.
//!
//! The premise of Eq. (2) is physical: every substructure feels the same
//! load for the same position, so the load is a field over the azimuth
//! `phi` (measured from the line that `e1` marks at `t = 0`), the same for
//! every `k`. The field here is no Fourier series but a power of a shifted
//! cosine, `f(phi) = (a + b cos(phi - c))^d` (one for `R_1`, one for `R_2`,
//! `d` up to 6): band-limited, so both routes below are exact up to
//! round-off, and its coefficients come from nowhere but the field itself.
//!
//! Reference: the Fourier coefficients of the field over the azimuth, by
//! quadrature on a grid of its own (no time, no rotor, no spacing angle).
//! Candidate: each substructure's time history over one revolution (its
//! azimuth from composing the rotor's rotation with its own spacing angle),
//! projected onto `cos(i Omega t)`, `sin(i Omega t)` on the time grid, and
//! rewritten in the basis of Eq. (2), `cos[i(Omega t + psi_k)]`,
//! `sin[i(Omega t + psi_k)]`. Eq. (2) says the coefficients so obtained are
//! the field's, for every `k`.

use crate::claim::*;
use crate::numeric::cyclic::reduced_cos_sin;
use crate::numeric::{AngleTable, Spectrum};
use crate::system::strategy::{arb_angle, arb_n_blades};
use nalgebra::Rotation2;
use proptest::prelude::*;
use serde::Serialize;
use std::f64::consts::TAU;

/// A load field `(a + b cos(phi - c))^degree`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Field {
    /// The offset `a`.
    pub a: f64,
    /// The amplitude `b`.
    pub b: f64,
    /// The phase `c`.
    pub c: f64,
    /// The power.
    pub degree: u32,
}

impl Field {
    /// The load at azimuth `phi`.
    pub fn at(&self, phi: f64) -> f64 {
        (self.a + self.b * (phi - self.c).cos()).powi(self.degree as i32)
    }

    /// The largest value the field can take.
    pub fn bound(&self) -> f64 {
        (self.a.abs() + self.b.abs()).powi(self.degree as i32)
    }
}

/// An Eq. (2) case: `N` substructures in one load field, the rotor at angle
/// `theta` when the revolution starts.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldCase {
    /// Number of substructures.
    pub n: u32,
    /// The rotor's angle at the first sample.
    pub theta: f64,
    /// The radial load field (`R_1`).
    pub radial: Field,
    /// The tangential load field (`R_2`).
    pub tangential: Field,
}

impl FieldCase {
    /// The highest harmonic either field has.
    pub fn order(&self) -> usize {
        self.radial.degree.max(self.tangential.degree) as usize
    }
}

fn arb_field() -> impl Strategy<Value = Field> {
    (-1.0f64..1.0, -1.0f64..1.0, arb_angle(), 1u32..=6).prop_map(|(a, b, c, degree)| Field {
        a,
        b,
        c,
        degree,
    })
}

fn arb_field_case() -> impl Strategy<Value = FieldCase> {
    (arb_n_blades(), arb_angle(), arb_field(), arb_field()).prop_map(
        |(n, theta, radial, tangential)| FieldCase {
            n,
            theta,
            radial,
            tangential,
        },
    )
}

/// The Fourier coefficients `(cos, sin)` of orders `0..=order` of a field,
/// by quadrature on `g` azimuths `2 pi m / g`.
fn field_coefficients(f: &Field, order: usize, g: usize) -> Vec<(f64, f64)> {
    (0..=order)
        .map(|i| {
            let (mut c, mut s) = (0.0, 0.0);
            for m in 0..g {
                let phi = TAU * m as f64 / g as f64;
                let v = f.at(phi);
                let (si, ci) = (i as f64 * phi).sin_cos();
                c += v * ci;
                s += v * si;
            }
            let w = if i == 0 { 1.0 } else { 2.0 } / g as f64;
            (w * c, w * s)
        })
        .collect()
}

/// Samples per revolution on either grid: enough for the highest order
/// (and a multiple of 4 for the angle table).
fn samples(case: &FieldCase) -> usize {
    4 * (case.order() + 2)
}

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        LaggingPhase = "lagging-phase": "the basis cos[i(Omega t - psi_k)]: substructures shifted the wrong way",
        PhaseNotMultiplied = "phase-not-multiplied": "the basis cos(i Omega t + psi_k): the phase not multiplied by the order",
    }
}

static META: Meta = Meta {
    id: "eq02",
    title: "identical substructures: one load history shifted by psi_k",
    source: Source {
        equation: "Eq. (2)",
        section: "§2",
    },
    statement: r"R_{1k}(t) = P_0 + \sum_{i\ge1} P_i\cos[i(\Omega t+\psi_k)] + Q_i\sin[i(\Omega t+\psi_k)] \text{ (likewise } R_{2k}\text{) with coefficients independent of } k",
    printed: r"R_{1k}(t) = P_{0k} + \sum_{i=1}^{\infty} P_{ik} \cos[i(\Omega t + \psi_k)] + \sum_{i=1}^{\infty} Q_{ik} \sin[i(\Omega t + \psi_k)], \quad (2a) \qquad R_{2k}(t) = S_{0k} + \sum_{i=1}^{\infty} S_{ik} \cos[i(\Omega t + \psi_k)] + \sum_{i=1}^{\infty} T_{ik} \sin[i(\Omega t + \psi_k)] \quad (2b); \quad P_{ik} = P_i, \dots",
    correction: None,
    reference: "Fourier coefficients of the load field (a + b cos(phi - c))^d over the azimuth, by quadrature on a grid of its own, for every k",
    candidate: "each substructure's history sampled in time, projected on harmonics of Omega t and rewritten in the basis of Eq. (2)",
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<FieldCase> {
    arb_field_case().boxed()
}

fn reference(case: &FieldCase) -> Result<Reference, Undecided> {
    let order = case.order();
    // a grid of its own: three times as fine as the time grid
    let g = 3 * samples(case) + 1;
    let radial = field_coefficients(&case.radial, order, g);
    let tangential = field_coefficients(&case.tangential, order, g);
    let mut values = Vec::new();
    for _k in 1..=case.n {
        for i in 0..=order {
            values.extend([radial[i].0, radial[i].1, tangential[i].0, tangential[i].1]);
        }
    }
    Ok(Reference {
        values,
        scale: case.radial.bound() + case.tangential.bound(),
    })
}

fn candidate(case: &FieldCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let order = case.order();
    let m = samples(case);
    let table = AngleTable::new(m as u64);
    let mut values = Vec::new();
    for k in 1..=case.n {
        let psi = TAU * f64::from(k - 1) / f64::from(case.n);
        let spacing = Rotation2::new(psi);
        let (mut r1, mut r2) = (Vec::with_capacity(m), Vec::with_capacity(m));
        for sample in 0..m {
            let rotor = Rotation2::new(case.theta + TAU * sample as f64 / m as f64);
            let azimuth = (rotor * spacing).angle();
            r1.push(case.radial.at(azimuth));
            r2.push(case.tangential.at(azimuth));
        }
        let s1 = Spectrum::project(&r1, case.theta, order, &table)?;
        let s2 = Spectrum::project(&r2, case.theta, order, &table)?;
        for i in 0..=order {
            let (c, s) = match form {
                Form::Mutant(Mutant::PhaseNotMultiplied) => {
                    let (s, c) = psi.sin_cos();
                    (c, s)
                }
                _ => {
                    let r = (i as i128) * i128::from(k - 1);
                    reduced_cos_sin(r, u64::from(case.n))
                }
            };
            // a cos + b sin (of i Omega t) = P cos[i(Omega t + phase)] + Q sin[...]
            let to_basis = |a: f64, b: f64| match form {
                Form::Mutant(Mutant::LaggingPhase) => (a * c + b * s, -a * s + b * c),
                _ => (a * c - b * s, a * s + b * c),
            };
            let (p, q) = to_basis(s1.cos[i], s1.sin[i]);
            let (ss, t) = to_basis(s2.cos[i], s2.sin[i]);
            values.extend([p, q, ss, t]);
        }
    }
    Ok(Candidate::all(
        values,
        case.radial.bound() + case.tangential.bound(),
    ))
}

fn tolerance(case: &FieldCase) -> Tolerance {
    // a field value (d products) per sample, a projection over the
    // samples, a rotation; or a quadrature over the finer grid
    Tolerance::roundoff(3 * samples(case) * (case.order() + 4) + case.n as usize)
}

fn component(case: &FieldCase, index: usize) -> String {
    let per = 4 * (case.order() + 1);
    let k = index / per + 1;
    let i = (index % per) / 4;
    let name = ["P", "Q", "S", "T"][index % 4];
    format!("{name}_{i} seen by substructure k = {k}")
}

/// The catalogue entry.
pub static CLAIM: Numeric<FieldCase, Mutant> = Numeric {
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
