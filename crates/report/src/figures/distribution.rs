//! The box plot of `kangaroo ensemble`'s distributions, `DIR/distribution.svg` and
//! `DIR/distribution.png`: one panel per metric of the console table's compact set
//! ([`kangaroo_study::COMPACT_METRICS`]: a_w, VDV, dynamic tyre load, suspension deflection, air
//! use; a half car's [`kangaroo_study::VEHICLE_COMPACT_METRICS`]), in each
//! one box per mode (per grid point and mode with a design grid, the modes of a grid point side
//! by side under its values), coloured by mode from the shared palette. Whiskers at the 5th
//! and 95th percentiles, the box from the first to the third quartile, a line at the median
//! ([`BoxStats`]), as the figure's title says.
//!
//! Drawn from `runs.csv` alone, so a merged sharded study and an unsharded one draw the same
//! bytes.

use super::draw::{LEGEND_PX, Layout, colour, font, system_colour, tick_on};
use kangaroo_experiments::ExperimentError;
use kangaroo_study::{
    BoxStats, DISTRIBUTION_PNG as PLOT_PNG, DISTRIBUTION_SVG as PLOT_SVG, GroupValues,
    RUNS_CSV as RUNS, run_metrics, select_metrics, values_of_runs,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::{Path, PathBuf};

/// Height of the figure's title band [px].
const TITLE_PX: u32 = 58;
/// Height of a panel's plot, caption and y ticks, without its x labels [px].
const PLOT_PX: u32 = 290;
/// Least width of a panel's plotting area [px].
const MIN_PLOT_PX: u32 = 300;
/// Width given to one box [px].
const SLOT_PX: u32 = 38;
/// Space between the clusters of a grid [px].
const GAP_PX: u32 = 18;
/// The y label area and the margins of a panel [px].
const FRAME_PX: u32 = 92;
/// Height of one line of x labels [px].
const LINE_PX: u32 = 15;
/// Panels this wide or narrower go two to a row [px].
const TWO_UP_PX: u32 = 640;
/// Opacity of a box's fill (its outline and whiskers are opaque).
const FILL: f64 = 0.3;

/// Each compact metric's panel caption and y-axis label (its `runs.csv` column and unit).
const LABELS: [(&str, &str, &str); 12] = [
    (
        "body_acc_wk_rms_mps2",
        "a_w: ISO 2631-1 Wk-weighted body acceleration RMS",
        "body_acc_wk_rms_mps2 [m/s²]",
    ),
    (
        "body_acc_vdv_mps175",
        "VDV: vibration dose value (Wk)",
        "body_acc_vdv_mps175 [m/s^1.75]",
    ),
    (
        "dynamic_tyre_load_rms_n",
        "road holding: dynamic tyre load RMS",
        "dynamic_tyre_load_rms_n [N]",
    ),
    (
        "suspension_deflection_rms_m",
        "working space: suspension deflection RMS",
        "suspension_deflection_rms_m [m]",
    ),
    (
        "air_drawn_lps",
        "air use: free air drawn from the supply",
        "air_drawn_lps [l/s]",
    ),
    (
        "compressor_power_w",
        "compressor power for that air",
        "compressor_power_w [W]",
    ),
    (
        "seat_vibration_total_mps2",
        "a_v: ISO 2631-1 vibration total value at the seat",
        "seat_vibration_total_mps2 [m/s²]",
    ),
    (
        "seat_acc_wk_rms_mps2",
        "seat a_w: Wk-weighted vertical acceleration RMS",
        "seat_acc_wk_rms_mps2 [m/s²]",
    ),
    (
        "pitch_acc_we_rms_radps2",
        "pitch: We-weighted pitch acceleration RMS",
        "pitch_acc_we_rms_radps2 [rad/s²]",
    ),
    (
        "front_dynamic_tyre_load_rms_n",
        "road holding: front dynamic tyre load RMS",
        "front_dynamic_tyre_load_rms_n [N]",
    ),
    (
        "rear_dynamic_tyre_load_rms_n",
        "road holding: rear dynamic tyre load RMS",
        "rear_dynamic_tyre_load_rms_n [N]",
    ),
    (
        "actuator_power_mean_w",
        "actuators' mean mechanical power",
        "actuator_power_mean_w [W]",
    ),
];

/// One box: its mode and its numbers (`None` when no run of the group has a value).
struct Bx {
    mode: String,
    stats: Option<BoxStats>,
}

/// The boxes of one grid point (the whole study without a grid), side by side.
struct Cluster {
    /// The x label's lines: the mode without a grid, else the grid values.
    label: Vec<String>,
    boxes: Vec<Bx>,
}

/// One metric's panel.
struct MetricPanel {
    caption: String,
    y_label: String,
    clusters: Vec<Cluster>,
}

/// The whole figure.
struct Figure {
    title: [String; 2],
    /// Every mode in order of first appearance, for the legend.
    modes: Vec<String>,
    panels: Vec<MetricPanel>,
    layout: Layout,
    /// Width of a panel's plotting area [px] and of each cluster in it.
    plot_w: u32,
    cluster_w: Vec<u32>,
    /// Lines of x labels under every panel.
    label_lines: usize,
    /// Whether the study has a design grid (clusters of a grid point's modes).
    grid: bool,
}

/// Reads `dir/runs.csv` and writes `dir/distribution.svg` and `dir/distribution.png`;
/// returns the files written.
pub fn write(dir: &Path) -> Result<Vec<PathBuf>, ExperimentError> {
    let runs = dir.join(RUNS);
    let plot_error = |e: kangaroo_study::StudyError| ExperimentError::Plot {
        name: runs.display().to_string(),
        message: e.to_string(),
    };
    let metrics = select_metrics("--metric", &[], &run_metrics(&runs).map_err(plot_error)?)
        .map_err(plot_error)?;
    let values = values_of_runs(&runs, &metrics).map_err(plot_error)?;
    font()?;
    let fig = figure(&values)?;
    let size = fig.size();
    let (svg_path, png_path) = (dir.join(PLOT_SVG), dir.join(PLOT_PNG));
    let err = |path: &Path| {
        let name = path.display().to_string();
        move |message: String| ExperimentError::Plot { name, message }
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw(&root, &fig).map_err(err(&svg_path))?;
    }
    kangaroo_sim::write_atomic(&svg_path, |w| w.write_all(svg.as_bytes())).map_err(|source| {
        ExperimentError::Io {
            path: svg_path.display().to_string(),
            source,
        }
    })?;
    kangaroo_sim::write_atomic_via_path(
        &png_path,
        |tmp| {
            let root = BitMapBackend::new(tmp, size).into_drawing_area();
            draw(&root, &fig).map_err(err(&png_path))
        },
        |source| ExperimentError::Io {
            path: png_path.display().to_string(),
            source,
        },
    )?;
    Ok(vec![svg_path, png_path])
}

/// Width of `text` in the tick font [px] (an estimate by its length if the font cannot tell).
fn text_px(text: &str) -> u32 {
    ("sans-serif", 12)
        .into_font()
        .box_size(text)
        .map_or(7 * text.chars().count() as u32, |(w, _)| w)
}

/// The figure of `values` ([`values_of_runs`] of the compact metrics): groups named
/// `mode` or `mode key=value ...`, clustered by grid point in order of first appearance.
fn figure(values: &[(String, Vec<GroupValues>)]) -> Result<Figure, ExperimentError> {
    let mut modes: Vec<String> = Vec::new();
    let mut panels = Vec::with_capacity(values.len());
    let mut grid = false;
    let (mut n_lo, mut n_hi) = (u64::MAX, 0);
    for (metric, groups) in values {
        let mut points: Vec<String> = Vec::new();
        let mut clusters: Vec<Cluster> = Vec::new();
        for g in groups {
            let (mode, point) = g.group.split_once(' ').unwrap_or((&g.group, ""));
            if !modes.iter().any(|m| m == mode) {
                modes.push(mode.to_string());
            }
            let values: Vec<f64> = g.by_seed.iter().map(|(_, v)| *v).collect();
            let stats = BoxStats::of(&values);
            let n = stats.map_or(0, |s| s.n);
            (n_lo, n_hi) = (n_lo.min(n), n_hi.max(n));
            let b = Bx {
                mode: mode.to_string(),
                stats,
            };
            if point.is_empty() {
                clusters.push(Cluster {
                    label: vec![mode.to_string()],
                    boxes: vec![b],
                });
                continue;
            }
            grid = true;
            match points.iter().position(|p| p == point) {
                Some(i) => clusters[i].boxes.push(b),
                None => {
                    points.push(point.to_string());
                    let label = point
                        .split(' ')
                        .map(|kv| match kv.split_once('=') {
                            Some((k, v)) => format!("{}={v}", super::sensitivity::short(k)),
                            None => kv.to_string(),
                        })
                        .collect();
                    clusters.push(Cluster {
                        label,
                        boxes: vec![b],
                    });
                }
            }
        }
        let (caption, y_label) = LABELS
            .iter()
            .find(|(m, _, _)| m == metric)
            .map_or((metric.clone(), metric.clone()), |(_, c, y)| {
                (c.to_string(), y.to_string())
            });
        panels.push(MetricPanel {
            caption,
            y_label,
            clusters,
        });
    }
    let Some(first) = panels.first() else {
        return Err(ExperimentError::Plot {
            name: PLOT_SVG.into(),
            message: "no metric to draw".into(),
        });
    };
    // Every panel has the same clusters (the groups of runs.csv), so one width for each.
    let mut cluster_w: Vec<u32> = first
        .clusters
        .iter()
        .map(|c| {
            let label = c.label.iter().map(|l| text_px(l)).max().unwrap_or(0);
            (SLOT_PX * c.boxes.len() as u32 + GAP_PX).max(label + 10)
        })
        .collect();
    // A few boxes spread over a panel of the least width rather than crowd its left.
    let natural: u32 = cluster_w.iter().sum();
    if natural > 0 && natural < MIN_PLOT_PX {
        for w in &mut cluster_w {
            *w = *w * MIN_PLOT_PX / natural;
        }
    }
    let label_lines = first
        .clusters
        .iter()
        .map(|c| c.label.len())
        .max()
        .unwrap_or(1);
    let plot_w: u32 = cluster_w.iter().sum::<u32>().max(MIN_PLOT_PX);
    let panel_w = plot_w + FRAME_PX;
    let layout = Layout {
        cols: if panel_w <= TWO_UP_PX { 2 } else { 1 },
        panel_px: (panel_w, PLOT_PX + 14 + LINE_PX * label_lines as u32),
        max_points: 0,
        axes: Default::default(),
    };
    let roads = match (n_lo, n_hi) {
        (lo, hi) if lo == hi => format!("{lo} road{}", if lo == 1 { "" } else { "s" }),
        (lo, hi) => format!("{lo}–{hi} roads"),
    };
    let per = if grid { "mode and grid point" } else { "mode" };
    Ok(Figure {
        title: [
            format!(
                "kangaroo ensemble: each metric over the roads, one box per {per} ({roads} each)"
            ),
            "whiskers at the 5th and 95th percentiles, box from the first to the third quartile, \
             line at the median"
                .into(),
        ],
        modes,
        panels,
        layout,
        plot_w,
        cluster_w,
        label_lines,
        grid,
    })
}

impl Figure {
    /// The figure's size (width, height) [px]: the panels' grid, the title band above and the
    /// legend's margin right of it.
    fn size(&self) -> (u32, u32) {
        let (w, h) = self.layout.size(self.panels.len());
        (w + LEGEND_PX, h + TITLE_PX)
    }

    /// The x centre of box `b` of cluster `c` in plot units (pixels of the plotting area).
    fn box_x(&self, c: usize, b: usize, boxes: usize) -> f64 {
        let left: u32 = self.cluster_w[..c].iter().sum();
        let centre = f64::from(left) + f64::from(self.cluster_w[c]) / 2.0;
        centre + (b as f64 - (boxes as f64 - 1.0) / 2.0) * f64::from(SLOT_PX)
    }
}

/// The y range of a panel: its whiskers' span padded by 5 % (a unit range, or ±10 %, if flat).
fn y_range(p: &MetricPanel) -> (f64, f64) {
    let (lo, hi) = p
        .clusters
        .iter()
        .flat_map(|c| &c.boxes)
        .filter_map(|b| b.stats)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
            (a.min(s.p5), b.max(s.p95))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= 0.0 {
        let pad = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - pad, hi + pad);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (w, _) = root.dim_in_pixel();
    let centred = Pos::new(HPos::Center, VPos::Top);
    for (i, line) in fig.title.iter().enumerate() {
        let size = if i == 0 { 16 } else { 13 };
        root.draw(&Text::new(
            line.clone(),
            ((w - LEGEND_PX) as i32 / 2, 10 + 22 * i as i32),
            ("sans-serif", size).into_font().color(&BLACK).pos(centred),
        ))
        .map_err(e)?;
    }
    let (_, body) = root.split_vertically(TITLE_PX);
    let (grid_w, _) = fig.layout.size(fig.panels.len());
    let (panels, margin) = body.split_horizontally(grid_w);
    let rows = fig.panels.len().div_ceil(fig.layout.cols);
    let areas = panels.split_evenly((rows, fig.layout.cols));
    let label_font = ("sans-serif", 12).into_font().color(&BLACK).pos(centred);
    for (p, area) in fig.panels.iter().zip(areas.iter()) {
        let (y0, y1) = y_range(p);
        let mut chart = ChartBuilder::on(area)
            .caption(&p.caption, ("sans-serif", 14))
            .margin(10)
            .x_label_area_size(14 + LINE_PX * fig.label_lines as u32)
            .y_label_area_size(FRAME_PX - 20)
            .build_cartesian_2d(0.0..f64::from(fig.plot_w), y0..y1)
            .map_err(e)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(0)
            .y_desc(&p.y_label)
            .label_style(("sans-serif", 12))
            .y_label_formatter(&|v| tick_on(*v, y1 - y0))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(e)?;
        // With a grid, a faint line between the grid points' clusters.
        if fig.grid {
            let mut x = 0;
            let sep = RGBColor(200, 200, 200).stroke_width(1);
            for w in &fig.cluster_w[..fig.cluster_w.len().saturating_sub(1)] {
                x += w;
                let x = f64::from(x);
                chart
                    .draw_series([PathElement::new(vec![(x, y0), (x, y1)], sep)])
                    .map_err(e)?;
            }
        }
        for (c, cluster) in p.clusters.iter().enumerate() {
            let n = cluster.boxes.len();
            for (b, bx) in cluster.boxes.iter().enumerate() {
                let Some(s) = bx.stats else { continue };
                let x = fig.box_x(c, b, n);
                let half = 0.34 * f64::from(SLOT_PX);
                let cap = 0.5 * half;
                let col = colour(system_colour(&bx.mode));
                let line = col.stroke_width(2);
                chart
                    .draw_series([
                        Rectangle::new(
                            [(x - half, s.q1), (x + half, s.q3)],
                            col.mix(FILL).filled(),
                        ),
                        Rectangle::new([(x - half, s.q1), (x + half, s.q3)], line),
                    ])
                    .map_err(e)?;
                chart
                    .draw_series([
                        PathElement::new(vec![(x, s.q3), (x, s.p95)], line),
                        PathElement::new(vec![(x, s.q1), (x, s.p5)], line),
                        PathElement::new(vec![(x - cap, s.p95), (x + cap, s.p95)], line),
                        PathElement::new(vec![(x - cap, s.p5), (x + cap, s.p5)], line),
                        PathElement::new(
                            vec![(x - half, s.p50), (x + half, s.p50)],
                            BLACK.stroke_width(3),
                        ),
                    ])
                    .map_err(e)?;
            }
            // The cluster's label under the axis, one line each.
            let left: u32 = fig.cluster_w[..c].iter().sum();
            let centre = f64::from(left) + f64::from(fig.cluster_w[c]) / 2.0;
            let (px, py) = chart.backend_coord(&(centre, y0));
            for (i, l) in cluster.label.iter().enumerate() {
                root.draw(&Text::new(
                    l.clone(),
                    (px, py + 6 + (LINE_PX as i32) * i as i32),
                    label_font.clone(),
                ))
                .map_err(e)?;
            }
        }
    }
    legend(&margin, &fig.modes).map_err(e)?;
    root.present().map_err(e)
}

/// The legend in the margin right of the panels: a swatch per mode, then a key to one box.
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    modes: &[String],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = ("sans-serif", 12).into_font().color(&BLACK);
    let left = Pos::new(HPos::Left, VPos::Center);
    let (x, mut y) = (12, 30);
    for m in modes {
        let col = colour(system_colour(m));
        area.draw(&Rectangle::new([(x, y - 6), (x + 16, y + 6)], col.filled()))?;
        area.draw(&Text::new(m.clone(), (x + 24, y), font.pos(left)))?;
        y += 20;
    }
    // A key to the box: what each of its lines is.
    let grey = RGBColor(110, 110, 110).stroke_width(2);
    let (bx, top) = (x + 8, y + 24);
    let at = |f: i32| top + f;
    area.draw(&PathElement::new(vec![(bx, at(0)), (bx, at(20))], grey))?;
    area.draw(&PathElement::new(vec![(bx, at(60)), (bx, at(80))], grey))?;
    for yy in [at(0), at(80)] {
        area.draw(&PathElement::new(vec![(bx - 5, yy), (bx + 5, yy)], grey))?;
    }
    area.draw(&Rectangle::new([(bx - 9, at(20)), (bx + 9, at(60))], grey))?;
    area.draw(&PathElement::new(
        vec![(bx - 9, at(38)), (bx + 9, at(38))],
        BLACK.stroke_width(3),
    ))?;
    for (label, f) in [
        ("95th percentile", 0),
        ("third quartile", 20),
        ("median", 38),
        ("first quartile", 60),
        ("5th percentile", 80),
    ] {
        area.draw(&Text::new(label, (bx + 16, at(f)), font.pos(left)))?;
    }
    Ok(())
}
