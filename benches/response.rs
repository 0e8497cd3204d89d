//! Cost of the steady-state solve as the number of absorbers grows, and of
//! a tuning sweep (run with `cargo bench --bench response`).
//!
//! One order costs a 3 x 3 Schur complement built absorber by absorber and,
//! at exact tuning, a singular value decomposition of the tuned rows
//! (`t x 3`): linear in the number of absorbers. A sweep rebuilds the blocks
//! of `Z` per tuning (also linear) and solves every forced order.
//! Targets (release build): a sweep of 10^4 tuning orders on a layout of
//! 100 absorbers with five forced orders under a second (measured 0.5 s on
//! two cores); one solve growing linearly with the absorbers. Exits
//! non-zero past one second, or when doubling the absorbers more than
//! triples the cost of one solve.

use cpva::response::{Harmonic, Plant};
use cpva::system::{Substructures, SystemBuilder};
use num_complex::Complex64 as C64;
use std::time::Instant;

fn main() {
    let mut failed = false;
    let mut last: Option<f64> = None;
    let h = Harmonic {
        order: 3.0,
        fx: C64::new(1.0, 0.2),
        fy: C64::new(-0.2, 1.0),
        torque: C64::new(0.3, 0.0),
    };
    for per_group in [25u32, 50, 100, 200, 400] {
        let system = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
            .group(per_group, 0.05, 0.3, 3.0, 0.0)
            .group(per_group, 0.04, 0.25, 5.0, 7.0)
            .build()
            .expect("a valid layout");
        let plant = Plant::of(&system).expect("balanced");
        let reps = 2000;
        let start = Instant::now();
        for _ in 0..reps {
            std::hint::black_box(plant.steady(&h).expect("a steady state"));
        }
        let t = start.elapsed().as_secs_f64() / f64::from(reps);
        let growth = last.map_or(String::new(), |s| format!(", x{:.1} per doubling", t / s));
        println!(
            "{} absorbers: one order at exact tuning {:.2e} s{growth}",
            system.absorbers.len(),
            t
        );
        if last.is_some_and(|s| t > 3.0 * s && t > 1e-5) {
            println!("  more than linear growth");
            failed = true;
        }
        last = Some(t);
    }
    let substructures = Substructures {
        n: 4,
        radius: 1.2,
        p: vec![100.0, 20.0, 0.0, 8.0, 0.0, 5.0, 0.0, 3.0],
        q: vec![0.0, 5.0, 0.0, 2.0, 0.0, 1.0, 0.0, 0.5],
        s: vec![30.0, 4.0, 0.0, 3.0, 2.0, 1.5, 0.0, 1.0],
        t: vec![0.0, 2.0, 0.0, 1.0, 1.5, 0.8, 0.0, 0.4],
        deviations: Vec::new(),
    };
    let system = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
        .group(50, 0.05, 0.3, 3.0, 0.0)
        .group(50, 0.04, 0.25, 5.0, 7.0)
        .substructures(substructures)
        .build()
        .expect("a valid layout");
    let start = Instant::now();
    let sweep =
        cpva::response::table::sweep(&system, 0, (2.0, 6.0), 10_000, &mut |_| {}).expect("a sweep");
    let t = start.elapsed().as_secs_f64();
    println!(
        "sweep of 10^4 tuning orders, 100 absorbers, {} forced orders: {t:.3} s",
        sweep.orders.len()
    );
    if t > 1.0 {
        println!("  slower than the target of one second");
        failed = true;
    }
    if failed {
        std::process::exit(1);
    }
}
