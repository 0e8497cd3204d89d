//! Reading a system file and writing outputs: the file guards, the marks
//! that let a command overwrite only what it wrote, and plots.

#[allow(unused_imports)]
use super::*;

/// A system file, read and validated, or the message (already written).
pub(super) fn system_file(file: &Path, err: &mut dyn Write) -> Option<crate::system::System> {
    let text = match read_bounded(file) {
        Ok(t) => t,
        Err(e) => {
            let _ = writeln!(err, "error: cannot read {}: {e}", file.display());
            return None;
        }
    };
    match crate::system::System::from_toml(&text) {
        Ok(system) => Some(system),
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            None
        }
    }
}

/// The first line of a figure `cpva sweep` writes, by which a later run
/// knows it may replace the file.
pub(super) const SWEEP_MARK: &str = "<!-- written by cpva sweep -->";
/// The first line of a figure `cpva modes` writes.
pub(super) const MODES_MARK: &str = "<!-- written by cpva modes -->";
/// What every figure cpva writes begins with: a figure that begins so may
/// be replaced by another.
pub(super) const PLOT_MARK: &str = "<!-- written by cpva ";
/// The first line of a figure `cpva tolerance` writes.
pub(super) const TOLERANCE_MARK: &str = "<!-- written by cpva tolerance -->";
/// The first line of a figure `cpva simulate` writes.
pub(super) const SIMULATE_MARK: &str = "<!-- written by cpva simulate -->";

/// A plot may go where nothing is, or over a figure an earlier `cpva
/// sweep`, `cpva modes` or `cpva simulate` wrote.
pub(super) fn check_plot_target(path: &Path) -> Result<(), String> {
    match std::fs::symlink_metadata(path) {
        Err(e) if e.kind() == ErrorKind::NotFound => {
            let parent = path
                .parent()
                .filter(|p| !p.as_os_str().is_empty())
                .unwrap_or(Path::new("."));
            if parent.is_dir() {
                Ok(())
            } else {
                Err(format!("its folder {} does not exist", parent.display()))
            }
        }
        Err(e) => Err(e.to_string()),
        Ok(m) if !m.is_file() => Err("exists and is not a regular file; not replaced".into()),
        Ok(_) => {
            let head = read_bounded(path).unwrap_or_default();
            if head.starts_with(PLOT_MARK) {
                Ok(())
            } else {
                Err("exists and was not written by cpva sweep, cpva modes or cpva simulate; not replaced (remove it or choose another name)".into())
            }
        }
    }
}

/// Write the figure beside its target and move it into place, so that a
/// failure leaves no partial file.
pub(super) fn write_plot(path: &Path, svg: &str) -> Result<(), String> {
    check_plot_target(path)?;
    let name = path
        .file_name()
        .ok_or("has no file name")?
        .to_string_lossy()
        .into_owned();
    let staging = path.with_file_name(format!(".{name}.cpva-{}", std::process::id()));
    let result = std::fs::write(&staging, svg)
        .and_then(|()| std::fs::rename(&staging, path))
        .map_err(|e| e.to_string());
    if result.is_err() {
        let _ = std::fs::remove_file(&staging);
    }
    result
}

/// The largest system file read, in bytes: far above any real layout (a
/// file at the absorber limit is well under a megabyte).
pub const MAX_FILE_BYTES: u64 = 8 << 20;

/// Read at most [`MAX_FILE_BYTES`] of a file, a device or a pipe alike
/// (`/dev/stdin`, `/dev/zero`): one byte more is refused.
pub(super) fn read_bounded(file: &Path) -> Result<String, String> {
    use std::io::Read;
    if std::fs::metadata(file).is_ok_and(|m| m.is_dir()) {
        return Err("is a folder, not a system file".to_string());
    }
    let handle = std::fs::File::open(file).map_err(|e| e.to_string())?;
    let mut bytes = Vec::new();
    handle
        .take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(format!(
            "more than the limit of {MAX_FILE_BYTES} bytes for a system file"
        ));
    }
    String::from_utf8(bytes).map_err(|e| format!("not UTF-8 text: {e}"))
}
