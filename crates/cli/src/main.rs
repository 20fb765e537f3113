//! The `kangaroo` command line: parses flags, resolves the model, and hands off to the
//! library crates. Exit codes: 0 success, 2 bad input, 1 a run that failed.

mod animate_cmd;
mod args;
mod compare_cmd;
mod ensemble_cmd;
mod failure;
mod fis_cmd;
mod flags;
mod fmu_cmd;
mod frontier_cmd;
mod fuzzy_cmd;
mod global;
mod model_cmd;
mod modes_cmd;
mod out_path;
mod pam_cmd;
mod plot_cmd;
mod provenance;
mod reproduce_cmd;
mod response_cmd;
mod road_cmd;
mod sensitivity_cmd;
mod simulate_cmd;
mod tune_cmd;
mod vehicle_study_cmd;

use clap::Parser;
use failure::Failure;
use std::process::ExitCode;

/// Restores the default action of SIGPIPE, so that `kangaroo modes | head` ends quietly when
/// the reader closes the pipe, as other command-line tools do (Rust's runtime ignores the
/// signal, which turns every later `println!` into a panic).
#[cfg(unix)]
fn default_sigpipe() {
    unsafe extern "C" {
        fn signal(signum: i32, handler: usize) -> usize;
    }
    const SIGPIPE: i32 = 13;
    const SIG_DFL: usize = 0;
    // SAFETY: called once at start-up, before any thread exists; SIG_DFL is always valid.
    unsafe {
        signal(SIGPIPE, SIG_DFL);
    }
}

#[cfg(not(unix))]
fn default_sigpipe() {}

/// A failed write of standard output (a full disk, a closed descriptor) is a failed run, exit
/// 1 with one error line, on every subcommand: `print!` reports it as a panic ("failed printing
/// to stdout: …"), which this hook turns into that line instead of a backtrace.
fn stdout_failures_are_errors() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let text = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if let Some(cause) = text.strip_prefix("failed printing to stdout: ") {
            eprintln!("error: writing standard output: {cause}");
            std::process::exit(1);
        }
        default(info);
    }));
}

fn main() -> ExitCode {
    default_sigpipe();
    stdout_failures_are_errors();
    match run(args::Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("error: {}", message(failure.error()));
            exit_code(&failure)
        }
    }
}

/// Runs the subcommand of `cli`.
fn run(mut cli: args::Cli) -> Result<(), Failure> {
    cli.global = global::Global::from_command_line(std::env::args_os(), cli.global)
        .map_err(|e| Failure::Input(anyhow::anyhow!(e)))?;
    let runs_a_vehicle = matches!(
        cli.command,
        args::Command::Model(_)
            | args::Command::Modes(_)
            | args::Command::VehicleStudy(_)
            | args::Command::Simulate(_)
            | args::Command::Response(_)
            | args::Command::Ensemble(_)
            | args::Command::Tune(_)
            | args::Command::Sensitivity(_)
            | args::Command::Fmu(_)
    );
    if cli.global.vehicle.is_some() && !runs_a_vehicle {
        let instead = match cli.command {
            args::Command::Compare(_) => {
                " (the half car's comparison, kangaroo and conventional half cars and the quarter leg on the same roads, is `kangaroo vehicle-study`)"
            }
            _ => "",
        };
        return Err(Failure::Input(anyhow::anyhow!(
            "--vehicle half-car: this command runs one leg; the half car runs in `kangaroo simulate` (passive, lqr, preview-lqr, or fuzzy, pid, skyhook, groundhook, hybrid at each corner), `response`, `modes`, `ensemble`, `tune`, `sensitivity`, `fmu`, `vehicle-study` and `model`, so leave out --vehicle here{instead}"
        )));
    }
    let reads_no_model = matches!(
        cli.command,
        args::Command::Fis(_)
            | args::Command::Road(_)
            | args::Command::Plot(_)
            | args::Command::Animate(_)
    );
    // A model file with a [vehicle] section (or a --set of a vehicle key) is refused here
    // too, before a batch command starts runs that would each refuse it.
    if !runs_a_vehicle
        && !reads_no_model
        && let Ok(m) = global::resolve_vehicle(&cli.global, false)
        && m.vehicle.is_some()
    {
        return Err(Failure::Input(anyhow::anyhow!(
            "the model has a [vehicle] section (or a --set of a vehicle key): this command runs one leg; the half car runs in `kangaroo simulate` (passive, lqr, preview-lqr, or fuzzy, pid, skyhook, groundhook, hybrid at each corner), `response`, `modes`, `ensemble`, `tune`, `sensitivity`, `fmu`, `vehicle-study` and `model`, so leave out [vehicle] here"
        )));
    }
    match &cli.command {
        args::Command::Model(a) => model_cmd::run(&cli.global, a),
        args::Command::Modes(a) => modes_cmd::run(&cli.global, a),
        args::Command::Simulate(a) => simulate_cmd::run(&cli.global, a),
        args::Command::Fuzzy(a) => fuzzy_cmd::run(&cli.global, a),
        args::Command::Fis(a) => without_model(&cli.global, "fis").and_then(|()| fis_cmd::run(a)),
        args::Command::Road(a) => {
            without_model(&cli.global, "road").and_then(|()| road_cmd::run(a))
        }
        args::Command::Ensemble(a) => ensemble_cmd::run(&cli.global, a),
        args::Command::Reproduce(a) => reproduce_cmd::run(&cli.global, a),
        args::Command::Compare(a) => compare_cmd::run(&cli.global, a),
        args::Command::Frontier(a) => frontier_cmd::run(&cli.global, a),
        args::Command::Response(a) => response_cmd::run(&cli.global, a),
        args::Command::Plot(a) => {
            without_model(&cli.global, "plot").and_then(|()| plot_cmd::run(a))
        }
        args::Command::Animate(a) => {
            without_model(&cli.global, "animate").and_then(|()| animate_cmd::run(a))
        }
        args::Command::Fmu(a) => fmu_cmd::run(&cli.global, a),
        args::Command::Tune(a) => tune_cmd::run(&cli.global, a),
        args::Command::Sensitivity(a) => sensitivity_cmd::run(&cli.global, a),
        args::Command::Pam(a) => pam_cmd::run(&cli.global, a),
        args::Command::VehicleStudy(a) => vehicle_study_cmd::run(&cli.global, a),
    }
}

/// Refuses `--model` and `--set` on a subcommand that reads no model (`road`, `plot`, `animate`, `fis`),
/// rather than ignoring them.
fn without_model(g: &global::Global, command: &str) -> Result<(), Failure> {
    let given = match (&g.model, g.sets.first(), g.vehicle) {
        (Some(file), _, _) => format!("--model {}", file.display()),
        (None, Some(set), _) => format!("--set {set}"),
        (None, None, Some(_)) => "--vehicle".to_string(),
        (None, None, None) => return Ok(()),
    };
    Err(Failure::Input(anyhow::anyhow!(
        "{given}: `kangaroo {command}` reads no model, so it would change nothing; drop it"
    )))
}

/// The exit code of a failed command, one rule for every subcommand: 2 for anything the user's
/// input caused (a road, a key, a reference file, a bad argument), 1 for a run that failed, as
/// [`Failure::is_input`] says.
fn exit_code(failure: &Failure) -> ExitCode {
    ExitCode::from(if failure.is_input() { 2 } else { 1 })
}

/// An error and its causes as one line, `outer: cause: …`, leaving out a cause whose text
/// the line already holds (a library error that writes its source into its own message).
fn message(e: &anyhow::Error) -> String {
    let mut line = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if line.contains(&text) {
            continue;
        }
        if !line.is_empty() {
            line.push_str(": ");
        }
        line.push_str(&text);
    }
    line
}
