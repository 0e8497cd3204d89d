//! The model: system files, validation, and the closed-form matrices
//! against the linearized Lagrangian.

use cpva::system::lagrangian::linearize;
use cpva::system::{Linear, System, SystemBuilder};

fn four_bladed() -> System {
    SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
        .group(4, 0.5, 0.3, 3.0, 0.0)
        .group(4, 0.4, 0.25, 5.0, 45.0)
        .build()
        .unwrap()
}

fn max_abs(m: &nalgebra::DMatrix<f64>) -> f64 {
    m.iter().fold(0.0, |a, v| a.max(v.abs()))
}

#[test]
fn closed_form_matches_the_linearized_lagrangian() {
    for system in [
        four_bladed(),
        SystemBuilder::new(20.0, 1.0, 5.0e5, 10.0)
            .absorber(0.3, 0.2, 0.02, 10.0)
            .absorber(0.35, 0.21, 0.03, 140.0)
            .absorber(0.2, 0.19, 0.025, 250.0)
            .build()
            .unwrap(),
    ] {
        let lin = Linear::of(&system);
        let omega = system.rotor.speed;
        let (m, g, k) = linearize(&system);
        let scale = max_abs(&m) + max_abs(&g) + max_abs(&k);
        assert!(
            max_abs(&(&m - &lin.M)) <= 1e-12 * scale,
            "M:\n{m}\nvs\n{}",
            lin.M
        );
        assert!(
            max_abs(&(&g - &lin.G * omega)) <= 1e-12 * scale,
            "G:\n{g}\nvs\n{}",
            &lin.G * omega
        );
        assert!(
            max_abs(&(&k - lin.stiffness(omega))) <= 1e-12 * scale,
            "K:\n{k}\nvs\n{}",
            lin.stiffness(omega)
        );
    }
}

const GOOD: &str = include_str!("../examples/four-bladed-3-5.toml");

fn error_of(text: &str) -> String {
    match System::from_toml(text) {
        Ok(_) => panic!("accepted a bad file:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn every_example_loads() {
    for f in [
        "four-bladed-3-5",
        "four-bladed-4",
        "four-bladed-mistuned",
        "four-bladed-uneven",
    ] {
        let path = format!("{}/examples/{f}.toml", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap();
        let system = System::from_toml(&text).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(!system.absorbers.is_empty());
    }
    let s = System::from_toml(GOOD).unwrap();
    assert_eq!(s.absorbers.len(), 8);
    assert!((s.absorbers[0].order() - 3.0).abs() < 1e-12);
    let (ix, iy) = s.imbalance();
    assert!(
        ix.abs() < 1e-12 && iy.abs() < 1e-12,
        "evenly spaced groups are balanced"
    );
}

/// The text with the first line that starts with `from` replaced by `to`.
fn replace_line(text: &str, from: &str, to: &str) -> String {
    let mut done = false;
    let lines: Vec<&str> = text
        .lines()
        .map(|l| {
            if !done && l.starts_with(from) {
                done = true;
                to
            } else {
                l
            }
        })
        .collect();
    assert!(done, "the example lost the line {from:?}");
    lines.join("\n")
}

#[test]
fn bad_files_get_errors_that_name_the_field_and_the_rule() {
    let cases: &[(&str, &str, &str)] = &[
        (
            "mass = 50.0",
            "mass = -50.0",
            "rotor.mass: must be positive, got -50",
        ),
        (
            "inertia = 2.0",
            "inertia = nan",
            "rotor.inertia: must be a finite number, got NaN",
        ),
        (
            "speed = 30.0",
            "speed = inf",
            "rotor.speed: must be a finite number, got inf",
        ),
        (
            "count = 4",
            "count = 0",
            "groups[0].count: a group needs at least one absorber, got 0",
        ),
        (
            "pivot_radius = 0.3",
            "pivot_radius = 0.0",
            "groups[0].pivot_radius: must be positive, got 0",
        ),
        (
            "tuning_order = 3.0",
            "tuning_order = 3.0\npath_radius = 0.1",
            "groups[0]: give either path_radius or tuning_order, not both",
        ),
        (
            "tuning_order = 3.0",
            "",
            "groups[0]: needs path_radius or tuning_order",
        ),
        (
            "n = 4",
            "n = 0",
            "substructures.n: the number of substructures must be at least 1, got 0",
        ),
        (
            "speed = 30.0",
            "speed = 30.0\nspeeed = 3.0",
            "unknown field `speeed`",
        ),
        ("mass = 50.0", "", "missing field `mass`"),
        ("mass = 50.0", "mass = \"heavy\"", "invalid type"),
        (
            "speed = 30.0",
            "speed = 30.0\nbearing_damping = -2.0",
            "rotor.bearing_damping: must not be negative, got -2",
        ),
        (
            "offset_deg = 0.0",
            "offset_deg = 0.0\ndamping = nan",
            "groups[0].damping: must be a finite number, got NaN",
        ),
    ];
    for (from, to, expected) in cases {
        let bad = replace_line(GOOD, from, to);
        let e = error_of(&bad);
        assert!(
            e.contains(expected),
            "for {to:?}: expected {expected:?} in\n{e}"
        );
    }
    // the pivot clash needs the same radius too
    let bad = replace_line(
        &replace_line(GOOD, "pivot_radius = 0.25", "pivot_radius = 0.3"),
        "offset_deg = 45.0",
        "offset_deg = 90.0",
    );
    let e = error_of(&bad);
    assert!(
        e.contains("groups[1][0]: shares its pivot with groups[0][1]"),
        "{e}"
    );
}

#[test]
fn the_model_command_prints_matrices_and_json() {
    let path = format!(
        "{}/examples/four-bladed-3-5.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cpva"))
        .args(["model", &path, "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["schema"], "cpva-model");
    let m = v["M"].as_array().unwrap();
    assert_eq!(m.len(), 11);
    for i in 0..11 {
        for j in 0..11 {
            assert_eq!(m[i][j], m[j][i], "M is symmetric");
            assert_eq!(
                v["G"][i][j].as_f64().unwrap(),
                -v["G"][j][i].as_f64().unwrap(),
                "G is skew"
            );
        }
    }
    let bad = std::env::temp_dir().join("cpva-bad-model.toml");
    std::fs::write(&bad, replace_line(GOOD, "mass = 50.0", "mass = -1.0")).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cpva"))
        .args(["model", bad.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("rotor.mass: must be positive, got -1"));
    assert!(out.stdout.is_empty(), "nothing printed for a bad file");
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 256, ..Default::default() })]

    /// No file, however mangled, makes the loader panic.
    #[test]
    fn mangled_files_never_panic(cut in 0usize..2000, len in 0usize..40, insert in "[ -~\n]{0,12}") {
        let text = GOOD;
        let start = cut.min(text.len());
        let end = (start + len).min(text.len());
        if text.is_char_boundary(start) && text.is_char_boundary(end) {
            let mangled = format!("{}{}{}", &text[..start], insert, &text[end..]);
            let _ = System::from_toml(&mangled);
        }
    }
}

#[test]
fn the_free_system_conserves_energy_and_momentum() {
    use cpva::system::dynamics::{Equations, integrate, invariants};
    let system = four_bladed();
    let n = system.dof();
    let mut q0 = vec![0.0; n];
    let mut qd0 = vec![0.0; n];
    q0[0] = 1e-3;
    qd0[2] = 0.5;
    q0[3] = 0.01;
    qd0[5] = -0.2;
    let (e0, h0) = invariants(&system, &q0, &qd0);
    let period = std::f64::consts::TAU / system.rotor.speed;
    let mut last = f64::INFINITY;
    for rtol in [1e-6, 1e-9, 1e-12] {
        let (q, qd, steps) =
            integrate(&system, &q0, &qd0, 2.0 * period, rtol, Equations::Lagrange).unwrap();
        let (e, h) = invariants(&system, &q, &qd);
        let drift = ((e - e0) / e0).abs().max(((h - h0) / h0).abs());
        println!("rtol {rtol:e}: {steps} steps, relative drift {drift:e}");
        assert!(
            drift < last || drift < 1e-13,
            "drift does not shrink: {drift} after {last}"
        );
        last = drift;
    }
    assert!(last < 1e-9);
    let (q, qd, _) = integrate(
        &system,
        &q0,
        &qd0,
        2.0 * period,
        1e-12,
        Equations::WithoutVelocityTerms,
    )
    .unwrap();
    let (e, _) = invariants(&system, &q, &qd);
    assert!(
        ((e - e0) / e0).abs() > 1e-6,
        "forgetting the velocity terms must break energy conservation"
    );
}

#[test]
fn dampers_take_energy_out() {
    use cpva::system::dynamics::{Equations, integrate, invariants};
    let system = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
        .group(4, 0.5, 0.3, 3.0, 0.0)
        .damping(200.0, 0.5)
        .build()
        .unwrap();
    let n = system.dof();
    let mut q0 = vec![0.0; n];
    let mut qd0 = vec![0.0; n];
    q0[0] = 1e-3;
    q0[3] = 0.005;
    qd0[4] = 0.1;
    let (e0, _) = invariants(&system, &q0, &qd0);
    let period = std::f64::consts::TAU / system.rotor.speed;
    let (q, qd, _) = integrate(&system, &q0, &qd0, period, 1e-10, Equations::Lagrange).unwrap();
    let (e1, _) = invariants(&system, &q, &qd);
    assert!(
        e1 < e0,
        "a damped free system must lose energy: {e0} -> {e1}"
    );
}

#[test]
fn an_unbalanced_layout_has_an_offset_relative_equilibrium() {
    use cpva::system::lagrangian::relative_equilibrium;
    let path = format!(
        "{}/examples/four-bladed-uneven.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let system = System::from_toml(&std::fs::read_to_string(path).unwrap()).unwrap();
    let (q0, residual) = relative_equilibrium(&system).unwrap();
    assert!(
        residual < 1e-6,
        "generalized forces vanish there: {residual}"
    );
    // to first order the centrifugal pull of the imbalance against the net
    // stiffness k_r - Omega^2 m_tot (the absorbers' own offsets shift it a
    // little)
    let (ix, _) = system.imbalance();
    let omega2 = system.rotor.speed.powi(2);
    let estimate = omega2 * ix / (system.rotor.bearing_stiffness - omega2 * system.total_mass());
    assert!(
        (q0[0] - estimate).abs() < 0.05 * estimate.abs(),
        "{} vs {estimate}",
        q0[0]
    );
    let (q0, _) = relative_equilibrium(&four_bladed()).unwrap();
    assert!(
        q0.iter().all(|v| v.abs() < 1e-12),
        "a balanced layout rests at q = 0: {q0:?}"
    );
}
