//! `kangaroo fmu`: the leg of the resolved model, or its half car (`--vehicle half-car`, a
//! `[vehicle]` section), as a Functional Mock-up Unit (FMI 3.0 or 2.0 co-simulation):
//! `modelDescription.xml`, `resources/model.toml` and the shared library `kangaroo_fmu.so`
//! (built beside this executable) in one zip file.

use crate::failure::Failure;
use crate::global::Global;
use crate::global::resolve;
use anyhow::{Context, anyhow};
use clap::Args;
use kangaroo_fmu::{FmiVersion, MODEL_IDENTIFIER, model_description};
use std::io::Write;
use std::path::{Path, PathBuf};

/// `kangaroo fmu`.
#[derive(Debug, Args)]
pub struct FmuArgs {
    /// The FMU file to write.
    #[arg(long, default_value = "leg.fmu")]
    pub out: PathBuf,
    /// FMI version: 3 (FMI 3.0) or 2 (FMI 2.0), co-simulation.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub fmi: u8,
}

/// The file name of the shared library cargo builds for the `kangaroo-fmu` crate.
const LIBRARY: &str = "libkangaroo_fmu.so";

/// The environment variable that names the shared library, for a `kangaroo` installed away
/// from the build (`cargo install`), whose directory has no library beside it.
const LIBRARY_VAR: &str = "KANGAROO_FMU_LIBRARY";

/// The shared library [`LIBRARY_VAR`] names, or else the one beside the running executable or
/// in its `deps/` (where cargo leaves it when it builds the library as this executable's
/// dependency), the newer of the two.
fn library() -> Result<PathBuf, Failure> {
    if let Some(path) = std::env::var_os(LIBRARY_VAR) {
        let path = PathBuf::from(path);
        if !path.is_file() {
            return Err(Failure::Input(anyhow!(
                "{LIBRARY_VAR}={}: not a file; give the path of {LIBRARY} (built by `cargo build --release -p kangaroo-fmu` into target/release), or unset it",
                path.display()
            )));
        }
        return Ok(path);
    }
    let exe = std::env::current_exe().context("finding the running executable")?;
    let dir = exe.parent().unwrap_or(Path::new("."));
    [dir.join(LIBRARY), dir.join("deps").join(LIBRARY)]
        .into_iter()
        .filter_map(|p| Some((std::fs::metadata(&p).ok()?.modified().ok()?, p)))
        .max()
        .map(|(_, p)| p)
        .ok_or_else(|| {
            Failure::Input(anyhow!(
                "the FMU's shared library {LIBRARY} is not beside {}: build it with `cargo build --release -p kangaroo-fmu` (or `cargo build -p kangaroo-fmu` for a debug kangaroo), then run kangaroo fmu again; for an installed kangaroo, set {LIBRARY_VAR} to the library's path",
                exe.display()
            ))
        })
}

/// Runs `kangaroo fmu`.
pub fn run(g: &Global, a: &FmuArgs) -> Result<(), Failure> {
    let version = if a.fmi == 2 {
        FmiVersion::V2
    } else {
        FmiVersion::V3
    };
    let model = resolve(g)?;
    if model.vehicle.is_some() {
        // A plant that folds is still one to export: the host's controller may be what holds it.
        if let Some(why) = kangaroo_sim::build_vehicle(&model)?.unstable()? {
            eprintln!(
                "warning: {why}; the FMU is written as it stands: its outputs leave the balance unless the host's controller holds the legs"
            );
        }
    }
    let text = model.to_toml();
    let xml = model_description(version, &text)?;
    let lib = library()?;
    let binary = std::fs::read(&lib)
        .with_context(|| format!("reading the shared library {}", lib.display()))?;
    crate::out_path::out_file("--out", &a.out)?;
    let files = [
        ("modelDescription.xml".to_string(), xml.into_bytes()),
        ("resources/model.toml".to_string(), text.into_bytes()),
        (
            format!("{}/{MODEL_IDENTIFIER}.so", version.binary_dir()),
            binary,
        ),
    ];
    let zip = zip_files(&files).context("packing the FMU")?;
    kangaroo_sim::write_atomic(&a.out, |w| w.write_all(&zip))
        .with_context(|| format!("writing {}", a.out.display()))
        .map_err(Failure::Run)?;
    println!(
        "wrote {} (FMI {}.0 co-simulation, shared library {})",
        a.out.display(),
        a.fmi,
        lib.display()
    );
    Ok(())
}

/// The zip archive of `files` (name, content), deflated at the fastest level (the library is
/// most of it: level 6 packs it a few per cent smaller in several times the time).
fn zip_files(files: &[(String, Vec<u8>)]) -> zip::result::ZipResult<Vec<u8>> {
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .compression_level(Some(1))
        .unix_permissions(0o644);
    for (name, content) in files {
        zip.start_file(name.as_str(), options)?;
        zip.write_all(content)?;
    }
    Ok(zip.finish()?.into_inner())
}
