//! The coverage map against the catalogue, both ways: every claim checks
//! an item of the paper, every item's claims exist, every numbered equation
//! is on the map, and every status label agrees with the verdicts in both
//! directions.

use cpva::claim::{RunConfig, Verdict};
use cpva::proofs::coverage::{Kind, Status, map};
use std::collections::{BTreeMap, BTreeSet};

/// The numbered equations of the paper.
const EQUATIONS: std::ops::RangeInclusive<u32> = 1..=23;

#[test]
fn the_map_parses_and_its_keys_are_unique() {
    let items = map().unwrap_or_else(|e| panic!("{e}"));
    let mut seen = BTreeSet::new();
    for i in &items {
        assert!(seen.insert(i.key.clone()), "{} is listed twice", i.key);
        assert!(
            !i.what.is_empty() && i.section.starts_with('§'),
            "{}",
            i.key
        );
        if i.kind == Kind::Equation {
            assert!(i.key.starts_with("eq"), "{}", i.key);
        }
    }
}

#[test]
fn every_numbered_equation_is_on_the_map() {
    let items = map().unwrap();
    for n in EQUATIONS {
        let key = format!("eq{n:02}");
        assert!(
            items
                .iter()
                .any(|i| i.kind == Kind::Equation && i.key.starts_with(&key)),
            "Eq. ({n}) is not on the coverage map"
        );
    }
}

#[test]
fn every_claim_checks_an_item_and_every_item_names_real_claims() {
    let items = map().unwrap();
    let ids: BTreeSet<&str> = cpva::proofs::ids().into_iter().collect();
    let mapped: BTreeSet<&str> = items
        .iter()
        .flat_map(|i| i.claims.iter().chain(&i.partly).map(String::as_str))
        .collect();
    for id in &ids {
        assert!(
            mapped.contains(id),
            "claim {id} checks no item of the coverage map"
        );
    }
    for i in &items {
        for c in i.claims.iter().chain(&i.partly) {
            assert!(
                ids.contains(c.as_str()),
                "item {} names {c}, which is not a claim",
                i.key
            );
        }
    }
}

#[test]
fn status_labels_agree_with_the_verdicts_both_ways() {
    let claims = cpva::proofs::catalogue();
    let config = RunConfig::new(0x5eed_2013, 16);
    let reports = cpva::claim::run_all(&claims, &config, &|_| {});
    let verdict: BTreeMap<&str, Verdict> = reports.iter().map(|r| (r.id, r.verdict)).collect();
    for i in map().unwrap() {
        let verdicts: Vec<Verdict> = i.claims.iter().map(|c| verdict[c.as_str()]).collect();
        let any_erratum = verdicts.contains(&Verdict::Erratum);
        let all_hold = verdicts
            .iter()
            .all(|v| matches!(v, Verdict::HoldsExactly | Verdict::HoldsNumerically));
        match i.status {
            Status::NotYetChecked => assert!(
                i.claims.is_empty(),
                "{} is labelled not yet checked but has claims {:?}",
                i.key,
                i.claims
            ),
            Status::Holds => assert!(
                !i.claims.is_empty() && all_hold,
                "{} is labelled holds but its claims say {verdicts:?}",
                i.key
            ),
            Status::Erratum => assert!(
                any_erratum && verdicts.iter().all(|v| v.acceptable()),
                "{} is labelled erratum but its claims say {verdicts:?}",
                i.key
            ),
            Status::Noted => assert!(
                i.claims.is_empty() && i.kind == Kind::Slip && i.note.is_some(),
                "{} is labelled noted: it must be a slip, with a note and no claim",
                i.key
            ),
            Status::Definition => assert!(
                i.claims.is_empty() && i.kind == Kind::Equation && i.note.is_some(),
                "{} is labelled a definition: it must be an equation, with a note and no claim",
                i.key
            ),
        }
        // and the other way: what the verdicts say is what the label says
        if i.claims.is_empty() {
            assert!(
                matches!(
                    i.status,
                    Status::NotYetChecked | Status::Noted | Status::Definition
                ),
                "{}",
                i.key
            );
        } else if any_erratum {
            assert_eq!(i.status, Status::Erratum, "{}: {verdicts:?}", i.key);
        } else if all_hold {
            assert_eq!(i.status, Status::Holds, "{}: {verdicts:?}", i.key);
        }
    }
}

#[test]
fn the_coverage_command_prints_the_map() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cpva"))
        .args(["coverage", "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["schema"], "cpva-coverage");
    let items = v["items"].as_array().unwrap();
    assert_eq!(items.len(), map().unwrap().len());
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cpva"))
        .args(["coverage"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("eq04") && text.contains("not yet checked"),
        "{text}"
    );
}

#[test]
fn the_readme_counts_what_the_map_says() {
    let items = map().unwrap();
    let n = |s: Status| items.iter().filter(|i| i.status == s).count();
    let readme = include_str!("../README.md")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    let sentence = format!(
        "Today {} items hold, {} are errata, {} are slips of notation noted in the errata, {} are definitions with nothing to compute, and {} are not yet checked",
        n(Status::Holds),
        n(Status::Erratum),
        n(Status::Noted),
        n(Status::Definition),
        n(Status::NotYetChecked)
    );
    assert!(
        readme.contains(&sentence),
        "the README should say: {sentence}"
    );
    assert!(
        readme.contains(&format!("{} items,", items.len())),
        "the README gives the number of items"
    );
}

/// The catalogue's module headers list what their folders hold: every
/// file and section folder under `proofs/` is named in `proofs/mod.rs`'s
/// contents, every file of a section's folder (`s2/`, `s3/`, `s4/`,
/// `beyond/`) in its `mod.rs` (as a link), and nothing is named there that
/// is not a file.
#[test]
fn the_catalogue_headers_list_their_files() {
    for (folder, header, link) in [
        ("proofs", include_str!("../proofs/mod.rs"), false),
        ("proofs/s2", include_str!("../proofs/s2/mod.rs"), true),
        ("proofs/s3", include_str!("../proofs/s3/mod.rs"), true),
        ("proofs/s4", include_str!("../proofs/s4/mod.rs"), true),
        (
            "proofs/beyond",
            include_str!("../proofs/beyond/mod.rs"),
            true,
        ),
    ] {
        let header: String = header
            .lines()
            .take_while(|l| l.starts_with("//!"))
            .collect::<Vec<_>>()
            .join("\n");
        let mut files: Vec<String> = std::fs::read_dir(folder)
            .unwrap()
            .filter_map(|e| {
                let e = e.unwrap();
                let name = e.file_name().into_string().unwrap();
                // a section's folder counts as one of its parent's modules
                if e.file_type().unwrap().is_dir() {
                    return Some(name);
                }
                name.strip_suffix(".rs")
                    .filter(|m| *m != "mod")
                    .map(str::to_string)
            })
            .collect();
        files.sort();
        for m in &files {
            let named = if link {
                format!("[`{m}`]")
            } else {
                format!("`{m}`")
            };
            assert!(header.contains(&named), "{folder}/mod.rs does not name {m}");
        }
        if link {
            // every link in the contents is a file
            for part in header.split("[`").skip(1) {
                let m = part.split('`').next().unwrap();
                assert!(
                    files.iter().any(|f| f == m),
                    "{folder}/mod.rs names {m}, which is not a file"
                );
            }
        }
    }
}

/// The claim framework's files import one way: the evidence a run produces
/// (`evidence.rs`, the exact report among it) imports none of the files that
/// produce or judge it, the verdict logic only the evidence, and the runner
/// not the exact checks, so that no import circle runs through them.
#[test]
fn the_claim_framework_imports_one_way() {
    let file = |name: &str| std::fs::read_to_string(format!("src/claim/{name}.rs")).unwrap();
    let imports = |text: &str, module: &str| {
        text.contains(&format!("super::{module}::")) || text.contains(&format!("claim::{module}::"))
    };
    let evidence = file("evidence");
    for module in ["exact", "runner", "verdict"] {
        assert!(!imports(&evidence, module), "evidence.rs imports {module}");
    }
    let verdict = file("verdict");
    for module in ["exact", "runner"] {
        assert!(!imports(&verdict, module), "verdict.rs imports {module}");
    }
    assert!(
        !imports(&file("runner"), "exact"),
        "runner.rs imports exact"
    );
}

/// The modes and the steady response stand side by side: no file of
/// `src/modal` imports `crate::response` (the probe of the forced response
/// lives in `response::probe`; the forcing they share in
/// `system::forcing`), and `src/response` imports nothing of the modes.
#[test]
fn modal_and_response_import_neither_the_other() {
    for (folder, other) in [
        ("src/modal", "crate::response"),
        ("src/response", "crate::modal"),
    ] {
        for entry in std::fs::read_dir(folder).unwrap() {
            let path = entry.unwrap().path();
            let text = std::fs::read_to_string(&path).unwrap();
            let code: String = text
                .lines()
                .filter(|l| !l.trim_start().starts_with("//"))
                .collect::<Vec<_>>()
                .join("\n");
            assert!(!code.contains(other), "{} uses {other}", path.display());
        }
    }
}
