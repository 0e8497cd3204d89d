//! `cpva book`: the mdbook in `book/`, built in process, with a
//! preprocessor that fills the chapters' directives from the catalogue.
//!
//! Directives (one per line or inline):
//!
//! - `{{#claim ID}}`: the claim's statement, printed form, correction,
//!   what was compared, cases, worst residual against tolerance, verdict and
//!   negative controls. Every claim of the catalogue must appear exactly
//!   once in the book.
//! - `{{#claims-table}}`: one line per claim.
//! - `{{#coverage}}`: the coverage map of the paper ([`Inputs::coverage`]).
//! - `{{#errata}}`: every erratum with its counterexample.
//! - `{{#plot NAME}}`: one of [`Inputs::figures`], drawn as SVG by
//!   [`super::plots`].
//! - `{{#cli-help SUBCOMMAND}}`: the command line's help text.
//! - `{{#derivation ID}}`: the steps of a claim's exact derivation.
//!
//! mdbook's own `{{#include ...}}`, `{{#rustdoc_include ...}}`,
//! `{{#playground ...}}` and `{{#title ...}}` are left to mdbook; any other
//! directive stops the build. After the directives, `$...$` and `$$...$$`
//! become MathML.

use super::{RESIDUAL_DIGITS, math, plots, round_sig, value};
use crate::claim::{ClaimReport, ControlVerdict, RunConfig, Verdict};
use mdbook_driver::MDBook;
use mdbook_driver::book::{Book, BookItem};
use mdbook_preprocessor::errors::Error;
use mdbook_preprocessor::{Preprocessor, PreprocessorContext};
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Name of the in-process preprocessor.
pub const PREPROCESSOR: &str = "cpva-evidence";

const MDBOOK_DIRECTIVES: &[&str] = &["include", "rustdoc_include", "playground", "title"];

/// What a build produced.
#[derive(Debug, Clone)]
pub struct BookSummary {
    /// The output folder.
    pub out: PathBuf,
    /// Chapters processed.
    pub chapters: usize,
    /// Claims shown.
    pub claims: usize,
    /// Plots drawn.
    pub plots: usize,
    /// HTML files whose internal links were checked.
    pub pages: usize,
}

impl fmt::Display for BookSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "book written to {} ({} chapters, {} claims, {} plots, {} pages with internal links checked); open {}",
            self.out.display(),
            self.chapters,
            self.claims,
            self.plots,
            self.pages,
            self.out.join("index.html").display()
        )
    }
}

/// Everything a book shows, finished before it is built: the claims'
/// reports, the coverage map, the figures, and the command line's help
/// pages (`""` for the top level, then each subcommand by name).
pub struct Inputs {
    /// The catalogue's reports.
    pub reports: Vec<ClaimReport>,
    /// The coverage map.
    pub coverage: Vec<crate::claim::coverage::Item>,
    /// The figures a chapter may ask for.
    pub figures: Vec<crate::claim::figure::Figure>,
    /// The help pages.
    pub help: Vec<(String, String)>,
}

struct Evidence {
    inputs: Inputs,
    config: RunConfig,
    shown: Mutex<BTreeMap<String, Vec<String>>>,
    homes: Mutex<BTreeMap<String, String>>,
    plots: Mutex<usize>,
    chapters: Mutex<usize>,
}

impl Evidence {
    fn process(&self, mut book: Book) -> Result<Book, Error> {
        // where each claim is shown, for links from other chapters
        let mut homes = BTreeMap::new();
        for chapter in book.chapters() {
            let page = chapter
                .path
                .as_ref()
                .map(|p| p.with_extension("html").display().to_string())
                .unwrap_or_default();
            for id in directive_args(&chapter.content, "claim") {
                homes.entry(id).or_insert_with(|| page.clone());
            }
        }
        *self.homes.lock().expect("lock") = homes;
        let mut errors = Vec::new();
        book.for_each_mut(|item| {
            if let BookItem::Chapter(chapter) = item {
                *self.chapters.lock().expect("lock") += 1;
                match self.expand(&chapter.name, &chapter.content) {
                    Ok(text) => chapter.content = text,
                    Err(e) => errors.push(format!("chapter '{}': {e}", chapter.name)),
                }
            }
        });
        let shown = self.shown.lock().expect("lock");
        for report in &self.inputs.reports {
            match shown.get(report.id).map(Vec::len) {
                None => errors.push(format!("claim {} is not shown in the book", report.id)),
                Some(1) => {}
                Some(_) => errors.push(format!(
                    "claim {} is shown more than once (in {})",
                    report.id,
                    shown[report.id].join(", ")
                )),
            }
        }
        if errors.is_empty() {
            Ok(book)
        } else {
            Err(Error::msg(errors.join("\n")))
        }
    }
}

/// A `{{#...}}` directive of a chapter, parsed before it is expanded (as
/// mdBook's own `links` preprocessor parses its `LinkType`s).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Directive<'a> {
    /// `{{#claim ID}}`: a claim's statement, forms and evidence.
    Claim(&'a str),
    /// `{{#claims-table}}`: one line per claim.
    ClaimsTable,
    /// `{{#coverage}}`: the coverage map.
    Coverage,
    /// `{{#errata}}`: every erratum.
    Errata,
    /// `{{#plot NAME}}`: a figure.
    Plot(&'a str),
    /// `{{#cli-help SUBCOMMAND}}`: a help page (empty: the top level).
    CliHelp(&'a str),
    /// `{{#derivation ID}}`: an exact derivation's steps.
    Derivation(&'a str),
    /// One of mdBook's own directives (`include`, ...), passed on whole.
    Mdbook(&'a str),
}

impl<'a> Directive<'a> {
    /// Parse the inside of `{{#...}}`: a name and its argument, or an error
    /// that names the directive and lists the known ones.
    pub fn parse(inner: &'a str) -> Result<Self, String> {
        let (name, args) = inner.split_once(char::is_whitespace).unwrap_or((inner, ""));
        let args = args.trim();
        let needs = |what: &str| {
            if args.is_empty() {
                Err(format!("directive '{{{{#{name}}}}}' needs {what}"))
            } else {
                Ok(args)
            }
        };
        Ok(match name {
            "claim" => Directive::Claim(needs("a claim id")?),
            "claims-table" => Directive::ClaimsTable,
            "coverage" => Directive::Coverage,
            "errata" => Directive::Errata,
            "plot" => Directive::Plot(needs("a plot name")?),
            "cli-help" => Directive::CliHelp(args),
            "derivation" => Directive::Derivation(needs("a claim id")?),
            n if MDBOOK_DIRECTIVES.contains(&n) => Directive::Mdbook(inner),
            other => {
                return Err(format!(
                    "unknown directive '{{{{#{other}}}}}' (known: claim, claims-table, coverage, errata, plot, cli-help, derivation, and mdbook's {})",
                    MDBOOK_DIRECTIVES.join(", ")
                ));
            }
        })
    }
}

impl Evidence {
    fn link(&self, id: &str) -> String {
        let homes = self.homes.lock().expect("lock");
        format!(
            "{}#claim-{id}",
            homes.get(id).map(String::as_str).unwrap_or("")
        )
    }

    fn report(&self, id: &str) -> Result<&ClaimReport, String> {
        self.inputs
            .reports
            .iter()
            .find(|r| r.id == id)
            .ok_or_else(|| {
                let ids: Vec<&str> = self.inputs.reports.iter().map(|r| r.id).collect();
                format!("unknown claim '{id}' (valid: {})", ids.join(", "))
            })
    }

    fn expand(&self, chapter: &str, content: &str) -> Result<String, String> {
        let mut out = String::with_capacity(content.len());
        let mut rest = content;
        while let Some(start) = rest.find("{{#") {
            out.push_str(&rest[..start]);
            let after = &rest[start + 3..];
            let end = after
                .find("}}")
                .ok_or_else(|| format!("unclosed directive '{{{{#{}'", first_line(after)))?;
            let inner = after[..end].trim();
            let expansion = match Directive::parse(inner)? {
                Directive::Claim(id) => {
                    let report = self.report(id)?;
                    self.shown
                        .lock()
                        .expect("lock")
                        .entry(report.id.to_string())
                        .or_default()
                        .push(chapter.to_string());
                    claim_block(report, &self.config)?
                }
                Directive::ClaimsTable => claims_table(&self.inputs.reports, &|id| self.link(id)),
                Directive::Coverage => {
                    super::coverage::to_markdown(&self.inputs.coverage, &|id| self.link(id))
                }
                Directive::Errata => {
                    let mut s = errata(&self.inputs.reports, &|id| self.link(id))?;
                    s.push_str(&noted_slips(&self.inputs.coverage));
                    s
                }
                Directive::Plot(name) => {
                    let figure = self
                        .inputs
                        .figures
                        .iter()
                        .find(|f| f.name == name)
                        .ok_or_else(|| {
                            format!(
                                "unknown plot '{name}' (known: {})",
                                self.inputs
                                    .figures
                                    .iter()
                                    .map(|f| f.name)
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )
                        })?;
                    *self.plots.lock().expect("lock") += 1;
                    let svg = plots::render(figure)?;
                    format!("<div class=\"cpva-plot\">\n{}\n</div>\n", svg.trim())
                }
                Directive::CliHelp(subcommand) => {
                    let (_, help) = self
                        .inputs
                        .help
                        .iter()
                        .find(|(name, _)| name == subcommand)
                        .ok_or_else(|| format!("cli-help: no subcommand '{subcommand}'"))?;
                    format!("```text\n{}\n```\n", help.trim_end())
                }
                Directive::Derivation(id) => {
                    let report = self.report(id)?;
                    let exact = report
                        .exact
                        .as_ref()
                        .ok_or_else(|| format!("derivation: claim '{id}' has no exact check"))?;
                    let d = exact.derivation.clone().unwrap_or_default();
                    format!(
                        "\n<details class=\"cpva-derivation\"><summary>Derivation of <code>{id}</code> ({}; <code>cpva derive {id}</code> prints it)</summary>\n\n{}\n</details>\n\n",
                        exact
                            .derivation_instance
                            .clone()
                            .unwrap_or_else(|| "one instance".into()),
                        d.markdown()
                    )
                }
                Directive::Mdbook(inner) => format!("{{{{#{inner}}}}}"),
            };
            out.push_str(&expansion);
            rest = &after[end + 2..];
        }
        out.push_str(rest);
        math::render_markdown_math(&out)
    }
}

fn first_line(s: &str) -> &str {
    s.lines().next().unwrap_or("")
}

/// Text that may hold `$...$` math stays as it is; a bare formula becomes
/// display math.
fn formula(text: &str) -> String {
    if text.contains('$') {
        text.to_string()
    } else {
        format!("\n$${text}$$\n")
    }
}

fn residual(r: &ClaimReport) -> String {
    match (r.worst_residual, r.tolerance) {
        (Some(res), Some(tol)) => format!(
            "{:.*e} (tolerance {:.*e})",
            RESIDUAL_DIGITS - 1,
            round_sig(res, RESIDUAL_DIGITS),
            RESIDUAL_DIGITS - 1,
            round_sig(tol, RESIDUAL_DIGITS)
        ),
        _ if r.exact.is_some() => "0 (exact)".to_string(),
        _ => "none".to_string(),
    }
}

fn claim_block(r: &ClaimReport, config: &RunConfig) -> Result<String, String> {
    if !r.verdict.acceptable() {
        return Err(format!(
            "claim {} has verdict {}: the book shows only claims that hold or are errata ({:?})",
            r.id, r.verdict, r.undecided
        ));
    }
    let mut s = String::new();
    s.push_str(&format!(
        "\n<div class=\"cpva-claim\" id=\"claim-{id}\">\n\n**Claim `{id}`**: {title} ({section}, {eq}). Verdict: **{verdict}**{kind}.\n\n",
        id = r.id,
        title = r.title,
        section = r.source.section,
        eq = if r.source.equation.is_empty() { "text" } else { r.source.equation },
        verdict = r.verdict,
        kind = r
            .erratum
            .as_ref()
            .map(|e| format!(" ({})", e.kind))
            .unwrap_or_default(),
    ));
    s.push_str(&format!("*Checked:* {}\n", formula(r.statement)));
    if let Some(e) = &r.erratum {
        s.push_str(&format!("\n*As printed:* {}\n", formula(e.printed)));
        s.push_str(&format!("\n*Corrected:* {}\n", formula(e.corrected)));
        s.push_str(&format!("\n*Why:* {}\n", e.why));
        s.push_str(&format!(
            "\n*Declared difference* ({}): {}\n",
            super::declared_evidence(r),
            formula(e.difference)
        ));
    }
    s.push_str("\n| evidence | |\n|---|---|\n");
    s.push_str(&format!("| reference | {} |\n", r.reference));
    s.push_str(&format!("| candidate | {} |\n", r.candidate));
    if r.controls.is_empty() && r.exact.is_some() {
        s.push_str(&format!("| instances | {} (exact) |\n", r.cases));
    } else {
        s.push_str(&format!(
            "| cases | {} (seed {}, {} drawn per claim) |\n",
            r.cases, config.seed, config.cases
        ));
    }
    s.push_str(&format!("| worst residual | {} |\n", residual(r)));
    if let Some(x) = &r.exact {
        s.push_str(&format!("| exact check | {} |\n", x.description));
        s.push_str(&format!(
            "| exact result | printed form {} on {} of {} instances{} |\n",
            if x.printed_failures == 0 {
                "identical"
            } else {
                "differs"
            },
            if x.printed_failures == 0 {
                x.instances
            } else {
                x.printed_failures
            },
            x.instances,
            if r.erratum.is_some() {
                "; corrected form identical on all"
            } else {
                ""
            }
        ));
    }
    if let Some(e) = r.erratum.as_ref().filter(|e| e.printed_cases > 0) {
        let example = e
            .counterexample
            .as_ref()
            .map(|c| {
                format!(
                    "; e.g. {}: reference {}, printed {}",
                    c.component,
                    value(c.reference),
                    value(c.candidate)
                )
            })
            .unwrap_or_default();
        s.push_str(&format!(
            "| printed form | fails on {} of {} cases{} |\n",
            e.printed_failures, e.printed_cases, example
        ));
    }
    s.push_str(
        "\n| negative control | mutation | rejected / changed | outcome |\n|---|---|---|---|\n",
    );
    for c in r.all_controls() {
        s.push_str(&format!(
            "| `{}` | {} | {} / {} | {} |\n",
            c.id, c.description, c.rejected, c.affected, c.verdict
        ));
    }
    s.push_str("\n</div>\n\n");
    Ok(s)
}

/// The arguments of every `{{#name ARG}}` in a text.
fn directive_args(content: &str, name: &str) -> Vec<String> {
    let open = format!("{{{{#{name} ");
    content
        .match_indices(open.as_str())
        .filter_map(|(i, _)| {
            let rest = &content[i + open.len()..];
            rest.find("}}").map(|end| rest[..end].trim().to_string())
        })
        .collect()
}

fn claims_table(reports: &[ClaimReport], link: &dyn Fn(&str) -> String) -> String {
    let mut s = String::from(
        "| claim | source | verdict | cases | worst residual | negative controls |\n|---|---|---|---|---|---|\n",
    );
    for r in reports {
        let verdicts = r.control_verdicts();
        let rejected = verdicts
            .iter()
            .filter(|(_, v)| *v == ControlVerdict::Rejected)
            .count();
        let total = verdicts.len();
        s.push_str(&format!(
            "| [`{id}`]({href}) | {} {} | {} | {} | {} | {}/{} rejected |\n",
            r.source.section,
            r.source.equation,
            r.verdict,
            r.cases,
            residual(r),
            rejected,
            total,
            id = r.id,
            href = link(r.id),
        ));
    }
    s
}

/// The slips of notation the coverage map records: nothing to compute, so
/// no claim; listed so the errata are complete.
fn noted_slips(items: &[crate::claim::coverage::Item]) -> String {
    use crate::claim::coverage::Status;
    let noted: Vec<_> = items.iter().filter(|i| i.status == Status::Noted).collect();
    if noted.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "\n### Slips of notation\n\nRecorded, not computed (there is nothing to compute):\n\n",
    );
    for i in noted {
        s.push_str(&format!(
            "- **{}** ({}): {}{}\n",
            i.key,
            i.section,
            i.what,
            i.note
                .as_ref()
                .map(|n| format!(" *{n}*"))
                .unwrap_or_default()
        ));
    }
    s
}

fn errata(reports: &[ClaimReport], link: &dyn Fn(&str) -> String) -> Result<String, String> {
    let mut s = String::new();
    for r in reports.iter().filter(|r| r.verdict == Verdict::Erratum) {
        let e = r.erratum.as_ref().ok_or("erratum without report")?;
        s.push_str(&format!(
            "\n### `{}`: {} ({}, {})\n\nKind: **{}**.\n\n*As printed:* {}\n\n*Corrected:* {}\n\n{}\n",
            r.id,
            r.title,
            r.source.section,
            r.source.equation,
            e.kind,
            formula(e.printed),
            formula(e.corrected),
            e.why
        ));
        s.push_str(&format!(
            "\n*Declared difference* ({}): {}\n",
            super::declared_evidence(r),
            formula(e.difference)
        ));
        if let Some(c) = &e.counterexample {
            s.push_str(&format!(
                "\nCounterexample: at {}, the reference gives {} and the printed form {} (residual {:.1e}, tolerance {:.1e}). The case:\n\n```json\n{}\n```\n",
                c.component,
                value(c.reference),
                value(c.candidate),
                round_sig(c.residual, RESIDUAL_DIGITS),
                round_sig(c.tolerance, RESIDUAL_DIGITS),
                serde_json::to_string(&c.case).unwrap_or_default()
            ));
        }
        if let Some(c) = &e.exact_counterexample {
            s.push_str(&exact_difference(c));
        }
        let (failures, of, unit) = match &r.exact {
            Some(x) if e.printed_cases == 0 => (x.printed_failures, x.instances, "instances"),
            _ => (e.printed_failures, e.printed_cases, "cases"),
        };
        s.push_str(&format!(
            "\nThe printed form fails on {failures} of {of} {unit}; the corrected form holds on all {} (see [the claim]({}) in its chapter).\n",
            r.cases,
            link(r.id)
        ));
    }
    if s.is_empty() {
        s.push_str("No erratum: every printed claim holds.\n");
    }
    Ok(s)
}

/// An exact difference for a reader: the instance in words, the difference
/// as display math (or, for a dimension report, as code).
fn exact_difference(c: &str) -> String {
    const MARK: &str = "derived minus claimed = ";
    match c.split_once(MARK) {
        Some((label, latex)) => format!(
            "\nExactly, at {}: the derivation minus the printed form is\n\n$${}$$\n",
            label.trim_end_matches(": "),
            crate::algebra::derivation::abbreviate(latex)
        ),
        None => format!("\nExactly: `{c}`\n"),
    }
}

/// A book ready to be built: its sources loaded and its output folder
/// checked and claimed (see [`OutputDir::prepare`]), before any claim runs.
pub struct Prepared {
    md: MDBook,
    target: OutputDir,
}

/// Load the book in `book_dir` and check its output folder `out` (default
/// `book_dir/out`).
///
/// Nothing is lost: the output folder must be new, empty, or written by an
/// earlier build and holding nothing else; never the book's sources or a
/// folder holding them; a parent that exists; writable. Done before the
/// catalogue runs, so that a refusal comes at once.
pub fn prepare(book_dir: &Path, out: Option<&Path>) -> Result<Prepared, String> {
    if !book_dir.join("book.toml").is_file() {
        return Err(format!(
            "no book.toml in '{}' (run from the repository root, or pass --book DIR)",
            book_dir.display()
        ));
    }
    let md = MDBook::load(book_dir).map_err(|e| format!("{e:#}"))?;
    let out = out
        .map(Path::to_path_buf)
        .unwrap_or_else(|| book_dir.join("out"));
    let sources = md.root.join(&md.config.book.src);
    let target = OutputDir::prepare(&out, book_dir, &sources)?;
    Ok(Prepared { md, target })
}

/// Build a prepared book with the finished reports of the catalogue (run
/// with `config`). The HTML is written to the staging folder, which is
/// removed on any failure, and moved into place only when the build and
/// the link check succeed.
pub fn render(
    prepared: Prepared,
    inputs: Inputs,
    config: &RunConfig,
) -> Result<BookSummary, String> {
    let Prepared { mut md, target } = prepared;
    let evidence = Evidence {
        inputs,
        config: *config,
        shown: Mutex::new(BTreeMap::new()),
        homes: Mutex::new(BTreeMap::new()),
        plots: Mutex::new(0),
        chapters: Mutex::new(0),
    };
    let claims_count = evidence.inputs.reports.len();

    md.config.build.build_dir = target.staging.clone();
    let plots = std::sync::Arc::new(evidence);
    md.with_preprocessor(SharedEvidence(plots.clone()));
    md.build().map_err(|e| format!("{e:#}"))?;
    let pages = check_links(&target.staging)?;
    let out = target.commit()?;
    let chapters = *plots.chapters.lock().expect("lock");
    let plot_count = *plots.plots.lock().expect("lock");
    Ok(BookSummary {
        out,
        chapters,
        claims: claims_count,
        plots: plot_count,
        pages,
    })
}

/// The name of the list of files a build wrote, kept in the output folder.
pub const MANIFEST: &str = ".cpva-book";

/// The file that marks a staging folder as cpva's (beside the book that is
/// built in it, which mdbook empties before writing).
const STAGING_MARK: &str = ".cpva-staging";

/// An output folder that is safe to write, with its staging folder beside
/// it (removed when this is dropped; one left by an interrupted build is
/// removed by the next build into the same folder).
#[derive(Debug)]
pub struct OutputDir {
    /// Where the book goes (absolute).
    pub out: PathBuf,
    /// The staging folder, `.NAME.building-PID-K` beside `out`, holding
    /// a `.cpva-staging` mark and the book being built.
    pub root: PathBuf,
    /// Where the book is built: `root/book`.
    pub staging: PathBuf,
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.root);
    }
}

/// A 64-bit FNV-1a hash of a file's contents, for the manifest: a listed
/// file whose contents changed since cpva wrote it is not cpva's to replace.
fn content_hash(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Staging folders of `name` beside it in `parent` that an interrupted
/// build left: marked as cpva's, and named after a process that is gone.
fn stale_staging(parent: &Path, name: &str) -> Vec<PathBuf> {
    // without /proc there is no telling whether a build still runs
    if !Path::new("/proc/self").exists() {
        return Vec::new();
    }
    let prefix = format!(".{name}.building-");
    let Ok(list) = std::fs::read_dir(parent) else {
        return Vec::new();
    };
    list.filter_map(Result::ok)
        .filter_map(|e| {
            let file = e.file_name().to_string_lossy().into_owned();
            let pid: u32 = file
                .strip_prefix(&prefix)?
                .split('-')
                .next()?
                .parse()
                .ok()?;
            let path = e.path();
            let ours = path.join(STAGING_MARK).is_file();
            let gone = !Path::new(&format!("/proc/{pid}")).exists();
            (ours && gone).then_some(path)
        })
        .collect()
}

/// `path` made absolute with its longest existing ancestor resolved
/// (symbolic links, `..`) and the rest, which does not exist and so holds no
/// link, resolved by its names (`..` takes one name off), so that two
/// spellings of one folder compare equal.
fn resolve(path: &Path) -> Result<PathBuf, String> {
    use std::path::Component;
    let abs = std::path::absolute(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut existing = PathBuf::new();
    let mut components = abs.components().peekable();
    while let Some(c) = components.peek() {
        let next = existing.join(c.as_os_str());
        if std::fs::symlink_metadata(&next).is_err() {
            break;
        }
        existing = next;
        components.next();
    }
    let mut out = existing
        .canonicalize()
        .map_err(|e| format!("{}: {e}", existing.display()))?;
    for c in components {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    Ok(out)
}

fn read_only(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| m.permissions().readonly())
}

/// Every file and folder below `dir`, relative to it, folders marked by a
/// trailing `/`.
fn entries(dir: &Path) -> std::io::Result<Vec<String>> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) -> std::io::Result<()> {
        for entry in std::fs::read_dir(dir)? {
            let entry = entry?;
            let path = entry.path();
            let rel = rel(root, &path);
            if entry.file_type()?.is_dir() {
                out.push(format!("{rel}/"));
                walk(root, &path, out)?;
            } else {
                out.push(rel);
            }
        }
        Ok(())
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out)?;
    out.sort();
    Ok(out)
}

/// What in `dir` an earlier build did not write: everything, when it has
/// no manifest; else what the manifest does not list (a folder is listed
/// when a listed file is in it).
fn foreign(dir: &Path) -> Result<Vec<String>, String> {
    let all = entries(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let manifest = std::fs::read_to_string(dir.join(MANIFEST)).ok();
    // `hash path` per line; a line of another shape lists nothing
    let listed: BTreeMap<&str, &str> = manifest
        .as_deref()
        .map(|m| {
            m.lines()
                .filter(|l| !l.starts_with('#'))
                .filter_map(|l| l.split_once(' ').map(|(h, p)| (p, h)))
                .collect()
        })
        .unwrap_or_default();
    Ok(all
        .into_iter()
        .filter(|e| {
            if manifest.is_none() {
                return true;
            }
            if e == MANIFEST {
                return false;
            }
            match e.strip_suffix('/') {
                Some(folder) => !listed.keys().any(|l| l.starts_with(&format!("{folder}/"))),
                None => {
                    let path = dir.join(e);
                    // a link, or contents other than what cpva wrote
                    let unchanged = !path.is_symlink()
                        && std::fs::read(&path).is_ok_and(|bytes| {
                            listed.get(e.as_str()).copied()
                                == Some(format!("{:016x}", content_hash(&bytes)).as_str())
                        });
                    !unchanged
                }
            }
        })
        .collect())
}

impl OutputDir {
    /// Check that `out` may be written, and make the staging folder beside
    /// it (which shows early that the parent is writable). Refused, each
    /// with a message: the book's folder, its sources or a folder holding
    /// them; a missing parent; a file; a read-only folder; a folder that
    /// holds anything an earlier build did not write.
    pub fn prepare(out: &Path, book_dir: &Path, sources: &Path) -> Result<OutputDir, String> {
        let shown = out.display();
        let abs = resolve(out)?;
        let book = resolve(book_dir)?;
        let sources = resolve(sources)?;
        if abs == book || book.starts_with(&abs) {
            return Err(format!(
                "--out {shown}: is the book's folder or holds it; choose a folder of its own (the default is {})",
                book_dir.join("out").display()
            ));
        }
        if abs.starts_with(&sources) {
            return Err(format!(
                "--out {shown}: is inside the book's sources ({}); choose a folder of its own",
                sources.display()
            ));
        }
        let parent = abs
            .parent()
            .ok_or_else(|| format!("--out {shown}: has no parent folder"))?;
        if !parent.is_dir() {
            return Err(format!(
                "--out {shown}: the folder {} does not exist (cpva creates only the last folder of the path; create its parent first)",
                parent.display()
            ));
        }
        if read_only(parent) {
            return Err(format!(
                "--out {shown}: the folder {} is read-only",
                parent.display()
            ));
        }
        if abs.exists() || abs.is_symlink() {
            if !abs.is_dir() || abs.is_symlink() {
                return Err(format!(
                    "--out {shown}: is not a folder; cpva writes the book only into a folder of its own"
                ));
            }
            if read_only(&abs) {
                return Err(format!("--out {shown}: the folder is read-only"));
            }
            let others = foreign(&abs)?;
            if !others.is_empty() {
                let mut list: Vec<&str> = others.iter().map(String::as_str).take(5).collect();
                if others.len() > 5 {
                    list.push("...");
                }
                return Err(format!(
                    "--out {shown}: holds {} {} that cpva book did not write ({}); cpva replaces only a folder that is empty or that it wrote itself (listed in {MANIFEST}): move them, or choose another folder",
                    others.len(),
                    if others.len() == 1 {
                        "entry"
                    } else {
                        "entries"
                    },
                    list.join(", ")
                ));
            }
        }
        let name = abs
            .file_name()
            .map_or_else(|| "book".to_string(), |n| n.to_string_lossy().into_owned());
        for stale in stale_staging(parent, &name) {
            let _ = std::fs::remove_dir_all(stale);
        }
        let mut attempt = 0u32;
        let root = loop {
            let candidate =
                parent.join(format!(".{name}.building-{}-{attempt}", std::process::id()));
            match std::fs::create_dir(&candidate) {
                Ok(()) => break candidate,
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && attempt < 100 => {
                    attempt += 1;
                }
                Err(e) => {
                    return Err(format!(
                        "--out {shown}: cannot write in {}: {e}",
                        parent.display()
                    ));
                }
            }
        };
        let parent_shown = parent.display().to_string();
        let dir = OutputDir {
            out: abs.clone(),
            staging: root.join("book"),
            root,
        };
        let mark = format!(
            "# a staging folder of cpva book (process {}); a later build removes it once that process is gone\n",
            std::process::id()
        );
        std::fs::write(dir.root.join(STAGING_MARK), mark)
            .map_err(|e| format!("--out {shown}: cannot write in {parent_shown}: {e}"))?;
        Ok(dir)
    }

    /// Write the manifest into the staging folder and move it into place;
    /// the earlier build, if any, is removed only after the new one is in
    /// place, and only if it still holds nothing but its own files.
    pub fn commit(self) -> Result<PathBuf, String> {
        let mut lines = Vec::new();
        for file in entries(&self.staging)
            .map_err(|e| format!("{}: {e}", self.staging.display()))?
            .into_iter()
            .filter(|e| !e.ends_with('/'))
        {
            let path = self.staging.join(&file);
            let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            lines.push(format!("{:016x} {file}", content_hash(&bytes)));
        }
        let manifest = format!(
            "# written by cpva book: the files of this folder with a hash of their contents; the next build replaces them if they are unchanged and nothing else is here\n{}\n",
            lines.join("\n")
        );
        std::fs::write(self.staging.join(MANIFEST), manifest)
            .map_err(|e| format!("{}: {e}", self.staging.display()))?;
        let old = if self.out.exists() {
            let others = foreign(&self.out)?;
            if !others.is_empty() {
                return Err(format!(
                    "{}: gained entries during the build ({}); nothing was replaced",
                    self.out.display(),
                    others.join(", ")
                ));
            }
            let old = self.root.join("old");
            std::fs::rename(&self.out, &old).map_err(|e| format!("{}: {e}", self.out.display()))?;
            Some(old)
        } else {
            None
        };
        if let Err(e) = std::fs::rename(&self.staging, &self.out) {
            if let Some(old) = &old {
                let _ = std::fs::rename(old, &self.out);
            }
            return Err(format!("{}: {e}", self.out.display()));
        }
        if let Some(old) = old {
            // checked twice above: nothing in it but what cpva wrote
            std::fs::remove_dir_all(&old).map_err(|e| {
                format!(
                    "the book is in {}, but the earlier one could not be removed from {}: {e}",
                    self.out.display(),
                    old.display()
                )
            })?;
        }
        Ok(self.out.clone())
    }
}

struct SharedEvidence(std::sync::Arc<Evidence>);

impl Preprocessor for SharedEvidence {
    fn name(&self) -> &str {
        PREPROCESSOR
    }
    fn run(&self, _ctx: &PreprocessorContext, book: Book) -> Result<Book, Error> {
        // the build runs the preprocessor once per renderer; count afresh
        *self.0.chapters.lock().expect("lock") = 0;
        *self.0.plots.lock().expect("lock") = 0;
        self.0.shown.lock().expect("lock").clear();
        self.0.process(book)
    }
}

/// Every relative `href` and `src` in the built HTML points at a file that
/// exists (and, for `page.html#id`, at an element with that id).
pub fn check_links(root: &Path) -> Result<usize, String> {
    let mut pages = Vec::new();
    collect_html(root, &mut pages).map_err(|e| e.to_string())?;
    let mut broken = Vec::new();
    for page in &pages {
        let html = std::fs::read_to_string(page).map_err(|e| format!("{}: {e}", page.display()))?;
        for link in attributes(&html, "href").chain(attributes(&html, "src")) {
            if link.is_empty()
                || link.contains("://")
                || link.starts_with("mailto:")
                || link.starts_with("javascript:")
                || link.starts_with("data:")
                || link.starts_with('{')
            {
                continue;
            }
            let (path, fragment) = link.split_once('#').unwrap_or((link, ""));
            let target = if path.is_empty() {
                page.clone()
            } else {
                page.parent()
                    .unwrap_or(root)
                    .join(path.split('?').next().unwrap_or(path))
            };
            if !target.exists() {
                broken.push(format!(
                    "{}: link to '{link}' (no such file)",
                    rel(root, page)
                ));
                continue;
            }
            if !fragment.is_empty() && target.extension().is_some_and(|e| e == "html") {
                let text = std::fs::read_to_string(&target).unwrap_or_default();
                if !text.contains(&format!("id=\"{fragment}\"")) {
                    broken.push(format!(
                        "{}: link to '{link}' (no element with that id)",
                        rel(root, page)
                    ));
                }
            }
        }
    }
    if broken.is_empty() {
        Ok(pages.len())
    } else {
        broken.sort();
        broken.dedup();
        Err(format!("broken internal links:\n  {}", broken.join("\n  ")))
    }
}

fn rel(root: &Path, p: &Path) -> String {
    p.strip_prefix(root).unwrap_or(p).display().to_string()
}

fn collect_html(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let mut entries: Vec<_> = std::fs::read_dir(dir)?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.path());
    for entry in entries {
        let path = entry.path();
        if path.is_dir() {
            collect_html(&path, out)?;
        } else if path.extension().is_some_and(|e| e == "html") {
            out.push(path);
        }
    }
    Ok(())
}

fn attributes<'a>(html: &'a str, name: &str) -> impl Iterator<Item = &'a str> + 'a {
    let pattern = format!(" {name}=\"");
    let starts: Vec<usize> = html
        .match_indices(pattern.as_str())
        .map(|(i, _)| i + pattern.len())
        .collect();
    starts
        .into_iter()
        .filter_map(move |start| html[start..].find('"').map(|end| &html[start..start + end]))
}
