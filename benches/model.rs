//! How the cost of `cpva model` grows with the number of absorbers (run
//! with `cargo bench --bench model`).
//!
//! An unbalanced layout (every absorber at its own angle and tuning) needs
//! its relative equilibrium: Newton steps on the closed-form stiffness
//! about the current configuration, an arrow solved by eliminating the
//! arcs, `O(n)` per step; the dense matrices `cpva model` prints are
//! `O(n^2)`. Targets (the one build profile): the largest system a file may
//! hold (1000 absorbers) in under 10 s, and the time growing by no more
//! than a factor 12 per doubling of the absorbers (cubic would be 8; the
//! automatic Hessians before the closed form made it 8 with a constant a
//! hundred times larger).

use cpva::system::{Summary, System, SystemBuilder};
use std::time::Instant;

fn unbalanced(n: usize) -> System {
    let mut b = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0);
    for k in 0..n {
        let angle = 360.0 * k as f64 / n as f64 + 0.05 * ((k * 7919) % 13) as f64;
        let order = 2.0 + 4.0 * ((k * 104_729) % 97) as f64 / 97.0;
        b = b.absorber(0.1, 0.3, 0.3 / (order * order), angle);
    }
    b.build().expect("a valid layout")
}

fn main() {
    let mut last: Option<(usize, f64)> = None;
    let mut worst_growth: f64 = 0.0;
    let mut at_limit = 0.0;
    for n in [125usize, 250, 500, 1000] {
        let system = unbalanced(n);
        let start = Instant::now();
        let summary = Summary::of(&system);
        let seconds = start.elapsed().as_secs_f64();
        let residual = summary.equilibrium.as_ref().map_or(f64::NAN, |(_, r)| *r);
        println!("{n:5} absorbers: {seconds:7.3} s (relative equilibrium residual {residual:.1e})");
        if let Some((m, t)) = last {
            let growth = (seconds / t) / ((n as f64 / m as f64).log2());
            worst_growth = worst_growth.max(growth);
        }
        last = Some((n, seconds));
        at_limit = seconds;
    }
    println!("worst growth per doubling: {worst_growth:.1}x");
    if at_limit > 10.0 || worst_growth > 12.0 {
        eprintln!("slower than the targets (10 s at 1000 absorbers, 12x per doubling)");
        std::process::exit(1);
    }
}
