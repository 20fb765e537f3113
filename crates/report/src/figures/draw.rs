//! Drawing panels with plotters, as SVG text (inlined in the HTML report) and as PNG files,
//! labelled with the embedded DejaVu Sans (registered once; no system font is needed).

use super::panel::{Mark, Panel, Stroke, decimate};
use crate::error::ReportError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::path::Path;
use std::sync::OnceLock;

/// DejaVu Sans (see `assets/LICENSE-DejaVu.txt`).
const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Line colours: passive, fuzzy, PID, baseline, then extras.
const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
];

/// Shading of a marked span.
fn mark_colour(mark: Mark) -> RGBColor {
    match mark {
        Mark::StopContact => RGBColor(255, 127, 14),
        Mark::LiftOff => RGBColor(31, 119, 180),
    }
}

/// Registers the font once per process.
pub(crate) fn font() -> Result<(), ReportError> {
    static DONE: OnceLock<bool> = OnceLock::new();
    if *DONE.get_or_init(|| register_font("sans-serif", FontStyle::Normal, FONT).is_ok()) {
        Ok(())
    } else {
        Err(ReportError::Plot {
            name: "font".into(),
            message: "the embedded DejaVu Sans could not be registered".into(),
        })
    }
}

/// The layout of a figure: panels in a grid of `cols` columns, each `panel_px` pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// Columns of panels.
    pub cols: usize,
    /// Size of one panel (width, height) [px].
    pub panel_px: (u32, u32),
    /// Largest number of points drawn per series.
    pub max_points: usize,
    /// The axes' scales.
    pub axes: Axes,
}

/// How the axes are scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Axes {
    /// Frequency axes (an x column `f_…`) linear instead of logarithmic.
    pub linear_frequency: bool,
    /// Logarithmic y axes (values ≤ 0 are not drawn).
    pub log_y: bool,
}

impl Layout {
    fn size(&self, panels: usize) -> (u32, u32) {
        let rows = panels.div_ceil(self.cols.max(1)) as u32;
        (self.panel_px.0 * self.cols as u32, self.panel_px.1 * rows)
    }
}

/// The mesh, the series and the legend of one panel, on a chart of either axis kind.
macro_rules! chart_body {
    ($chart:ident, $p:ident, $layout:ident, $y0:ident, $y1:ident, $e:ident) => {
        let (p, layout, y0, y1, e, chart) = ($p, $layout, $y0, $y1, &$e, &mut $chart);
        chart
            .configure_mesh()
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .label_style(("sans-serif", 12))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(e)?;
        // Shaded spans under the curves, one legend entry per kind.
        for mark in [Mark::StopContact, Mark::LiftOff] {
            let fill = mark_colour(mark).mix(0.25).filled();
            let rects: Vec<_> = p
                .spans
                .iter()
                .filter(|s| s.mark == mark)
                .map(|s| Rectangle::new([(s.from, y0), (s.to, y1)], fill))
                .collect();
            if !rects.is_empty() {
                chart
                    .draw_series(rects)
                    .map_err(e)?
                    .label(mark.label())
                    .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 16, y + 5)], fill));
            }
        }
        for s in &p.series {
            let pts: Vec<(f64, f64)> = decimate(&p.x, &s.y, layout.max_points)
                .into_iter()
                .filter(|(_, y)| y.is_finite() && (*y > 0.0 || !layout.axes.log_y))
                .map(|(x, y)| (x, y.clamp(y0, y1)))
                .collect();
            let style = PALETTE[s.colour % PALETTE.len()].stroke_width(1);
            // The legend swatch has the line's own dash pattern.
            let dashed = s.stroke == Stroke::Dashed;
            let legend = move |(x, y): (i32, i32)| {
                // Two segments, touching for a solid line, apart for a dashed one.
                let (a, b) = if dashed { (6, 10) } else { (9, 9) };
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(0, 0), (a, 0)], style)
                    + PathElement::new(vec![(b, 0), (16, 0)], style)
            };
            let colour = PALETTE[s.colour % PALETTE.len()];
            let marker = |fill: bool| {
                move |(x, y): (i32, i32)| {
                    let st = if fill {
                        colour.filled()
                    } else {
                        colour.stroke_width(1)
                    };
                    EmptyElement::at((x + 8, y)) + Circle::new((0, 0), 3, st)
                }
            };
            match s.stroke {
                Stroke::Solid => chart.draw_series(LineSeries::new(pts, style)),
                Stroke::Dashed => chart.draw_series(DashedLineSeries::new(pts, 6, 4, style)),
                Stroke::Dot | Stroke::Ring => {
                    let fill = s.stroke == Stroke::Dot;
                    let st = if fill {
                        colour.filled()
                    } else {
                        colour.stroke_width(2)
                    };
                    let anno = chart
                        .draw_series(pts.into_iter().map(|p| Circle::new(p, 4, st)))
                        .map_err(e)?;
                    anno.label(&s.label).legend(marker(fill));
                    continue;
                }
            }
            .map_err(e)?
            .label(&s.label)
            .legend(legend);
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .label_font(("sans-serif", 11))
            .draw()
            .map_err(e)?;
    };
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[Panel],
    layout: &Layout,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let rows = panels.len().div_ceil(layout.cols.max(1));
    let areas = root.split_evenly((rows, layout.cols.max(1)));
    for (p, area) in panels.iter().zip(areas.iter()) {
        let x0 = p.x.first().copied().unwrap_or(0.0);
        let x1 = p.x.last().copied().unwrap_or(1.0).max(x0 + 1e-9);
        let (y0, y1) = if layout.axes.log_y {
            p.y_range_positive()
        } else {
            p.y_range()
        };
        let builder = || {
            let mut b = ChartBuilder::on(area);
            b.caption(&p.title, ("sans-serif", 15))
                .margin(10)
                .x_label_area_size(34)
                .y_label_area_size(62);
            b
        };
        // Frequency axes (an x column `f_…`) are logarithmic unless asked otherwise, time
        // axes linear; y axes as the layout says.
        let log_x = p.x_name.starts_with("f_") && x0 > 0.0 && !layout.axes.linear_frequency;
        match (log_x, layout.axes.log_y) {
            (true, true) => {
                let mut chart = builder()
                    .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
                    .map_err(e)?;
                chart_body!(chart, p, layout, y0, y1, e);
            }
            (true, false) => {
                let mut chart = builder()
                    .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
                    .map_err(e)?;
                chart_body!(chart, p, layout, y0, y1, e);
            }
            (false, true) => {
                let mut chart = builder()
                    .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
                    .map_err(e)?;
                chart_body!(chart, p, layout, y0, y1, e);
            }
            (false, false) => {
                let mut chart = builder().build_cartesian_2d(x0..x1, y0..y1).map_err(e)?;
                chart_body!(chart, p, layout, y0, y1, e);
            }
        }
    }
    root.present().map_err(e)
}

/// A tick label: the value rounded to 12 significant digits and written shortest, so that a
/// grid value of −0.0 or 0.30000000000000004 reads `0` or `0.3`.
pub(crate) fn tick(v: f64) -> String {
    kangaroo_analysis::number::number(v)
}

/// The panels as an SVG document.
pub fn svg(name: &str, panels: &[Panel], layout: &Layout) -> Result<String, ReportError> {
    font()?;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, layout.size(panels.len())).into_drawing_area();
        draw(&root, panels, layout).map_err(|message| ReportError::Plot {
            name: name.into(),
            message,
        })?;
    }
    Ok(out)
}

/// The panels as a PNG file at `path`.
pub fn png(path: &Path, panels: &[Panel], layout: &Layout) -> Result<(), ReportError> {
    font()?;
    kangaroo_sim::output::write_atomic_via_path(
        path,
        |tmp| {
            let root = BitMapBackend::new(tmp, layout.size(panels.len())).into_drawing_area();
            draw(&root, panels, layout).map_err(|message| ReportError::Plot {
                name: path.display().to_string(),
                message,
            })
        },
        |source| ReportError::Io {
            path: path.display().to_string(),
            source,
        },
    )
}
