//! A worked example of a claim of one's own: a rotor whose substructures
//! are *not* quite identical. Substructure 1 carries `1 + delta` times the
//! common load. The tuned rotor has no net force outside the orders
//! `jN +- 1` (j >= 0), so there the mistuned rotor feels only the excess of
//! substructure 1, which sits at psi_1 = 0: `delta R_1(t)` along e1, of
//! amplitude `|delta| sqrt(P_n^2 + Q_n^2)` at order n.

use cpva::claim::*;
use cpva::numeric::{AngleTable, Spectrum};
use cpva::system::Substructures;
use cpva::system::strategy::{LoadCase, arb_load_case};
use proptest::prelude::*;
use serde::Serialize;
use std::f64::consts::TAU;

/// Loads, and how far substructure 1 is off.
#[derive(Clone, Debug, Serialize)]
pub struct MistunedCase {
    base: LoadCase,
    delta: f64,
}

/// The claim.
pub struct OneMistunedSubstructure;

static META: Meta = Meta {
    id: "x-one-mistuned-substructure",
    title: "one mistuned substructure leaks every order",
    source: Source {
        equation: "Eq. (4)",
        section: "beyond §2",
    },
    statement: r"|F_{x,n}| = |\delta|\sqrt{P_n^2 + Q_n^2} \text{ for } n \ne jN \pm 1",
    printed: r"\text{(not in the paper)}",
    correction: None,
    reference: "direct sum over the substructures, substructure 1 scaled by 1 + delta",
    candidate: "|delta| times the amplitude of substructure 1's radial load",
    mutations: &[Mutation {
        id: "mistuning-ignored",
        description: "the tuned result: no force outside jN +- 1",
    }],
};

impl Check for OneMistunedSubstructure {
    type Case = MistunedCase;
    type Mutant = &'static str;

    fn meta(&self) -> &Meta {
        &META
    }

    fn cases(&self) -> BoxedStrategy<MistunedCase> {
        (arb_load_case(), -0.2f64..0.2)
            .prop_map(|(base, delta)| MistunedCase { base, delta })
            .boxed()
    }

    fn reference(&self, c: &MistunedCase) -> Result<Reference, Undecided> {
        let l = &c.base.loads;
        let m = l.samples_needed();
        let mut fx = vec![0.0; m];
        for (s, f) in fx.iter_mut().enumerate() {
            let theta = c.base.theta + TAU * s as f64 / m as f64;
            for k in 1..=l.n {
                let (r1, r2) = l.load(theta + l.psi(k));
                let weight = if k == 1 { 1.0 + c.delta } else { 1.0 };
                *f += weight * Substructures::reaction_vector(r1, r2, l.psi(k)).x;
            }
        }
        let table = AngleTable::new(m as u64);
        let spectrum =
            Spectrum::project(&fx, c.base.theta, l.truncation() + 1, &table).map_err(Undecided)?;
        Ok(Reference {
            values: (0..=spectrum.max_order())
                .map(|n| spectrum.amplitude(n))
                .collect(),
            scale: l.force_scale() * (1.0 + c.delta.abs()),
        })
    }

    fn candidate(
        &self,
        c: &MistunedCase,
        form: Form<&'static str>,
    ) -> Result<Candidate, Undecided> {
        let l = &c.base.loads;
        let big_n = l.n as usize;
        let values = (0..=l.truncation() + 1)
            .map(|n| {
                let tuned_order = (n + 1) % big_n == 0 || (n >= 1 && (n - 1) % big_n == 0);
                if tuned_order {
                    return None; // the claim says nothing there
                }
                let (p, q, _, _) = l.coefficients(n as i64);
                Some(match form {
                    Form::Mutant(_) => 0.0,
                    _ => c.delta.abs() * p.hypot(q),
                })
            })
            .collect();
        Ok(Candidate {
            values,
            scale: l.force_scale(),
        })
    }

    fn tolerance(&self, c: &MistunedCase) -> Tolerance {
        let l = &c.base.loads;
        Tolerance::roundoff(8 * (l.truncation() + 1) + 2 * l.samples_needed() + l.n as usize)
    }
}

#[test]
fn one_mistuned_substructure_leaks_every_order() {
    let report = Claim::run(&OneMistunedSubstructure, &RunConfig::new(1, 32));
    assert_eq!(
        report.verdict,
        Verdict::HoldsNumerically,
        "{:?}",
        report.counterexample
    );
    assert!(
        report.ok(),
        "the negative control must be rejected: {:?}",
        report.controls
    );
}
