//! The book: it builds, every catalogue claim appears in it exactly once
//! (and nothing else does), and a broken chapter stops the build without
//! touching earlier output.

use cpva::claim::RunConfig;
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let path = entry.path();
        if path.file_name().is_some_and(|n| n == "out") {
            continue;
        }
        let target = to.join(entry.file_name());
        if path.is_dir() {
            copy_dir(&path, &target);
        } else {
            std::fs::copy(&path, &target).unwrap();
        }
    }
}

fn book_copy(name: &str) -> PathBuf {
    let dir = scratch(name);
    let book = dir.join("book");
    copy_dir(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("book").as_path(),
        &book,
    );
    book
}

fn quick() -> RunConfig {
    RunConfig::new(2013, 2)
}

fn pages(out: &Path) -> Vec<(String, String)> {
    let mut v: Vec<_> = std::fs::read_dir(out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "html"))
        .filter(|p| p.file_name().is_some_and(|n| n != "print.html"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    v.sort();
    v
}

#[test]
fn the_book_builds_with_every_claim_exactly_once() {
    let out = scratch("book-full").join("out");
    let book = Path::new(env!("CARGO_MANIFEST_DIR")).join("book");
    let summary = cpva::report::book::build(&book, Some(&out), &RunConfig::default(), false)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(summary.claims, cpva::proofs::ids().len());
    assert!(summary.plots >= 2);
    let pages = pages(&out);
    let all: String = pages.iter().map(|(_, html)| html.as_str()).collect();
    // every catalogue claim, once
    for id in cpva::proofs::ids() {
        let n = all.matches(&format!("id=\"claim-{id}\"")).count();
        assert_eq!(n, 1, "claim {id} appears {n} times in the book");
    }
    // and every claim box is a catalogue claim
    let ids = cpva::proofs::ids();
    for (page, html) in &pages {
        for (i, _) in html.match_indices("class=\"cpva-claim\" id=\"claim-") {
            let rest = &html[i + "class=\"cpva-claim\" id=\"claim-".len()..];
            let id = &rest[..rest.find('"').unwrap()];
            assert!(
                ids.contains(&id),
                "{page} shows '{id}', which is not in the catalogue"
            );
        }
        assert!(!html.contains("{{#"), "{page} has an unexpanded directive");
    }
    // math became MathML, plots became SVG
    let s2 = &pages
        .iter()
        .find(|(p, _)| p == "s2-substructures.html")
        .unwrap()
        .1;
    assert!(s2.matches("<math").count() > 20);
    assert!(s2.contains("<svg"));
    assert!(!s2.contains("$$"), "display math left unconverted");
    // the math stylesheet and fonts ship with the book
    assert!(out.join("math/styles.css").is_file());
    assert!(out.join("math/font/latinmodern-math.woff2").is_file());
}

#[test]
fn the_same_inputs_give_the_same_book() {
    let book = Path::new(env!("CARGO_MANIFEST_DIR")).join("book");
    let a = scratch("book-a").join("out");
    let b = scratch("book-b").join("out");
    cpva::report::book::build(&book, Some(&a), &quick(), false).unwrap();
    cpva::report::book::build(&book, Some(&b), &quick(), false).unwrap();
    assert_eq!(pages(&a), pages(&b));
}

fn build_err(book: &Path, out: &Path) -> String {
    cpva::report::book::build(book, Some(out), &quick(), false).expect_err("the build must fail")
}

#[test]
fn a_broken_chapter_stops_the_build_and_keeps_earlier_output() {
    let book = book_copy("book-broken");
    let out = book.parent().unwrap().join("out");
    cpva::report::book::build(&book, Some(&out), &quick(), false).unwrap();
    let before = pages(&out);

    let chapter = book.join("src/conventions.md");
    let text = std::fs::read_to_string(&chapter).unwrap();

    std::fs::write(&chapter, format!("{text}\n{{{{#frobnicate eq04}}}}\n")).unwrap();
    let e = build_err(&book, &out);
    assert!(e.contains("unknown directive '{{#frobnicate}}'"), "{e}");
    assert!(
        e.contains("Conventions"),
        "the error names the chapter: {e}"
    );

    std::fs::write(&chapter, format!("{text}\n{{{{#claim eq99}}}}\n")).unwrap();
    let e = build_err(&book, &out);
    assert!(e.contains("unknown claim 'eq99'"), "{e}");

    std::fs::write(&chapter, format!("{text}\n{{{{#claim eq04}}}}\n")).unwrap();
    let e = build_err(&book, &out);
    assert!(e.contains("claim eq04 is shown more than once"), "{e}");

    std::fs::write(&chapter, format!("{text}\n$\\frac{{1}}$\n")).unwrap();
    let e = build_err(&book, &out);
    assert!(e.contains("LaTeX does not parse"), "{e}");

    std::fs::write(&chapter, format!("{text}\n[nowhere](missing-page.md)\n")).unwrap();
    let e = build_err(&book, &out);
    assert!(
        e.contains("broken internal links") && e.contains("missing-page"),
        "{e}"
    );

    std::fs::write(&chapter, &text).unwrap();
    let s2 = book.join("src/s2-substructures.md");
    let s2_text = std::fs::read_to_string(&s2).unwrap();
    std::fs::write(&s2, s2_text.replace("{{#claim eq07}}", "")).unwrap();
    let e = build_err(&book, &out);
    assert!(e.contains("claim eq07 is not shown in the book"), "{e}");

    assert_eq!(
        pages(&out),
        before,
        "a failed build must leave earlier output alone"
    );
    let leftovers: Vec<_> = std::fs::read_dir(book.parent().unwrap())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("building"))
        .collect();
    assert!(
        leftovers.is_empty(),
        "staging folders left behind: {leftovers:?}"
    );
}

#[test]
fn a_missing_book_folder_is_a_clear_error() {
    let e = cpva::report::book::build(Path::new("/nonexistent/book"), None, &quick(), false)
        .expect_err("no book there");
    assert!(e.contains("no book.toml"), "{e}");
}
