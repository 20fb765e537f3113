//! Drawing panels with plotters, as SVG text (inlined in the HTML report) and as PNG files,
//! labelled with the embedded DejaVu Sans (registered once; no system font is needed).

use super::panel::{Mark, Panel, Stroke, decimate};
use kangaroo_experiments::ExperimentError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::path::Path;
use std::sync::OnceLock;

/// DejaVu Sans (see `assets/LICENSE-DejaVu.txt`).
const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Line colours, one per system in the order of [`SYSTEM_COLOURS`] (passive, fuzzy, PID and
/// the baseline first, as the paper's figures have them), then grey for reference curves.
const PALETTE: [RGBColor; 14] = [
    RGBColor(0, 0, 0),
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 90, 80),
    RGBColor(120, 0, 60),
    RGBColor(60, 60, 160),
    RGBColor(127, 127, 127),
];

/// Every system's colour (an index into the palette), the same in every figure: `compare`,
/// `frontier`, `response` and the paper's figures.
const SYSTEM_COLOURS: [&str; 13] = [
    "passive",
    "fuzzy",
    "pid",
    "quarter-car",
    "bias",
    "skyhook",
    "groundhook",
    "hybrid",
    "lqr",
    "lqr-observer",
    "zero-command",
    "preview-lqr",
    "mpc",
];

/// The colour of a reference curve that is no system (the LQR frontier).
pub const REFERENCE_COLOUR: usize = SYSTEM_COLOURS.len();

/// The colour of the system or mode `name` ([`SYSTEM_COLOURS`]); any other name gets the
/// reference colour.
pub fn system_colour(name: &str) -> usize {
    SYSTEM_COLOURS
        .iter()
        .position(|s| s.eq_ignore_ascii_case(name))
        .unwrap_or(REFERENCE_COLOUR)
}

/// Width of the margin right of every plot that holds its legend [px].
pub(crate) const LEGEND_PX: u32 = 170;

/// The palette's colour `index` ([`system_colour`], [`REFERENCE_COLOUR`]).
pub(crate) fn colour(index: usize) -> RGBColor {
    PALETTE[index % PALETTE.len()]
}

/// Shading of a marked span.
fn mark_colour(mark: Mark) -> RGBColor {
    match mark {
        Mark::StopContact => RGBColor(255, 127, 14),
        Mark::LiftOff => RGBColor(31, 119, 180),
    }
}

/// Registers the font once per process.
pub(crate) fn font() -> Result<(), ExperimentError> {
    static DONE: OnceLock<bool> = OnceLock::new();
    if *DONE.get_or_init(|| register_font("sans-serif", FontStyle::Normal, FONT).is_ok()) {
        Ok(())
    } else {
        Err(ExperimentError::Plot {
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
    /// The size of a figure of `panels` panels (width, height) [px].
    pub(crate) fn size(&self, panels: usize) -> (u32, u32) {
        let rows = panels.div_ceil(self.cols.max(1)) as u32;
        (self.panel_px.0 * self.cols as u32, self.panel_px.1 * rows)
    }
}

/// The mesh, the series and the legend of one panel, on a chart of either axis kind.
macro_rules! chart_body {
    ($chart:ident, $p:ident, $layout:ident, $y0:ident, $y1:ident, $e:ident) => {
        let (p, layout, y0, y1, e, chart) = ($p, $layout, $y0, $y1, &$e, &mut $chart);
        let x_span = p.x.last().copied().unwrap_or(1.0) - p.x.first().copied().unwrap_or(0.0);
        chart
            .configure_mesh()
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .label_style(("sans-serif", 12))
            .x_label_formatter(&|v| tick_on(*v, x_span))
            .y_label_formatter(&|v| tick_on(*v, y1 - y0))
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
                .margin_right(10 + LEGEND_PX)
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
        legend(area, p).map_err(e)?;
    }
    root.present().map_err(e)
}

/// The legend of panel `p` in the margin reserved right of its plot, off the data: one entry
/// per kind of shaded span and per series, each with its swatch.
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &Panel,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, _) = area.dim_in_pixel();
    let x = w as i32 - LEGEND_PX as i32;
    let font = ("sans-serif", 11).into_font().color(&BLACK);
    let mut y = 40;
    let entry = |label: &str, y: &mut i32| {
        let r = area.draw(&Text::new(
            label.to_string(),
            (x + 22, *y - 6),
            font.clone(),
        ));
        *y += 15;
        r
    };
    for mark in [Mark::StopContact, Mark::LiftOff] {
        if p.spans.iter().any(|s| s.mark == mark) {
            let fill = mark_colour(mark).mix(0.25).filled();
            area.draw(&Rectangle::new([(x, y - 5), (x + 16, y + 5)], fill))?;
            entry(mark.label(), &mut y)?;
        }
    }
    for s in &p.series {
        let colour = PALETTE[s.colour % PALETTE.len()];
        let line = colour.stroke_width(1);
        match s.stroke {
            Stroke::Solid => area.draw(&PathElement::new(vec![(x, y), (x + 16, y)], line))?,
            Stroke::Dashed => {
                area.draw(&PathElement::new(vec![(x, y), (x + 6, y)], line))?;
                area.draw(&PathElement::new(vec![(x + 10, y), (x + 16, y)], line))?;
            }
            Stroke::Dot => area.draw(&Circle::new((x + 8, y), 3, colour.filled()))?,
            Stroke::Ring => area.draw(&Circle::new((x + 8, y), 3, colour.stroke_width(2)))?,
        }
        entry(&s.label, &mut y)?;
    }
    Ok(())
}

/// A tick label: the value rounded to 12 significant digits and written shortest, so that a
/// grid value of −0.0 or 0.30000000000000004 reads `0` or `0.3`.
pub(crate) fn tick(v: f64) -> String {
    kangaroo_analysis::number(v)
}

/// A tick label on an axis spanning `span`: [`tick`], and `0` for a value within a
/// billionth of the span of zero (a grid value such as −1.38777878078e-17, the rounding error
/// of the ticks' steps).
pub(crate) fn tick_on(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span.abs() {
        "0".into()
    } else {
        tick(v)
    }
}

/// The panels as an SVG document.
pub fn svg(name: &str, panels: &[Panel], layout: &Layout) -> Result<String, ExperimentError> {
    font()?;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, layout.size(panels.len())).into_drawing_area();
        draw(&root, panels, layout).map_err(|message| ExperimentError::Plot {
            name: name.into(),
            message,
        })?;
    }
    Ok(out)
}

/// The panels as a PNG file at `path`.
pub fn png(path: &Path, panels: &[Panel], layout: &Layout) -> Result<(), ExperimentError> {
    font()?;
    kangaroo_sim::write_atomic_via_path(
        path,
        |tmp| {
            let root = BitMapBackend::new(tmp, layout.size(panels.len())).into_drawing_area();
            draw(&root, panels, layout).map_err(|message| ExperimentError::Plot {
                name: path.display().to_string(),
                message,
            })
        },
        |source| ExperimentError::Io {
            path: path.display().to_string(),
            source,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_near_zero_read_zero_and_the_rest_as_written() {
        assert_eq!(tick_on(-1.3877787807814457e-17, 0.4), "0");
        assert_eq!(tick_on(0.30000000000000004, 1.0), "0.3");
        assert_eq!(tick_on(1e-12, 1e-11), "1e-12");
    }

    #[test]
    fn every_system_has_a_colour_of_its_own() {
        let mut names: Vec<&str> = kangaroo_sim::Mode::EVERY.iter().map(|m| m.name()).collect();
        names.push("quarter-car");
        let mut colours: Vec<usize> = names.iter().map(|n| system_colour(n)).collect();
        assert!(colours.iter().all(|&c| c < REFERENCE_COLOUR), "{names:?}");
        colours.sort();
        colours.dedup();
        assert_eq!(colours.len(), names.len());
        assert!(PALETTE.len() > REFERENCE_COLOUR);
        // The paper's figures colour passive, fuzzy, PID and the baseline 0, 1, 2, 3.
        let paper = ["passive", "fuzzy", "pid", "quarter-car"].map(system_colour);
        assert_eq!(paper, [0, 1, 2, 3]);
    }
}
