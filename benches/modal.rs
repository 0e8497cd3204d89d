//! Cost of the modal solve as the number of absorbers grows (run with
//! `cargo bench --bench modal`).
//!
//! The solve is one real Schur decomposition of order `2n - 2` and one
//! complex SVD of that order per distinct eigenvalue, `O(n^4)` in the
//! number of coordinates `n = 3 + N_a`, less where repeated eigenvalues
//! share a cluster (a group's absorber modes: one SVD for all). Target
//! (release build): under a tenth of a second at 16 absorbers and under a
//! second at 64; measured (2 cores) 0.008 s and 0.34 s, a factor of 6 to 7
//! per doubling, between the cube and the fourth power.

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
}
