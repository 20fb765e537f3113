//! The half-car study's files and text: `vehicle_study.csv` (each system's metrics, mean and
//! standard deviation over the seeds), `vehicle_modes.csv` (every corner variant's modes),
//! `vehicle_study.json` (everything) and `vehicle_study.md`.

use crate::output_dir::OutputDir;
use kangaroo_analysis::number;
use kangaroo_experiments::{ExperimentError, SystemResult, VehicleStudy};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The outputs of a [`VehicleStudy`].
pub trait VehicleStudyOutput {
    /// `vehicle_study.csv`: `system,metric,mean,sd`.
    fn csv(&self) -> String;
    /// `vehicle_modes.csv`: `variant,stable,frequency_hz,undamped_hz,damping_ratio,kind`.
    fn modes_csv(&self) -> String;
    /// The verdicts, the ride figures and the comparison as text (Markdown tables).
    fn text(&self) -> String;
    /// Writes the files into `dir`, returning their paths.
    fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, ExperimentError>;
}

/// Metrics of the comparison table, in order: name and label.
const TABLE: [(&str, &str); 9] = [
    ("body_acc_wk_rms_mps2", "CG Wk [m/s²]"),
    ("seat_acc_wk_rms_mps2", "seat Wk [m/s²]"),
    ("seat_fore_aft_wd_rms_mps2", "seat fore-aft Wd [m/s²]"),
    ("pitch_acc_we_rms_radps2", "pitch We [rad/s²]"),
    ("seat_vibration_total_mps2", "seat a_v [m/s²]"),
    (
        "front_dynamic_tyre_load_rms_n",
        "front dynamic tyre load RMS [N]",
    ),
    (
        "rear_dynamic_tyre_load_rms_n",
        "rear dynamic tyre load RMS [N]",
    ),
    ("front_deflection_rms_m", "front deflection RMS [m]"),
    ("rear_deflection_rms_m", "rear deflection RMS [m]"),
];

/// The actuators' columns of the control table.
const ACTUATOR: [(&str, &str); 4] = [
    ("actuator_force_rms_n", "actuator force RMS [N]"),
    ("actuator_force_peak_n", "peak [N]"),
    ("actuator_clipped_fraction", "samples clipped"),
    ("actuator_power_mean_w", "mean Σ|f l̇| [W]"),
];

/// What the preview table compares.
const BUYS: [(&str, &str); 6] = [
    ("rear_dynamic_tyre_load_rms_n", "rear tyre load"),
    ("rear_deflection_rms_m", "rear deflection"),
    ("front_dynamic_tyre_load_rms_n", "front tyre load"),
    ("pitch_acc_we_rms_radps2", "pitch We"),
    ("seat_vibration_total_mps2", "seat a_v"),
    ("actuator_power_mean_w", "actuator power"),
];

/// A Markdown table of `systems` in `columns` (metric, label): mean ± sd, `—` where a system
/// has no such metric.
fn table(s: &mut String, systems: &[&SystemResult], columns: &[(&str, &str)]) {
    s.push_str("| system |");
    for (_, label) in columns {
        let _ = write!(s, " {label} |");
    }
    s.push_str("\n| --- |");
    s.push_str(&" --- |".repeat(columns.len()));
    s.push('\n');
    for sys in systems {
        let _ = write!(s, "| {} |", sys.name);
        for (key, _) in columns {
            // The quarter leg's body is at its CG; its tyre load is its one tyre's.
            let key = match (sys.name.as_str(), *key) {
                ("quarter leg", "front_dynamic_tyre_load_rms_n") => "dynamic_tyre_load_rms_n",
                (_, k) => k,
            };
            match sys.metrics.iter().find(|(n, _, _)| n == key) {
                Some((_, mean, sd)) => {
                    let _ = write!(s, " {} ± {} |", sig(*mean), sig(*sd));
                }
                None => s.push_str(" — |"),
            }
        }
        s.push('\n');
    }
}

impl VehicleStudyOutput for VehicleStudy {
    fn csv(&self) -> String {
        let mut s = String::from("system,metric,mean,sd\n");
        for sys in &self.systems {
            for (name, mean, sd) in &sys.metrics {
                let _ = writeln!(s, "{},{name},{},{}", sys.name, number(*mean), number(*sd));
            }
        }
        s
    }

    fn modes_csv(&self) -> String {
        let mut s = String::from("variant,stable,frequency_hz,undamped_hz,damping_ratio,kind\n");
        for v in &self.variants {
            for m in &v.modes {
                let _ = writeln!(
                    s,
                    "\"{}\",{},{},{},{},{}",
                    v.label,
                    v.stable,
                    number(m.frequency_hz),
                    number(m.undamped_hz),
                    number(m.damping_ratio),
                    m.kind
                );
            }
        }
        s
    }

    fn text(&self) -> String {
        let mut s = String::from("## Is the kangaroo leg stable on a half car?\n\n");
        s.push_str("| corners (first the model's, then each kangaroo variant at every kangaroo axle) | stable | modes: undamped Hz (NaN folds), kind | what would hold it |\n| --- | --- | --- | --- |\n");
        for v in std::iter::once(&self.model).chain(&self.variants) {
            let modes: Vec<String> = v
                .modes
                .iter()
                .map(|m| format!("{:.2} {}", m.undamped_hz, m.kind))
                .collect();
            let needed: Vec<String> = v
                .needed
                .iter()
                .map(|(c, k, unit)| format!("{k:.0} {unit} at {c}"))
                .collect();
            let needed = if needed.is_empty() {
                "—".to_string()
            } else {
                format!(
                    "{} (or a guide: wheel=vertical,metatarsal=fixed)",
                    needed.join(", ")
                )
            };
            let _ = writeln!(
                s,
                "| {} | {} | {} | {needed} |",
                v.label,
                if v.stable { "yes" } else { "no" },
                modes.join("; ")
            );
        }
        let labels = self.model.ride.olley().map(|(label, _)| label);
        let _ = writeln!(
            s,
            "\n## Ride figures (Olley)\n\n| half car | {} |\n| --- |{}",
            labels.join(" | "),
            " --- |".repeat(labels.len())
        );
        for (name, r) in [
            (
                format!("the model's ({})", self.model.label),
                self.model.ride,
            ),
            ("conventional (matched)".to_string(), self.conventional_ride),
        ] {
            let values: Vec<String> = r.olley().iter().map(|(_, x)| format!("{x:.3}")).collect();
            let _ = writeln!(s, "| {name} | {} |", values.join(" | "));
        }
        let [(kf, cf), (kr, cr)] = self.conventional_struts;
        let _ = writeln!(
            s,
            "\nThe conventional half car's struts: front {kf:.0} N/m, {cf:.0} N·s/m; rear {kr:.0} N/m, {cr:.0} N·s/m.\n"
        );
        let _ = writeln!(
            s,
            "## Passive ride, mean ± sd over {} seeds\n",
            self.seeds.len()
        );
        let passive: Vec<&SystemResult> = self
            .systems
            .iter()
            .filter(|x| x.mode == "passive")
            .collect();
        table(&mut s, &passive, &TABLE);
        let _ = writeln!(
            s,
            "\n## Under control: the centralised regulator (`lqr`), wheelbase preview (`preview-lqr`) and the paper's controllers at each corner (`fuzzy`, `pid`), mean ± sd over {} seeds\n",
            self.seeds.len()
        );
        let half: Vec<&SystemResult> = self
            .systems
            .iter()
            .filter(|x| x.name != "quarter leg")
            .collect();
        let columns: Vec<(&str, &str)> = TABLE.iter().chain(&ACTUATOR).copied().collect();
        table(&mut s, &half, &columns);
        s.push_str("\n## What the wheelbase preview buys the rear\n\n");
        s.push_str("The change from `lqr` to `preview-lqr` (the same feedback, and the rear wheel's road from the front's), in the runs' means, and the rear road's share of the regulator's expected cost per sample in linear theory.\n\n");
        s.push_str("| half car |");
        for (_, label) in BUYS {
            let _ = write!(s, " {label} |");
        }
        s.push_str(" rear road's cost, previewed/blind (samples) |\n| --- |");
        s.push_str(&" --- |".repeat(BUYS.len() + 1));
        s.push('\n');
        for cost in &self.preview_cost {
            let find = |mode: &str, key: &str| {
                let name = format!("{}, {mode}", cost.system);
                self.systems
                    .iter()
                    .find(|x| x.name == name)
                    .and_then(|x| x.metrics.iter().find(|(n, _, _)| n == key))
                    .map(|(_, mean, _)| *mean)
            };
            let _ = write!(s, "| {} |", cost.system);
            for (key, _) in BUYS {
                match (find("lqr", key), find("preview-lqr", key)) {
                    (Some(a), Some(b)) if a != 0.0 => {
                        let _ = write!(s, " {:+.1} % |", 100.0 * (b / a - 1.0));
                    }
                    _ => s.push_str(" — |"),
                }
            }
            let _ = writeln!(
                s,
                " {:.3} ({}) |",
                cost.previewed / cost.blind,
                cost.samples
            );
        }
        s
    }

    fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, ExperimentError> {
        let mut out = OutputDir::create(dir)?;
        out.put("vehicle_study.csv", &self.csv())?;
        out.put("vehicle_modes.csv", &self.modes_csv())?;
        let json = serde_json::to_string_pretty(self).unwrap_or_default();
        out.put("vehicle_study.json", &format!("{json}\n"))?;
        let head = format!(
            "# Half-car study\n\n`{}` at {} km/h, {} s per run, seeds {:?}; the seat {} m ahead of the CG and {} m above it.\n\n",
            self.road, self.speed_kmh, self.duration_s, self.seeds, self.seat.x_m, self.seat.z_m
        );
        let warnings: String = self
            .warnings
            .iter()
            .map(|w| format!("**Warning:** {w}\n\n"))
            .collect();
        out.put(
            "vehicle_study.md",
            &format!("{head}{warnings}{}", self.text()),
        )?;
        Ok(out.written)
    }
}

/// Four significant digits.
fn sig(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.digits$}")
}
