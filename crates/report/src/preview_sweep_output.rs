//! The preview sweep's files and table: `preview_sweep.csv`, `preview_sweep.json` and
//! `preview_sweep.svg` / `.png` (the least `Wk` acceleration against the look-ahead).

use crate::figures::draw::{Axes, Layout, svg, system_colour};
use crate::figures::panel::Stroke;
use crate::figures::{Panel, Series};
use crate::output_dir::OutputDir;
use kangaroo_analysis::number;
use kangaroo_experiments::{ExperimentError, PreviewSweep, TYRE_LOAD_BOUND};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The outputs of a [`PreviewSweep`].
pub trait PreviewSweepOutput {
    /// `preview_sweep.csv`: one row per look-ahead.
    fn csv(&self) -> String;
    /// The rows as a text table.
    fn text_table(&self) -> String;
    /// The plot: the least `Wk` acceleration, and its ratio to the passive leg's, against the
    /// look-ahead.
    fn panel(&self) -> Panel;
    /// Writes the files into `dir`, returning their paths.
    fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, ExperimentError>;
}

impl PreviewSweepOutput for PreviewSweep {
    fn csv(&self) -> String {
        let mut s = String::from(
            "distance_m,samples,tyre_load_weight,deflection_weight,body_acc_wk_rms_mps2,dynamic_tyre_load_rms_n,suspension_deflection_rms_m,wk_vs_passive,foot_command_rms_n,calf_command_rms_n,thigh_command_rms_n\n",
        );
        for r in &self.rows {
            let [a, b, c] = r.command_rms_n;
            let cells = [
                r.distance_m,
                r.samples as f64,
                r.tyre_load_weight,
                r.deflection_weight,
                r.body_acc_wk_rms_mps2,
                r.dynamic_tyre_load_rms_n,
                r.suspension_deflection_rms_m,
                r.wk_vs_passive,
                a,
                b,
                c,
            ];
            let _ = writeln!(s, "{}", cells.map(number).join(","));
        }
        s
    }

    fn text_table(&self) -> String {
        let [pw, pt, pd] = self.passive;
        let mut s = format!(
            "passive: a_w {pw:.4} m/s², tyre load {pt:.1} N, deflection {pd:.5} m; bounds: tyre load <= {TYRE_LOAD_BOUND} x, deflection <= 1 x passive\n"
        );
        let _ = writeln!(
            s,
            "{:>10} {:>8} {:>10} {:>10} {:>11} {:>11} {:>10} {:>12}",
            "ahead_m",
            "samples",
            "a_w",
            "vs_passive",
            "tyre_rms_n",
            "defl_rms_m",
            "tyre_weight",
            "vs_0_m"
        );
        // Against the row without a look-ahead, if the sweep has one.
        let first = self
            .rows
            .iter()
            .find(|r| r.distance_m == 0.0)
            .map(|r| r.body_acc_wk_rms_mps2);
        for r in &self.rows {
            let _ = writeln!(
                s,
                "{:>10.3} {:>8} {:>10.4} {:>10.3} {:>11.1} {:>11.5} {:>10.2e} {:>12}",
                r.distance_m,
                r.samples,
                r.body_acc_wk_rms_mps2,
                r.wk_vs_passive,
                r.dynamic_tyre_load_rms_n,
                r.suspension_deflection_rms_m,
                r.tyre_load_weight,
                first.map_or("-".into(), |f| format!("{:.3}", r.body_acc_wk_rms_mps2 / f)),
            );
        }
        s
    }

    fn panel(&self) -> Panel {
        Panel {
            id: "preview_sweep".into(),
            title: "What look-ahead buys: the least Wk acceleration at the tyre-load and deflection bounds".into(),
            x_name: "distance_m".into(),
            x_label: "look-ahead [m]".into(),
            y_label: "Wk-weighted body acceleration RMS over the passive leg's [-]".into(),
            x: self.rows.iter().map(|r| r.distance_m).collect(),
            series: vec![Series {
                name: "wk_vs_passive".into(),
                label: "preview LQR (linear leg)".into(),
                y: self.rows.iter().map(|r| r.wk_vs_passive).collect(),
                colour: system_colour("preview-lqr"),
                stroke: Stroke::Solid,
            }],
            y_cap: None,
            spans: Vec::new(),
        }
    }

    fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, ExperimentError> {
        let mut out = OutputDir::create(dir)?;
        out.put("preview_sweep.csv", &self.csv())?;
        let json = serde_json::to_string_pretty(self).unwrap_or_default();
        out.put("preview_sweep.json", &format!("{json}\n"))?;
        let panels = [self.panel()];
        let layout = Layout {
            cols: 1,
            panel_px: (900, 600),
            max_points: 10_000,
            axes: Axes::default(),
        };
        out.put(
            "preview_sweep.svg",
            &svg("preview_sweep", &panels, &layout)?,
        )?;
        let png = out.png("preview_sweep", &panels, &layout)?;
        out.written.push(png);
        Ok(out.written)
    }
}
