//! Cost of the modal solve as the number of absorbers grows (run with
//! `cargo bench --bench modal`).
//!
//! The dense solve is one eigen-decomposition of the real first-order
//! matrix of order `2n - 2`, `O(n^3)` in the number of coordinates
//! `n = 3 + N_a`: where the stiffness is positive definite (at low
//! enough speed) a skew-symmetric one
//! (Hessenberg reduction to a tridiagonal, divide and conquer), otherwise
//! the general one (multishift QR), with per cluster of repeated
//! eigenvalues (a group's absorber modes) one LU of order `n - 1` and a
//! block inverse iteration. First the growth on two groups of 2 to 32
//! absorbers each, then the cyclic solver against both dense routes at 10,
//! 100 and 1000 absorbers (see `cyclic` below). `cargo test --bench modal`
//! runs it in the one build profile the tests use. `-- lapack` runs only
//! the comparison with LAPACK's general eigen-solver (see [`lapack`]).

use std::time::Instant;

fn main() {
    if std::env::args().any(|a| a == "lapack") {
        lapack();
        return;
    }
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
/// two groups of `N_a / 2` absorbers each, `N_a = 10, 100, 1000`, below
/// the speed where the stiffness loses its definiteness: the dense solve by
/// its skew-symmetric route
/// ([`cpva::modal::modes`]) and by the general one
/// ([`cpva::modal::general`]). Targets: the reduced solve well under a
/// millisecond at 1000 absorbers (its cost is the linear-time assembly
/// plus solves of order independent of the group sizes), and the dense
/// one no slower than LAPACK's general eigen-solver there (about 3 s at
/// that order on one core); the bench exits non-zero past one millisecond
/// for the cyclic solve, 6 s for the skew-symmetric route or 30 s for the
/// general one, and checks that all three agree.
fn cyclic() {
    use cpva::system::SystemBuilder;
    let mut worst = 0.0f64;
    let mut dense_worst = 0.0f64;
    let mut general_worst = 0.0f64;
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
        let lin = cpva::system::Linear::of(&system);
        let start = Instant::now();
        let modes = cpva::modal::modes(&lin, system.rotor.speed).expect("balanced");
        let dense = start.elapsed().as_secs_f64();
        let start = Instant::now();
        let general = cpva::modal::general(&lin, system.rotor.speed).expect("balanced");
        let general_time = start.elapsed().as_secs_f64();
        assert_eq!(modes.modes.len(), count, "the two solvers count alike");
        let largest = modes
            .modes
            .iter()
            .map(|m| m.lambda.norm())
            .fold(0.0, f64::max);
        let mut reduced_values = cpva::modal::cyclic::modes(&system)
            .expect("cyclic")
            .eigenvalues();
        let mut apart: f64 = 0.0;
        for (m, g) in modes.modes.iter().zip(&general.modes) {
            apart = apart.max((m.lambda - g.lambda).norm() / largest);
        }
        for m in &modes.modes {
            let k = (0..reduced_values.len())
                .min_by(|&i, &j| {
                    (m.lambda - reduced_values[i])
                        .norm()
                        .total_cmp(&(m.lambda - reduced_values[j]).norm())
                })
                .expect("as many");
            apart = apart.max((m.lambda - reduced_values.swap_remove(k)).norm() / largest);
        }
        if apart > 1e-11 {
            eprintln!(
                "the solvers disagree at {total} absorbers: {apart:e} of the largest eigenvalue"
            );
            std::process::exit(1);
        }
        if total == 1000 {
            dense_worst = dense;
            general_worst = general_time;
        }
        println!(
            "{total} absorbers ({count} modes): cyclic {:.2e} s, dense {dense:.3} s (general route {general_time:.3} s), agreeing to {apart:.1e}",
            reduced
        );
    }
    if worst > 1e-3 {
        eprintln!("the cyclic solve took {worst:.2e} s at 1000 absorbers (target: under 1e-3 s)");
        std::process::exit(1);
    }
    if dense_worst > 6.0 {
        eprintln!(
            "the dense solve took {dense_worst:.1} s at 1000 absorbers (target: under 6 s, LAPACK's general solver about 3 s)"
        );
        std::process::exit(1);
    }
    if general_worst > 30.0 {
        eprintln!(
            "the dense solve's general route took {general_worst:.1} s at 1000 absorbers (target: under 30 s)"
        );
        std::process::exit(1);
    }
}

/// An unbalanced layout of `n` absorbers, every one at its own angle and
/// tuning (the `model` benchmark's).
fn unbalanced(n: usize) -> cpva::system::System {
    let mut b = cpva::system::SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0);
    for k in 0..n {
        let angle = 360.0 * k as f64 / n as f64 + 0.05 * ((k * 7919) % 13) as f64;
        let order = 2.0 + 4.0 * ((k * 104_729) % 97) as f64 / 97.0;
        b = b.absorber(0.1, 0.3, 0.3 / (order * order), angle);
    }
    b.build().expect("a valid layout")
}

/// The dense modal solve against LAPACK's general eigen-solver (`dgeev`
/// with right eigenvectors, one thread, through `scripts/lapack-eig`) on
/// the same first-order matrix ([`cpva::modal::first_order`]) at 1000
/// absorbers, the time to build the matrix (the equilibrium, the
/// linearization, the mass normalization) left out: the general route on
/// two balanced groups (target: within 1.5 times LAPACK's time), the
/// skew-symmetric route on the same (target: at or below LAPACK's time),
/// and an unbalanced layout about its relative equilibrium (every absorber
/// at its own angle and tuning; the skew-symmetric route, with the same
/// target). Each side's time is the best of two runs. The ratios are
/// printed; the bench exits non-zero past a target, and skips the
/// comparison (saying so) where python3 with numpy
/// is missing.
fn lapack() {
    use cpva::system::{Linear, SystemBuilder};
    let balanced = SystemBuilder::new(10.0, 1.0, 1.0e4, 20.0)
        .group(500, 0.0005, 0.3, 2.0, 0.0)
        .group(500, 0.0004, 0.25, 4.0, 7.0)
        .build()
        .expect("a valid layout");
    let unbalanced = unbalanced(1000);
    let general = |s: &cpva::system::System| cpva::modal::general(&Linear::of(s), s.rotor.speed);
    let skew = |s: &cpva::system::System| cpva::modal::of(s);
    let offset = |s: &cpva::system::System| cpva::modal::about_equilibrium(s, false);
    type Solve =
        dyn Fn(&cpva::system::System) -> Result<cpva::modal::Modes, cpva::modal::ModalError>;
    let cases: [(&str, &cpva::system::System, &Solve, f64); 3] = [
        (
            "general route, two balanced groups",
            &balanced,
            &general,
            1.5,
        ),
        (
            "skew-symmetric route, two balanced groups",
            &balanced,
            &skew,
            1.0,
        ),
        (
            "unbalanced layout about its equilibrium",
            &unbalanced,
            &offset,
            1.0,
        ),
    ];
    let mut failed = false;
    for (name, system, solve, target) in cases {
        let start = Instant::now();
        let (matrix, _) = cpva::modal::first_order(system).expect("a first-order form");
        let setup = start.elapsed().as_secs_f64();
        // the best of two, as for LAPACK
        let mut whole = f64::INFINITY;
        let mut modes = None;
        for _ in 0..2 {
            let start = Instant::now();
            modes = Some(solve(system).expect("modes"));
            whole = whole.min(start.elapsed().as_secs_f64());
        }
        let modes = modes.expect("solved");
        let solve = (whole - setup).max(0.0);
        let exact = modes.modes.iter().all(|m| m.lambda.re == 0.0);
        let path = std::env::temp_dir().join(format!("cpva-first-order-{}.npy", matrix.nrows()));
        write_npy(&path, &matrix).expect("the matrix written");
        let reference = std::process::Command::new("python3")
            .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/lapack-eig"))
            .arg(&path)
            .output();
        let _ = std::fs::remove_file(&path);
        print!(
            "{name}, order {} ({} modes{}): cpva {solve:.2} s (whole solve {whole:.2} s, building the matrix {setup:.2} s)",
            matrix.nrows(),
            modes.modes.len(),
            if exact { ", exactly imaginary" } else { "" }
        );
        match reference {
            Ok(out) if out.status.success() => {
                let seconds: f64 = String::from_utf8_lossy(&out.stdout)
                    .trim()
                    .parse()
                    .expect("seconds");
                let ratio = solve / seconds;
                println!(", LAPACK dgeev {seconds:.2} s: {ratio:.2}x (target {target}x)");
                if ratio > target {
                    eprintln!("{name}: {ratio:.2}x LAPACK's time, past the target {target}x");
                    failed = true;
                }
            }
            _ => println!(", LAPACK not compared (scripts/lapack-eig needs python3 with numpy)"),
        }
    }
    if failed {
        std::process::exit(1);
    }
}

/// `m` as a NumPy `.npy` file (version 1.0, little-endian `f64`, row-major).
fn write_npy(path: &std::path::Path, m: &nalgebra::DMatrix<f64>) -> std::io::Result<()> {
    let mut header = format!(
        "{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}",
        m.nrows(),
        m.ncols()
    );
    // magic (6) + version (2) + length (2) + header, padded to 64 with '\n'
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend_from_slice(&(header.len() as u16).to_le_bytes());
    bytes.extend_from_slice(header.as_bytes());
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            bytes.extend_from_slice(&m[(i, j)].to_le_bytes());
        }
    }
    std::fs::write(path, bytes)
}
