//! `cpva derive`: the exact derivation of a claim, step by step.

#[allow(unused_imports)]
use super::*;

pub(super) fn derive(
    catalogue: &[&'static dyn Claim],
    id: &str,
    (latex, json, symbolic): (bool, bool, bool),
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    let Some(claim) = catalogue.iter().find(|c| c.meta().id == id) else {
        let _ = write!(err, "{}", unknown_id(id, catalogue, ""));
        return USAGE;
    };
    // answered from the catalogue's metadata, without running any check
    if !claim.has_exact() {
        let with: Vec<&str> = catalogue
            .iter()
            .filter(|c| c.has_exact())
            .map(|c| c.meta().id)
            .collect();
        let _ = writeln!(
            err,
            "error: claim '{id}' has no exact derivation (it is checked numerically: see `cpva verify --only {id}`)\n\nclaims with one:\n  {}",
            with.join("\n  ")
        );
        return USAGE;
    }
    if symbolic && !claim.has_general() {
        let with: Vec<&str> = catalogue
            .iter()
            .filter(|c| c.has_general())
            .map(|c| c.meta().id)
            .collect();
        let _ = writeln!(
            err,
            "error: claim '{id}' has no derivation for every N yet (its exact check takes N = 1..=64: drop --symbolic)\n\nclaims with one:\n  {}",
            with.join("\n  ")
        );
        return USAGE;
    }
    let Some(mut exact) = claim.exact_report() else {
        let _ = writeln!(
            err,
            "error: claim '{id}' declares an exact check but produced no report"
        );
        return FAILED;
    };
    let meta = claim.meta();
    // the verdict of the whole exact check (both parts must agree)
    let verdict = crate::claim::exact_verdict(&exact, meta.correction.is_some());
    if symbolic {
        match exact.general.take() {
            Some(g) => exact = *g,
            None => {
                let _ = writeln!(
                    err,
                    "error: claim '{id}' produced no derivation for every N"
                );
                return FAILED;
            }
        }
    }
    let status = if verdict.acceptable() { OK } else { FAILED };
    put(
        out,
        err,
        &report::derivation_text(meta, &exact, latex, json),
        status,
    )
}
