//! The command line: exit codes, determinism, and clear usage errors.

use std::process::{Command, Output};

fn cpva(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cpva"))
        .args(args)
        .env_remove("PROPTEST_CASES")
        .output()
        .expect("the cpva binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn verify_only_json_is_byte_stable_and_exits_zero() {
    let args = ["verify", "--only", "eq04", "--seed", "7", "--json"];
    let a = cpva(&args);
    let b = cpva(&args);
    assert_eq!(a.status.code(), Some(0), "{}", text(&a.stderr));
    assert_eq!(a.stdout, b.stdout);
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).expect("valid JSON");
    assert_eq!(v["schema"], "cpva-verify");
    assert_eq!(v["version"], 1);
    assert_eq!(v["seed"], 7);
    assert_eq!(v["claims"].as_array().unwrap().len(), 1);
    let claim = &v["claims"][0];
    assert_eq!(claim["id"], "eq04");
    assert_eq!(claim["verdict"], "erratum");
    assert_eq!(claim["negative_control"], "rejected");
    assert!(
        claim["erratum"]["printed"]
            .as_str()
            .unwrap()
            .contains("sum_{j=1}")
    );
    assert!(claim["worst_residual"].as_f64().unwrap() <= claim["tolerance"].as_f64().unwrap());
}

#[test]
fn verify_table_is_plain_text_when_piped() {
    let out = cpva(&["verify", "--only", "eq07", "s2-cyclic-sums", "--cases", "4"]);
    assert_eq!(out.status.code(), Some(0));
    let stdout = text(&out.stdout);
    assert!(
        !stdout.contains('\x1b'),
        "no colour codes when not a terminal"
    );
    assert!(stdout.contains("eq07"));
    assert!(stdout.contains("s2-cyclic-sums"));
    assert!(stdout.contains("holds-numerically"));
    assert!(stdout.trim_end().ends_with("ok"));
}

#[test]
fn an_unknown_id_is_a_usage_error_listing_the_valid_ids() {
    let out = cpva(&["verify", "--only", "eq99"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = text(&out.stderr);
    assert!(stderr.contains("unknown claim id 'eq99'"), "{stderr}");
    for id in cpva::proofs::ids() {
        assert!(stderr.contains(id), "valid id {id} not listed: {stderr}");
    }
    assert!(out.stdout.is_empty(), "nothing written on a usage error");
}

#[test]
fn bad_options_are_usage_errors() {
    for args in [
        vec!["verify", "--cases", "0"],
        vec!["verify", "--seed", "-3"],
        vec!["verify", "--seed", "NaN"],
        vec!["verify", "--frobnicate"],
        vec!["frobnicate"],
        vec![],
    ] {
        let out = cpva(&args);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?}: {}",
            text(&out.stderr)
        );
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

#[test]
fn help_explains_the_exit_status() {
    let out = cpva(&["verify", "--help"]);
    assert_eq!(out.status.code(), Some(0));
    let help = text(&out.stdout);
    assert!(help.contains("Exit status"));
    assert!(help.contains("--only"));
    assert!(help.contains("--json"));
}

#[test]
fn list_names_every_claim() {
    let out = cpva(&["list"]);
    assert_eq!(out.status.code(), Some(0));
    let stdout = text(&out.stdout);
    for id in cpva::proofs::ids() {
        assert!(stdout.contains(id));
    }
}

#[test]
fn derive_prints_an_exact_derivation() {
    let out = cpva(&["derive", "eq04"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("cyclic-sum rule"), "{stdout}");
    assert!(
        stdout.contains("printed form: differs on 64 of 64 instances"),
        "{stdout}"
    );
    assert!(
        stdout.contains("corrected form: identical on all 64 instances"),
        "{stdout}"
    );

    let out = cpva(&["derive", "eq23", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["schema"], "cpva-derive");
    assert_eq!(v["printed_failures"], 0);
    assert!(!v["steps"].as_array().unwrap().is_empty());

    let out = cpva(&["derive", "eq17", "--latex"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(text(&out.stdout).contains("\\begin{enumerate}"));
}

#[test]
fn derive_refuses_unknown_and_numeric_only_claims() {
    let out = cpva(&["derive", "eq99"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("unknown claim id 'eq99'"));
    let out = cpva(&["derive", "eq01"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = text(&out.stderr);
    assert!(stderr.contains("no exact derivation"), "{stderr}");
    assert!(
        stderr.contains("eq04"),
        "lists the claims that have one: {stderr}"
    );
    assert!(out.stdout.is_empty());
}
