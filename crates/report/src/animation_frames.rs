//! What an animation of one run shows, read and checked before anything is drawn: the run
//! (its recorded channels, the model and the speed of its `summary.json`), the options, and the
//! frames, recorded rows an equal number of rows apart, each with the leg's posture
//! ([`kangaroo_sim::LegFigure`]) and whether a bump stop touched in the rows up to the next.

use crate::run_plot::{Channels, read_trajectory};
use kangaroo_experiments::ExperimentError;
use kangaroo_sim::{COLUMNS, LegFigure, Model, Posture, RecordedPose, Trajectory};
use std::path::Path;

/// The channels an animation reads.
pub const ANIMATED_CHANNELS: [&str; 19] = [
    "t_s",
    "road_z_m",
    "body_z_m",
    "body_acc_mps2",
    "wheel_z_m",
    "theta1_deg",
    "theta2_deg",
    "theta3_deg",
    "theta4_deg",
    "foot_force_n",
    "calf_force_n",
    "thigh_force_n",
    "foot_pam_force_n",
    "calf_pam_force_n",
    "thigh_pam_force_n",
    "foot_pam_pressure_bar",
    "calf_pam_pressure_bar",
    "thigh_pam_pressure_bar",
    "tyre_force_n",
];

/// One run to animate.
#[derive(Debug, Clone)]
pub struct AnimatedRun {
    /// The model it ran.
    pub model: Model,
    /// The vehicle speed [m/s].
    pub speed_mps: f64,
    /// Its recorded channels (at least [`ANIMATED_CHANNELS`]).
    pub channels: Channels,
    /// A title: what ran.
    pub title: String,
    /// A second line: the leg and its muscles, and any warning of the run's summary.
    pub subtitle: String,
}

/// The leg's variant and the muscles' dynamics of `model`, with `warnings` (a summary's).
fn subtitle(model: &Model, warnings: &[String]) -> String {
    let mut parts = vec![
        format!("leg {}", model.variant.label()),
        format!("muscles: {}", model.pam.dynamics.name()),
    ];
    parts.extend(warnings.iter().map(|w| format!("warning: {w}")));
    parts.join("; ")
}

impl AnimatedRun {
    /// A run held in memory: its model, its speed [km/h] and its recorded rows, checked as
    /// [`checked_channels`] checks them.
    pub fn of_trajectory(
        model: &Model,
        speed_kmh: f64,
        trajectory: &Trajectory,
        title: &str,
    ) -> Result<Self, ExperimentError> {
        let channels = COLUMNS
            .iter()
            .filter_map(|&n| Some((n.to_string(), trajectory.channel(n)?)))
            .collect();
        Ok(Self {
            model: model.clone(),
            speed_mps: speed_kmh / 3.6,
            channels: checked_channels(channels, Path::new("the recorded run"))?,
            title: title.into(),
            subtitle: subtitle(model, &[]),
        })
    }

    /// The run of a `kangaroo simulate` output directory `dir`: `trajectory.csv` and
    /// `summary.json`, each checked.
    pub fn read(dir: &Path) -> Result<Self, ExperimentError> {
        let input = |file: &Path, allowed: String| ExperimentError::Input {
            flag: "DIR".into(),
            value: file.display().to_string(),
            allowed,
        };
        if !dir.is_dir() {
            return Err(input(
                dir,
                format!(
                    "a directory written by `kangaroo simulate --out DIR` ({})",
                    if dir.exists() {
                        "this is not a directory"
                    } else {
                        "this one does not exist"
                    }
                ),
            ));
        }
        for name in ["summary.json", "trajectory.csv"] {
            let f = dir.join(name);
            // A FIFO or a device would block or never end; only a file is read.
            if f.exists() && !f.is_file() {
                return Err(input(
                    &f,
                    format!("a regular file, the {name} of a `kangaroo simulate` run"),
                ));
            }
        }
        let file = dir.join("summary.json");
        let text = kangaroo_sim::read_text(&file).map_err(|e| {
            input(
                &file,
                format!("the summary.json of a `kangaroo simulate` run ({e})"),
            )
        })?;
        let json: serde_json::Value = serde_json::from_str(&text).map_err(|e| {
            input(
                &file,
                format!("a JSON file written by `kangaroo simulate` ({e}); run it again"),
            )
        })?;
        let of_simulate = |key: &str| {
            input(
                &file,
                format!(
                    "the summary.json of a `kangaroo simulate` run, which has `{key}`; this one is another command's output"
                ),
            )
        };
        for key in ["provenance", "scenario", "model", "mode"] {
            if json.get(key).is_none() {
                return Err(of_simulate(key));
            }
        }
        if json["model"].get("vehicle").is_some_and(|v| !v.is_null()) {
            return Err(input(
                &file,
                "a run of one leg: this summary.json is of a half car (a [vehicle] section), which `kangaroo animate` does not draw".into(),
            ));
        }
        let speed_kmh = json["scenario"]["speed_kmh"].as_f64().ok_or_else(|| {
            input(
                &file,
                "a summary.json with `scenario.speed_kmh`, a number, as `kangaroo simulate` writes it"
                    .into(),
            )
        })?;
        if !(0.1..=400.0).contains(&speed_kmh) {
            return Err(input(
                &file,
                format!(
                    "`scenario.speed_kmh` in [0.1, 400] km/h, as `kangaroo simulate --speed` takes it; this one is {}",
                    kangaroo_analysis::number(speed_kmh)
                ),
            ));
        }
        let model = Model::resolve(Some(("summary.json", &text)), &[]).map_err(|e| {
            input(
                &file,
                format!("a summary.json whose model loads ({e}); run `kangaroo simulate` again"),
            )
        })?;
        let channels = read_trajectory(&dir.join("trajectory.csv"))?;
        same_run(&channels, &json, &dir.join("trajectory.csv"))?;
        let road = road_name(&json);
        let mode = json["mode"].as_str().unwrap_or("?");
        let warnings: Vec<String> = json["warnings"]
            .as_array()
            .map(|w| {
                w.iter()
                    .filter_map(|v| v.as_str().map(String::from))
                    .collect()
            })
            .unwrap_or_default();
        Ok(Self {
            subtitle: subtitle(&model, &warnings),
            model,
            speed_mps: speed_kmh / 3.6,
            title: format!("{mode} mode, {road} at {speed_kmh} km/h"),
            channels: checked_channels(channels, &dir.join("trajectory.csv"))?,
        })
    }
}

/// Whether `channels` are the rows `summary` was made of: each animated channel's least and
/// largest value as its `channels` statistics give them (to the CSV's rounding), so that a
/// trajectory of another run or model, or one edited, is not drawn under this one's model.
fn same_run(
    channels: &Channels,
    summary: &serde_json::Value,
    file: &Path,
) -> Result<(), ExperimentError> {
    for name in ANIMATED_CHANNELS {
        let Some(c) = channels.get(name) else {
            continue;
        };
        let stats = &summary["channels"][name];
        // Time has no statistics in a summary.
        if stats.is_null() {
            continue;
        }
        let (lo, hi) = c.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |r, &v| {
            (r.0.min(v), r.1.max(v))
        });
        let close = |a: f64, b: Option<f64>| {
            b.is_some_and(|b| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-9))
        };
        if !(close(lo, stats["min"].as_f64()) && close(hi, stats["max"].as_f64())) {
            return Err(ExperimentError::Input {
                flag: "DIR".into(),
                value: file.display().to_string(),
                allowed: format!(
                    "the trajectory of the run its summary.json describes: `{name}` spans [{}, {}] here and [{}, {}] in summary.json, so the two files are of different runs (or one was edited); simulate the run again",
                    kangaroo_analysis::number(lo),
                    kangaroo_analysis::number(hi),
                    stats["min"],
                    stats["max"]
                ),
            });
        }
    }
    Ok(())
}

/// The road of a summary as its command line gave it (`--road SPEC`), else its kind.
fn road_name(json: &serde_json::Value) -> String {
    let args: Vec<&str> = json["provenance"]["command_line"]
        .as_array()
        .map(|a| a.iter().filter_map(|v| v.as_str()).collect())
        .unwrap_or_default();
    let given = args
        .iter()
        .enumerate()
        .find_map(|(i, a)| match a.strip_prefix("--road") {
            Some("") => args.get(i + 1).map(|s| s.to_string()),
            Some(rest) => rest.strip_prefix('=').map(String::from),
            None => None,
        });
    given
        .or_else(|| json["scenario"]["road"]["kind"].as_str().map(String::from))
        .unwrap_or_else(|| "the road".into())
}

/// `channels` if each of [`ANIMATED_CHANNELS`] is there, finite, with at least two rows evenly
/// spaced in time.
pub fn checked_channels(channels: Channels, file: &Path) -> Result<Channels, ExperimentError> {
    let bad = |allowed: String| ExperimentError::Input {
        flag: "DIR".into(),
        value: file.display().to_string(),
        allowed,
    };
    for name in ANIMATED_CHANNELS {
        let Some(c) = channels.get(name) else {
            return Err(bad(format!(
                "a trajectory.csv with a `{name}` column, as `kangaroo simulate` writes it; this one has none, so simulate the run again"
            )));
        };
        if let Some(i) = c.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!(
                "finite values: column `{name}` holds {} in row {} (the run diverged or the file was edited; simulate it again)",
                c[i],
                i + 2
            )));
        }
    }
    let t = &channels["t_s"];
    if t.len() < 2 {
        return Err(bad(format!(
            "at least two recorded rows; this one has {} (simulate a longer run, or a smaller --record-every)",
            t.len()
        )));
    }
    let dt = t[1] - t[0];
    let even = dt > 0.0
        && t.windows(2)
            .all(|w| ((w[1] - w[0]) - dt).abs() <= 1e-6 * dt.max(1e-12));
    if !even {
        return Err(bad(
            "rows evenly spaced in time (`t_s`), as `kangaroo simulate` records them".into(),
        ));
    }
    Ok(channels)
}

/// How an animation is made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnimationOptions {
    /// Frames per second of simulated time (rounded to a whole number of recorded rows).
    pub fps: f64,
    /// First instant shown [s] (`None`: the first row).
    pub from: Option<f64>,
    /// Last instant shown [s] (`None`: the last row).
    pub to: Option<f64>,
    /// Playback speed: simulated seconds per second shown.
    pub speedup: f64,
    /// Most frames one animation may have: a span with more at `fps` is shown at the
    /// highest rate that fits.
    pub max_frames: usize,
}

impl Default for AnimationOptions {
    fn default() -> Self {
        Self {
            fps: 30.0,
            from: None,
            to: None,
            speedup: 1.0,
            max_frames: MAX_FRAMES,
        }
    }
}

/// The default and largest `--max-frames`: 10 minutes at 30 frames a second, a few MB of SVG.
pub const MAX_FRAMES: usize = 18_000;

/// The frames of an animation.
#[derive(Debug, Clone)]
pub struct Frames {
    /// The recorded row of each frame.
    pub rows: Vec<usize>,
    /// Time between frames [s of simulated time].
    pub step_s: f64,
    /// The leg at each frame.
    pub postures: Vec<Posture>,
    /// Per stop (in the leg's order), per interval between frames: a contact in its rows.
    pub contact: Vec<Vec<bool>>,
    /// The stops' names.
    pub stop_names: Vec<String>,
}

impl Frames {
    /// The frames of `run` under `opts`, every row of the shown span placed and checked.
    pub fn of(run: &AnimatedRun, opts: &AnimationOptions) -> Result<Self, ExperimentError> {
        let ch = &run.channels;
        let t = &ch["t_s"];
        let (first, last) = (t[0], t[t.len() - 1]);
        let flag = |flag: &str, value: f64, allowed: String| ExperimentError::Input {
            flag: flag.into(),
            value: value.to_string(),
            allowed,
        };
        if !(opts.fps.is_finite() && opts.fps > 0.0 && opts.fps <= 1000.0) {
            return Err(flag(
                "--fps",
                opts.fps,
                "a frame rate in (0, 1000] frames per simulated second".into(),
            ));
        }
        if !(opts.speedup.is_finite() && opts.speedup >= 0.01 && opts.speedup <= 100.0) {
            return Err(flag(
                "--speedup",
                opts.speedup,
                "a playback speed in [0.01, 100] (1: real time, 0.25: four times slower)".into(),
            ));
        }
        if !(2..=MAX_FRAMES).contains(&opts.max_frames) {
            return Err(flag(
                "--max-frames",
                opts.max_frames as f64,
                format!("a whole number in [2, {MAX_FRAMES}]"),
            ));
        }
        let from = opts.from.unwrap_or(first);
        let to = opts.to.unwrap_or(last);
        let span = format!("an instant of the run, in [{first}, {last}] s");
        if !(from >= first && from <= last) {
            return Err(flag("--from", from, span));
        }
        if !(to >= first && to <= last) {
            return Err(flag("--to", to, span));
        }
        let dt = t[1] - t[0];
        let start = ((from - first) / dt).round() as usize;
        let end = (((to - first) / dt).round() as usize).min(t.len() - 1);
        // The frame rate asked for, lowered until the span fits in max_frames.
        let step = (((1.0 / opts.fps) / dt).round().clamp(1.0, t.len() as f64) as usize)
            .max((end.saturating_sub(start)).div_ceil(opts.max_frames - 1));
        if end < start.saturating_add(step) {
            let (name, value, allowed) = match opts.to {
                Some(_) => (
                    "--to",
                    to,
                    format!(
                        "an instant at least one frame ({} s) after --from {from} s",
                        kangaroo_analysis::number(step as f64 * dt)
                    ),
                ),
                None => (
                    "--from",
                    from,
                    format!(
                        "an instant at least one frame ({} s) before the run's end at {last} s",
                        kangaroo_analysis::number(step as f64 * dt)
                    ),
                ),
            };
            return Err(flag(name, value, allowed));
        }
        let rows: Vec<usize> = (start..=end).step_by(step).collect();
        let mut figure = LegFigure::new(&run.model)?;
        let pose = |i: usize| RecordedPose {
            wheel_z_m: ch["wheel_z_m"][i],
            body_z_m: ch["body_z_m"][i],
            theta_deg: [1, 2, 3, 4].map(|k| ch[&format!("theta{k}_deg")][i]),
        };
        let mut postures = Vec::with_capacity(rows.len());
        let mut contact: Vec<Vec<bool>> = Vec::new();
        let mut stop_names = Vec::new();
        for (f, &row) in rows.iter().enumerate() {
            let next = rows.get(f + 1).copied();
            let end = next.unwrap_or(row + 1);
            for (i, ti) in t.iter().enumerate().take(end).skip(row) {
                let at = format!("trajectory.csv row {} (t = {ti} s)", i + 2);
                let p = figure.posture(&pose(i), &at)?;
                if contact.is_empty() {
                    contact = vec![vec![false; rows.len() - 1]; p.stops.len()];
                    stop_names = p.stops.iter().map(|s| s.name.clone()).collect();
                }
                if next.is_some() {
                    for (c, s) in contact.iter_mut().zip(&p.stops) {
                        c[f] |= s.contact;
                    }
                }
                if i == row {
                    postures.push(p);
                }
            }
        }
        Ok(Self {
            rows,
            step_s: step as f64 * dt,
            postures,
            contact,
            stop_names,
        })
    }
}
