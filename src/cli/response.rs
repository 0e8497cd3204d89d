//! `cpva response`: the steady response of a system file at its orders.

#[allow(unused_imports)]
use super::*;

pub(super) fn response(file: &Path, json: bool, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    let rows = match crate::response::table::table(&system) {
        Ok(rows) => rows,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    let extras = response_extras(&system, &rows);
    if json {
        match report::response::json(&system, &rows, &extras) {
            Ok(text) => put(out, err, &text, OK),
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                FAILED
            }
        }
    } else {
        put(
            out,
            err,
            &report::response::text(&system, &rows, &extras),
            OK,
        )
    }
}

/// What `cpva response` shows beside its table: order 0, the swings, and
/// how far the circular paths' softening moves the rotor at each order.
pub(super) fn response_extras(
    system: &crate::system::System,
    rows: &[crate::response::table::Row],
) -> report::response::Extras {
    let departures = rows
        .iter()
        .map(|row| {
            let st = row.steady.as_ref().ok()?;
            let locked = row.locked.as_ref().ok().map_or(0.0, |l| {
                crate::response::translation(l) + row.arm * l[2].norm()
            });
            // nothing to measure against, or nothing swings
            if locked <= row.noise || st.absorbers.iter().all(|s| s.norm() == 0.0) {
                return None;
            }
            Some(crate::simulate::detuning::departure(
                system,
                &row.harmonic,
                st,
                locked,
                row.arm,
            ))
        })
        .collect();
    report::response::Extras {
        equilibrium: crate::response::table::equilibrium(system),
        mean: crate::response::table::mean(system),
        swings: crate::response::table::swings(system, rows),
        departures,
    }
}
