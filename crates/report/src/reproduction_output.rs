//! Writing a reproduction: CSV and JSON for every table and curve, SVG and PNG figures, the
//! animation of the pothole run, and the Markdown and HTML reports. Computed CSV numbers are
//! rounded to 12 significant digits and written shortest ([`kangaroo_analysis::number`]), so the
//! files are byte-identical for identical results.

use crate::animation::animation;
use crate::animation_frames::{AnimatedRun, AnimationOptions};
use crate::document::{html, markdown};
use crate::figures::Panel;
use crate::figures::draw::{Axes, Layout, svg};
use crate::figures::fig12::fig12;
use crate::figures::fig13::{baseline_panels, fig13};
use crate::output_dir::OutputDir;
use crate::report_doc::{Figures, document};
use kangaroo_analysis::number;
use kangaroo_experiments::{ExperimentError, Reproduction, claims};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn opt(x: Option<f64>) -> String {
    x.map_or(String::new(), number)
}

/// Column names of `table6.csv`.
pub const TABLE6_COLUMNS: &str = "road,speed_kmh,band,record_s,records,z_min_m,z_max_m,z_rms_m,\
a_min_mps2,a_max_mps2,a_rms_mps2,z_min_sd_m,z_max_sd_m,z_rms_sd_m,a_min_sd_mps2,a_max_sd_mps2,\
a_rms_sd_mps2,expected_z_rms_m,expected_a_rms_mps2,paper_z_min_m,paper_z_max_m,paper_z_rms_m,\
paper_a_min_mps2,paper_a_max_mps2,paper_a_rms_mps2";

fn table6_csv(rep: &Reproduction) -> String {
    let mut s = format!("{TABLE6_COLUMNS}\n");
    for r in &rep.table6 {
        let _ = write!(
            s,
            "{},{},{},{},{}",
            r.road,
            r.speed_kmh,
            r.band,
            number(r.record_s),
            r.records
        );
        for v in r.z.iter().chain(&r.a).chain(&r.z_sd).chain(&r.a_sd) {
            let _ = write!(s, ",{}", number(*v));
        }
        for v in r.expected_rms.iter().chain(&r.paper_z).chain(&r.paper_a) {
            let _ = write!(s, ",{}", opt(*v));
        }
        s.push('\n');
    }
    s
}

/// Column names of `table7.csv`: the means over the records, then their standard deviations.
pub const TABLE7_COLUMNS: &str = "model,case,road,speed_kmh,band,mode,records,record_s,z_min_m,\
z_max_m,z_rms_m,z_decrease_pct,a_min_mps2,a_max_mps2,a_rms_mps2,a_decrease_pct,z_min_sd_m,\
z_max_sd_m,z_rms_sd_m,z_decrease_sd_pct,a_min_sd_mps2,a_max_sd_mps2,a_rms_sd_mps2,\
a_decrease_sd_pct,paper_z_min_m,paper_z_max_m,paper_z_rms_m,paper_z_decrease_pct,\
paper_a_min_mps2,paper_a_max_mps2,paper_a_rms_mps2,paper_a_decrease_pct,beyond_limits_fraction,\
max_beyond_limit_deg,stop_contacts,lift_offs";

fn table7_csv(rep: &Reproduction) -> String {
    let mut s = format!("{TABLE7_COLUMNS}\n");
    for r in &rep.table7 {
        let _ = write!(
            s,
            "{},{},{},{},{},{},{},{}",
            r.model,
            r.case,
            r.road,
            r.speed_kmh,
            r.band,
            r.mode,
            r.records,
            number(r.record_s)
        );
        for v in r.z.iter().chain(&r.a).chain(&r.z_sd).chain(&r.a_sd) {
            let _ = write!(s, ",{}", number(*v));
        }
        let p = r.paper.as_ref();
        for i in 0..8 {
            let v = p.and_then(|p| if i < 4 { p.z[i] } else { p.a[i - 4] });
            let _ = write!(s, ",{}", opt(v));
        }
        let _ = writeln!(
            s,
            ",{},{},{},{}",
            number(r.beyond_limits),
            number(r.max_beyond_deg),
            r.stop_contacts,
            r.lift_offs
        );
    }
    s
}

fn claims_csv(checks: &[kangaroo_experiments::ClaimCheck]) -> String {
    let q = |s: &str| format!("\"{}\"", s.replace('"', "'"));
    let mut s = String::from("id,figure,claim,paper_value,unit,ours,holds\n");
    for c in checks {
        let p = &c.paper;
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{}",
            p.id,
            p.figure,
            q(&p.claim),
            p.value,
            p.unit,
            q(&c.ours),
            c.holds.map_or("", |h| if h { "yes" } else { "no" })
        );
    }
    s
}

/// How the report's animation is made: 30 frames per simulated second, four times slower.
const REPORT_ANIMATION: AnimationOptions = AnimationOptions {
    fps: 30.0,
    from: None,
    to: None,
    speedup: 0.25,
    max_frames: crate::animation_frames::MAX_FRAMES,
};

/// The outputs of a [`Reproduction`]: every file of `kangaroo reproduce`, the report among them.
pub trait ReproductionOutput {
    /// Writes every output file into `dir` (created if missing); returns the paths written.
    fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, ExperimentError>;
}

impl ReproductionOutput for Reproduction {
    fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, ExperimentError> {
        let mut out = OutputDir::create(dir)?;
        let json = |v: &dyn erased::Json| v.json();
        let checks = claims(self)?;
        out.put("table6.csv", &table6_csv(self))?;
        out.put("table6.json", &json(&self.table6))?;
        out.put("table7.csv", &table7_csv(self))?;
        out.put("table7.json", &json(&self.table7))?;
        out.put("claims.csv", &claims_csv(&checks))?;
        out.put("claims.json", &json(&checks))?;
        out.put("baseline.json", &json(&self.baseline))?;
        out.put("linear.json", &json(&self.linear))?;
        out.put("metrics.csv", &crate::metrics_table::csv(self))?;
        if !self.control.is_empty() {
            out.put(
                "control.csv",
                &crate::control_section::control_csv(&self.control),
            )?;
        }
        if let Some(p) = &self.pneumatics {
            out.put(
                "valve_control.csv",
                &crate::control_section::control_csv(&p.valve),
            )?;
            out.put(
                "comfort_per_watt.csv",
                &crate::pneumatics_section::watt_csv(p),
            )?;
        }
        if let Some(reach) = &self.reach {
            let cells = kangaroo_experiments::cells(reach, &kangaroo_experiments::paper_table7()?);
            out.put(
                "reachability.csv",
                &crate::reachability_section::csv(reach, &cells),
            )?;
            out.put(
                "reachability_points.csv",
                &crate::reachability_section::points_csv(reach, &cells),
            )?;
        }
        out.put("fig13.json", &json(&self.response))?;
        let f12 = fig12(self);
        let f13 = fig13(&self.response);
        let base = baseline_panels(&self.response);
        for p in f12.iter().chain(&f13).chain(&base) {
            out.put(&format!("{}.csv", p.id), &p.to_csv())?;
        }
        out.put("fig12.json", &json(&f12))?;
        out.put("baseline_fr.json", &json(&base))?;
        let points = self.config.plot_points;
        let grid = |cols, px| Layout {
            cols,
            panel_px: px,
            max_points: points,
            axes: Axes::default(),
        };
        let specs: [(&str, &str, &[Panel], Layout); 3] = [
            (
                "fig12",
                "Fig. 12: vertical response of the suspension (ours; solid: the bump or rising step, dashed: the pothole or falling step; random roads: seed 1)",
                &f12,
                grid(2, (600, 340)),
            ),
            (
                "fig13",
                "Fig. 13: frequency response of the suspension (ours; dashed: exact linearised passive leg; the y axis stops at three times the exact peak, the CSV has every value)",
                &f13,
                grid(2, (640, 440)),
            ),
            (
                "baseline",
                "Passive kangaroo leg against the conventional quarter car, swept (solid) and exact linearised (dashed)",
                &base,
                grid(2, (640, 440)),
            ),
        ];
        let watt: Vec<Panel> = self
            .pneumatics
            .iter()
            .map(crate::pneumatics_section::watt_panel)
            .collect();
        let mut figs: Figures = Vec::new();
        let mut pngs = Vec::new();
        let watt_spec = (!watt.is_empty()).then_some((
            "comfort_per_watt",
            "Comfort per watt: Wk a_w over passive against the compressor power per corner, valve-fed muscles",
            &watt[..],
            grid(1, (900, 560)),
        ));
        for (stem, caption, panels, layout) in specs.into_iter().chain(watt_spec) {
            let text = svg(stem, panels, &layout)?;
            out.put(&format!("{stem}.svg"), &text)?;
            pngs.push(out.png(stem, panels, &layout)?);
            figs.push((stem.into(), caption.into(), text));
        }
        if let Some(a) = &self.animated {
            let title = format!(
                "{} mode, the {} of the {} case at {} km/h",
                a.mode.name(),
                a.run,
                a.case,
                a.speed_kmh
            );
            let run = AnimatedRun::of_trajectory(&self.model, a.speed_kmh, &a.trajectory, &title)?;
            let shown = animation(&run, &REPORT_ANIMATION)?;
            out.put("animation.svg", &shown.svg)?;
            let caption = format!(
                "The leg in the {} of the {} case ({} mode, {} km/h), played {} times slower (animation.svg)",
                a.run,
                a.case,
                a.mode.name(),
                a.speed_kmh,
                1.0 / REPORT_ANIMATION.speedup
            );
            figs.push(("animation".into(), caption, shown.svg));
        }
        let doc = document(self, &figs, &checks);
        out.put("report.md", &markdown(&doc))?;
        out.put(
            "report.html",
            &html("Reproduction of the paper's section 5", &doc),
        )?;
        let run = serde_json::json!({
            "config": self.config,
            "model": self.model,
            "jobs": self.jobs,
            "wall_time_s": self.wall_time_s,
            "timing_s": self.timing,
            "provenance": self.provenance,
        });
        out.put("run.json", &format!("{run:#}\n"))?;
        out.written.extend(pngs);
        Ok(out.written)
    }
}

/// Pretty JSON of any serialisable value (a trait object so one closure serves every type).
mod erased {
    /// A value that can be written as pretty JSON.
    pub trait Json {
        /// The JSON text, with a final newline.
        fn json(&self) -> String;
    }
    impl<T: serde::Serialize> Json for T {
        fn json(&self) -> String {
            serde_json::to_string_pretty(self)
                .map_or_else(|e| format!("{{\"error\": \"{e}\"}}"), |s| s + "\n")
        }
    }
}
