//! The accuracy each solver setting buys with valve-fed muscles (`pam.dynamics = "valve"`)
//! and with lagged pressures (`"lag"`), on 10 s class-D runs (60 km/h, seeds 1 to `seeds`):
//! the differences from a reference run (RK4 at a fine step) of the Wk-weighted body
//! acceleration, the dynamic tyre load, the air drawn, the supply's lowest pressure, the
//! share of samples with a saturated valve, and the largest and the RMS chamber-pressure
//! difference over the recorded samples (every controller sample); with the work (steps,
//! rejected steps, right-hand sides) and the CPU time of each run. Each figure is the median
//! over the seeds and, in brackets, the largest; the work and CPU time are their mean.
//!
//! `cargo run --release -p kangaroo-bench --example valve_accuracy [duration_s] [modes]
//! [dynamics] [seeds] [reference_step_s] [settings]` (default: 10 s, `lqr,pid`, `lag,valve`,
//! 1 seed, 5e-6 s, every setting; `settings` lists RK4 steps and dopri5 tolerances, e.g.
//! `rk4:1e-4,dopri5:1e-7`)

use kangaroo_bench::thread_cpu_time;
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Method, Mode, Model, RunOutput, Scenario, SolverParams};

/// The chamber pressures' channels [bar].
const PRESSURES: [&str; 3] = [
    "foot_pam_pressure_bar",
    "calf_pam_pressure_bar",
    "thigh_pam_pressure_bar",
];

/// One run of `mode` under `dynamics` with `solver` on the road of `seed`, and its thread
/// CPU time [s].
fn measure(
    dynamics: &str,
    mode: Mode,
    solver: SolverParams,
    duration: f64,
    seed: u64,
) -> Result<(RunOutput, f64), String> {
    let mut model =
        Model::resolve(None, &[format!("pam.dynamics={dynamics}")]).map_err(|e| e.to_string())?;
    model.solver = solver;
    let mut ctl = mode.controller(&model).map_err(|e| e.to_string())?;
    let start = thread_cpu_time().unwrap_or(f64::NAN);
    let scenario = Scenario {
        road: RoadSpec::parse(&format!("iso8608:class=D,seed={seed}")).expect("valid spec"),
        speed_kmh: 60.0,
        duration,
        record_every: 1,
    };
    let out = kangaroo_sim::run(&model, &scenario, ctl.as_mut()).map_err(|e| e.to_string())?;
    Ok((out, thread_cpu_time().unwrap_or(f64::NAN) - start))
}

fn rk4(step: f64) -> SolverParams {
    SolverParams {
        method: Method::Rk4,
        step,
        ..SolverParams::default()
    }
}

fn dopri(rtol: f64) -> SolverParams {
    SolverParams {
        method: Method::Dopri5,
        rtol,
        atol: rtol * 1e-3,
        ..SolverParams::default()
    }
}

/// A metric of `out`, NaN where absent.
fn metric(out: &RunOutput, name: &str) -> f64 {
    out.metrics.get(name).unwrap_or(f64::NAN)
}

/// The largest and the RMS difference [bar] of the chamber pressures between two runs over
/// their recorded samples (the RMS over the three muscles' channels together).
fn pressure_difference(a: &RunOutput, b: &RunOutput) -> (f64, f64) {
    let (mut max, mut sum, mut count) = (0.0f64, 0.0, 0usize);
    for name in PRESSURES {
        let x = a.trajectory.channel(name).expect("a channel");
        let y = b.trajectory.channel(name).expect("a channel");
        for (p, q) in x.iter().zip(&y) {
            let d = (p - q).abs();
            max = max.max(d);
            sum += d * d;
            count += 1;
        }
    }
    (max, (sum / count as f64).sqrt())
}

/// The errors of `out` against the reference `r`, in the table's order.
fn errors(out: &RunOutput, r: &RunOutput) -> [f64; 7] {
    let rel = |m: &str| (metric(out, m) - metric(r, m)).abs() / metric(r, m).abs();
    let abs = |m: &str| (metric(out, m) - metric(r, m)).abs();
    let (max, rms) = pressure_difference(out, r);
    [
        rel("body_acc_wk_rms_mps2"),
        rel("dynamic_tyre_load_rms_n"),
        rel("air_drawn_lps"),
        abs("supply_pressure_min_pa"),
        abs("valve_saturated_fraction"),
        max,
        rms,
    ]
}

/// The median and the largest of `v` (NaN, an absent metric, if any is NaN).
fn median_max(mut v: Vec<f64>) -> (f64, f64) {
    if v.iter().any(|x| x.is_nan()) || v.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    v.sort_by(f64::total_cmp);
    let k = v.len() / 2;
    let median = if v.len() % 2 == 1 {
        v[k]
    } else {
        0.5 * (v[k - 1] + v[k])
    };
    (median, v[v.len() - 1])
}

/// A solver setting named as on the command line: `rk4:STEP` or `dopri5:RTOL`.
fn setting(spec: &str) -> (String, SolverParams) {
    let (method, value) = spec.split_once(':').expect("rk4:STEP or dopri5:RTOL");
    let v: f64 = value.parse().expect("a number");
    match method {
        "rk4" => (format!("rk4 h = {v:e} s"), rk4(v)),
        "dopri5" => (format!("dopri5 rtol = {v:e}"), dopri(v)),
        _ => panic!("rk4:STEP or dopri5:RTOL, not {spec}"),
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let duration: f64 = args
        .next()
        .map_or(10.0, |a| a.parse().expect("a duration [s]"));
    let modes: Vec<Mode> = args
        .next()
        .unwrap_or_else(|| "lqr,pid".into())
        .split(',')
        .map(|m| Mode::parse(m).expect("a mode"))
        .collect();
    let dynamics: Vec<String> = args
        .next()
        .unwrap_or_else(|| "lag,valve".into())
        .split(',')
        .map(String::from)
        .collect();
    let seeds: u64 = args
        .next()
        .map_or(1, |a| a.parse().expect("a number of seeds"));
    let reference_step: f64 = args.next().map_or(5e-6, |a| a.parse().expect("a step [s]"));
    let cases: Vec<(String, SolverParams)> = args
        .next()
        .unwrap_or_else(|| {
            "rk4:1e-3,rk4:5e-4,rk4:2e-4,rk4:1e-4,rk4:5e-5,rk4:2e-5,rk4:1e-5,\
             dopri5:1e-6,dopri5:1e-7,dopri5:1e-8,dopri5:1e-9,dopri5:1e-10"
                .into()
        })
        .split(',')
        .map(setting)
        .collect();
    for &mode in &modes {
        for d in &dynamics {
            let references: Vec<RunOutput> = (1..=seeds)
                .map(|seed| {
                    let (r, cpu) = measure(d, mode, rk4(reference_step), duration, seed)
                        .expect("the reference runs");
                    println!(
                        "{} {d} seed {seed}, reference rk4 h = {reference_step:e} s ({cpu:.1} s CPU): Wk RMS {:.9} m/s², dynamic tyre load RMS {:.6} N, air drawn {:.6} l/s, supply min {:.1} Pa, saturated {:.4}",
                        mode.name(),
                        metric(&r, "body_acc_wk_rms_mps2"),
                        metric(&r, "dynamic_tyre_load_rms_n"),
                        metric(&r, "air_drawn_lps"),
                        metric(&r, "supply_pressure_min_pa"),
                        metric(&r, "valve_saturated_fraction"),
                    );
                    r
                })
                .collect();
            println!(
                "| {} {d}: setting | Wk RMS (rel.) | tyre load RMS (rel.) | air drawn (rel.) | supply min [Pa] | saturated share | chamber pressure, max [bar] | chamber pressure, RMS [bar] | steps | rejected | rhs | CPU [s] |",
                mode.name()
            );
            println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
            for (name, p) in &cases {
                let mut all: Vec<[f64; 7]> = Vec::new();
                let (mut work, mut cpu) = ([0u64; 3], 0.0);
                let mut failure = None;
                for (seed, r) in (1..=seeds).zip(&references) {
                    match measure(d, mode, *p, duration, seed) {
                        Ok((out, t)) => {
                            all.push(errors(&out, r));
                            let s = out.stats;
                            work[0] += s.steps;
                            work[1] += s.rejected;
                            work[2] += s.rhs_evaluations;
                            cpu += t;
                        }
                        Err(e) => {
                            failure = Some(format!("seed {seed} fails: {e}"));
                            break;
                        }
                    }
                }
                if let Some(f) = failure {
                    println!("| {name} | {f} | | | | | | | | | | |");
                    continue;
                }
                let n = seeds as f64;
                let cell = |k: usize, digits: usize, exp: bool| {
                    let (median, max) = median_max(all.iter().map(|e| e[k]).collect());
                    match exp {
                        true => format!("{median:.digits$e} ({max:.digits$e})"),
                        false => format!("{median:.digits$} ({max:.digits$})"),
                    }
                };
                println!(
                    "| {name} | {} | {} | {} | {} | {} | {} | {} | {:.0} | {:.0} | {:.0} | {:.2} |",
                    cell(0, 1, true),
                    cell(1, 1, true),
                    cell(2, 1, true),
                    cell(3, 0, false),
                    cell(4, 4, false),
                    cell(5, 1, true),
                    cell(6, 1, true),
                    work[0] as f64 / n,
                    work[1] as f64 / n,
                    work[2] as f64 / n,
                    cpu / n
                );
            }
        }
    }
}
