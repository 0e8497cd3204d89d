//! §2, Eq. (2): identical substructures carry one load history, shifted by
//! their angle.
//!
//! The reference is a load field that depends only on where a substructure
//! is: substructure `k` at azimuth `phi` (measured from the line that `e1`
//! marks at `t = 0`) feels `f(phi)`, a Fourier series with the case's
//! coefficients. The candidate samples each substructure's time history over
//! one revolution (its azimuth from composing the rotor's rotation with its
//! own spacing angle), projects it onto `cos(i Omega t)`, `sin(i Omega t)`,
//! and rewrites the result in the basis of Eq. (2),
//! `cos[i(Omega t + psi_k)]`, `sin[i(Omega t + psi_k)]`. Eq. (2) says the
//! coefficients so obtained are the same for every `k`.

use super::s2_common::load_tolerance;
use crate::claim::*;
use crate::numeric::cyclic::reduced_cos_sin;
use crate::numeric::{AngleTable, Spectrum};
use crate::system::strategy::{LoadCase, arb_load_case};
use nalgebra::Rotation2;
use proptest::prelude::*;
use std::f64::consts::TAU;

/// The claim.
pub struct Eq02;

/// The catalogue entry.
pub static CLAIM: Eq02 = Eq02;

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
    reference: "coefficients of the azimuth-dependent load field, for every k",
    candidate: "each substructure's sampled history, projected on harmonics of Omega t and rewritten in the basis of Eq. (2)",
    mutations: &[
        Mutation {
            id: "lagging-phase",
            description: "the basis cos[i(Omega t - psi_k)]: substructures shifted the wrong way",
        },
        Mutation {
            id: "phase-not-multiplied",
            description: "the basis cos(i Omega t + psi_k): the phase not multiplied by the order",
        },
    ],
};

impl Check for Eq02 {
    type Case = LoadCase;

    fn meta(&self) -> &Meta {
        &META
    }

    fn cases(&self) -> BoxedStrategy<LoadCase> {
        arb_load_case().boxed()
    }

    fn reference(&self, case: &LoadCase) -> Result<Reference, Undecided> {
        let l = &case.loads;
        let mut values = Vec::new();
        for _k in 1..=l.n {
            for i in 0..=l.truncation() {
                values.extend([l.p[i], l.q[i], l.s[i], l.t[i]]);
            }
        }
        Ok(Reference {
            values,
            scale: l.force_scale() / f64::from(l.n),
        })
    }

    fn candidate(&self, case: &LoadCase, form: Form) -> Result<Candidate, Undecided> {
        let l = &case.loads;
        let order = l.truncation();
        let m = l.samples_needed();
        let table = AngleTable::new(m as u64);
        let mut values = Vec::new();
        for k in 1..=l.n {
            let spacing = Rotation2::new(l.psi(k));
            let (mut r1, mut r2) = (Vec::with_capacity(m), Vec::with_capacity(m));
            for sample in 0..m {
                let rotor = Rotation2::new(case.theta + TAU * sample as f64 / m as f64);
                let azimuth = (rotor * spacing).angle();
                let (a, b) = l.load(azimuth);
                r1.push(a);
                r2.push(b);
            }
            let s1 = Spectrum::project(&r1, case.theta, order, &table).map_err(Undecided)?;
            let s2 = Spectrum::project(&r2, case.theta, order, &table).map_err(Undecided)?;
            for i in 0..=order {
                let (c, s) = match form {
                    Form::Mutant("phase-not-multiplied") => {
                        let (s, c) = l.psi(k).sin_cos();
                        (c, s)
                    }
                    _ => {
                        let r = (i as i128) * i128::from(k - 1);
                        reduced_cos_sin(r, u64::from(l.n))
                    }
                };
                // a cos + b sin (of i Omega t) = P cos[i(Omega t + phase)] + Q sin[...]
                let to_basis = |a: f64, b: f64| match form {
                    Form::Mutant("lagging-phase") => (a * c + b * s, -a * s + b * c),
                    _ => (a * c - b * s, a * s + b * c),
                };
                let (p, q) = to_basis(s1.cos[i], s1.sin[i]);
                let (ss, t) = to_basis(s2.cos[i], s2.sin[i]);
                values.extend([p, q, ss, t]);
            }
        }
        Ok(Candidate::all(values, l.force_scale() / f64::from(l.n)))
    }

    fn tolerance(&self, case: &LoadCase) -> Tolerance {
        load_tolerance(case)
    }

    fn component(&self, case: &LoadCase, index: usize) -> String {
        let per = 4 * (case.loads.truncation() + 1);
        let k = index / per + 1;
        let i = (index % per) / 4;
        let name = ["P", "Q", "S", "T"][index % 4];
        format!("{name}_{i} seen by substructure k = {k}")
    }
}
