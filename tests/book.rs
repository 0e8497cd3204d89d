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

/// Few cases, enough that every claim decides (at two, none of
/// s3-rotation-tuning's cases has a group at jN).
fn quick() -> RunConfig {
    RunConfig::new(2013, 3)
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
    let summary = cpva::cli::build_book(
        &book,
        Some(&out),
        &cpva::proofs::catalogue(),
        &RunConfig::default(),
        false,
    )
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
    build_ok(&book, &a);
    build_ok(&book, &b);
    assert_eq!(pages(&a), pages(&b));
}

fn build_ok(book: &Path, out: &Path) {
    cpva::cli::build_book(book, Some(out), &cpva::proofs::catalogue(), &quick(), false)
        .unwrap_or_else(|e| panic!("{e}"));
}

fn build_err(book: &Path, out: &Path) -> String {
    cpva::cli::build_book(book, Some(out), &cpva::proofs::catalogue(), &quick(), false)
        .expect_err("the build must fail")
}

#[test]
fn a_broken_chapter_stops_the_build_and_keeps_earlier_output() {
    let book = book_copy("book-broken");
    let out = book.parent().unwrap().join("out");
    build_ok(&book, &out);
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
    no_staging_left(book.parent().unwrap());
}

#[test]
fn a_missing_book_folder_is_a_clear_error() {
    let e = cpva::cli::build_book(
        Path::new("/nonexistent/book"),
        None,
        &cpva::proofs::catalogue(),
        &quick(),
        false,
    )
    .expect_err("no book there");
    assert!(e.contains("no book.toml"), "{e}");
}

/// Every file below `dir` with its contents.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    fn walk(dir: &Path, out: &mut Vec<(PathBuf, Vec<u8>)>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else {
                out.push((path.clone(), std::fs::read(&path).unwrap()));
            }
        }
    }
    let mut v = Vec::new();
    walk(dir, &mut v);
    v.sort();
    v
}

fn no_staging_left(dir: &Path) {
    let leftovers: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("building"))
        .collect();
    assert!(
        leftovers.is_empty(),
        "staging left in {}: {leftovers:?}",
        dir.display()
    );
}

#[test]
fn the_book_is_never_written_over_files_it_did_not_write() {
    let book = book_copy("book-safe");
    let root = book.parent().unwrap().to_path_buf();
    let sources = snapshot(&book);

    // a folder with a user's file in it
    let notes = root.join("notes");
    std::fs::create_dir_all(&notes).unwrap();
    std::fs::write(notes.join("todo.txt"), "mine").unwrap();
    let e = build_err(&book, &notes);
    assert!(e.contains("did not write (todo.txt)"), "{e}");
    assert_eq!(
        std::fs::read_to_string(notes.join("todo.txt")).unwrap(),
        "mine"
    );
    no_staging_left(&root);

    // the folder holding the book (as `--out .` from the repository), the
    // book itself, its sources and a folder inside them
    for out in [
        root.clone(),
        book.clone(),
        book.join("src"),
        book.join("src/math"),
        book.join("src/new"),
        book.join("src/../src/x"),
        book.join("no-such/../src"),
        book.join("no-such/../../book"),
    ] {
        let e = build_err(&book, &out);
        assert!(
            e.contains("book's folder") || e.contains("book's sources"),
            "{}: {e}",
            out.display()
        );
    }
    assert_eq!(snapshot(&book), sources, "the sources are untouched");

    // a missing parent is not created
    let deep = root.join("no/such/parent/out");
    let e = build_err(&book, &deep);
    assert!(e.contains("does not exist"), "{e}");
    assert!(!root.join("no").exists());

    // a file where the folder should be
    let file = root.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let e = build_err(&book, &file);
    assert!(e.contains("is not a folder"), "{e}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");

    // a read-only folder, and a folder in a read-only parent
    use std::os::unix::fs::PermissionsExt;
    let locked = root.join("locked");
    std::fs::create_dir_all(&locked).unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o555)).unwrap();
    let e = build_err(&book, &locked);
    assert!(e.contains("read-only"), "{e}");
    let e = build_err(&book, &locked.join("out"));
    assert!(e.contains("read-only"), "{e}");
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o755)).unwrap();
    no_staging_left(&root);
}

#[test]
fn a_rebuild_replaces_only_its_own_earlier_book() {
    let book = Path::new(env!("CARGO_MANIFEST_DIR")).join("book");
    let root = scratch("book-rebuild");
    let out = root.join("out");
    // an empty folder is fine, and so is cpva's own earlier output
    std::fs::create_dir_all(&out).unwrap();
    build_ok(&book, &out);
    let manifest = std::fs::read_to_string(out.join(cpva::report::book::MANIFEST)).unwrap();
    assert!(
        manifest.lines().any(|l| l.ends_with(" index.html")),
        "{manifest}"
    );
    let first = pages(&out);
    build_ok(&book, &out);
    assert_eq!(pages(&out), first);
    // a file of the book that the user edited, or a manifest forged to
    // list a user's file, is not cpva's to replace
    let index = out.join("index.html");
    let original = std::fs::read(&index).unwrap();
    std::fs::write(&index, "my edits").unwrap();
    let e = build_err(&book, &out);
    assert!(e.contains("index.html"), "{e}");
    assert_eq!(std::fs::read_to_string(&index).unwrap(), "my edits");
    std::fs::write(&index, &original).unwrap();
    let manifest_path = out.join(cpva::report::book::MANIFEST);
    std::fs::write(out.join("diary.txt"), "private").unwrap();
    let forged = format!("{manifest}0123456789abcdef diary.txt\n");
    std::fs::write(&manifest_path, forged).unwrap();
    let e = build_err(&book, &out);
    assert!(e.contains("diary.txt"), "{e}");
    assert_eq!(
        std::fs::read_to_string(out.join("diary.txt")).unwrap(),
        "private"
    );
    std::fs::remove_file(out.join("diary.txt")).unwrap();
    std::fs::write(&manifest_path, &manifest).unwrap();
    // a staging folder left by an interrupted build (its process is gone)
    // is removed by the next build; one of a live process is left alone
    let stale = root.join(".out.building-4000000000-0");
    std::fs::create_dir_all(stale.join("book")).unwrap();
    std::fs::write(stale.join(".cpva-staging"), "x").unwrap();
    let live = root.join(format!(".out.building-{}-7", std::process::id()));
    std::fs::create_dir_all(&live).unwrap();
    std::fs::write(live.join(".cpva-staging"), "x").unwrap();
    let unmarked = root.join(".out.building-4000000001-0");
    std::fs::create_dir_all(&unmarked).unwrap();
    build_ok(&book, &out);
    assert!(!stale.exists(), "the stale staging folder is gone");
    assert!(live.exists(), "a running build's staging folder stays");
    assert!(unmarked.exists(), "a folder without cpva's mark stays");
    std::fs::remove_dir_all(&live).unwrap();
    std::fs::remove_dir_all(&unmarked).unwrap();
    // a file added beside the book is kept: the rebuild is refused
    std::fs::write(out.join("my-notes.md"), "keep me").unwrap();
    std::fs::create_dir_all(out.join("css/mine")).unwrap();
    let e = build_err(&book, &out);
    assert!(e.contains("my-notes.md") && e.contains("css/mine/"), "{e}");
    assert_eq!(
        std::fs::read_to_string(out.join("my-notes.md")).unwrap(),
        "keep me"
    );
    assert_eq!(pages(&out), first, "the earlier book is untouched");
    no_staging_left(&root);
}

#[test]
fn directives_parse_into_their_kinds_or_a_message_that_names_them() {
    use cpva::report::book::Directive;
    assert_eq!(Directive::parse("claim eq04"), Ok(Directive::Claim("eq04")));
    assert_eq!(
        Directive::parse("plot  force-spectrum "),
        Ok(Directive::Plot("force-spectrum"))
    );
    assert_eq!(Directive::parse("cli-help"), Ok(Directive::CliHelp("")));
    assert_eq!(
        Directive::parse("cli-help verify"),
        Ok(Directive::CliHelp("verify"))
    );
    assert_eq!(Directive::parse("claims-table"), Ok(Directive::ClaimsTable));
    assert_eq!(Directive::parse("coverage"), Ok(Directive::Coverage));
    assert_eq!(Directive::parse("errata"), Ok(Directive::Errata));
    assert_eq!(
        Directive::parse("derivation eq17"),
        Ok(Directive::Derivation("eq17"))
    );
    assert_eq!(
        Directive::parse("include ../x.rs"),
        Ok(Directive::Mdbook("include ../x.rs"))
    );
    let e = Directive::parse("claim").unwrap_err();
    assert!(e.contains("needs a claim id"), "{e}");
    let e = Directive::parse("clam eq04").unwrap_err();
    assert!(
        e.contains("unknown directive '{{#clam}}'") && e.contains("claims-table"),
        "{e}"
    );
}
