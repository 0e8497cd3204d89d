//! `cpva model`: the matrices of Eq. (8) of a system file.

#[allow(unused_imports)]
use super::*;

pub(super) fn model(file: &Path, json: bool, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    let summary = crate::system::Summary::of(&system);
    let written = if json {
        report::model::write_json(&system, &summary, out)
    } else {
        report::model::write_text(&system, &summary, out)
    };
    match written.and_then(|()| out.flush()) {
        Ok(()) => OK,
        Err(e) if e.kind() == ErrorKind::BrokenPipe => OK,
        Err(e) => {
            let _ = writeln!(err, "error: cannot write the output: {e}");
            FAILED
        }
    }
}
