//! Property tests of the exact algebra: ring laws, the Leibniz rule for
//! d/dt, the cyclic-sum rule against direct summation, and agreement of
//! every operation with floating-point evaluation.

use cpva::algebra::{Clock, Cq, Freq, Poly, Sym, Trig, q};
use proptest::prelude::*;
use std::collections::HashMap;

fn theta() -> Sym {
    Sym::new(r"\theta")
}
fn psi() -> Sym {
    Sym::new(r"\psi")
}

/// A small coefficient polynomial in `a`, `b` and `t`.
fn arb_poly() -> impl Strategy<Value = Poly> {
    prop::collection::vec((-4i64..=4, 1i64..=3, 0u32..=2, 0u32..=1, 0u32..=1), 1..4).prop_map(
        |terms| {
            let mut p = Poly::zero();
            for (n, d, ea, eb, et) in terms {
                let mut m = Poly::rational(q(n, d));
                for (name, e) in [("a", ea), ("b", eb), ("t", et)] {
                    for _ in 0..e {
                        m = &m * &Poly::sym(name);
                    }
                }
                p += &m;
            }
            p
        },
    )
}

/// A small trigonometric polynomial in `theta` and `psi`.
fn arb_trig() -> impl Strategy<Value = Trig> {
    prop::collection::vec((-3i64..=3, -3i64..=3, arb_poly(), any::<bool>()), 1..4).prop_map(
        |terms| {
            let mut f = Trig::zero();
            for (i, m, c, cosine) in terms {
                let k = Freq::from_pairs(&[(theta(), i), (psi(), m)]);
                let basis = if cosine { Trig::cos(k) } else { Trig::sin(k) };
                f += &basis.scale(&c);
            }
            f
        },
    )
}

fn values(t: f64, psi_value: f64) -> HashMap<Sym, f64> {
    let omega = 1.3;
    HashMap::from([
        (Sym::new("a"), 0.7),
        (Sym::new("b"), -1.9),
        (Sym::new("t"), t),
        (Sym::new(r"\Omega"), omega),
        (theta(), omega * t),
        (psi(), psi_value),
    ])
}

fn eval(f: &Trig, v: &HashMap<Sym, f64>) -> (f64, f64) {
    f.eval(v).expect("every symbol has a value")
}

fn close(a: (f64, f64), b: (f64, f64), scale: f64) -> bool {
    let tol = 1e-9 * (1.0 + scale);
    (a.0 - b.0).abs() <= tol && (a.1 - b.1).abs() <= tol
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn ring_laws(f in arb_trig(), g in arb_trig(), h in arb_trig()) {
        prop_assert_eq!(&f + &g, &g + &f);
        prop_assert_eq!(&f * &g, &g * &f);
        prop_assert_eq!(&(&f * &g) * &h, &f * &(&g * &h));
        prop_assert_eq!(&f * &(&g + &h), &(&f * &g) + &(&f * &h));
        prop_assert!((&f - &f).is_zero());
        prop_assert_eq!(&f * &Trig::constant(Poly::int(1)), f.clone());
    }

    #[test]
    fn real_functions_stay_real(f in arb_trig(), g in arb_trig()) {
        prop_assert!(f.is_real());
        prop_assert!((&f * &g).is_real());
        prop_assert!(f.derivative(&Clock::paper()).is_real());
        // and the test can tell: i f is real only where f is zero
        let i_f = f.scale(&Poly::constant(cpva::algebra::Cq::i()));
        prop_assert_eq!(i_f.is_real(), f.is_zero(), "i f is not real unless f = 0");
        let mixed = &f + &(&g * &Trig::constant(Poly::constant(cpva::algebra::Cq::i())));
        prop_assert_eq!(mixed.is_real(), g.is_zero());
    }

    #[test]
    fn leibniz_rule(f in arb_trig(), g in arb_trig()) {
        let clock = Clock::paper();
        let lhs = (&f * &g).derivative(&clock);
        let rhs = &(&f.derivative(&clock) * &g) + &(&f * &g.derivative(&clock));
        prop_assert_eq!(lhs, rhs);
    }

    #[test]
    fn operations_agree_with_floating_point(f in arb_trig(), g in arb_trig(), t in -2.0f64..2.0, p in 0.0f64..6.3) {
        let v = values(t, p);
        let (fv, gv) = (eval(&f, &v), eval(&g, &v));
        prop_assert!(fv.1.abs() < 1e-9, "a real polynomial evaluates to a real number");
        let sum = eval(&(&f + &g), &v);
        prop_assert!(close(sum, (fv.0 + gv.0, fv.1 + gv.1), fv.0.abs() + gv.0.abs()));
        let prod = eval(&(&f * &g), &v);
        let expected = (fv.0 * gv.0 - fv.1 * gv.1, fv.0 * gv.1 + fv.1 * gv.0);
        prop_assert!(close(prod, expected, (fv.0 * gv.0).abs()));
        // d/dt against a central difference in t (theta = Omega t moves too)
        let h = 1e-5;
        let d = eval(&f.derivative(&Clock::paper()), &v);
        let (up, down) = (eval(&f, &values(t + h, p)), eval(&f, &values(t - h, p)));
        let fd = ((up.0 - down.0) / (2.0 * h), (up.1 - down.1) / (2.0 * h));
        prop_assert!((d.0 - fd.0).abs() <= 1e-5 * (1.0 + d.0.abs()), "{d:?} vs {fd:?}");
    }

    #[test]
    fn division_by_a_term_undoes_multiplication(f in arb_trig(), k in -3i64..=3, n in 1i64..=5, ea in 0u32..=2) {
        // by = (n / 2) a^ea e^{i k theta}: a single term
        let mut m = Poly::rational(q(n, 2));
        for _ in 0..ea {
            m = &m * &Poly::sym("a");
        }
        let by = Trig::exp(Freq::of(theta(), k), m);
        let product = &f * &by;
        prop_assert_eq!(product.divide_by_term(&by), Some(f.clone()));
        // the conjugate of a real function is itself; of a product, the product of conjugates
        prop_assert_eq!((&f * &by).conj(), &f.conj() * &by.conj());
        // the phasor at f and -f rebuild the slice
        let slice = f.slice(theta(), 1);
        let rebuilt = &(&f.phasor(theta(), 1) * &Trig::exp(Freq::of(theta(), 1), Poly::int(1)))
            + &(&f.phasor(theta(), -1) * &Trig::exp(Freq::of(theta(), -1), Poly::int(1)));
        prop_assert_eq!(rebuilt, slice);
    }

    #[test]
    fn cyclic_sum_rule_agrees_with_direct_summation(f in arb_trig(), n in 1u64..=7, t in -2.0f64..2.0) {
        let (sum, rule) = f.cyclic_sum(psi(), n);
        prop_assert_eq!(rule.kept + rule.dropped, f.len());
        let mut direct = (0.0, 0.0);
        for k in 0..n {
            let v = eval(&f, &values(t, std::f64::consts::TAU * k as f64 / n as f64));
            direct.0 += v.0;
            direct.1 += v.1;
        }
        let exact = eval(&sum, &values(t, 0.0));
        prop_assert!(close(exact, direct, direct.0.abs() * n as f64), "{exact:?} vs {direct:?}");
    }
}

#[test]
fn cos_and_sin_are_what_they_say() {
    let v = values(0.4, 1.1);
    let k = Freq::from_pairs(&[(theta(), 2), (psi(), -1)]);
    let angle: f64 = 2.0 * 1.3 * 0.4 - 1.1;
    assert!((eval(&Trig::cos(k.clone()), &v).0 - angle.cos()).abs() < 1e-14);
    assert!((eval(&Trig::sin(k), &v).0 - angle.sin()).abs() < 1e-14);
    // sin^2 + cos^2 = 1 exactly
    let k = Freq::of(theta(), 3);
    let one =
        &(&Trig::cos(k.clone()) * &Trig::cos(k.clone())) + &(&Trig::sin(k.clone()) * &Trig::sin(k));
    assert_eq!(one, Trig::constant(Poly::int(1)));
    assert_eq!(Cq::i().inv().unwrap(), Cq::new(q(0, 1), q(-1, 1)));
}

#[test]
fn the_real_form_prints_cosines_and_sines() {
    let k = Freq::of(theta(), 3);
    let f = &Trig::cos(k.clone()).scale(&Poly::sym("P_{3}")) + &Trig::sin(k).scale(&Poly::int(-2));
    assert_eq!(
        f.latex(),
        r"P_{3} \cos(3\theta) + \left(-2\right) \sin(3\theta)"
    );
}

#[test]
fn dimensions_catch_a_missing_dot() {
    use cpva::algebra::dimension::homogeneity;
    let right = Trig::constant(
        &Poly::sym(r"\ddot{x}")
            + &(&Poly::sym(r"\Omega") * &(&Poly::sym(r"\Omega") * &Poly::sym("x"))),
    );
    assert!(homogeneity(&[right]).holds());
    let wrong = Trig::constant(
        &Poly::sym(r"\dot{x}")
            + &(&Poly::sym(r"\Omega") * &(&Poly::sym(r"\Omega") * &Poly::sym("x"))),
    );
    let h = homogeneity(&[wrong]);
    assert!(!h.holds());
    assert_eq!(h.dimensions.len(), 2, "{}", h.describe());
    let unknown = Trig::constant(Poly::sym(r"\ddot{u}"));
    assert!(!homogeneity(&[unknown]).holds());
}

#[test]
fn division_refuses_what_is_no_single_term_or_no_polynomial() {
    let a = Poly::sym("a");
    let two_terms = Trig::cos(Freq::of(theta(), 1));
    assert_eq!(Trig::constant(a.clone()).divide_by_term(&two_terms), None);
    // 1 / a is no polynomial
    let by_a = Trig::constant(a.clone());
    assert_eq!(Trig::constant(Poly::int(1)).divide_by_term(&by_a), None);
    // division by zero
    assert_eq!(Trig::constant(a).divide_by_term(&Trig::zero()), None);
}

/// An integer of the sizes the exact rationals must handle: small, near the
/// 64-bit edge (where the machine form overflows into the big one), and far
/// past it.
fn arb_integer() -> impl Strategy<Value = num_bigint::BigInt> {
    use num_bigint::BigInt;
    prop_oneof![
        (-50i64..=50).prop_map(BigInt::from),
        (-3i64..=3, 0u32..=2)
            .prop_map(|(k, s)| BigInt::from(i64::MAX - 3 + k) * (1 - 2 * i64::from(s % 2))),
        any::<i64>().prop_map(BigInt::from),
        (any::<i64>(), any::<i64>()).prop_map(|(a, b)| BigInt::from(a) * BigInt::from(b) + 7),
        Just(BigInt::from(i64::MIN)),
    ]
}

fn arb_rational() -> impl Strategy<Value = num_rational::BigRational> {
    use num_traits::Zero;
    (arb_integer(), arb_integer())
        .prop_filter("a denominator", |(_, d)| !d.is_zero())
        .prop_map(|(n, d)| num_rational::BigRational::new(n, d))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The rationals of the algebra (machine integers while they fit, big
    /// ones beyond) give what arbitrary-precision rationals give, through
    /// the 64-bit edge both ways, with one representation per number (so
    /// that equal numbers are equal and hash alike) and the numeric order.
    #[test]
    fn exact_rationals_agree_with_arbitrary_precision(a in arb_rational(), b in arb_rational()) {
        use cpva::algebra::Q;
        use num_traits::{ToPrimitive, Zero};
        use std::hash::{BuildHasher, BuildHasherDefault, DefaultHasher};
        let (x, y) = (Q::from_big(a.clone()), Q::from_big(b.clone()));
        let same = |q: &Q, r: &num_rational::BigRational| {
            q.numer() == *r.numer() && q.denom() == *r.denom() && *q == Q::from_big(r.clone())
        };
        prop_assert!(same(&x, &a));
        prop_assert!(same(&(&x + &y), &(&a + &b)));
        prop_assert!(same(&(&x - &y), &(&a - &b)));
        prop_assert!(same(&(&x * &y), &(&a * &b)));
        prop_assert!(same(&-&x, &-&a));
        if !b.is_zero() {
            prop_assert!(same(&(&x / &y), &(&a / &b)));
        }
        prop_assert_eq!(x.cmp(&y), a.cmp(&b));
        prop_assert_eq!(x.is_negative(), a < num_rational::BigRational::zero());
        prop_assert_eq!(x.to_f64(), a.to_f64());
        // the same number reached two ways is one value, with one hash
        let back = &(&x + &y) - &y;
        let hash = BuildHasherDefault::<DefaultHasher>::default();
        prop_assert!(back == x && hash.hash_one(&back) == hash.hash_one(&x));
    }
}

#[test]
fn exact_rationals_print_in_lowest_terms() {
    use cpva::algebra::{Cq, q};
    assert_eq!(Cq::real(q(6, -4)).to_string(), "-3/2");
    assert_eq!(
        Cq::new(q(i64::MAX, 1) + q(1, 1), q(-2, 4)).to_string(),
        "(9223372036854775808 - 1/2i)"
    );
    assert!((q(i64::MAX, 1) + q(1, 1) - q(1, 1)) == q(i64::MAX, 1));
}
