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

mod directive;
mod links;
mod output;

pub use directive::Directive;
use directive::directive_args;
pub use links::check_links;
pub use output::{MANIFEST, OutputDir};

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
                Directive::GeneralDerivation(id) => {
                    let report = self.report(id)?;
                    let general = report
                        .exact
                        .as_ref()
                        .and_then(|x| x.general.as_ref())
                        .ok_or_else(|| {
                            format!("derivation-general: claim '{id}' has no check for every N")
                        })?;
                    let d = general.derivation.clone().unwrap_or_default();
                    format!(
                        "\n<details class=\"cpva-derivation\"><summary>Derivation of <code>{id}</code> for every N and j ({}; <code>cpva derive {id} --symbolic</code> prints it)</summary>\n\n{}\n</details>\n\n",
                        general
                            .outcomes
                            .iter()
                            .map(|(l, _)| l.as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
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
        if let Some(g) = &x.general {
            let regimes: Vec<String> = g
                .outcomes
                .iter()
                .map(|(l, _)| format!("${}$", l.replace(">=", r"\ge")))
                .collect();
            s.push_str(&format!(
                "| for every $N$ and $j$ | no truncation; the regimes {}: printed form {}{}; each regime cross-checked against the instances $N \\le 64$ in it |\n",
                regimes.join(", "),
                if g.printed_failures == 0 {
                    "identical in all".to_string()
                } else {
                    format!("differs in {} of {}", g.printed_failures, g.instances)
                },
                if r.erratum.is_some() {
                    ", corrected form identical in all"
                } else {
                    ""
                }
            ));
            for (regime, d) in &g.printed_differences {
                s.push_str(&format!(
                    "| derived minus printed, ${}$ | ${d}$ |\n",
                    regime.replace(">=", r"\ge")
                ));
            }
        }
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
