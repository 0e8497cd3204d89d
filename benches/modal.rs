//! Cost of the modal solve as the number of absorbers grows (run with
//! `cargo bench --bench modal`).
//!
//! The solve is one real Schur decomposition of order `2n - 2` and one
//! complex SVD of that order per distinct eigenvalue, `O(n^4)` in the
//! number of coordinates `n = 3 + N_a`, less where repeated eigenvalues
//! share a cluster (a group's absorber modes: one SVD for all). Target
//! (release build): under a tenth of a second at 16 absorbers and under a
//! second at 64; measured (2 cores) 0.008 s and 0.34 s, a factor of 6 to 7
//! per doubling, between the cube and the fourth power. Then the cyclic
//! solver against it (see `cyclic` below).

use std::time::Instant;

fn main() {
    use cpva::system::SystemBuilder;
    let mut last: Option<(usize, f64)> = None;
    for per_group in [2u32, 4, 8, 16, 32] {
        // two groups: n = 3 + 2 per_group coordinates
        let system = SystemBuilder::new(10.0, 1.0, 1.0e4, 20.0)
            .group(per_group, 0.05, 0.3, 2.0, 0.0)
            .group(per_group, 0.04, 0.25, 4.0, 7.0)
            .build()
            .expect("a valid layout");
        let start = Instant::now();
        let modes = cpva::modal::of(&system).expect("balanced");
        let t = start.elapsed().as_secs_f64();
        let n = system.dof();
        let growth = last.map_or(String::new(), |(m, s)| {
            format!(
                ", x{:.1} for x{:.1} coordinates",
                t / s,
                n as f64 / m as f64
            )
        });
        println!(
            "{} absorbers ({} modes, {} clusters): {:.4} s{growth}",
            system.absorbers.len(),
            modes.modes.len(),
            modes.clusters.len(),
            t
        );
        last = Some((n, t));
    }
    cyclic();
}

/// The cyclic solver ([`cpva::modal::cyclic`]) against the dense one on
/// two groups of `N_a / 2` absorbers each, `N_a = 10, 100, 1000`. Target:
/// the reduced solve well under a millisecond at 1000 absorbers (its cost
/// is the linear-time assembly plus solves of order independent of the
/// group sizes); the bench exits non-zero past one millisecond. The dense
/// solver is timed at 10 and 100 only: it grows as `n^4` here (0.34 s at
/// 64 absorbers), so 1000 absorbers would take hours; a LAPACK-grade dense
/// eigen-solver (about 3 s at 1000 on one core) is not what it is.
fn cyclic() {
    use cpva::system::SystemBuilder;
    let mut worst = 0.0f64;
    for total in [10u32, 100, 1000] {
        let system = SystemBuilder::new(10.0, 1.0, 1.0e4, 20.0)
            .group(total / 2, 0.05 * 10.0 / total as f64, 0.3, 2.0, 0.0)
            .group(total / 2, 0.04 * 10.0 / total as f64, 0.25, 4.0, 7.0)
            .build()
            .expect("a valid layout");
        let runs = 200;
        let start = Instant::now();
        for _ in 0..runs {
            std::hint::black_box(cpva::modal::cyclic::modes(&system).expect("cyclic"));
        }
        let reduced = start.elapsed().as_secs_f64() / runs as f64;
        let count = cpva::modal::cyclic::modes(&system)
            .expect("cyclic")
            .eigenvalues()
            .len();
        if total == 1000 {
            worst = reduced;
        }
        let dense = if total <= 100 {
            let start = Instant::now();
            let modes = cpva::modal::of(&system).expect("balanced");
            assert_eq!(modes.modes.len(), count, "the two solvers count alike");
            format!("{:.4} s", start.elapsed().as_secs_f64())
        } else {
            "not run (n^4)".into()
        };
        println!(
            "{total} absorbers ({count} modes): cyclic {:.2e} s, dense {dense}",
            reduced
        );
    }
    if worst > 1e-3 {
        eprintln!("the cyclic solve took {worst:.2e} s at 1000 absorbers (target: under 1e-3 s)");
        std::process::exit(1);
    }
}
