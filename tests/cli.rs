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
    assert!(stdout.contains("holds-exactly"));
    assert!(stdout.contains("erratum"));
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

    // a representative instance in full (N = 4, not the degenerate N = 1),
    // the others by their outcome
    let out = cpva(&["derive", "eq17"]);
    let t = text(&out.stdout);
    assert!(t.contains("derivation shown: N = 4"), "{t}");
    assert!(
        t.contains("printed form identical at: N = 3, N = 4, N = 5, N = 6"),
        "{t}"
    );
    assert!(t.contains("printed form differs at: N = 1, N = 2"), "{t}");
    let v: serde_json::Value =
        serde_json::from_slice(&cpva(&["derive", "eq04", "--json"]).stdout).expect("JSON");
    assert_eq!(v["derivation_instance"], "N = 4");
    // plain text reads without LaTeX, for every claim with an exact check;
    // --latex keeps it
    let exact: Vec<&str> = cpva::proofs::catalogue()
        .iter()
        .filter(|c| c.has_exact())
        .map(|c| c.meta().id)
        .collect();
    assert!(exact.len() >= 6);
    for id in exact {
        let t = text(&cpva(&["derive", id]).stdout);
        assert!(!t.is_empty() && !t.contains('\\'), "{id}: {t}");
        let l = text(&cpva(&["derive", id, "--latex"]).stdout);
        assert!(l.contains('\\'), "{id}: {l}");
    }
    let t = text(&cpva(&["derive", "eq04"]).stdout);
    assert!(t.contains("F_x = N/2 Σ_(j=1)^∞"), "{t}");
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

// ---- the command line run in process, against planted claims ----

use clap::Parser;
use cpva::claim::*;
use proptest::prelude::*;

/// A claim whose printed form `x + 1` is compared with the reference `x`:
/// it fails on every case. With `holds` the printed form is `x`.
struct Planted {
    meta: Meta,
    holds: bool,
    exact_fails: bool,
}

static PLANTED_MUTATIONS: &[Mutation] = &[Mutation {
    id: "times-three",
    description: "3 x",
}];

fn planted(id: &'static str, holds: bool, exact_fails: bool) -> &'static dyn Claim {
    Box::leak(Box::new(Planted {
        meta: Meta {
            id,
            title: "planted",
            source: Source {
                equation: "Eq. (0)",
                section: "§0",
            },
            statement: "x",
            printed: "x",
            correction: None,
            reference: "x",
            candidate: "x + 1",
            mutations: PLANTED_MUTATIONS,
        },
        holds,
        exact_fails,
    }))
}

impl Check for Planted {
    type Case = u32;
    type Mutant = &'static str;
    fn meta(&self) -> &Meta {
        &self.meta
    }
    fn cases(&self) -> BoxedStrategy<u32> {
        (1u32..100).boxed()
    }
    fn reference(&self, x: &u32) -> Result<Reference, Undecided> {
        Ok(Reference {
            values: vec![f64::from(*x)],
            scale: f64::from(*x),
        })
    }
    fn candidate(&self, x: &u32, form: Form<&'static str>) -> Result<Candidate, Undecided> {
        let x = f64::from(*x);
        let v = match form {
            Form::Mutant(_) => 3.0 * x,
            _ if self.holds => x,
            _ => x + 1.0,
        };
        Ok(Candidate::all(vec![v], v))
    }
    fn tolerance(&self, _: &u32) -> Tolerance {
        Tolerance::roundoff(1)
    }
    fn has_exact(&self) -> bool {
        true
    }
    fn exact(&self) -> Option<exact::ExactReport> {
        let mut r = exact::ExactReport::empty("planted");
        r.instances = 2;
        r.printed_failures = usize::from(self.exact_fails);
        r.printed_counterexample = self.exact_fails.then(|| "N = 1: 1".to_string());
        r.controls = vec![ControlReport::from_counts(&PLANTED_MUTATIONS[0], 2, 2)];
        Some(r)
    }
}

fn run_in(
    args: &[&str],
    catalogue: &[&'static dyn Claim],
    terminal: cpva::cli::Terminal,
) -> (u8, String, String) {
    let cli = cpva::cli::Cli::try_parse_from(std::iter::once("cpva").chain(args.iter().copied()))
        .expect("valid arguments");
    let (mut out, mut err) = (Vec::new(), Vec::new());
    let status = cpva::cli::run(cli, catalogue, terminal, &mut out, &mut err);
    (status, text(&out), text(&err))
}

#[test]
fn verify_exits_one_when_a_claim_fails_and_shows_how_to_replay_it() {
    let good = planted("good", true, false);
    let bad = planted("bad", false, false);
    let plain = cpva::cli::Terminal::default();
    let (status, out, _) = run_in(&["verify", "--cases", "8"], &[good], plain);
    assert_eq!(status, 0, "{out}");
    let (status, out, _) = run_in(&["verify", "--cases", "8"], &[good, bad], plain);
    assert_eq!(status, 1, "{out}");
    assert!(out.contains("NOT ok"), "{out}");
    let replay = out
        .lines()
        .find_map(|l| l.trim().strip_prefix("replay: "))
        .expect("a replay line for the failing claim");
    assert!(
        replay.starts_with("cpva verify --only bad --seed 2013 --cases 8 --case "),
        "{replay}"
    );
    // the replay reruns that one case, which fails again
    let args: Vec<&str> = replay.split_whitespace().skip(1).collect();
    let (status, again, _) = run_in(&args, &[good, bad], plain);
    assert_eq!(status, 1);
    assert!(again.contains("bad") && again.contains("fails"), "{again}");
    assert!(again.contains("only case"), "{again}");
    // the JSON names the case and its replay too, and exits 1
    let (status, json, _) = run_in(&["verify", "--cases", "8", "--json"], &[good, bad], plain);
    assert_eq!(status, 1);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["ok"], false);
    let c = &v["claims"][1]["counterexample"];
    assert!(c["index"].is_u64());
    assert_eq!(c["replay"].as_str().unwrap(), replay);
    // a case the run did not reach is a usage error that says what to do
    let (status, out, err) = run_in(
        &["verify", "--only", "bad", "--cases", "8", "--case", "9"],
        &[bad],
        plain,
    );
    assert_eq!(status, 2);
    assert!(out.is_empty());
    assert!(err.contains("raise --cases"), "{err}");
}

#[test]
fn quiet_shows_only_what_is_not_ok_and_the_summary() {
    let good = planted("good", true, false);
    let bad = planted("bad", false, false);
    let plain = cpva::cli::Terminal::default();
    let (status, out, _) = run_in(&["verify", "--cases", "4", "--quiet"], &[good, bad], plain);
    assert_eq!(status, 1);
    assert!(out.contains("bad"), "{out}");
    assert!(!out.lines().any(|l| l.starts_with("good")), "{out}");
    assert!(out.contains("2 claims: "), "{out}");
    let (status, out, _) = run_in(&["verify", "--cases", "4", "-q"], &[good], plain);
    assert_eq!(status, 0);
    assert_eq!(out.lines().count(), 2, "summary and ok only: {out}");
}

#[test]
fn colour_follows_the_choice_and_no_color() {
    let good = planted("good", true, false);
    let tty = cpva::cli::Terminal {
        stdout: true,
        stderr: false,
        no_color: false,
    };
    let no_color = cpva::cli::Terminal {
        no_color: true,
        ..tty
    };
    let piped = cpva::cli::Terminal::default();
    let has_escape = |t: cpva::cli::Terminal, choice: &str| {
        let (_, out, _) = run_in(&["verify", "--cases", "2", "--color", choice], &[good], t);
        out.contains('\x1b')
    };
    assert!(has_escape(tty, "auto"));
    assert!(!has_escape(no_color, "auto"), "NO_COLOR turns auto off");
    assert!(!has_escape(piped, "auto"));
    assert!(has_escape(piped, "always"));
    assert!(has_escape(no_color, "always"));
    assert!(!has_escape(tty, "never"));
}

#[test]
fn derive_exits_one_when_the_exact_check_fails() {
    let holds = planted("holds", true, false);
    let fails = planted("fails", true, true);
    let plain = cpva::cli::Terminal::default();
    let (status, out, err) = run_in(&["derive", "holds"], &[holds, fails], plain);
    assert_eq!(status, 0, "{err}");
    assert!(out.contains("identical on all 2 instances"), "{out}");
    let (status, out, _) = run_in(&["derive", "fails"], &[holds, fails], plain);
    assert_eq!(status, 1, "{out}");
    assert!(out.contains("differs on 1 of 2 instances"), "{out}");
}

#[test]
fn a_near_miss_id_gets_a_suggestion() {
    let (status, _, err) = run_in(
        &["verify", "--only", "eq4"],
        &cpva::proofs::catalogue(),
        cpva::cli::Terminal::default(),
    );
    assert_eq!(status, 2);
    assert!(err.contains("did you mean eq04"), "{err}");
    let (status, _, err) = run_in(
        &["derive", "s2-cyclic-sum"],
        &cpva::proofs::catalogue(),
        cpva::cli::Terminal::default(),
    );
    assert_eq!(status, 2);
    assert!(err.contains("did you mean s2-cyclic-sums"), "{err}");
    // every unknown id is named, and case does not hide a near miss
    let (status, _, err) = run_in(
        &["verify", "--only", "eq07", "eq4", "EQ05", "zzzzzzzzzz"],
        &cpva::proofs::catalogue(),
        cpva::cli::Terminal::default(),
    );
    assert_eq!(status, 2);
    assert!(
        err.contains("'eq4'") && err.contains("did you mean eq04"),
        "{err}"
    );
    assert!(
        err.contains("'EQ05'") && err.contains("did you mean eq05"),
        "{err}"
    );
    assert!(
        err.contains("'zzzzzzzzzz'") && !err.contains("'eq07'"),
        "{err}"
    );
    assert_eq!(cpva::cli::edit_distance("eq4", "eq04"), 1);
    assert_eq!(cpva::cli::edit_distance("kitten", "sitting"), 3);
    assert!(cpva::cli::nearest("zzzzzzzz", &["eq04", "eq05"]).is_empty());
}

#[test]
fn list_columns_are_aligned() {
    let out = cpva(&["list"]);
    let stdout = text(&out.stdout);
    let starts: Vec<usize> = stdout
        .lines()
        .map(|l| {
            // where the title column starts: after the second run of two spaces
            let chars: Vec<char> = l.chars().collect();
            let mut runs = 0;
            let mut i = 0;
            while i + 1 < chars.len() {
                if chars[i] == ' ' && chars[i + 1] == ' ' {
                    while i < chars.len() && chars[i] == ' ' {
                        i += 1;
                    }
                    runs += 1;
                    if runs == 2 {
                        return i;
                    }
                } else {
                    i += 1;
                }
            }
            0
        })
        .collect();
    assert!(starts.iter().all(|&s| s == starts[0] && s > 0), "{stdout}");
}

#[test]
fn too_few_cases_say_to_raise_cases_and_exit_one() {
    // at seed 2, one case does not reach the control of s2-r2-sign
    let out = cpva(&[
        "verify",
        "--only",
        "s2-r2-sign",
        "--cases",
        "1",
        "--seed",
        "2",
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stdout));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("inconclusive"), "{stdout}");
    assert!(stdout.contains("raise --cases (now 1)"), "{stdout}");
    let out = cpva(&[
        "verify",
        "--only",
        "s2-r2-sign",
        "--cases",
        "64",
        "--seed",
        "2",
    ]);
    assert_eq!(out.status.code(), Some(0));
}

#[test]
fn derive_without_an_exact_check_answers_from_the_metadata() {
    // has_exact must say what exact_report does, for every claim
    for claim in cpva::proofs::catalogue() {
        if !claim.has_exact() {
            assert!(
                claim.exact_report().is_none(),
                "{} has an exact report but says it has none",
                claim.meta().id
            );
        }
    }
    for claim in cpva::proofs::catalogue() {
        if claim.has_exact() {
            assert!(
                claim.exact_report().is_some(),
                "{} says it has an exact check but gives no report",
                claim.meta().id
            );
        }
    }
}

/// Start `cpva args`, close the reading end of its output after `keep`
/// bytes, and wait: the command must end quietly (no panic) with `status`.
fn closed_pipe(args: &[&str], keep: usize, status: i32) {
    use std::io::Read;
    let mut child = Command::new(env!("CARGO_BIN_EXE_cpva"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut buf = vec![0u8; keep];
    stdout.read_exact(&mut buf).unwrap();
    drop(stdout);
    let out = child.wait_with_output().unwrap();
    let stderr = text(&out.stderr);
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    assert_eq!(out.status.code(), Some(status), "{args:?}: {stderr}");
}

#[test]
fn a_closed_pipe_ends_every_command_quietly() {
    // a model large enough (some 50 MB of text) that the pipe fills
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("pipe");
    std::fs::create_dir_all(&dir).unwrap();
    let mut file = String::from(
        "[rotor]\nmass = 50.0\ninertia = 2.0\nbearing_stiffness = 1e6\nspeed = 30.0\n\n[[groups]]\ncount = 1000\nmass = 0.01\npivot_radius = 0.3\ntuning_order = 3.0\n",
    );
    file.push('\n');
    let path = dir.join("big.toml");
    std::fs::write(&path, file).unwrap();
    let path = path.to_str().unwrap();
    closed_pipe(&["model", path], 10, 0);
    closed_pipe(&["model", path, "--json"], 10, 0);
    // a long listing, its reader gone after the first line
    let mut child = Command::new(env!("CARGO_BIN_EXE_cpva"))
        .args(["list"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert!(
        !text(&out.stderr).contains("panicked"),
        "{}",
        text(&out.stderr)
    );
    assert_eq!(out.status.code(), Some(0));
    // verify keeps the status of its verdicts
    closed_pipe(&["verify", "--only", "eq07", "--cases", "2"], 1, 0);
}

#[test]
fn a_system_file_too_large_or_a_folder_is_refused() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("big-file");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("huge.toml");
    std::fs::write(&path, vec![b'#'; (cpva::cli::MAX_FILE_BYTES + 1) as usize]).unwrap();
    let out = cpva(&["model", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("more than the limit"),
        "{}",
        text(&out.stderr)
    );
    assert!(out.stdout.is_empty());
    let out = cpva(&["model", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("is a folder"));
    // a device without end is read only up to the limit
    let out = cpva(&["model", "/dev/zero"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("more than the limit"),
        "{}",
        text(&out.stderr)
    );
    // and so is a pipe
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_cpva"))
        .args(["model", "/dev/stdin"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        let line = [b'#'; 4096];
        // until the reader stops reading (a broken pipe), or far past the limit
        for _ in 0..(4 * cpva::cli::MAX_FILE_BYTES / 4096) {
            if stdin.write_all(&line).is_err() {
                break;
            }
        }
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("more than the limit"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn colour_does_not_move_the_columns() {
    let good = planted("good", true, false);
    let bad = planted("bad", false, false);
    let (_, plain, _) = run_in(
        &["verify", "--cases", "4", "--color", "never"],
        &[good, bad],
        cpva::cli::Terminal::default(),
    );
    let (_, painted, _) = run_in(
        &["verify", "--cases", "4", "--color", "always"],
        &[good, bad],
        cpva::cli::Terminal::default(),
    );
    assert!(painted.contains('\x1b'));
    let mut stripped = String::new();
    let mut chars = painted.chars();
    while let Some(c) = chars.next() {
        if c == '\x1b' {
            for d in chars.by_ref() {
                if d == 'm' {
                    break;
                }
            }
        } else {
            stripped.push(c);
        }
    }
    assert_eq!(stripped, plain);
}

#[test]
fn book_refuses_the_working_folder_and_the_sources() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("book-cwd");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("thesis.tex"), "years of work").unwrap();
    let book = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("book");
    for out in [".", dir.to_str().unwrap()] {
        let result = Command::new(env!("CARGO_BIN_EXE_cpva"))
            .current_dir(&dir)
            .args(["book", "--book", book.to_str().unwrap(), "--out", out])
            .output()
            .unwrap();
        assert_eq!(result.status.code(), Some(1));
        let stderr = text(&result.stderr);
        assert!(stderr.contains("thesis.tex"), "{stderr}");
        assert!(result.stdout.is_empty());
    }
    assert_eq!(
        std::fs::read_to_string(dir.join("thesis.tex")).unwrap(),
        "years of work"
    );
    let result = cpva(&[
        "book",
        "--book",
        book.to_str().unwrap(),
        "--out",
        book.join("src").to_str().unwrap(),
    ]);
    assert_eq!(result.status.code(), Some(1));
    assert!(text(&result.stderr).contains("book's sources"));
}

/// A reader that went away, or a disk that is full.
struct Broken(std::io::ErrorKind);

impl std::io::Write for Broken {
    fn write(&mut self, _: &[u8]) -> std::io::Result<usize> {
        Err(std::io::Error::from(self.0))
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Err(std::io::Error::from(self.0))
    }
}

#[test]
fn a_closed_reader_ends_quietly_and_other_write_errors_are_reported() {
    let mut err = Vec::new();
    let status = cpva::cli::put(
        &mut Broken(std::io::ErrorKind::BrokenPipe),
        &mut err,
        "text",
        0,
    );
    assert_eq!(status, 0);
    assert!(err.is_empty(), "quiet: {}", text(&err));
    let status = cpva::cli::put(
        &mut Broken(std::io::ErrorKind::BrokenPipe),
        &mut err,
        "text",
        1,
    );
    assert_eq!(status, 1, "the status the command would have had");
    let status = cpva::cli::put(
        &mut Broken(std::io::ErrorKind::StorageFull),
        &mut err,
        "text",
        0,
    );
    assert_eq!(status, 1);
    assert!(
        text(&err).contains("cannot write the output"),
        "{}",
        text(&err)
    );
    // every command writes through it (the model row by row): into a
    // closed reader each ends quietly with its own status
    let path = format!(
        "{}/examples/four-bladed-3-5.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    for args in [
        vec!["cpva", "list"],
        vec!["cpva", "coverage"],
        vec!["cpva", "model", path.as_str()],
        vec!["cpva", "model", path.as_str(), "--json"],
    ] {
        let mut err = Vec::new();
        let cli = <cpva::cli::Cli as clap::Parser>::try_parse_from(&args).unwrap();
        let status = cpva::cli::run(
            cli,
            &cpva::proofs::catalogue(),
            cpva::cli::Terminal::default(),
            &mut Broken(std::io::ErrorKind::BrokenPipe),
            &mut err,
        );
        assert_eq!(status, 0, "{args:?}: {}", text(&err));
        assert!(err.is_empty(), "{args:?}: {}", text(&err));
    }
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("cpva-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn response_shows_exact_cancellation_and_its_json_has_a_schema() {
    let out = cpva(&["response", "examples/four-bladed-3-5.toml"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    assert!(table.contains("4 absorber(s) at exact tuning"), "{table}");
    // the fixed frame beside the rotating one: orders 3 and 5 are both
    // 4 per revolution on the ground
    let row = |n: &str| {
        table
            .lines()
            .find(|l| l.split_whitespace().next() == Some(n))
            .unwrap_or_else(|| panic!("row {n} in {table}"))
            .split_whitespace()
            .nth(1)
            .unwrap()
            .to_string()
    };
    assert_eq!(row("3"), "4F");
    assert_eq!(row("4"), "4T");
    assert_eq!(row("5"), "4B");
    assert_eq!(row("1"), "0");
    // order 0 and the swings, no warning at these small swings
    assert!(table.contains("order 0, the loads' mean"), "{table}");
    assert!(table.contains("mu'' = -6.1792e1 rad/s^2"), "{table}");
    assert!(
        table.contains("absorber swings on their circular paths"),
        "{table}"
    );
    assert!(
        !table.contains("half-turn") && !table.contains("NaN"),
        "{table}"
    );
    let out = cpva(&["response", "examples/four-bladed-3-5.toml", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["schema"], "cpva-response");
    assert_eq!(v["version"], 1);
    let orders = v["orders"].as_array().unwrap();
    let at = |n: f64| orders.iter().find(|o| o["order"] == n).unwrap();
    // the groups at 3 and 5 hold the rotor exactly still there
    for n in [3.0, 5.0] {
        assert_eq!(at(n)["response"]["rotor"]["translation"], 0.0);
        assert!(at(n)["locked"]["translation"].as_f64().unwrap() > 1e-6);
        assert_eq!(at(n)["response"]["free"], 1);
    }
    // order 1 (the term Eqs. (4)-(5) omit) is not cancelled
    let one = at(1.0);
    assert_eq!(
        one["response"]["rotor"]["translation"],
        one["locked"]["translation"]
    );
    // the swing of the order-5 group at order 5 is its absorbers' |s| / r
    let s5 = &at(5.0)["response"]["absorbers"][4];
    let arc = s5[0].as_f64().unwrap().hypot(s5[1].as_f64().unwrap());
    let group = &v["swings"][1];
    assert_eq!(group["name"], "groups[1]");
    let five = group["orders"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["order"] == 5.0)
        .unwrap();
    let r = 0.25 / 25.0;
    assert!((five["swing"].as_f64().unwrap() - arc / r).abs() < 1e-12 * arc / r);
    assert_eq!(at(5.0)["fixed_frame"], "4B");
    assert!(v["mean"]["acceleration"].as_f64().unwrap() < 0.0);
}

#[test]
fn response_warns_where_the_swings_leave_the_linear_range() {
    // undamped, near exact tuning about its offset equilibrium: the linear
    // answer needs swings no circular path allows
    let out = cpva(&["response", "examples/four-bladed-imperfect.toml"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    assert!(
        table.contains("warning: absorbers[0] swings up to")
            && table.contains("past the half-turn of its circular path"),
        "{table}"
    );
    // never a NaN, in text or JSON, on any example
    for example in std::fs::read_dir("examples").unwrap() {
        let path = example.unwrap().path();
        for json in [false, true] {
            let mut args = vec!["response", path.to_str().unwrap()];
            if json {
                args.push("--json");
            }
            let out = cpva(&args);
            let all = text(&out.stdout) + &text(&out.stderr);
            assert!(
                !all.contains("NaN") && !all.contains("inf"),
                "{path:?}: {all}"
            );
        }
    }
}

#[test]
fn the_imperfect_example_responds_about_its_offset_and_keeps_a_residual() {
    // one absorber 2 % heavier, one a degree off: both groups of four lose
    // their exact cancellation (x-imbalance), to about 2 % of the locked
    // rotor's translation, as the example's header says
    let out = cpva(&["response", "examples/four-bladed-imperfect.toml", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    let q0 = v["equilibrium"].as_array().expect("an offset equilibrium");
    assert!(q0[0].as_f64().unwrap().hypot(q0[1].as_f64().unwrap()) > 1e-7);
    let orders = v["orders"].as_array().unwrap();
    for n in [3.0, 5.0] {
        let at = orders.iter().find(|o| o["order"] == n).unwrap();
        let ratio = at["response"]["rotor"]["translation"].as_f64().unwrap()
            / at["locked"]["translation"].as_f64().unwrap();
        assert!((0.01..0.04).contains(&ratio), "order {n}: {ratio}");
    }
}

#[test]
fn response_refuses_what_it_cannot_solve_with_the_reason() {
    let out = cpva(&["response", "examples/four-bladed-4.toml"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("no [substructures]"));
    let dir = scratch("unbalanced");
    let file = dir.join("one.toml");
    std::fs::write(
        &file,
        "[rotor]\nmass = 1.0\ninertia = 1.0\nbearing_stiffness = 100.0\nspeed = 3.0\n\n\
         [[absorbers]]\nmass = 0.1\npivot_radius = 0.3\npath_radius = 0.1\nangle_deg = 0.0\n\n\
         [substructures]\nn = 3\nradius = 1.0\np = [0.0, 1.0]\nq = [0.0, 0.0]\ns = [0.0, 0.0]\nt = [0.0, 0.0]\n",
    )
    .unwrap();
    // an unbalanced layout responds about its relative equilibrium
    let out = cpva(&["response", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("not balanced: the response is about the relative equilibrium"),
        "{}",
        text(&out.stdout)
    );
    // but not with a damped bearing, which drags on the offset rotor
    let damped = dir.join("damped.toml");
    let body = std::fs::read_to_string(&file).unwrap();
    std::fs::write(
        &damped,
        body.replace("speed = 3.0\n", "speed = 3.0\nbearing_damping = 0.5\n"),
    )
    .unwrap();
    let out = cpva(&["response", damped.to_str().unwrap()]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("not balanced") && stderr.contains("rotor.bearing_damping = 0.5"),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sweep_writes_csv_json_and_a_plot_it_may_replace() {
    let args = [
        "sweep",
        "examples/four-bladed-3-5.toml",
        "--group",
        "0",
        "--orders",
        "2..4",
        "--points",
        "5",
    ];
    let out = cpva(&args);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let csv = text(&out.stdout);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 6, "{csv}");
    assert!(lines[0].starts_with("tuning_order,translation_1_m,rotation_1_rad,translation_3_m"));
    // at the tuning order 3 the translation at order 3 is exactly zero
    let row: Vec<&str> = lines[3].split(',').collect();
    assert_eq!(row[0], "3");
    assert_eq!(row[3].parse::<f64>().unwrap(), 0.0);
    let row: Vec<&str> = lines[1].split(',').collect();
    assert!(row[3].parse::<f64>().unwrap() > 0.0);
    let mut json = args.to_vec();
    json.push("--json");
    let v: serde_json::Value = serde_json::from_slice(&cpva(&json).stdout).unwrap();
    assert_eq!(v["schema"], "cpva-sweep");
    assert_eq!(v["points"].as_array().unwrap().len(), 5);

    let dir = scratch("sweep-plot");
    let plot = dir.join("sweep.svg");
    let mut with_plot = args.to_vec();
    with_plot.extend(["--plot", plot.to_str().unwrap()]);
    let out = cpva(&with_plot);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("<svg") && svg.contains("translation at order 3"));
    // its own figure is replaced, a user's file is not
    assert_eq!(cpva(&with_plot).status.code(), Some(0));
    std::fs::write(&plot, "my notes").unwrap();
    let out = cpva(&with_plot);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("not written by cpva sweep"));
    assert_eq!(std::fs::read_to_string(&plot).unwrap(), "my notes");
    assert!(
        out.stdout.is_empty(),
        "nothing written when the plot is refused"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sweep_names_the_bad_argument() {
    // a group the file does not have is the file's error (1); a range or
    // count no file could serve is a usage error (2)
    for (args, code, needle) in [
        (vec!["--group", "7", "--orders", "2..4"], 1, "--group 7"),
        (
            vec!["--group", "0", "--orders", "4..2"],
            2,
            "below the last",
        ),
        (vec!["--group", "0", "--orders", "0..4"], 2, "[0.01, 1000]"),
        (
            vec!["--group", "0", "--orders", "2..4", "--points", "1"],
            2,
            "--points",
        ),
        (
            vec!["--group", "0", "--orders", "2..4", "--points", "0"],
            2,
            "from 2 to 1000000",
        ),
    ] {
        let mut full = vec!["sweep", "examples/four-bladed-3-5.toml"];
        full.extend(args);
        let out = cpva(&full);
        assert_eq!(out.status.code(), Some(code), "{full:?}");
        assert!(
            text(&out.stderr).contains(needle),
            "{full:?}: {}",
            text(&out.stderr)
        );
    }
    let out = cpva(&[
        "sweep",
        "examples/four-bladed-3-5.toml",
        "--group",
        "0",
        "--orders",
        "2-4",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("expected A..B"));
}

#[test]
fn modes_lists_types_and_counts_and_its_json_has_a_schema() {
    let out = cpva(&["modes", "examples/four-bladed-3-5.toml"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    assert!(
        table.contains("4 rotational, 12 translational, 4 absorber, 0 mixed"),
        "{table}"
    );
    let out = cpva(&["modes", "examples/four-bladed-3-5.toml", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["schema"], "cpva-modes");
    assert_eq!(v["version"], 1);
    let modes = v["modes"].as_array().unwrap();
    // half of the 2n - 2 modes, n = 3 + 8
    assert_eq!(modes.len(), 10);
    assert!(v["campbell"].is_null());
    for m in modes {
        let kind = m["kind"].as_str().unwrap();
        let f = &m["forcing"];
        let roundoff = m["roundoff"].as_f64().unwrap();
        let reached = |load: &str| f[load].as_f64().unwrap() > roundoff;
        match kind {
            // a translational mode is reached by the force of its own whirl
            // only, never by the torque; a rotational one by the torque only
            "translational" => {
                let own = if m["sigma"] == 1.0 { "plus" } else { "minus" };
                let other = if own == "plus" { "minus" } else { "plus" };
                assert!(reached(own) && !reached(other) && !reached("torque"), "{m}");
            }
            "rotational" => assert!(reached("torque") && !reached("plus") && !reached("minus")),
            "absorber" => {
                assert!(!reached("torque") && !reached("plus") && !reached("minus"));
                // at the group's order
                let order = m["order"].as_f64().unwrap();
                assert!((order - 3.0).abs() < 1e-9 || (order - 5.0).abs() < 1e-9);
            }
            other => panic!("a {other} mode"),
        }
        assert_eq!(m["shape"].as_array().unwrap().len(), 11);
    }
}

/// An unevenly spaced but balanced group (two opposite pairs 80 degrees
/// apart): the types and counts of an evenly spaced group of four, and its
/// translational modes whirl on ellipses, so both whirls of a force reach
/// each of them (claim x-uneven-types; the book quotes this).
#[test]
fn modes_of_an_uneven_balanced_group_keep_their_types() {
    let out = cpva(&["modes", "examples/four-bladed-uneven-balanced.toml"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    assert!(
        table.contains("2 rotational, 8 translational, 2 absorber, 0 mixed"),
        "{table}"
    );
    let out = cpva(&[
        "modes",
        "examples/four-bladed-uneven-balanced.toml",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    let mut translational = 0;
    for m in v["modes"].as_array().unwrap() {
        let f = &m["forcing"];
        let roundoff = m["roundoff"].as_f64().unwrap();
        let reached = |load: &str| f[load].as_f64().unwrap() > roundoff;
        match m["kind"].as_str().unwrap() {
            "translational" => {
                translational += 1;
                assert!(
                    reached("plus") && reached("minus") && !reached("torque"),
                    "{m}"
                );
            }
            "rotational" => assert!(reached("torque") && !reached("plus") && !reached("minus")),
            "absorber" => assert!(!reached("torque") && !reached("plus") && !reached("minus")),
            other => panic!("a {other} mode"),
        }
    }
    assert_eq!(translational, 4);
    // unbalanced (the third absorber at 185 degrees): its modes about the
    // relative equilibrium, every one mixed
    let out = cpva(&["modes", "examples/four-bladed-uneven.toml", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert!(v["equilibrium"].as_array().is_some_and(|q| q[0] != 0.0));
    assert_eq!(v["counts"]["mixed"], 12);
}

#[test]
fn modes_lists_the_damped_model_with_decay_rates() {
    let out = cpva(&["modes", "examples/four-bladed-damped.toml", "--damped"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    assert!(table.starts_with("modes of the damped model"), "{table}");
    assert!(table.contains("decays: -Re lambda"), "{table}");
    let out = cpva(&[
        "modes",
        "examples/four-bladed-damped.toml",
        "--damped",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["damped"], true);
    for m in v["modes"].as_array().unwrap() {
        assert!(
            m["growth"].as_f64().unwrap() < 0.0,
            "every mode decays: {m}"
        );
    }
    // the undamped listing of the same file has no decay
    let out = cpva(&["modes", "examples/four-bladed-damped.toml", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["damped"], false);
    for m in v["modes"].as_array().unwrap() {
        assert_eq!(m["growth"], 0.0, "{m}");
    }
    // the Campbell diagram is of the undamped model
    let out = cpva(&[
        "modes",
        "examples/four-bladed-damped.toml",
        "--damped",
        "--speeds",
        "1..2",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("cannot be used with"));
}

#[test]
fn modes_draws_a_campbell_diagram_it_may_replace() {
    let dir = scratch("modes-plot");
    let plot = dir.join("campbell.svg");
    let args = [
        "modes",
        "examples/four-bladed-3-5.toml",
        "--speeds",
        "10..200",
        "--points",
        "7",
        "--plot",
        plot.to_str().unwrap(),
        "--json",
    ];
    let out = cpva(&args);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let points = v["campbell"]["points"].as_array().unwrap();
    assert_eq!(points.len(), 7);
    assert_eq!(points[0]["speed"], 10.0);
    assert_eq!(points[0]["modes"].as_array().unwrap().len(), 10);
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("<svg") && svg.contains("rotational modes"));
    // the loads' orders, the tuning orders and the operating speed
    for line in [
        "3 Ω: tuning of group 1; loads at N − 1",
        "4 Ω: loads at N",
        "5 Ω: tuning of group 2; loads at N + 1",
        "operating speed Ω = 30 rad/s",
    ] {
        assert!(svg.contains(line), "{line}");
    }
    // its own figure is replaced, and so is a sweep's; a user's file is not
    assert_eq!(cpva(&args).status.code(), Some(0));
    std::fs::write(&plot, "my notes").unwrap();
    let out = cpva(&args);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("not replaced"));
    assert_eq!(std::fs::read_to_string(&plot).unwrap(), "my notes");
    assert!(
        out.stdout.is_empty(),
        "nothing written when the plot is refused"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn modes_names_the_bad_argument() {
    for (args, code, needle) in [
        (vec!["--speeds", "0..10", "--json"], 2, "positive"),
        (vec!["--speeds", "20..10", "--json"], 2, "below the last"),
        (
            vec!["--speeds", "1..10", "--points", "1", "--json"],
            2,
            "--points",
        ),
        (vec!["--speeds", "1..10"], 2, "give --plot"),
        (vec!["--plot", "x.svg"], 2, "--speeds"),
        (vec!["--speeds", "1-10", "--json"], 2, "expected A..B"),
    ] {
        let mut full = vec!["modes", "examples/four-bladed-3-5.toml"];
        full.extend(args);
        let out = cpva(&full);
        assert_eq!(out.status.code(), Some(code), "{full:?}");
        assert!(
            text(&out.stderr).contains(needle),
            "{full:?}: {}",
            text(&out.stderr)
        );
    }
    // an unbalanced layout is listed about its relative equilibrium, and
    // its damped model refused with the reason once a bearing damper
    // leaves it none
    let dir = scratch("modes-unbalanced");
    let file = dir.join("one.toml");
    let layout = "[rotor]\nmass = 1.0\ninertia = 1.0\nbearing_stiffness = 100.0\nspeed = 3.0\n\n\
         [[absorbers]]\nmass = 0.1\npivot_radius = 0.3\npath_radius = 0.1\nangle_deg = 0.0\n";
    std::fs::write(&file, layout).unwrap();
    let out = cpva(&["modes", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("linearized about its relative equilibrium q0"),
        "{}",
        text(&out.stdout)
    );
    std::fs::write(
        &file,
        layout.replace("speed = 3.0\n", "speed = 3.0\nbearing_damping = 0.5\n"),
    )
    .unwrap();
    // the undamped model leaves the damper out, as for a balanced layout
    let out = cpva(&["modes", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let out = cpva(&["modes", file.to_str().unwrap(), "--damped"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("rotor.bearing_damping = 0.5")
            && text(&out.stderr).contains("no relative equilibrium"),
        "{}",
        text(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn simulate_writes_a_time_history_as_csv_json_and_a_plot() {
    let args = [
        "simulate",
        "examples/four-bladed-damped.toml",
        "--revolutions",
        "2",
        "--samples",
        "16",
    ];
    let out = cpva(&args);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let csv = text(&out.stdout);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "t_s,x_m,y_m,mu_rad,s1_m,s2_m,s3_m,s4_m");
    assert_eq!(
        lines.len(),
        1 + 2 * 16 + 1,
        "a header, the start and 32 samples"
    );
    let last: Vec<f64> = lines[33].split(',').map(|v| v.parse().unwrap()).collect();
    let period = std::f64::consts::TAU / 30.0;
    assert!((last[0] - 2.0 * period).abs() < 1e-9, "{}", last[0]);
    assert!(
        last[1..].iter().any(|v| *v != 0.0),
        "the loads move the rotor"
    );
    let mut json = args.to_vec();
    json.push("--json");
    let out = cpva(&json);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["schema"], "cpva-simulate");
    assert_eq!(v["version"], 1);
    assert_eq!(v["coordinates"].as_array().unwrap().len(), 7);
    assert_eq!(v["t"].as_array().unwrap().len(), 33);
    assert_eq!(v["qd"].as_array().unwrap().len(), 33);
    // the drive torque balances the loads' mean, N L S_0 = 4 * 0.5 * 1
    assert!((v["drive_torque"].as_f64().unwrap() - 2.0).abs() < 1e-12);

    let dir = scratch("simulate-plot");
    let plot = dir.join("history.svg");
    let mut with_plot = args.to_vec();
    with_plot.extend(["--plot", plot.to_str().unwrap(), "-q"]);
    let out = cpva(&with_plot);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.starts_with("<!-- written by cpva simulate -->"));
    // one quantity per panel, each with its unit
    for axis in ["translation |x + i y| (m)", "rotation μ (rad)"] {
        assert!(svg.contains(axis), "{axis}");
    }
    std::fs::write(&plot, "my notes").unwrap();
    let out = cpva(&with_plot);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("not replaced"));
    assert_eq!(std::fs::read_to_string(&plot).unwrap(), "my notes");
    assert!(out.stdout.is_empty());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn simulate_names_the_bad_argument() {
    for (extra, needle) in [
        (vec!["--revolutions", "0"], "positive"),
        (vec!["--revolutions", "NaN"], "positive"),
        (vec!["--revolutions", "1e9"], "at most"),
        (vec!["--revolutions", "2", "--samples", "2"], "4..=4096"),
        (
            vec!["--revolutions", "2", "--rtol", "0.1"],
            "between 1e-14 and 1e-3",
        ),
    ] {
        let mut full = vec!["simulate", "examples/four-bladed-damped.toml"];
        full.extend(extra);
        let out = cpva(&full);
        assert_eq!(out.status.code(), Some(2), "{full:?}");
        assert!(
            text(&out.stderr).contains(needle),
            "{full:?}: {}",
            text(&out.stderr)
        );
    }
    // a file without loads has nothing to drive it
    let out = cpva(&[
        "simulate",
        "examples/four-bladed-4.toml",
        "--revolutions",
        "1",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("no [substructures]"),
        "{}",
        text(&out.stderr)
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn derive_symbolic_prints_the_derivation_for_every_n() {
    let out = cpva(&["derive", "eq04", "--symbolic"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let t = text(&out.stdout);
    assert!(t.contains("rewrite on index sets"), "{t}");
    assert!(t.contains("N >= 3: the net load"), "{t}");
    assert!(
        t.contains("derived minus printed, for every j, N = 2"),
        "{t}"
    );
    let v: serde_json::Value =
        serde_json::from_slice(&cpva(&["derive", "eq07", "--symbolic", "--json"]).stdout)
            .expect("JSON");
    assert_eq!(v["instances"], 1);
    assert_eq!(v["printed_failures"], 0);
    // a claim with an exact check for N = 1..=64 only
    let out = cpva(&["derive", "eq03", "--symbolic"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = text(&out.stderr);
    assert!(stderr.contains("no derivation for every N"), "{stderr}");
    for id in ["eq04", "eq05", "eq07", "eq17", "eq18", "eq22", "eq23"] {
        assert!(stderr.contains(id), "lists {id}: {stderr}");
    }
    assert!(out.stdout.is_empty());
}

#[test]
fn a_file_outside_what_the_solvers_serve_is_refused_by_its_field() {
    let dir = scratch("ranges");
    let base = std::fs::read_to_string("examples/four-bladed-3-5.toml").unwrap();
    for (from, to, needle) in [
        (
            "speed = 30.0 ",
            "speed = 1e-12 ",
            "rotor.speed: must lie between",
        ),
        (
            "speed = 30.0 ",
            "speed = 1e11 ",
            "rotor.speed: must lie between",
        ),
        (
            "tuning_order = 3.0 ",
            "tuning_order = 0.001 ",
            "groups[0].tuning_order: must lie between",
        ),
    ] {
        assert!(base.contains(from), "{from}");
        let file = dir.join("f.toml");
        std::fs::write(&file, base.replacen(from, to, 1)).unwrap();
        for command in ["response", "modes", "model"] {
            let out = cpva(&[command, file.to_str().unwrap()]);
            let stderr = text(&out.stderr);
            assert_eq!(out.status.code(), Some(1), "{command} {to}: {stderr}");
            assert!(stderr.contains(needle), "{command} {to}: {stderr}");
            assert!(out.stdout.is_empty(), "{command} {to}");
        }
    }
    // the ends of the speed range are served: no NaN, no internal message
    let critical = (1.0e6f64 / 53.6).sqrt();
    // (just inside each end)
    for (ratio, inside) in [(1.0e-3, 1.0 + 1e-9), (1.0e3, 1.0 - 1e-9)] {
        let file = dir.join("edge.toml");
        let speed = format!("speed = {:e} ", ratio * critical * inside);
        std::fs::write(&file, base.replacen("speed = 30.0 ", &speed, 1)).unwrap();
        for command in ["response", "modes"] {
            let out = cpva(&[command, file.to_str().unwrap()]);
            let all = text(&out.stdout) + &text(&out.stderr);
            assert_eq!(out.status.code(), Some(0), "{command} at {ratio}: {all}");
            assert!(
                !all.contains("NaN") && !all.contains("not resolved"),
                "{command} at {ratio}: {all}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn simulate_holds_its_speed_by_default_and_starts_from_a_swing() {
    let base = [
        "simulate",
        "examples/four-bladed-damped.toml",
        "--revolutions",
        "2",
        "--json",
        "-q",
    ];
    let out = cpva(&base);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["drive"], "speed");
    assert_eq!(v["governor"]["rate"], 1.5);
    let mut torque = base.to_vec();
    torque.extend(["--drive", "torque"]);
    let v: serde_json::Value = serde_json::from_slice(&cpva(&torque).stdout).unwrap();
    assert_eq!(v["drive"], "torque");
    assert!(v["governor"].is_null());
    // a free vibration from a swing: no substructures needed
    let free = [
        "simulate",
        "examples/four-bladed-4.toml",
        "--revolutions",
        "1",
        "--start",
        "0.1",
        "--json",
        "-q",
    ];
    let out = cpva(&free);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let q0 = v["q"][0].as_array().unwrap();
    let r = 0.3 / 16.0;
    assert!((q0[3].as_f64().unwrap() - 0.1 * r).abs() < 1e-15, "{q0:?}");
    assert_eq!(q0[0], 0.0);
    // without a swing that file has nothing to drive it
    let out = cpva(&free[..4]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("no [substructures]"));
    // a swing past what a circular path allows is a usage error
    let out = cpva(&[
        "simulate",
        "examples/four-bladed-4.toml",
        "--revolutions",
        "1",
        "--start",
        "4",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn tolerance_ranks_the_imperfections_of_a_users_file() {
    // the undamped two groups of four at 3 and 5: razor-edge; a spread of
    // orders is of first order, a mass or angle error of an even group does
    // not vanish with the error (claim x-imbalance)
    let out = cpva(&[
        "tolerance",
        "examples/four-bladed-3-5.toml",
        "--spread",
        "order=0.5%,mass=1%,angle=0.2deg",
        "--samples",
        "8",
        "--json",
        "-q",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["schema"], "cpva-tolerance");
    assert_eq!(v["undamped"], true);
    let kinds = v["kinds"].as_array().unwrap();
    let names: Vec<&str> = kinds.iter().map(|k| k["kind"].as_str().unwrap()).collect();
    assert_eq!(names, ["order", "mass", "angle", "all"]);
    let orders = |k: usize| kinds[k]["orders"].as_array().unwrap().clone();
    let at: Vec<f64> = orders(0)
        .iter()
        .map(|o| o["order"].as_f64().unwrap())
        .collect();
    assert_eq!(at, [3.0, 5.0]);
    for o in orders(0) {
        let p = o["exponent"].as_f64().unwrap();
        assert!((p - 1.0).abs() < 0.1, "orders: first order, {p}");
        assert_eq!(o["residuals"].as_array().unwrap().len(), 8);
        assert!(o["median"].as_f64().unwrap() > 0.0);
    }
    for o in orders(1) {
        let p = o["exponent"].as_f64().unwrap();
        assert!(p.abs() < 0.1, "masses of an even group: not vanishing, {p}");
    }
    // the same seed gives the same draws; another seed others
    let again = cpva(&[
        "tolerance",
        "examples/four-bladed-3-5.toml",
        "--spread",
        "order=0.5%,mass=1%,angle=0.2deg",
        "--samples",
        "8",
        "--json",
        "-q",
    ]);
    assert_eq!(again.stdout, out.stdout);
    let other = cpva(&[
        "tolerance",
        "examples/four-bladed-3-5.toml",
        "--spread",
        "order=0.5%,mass=1%,angle=0.2deg",
        "--samples",
        "8",
        "--json",
        "-q",
        "--seed",
        "7",
    ]);
    assert_ne!(other.stdout, out.stdout);
    // the table ranks the kinds and says the layout is razor-edge
    let out = cpva(&[
        "tolerance",
        "examples/four-bladed-3-5.toml",
        "--spread",
        "order=0.5%,mass=1%",
        "--samples",
        "8",
        "-q",
    ]);
    let t = text(&out.stdout);
    assert!(
        t.contains("razor-edge") && t.contains("ranked by the largest median residual"),
        "{t}"
    );
    assert!(
        t.contains("does not vanish") && t.contains("first order"),
        "{t}"
    );
    // a damped bearing: mass errors unbalance the rotor and are refused by
    // name, the orders studied with the file's damping
    let out = cpva(&[
        "tolerance",
        "examples/four-bladed-damped.toml",
        "--spread",
        "order=1%,mass=1%",
        "--samples",
        "4",
        "-q",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let t = text(&out.stdout);
    assert!(
        t.contains("mass  refused") && t.contains("bearing is damped"),
        "{t}"
    );
    assert!(!t.contains("razor-edge"), "{t}");
    // usage errors
    for (spread, needle) in [("pivot=1%", "unknown kind"), ("order=1%,order=2%", "twice")] {
        let out = cpva(&[
            "tolerance",
            "examples/four-bladed-3-5.toml",
            "--spread",
            spread,
        ]);
        assert_eq!(out.status.code(), Some(2));
        assert!(text(&out.stderr).contains(needle), "{}", text(&out.stderr));
    }
    // a file with nothing tuned to a forced order
    let out = cpva(&[
        "tolerance",
        "examples/four-bladed-4.toml",
        "--spread",
        "order=1%",
    ]);
    assert_eq!(out.status.code(), Some(1));
}

/// A fuzz over the accepted extremes of a system file: each field of
/// `examples/four-bladed-dissimilar.toml` at each end of what the file check
/// accepts (masses, inertia, stiffness and lengths 1e-12 and 1e12 SI, an
/// order 1e-2 and 1e3, angles of a million degrees, one absorber in a
/// group), one at a time and in seeded combinations. `model`, `modes` and
/// `response` either answer (exit 0, no `NaN` or `inf` in what they print)
/// or refuse in the file's terms (exit 1, naming a field or the layout,
/// nothing on standard output); never a panic.
#[test]
fn every_accepted_extreme_is_served_or_refused_in_the_files_terms() {
    let dir = scratch("extremes");
    // the four-bladed example with two dissimilar blades (its deviations'
    // fields at their ends too)
    let base = std::fs::read_to_string("examples/four-bladed-dissimilar.toml").unwrap();
    // (the line's start, its occurrence, the two ends)
    let fields: [(&str, usize, [&str; 2]); 13] = [
        ("mass =", 0, ["1e-12", "1e12"]),
        ("inertia =", 0, ["1e-12", "1e12"]),
        ("bearing_stiffness =", 0, ["1e-12", "1e12"]),
        ("mass =", 1, ["1e-12", "1e12"]),
        ("pivot_radius =", 0, ["1e-12", "1e12"]),
        ("tuning_order =", 0, ["0.01", "1000.0"]),
        ("offset_deg =", 0, ["1e6", "-1e6"]),
        ("count =", 0, ["1", "1000"]),
        ("radius =", 0, ["1e-12", "1e12"]),
        ("n =", 0, ["1", "1000"]),
        ("speed =", 0, ["1e-12", "1e12"]),
        ("amplitude =", 0, ["0.0", "1000.0"]),
        ("lag_deg =", 0, ["-360.0", "360.0"]),
    ];
    let with = |choice: &[Option<usize>]| -> String {
        let mut seen = vec![0usize; fields.len()];
        base.lines()
            .map(|line| {
                for (f, (start, nth, ends)) in fields.iter().enumerate() {
                    if line.starts_with(start) {
                        let k = seen[f];
                        seen[f] += 1;
                        if k == *nth
                            && let Some(end) = choice[f]
                        {
                            return format!("{start} {}", ends[end]);
                        }
                    }
                }
                line.to_string()
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    let mut files = Vec::new();
    for f in 0..fields.len() {
        for end in 0..2 {
            let mut choice = vec![None; fields.len()];
            choice[f] = Some(end);
            files.push(choice);
        }
    }
    // seeded combinations: each field at its base value or one end
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    for _ in 0..12 {
        let choice: Vec<Option<usize>> = (0..fields.len())
            .map(|_| {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                match (state >> 33) % 4 {
                    0 => Some(0),
                    1 => Some(1),
                    _ => None,
                }
            })
            .collect();
        files.push(choice);
    }
    let mut answered = 0;
    for (k, choice) in files.iter().enumerate() {
        let contents = with(choice);
        // every layout here is balanced but for a group of one absorber
        let single = choice[7] == Some(0);
        let file = dir.join(format!("f{k}.toml"));
        std::fs::write(&file, &contents).unwrap();
        for command in ["model", "modes", "response"] {
            let out = cpva(&[command, file.to_str().unwrap()]);
            let stdout = text(&out.stdout);
            let stderr = text(&out.stderr);
            let case = format!("{command} on\n{contents}\n{stderr}");
            assert!(!stderr.contains("panicked"), "{case}");
            match out.status.code() {
                Some(0) => {
                    answered += 1;
                    for bad in ["NaN", "inf"] {
                        assert!(!stdout.contains(bad), "{bad} in {case}\n{stdout}");
                    }
                    if command == "modes" {
                        assert_eq!(
                            stdout.contains("the layout is unbalanced"),
                            single,
                            "balanced unless a group has one absorber: {case}\n{stdout}"
                        );
                    }
                }
                Some(1) => {
                    assert!(stdout.is_empty(), "{case}");
                    assert!(
                        [
                            "rotor.",
                            "groups[",
                            "absorbers[",
                            "substructures.",
                            "the layout"
                        ]
                        .iter()
                        .any(|n| stderr.contains(n)),
                        "a refusal names a field or the layout: {case}"
                    );
                }
                other => panic!("exit {other:?}: {case}"),
            }
        }
    }
    // most of the extremes are served, not refused
    assert!(answered > files.len(), "{answered} answers");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every claim names a printed equation: its own, the one its sentence
/// follows (`after Eq. (18)`), or for a claim beyond the paper the one it
/// extends; `cpva list --equation N` finds them all, and says so when none
/// names N.
#[test]
fn list_finds_every_claim_on_an_equation() {
    for claim in cpva::proofs::catalogue() {
        let m = claim.meta();
        assert!(
            !m.source.equations().is_empty(),
            "{} names no equation: {:?}",
            m.id,
            m.source.equation
        );
    }
    let out = cpva(&["list", "--equation", "18"]);
    assert_eq!(out.status.code(), Some(0));
    let listed: Vec<String> = text(&out.stdout)
        .lines()
        .map(|l| l.split_whitespace().next().unwrap_or("").to_string())
        .collect();
    let expected: Vec<&str> = cpva::proofs::catalogue()
        .iter()
        .filter(|c| c.meta().source.equations().contains(&18))
        .map(|c| c.meta().id)
        .collect();
    assert_eq!(listed, expected);
    for id in [
        "eq18",
        "s3-translation-tuning",
        "s3-single-group",
        "x-mistuning",
    ] {
        assert!(
            listed.iter().any(|l| l == id),
            "{id} on Eq. (18): {listed:?}"
        );
    }
    assert!(!listed.iter().any(|l| l == "eq04"), "{listed:?}");
    let out = cpva(&["list", "--equation", "9"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    assert!(text(&out.stderr).contains("no claim names Eq. (9)"));
    let out = cpva(&["list", "--equation", "x"]);
    assert_eq!(out.status.code(), Some(2));
}
