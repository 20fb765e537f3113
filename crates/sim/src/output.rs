//! Writing result files so that an interrupted run never leaves a truncated file that looks
//! whole: each file is written to a temporary name beside it and renamed when complete.

use std::fs;
use std::io::{self, Write};
use std::path::Path;

/// Writes `path` atomically with whatever `fill` writes.
pub fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::other(format!("{} is not a file path", path.display())))?;
    let tmp = path.with_file_name(format!(".{}.partial", name.to_string_lossy()));
    let result = (|| {
        let mut w = io::BufWriter::new(fs::File::create(&tmp)?);
        fill(&mut w)?;
        w.into_inner()
            .map_err(io::IntoInnerError::into_error)?
            .sync_all()
    })();
    match result {
        Ok(()) => fs::rename(&tmp, path),
        Err(e) => {
            let _ = fs::remove_file(&tmp);
            Err(e)
        }
    }
}

/// An exclusive hold on an output directory, so that two processes never write one study or
/// report at once. The operating system releases it when the holder exits, however it exits
/// (a killed run leaves no stale lock behind, and `--resume` can take the directory over).
#[derive(Debug)]
pub struct DirLock {
    _file: fs::File,
}

/// Name of the lock file inside a locked directory.
pub const LOCK_FILE: &str = ".kangaroo.lock";

impl DirLock {
    /// Takes the lock on `dir` (which must exist); an error that says which process to wait for
    /// when another holds it.
    pub fn acquire(dir: &Path) -> io::Result<Self> {
        let path = dir.join(LOCK_FILE);
        let file = fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .read(true)
            .write(true)
            .open(&path)?;
        match file.try_lock() {
            Ok(()) => {
                file.set_len(0)?;
                let mut f = &file;
                writeln!(f, "{}", std::process::id())?;
                Ok(Self { _file: file })
            }
            Err(fs::TryLockError::WouldBlock) => {
                let holder = fs::read_to_string(&path).unwrap_or_default();
                Err(io::Error::new(
                    io::ErrorKind::WouldBlock,
                    format!(
                        "{} is in use by another kangaroo process (pid {}); wait for it to finish or give another --out",
                        dir.display(),
                        holder.trim()
                    ),
                ))
            }
            Err(fs::TryLockError::Error(e)) => Err(e),
        }
    }
}

pub use kangaroo_analysis::number::{SIGNIFICANT_DIGITS, number, rounded};

/// Every number in `v` [`rounded`], in place.
pub fn round_json(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Number(n) if n.is_f64() => {
            if let Some(x) = n
                .as_f64()
                .and_then(|x| serde_json::Number::from_f64(rounded(x)))
            {
                *n = x;
            }
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(round_json),
        serde_json::Value::Object(o) => o.values_mut().for_each(round_json),
        _ => {}
    }
}
