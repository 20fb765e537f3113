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

/// Significant digits of a computed number written to a result file: twelve, well beyond any
/// model's accuracy, and few enough that 9 × 0.001 prints as `0.009`, not
/// `0.009000000000000001`.
pub const SIGNIFICANT_DIGITS: usize = 12;

/// `x` rounded to [`SIGNIFICANT_DIGITS`], for writing (`0.0249174`, not `0.024917400000000017`).
/// Non-finite values and zero pass unchanged.
pub fn rounded(x: f64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    format!("{x:.prec$e}", prec = SIGNIFICANT_DIGITS - 1)
        .parse()
        .unwrap_or(x)
}

/// `x` [`rounded`] and written shortest: plain decimals from 1e-5 to 1e15, exponent form
/// outside (`5.13216814769e-15`, not `0.00000000000000513216814769`), `0` for −0.
pub fn number(x: f64) -> String {
    let r = rounded(x);
    if r == 0.0 {
        return "0".into();
    }
    if r.is_finite() && !(1e-5..1e15).contains(&r.abs()) {
        format!("{r:e}")
    } else {
        r.to_string()
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn computed_numbers_print_short_and_round_trip_their_digits() {
        assert_eq!(rounded(9.0 * 0.001).to_string(), "0.009");
        assert_eq!(rounded(4983.48 / 200_000.0).to_string(), "0.0249174");
        assert_eq!(rounded(-1.0 / 3.0).to_string(), "-0.333333333333");
        assert_eq!(rounded(1e-300), 1e-300);
        assert!(rounded(f64::NAN).is_nan());
        let x = 123_456.789_012_345_6;
        assert!((rounded(x) - x).abs() <= x * 5e-12);
        assert_eq!(number(5.132168147694e-15), "5.13216814769e-15");
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(0.009000000000000001), "0.009");
        assert_eq!(number(2.5e20), "2.5e20");
    }
}
