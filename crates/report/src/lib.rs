//! The rendering of the kangaroo leg's experiments: the files, tables, figures and reports of
//! results computed by `kangaroo-experiments` (and of the study layer's ensemble, sensitivity
//! and tuning, and of one `simulate` run). Everything here renders what it is given; nothing
//! runs a simulation.
//!
//! ```no_run
//! use kangaroo_report::ReproductionOutput;
//! /// Writes every file of `kangaroo reproduce` for a reproduction computed elsewhere.
//! fn write(rep: &kangaroo_experiments::Reproduction) {
//!     let files = rep.write(std::path::Path::new("results")).unwrap();
//!     assert!(!files.is_empty());
//! }
//! ```
//!
//! ```
//! use kangaroo_report::{Block, markdown};
//! let text = markdown(&[
//!     Block::Heading(1, "Results".into()),
//!     Block::Para("Ours beside the paper's.".into()),
//! ]);
//! assert_eq!(text, "# Results\n\nOurs beside the paper's.\n\n");
//! ```
//!
//! # The reproduction's files and report
//!
//! [`ReproductionOutput::write`] writes everything `kangaroo reproduce` leaves in its
//! directory: CSV and JSON of every table and curve (Tables 6 and 7 beside the paper's, the
//! claims, the baseline, the metrics of every run, Fig. 12 and 13's panels), the figures as SVG
//! and PNG, and `report.md` / `report.html` ([`Block`]s rendered by [`markdown`] and [`html`]):
//! the findings first, the tables, the sections on what control can do ([`control_section`],
//! `control.csv` by [`control_csv`]) and on whether the paper's values can be reached, and why
//! the numbers differ.
//!
//! # The other experiments' files
//!
//! [`CompareOutput`] (`kangaroo compare`: the table of metrics with ratios to the first
//! system, for a terminal and as Markdown, `compare.csv`, the overlaid time histories),
//! [`ResponseOutput`] (`kangaroo response`: a CSV per system, log–log plots), [`FrontierOutput`]
//! (`kangaroo frontier`: the curve, the points and their plot), [`ParetoFront`] (`kangaroo tune
//! --pareto`), the plot of one `simulate` run with its stop contacts and lift-off shaded
//! ([`write_run_plot`]), its animation ([`write_animation`]: the leg to scale on its road as
//! SMIL-animated SVG, [`AnimatedRun`] and [`Frames`] what it shows), the box plot of an ensemble's distributions ([`write_distribution`])
//! and the sensitivity charts ([`write_sensitivity`]).
//!
//! # Figures
//!
//! A figure is a list of [`Panel`]s of [`Series`] over one x axis, written as CSV and drawn with
//! plotters as SVG ([`svg`]) and PNG ([`png`]) on a [`Layout`] ([`Axes`]: log or linear); one
//! colour per system or mode, the same in every figure. Every file is written atomically.
#![warn(missing_docs)]

mod animation;
mod animation_frames;
mod compare_output;
mod control_section;
mod document;
mod figures;
mod findings;
mod frontier_output;
mod metrics_table;
mod output_dir;
mod pareto_output;
mod pneumatics_section;
mod preview_sweep_output;
mod reachability_section;
mod report_doc;
mod report_tables;
mod reproduction_output;
mod response_output;
mod run_plot;
mod vehicle_study_output;

pub use animation::{Animation, WHEEL_RADIUS_M, animation, write_animation, write_svg};
pub use animation_frames::{
    ANIMATED_CHANNELS, AnimatedRun, AnimationOptions, Frames, MAX_FRAMES, checked_channels,
};
pub use compare_output::CompareOutput;
pub use control_section::{control_csv, control_section};
pub use document::{Block, html, markdown};
pub use figures::distribution::write as write_distribution;
pub use figures::draw::{Axes, Layout, png, svg};
pub use figures::panel::{Mark, Panel, Series, Span, Stroke};
pub use figures::sensitivity::write as write_sensitivity;
pub use frontier_output::FrontierOutput;
pub use pareto_output::ParetoFront;
pub use preview_sweep_output::PreviewSweepOutput;
pub use reproduction_output::ReproductionOutput;
pub use response_output::ResponseOutput;
pub use run_plot::{Channels, read_trajectory, run_panels, run_spans, stop_limits, write_run_plot};
pub use vehicle_study_output::VehicleStudyOutput;
