//! Speed of the exact derivations (run with `cargo bench --bench algebra`).
//!
//! Targets (release build): Eq. (4) derived for N = 64, I = 194 well under
//! a second; every N from 1 to 64 in under a few seconds; Eqs. (3)-(7) for
//! every N (symbolic indices, every regime, nothing truncated) well under a
//! second (0.1 s), and so Eq. (16) with the responses of §3 substituted for
//! every N.

use std::time::Instant;

fn main() {
    use cpva::system::exact::loads::{Net, net};
    let start = Instant::now();
    let (fx, _) = net(Net::Fx, 64, 194, false);
    let one = start.elapsed();
    println!(
        "Eq. (4), N = 64, I = 194: {:.3} s ({} exponential terms in F_x)",
        one.as_secs_f64(),
        fx.len()
    );

    let start = Instant::now();
    for n in 1..=64u64 {
        let _ = net(Net::Fx, n, 3 * n as i64 + 2, false);
    }
    let all = start.elapsed();
    println!(
        "Eq. (4), N = 1..=64, I = 3N + 2: {:.3} s",
        all.as_secs_f64()
    );

    let start = Instant::now();
    let report = cpva::proofs::find("eq04")
        .expect("eq04")
        .run(&cpva::claim::RunConfig::new(1, 1));
    println!(
        "claim eq04 (exact part with all forms and controls, one numeric case): {:.3} s, verdict {}",
        start.elapsed().as_secs_f64(),
        report.verdict
    );

    // Eqs. (3)-(7) for every N: one substructure's load, the rewrite in
    // every regime, and the canonical form of each result
    use cpva::algebra::series::Regime;
    use cpva::system::exact::general::{General, RangeRule};
    let start = Instant::now();
    let mut segments = 0;
    for which in [Net::Fx, Net::Fy, Net::Torque] {
        let g = General::new(which);
        for r in Regime::split(g.threshold.max(3)) {
            let s = g.net(r, RangeRule::Ceiling).expect("derived");
            segments += s.canonical().expect("decided").len();
        }
    }
    let general = start.elapsed();
    println!(
        "Eqs. (4), (5), (7) for every N (regimes N = 1, N = 2, N >= 3): {:.6} s ({segments} canonical segments)",
        general.as_secs_f64()
    );

    // Eqs. (17)-(23) for every N: Eq. (16) with the responses as waves over
    // a symbolic j, in every regime, and its canonical form
    use cpva::system::exact::general::absorber_substituted;
    let start = Instant::now();
    let mut waves = 0;
    for rotation in [false, true] {
        for r in Regime::split(3) {
            let b = absorber_substituted(r, rotation).expect("substituted");
            waves += b.canonical().expect("decided").len();
        }
    }
    let balance = start.elapsed();
    println!(
        "Eq. (16) with Eqs. (14)-(15) and (21) for every N (regimes N = 1, N = 2, N >= 3): {:.6} s ({waves} canonical segments)",
        balance.as_secs_f64()
    );

    let target_one = 1.0;
    let target_all = 5.0;
    let target_general = 0.1;
    if one.as_secs_f64() > target_one
        || all.as_secs_f64() > target_all
        || general.as_secs_f64() > target_general
        || balance.as_secs_f64() > target_general
    {
        eprintln!("slower than the targets ({target_one} s, {target_all} s, {target_general} s)");
        std::process::exit(1);
    }
}
