//! Output locations, checked before any work starts: one rule for every subcommand. A path that
//! cannot be created (e.g. under a regular file) or a directory that cannot be written (a
//! read-only file system, a directory without write permission) is bad input (exit code 2),
//! found before a long run rather than after it.

use crate::failure::Failure;
use anyhow::{Context, anyhow};
use std::path::Path;

/// Writes `value` as pretty JSON and a newline to `path`, whole or not at all
/// ([`kangaroo_sim::write_atomic`]); a failure is the run's, naming the file.
pub fn write_json(path: &Path, value: &impl serde::Serialize) -> Result<(), Failure> {
    kangaroo_sim::write_atomic(path, |w| {
        serde_json::to_writer_pretty(&mut *w, value)?;
        writeln!(w)
    })
    .with_context(|| format!("writing {}", path.display()))
    .map_err(Failure::Run)
}

/// Creates the output directory `dir` (and its parents) if missing.
pub fn out_dir(flag: &str, dir: &Path) -> Result<(), Failure> {
    if dir.exists() && !dir.is_dir() {
        return Err(Failure::Input(anyhow!(
            "{flag} {}: is a file, not a directory; give a directory path",
            dir.display()
        )));
    }
    make_writable(flag, dir, dir)
}

/// Creates the directory that will hold the output file `file`, if missing.
pub fn out_file(flag: &str, file: &Path) -> Result<(), Failure> {
    if file.is_dir() {
        return Err(Failure::Input(anyhow!(
            "{flag} {}: is a directory; give a file path",
            file.display()
        )));
    }
    // A device or a pipe (`/dev/stdout`) is written directly: it only has to open.
    if let Ok(m) = std::fs::metadata(file)
        && !m.is_file()
    {
        return std::fs::OpenOptions::new()
            .write(true)
            .open(file)
            .map(drop)
            .map_err(|e| {
                Failure::Input(anyhow!(
                    "{flag} {}: cannot write to it ({e})",
                    file.display()
                ))
            });
    }
    let parent = file
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    make_writable(flag, file, parent)
}

/// Creates `dir` if missing and checks that files can be written in it; errors name `given`.
fn make_writable(flag: &str, given: &Path, dir: &Path) -> Result<(), Failure> {
    std::fs::create_dir_all(dir).map_err(|e| {
        Failure::Input(anyhow!(
            "{flag} {}: cannot create the directory {} ({e}); give a path under a writable directory",
            given.display(),
            dir.display()
        ))
    })?;
    kangaroo_sim::check_writable(dir).map_err(|e| {
        Failure::Input(anyhow!(
            "{flag} {}: cannot write in {} ({e}); give a path in a writable directory",
            given.display(),
            dir.display()
        ))
    })
}
