//! Command-line flags.

use clap::{Parser, Subcommand};

/// Simulator of the PAM bionic kangaroo-leg suspension and of the suspensions it is compared with.
#[derive(Debug, Parser)]
#[command(name = "kangaroo", version, about)]
pub struct Cli {
    /// Options for every subcommand.
    #[command(flatten)]
    pub global: crate::global::Global,
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print the model (the embedded paper model unless --model or --set change it).
    Model(crate::model_cmd::ModelArgs),
    /// Linearised natural frequencies, damping ratios and mode shapes at equilibrium.
    Modes(crate::modes_cmd::ModesArgs),
    /// Simulate a run and write DIR/trajectory.csv and DIR/summary.json.
    Simulate(crate::simulate_cmd::SimulateArgs),
    /// Write the fuzzy controller's control surfaces (CSV) or export it as a MATLAB .fis file.
    Fuzzy(crate::fuzzy_cmd::FuzzyArgs),
    /// Evaluate any Mamdani .fis file (MATLAB's, fuzzylite's) at CSV points or on a grid.
    Fis(crate::fis_cmd::FisArgs),
    /// Write a road profile (t, x, z, vz, az) or compare the Table 6 road statistics.
    Road(crate::road_cmd::RoadArgs),
    /// Run N seeded random roads × modes × a parameter grid in parallel; write one summary row
    /// per run (DIR/runs.csv), each metric's distribution (DIR/distribution.csv, .json) and
    /// its box plot per mode (DIR/distribution.svg, .png).
    Ensemble(crate::ensemble_cmd::EnsembleArgs),
    /// Reproduce every table and figure of the paper's section 5 beside the paper's values,
    /// with a conventional quarter-car baseline (DIR/report.html, report.md, CSV, JSON, plots).
    Reproduce(crate::reproduce_cmd::ReproduceArgs),
    /// Run the leg in each controller mode and the quarter car on the same road; one table of
    /// metrics with ratios to the first system (DIR/compare.csv, .json, .md, overlaid plots).
    Compare(crate::compare_cmd::CompareArgs),
    /// Export the leg plant, or the half car with --vehicle half-car, as a Functional Mock-up Unit
    /// (FMI 3.0 or 2.0 co-simulation).
    Fmu(crate::fmu_cmd::FmuArgs),
    /// The LQR frontier of body acceleration against tyre load on the linearised leg, with every
    /// mode's linear point and a compare run's measured points (DIR/frontier.csv, points.csv,
    /// frontier.svg, .png).
    Frontier(crate::frontier_cmd::FrontierArgs),
    /// Stepped-sine frequency response of the leg in any modes and of the quarter car, with
    /// the exact linearised response beside each linear system (DIR/response_*.csv, .json,
    /// log–log plots).
    Response(crate::response_cmd::ResponseArgs),
    /// Plot a `simulate` output directory (DIR/plot.svg, DIR/plot.png).
    Plot(crate::plot_cmd::PlotArgs),
    /// Animate a `simulate` output directory: the leg to scale on its road, lines coloured by
    /// force and pressure, stops flashing, a cursor on body acceleration (DIR/animation.svg).
    Animate(crate::animate_cmd::AnimateArgs),
    /// Find the values of model keys (gains, stiffnesses, …) that minimise a metric over
    /// training roads under constraints, checked on held-out roads (DIR/tune.json, tuned.toml).
    Tune(crate::tune_cmd::TuneCmdArgs),
    /// Morris screening or Sobol' indices of run metrics over model and road keys
    /// (DIR/indices.csv, .json, samples.csv, a chart).
    Sensitivity(crate::sensitivity_cmd::SensitivityCmdArgs),
    /// One muscle alone: its force over pressures and contractions, or a pressure step through its valve (CSV on standard output).
    ///
    /// The muscle is the model's: `pam.force_law` (`paper`, Eq. 9, or `catalogue`, the fit to
    /// Festo's DMSP-20 curves), `pam.polytropic_index`, `pam.dead_volume` [m³],
    /// `pam.valve.sonic_conductance` [m³/(s·Pa)], `pam.valve.critical_ratio`,
    /// `pam.valve.subsonic_index`, `pam.valve.bandwidth_hz`, `pam.valve.dead_band`,
    /// `pam.valve.loop_kp`, `pam.valve.loop_ki` and `pam.supply.pressure` [Pa], whatever
    /// `pam.dynamics` says (`kangaroo model --resolved` lists them).
    Pam(crate::pam_cmd::PamArgs),
    /// The half car: kangaroo legs at both axles of a pitching body against conventional struts
    /// of the same ride frequencies, and the quarter leg, on random roads; each leg variant's
    /// stability on the vehicle (DIR/vehicle_study.csv, vehicle_modes.csv, .json, .md).
    VehicleStudy(crate::vehicle_study_cmd::VehicleStudyArgs),
}
