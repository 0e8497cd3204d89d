//! The book's output folder, safe to write: a build never deletes a file
//! it did not write (the manifest lists what it wrote), builds in a staging
//! folder beside it, and replaces the old book only when the new one is
//! complete.

use super::links::rel;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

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
