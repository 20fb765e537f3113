//! What a constrained MPC sample costs on the leg's design plant: [`kangaroo_control::Mpc`]
//! in closed loop on the sampled linear model `x⁺ = Φ x + Γ u + Γ_w w` (the leg and its `Wk`
//! filter, `sampled_design` at the controller's period), driven by a white road velocity
//! (σ = 0.3 m/s per sample, seeded), the first `min(N, 20)` road samples previewed. Hard
//! bounds: the muscles' command ranges (`pam_command_range`). Soft bounds: the dynamic tyre
//! load ≥ −static (the wheel keeps contact) and the suspension deflection within ±0.05 m, each
//! priced at 10² times the LQ cost's own weight on that output per sample (quadratic), and
//! linearly at that price times the bound's size; checked at every step, at every fourth
//! (`soft_every = 4`) and not at all; a move per step, and moves held over blocks of 1, 1, 1,
//! 1, 2, 2, 4, 4, 8, … steps (`move_blocks`). The QP tolerance is `MPC_TOLERANCE`.
//!
//! Per horizon: the median and 99th percentile of the wall time of `Mpc::solve`, CPU time per
//! sample (thread CPU over the loop), mean interior-point iterations, failures, samples with a
//! move on an input bound (within 10⁻³ of its range), the closed loop's mean stage cost; and
//! the preview-LQR law clipped to the ranges for comparison.
//!
//! `cargo run --release -p kangaroo-bench --example mpc_cost [samples] [max_iterations]`

use kangaroo_control::{MPC_TOLERANCE, Mpc, MpcProblem, SoftBound, SplitMix64};
use kangaroo_sim::{
    DEFLECTION, LinearPlant, Model, TYRE_LOAD, build_leg, pam_command_range, sampled_design,
};
use nalgebra::DVector;
use std::time::Instant;

/// Blocks of 1, 1, 1, 1, 2, 2, 4, 4, 8, 8, … steps, the last cut to end at `n`.
fn doubling_blocks(n: usize) -> Vec<usize> {
    let (mut blocks, mut len, mut sum) = (Vec::new(), 1, 0);
    while sum < n {
        for _ in 0..if len == 1 { 4 } else { 2 } {
            let l = len.min(n - sum);
            if l > 0 {
                blocks.push(l);
                sum += l;
            }
        }
        len *= 2;
    }
    blocks
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let samples: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(5000);
    let max_iterations: u32 = args.next().and_then(|a| a.parse().ok()).unwrap_or(50);
    let model = Model::default();
    let ts = model.control.sample_period;
    let plant = LinearPlant::of_model(&model, true)?;
    let d = sampled_design(&plant, &model.lqr, ts)?;
    let lq = &d.lq;
    let (nx, nu) = (lq.nx(), lq.nu());
    let terminal = lq.regulator()?.x;
    let bounds = pam_command_range(&model)?;
    let static_load = build_leg(&model)?.1.preloads.tyre;
    let soft = |name: &str, row: usize, lower: f64, upper: f64, weight: f64| {
        let c = &d.continuous.c;
        let dd = &d.continuous.d;
        let quadratic = std::env::var("MPC_PEN")
            .ok()
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or(1e4)
            * weight
            * ts;
        let size = [lower, upper]
            .iter()
            .filter(|v| v.is_finite())
            .fold(0.0f64, |a, v| a.max(v.abs()));
        SoftBound {
            name: name.into(),
            c: (0..nx).map(|j| c[(row, j)]).collect(),
            d: (0..nu).map(|j| dd[(row, j)]).collect(),
            f: dd[(row, nu)],
            lower,
            upper,
            linear_penalty: quadratic * size,
            quadratic_penalty: quadratic,
        }
    };
    let soft_bounds = vec![
        soft(
            "tyre load",
            TYRE_LOAD,
            -static_load,
            f64::INFINITY,
            model.lqr.tyre_load_weight,
        ),
        soft(
            "deflection",
            DEFLECTION,
            -0.05,
            0.05,
            model.lqr.deflection_weight,
        ),
    ];
    println!(
        "design plant: {nx} states, {nu} inputs, T = {ts} s; command ranges {bounds:?} N; static tyre load {static_load:.0} N; {samples} samples, max {max_iterations} iterations"
    );
    let mut rng = SplitMix64::new(2024);
    let road: Vec<f64> = (0..samples + 64)
        .map(|_| 0.3 * rng.normal_pair().0)
        .collect();
    let step = |x: &DVector<f64>, u: &[f64], w: f64| {
        &lq.phi * x + &lq.gamma * DVector::from_column_slice(u) + &lq.gamma_w * w
    };
    let stage = |x: &DVector<f64>, u: &[f64], w: f64| {
        let mut z = x.clone().resize_vertically(nx + nu + 1, 0.0);
        z.rows_mut(nx, nu).copy_from_slice(u);
        z[nx + nu] = w;
        z.dot(&(&lq.weight * &z))
    };
    let on_bound = |u: &[f64]| {
        u.iter().zip(&bounds).any(|(v, [lo, hi])| {
            let tol = 1e-3 * (hi - lo);
            *v <= lo + tol || *v >= hi - tol
        })
    };
    println!(
        "\n| N | preview | moves | soft bounds at | median [µs] | p99 [µs] | CPU per sample [µs] | mean iterations | failures | almost solved | on an input bound | cost per sample |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    // A move per step and blocked moves; soft bounds at every step, at every fourth, none (0).
    let runs = [10, 20, 40].into_iter().flat_map(|n| {
        [false, true]
            .into_iter()
            .flat_map(move |b| [(n, b, 1), (n, b, 4), (n, b, 0)])
    });
    for (horizon, blocked, soft_every) in runs {
        let move_blocks = if blocked {
            doubling_blocks(horizon)
        } else {
            Vec::new()
        };
        let preview = horizon.min(20);
        let mut mpc = Mpc::new(MpcProblem {
            plant: lq.clone(),
            terminal: terminal.clone(),
            horizon,
            input_bounds: bounds.to_vec(),
            move_blocks: move_blocks.clone(),
            soft: if soft_every == 0 {
                Vec::new()
            } else {
                soft_bounds.clone()
            },
            soft_every: soft_every.max(1),
            tolerance: MPC_TOLERANCE,
            max_iterations,
        })?;
        let mut x = DVector::zeros(nx);
        let mut times = Vec::with_capacity(samples);
        let mut active = 0;
        let mut cost = 0.0;
        let wall = Instant::now();
        let cpu =
            || kangaroo_bench::thread_cpu_time().unwrap_or_else(|| wall.elapsed().as_secs_f64());
        let c0 = cpu();
        for k in 0..samples {
            let t0 = Instant::now();
            let u = mpc.solve(x.as_slice(), &road[k..k + preview]);
            times.push(t0.elapsed().as_secs_f64() * 1e6);
            active += usize::from(on_bound(&u));
            cost += stage(&x, &u, road[k]);
            x = step(&x, &u, road[k]);
        }
        let cpu_us = (cpu() - c0) * 1e6 / samples as f64;
        times.sort_by(f64::total_cmp);
        let s = mpc.stats();
        println!(
            "| {horizon} | {preview} | {} | {} | {:.0} | {:.0} | {cpu_us:.0} | {:.1} | {} | {} | {:.1} % | {:.4e} |",
            if blocked {
                format!("{} blocks {move_blocks:?}", move_blocks.len())
            } else {
                format!("{horizon}")
            },
            match soft_every {
                0 => "none".to_string(),
                1 => "every step".to_string(),
                k => format!("every {k}th step"),
            },
            percentile(&times, 0.5),
            percentile(&times, 0.99),
            s.iterations_total as f64 / s.solves.max(1) as f64,
            s.failures,
            s.almost_solved,
            100.0 * active as f64 / samples as f64,
            cost / samples as f64,
        );
    }
    // The unconstrained preview-LQR law, u = −K x − Σ K_i w_i, in the same loop (unclipped).
    let g = lq.preview(20)?;
    let mut x = DVector::zeros(nx);
    let mut times = Vec::with_capacity(samples);
    let mut outside = 0;
    let mut cost = 0.0;
    for k in 0..samples {
        let t0 = Instant::now();
        let mut u = -(&g.regulator.k * &x);
        for (ki, wi) in g.preview.iter().zip(&road[k..k + 20]) {
            u -= ki * *wi;
        }
        times.push(t0.elapsed().as_secs_f64() * 1e6);
        outside += usize::from(
            u.iter()
                .zip(&bounds)
                .any(|(v, [lo, hi])| *v < *lo || *v > *hi),
        );
        let u: Vec<f64> = u
            .iter()
            .zip(&bounds)
            .map(|(v, [lo, hi])| v.clamp(*lo, *hi))
            .collect();
        cost += stage(&x, &u, road[k]);
        x = step(&x, &u, road[k]);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "\npreview LQR (20 samples), clipped to the command ranges: median {:.2} µs, p99 {:.2} µs per sample (the law alone); {:.1} % of its moves outside the ranges; cost per sample {:.4e}",
        percentile(&times, 0.5),
        percentile(&times, 0.99),
        100.0 * outside as f64 / samples as f64,
        cost / samples as f64
    );
    Ok(())
}
