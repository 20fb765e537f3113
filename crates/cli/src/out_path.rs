//! Output locations, checked before any work starts: one rule for every subcommand. A path that
//! cannot be created (e.g. under a regular file) is bad input (exit code 2), found before a long
//! run rather than after it.

use crate::Failure;
use anyhow::anyhow;
use std::path::Path;

/// Creates the output directory `dir` (and its parents) if missing.
pub fn out_dir(flag: &str, dir: &Path) -> Result<(), Failure> {
    if dir.exists() && !dir.is_dir() {
        return Err(Failure::Input(anyhow!(
            "{flag} {}: is a file, not a directory; give a directory path",
            dir.display()
        )));
    }
    std::fs::create_dir_all(dir).map_err(|e| {
        Failure::Input(anyhow!(
            "{flag} {}: cannot create the output directory ({e}); give a path under a writable directory",
            dir.display()
        ))
    })
}

/// Creates the directory that will hold the output file `file`, if missing.
pub fn out_file(flag: &str, file: &Path) -> Result<(), Failure> {
    if file.is_dir() {
        return Err(Failure::Input(anyhow!(
            "{flag} {}: is a directory; give a file path",
            file.display()
        )));
    }
    match file.parent().filter(|p| !p.as_os_str().is_empty()) {
        Some(parent) => out_dir(flag, parent),
        None => Ok(()),
    }
}
