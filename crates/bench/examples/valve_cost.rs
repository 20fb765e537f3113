//! What valve-fed muscles (`pam.dynamics = "valve"`) cost against lagged pressures (`"lag"`):
//! thread CPU time per class-D run (60 km/h, seeds 1–4, default solver) made alone and as
//! one group of four in lanes, for each mode, the two dynamics alternating run by run within a
//! round; with the right-hand sides of each run and whether each lane is its run alone.
//!
//! The ratio of the two dynamics is given round by round and of each one's fastest round, the
//! one least disturbed by other load on the machine.
//!
//! The roads are tabulated once before the rounds (`RoadTables`), so the figures are the
//! integration and each sample's work, what differs between the two dynamics; no trajectory is
//! recorded, as in `kangaroo ensemble`.
//!
//! `cargo run --release -p kangaroo-bench --example valve_cost [rounds] [modes] [dynamics]
//! [duration_s]` (default: 3 rounds, `lqr,pid,fuzzy`, `lag,valve`, 10 s; one dynamics alone,
//! or shorter runs, is a workload for `perf record` or callgrind)

use kangaroo_bench::thread_cpu_time;
use kangaroo_road::RoadSpec;
use kangaroo_sim::{LaneRun, Mode, Model, RoadTables, RunOutput, Scenario, run_lanes_with};

/// Roads of a batch: seeds 1 to 4, one group of lanes.
const SEEDS: [u64; 4] = [1, 2, 3, 4];

fn scenario(seed: u64, duration: f64) -> Scenario {
    Scenario {
        road: RoadSpec::parse(&format!("iso8608:class=D,seed={seed}")).expect("valid spec"),
        speed_kmh: 60.0,
        duration,
        record_every: Scenario::RECORD_START_ONLY,
    }
}

/// Makes the runs of `scenarios` under `model` and `mode`, all in one call (`batch`: in lanes)
/// or one call each (alone); their outputs and the thread CPU time of the calls [s].
fn runs(
    model: &Model,
    mode: Mode,
    scenarios: &[Scenario],
    tables: &RoadTables,
    batch: bool,
) -> (Vec<RunOutput>, f64) {
    let mut ctls: Vec<_> = scenarios
        .iter()
        .map(|_| mode.controller(model).expect("mode builds"))
        .collect();
    let lane_runs: Vec<LaneRun<'_>> = scenarios
        .iter()
        .zip(&mut ctls)
        .map(|(scenario, c)| LaneRun {
            model,
            scenario,
            controller: c.as_mut(),
            start: None,
        })
        .collect();
    let start = thread_cpu_time().unwrap_or(f64::NAN);
    let results = if batch {
        run_lanes_with(lane_runs, Some(tables))
    } else {
        lane_runs
            .into_iter()
            .flat_map(|r| run_lanes_with(vec![r], Some(tables)))
            .collect()
    };
    let cpu = thread_cpu_time().unwrap_or(f64::NAN) - start;
    let outs = results
        .into_iter()
        .map(|r| r.expect("the run succeeds"))
        .collect();
    (outs, cpu)
}

/// `lo–hi` of `v`, to three significant figures.
fn range(v: &[f64]) -> String {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    format!("{lo:.3}–{hi:.3}")
}

fn main() {
    let mut args = std::env::args().skip(1);
    let rounds: usize = args
        .next()
        .map_or(3, |a| a.parse().expect("a number of rounds"));
    let modes: Vec<Mode> = args
        .next()
        .unwrap_or_else(|| "lqr,pid,fuzzy".into())
        .split(',')
        .map(|m| Mode::parse(m).expect("a mode"))
        .collect();
    let dynamics: Vec<String> = args
        .next()
        .unwrap_or_else(|| "lag,valve".into())
        .split(',')
        .map(String::from)
        .collect();
    let duration: f64 = args
        .next()
        .map_or(10.0, |a| a.parse().expect("a duration [s]"));
    let models: Vec<Model> = dynamics
        .iter()
        .map(|d| Model::resolve(None, &[format!("pam.dynamics={d}")]).expect("the model resolves"))
        .collect();
    let scenarios: Vec<Scenario> = SEEDS.iter().map(|&s| scenario(s, duration)).collect();
    let tables = RoadTables::default();
    for sc in &scenarios {
        for m in &models {
            tables.table(m, sc).expect("the road builds");
        }
    }
    println!(
        "CPU ms per {duration} s run (thread CPU time; the range of {rounds} rounds), right-hand sides per run"
    );
    println!(
        "| mode | dynamics | alone [ms] | in lanes of 4 [ms] | alone / lanes | rhs per run | lanes the runs alone |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for &mode in &modes {
        // cpu[dynamics][alone, lanes] per round, per run.
        let mut cpu = vec![[Vec::new(), Vec::new()]; models.len()];
        let mut rhs = vec![0u64; models.len()];
        let mut same = vec![true; models.len()];
        for _ in 0..rounds {
            for (d, model) in models.iter().enumerate() {
                let (alone, t_alone) = runs(model, mode, &scenarios, &tables, false);
                let (lanes, t_lanes) = runs(model, mode, &scenarios, &tables, true);
                let n = scenarios.len() as f64;
                cpu[d][0].push(1e3 * t_alone / n);
                cpu[d][1].push(1e3 * t_lanes / n);
                rhs[d] = alone[0].stats.rhs_evaluations;
                same[d] &= alone
                    .iter()
                    .zip(&lanes)
                    .all(|(a, l)| format!("{a:?}") == format!("{l:?}"));
            }
        }
        for (d, name) in dynamics.iter().enumerate() {
            let ratio: Vec<f64> = cpu[d][0]
                .iter()
                .zip(&cpu[d][1])
                .map(|(a, l)| a / l)
                .collect();
            println!(
                "| {} | {name} | {} | {} | {} | {} | {} |",
                mode.name(),
                range(&cpu[d][0]),
                range(&cpu[d][1]),
                range(&ratio),
                rhs[d],
                same[d]
            );
        }
        if dynamics.len() == 2 {
            let ratio = |k: usize| -> Vec<f64> {
                cpu[1][k]
                    .iter()
                    .zip(&cpu[0][k])
                    .map(|(b, a)| b / a)
                    .collect()
            };
            // The fastest round of each is the one least disturbed by other load.
            let fastest = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
            let of_fastest = |k: usize| fastest(&cpu[1][k]) / fastest(&cpu[0][k]);
            println!(
                "| {} | {} / {} | {} (fastest rounds {:.3}) | {} (fastest rounds {:.3}) | | | |",
                mode.name(),
                dynamics[1],
                dynamics[0],
                range(&ratio(0)),
                of_fastest(0),
                range(&ratio(1)),
                of_fastest(1)
            );
        }
    }
}
