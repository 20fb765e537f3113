//! The `kangaroo` command line: parses flags, resolves the model, and hands off to the
//! library crates. Exit codes: 0 success, 2 bad input, 1 a run that failed.

mod args;
mod fuzzy_cmd;
mod model_cmd;
mod modes_cmd;
mod reproduce_cmd;
mod road_cmd;
mod simulate_cmd;

use clap::Parser;
use std::process::ExitCode;

/// A failure, classified for the exit code.
pub enum Failure {
    /// Bad input (exit code 2).
    Input(anyhow::Error),
    /// A run that failed (exit code 1).
    Run(anyhow::Error),
}

impl<E: Into<anyhow::Error>> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure::Input(e.into())
    }
}

fn main() -> ExitCode {
    let cli = args::Cli::parse();
    let result = match &cli.command {
        args::Command::Model(a) => model_cmd::run(&cli.global, a),
        args::Command::Modes(a) => modes_cmd::run(&cli.global, a),
        args::Command::Simulate(a) => simulate_cmd::run(&cli.global, a),
        args::Command::Fuzzy(a) => fuzzy_cmd::run(&cli.global, a),
        args::Command::Road(a) => road_cmd::run(a),
        args::Command::Reproduce(a) => reproduce_cmd::run(&cli.global, a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
        Err(Failure::Run(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}
