//! `kangaroo response`: the stepped-sine frequency response (Eqs. 16, 17) of the leg in any
//! modes and of the quarter car, with the exact linearised response beside each linear system:
//! `DIR/response_<system>.csv`, `response.json` and log–log plots (`response.svg`, `.png`).

use crate::failure::Failure;
use crate::global::Global;
use crate::global::resolve;
use anyhow::{Context, anyhow};
use clap::{Args, ValueEnum};
use kangaroo_experiments::{
    ExperimentError, Frequencies, ResponseConfig, ResponseRequest, response,
};
use kangaroo_report::{Axes, ResponseOutput};
use kangaroo_sim::Model;
use std::path::PathBuf;

/// Scale of a frequency axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FrequencyAxis {
    /// Logarithmic.
    Log,
    /// Linear.
    Linear,
}

/// `kangaroo response`.
#[derive(Debug, Args)]
pub struct ResponseArgs {
    /// Comma-separated systems: the leg in any mode (passive, fuzzy, pid, bias, skyhook,
    /// groundhook, hybrid) and quarter-car.
    #[arg(long, default_value = "passive,fuzzy,pid,quarter-car")]
    pub systems: String,
    /// Lowest frequency [Hz] of the log-spaced grid.
    #[arg(
        long,
        alias = "from",
        default_value_t = 0.1,
        allow_negative_numbers = true
    )]
    pub f_min: f64,
    /// Highest frequency [Hz] of the log-spaced grid.
    #[arg(
        long,
        alias = "to",
        default_value_t = 25.0,
        allow_negative_numbers = true
    )]
    pub f_max: f64,
    /// Number of log-spaced frequencies.
    #[arg(long, default_value_t = 60)]
    pub points: usize,
    /// Explicit comma-separated frequencies [Hz], in place of --f-min/--f-max/--points.
    #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["f_min", "f_max", "points"])]
    pub freqs: Option<String>,
    /// Road amplitude A [m] of the sine z = A sin 2πft (Eq. 16).
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub amplitude: f64,
    /// How each frequency is simulated: `steady` (from the linearised steady state until the
    /// RMS has converged) or `paper` (transient dropped, K = 10 periods).
    #[arg(long, value_enum, default_value = "steady")]
    pub sweep: crate::flags::SweepArg,
    /// Scale of the plots' frequency axes.
    #[arg(long, value_enum, default_value = "log")]
    pub frequency_axis: FrequencyAxis,
    #[command(flatten)]
    pub threads: crate::flags::Threads,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Integrate with the model's own solver settings instead of RK4 at the controller
    /// period (as `reproduce` does).
    #[arg(long)]
    pub model_solver: bool,
    /// Vehicle speed [km/h] of a half car's response (`--vehicle half-car`): the rear wheel
    /// meets the road the front met wheelbase/speed earlier (default 60).
    #[arg(long, value_parser = crate::flags::speed_kmh)]
    pub speed: Option<f64>,
    /// A half car's seat forward of the CG [m] (its `seat_acc_z_mps2_per_m`; default 0.25).
    #[arg(long, allow_negative_numbers = true)]
    pub seat_x: Option<f64>,
    /// A half car's seat above the CG [m] (default 0.3).
    #[arg(long, allow_negative_numbers = true)]
    pub seat_z: Option<f64>,
    /// Output directory (created if missing).
    #[arg(long, default_value = "response")]
    pub out: PathBuf,
}

/// Turns the flags into a validated configuration.
fn config(a: &ResponseArgs, model: &Model) -> Result<(Model, ResponseConfig), ExperimentError> {
    let frequencies = match &a.freqs {
        Some(list) => Frequencies::Explicit(
            list.split(',')
                .map(|x| {
                    x.trim().parse().map_err(|_| ExperimentError::Input {
                        flag: "--freqs".into(),
                        value: list.clone(),
                        allowed: format!(
                            "comma-separated numbers [Hz] (`{}` is not one)",
                            x.trim()
                        ),
                    })
                })
                .collect::<Result<Vec<f64>, ExperimentError>>()?,
        ),
        None => Frequencies::LogSpaced {
            f_min: a.f_min,
            f_max: a.f_max,
            points: a.points,
        },
    };
    ResponseRequest {
        systems: a.systems.clone(),
        frequencies,
        amplitude_m: a.amplitude,
        method: a.sweep.method(),
        threads: Some(a.threads.count),
        progress: !a.quiet,
        model_solver: a.model_solver,
    }
    .prepare(model)
}

/// Runs `kangaroo response`.
pub fn run(g: &Global, a: &ResponseArgs) -> Result<(), Failure> {
    let model = resolve(g)?;
    if model.vehicle.is_some() {
        return vehicle(a, &model);
    }
    if let Some(v) = a.speed {
        return Err(Failure::Input(anyhow!(
            "--speed {v}: the leg's response is to a sine in time and does not depend on speed; give --speed for a half car (--vehicle half-car) or leave it out"
        )));
    }
    if a.seat_x.is_some() || a.seat_z.is_some() {
        return Err(Failure::Input(anyhow!(
            "--seat-x/--seat-z: a half car's seat (--vehicle half-car); the leg has no seat, so leave them out"
        )));
    }
    let (model, config) = config(a, &model)?;
    crate::out_path::out_dir("--out", &a.out)?;
    let r = response(&model, &config)?;
    let axes = Axes {
        linear_frequency: a.frequency_axis == FrequencyAxis::Linear,
        log_y: true,
    };
    let files = r.write(&a.out, axes)?;
    let simulated: f64 = r
        .systems
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.simulated_s))
        .sum();
    println!(
        "swept {} systems at {} frequencies ({} to {} Hz, A = {} m, {} method) in {:.2} s, \
         {simulated:.0} s simulated",
        r.systems.len(),
        r.f_hz.len(),
        r.f_hz.first().copied().unwrap_or(f64::NAN),
        r.f_hz.last().copied().unwrap_or(f64::NAN),
        config.sweep.amplitude_m,
        config.sweep.method.name(),
        r.wall_time_s
    );
    for s in &r.systems {
        let peak = s
            .points
            .iter()
            .max_by(|a, b| a.body_acc.total_cmp(&b.body_acc));
        if let Some(p) = peak {
            println!(
                "  {:<12} peak H_a {:.3} at {} Hz{}",
                s.system.name(),
                p.body_acc,
                p.f_hz,
                if s.exact.is_some() {
                    " (exact linearised response beside it)"
                } else {
                    ""
                }
            );
        }
    }
    println!("wrote {} files to {}", files.len(), a.out.display());
    Ok(())
}

/// The half car's response: `DIR/vehicle_response.csv` ([`kangaroo_sim::VEHICLE_RESPONSE_COLUMNS`])
/// and `DIR/vehicle_response.json`, exact for the linearised passive half car; the flags of the
/// sweep (`--systems`, `--amplitude`, `--sweep`, …) are the leg's and are refused.
fn vehicle(a: &ResponseArgs, model: &Model) -> Result<(), Failure> {
    let defaults = <ResponseArgs as clap::FromArgMatches>::from_arg_matches(
        &<ResponseArgs as clap::Args>::augment_args(clap::Command::new("response"))
            .get_matches_from(["response"]),
    )
    .map_err(|e| Failure::Input(anyhow!("{e}")))?;
    for (flag, given) in [
        ("--systems", a.systems != defaults.systems),
        ("--amplitude", a.amplitude != defaults.amplitude),
        ("--sweep", a.sweep != defaults.sweep),
        ("--model-solver", a.model_solver),
        (
            "--frequency-axis",
            a.frequency_axis != defaults.frequency_axis,
        ),
    ] {
        if given {
            return Err(Failure::Input(anyhow!(
                "{flag}: a half car's response is its linearisation's, exact and passive, with no sweep to set and no plot drawn; leave {flag} out"
            )));
        }
    }
    let freqs = match &a.freqs {
        Some(list) => list
            .split(',')
            .map(|x| {
                x.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|f| f.is_finite() && *f > 0.0 && *f <= 1e4)
                    .ok_or_else(|| {
                        Failure::Input(anyhow!(
                            "--freqs {list}: comma-separated frequencies in (0, 1e4] Hz (`{}` is not one)",
                            x.trim()
                        ))
                    })
            })
            .collect::<Result<Vec<f64>, Failure>>()?,
        None => {
            let f = kangaroo_experiments::log_spaced(a.f_min, a.f_max, a.points)?;
            if a.f_max > 1e4 {
                return Err(Failure::Input(anyhow!(
                    "--f-max {}: a half car's response is computed up to 1e4 Hz; give at most that",
                    a.f_max
                )));
            }
            f
        }
    };
    if let Some(why) = kangaroo_sim::build_vehicle(model)?.unstable()? {
        return Err(Failure::Input(anyhow!(
            "{why}: the response of a half car that does not stand is not a transmissibility"
        )));
    }
    let speed_kmh = a.speed.unwrap_or(60.0);
    let seat = kangaroo_sim::Seat::on(model, a.seat_x, a.seat_z)?;
    let wheelbase = model.vehicle.as_ref().map_or(0.0, |v| v.wheelbase_m);
    let rows = kangaroo_sim::vehicle_response(model, speed_kmh / 3.6, seat, &freqs)?;
    crate::out_path::out_dir("--out", &a.out)?;
    let _lock = kangaroo_sim::DirLock::acquire(&a.out)
        .map_err(|e| Failure::Input(anyhow!("--out: {e}")))?;
    let csv = a.out.join("vehicle_response.csv");
    kangaroo_sim::write_atomic(&csv, |w| kangaroo_sim::write_vehicle_response_csv(&rows, w))
        .with_context(|| format!("writing {}", csv.display()))
        .map_err(Failure::Run)?;
    let lead = wheelbase / (speed_kmh / 3.6);
    let peak = |col: usize| {
        rows.iter()
            .max_by(|x, y| x.0[col].total_cmp(&y.0[col]))
            .map_or((f64::NAN, f64::NAN), |r| (r.0[0], r.0[col]))
    };
    let json = serde_json::json!({
        "provenance": crate::provenance::provenance(model),
        "speed_kmh": speed_kmh,
        "wheelbase_lead_s": lead,
        "seat": seat,
        "columns": kangaroo_sim::VEHICLE_RESPONSE_COLUMNS,
        "rows": rows,
        "heave_peak": {"f_hz": peak(1).0, "m_per_m": peak(1).1},
        "pitch_peak": {"f_hz": peak(2).0, "rad_per_m": peak(2).1},
        "first_heave_null_hz": 1.0 / (2.0 * lead),
        "first_pitch_null_hz": 1.0 / lead,
    });
    crate::out_path::write_json(&a.out.join("vehicle_response.json"), &json)?;
    println!(
        "half car, passive, at {speed_kmh} km/h (the rear {lead:.4} s behind the front), {} frequencies: heave peaks at {:.3} m/m at {:.3} Hz, pitch at {:.4} rad/m at {:.3} Hz; the wheelbase filters heave out at {:.3} Hz and pitch at {:.3} Hz (and their odd and whole multiples); wrote 2 files to {}",
        rows.len(),
        peak(1).1,
        peak(1).0,
        peak(2).1,
        peak(2).0,
        1.0 / (2.0 * lead),
        1.0 / lead,
        a.out.display()
    );
    Ok(())
}
