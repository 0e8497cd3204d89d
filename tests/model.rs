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
        "four-bladed-uneven-balanced",
        "four-bladed-imperfect",
        "four-bladed-damped",
        "four-bladed-dissimilar",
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
        (
            "offset_deg = 0.0",
            "offset_deg = 0.0\ndampin = 1.0",
            "unknown field `dampin`",
        ),
        (
            "offset_deg = 0.0",
            "offset_deg = nan",
            "groups[0].offset_deg: must be a finite number, got NaN",
        ),
        (
            "offset_deg = 0.0",
            "offset_deg = inf",
            "groups[0].offset_deg: must be a finite number, got inf",
        ),
        (
            "tuning_order = 3.0",
            "tuning_order = 1e-200",
            "groups[0].tuning_order: must lie between 1e-2 and 1e3, got 1e-200",
        ),
        (
            "tuning_order = 3.0",
            "tuning_order = 1e9",
            "groups[0].tuning_order: must lie between 1e-2 and 1e3",
        ),
        (
            "tuning_order = 3.0",
            "path_radius = 1e-12",
            "groups[0].path_radius: gives the tuning order sqrt(pivot_radius / path_radius) = 5.4772255",
        ),
        (
            "tuning_order = 3.0",
            "tuning_order = -3.0",
            "groups[0].tuning_order: must be a positive finite number, got -3",
        ),
        (
            "mass = 50.0",
            "mass = 1e300",
            "rotor.mass: must lie between 1e-12 and 1e12 (SI units), got 1e300",
        ),
        (
            "count = 4",
            "count = 1001",
            "groups[0].count: brings the system to 1001 absorbers, more than the limit of 1000",
        ),
        (
            "count = 4",
            "count = 4294967295",
            "groups[0].count: brings the system to 4294967295 absorbers",
        ),
        (
            "n = 4",
            "n = 4294967295",
            "substructures.n: must be at most 1000, got 4294967295",
        ),
        (
            "radius = 1.2",
            "radius = 1e200",
            "substructures.radius: must lie between 1e-12 and 1e12",
        ),
        (
            "s = [30.0",
            "s = [1e308, 4.0, 0.0, 3.0, 2.0, 1.5, 0.0, 1.0, 0.5, 0.5, 0.0, 0.3, 0.2, 0.1, 0.0]",
            "substructures.s[0]: must lie between -1e12 and 1e12 (SI units), got 1e308",
        ),
        (
            "offset_deg = 45.0",
            "offset_deg = 1e16",
            "groups[1].offset_deg: must lie between -1e6 and 1e6 degrees, got 1e16",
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
    // single absorbers: unknown keys, angles and a clash across 0 = 360 deg
    let cases: &[(&str, &str, &str)] = &[
        (
            "angle_deg = 80.0",
            "angle_deg = 80.0\nangel_deg = 3.0",
            "unknown field `angel_deg`",
        ),
        (
            "angle_deg = 80.0",
            "angle_deg = inf",
            "absorbers[1].angle_deg: must be a finite number, got inf",
        ),
        (
            "angle_deg = 80.0",
            "angle_deg = nan",
            "absorbers[1].angle_deg: must be a finite number, got NaN",
        ),
        (
            "angle_deg = 80.0",
            "angle_deg = 360.0",
            "absorbers[1]: shares its pivot with absorbers[0]",
        ),
        (
            "angle_deg = 80.0",
            "angle_deg = -1e300",
            "absorbers[1].angle_deg: must lie between -1e6 and 1e6 degrees, got -1e300",
        ),
        (
            "angle_deg = 80.0",
            "angle_deg = -1e-12",
            "absorbers[1]: shares its pivot with absorbers[0]",
        ),
    ];
    for (from, to, expected) in cases {
        let bad = replace_line(UNEVEN, from, to);
        let e = error_of(&bad);
        assert!(
            e.contains(expected),
            "for {to:?}: expected {expected:?} in\n{e}"
        );
    }
    // more harmonics than the limit
    let mut long = String::from(
        "[rotor]\nmass = 1.0\ninertia = 1.0\nbearing_stiffness = 1.0\nspeed = 1.0\n[substructures]\nn = 3\nradius = 1.0\n",
    );
    let zeros = vec!["0.0"; cpva::system::layout::MAX_HARMONIC + 2].join(", ");
    for key in ["p", "q", "s", "t"] {
        long.push_str(&format!("{key} = [{zeros}]\n"));
    }
    let e = error_of(&long);
    assert!(
        e.starts_with("substructures.p: holds orders 0 to 201"),
        "{e}"
    );
    // more single absorbers than the limit: refused by count, before any
    // of them is checked against the others
    let mut many =
        String::from("[rotor]\nmass = 1.0\ninertia = 1.0\nbearing_stiffness = 1.0\nspeed = 1.0\n");
    for k in 0..=cpva::system::layout::MAX_ABSORBERS {
        many.push_str(&format!(
            "[[absorbers]]\nmass = 0.1\npivot_radius = 0.3\ntuning_order = 2.0\nangle_deg = {}\n",
            k as f64 * 0.3
        ));
    }
    let e = error_of(&many);
    assert!(e.starts_with("absorbers: 1001 single absorbers"), "{e}");
}

#[test]
fn dissimilar_substructures_are_read_checked_and_summed_at_their_poses() {
    let dissimilar = include_str!("../examples/four-bladed-dissimilar.toml");
    let system = System::from_toml(dissimilar).unwrap();
    let subs = system.substructures.as_ref().unwrap();
    assert_eq!(subs.deviations.len(), 2);
    let pose = subs.pose(3);
    assert!((pose.place - subs.psi(3)).abs() < 1e-15 && pose.amplitude == 1.0);
    assert!((pose.azimuth - (subs.psi(3) - 1f64.to_radians())).abs() < 1e-15);
    // the ideal rotor keeps the force at the orders jN -+ 1 only, here the
    // odd ones; the two blades leak the even ones, at order 4 the
    // tangential S_4 = 2, T_4 = 1.5 of one blade times about its deviation
    // (3 % in load, 4 x 1 deg = 0.07 rad in phase); blades 1 and 3 sit on
    // the e1 axis, so their tangential loads push along e2
    let ideal = ideal_subs(subs).net_loads(0.0).unwrap();
    let real = subs.net_loads(0.0).unwrap();
    assert!(ideal.fy.amplitude(5) > 1.0 && ideal.fy.amplitude(4) < 1e-9);
    let leak = real.fy.amplitude(4);
    assert!(leak > 0.01 && leak < 0.5, "order 4 leaks {leak}");
    // with no deviation the general sum gives the ideal one
    let mut none = subs.clone();
    none.deviations = vec![cpva::system::Deviation {
        k: 2,
        amplitude: 1.0,
        lag_deg: 0.0,
        offset_deg: 0.0,
    }];
    let same = none.net_loads(0.0).unwrap();
    for n in 0..=ideal.fx.max_order() {
        assert!((same.fx.amplitude(n) - ideal.fx.amplitude(n)).abs() < 1e-9);
        assert!((same.torque.amplitude(n) - ideal.torque.amplitude(n)).abs() < 1e-9);
    }
    // an ideal file writes no deviations
    let json = serde_json::to_string(&ideal_subs(subs)).unwrap();
    assert!(!json.contains("deviations"), "{json}");
    // bad deviations: the field and the rule named
    let cases: &[(&str, &str)] = &[
        (
            "k = 0",
            "substructures.deviations[0].k: names substructure 1 to N = 4, got 0",
        ),
        (
            "k = 5",
            "substructures.deviations[0].k: names substructure 1 to N = 4, got 5",
        ),
        (
            "k = 1\namplitude = -0.1",
            "substructures.deviations[0].amplitude: the factor on the loads must lie between 0 and 1000, got -0.1",
        ),
        (
            "k = 1\namplitude = 1e300",
            "substructures.deviations[0].amplitude: the factor on the loads must lie between 0 and 1000, got 1e300",
        ),
        (
            "k = 1\nlag_deg = nan",
            "substructures.deviations[0].lag_deg: must be finite, between -360 and 360 degrees, got NaN",
        ),
        (
            "k = 1\noffset_deg = 45.0",
            "substructures.deviations[0].offset_deg: must be less than half a spacing (180 / N = 45 degrees)",
        ),
        ("k = 1\nlag = 3.0", "unknown field `lag`"),
        ("amplitude = 1.1", "missing field `k`"),
    ];
    let base = dissimilar.split("# how blades depart").next().unwrap();
    for (entry, expected) in cases {
        let text = format!("{base}[[substructures.deviations]]\n{entry}\n");
        let e = error_of(&text);
        assert!(
            e.contains(expected),
            "for {entry:?}: expected {expected:?} in\n{e}"
        );
    }
    let twice = format!(
        "{base}[[substructures.deviations]]\nk = 2\n[[substructures.deviations]]\nk = 2\nlag_deg = 1.0\n"
    );
    let e = error_of(&twice);
    assert!(
        e.contains(
            "substructures.deviations[1].k: substructure 2 already has a deviation (entry 0)"
        ),
        "{e}"
    );
}

fn ideal_subs(s: &cpva::system::Substructures) -> cpva::system::Substructures {
    let mut s = s.clone();
    s.deviations.clear();
    s
}

#[test]
fn the_pivot_check_finds_every_clash_the_pairwise_check_finds() {
    // the sorted scan against the plain pairwise comparison, on layouts
    // with many near and exact coincidences (and the 0 = 2 pi seam)
    use proptest::strategy::{Strategy, ValueTree};
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let layout = proptest::collection::vec((0u32..6, 0u32..3), 1..40);
    for _ in 0..2000 {
        let spots = layout.new_tree(&mut runner).unwrap().current();
        let mut text = String::from(
            "[rotor]\nmass = 1.0\ninertia = 1.0\nbearing_stiffness = 1.0\nspeed = 1.0\n",
        );
        let angle =
            |a: u32| -> f64 { [0.0, 1e-12, 359.9999999999, 90.0, 90.0 + 1e-6, 180.0][a as usize] };
        let radius = |r: u32| -> f64 { [0.3, 0.3 + 1e-12, 0.31][r as usize] };
        for &(a, r) in &spots {
            text.push_str(&format!(
                "[[absorbers]]\nmass = 0.1\npivot_radius = {}\ntuning_order = 2.0\nangle_deg = {}\n",
                radius(r),
                angle(a)
            ));
        }
        let mut expected: Option<(usize, usize)> = None;
        'pairs: for i in 0..spots.len() {
            for j in 0..i {
                let (ai, aj) = (
                    angle(spots[i].0).to_radians(),
                    angle(spots[j].0).to_radians(),
                );
                let d = (ai.rem_euclid(std::f64::consts::TAU)
                    - aj.rem_euclid(std::f64::consts::TAU))
                .rem_euclid(std::f64::consts::TAU);
                let (ri, rj) = (radius(spots[i].1), radius(spots[j].1));
                if d.min(std::f64::consts::TAU - d) < 1e-9 && (ri - rj).abs() <= 1e-9 * ri.max(rj) {
                    expected = Some((i, j));
                    break 'pairs;
                }
            }
        }
        match (System::from_toml(&text), expected) {
            (Ok(_), None) => {}
            (Err(e), Some((i, j))) => {
                let want = format!("absorbers[{i}]: shares its pivot with absorbers[{j}]");
                assert!(e.to_string().starts_with(&want), "{e} vs {want}");
            }
            (got, want) => panic!("{:?} vs expected clash {want:?} for {spots:?}", got.err()),
        }
    }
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

#[test]
fn the_model_command_shows_the_force_vector_at_the_orders_of_section_2() {
    let path = format!(
        "{}/examples/four-bladed-3-5.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let run = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_cpva"))
            .args(args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0));
        String::from_utf8(out.stdout).unwrap()
    };
    let v: serde_json::Value = serde_json::from_str(&run(&["model", &path, "--json"])).unwrap();
    let orders = v["force_vector"].as_array().expect("a force vector");
    let system = System::from_toml(GOOD).unwrap();
    let s = system.substructures.as_ref().unwrap();
    assert_eq!(orders.len(), s.truncation() + 2, "orders 0..=I+1");
    // N = 4: the force only at orders jN -+ 1 (order 1 included: j = 0),
    // the torque only at multiples of N, and something at each of those
    // orders for this file's loads
    let size =
        |pair: &serde_json::Value| pair[0].as_f64().unwrap().hypot(pair[1].as_f64().unwrap());
    let scale = s.force_scale() * (1.0 + s.radius);
    let floor = 1e-9 * scale;
    for o in orders {
        let n = o["order"].as_u64().unwrap();
        let force = size(&o["fx"]).max(size(&o["fy"]));
        let torque = size(&o["torque"]);
        if force > floor {
            assert!(n % 4 == 1 || n % 4 == 3, "F at order {n}: {force}");
        }
        if torque > floor {
            assert!(n % 4 == 0, "T at order {n}: {torque}");
        }
    }
    // order 1 carries the first load harmonic (the j = 0 term that the
    // printed Eq. (4) leaves out), order 0 of T is N L S_0
    assert!(size(&orders[1]["fx"]) > floor);
    let t0 = orders[0]["torque"][0].as_f64().unwrap();
    let expected = -f64::from(s.n) * s.radius * s.s[0];
    assert!((t0 - expected).abs() <= 1e-12 * scale, "{t0} vs {expected}");
    let text = run(&["model", &path]);
    assert!(
        text.contains("F = (F_x, F_y, T, 0, ..., 0), Eq. (10)"),
        "{text}"
    );
    let no_loads = run(&[
        "model",
        &format!(
            "{}/examples/four-bladed-uneven.toml",
            env!("CARGO_MANIFEST_DIR")
        ),
    ]);
    assert!(no_loads.contains("F = 0: the file has no [substructures]"));
}

/// Pieces of a system file for the fuzzer to drop anywhere: keys, values
/// at and past every limit, headers, and bits of syntax.
const SNIPPETS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "-1",
    "0",
    "0.0",
    "1e-200",
    "1e300",
    "1e13",
    "1e-13",
    "5000",
    "1001",
    "4294967295",
    "\"x\"",
    "true",
    "[1, 2]",
    "=",
    "[",
    "]",
    "[[",
    "]]",
    ".",
    ",",
    "\n",
    "#",
    "[rotor]",
    "[[groups]]",
    "[[absorbers]]",
    "[substructures]",
    "count = ",
    "mass = ",
    "tuning_order = ",
    "path_radius = ",
    "pivot_radius = ",
    "offset_deg = ",
    "angle_deg = ",
    "damping = ",
    "bearing_damping = ",
    "speed = ",
    "n = ",
    "radius = ",
    "p = [1.0]",
    "q = [0.0]",
    "frobnicate = 1",
    "\u{e9}",
    "\t",
    " ",
];

/// The outcome a mangled file may have: a system whose matrices are all
/// finite, or an error that names its field (a path into the file) or, for
/// a syntax error, its line.
fn check_outcome(text: &str) -> Result<(), String> {
    match System::from_toml(text) {
        Ok(system) => {
            if system.absorbers.len() as u64 > cpva::system::layout::MAX_ABSORBERS {
                return Err(format!("{} absorbers accepted", system.absorbers.len()));
            }
            if let Some(s) = &system.substructures
                && s.net_loads(0.0).is_err()
            {
                return Err(format!("accepted, but its loads cannot be summed:\n{text}"));
            }
            let lin = cpva::system::Linear::of(&system);
            for (name, m) in [
                ("M", &lin.M),
                ("G", &lin.G),
                ("K_b", &lin.K_b),
                ("K_Omega", &lin.K_Omega),
            ] {
                if m.iter().any(|v| !v.is_finite()) {
                    return Err(format!("accepted, but {name} is not finite:\n{text}"));
                }
            }
            Ok(())
        }
        Err(cpva::system::ModelError::Field { field, rule }) => {
            let named = !field.is_empty()
                && field
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_.[]".contains(c));
            if named && !rule.is_empty() {
                Ok(())
            } else {
                Err(format!("error without a field: {field:?}: {rule:?}"))
            }
        }
        Err(cpva::system::ModelError::Syntax(message)) => {
            if message.contains("line") {
                Ok(())
            } else {
                Err(format!("syntax error without a line: {message}"))
            }
        }
    }
}

/// `text` with `edits` applied: each deletes up to `len` bytes at a
/// position anywhere in the file (taken as a fraction of its length) and
/// inserts a snippet there.
fn mangle(text: &str, edits: &[(f64, usize, usize, String)]) -> String {
    let mut t = text.to_string();
    for (at, len, snippet, noise) in edits {
        let mut start = ((t.len() as f64) * at) as usize;
        while !t.is_char_boundary(start) {
            start -= 1;
        }
        let mut end = (start + len).min(t.len());
        while !t.is_char_boundary(end) {
            end += 1;
        }
        let piece = if *snippet < SNIPPETS.len() {
            SNIPPETS[*snippet].to_string()
        } else {
            noise.clone()
        };
        t.replace_range(start..end, &piece);
    }
    t
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 10_000, ..Default::default() })]

    /// No file, however mangled (one to four edits anywhere), makes the
    /// loader panic, is accepted with a meaningless model, or is refused
    /// without naming where.
    #[test]
    fn mangled_files_are_accepted_whole_or_refused_by_name(
        which in 0usize..3,
        edits in proptest::collection::vec(
            (0.0f64..1.0, 0usize..24, 0usize..(SNIPPETS.len() + 8), "[ -~\n]{0,10}"),
            1..=4,
        ),
    ) {
        let base = [GOOD, UNEVEN, MISTUNED][which];
        let mangled = mangle(base, &edits);
        if let Err(e) = check_outcome(&mangled) {
            return Err(proptest::test_runner::TestCaseError::fail(e));
        }
    }
}

const UNEVEN: &str = include_str!("../examples/four-bladed-uneven.toml");
const MISTUNED: &str = include_str!("../examples/four-bladed-mistuned.toml");

#[test]
fn the_fuzzer_reaches_every_kind_of_outcome() {
    // a fuzzer whose edits were all swallowed would prove nothing: the
    // same mangler makes accepted files, field errors and syntax errors
    let accepted = mangle(GOOD, &[(0.0, 0, SNIPPETS.len() + 1, "# x\n".into())]);
    assert!(System::from_toml(&accepted).is_ok());
    let at = (GOOD.find("30.0").unwrap() as f64 + 0.5) / GOOD.len() as f64;
    let field = mangle(GOOD, &[(at, 4, 0, String::new())]);
    assert!(
        matches!(
            System::from_toml(&field),
            Err(cpva::system::ModelError::Field { .. })
        ),
        "{field}"
    );
    let syntax = mangle(GOOD, &[(0.0, 0, 16, String::new())]);
    assert!(matches!(
        System::from_toml(&syntax),
        Err(cpva::system::ModelError::Syntax(_))
    ));
    // and the outcome check itself rejects what it must
    assert!(check_outcome(&format!("{GOOD}\n")).is_ok());
}

#[test]
fn the_free_system_conserves_energy_and_momentum() {
    use cpva::system::dynamics::{self, integrate, integrate_law, invariants, lagrange_parts};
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
        let (q, qd, steps) = integrate(&system, &q0, &qd0, 2.0 * period, rtol).unwrap();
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
    // the velocity term L_{q'q} q' of d/dt L_{q'} forgotten
    let without_velocity_terms = |q: &[f64], qd: &[f64]| {
        let parts = lagrange_parts(&system, q, qd);
        parts.solve(&parts.forces)
    };
    let (q, qd, _) = integrate_law(
        &without_velocity_terms,
        &q0,
        &qd0,
        2.0 * period,
        1e-12,
        dynamics::MAX_STEPS,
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
    use cpva::system::dynamics::{integrate, invariants};
    let build = |bearing: f64, path: f64| {
        SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
            .group(4, 0.5, 0.3, 3.0, 0.0)
            .damping(bearing, path)
            .build()
            .unwrap()
    };
    let loss = |system: &System| {
        let n = system.dof();
        let mut q0 = vec![0.0; n];
        let mut qd0 = vec![0.0; n];
        q0[0] = 1e-3;
        q0[3] = 0.005;
        qd0[4] = 0.1;
        let (e0, _) = invariants(system, &q0, &qd0);
        let period = std::f64::consts::TAU / system.rotor.speed;
        let (q, qd, _) = integrate(system, &q0, &qd0, period, 1e-10).unwrap();
        let (e1, _) = invariants(system, &q, &qd);
        (e0 - e1) / e0
    };
    // without dampers the same run keeps its energy to the integrator's
    // accuracy; each damper alone takes out far more than that
    let undamped = loss(&build(0.0, 0.0));
    assert!(
        undamped.abs() < 1e-9,
        "undamped: relative change {undamped:e}"
    );
    for (bearing, path) in [(200.0, 0.0), (0.0, 0.5), (200.0, 0.5)] {
        let l = loss(&build(bearing, path));
        assert!(
            l > 1e-6 && l > 1e3 * undamped.abs(),
            "bearing {bearing}, path {path}: a damped free system must lose energy, lost {l:e}"
        );
    }
    // more damping, more loss
    assert!(loss(&build(400.0, 1.0)) > loss(&build(200.0, 0.5)));
}

#[test]
fn lagranges_equations_body_by_body_equal_the_whole_lagrangians_derivatives() {
    use cpva::system::dynamics::{damping_forces, lagrange_parts};
    use cpva::system::lagrangian::{HyperDual, hessian, lagrangian};
    // an uneven layout with dampers, at a state where every coordinate and
    // rate is non-zero
    let text = UNEVEN.replace("[rotor]", "[rotor]\nbearing_damping = 150.0");
    let system = System::from_toml(&text).unwrap();
    let n = system.dof();
    let q: Vec<f64> = (0..n)
        .map(|k| 1e-3 * (1.0 + k as f64) * (-1f64).powi(k as i32))
        .collect();
    let qd: Vec<f64> = (0..n).map(|k| 0.3 - 0.07 * k as f64).collect();
    let parts = lagrange_parts(&system, &q, &qd);
    // the reference: the whole Lagrangian, entry by entry
    let h = hessian(&system, &q, &qd);
    let constant = |v: &[f64]| {
        v.iter()
            .map(|&x| HyperDual::constant(x))
            .collect::<Vec<_>>()
    };
    let damping = damping_forces(&system, &constant(&q), &constant(&qd));
    let close = |a: f64, b: f64, what: &str| {
        let scale = a.abs().max(b.abs()).max(1.0);
        assert!((a - b).abs() <= 1e-13 * scale, "{what}: {a} vs {b}");
    };
    for a in 0..n {
        let seeded: Vec<HyperDual> = (0..n)
            .map(|k| HyperDual {
                b: if k == a { 1.0 } else { 0.0 },
                ..HyperDual::constant(q[k])
            })
            .collect();
        let l_q = lagrangian(&system, &seeded, &constant(&qd)).b;
        close(parts.forces[a], l_q + damping[a].a, &format!("forces[{a}]"));
        let velocity: f64 = (0..n).map(|b| h[(n + a, b)] * qd[b]).sum();
        close(
            parts.velocity_terms[a],
            velocity,
            &format!("velocity_terms[{a}]"),
        );
        for b in 0..n {
            close(
                parts.mass[(a, b)],
                h[(n + a, n + b)],
                &format!("mass[({a}, {b})]"),
            );
        }
    }
    // the absorbers meet through the rotor only: the mass matrix is an arrow
    assert_eq!(parts.mass[(3, 4)], 0.0);
    assert!(parts.mass[(0, 3)].abs() > 0.0 && parts.mass[(2, 4)].abs() > 0.0);
}

#[test]
fn the_rest_hessian_is_the_q_block_of_the_full_hessian() {
    use cpva::system::lagrangian::{hessian, relative_equilibrium, rest_hessian};
    let system = System::from_toml(UNEVEN).unwrap();
    let n = system.dof();
    let (q0, _) = relative_equilibrium(&system).unwrap();
    for q in [vec![0.0; n], q0] {
        let full = hessian(&system, &q, &vec![0.0; n]);
        let sparse = rest_hessian(&system, &q);
        let scale = full.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..n {
            for j in 0..n {
                assert!(
                    (full[(i, j)] - sparse[(i, j)]).abs() <= 1e-12 * scale,
                    "({i}, {j}): {} vs {}",
                    full[(i, j)],
                    sparse[(i, j)]
                );
            }
        }
        // and the arcs really are coupled through the rotor's translation
        // (absorber 1 sits at 0 deg, absorber 2 at 80 deg)
        assert!(full[(1, 3)].abs() > 0.0 && full[(0, 4)].abs() > 0.0);
    }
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

/// The largest entry-wise difference of each of `M`, `Omega G`, `K`
/// between the closed form about `q0` and the automatic linearization
/// there, over that matrix's own largest entry (so that the bearing's
/// stiffness does not hide the mass matrix's offset terms).
fn offset_mismatch(system: &System, q0: &[f64]) -> f64 {
    use cpva::system::lagrangian::linearize_at;
    let lin = Linear::at(system, q0);
    let omega = system.rotor.speed;
    let (m, g, k) = linearize_at(system, q0);
    [
        max_abs(&(&m - &lin.M)) / max_abs(&m),
        max_abs(&(&g - &lin.G * omega)) / max_abs(&g).max(f64::MIN_POSITIVE),
        max_abs(&(&k - lin.stiffness(omega))) / max_abs(&k),
    ]
    .into_iter()
    .fold(0.0, f64::max)
}

#[test]
fn closed_form_about_an_offset_rest_matches_the_linearized_lagrangian() {
    use cpva::system::lagrangian::{relative_equilibrium, rest_forces};
    let uneven = System::from_toml(UNEVEN).unwrap();
    let n = uneven.dof();
    let (q0, _) = relative_equilibrium(&uneven).unwrap();
    assert!(q0[0].abs() > 1e-6, "the uneven layout is offset: {q0:?}");
    // at the equilibrium, and at a rest configuration far from it (arcs
    // swung by up to about a radian of their paths, the centre moved by a
    // tenth of the arm), where every offset term is far above round-off
    let far: Vec<f64> = (0..n)
        .map(|k| match k {
            0 => 0.03,
            1 => -0.02,
            2 => 0.0,
            _ => 0.01 * (k as f64 * 1.7).sin() * 4.0,
        })
        .collect();
    for q in [q0.clone(), far.clone()] {
        let mismatch = offset_mismatch(&uneven, &q);
        assert!(mismatch <= 1e-12, "{mismatch:e} at {q:?}");
        // and the closed-form forces are the automatic ones
        let closed = cpva::system::linear::rest_forces(&uneven, &q);
        let auto = rest_forces(&uneven, &q);
        let scale = auto.iter().fold(1.0f64, |a, v| a.max(v.abs()));
        for (a, b) in closed.iter().zip(&auto) {
            assert!((a - b).abs() <= 1e-12 * scale, "{a} vs {b}");
        }
    }
    // the offset terms are not small: the expansion about q = 0 is wrong
    // about the far configuration by far more than round-off
    let about_zero = Linear::of(&uneven);
    let about_far = Linear::at(&uneven, &far);
    let omega = uneven.rotor.speed;
    let moved = max_abs(&(about_zero.stiffness(omega) - about_far.stiffness(omega)))
        / max_abs(&about_far.stiffness(omega));
    assert!(moved > 1e-4, "{moved:e}");
    // at q = 0 the closed form about q0 is the expansion of Eq. (8)
    assert_eq!(Linear::at(&uneven, &vec![0.0; n]), about_zero);
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 24, ..Default::default() })]
    /// On random layouts (balanced or not), about their relative
    /// equilibrium: the closed form is the automatic linearization, and
    /// the rigid-body rotation turns the offset centre with the rotor,
    /// `K (z x c0, 1, 0) = 0`.
    #[test]
    fn the_closed_form_holds_about_any_relative_equilibrium(
        system in cpva::system::strategy::arb_system(),
    ) {
        use cpva::system::lagrangian::relative_equilibrium;
        // far from any equilibrium too: the centre moved by a tenth of the
        // largest arm, each arc swung by a fifth of its path radius
        let arm = system.absorbers.iter().map(|a| a.arm()).fold(0.0, f64::max);
        let mut far = vec![0.0; system.dof()];
        far[0] = 0.1 * arm;
        far[1] = -0.05 * arm;
        for (k, a) in system.absorbers.iter().enumerate() {
            far[3 + k] = 0.2 * a.path_radius * if k % 2 == 0 { 1.0 } else { -1.0 };
        }
        let mismatch = offset_mismatch(&system, &far);
        proptest::prop_assert!(mismatch <= 1e-11, "far: {mismatch:e}");
        if let Ok((q0, _)) = relative_equilibrium(&system) {
            let mismatch = offset_mismatch(&system, &q0);
            proptest::prop_assert!(mismatch <= 1e-11, "{mismatch:e}");
            let lin = Linear::at(&system, &q0);
            let k = lin.stiffness(system.rotor.speed);
            let mut v = nalgebra::DVector::zeros(system.dof());
            v[0] = -q0[1];
            v[1] = q0[0];
            v[2] = 1.0;
            let kv = (&k * &v).amax();
            proptest::prop_assert!(kv <= 1e-9 * max_abs(&k), "{kv:e}");
        }
    }
}

#[test]
fn the_relative_equilibrium_costs_linear_time_per_step() {
    // not a timing: the Newton matrix is assembled from the closed-form
    // arrow, so a thousand absorbers converge as a handful do
    use cpva::system::lagrangian::relative_equilibrium;
    let mut b = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0);
    for k in 0..1000 {
        let angle = 0.36 * k as f64 + 0.05 * ((k * 7919) % 13) as f64;
        let order = 2.0 + 4.0 * ((k * 104_729) % 97) as f64 / 97.0;
        b = b.absorber(0.01, 0.3, 0.3 / (order * order), angle);
    }
    let system = b.build().unwrap();
    let (q0, residual) = relative_equilibrium(&system).unwrap();
    let forces = cpva::system::linear::rest_forces(&system, &q0);
    assert!(forces.iter().all(|f| f.abs() <= 1e-6), "{residual:e}");
}

#[test]
fn weighted_net_loads_sum_each_substructure_by_its_weight_and_refuse_bad_weights() {
    use cpva::system::Substructures;
    let loads = Substructures {
        n: 3,
        radius: 0.5,
        p: vec![0.4, 1.0, -0.3],
        q: vec![0.0, 0.2, 0.5],
        s: vec![0.1, -0.6, 0.2],
        t: vec![0.0, 0.3, -0.1],
        deviations: Vec::new(),
    };
    // all ones: the identical rotor, bit for bit
    let ones = loads.net_loads_weighted(0.3, &[1.0; 3]).unwrap();
    let plain = loads.net_loads(0.3).unwrap();
    assert_eq!(ones.fx.interleaved(), plain.fx.interleaved());
    // one substructure alone (the others weighted 0) against the rotor with
    // all three: the three single sums add up to the whole
    let single = |k: usize| {
        let mut w = [0.0; 3];
        w[k] = 1.0;
        loads.net_loads_weighted(0.3, &w).unwrap().fy.interleaved()
    };
    let total = plain.fy.interleaved();
    for (i, t) in total.iter().enumerate() {
        let sum = single(0)[i] + single(1)[i] + single(2)[i];
        assert!((sum - t).abs() < 1e-12, "component {i}: {sum} vs {t}");
    }
    // substructure 1 doubled is the identical rotor plus substructure 1
    let doubled = loads.net_loads_weighted(0.3, &[2.0, 1.0, 1.0]).unwrap();
    for (i, d) in doubled.fy.interleaved().iter().enumerate() {
        assert!((d - total[i] - single(0)[i]).abs() < 1e-12);
    }
    let e = loads.net_loads_weighted(0.3, &[1.0; 2]).unwrap_err();
    assert!(
        e.contains("weights") && e.contains("one per substructure"),
        "{e}"
    );
    let e = loads
        .net_loads_weighted(0.3, &[1.0, f64::NAN, 1.0])
        .unwrap_err();
    assert!(e.contains("weights[1]") && e.contains("finite"), "{e}");
}

/// x-dissimilar-loads' default cases reach the patterns its rule treats
/// apart: the ideal rotor (the rule reduces to the lemma), one heavier
/// blade alone (a flat transform), a missing blade, a lag alone, an offset
/// alone, and the rotors of one and two blades.
#[test]
fn the_dissimilar_loads_cases_reach_the_special_patterns() {
    use cpva::claim::RunConfig;
    use cpva::claim::runner::draw_cases;
    let cases = draw_cases(
        &cpva::proofs::beyond::dissimilar_loads::CLAIM,
        &RunConfig::default(),
    );
    let any =
        |f: &dyn Fn(&cpva::proofs::beyond::dissimilar_loads::Case) -> bool| cases.iter().any(f);
    assert!(any(&|c| c.loads.deviations.is_empty()), "an ideal rotor");
    assert!(
        any(&|c| c.loads.deviations.len() == 1
            && c.loads.deviations[0].amplitude > 1.0
            && c.loads.deviations[0].lag_deg == 0.0
            && c.loads.deviations[0].offset_deg == 0.0),
        "one heavier blade alone"
    );
    assert!(
        any(&|c| c.loads.deviations.iter().any(|d| d.amplitude == 0.0)),
        "a missing blade"
    );
    assert!(
        any(&|c| c
            .loads
            .deviations
            .iter()
            .any(|d| d.lag_deg != 0.0 && d.offset_deg == 0.0 && d.amplitude == 1.0)),
        "a lag alone"
    );
    assert!(
        any(&|c| c
            .loads
            .deviations
            .iter()
            .any(|d| d.offset_deg != 0.0 && d.lag_deg == 0.0 && d.amplitude == 1.0)),
        "an offset alone"
    );
    assert!(
        any(&|c| c.loads.n == 1 && !c.loads.deviations.is_empty()),
        "N = 1"
    );
    assert!(
        any(&|c| c.loads.n == 2 && !c.loads.deviations.is_empty()),
        "N = 2"
    );
}
