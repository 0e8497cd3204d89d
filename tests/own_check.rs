//! A claim of one's own, as the book's "Checking your own rotor" writes it:
//! substructure 1 carries `1 + delta` times the common load. Outside the
//! orders `jN +- 1` the identical substructures' forces cancel, so there the
//! rotor feels only substructure 1's excess: `|delta| sqrt(P_n^2 + Q_n^2)`.

use cpva::claim::*;
use cpva::system::strategy::{LoadCase, arb_load_case};
use proptest::prelude::*;

// ANCHOR: claim
cpva::mutations! { enum Slip { Ignored = "ignored": "the identical rotor's: no force off jN +- 1" } }

static META: Meta = Meta::beyond(
    "x-one-heavy-substructure",
    "one heavier substructure leaks every order",
    "extends Eq. (4)",
    r"|F_{x,n}| = |\delta| \sqrt{P_n^2 + Q_n^2},\ n \ne jN \pm 1",
    "Eq. (1) summed directly, substructure 1's loads times 1 + delta",
    "|delta| times the amplitude of substructure 1's radial load",
    Slip::LIST,
);

type Case = (LoadCase, f64);

fn reference((c, delta): &Case) -> Result<Reference, Undecided> {
    let mut weights = vec![1.0; c.loads.n as usize];
    weights[0] += delta;
    let fx = c.loads.net_loads_weighted(c.theta, &weights)?.fx;
    let values = (0..=fx.max_order()).map(|n| fx.amplitude(n)).collect();
    let scale = c.loads.force_scale() * (1.0 + delta.abs());
    Ok(Reference { values, scale })
}

fn candidate((c, delta): &Case, form: Form<Slip>) -> Result<Candidate, Undecided> {
    let (n, scale) = (c.loads.n as usize, c.loads.force_scale());
    let d = delta.abs() * f64::from(form != Form::Mutant(Slip::Ignored));
    let off = |i: usize| !(i + 1).is_multiple_of(n) && (i == 0 || !(i - 1).is_multiple_of(n));
    let pq = |i: usize| c.loads.coefficients(i as i64);
    let orders = 0..=c.loads.truncation() + 1;
    let values = Vec::from_iter(orders.map(|i| off(i).then(|| d * pq(i).0.hypot(pq(i).1))));
    Ok(Candidate { values, scale })
}

static CLAIM: Numeric<Case, Slip> = Numeric::new(
    &META,
    || (arb_load_case(), -0.2..0.2).boxed(),
    reference,
    candidate,
    |(c, _)| Tolerance::roundoff(8 * c.loads.truncation() + 2 * c.loads.samples_needed() + 16),
);
// ANCHOR_END: claim

// ANCHOR: test
#[test]
fn one_heavy_substructure_leaks_every_order() {
    let report = CLAIM.run(&RunConfig::new(1, 32));
    assert_eq!(report.verdict, Verdict::HoldsNumerically, "{report:?}");
    assert!(
        report.ok(),
        "the slip must be rejected: {:?}",
        report.controls
    );
}
// ANCHOR_END: test

#[test]
fn the_worked_example_is_at_most_forty_lines() {
    let text = include_str!("own_check.rs");
    // the claim between its anchors (the book shows that part)
    let start = text.find("// ANCHOR: claim").expect("start anchor");
    let end = text.find("// ANCHOR_END: claim").expect("end anchor");
    let lines = text[start..end].lines().count() - 1;
    assert!(lines <= 40, "the worked example is {lines} lines");
}
