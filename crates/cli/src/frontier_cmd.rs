//! `kangaroo frontier`: the LQR frontier of body-acceleration RMS against dynamic-tyre-load RMS
//! on the linearised leg for an ISO 8608 road, every mode's linear point beside it and, from a
//! `kangaroo compare` output, the measured points of the nonlinear runs
//! (`DIR/frontier.csv`, `points.csv`, `frontier.json`, `frontier.svg`, `frontier.png`).

use crate::failure::Failure;
use crate::global::Global;
use crate::global::resolve;
use anyhow::anyhow;
use clap::Args;
use kangaroo_experiments::{FrontierPreview, frontier_with_preview, preview_sweep, road_noise};
use kangaroo_report::{FrontierOutput, PreviewSweepOutput};
use kangaroo_road::RoadSpec;
use kangaroo_sim::AccWeighting;
use std::path::PathBuf;

/// `kangaroo frontier`.
#[derive(Debug, Args)]
pub struct FrontierArgs {
    /// Random road, `iso8608:...` of waviness 2 (its class and the top of its band are used).
    #[arg(long, default_value = "iso8608:class=C,band=paper")]
    pub road: String,
    /// Vehicle speed [km/h].
    #[arg(long, default_value_t = 60.0, value_parser = crate::flags::speed_kmh)]
    pub speed: f64,
    /// The acceleration of the comfort axis: `flat` (the acceleration itself) or `wk` (its ISO
    /// 2631-1 `Wk`-weighted form a_w, the regulators' cost weighted the same way; measured
    /// points read `body_acc_wk_rms_mps2`).
    #[arg(long, value_enum, default_value_t = Weighted::Flat)]
    pub acc_weighting: Weighted,
    /// Points on the frontier (tyre-load weights, log-spaced).
    #[arg(long, default_value_t = 25)]
    pub points: usize,
    /// A `compare.csv` of `kangaroo compare` on the same road and speed, whose systems are put
    /// beside the frontier as measured points.
    #[arg(long, value_name = "FILE")]
    pub measured: Option<PathBuf>,
    /// The frontier of regulators that see this far ahead [m]: each the optimal preview
    /// regulator of its weights sampled at `control.sample_period` (`preview-lqr`), every
    /// RMS value, the passive leg's too, of the sampled loop.
    #[arg(long, value_name = "METRES", value_parser = metres)]
    pub preview_distance: Option<f64>,
    /// Instead of the frontier, what each look-ahead buys: the least Wk acceleration with the
    /// tyre load at most 1.1x and the deflection at most 1x the passive leg's, for each
    /// distance of the list [m] (`preview_sweep.csv`, `.json`, `.svg`, `.png`).
    #[arg(long, value_name = "LIST", value_delimiter = ',', value_parser = metres, conflicts_with_all = ["preview_distance", "measured", "acc_weighting"])]
    pub preview_sweep: Option<Vec<f64>>,
    /// Output directory (created if missing).
    #[arg(long, default_value = "frontier")]
    pub out: PathBuf,
    #[command(flatten)]
    pub threads: crate::flags::Threads,
}

/// The acceleration of the comfort axis.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum Weighted {
    /// The body acceleration itself.
    Flat,
    /// The ISO 2631-1 `Wk`-weighted body acceleration.
    Wk,
}

/// A look-ahead distance in [0, 50] m.
fn metres(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && (0.0..=50.0).contains(&v) => Ok(v),
        _ => Err(format!("`{s}`: expected a distance in [0, 50] [m]")),
    }
}

/// Checks that the compare run of `--measured` (its `compare.json` beside the CSV, where
/// there is one) was on `road` at `speed` [km/h], its seeds aside: points of another road
/// measured against this road's frontier mean nothing.
fn same_road(measured: &std::path::Path, road: &RoadSpec, speed: f64) -> Result<(), Failure> {
    let json = measured.with_file_name("compare.json");
    let Ok(text) = kangaroo_sim::read_text(&json) else {
        return Ok(());
    };
    let Ok(v) = serde_json::from_str::<serde_json::Value>(&text) else {
        return Ok(());
    };
    let (Some(theirs), Some(their_speed)) = (v["road"].as_str(), v["speed_kmh"].as_f64()) else {
        return Ok(());
    };
    let Ok(mut them) = RoadSpec::parse(theirs) else {
        return Ok(());
    };
    let mut ours = road.clone();
    them.set_seed(0);
    ours.set_seed(0);
    if them != ours || (their_speed - speed).abs() > 1e-9 * speed.max(1.0) {
        return Err(Failure::Input(anyhow!(
            "--measured `{}`: its compare run was on `{theirs}` at {their_speed} km/h (`{}`), not on `{road}` at {speed} km/h; give that run's --road and --speed, or a compare run on this road",
            measured.display(),
            json.display()
        )));
    }
    Ok(())
}

/// Runs `kangaroo frontier`.
pub fn run(g: &Global, a: &FrontierArgs) -> Result<(), Failure> {
    let model = resolve(g)?;
    if !(2..=1000).contains(&a.points) {
        return Err(Failure::Input(anyhow!(
            "--points `{}`: expected 2 to 1000 points",
            a.points
        )));
    }
    if !(a.speed.is_finite() && a.speed > 0.0 && a.speed <= 400.0) {
        return Err(Failure::Input(anyhow!(
            "--speed `{}`: expected a speed in (0, 400] [km/h]",
            a.speed
        )));
    }
    let measured = match &a.measured {
        Some(p) => Some((
            p.display().to_string(),
            kangaroo_sim::read_text(p)
                .map_err(|e| Failure::Input(anyhow!("--measured `{}`: {e}", p.display())))?,
        )),
        None => None,
    };
    let road = RoadSpec::parse(&a.road)
        .map_err(|e| Failure::Input(anyhow!("--road `{}`: {e}", a.road)))?;
    if let Some(p) = &a.measured {
        same_road(p, &road, a.speed)?;
    }
    let noise = road_noise(&road, a.speed)?;
    let weighting = match a.acc_weighting {
        Weighted::Flat => AccWeighting::Flat,
        Weighted::Wk => AccWeighting::Wk,
    };
    // The output directory is made once every flag has been read, so bad input leaves none.
    crate::out_path::out_dir("--out", &a.out)?;
    if let Some(distances) = &a.preview_sweep {
        let sweep = preview_sweep(&model, &noise, a.speed / 3.6, distances, a.threads.count)?;
        let files = sweep.write(&a.out)?;
        println!(
            "What look-ahead buys on `{road}` at {} km/h (linear leg, preview LQR sampled every {} s, force weight {:.3e} 1/N²)\n",
            a.speed, sweep.sample_period_s, sweep.force_weight
        );
        print!("{}", sweep.text_table());
        println!("\nwrote {} files to {}", files.len(), a.out.display());
        return Ok(());
    }
    let preview = a.preview_distance.map(|d| FrontierPreview {
        distance_m: d,
        speed_mps: a.speed / 3.6,
    });
    let mut f = frontier_with_preview(
        &model,
        &noise,
        a.points,
        weighting,
        a.threads.count,
        preview,
    )?;
    if let Some((name, text)) = measured {
        let pts = f.measured(&name, &text)?;
        f.points.extend(pts);
    }
    let files = f.write(&a.out)?;
    if let Some(d) = a.preview_distance {
        println!("Regulators that see {d} m ahead (preview LQR, sampled loops):");
    }
    println!(
        "LQR frontier of {} on `{}` at {} km/h: white road velocity of intensity {:.3e} m²/s through a low-pass at {:.1} Hz; force weight {:.3e} 1/N², deflection RMS at most the passive leg's\n",
        f.acc_column(),
        road,
        a.speed,
        f.road_intensity_m2ps,
        f.road_cutoff_hz,
        f.force_weight
    );
    print!("{}", f.text_table());
    println!("\nwrote {} files to {}", files.len(), a.out.display());
    Ok(())
}
