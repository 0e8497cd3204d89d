//! What `cpva verify` costs, claim by claim (run with `cargo bench --bench
//! verify`, the release profile; `cargo test --bench verify` runs it in the
//! build the tests use).
//!
//! First the whole catalogue as a fresh `cpva verify` runs it, in
//! parallel on every core; then every claim alone on one thread at the
//! default seed and cases, each in a process of its own (an exact check is
//! computed once per process), slowest first, with the running share of
//! the total, so that the claims worth making cheaper are known. Target: the whole run
//! within 10 s wall on two cores in release; the bench exits non-zero past
//! it there (in the test build, whose crate is less optimized, past 30 s).

use cpva::claim::RunConfig;
use std::time::Instant;

/// One claim alone, in a process of its own (so that no exact check is
/// already kept from an earlier run): its time in seconds on stdout.
fn one(id: &str) {
    let claims = cpva::proofs::catalogue();
    let claim = claims
        .iter()
        .find(|c| c.meta().id == id)
        .unwrap_or_else(|| panic!("no claim {id}"));
    let start = Instant::now();
    std::hint::black_box(claim.run(&RunConfig::default()));
    println!("{}", start.elapsed().as_secs_f64());
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--one") {
        return one(&args[i + 1]);
    }
    let claims = cpva::proofs::catalogue();
    let config = RunConfig::default();
    // the whole catalogue first, as a fresh `cpva verify` runs it: no exact
    // check computed yet (the framework keeps each once computed)
    let start = Instant::now();
    let reports = cpva::claim::runner::run_all(&claims, &config, &|_| {});
    let wall = start.elapsed().as_secs_f64();
    let workers = std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get);
    assert!(reports.iter().all(|r| r.ok()), "every claim ok");
    // then each claim alone, each in a process of its own
    let exe = std::env::current_exe().expect("the bench's own path");
    let mut times: Vec<(f64, &str)> = claims
        .iter()
        .map(|c| {
            let id = c.meta().id;
            let out = std::process::Command::new(&exe)
                .args(["--one", id])
                .output()
                .expect("the bench runs itself");
            let t: f64 = String::from_utf8_lossy(&out.stdout)
                .trim()
                .parse()
                .unwrap_or_else(|_| panic!("{id}: no time reported"));
            (t, id)
        })
        .collect();
    times.sort_by(|a, b| b.0.total_cmp(&a.0));
    let total: f64 = times.iter().map(|t| t.0).sum();
    let mut running = 0.0;
    println!(
        "{} claims, one thread each: {total:.1} s in all",
        claims.len()
    );
    for (t, id) in &times {
        running += t;
        if running - t > 0.9 * total {
            break;
        }
        println!(
            "{t:7.2} s  {id:<24} ({:.0} % of the total so far)",
            100.0 * running / total
        );
    }
    let limit = if cfg!(debug_assertions) { 30.0 } else { 10.0 };
    println!("the whole catalogue on {workers} workers: {wall:.1} s wall (target {limit} s)");
    if wall > limit {
        eprintln!("cpva verify took {wall:.1} s, past the target of {limit} s");
        std::process::exit(1);
    }
}
