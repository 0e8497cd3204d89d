//! The chapters' `{{#...}}` directives, parsed into [`Directive`] before
//! they are expanded (as mdBook's own `links` preprocessor parses its
//! `LinkType`s).

use super::MDBOOK_DIRECTIVES;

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
    /// `{{#derivation-general ID}}`: the derivation for every `N` and `j`.
    GeneralDerivation(&'a str),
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
            "derivation-general" => Directive::GeneralDerivation(needs("a claim id")?),
            n if MDBOOK_DIRECTIVES.contains(&n) => Directive::Mdbook(inner),
            other => {
                return Err(format!(
                    "unknown directive '{{{{#{other}}}}}' (known: claim, claims-table, coverage, errata, plot, cli-help, derivation, derivation-general, and mdbook's {})",
                    MDBOOK_DIRECTIVES.join(", ")
                ));
            }
        })
    }
}

/// The arguments of every `{{#name ARG}}` in a text.
pub(super) fn directive_args(content: &str, name: &str) -> Vec<String> {
    let open = format!("{{{{#{name} ");
    content
        .match_indices(open.as_str())
        .filter_map(|(i, _)| {
            let rest = &content[i + open.len()..];
            rest.find("}}").map(|end| rest[..end].trim().to_string())
        })
        .collect()
}
