use super::*;
use crate::SampledLq;

const OPEN: [f64; 2] = [f64::NEG_INFINITY, f64::INFINITY];

/// sampled_lq.rs's test plant: a mass on a spring and damper over a moving base, its force the
/// input, the base velocity the disturbance, the cost on acceleration, deflection and force.
fn mass(ts: f64) -> SampledLq {
    let (k, c, mass) = (100.0, 4.0, 1.0);
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k / mass, -c / mass]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0 / mass]);
    let e = DMatrix::from_row_slice(2, 1, &[-1.0, c / mass]);
    let cz = DMatrix::from_row_slice(2, 4, &[-k, -c, 1.0, c, 30.0, 0.0, 0.0, 0.0]);
    let mut m = cz.transpose() * cz;
    m[(2, 2)] += 1e-3;
    SampledLq::from_continuous(&a, &b, &e, &m, ts).unwrap()
}

/// A quarter car with three force inputs (across the suspension, on the body, on the wheel),
/// x = [z_s − z_u, ż_s, z_u − z_r, ż_u], w = ż_r; cost on body acceleration, tyre deflection
/// and suspension deflection, and a different weight per force.
fn quarter_car(ts: f64) -> SampledLq {
    let (ms, mu, ks, cs, kt) = (300.0, 40.0, 2e4, 1.5e3, 2e5);
    let a = DMatrix::from_row_slice(
        4,
        4,
        &[
            0.0,
            1.0,
            0.0,
            -1.0, //
            -ks / ms,
            -cs / ms,
            0.0,
            cs / ms, //
            0.0,
            0.0,
            0.0,
            1.0, //
            ks / mu,
            cs / mu,
            -kt / mu,
            -cs / mu,
        ],
    );
    let b = DMatrix::from_row_slice(
        4,
        3,
        &[
            0.0,
            0.0,
            0.0, //
            1.0 / ms,
            1.0 / ms,
            0.0, //
            0.0,
            0.0,
            0.0, //
            -1.0 / mu,
            0.0,
            1.0 / mu,
        ],
    );
    let e = DMatrix::from_row_slice(4, 1, &[0.0, 0.0, -1.0, 0.0]);
    // z = [z̈_s, 100 (z_u − z_r), 100 (z_s − z_u)] over [x; u; w].
    let cz = DMatrix::from_row_slice(
        3,
        8,
        &[
            -ks / ms,
            -cs / ms,
            0.0,
            cs / ms,
            1.0 / ms,
            1.0 / ms,
            0.0,
            0.0,
            0.0,
            0.0,
            100.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            100.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
    );
    let mut m = cz.transpose() * cz;
    for (i, r) in [1e-7, 3e-7, 2e-6].iter().enumerate() {
        m[(4 + i, 4 + i)] += r;
    }
    SampledLq::from_continuous(&a, &b, &e, &m, ts).unwrap()
}

fn problem(plant: SampledLq, horizon: usize) -> MpcProblem {
    let terminal = plant.regulator().unwrap().x;
    let nu = plant.nu();
    MpcProblem {
        plant,
        terminal,
        horizon,
        input_bounds: vec![OPEN; nu],
        move_blocks: Vec::new(),
        soft: Vec::new(),
        soft_every: 1,
        tolerance: MPC_TOLERANCE,
        max_iterations: 100,
    }
}

/// The horizon's cost of the plan `u` (nu · N) by simulation.
fn plan_cost(p: &MpcProblem, x0: &[f64], u: &[f64], w: &[f64]) -> f64 {
    let pl = &p.plant;
    let (n, m) = (pl.nx(), pl.nu());
    let xs = simulate(pl, x0, u, w);
    let mut j = 0.0;
    for k in 0..p.horizon {
        let mut z = DVector::zeros(n + m + 1);
        z.rows_mut(0, n).copy_from(&xs[k]);
        z.rows_mut(n, m).copy_from_slice(&u[k * m..(k + 1) * m]);
        z[n + m] = w.get(k).copied().unwrap_or(0.0);
        j += z.dot(&(&pl.weight * &z));
    }
    j + xs[p.horizon].dot(&(&p.terminal * &xs[p.horizon]))
}

fn preview_law(plant: &SampledLq, x0: &[f64], w: &[f64]) -> Vec<f64> {
    let g = plant.preview(w.len()).unwrap();
    let mut u = -(&g.regulator.k * DVector::from_column_slice(x0));
    for (ki, wi) in g.preview.iter().zip(w) {
        u -= ki * *wi;
    }
    u.as_slice().to_vec()
}

fn assert_close(got: &[f64], want: &[f64], rel: f64) {
    let norm = want.iter().map(|v| v * v).sum::<f64>().sqrt();
    let err = got
        .iter()
        .zip(want)
        .map(|(a, b)| (a - b) * (a - b))
        .sum::<f64>()
        .sqrt();
    assert!(err <= rel * norm, "{got:?} vs {want:?}: {:e}", err / norm);
}

/// With no constraint and the Riccati terminal cost, the first move is the preview
/// regulator's, with the preview shorter than, equal to and longer than the horizon.
#[test]
fn the_unconstrained_first_move_is_the_preview_regulators() {
    let w: Vec<f64> = (0..15).map(|i| 0.3 * ((i as f64) * 1.7).sin()).collect();
    for (horizon, known) in [(10, 6), (10, 10), (10, 15), (1, 3)] {
        let plant = mass(0.01);
        let mut mpc = Mpc::new(problem(plant.clone(), horizon)).unwrap();
        let x0 = [0.01, -0.2];
        let got = mpc.solve(&x0, &w[..known]);
        let want = preview_law(&plant, &x0, &w[..known.min(horizon)]);
        assert_close(&got, &want, 1e-6);
        assert_eq!(mpc.stats().failures, 0);
    }
    let plant = quarter_car(1e-3);
    let mut p = problem(plant.clone(), 8);
    // Finite bounds, never reached (about ten times the moves: the interior point's barrier
    // still moves the answer by ~1e-6 with bounds a thousand times wider than the moves).
    p.input_bounds = vec![[-2e3, 1e3], [-1e3, 2e3], [-1e3, 3e3]];
    let mut open = Mpc::new(problem(plant.clone(), 8)).unwrap();
    let x0 = [0.01, -0.1, 0.002, 0.3];
    let g = open.solve(&x0, &w[..8]);
    assert_close(&g, &preview_law(&plant, &x0, &w[..8]), 1e-6);
    let mut mpc = Mpc::new(p).unwrap();
    let got = mpc.solve(&x0, &w[..8]);
    assert_close(&got, &preview_law(&plant, &x0, &w[..8]), 1e-6);
}

/// With the terminal cost's term in the look-ahead beyond the horizon (`solve_with` and the
/// cost-to-go of the preview regulator), the first move is the preview regulator's with the
/// whole look-ahead, however short the horizon.
#[test]
fn the_look_ahead_beyond_the_horizon_enters_through_the_terminal_cost() {
    let w: Vec<f64> = (0..15).map(|i| 0.3 * ((i as f64) * 1.7).sin()).collect();
    let plant = mass(0.01);
    let g = plant.preview(w.len()).unwrap();
    let x0 = [0.01, -0.2];
    for horizon in [1, 4, 10] {
        let mut mpc = Mpc::new(problem(plant.clone(), horizon)).unwrap();
        let mut r = DVector::zeros(2);
        for (j, wj) in w.iter().enumerate().skip(horizon) {
            r += &g.cost_to_go[j - horizon] * *wj;
        }
        let got = mpc.solve_with(&x0, &w, r.as_slice());
        assert_close(&got, &preview_law(&plant, &x0, &w), 1e-6);
        // Without the term the plan sees only the horizon's part of the look-ahead.
        let short = mpc.solve(&x0, &w);
        assert_close(&short, &preview_law(&plant, &x0, &w[..horizon]), 1e-6);
    }
}

/// One move, one input: the plan minimises the scalar quadratic `J(u)` of the stage and
/// terminal cost, clipped to the bound, here the upper one.
#[test]
fn a_tight_input_bound_clips_the_one_step_plan_to_the_scalar_minimum() {
    let plant = mass(0.01);
    let x0 = [0.02, -0.5];
    let w = [0.4];
    let mut p = problem(plant.clone(), 1);
    // J(u) = a u² + b u + c, read off three evaluations of the simulated cost.
    let j = |u: f64| plan_cost(&p, &x0, &[u], &w);
    let (j0, j1, jm) = (j(0.0), j(1.0), j(-1.0));
    let (a, b) = (0.5 * (j1 + jm) - j0, 0.5 * (j1 - jm));
    let free = -b / (2.0 * a);
    assert!(free > 1.0, "{free}: the test wants a positive optimum");
    p.input_bounds = vec![[-2.0 * free, 0.5 * free]];
    let mut mpc = Mpc::new(p).unwrap();
    let u = mpc.solve(&x0, &w)[0];
    assert!(
        (u - 0.5 * free).abs() < 1e-6 * free,
        "{u} vs {}",
        0.5 * free
    );
}

/// One move held over the whole horizon: the plan is that move at every step, the minimum of
/// the scalar quadratic `J(v)` of the simulated cost; with blocks `[1, 2, 3]` the plan is held
/// within each block and costs no less than the unblocked plan.
#[test]
fn a_blocked_plan_holds_its_moves_and_minimises_the_cost_over_them() {
    let plant = mass(0.01);
    let x0 = [0.02, -0.5];
    let w = [0.4, 0.1, -0.2];
    let horizon = 6;
    let mut p = problem(plant, horizon);
    let free = Mpc::new(p.clone()).unwrap().solve(&x0, &w);
    let j = |v: f64| plan_cost(&p, &x0, &[v; 6], &w);
    let (j0, j1, jm) = (j(0.0), j(1.0), j(-1.0));
    let (a, b) = (0.5 * (j1 + jm) - j0, 0.5 * (j1 - jm));
    let want = -b / (2.0 * a);
    p.move_blocks = vec![horizon];
    let mut one = Mpc::new(p.clone()).unwrap();
    let got = one.solve(&x0, &w)[0];
    assert!((got - want).abs() < 1e-6 * want.abs(), "{got} vs {want}");
    assert!(one.last_plan().iter().all(|&u| u == got));
    assert!(
        (got - free[0]).abs() > 1e-3 * want.abs(),
        "blocking changed nothing"
    );
    p.move_blocks = vec![1, 2, 3];
    let mut three = Mpc::new(p.clone()).unwrap();
    three.solve(&x0, &w);
    let plan = three.last_plan().to_vec();
    assert_eq!(plan.len(), horizon);
    assert!(
        plan[1] == plan[2] && plan[3] == plan[4] && plan[4] == plan[5],
        "{plan:?}"
    );
    let mut full = Mpc::new(MpcProblem {
        move_blocks: Vec::new(),
        ..p.clone()
    })
    .unwrap();
    full.solve(&x0, &w);
    let (jb, jf) = (
        plan_cost(&p, &x0, &plan, &w),
        plan_cost(&p, &x0, full.last_plan(), &w),
    );
    assert!(jb >= jf * (1.0 - 1e-9), "{jb} < {jf}");
}

/// Eight moves under a bound that some of them reach: the plan is within the bounds and
/// satisfies the KKT conditions of the simulated cost (zero gradient where free, pointing
/// out of the box where on a bound).
#[test]
fn a_bounded_plan_satisfies_the_kkt_conditions() {
    let plant = mass(0.01);
    let x0 = [0.03, -0.8];
    let w = [0.5, 0.5, 0.2, 0.0, -0.3];
    let mut p = problem(plant, 8);
    let free = Mpc::new(p.clone()).unwrap().solve(&x0, &w)[0];
    let bound = [-0.4 * free.abs(), 0.4 * free.abs()];
    p.input_bounds = vec![bound];
    let mut mpc = Mpc::new(p.clone()).unwrap();
    mpc.solve(&x0, &w);
    let plan = mpc.last_plan().to_vec();
    let span = bound[1] - bound[0];
    let mut active = 0;
    for (k, &u) in plan.iter().enumerate() {
        assert!(u >= bound[0] - 1e-6 * span && u <= bound[1] + 1e-6 * span);
        let h = 1e-3 * span;
        let mut up = plan.clone();
        up[k] += h;
        let mut dn = plan.clone();
        dn[k] -= h;
        let grad = (plan_cost(&p, &x0, &up, &w) - plan_cost(&p, &x0, &dn, &w)) / (2.0 * h);
        let j = plan_cost(&p, &x0, &plan, &w);
        let tol = 1e-5 * j / span;
        if u > bound[1] - 1e-6 * span {
            active += 1;
            assert!(
                grad <= tol,
                "move {k} at the upper bound, gradient {grad:e}"
            );
        } else if u < bound[0] + 1e-6 * span {
            active += 1;
            assert!(
                grad >= -tol,
                "move {k} at the lower bound, gradient {grad:e}"
            );
        } else {
            assert!(grad.abs() <= tol, "move {k} free, gradient {grad:e}");
        }
    }
    assert!(active > 0, "{plan:?}");
}

/// A deflection bound that the free plan overshoots is met with a large exact penalty, and
/// ignored with no penalty.
#[test]
fn a_soft_deflection_bound_is_met_with_a_large_penalty_and_ignored_with_none() {
    let plant = mass(0.01);
    let x0 = [0.0, 0.0];
    let w = [-1.0; 6];
    let horizon = 30;
    let p = problem(plant.clone(), horizon);
    let mut free = Mpc::new(p.clone()).unwrap();
    let u_free = free.solve(&x0, &w);
    let peak = |plan: &[f64]| {
        simulate(&plant, &x0, plan, &w)[1..]
            .iter()
            .fold(0.0f64, |a, x| a.max(x[0].abs()))
    };
    let free_peak = peak(free.last_plan());
    let limit = 0.6 * free_peak;
    let bound = |lp: f64, qp: f64| SoftBound {
        name: "deflection".into(),
        c: vec![1.0, 0.0],
        d: vec![0.0],
        f: 0.0,
        lower: -limit,
        upper: limit,
        linear_penalty: lp,
        quadratic_penalty: qp,
    };
    let mut hard = Mpc::new(MpcProblem {
        soft: vec![bound(1e4, 1e6)],
        ..p.clone()
    })
    .unwrap();
    hard.solve(&x0, &w);
    let held = peak(hard.last_plan());
    assert!(held <= limit * (1.0 + 1e-4), "{held} vs {limit}");
    // Checked at every third step and the last only: held there, and cheaper.
    let mut sparse = Mpc::new(MpcProblem {
        soft: vec![bound(1e4, 1e6)],
        soft_every: 3,
        ..p.clone()
    })
    .unwrap();
    sparse.solve(&x0, &w);
    let xs = simulate(&plant, &x0, sparse.last_plan(), &w);
    for (k, x) in xs.iter().enumerate().skip(1) {
        if k % 3 == 0 || k == horizon {
            assert!(x[0].abs() <= limit * (1.0 + 1e-4), "step {k}: {}", x[0]);
        }
    }
    let mut ignored = Mpc::new(MpcProblem {
        soft: vec![bound(0.0, 0.0)],
        ..p
    })
    .unwrap();
    assert_close(&ignored.solve(&x0, &w), &u_free, 1e-9);
}

/// A QP stopped by its iteration limit applies the last solved plan's next move, then the one
/// after, and 0 past its end, clipped; the statistics count every such sample.
#[test]
fn the_iteration_limit_falls_back_to_the_shifted_last_plan() {
    let plant = mass(0.01);
    let x0 = [0.02, -0.5];
    let w = [0.4, 0.1];
    let horizon = 3;
    let mut p = problem(plant, horizon);
    let limit = 2.0;
    p.input_bounds = vec![[-limit, limit]];
    // The first sample already fails: no plan, the rest command.
    let mut cold = Mpc::new(MpcProblem {
        max_iterations: 1,
        ..p.clone()
    })
    .unwrap();
    assert_eq!(cold.solve(&x0, &w), vec![0.0]);
    let s = cold.stats();
    assert_eq!((s.solves, s.failures, s.iteration_limit_hits), (1, 1, 1));
    assert_eq!(s.fallbacks, 1);
    let mut mpc = Mpc::new(p).unwrap();
    mpc.solve(&x0, &w);
    let plan = mpc.last_plan().to_vec();
    assert_eq!(plan.len(), horizon);
    mpc.solver
        .update_settings(settings(1, MPC_TOLERANCE).unwrap())
        .unwrap();
    let moves: Vec<f64> = (0..4).map(|_| mpc.solve(&[0.1, 0.0], &w)[0]).collect();
    let clip = |v: f64| v.clamp(-limit, limit);
    assert_eq!(moves, vec![clip(plan[1]), clip(plan[2]), 0.0, 0.0]);
    assert_eq!(mpc.last_plan(), plan.as_slice());
    let s = mpc.stats();
    assert_eq!((s.solves, s.failures, s.iteration_limit_hits), (5, 4, 4));
    assert_eq!(s.fallbacks, 4);
    // A state of the wrong length is a fallback too, without a QP.
    mpc.reset();
    assert_eq!(mpc.solve(&[0.0], &w), vec![0.0]);
    assert_eq!((mpc.stats().solves, mpc.stats().fallbacks), (0, 1));
}

/// A change that makes a good problem bad.
type Spoil = Box<dyn Fn(&mut MpcProblem)>;

#[test]
fn each_bad_input_names_its_field() {
    let good = || {
        let mut p = problem(mass(0.01), 5);
        p.input_bounds = vec![[-10.0, 10.0]];
        p.soft = vec![SoftBound {
            name: "deflection".into(),
            c: vec![1.0, 0.0],
            d: vec![0.0],
            f: 0.0,
            lower: -0.01,
            upper: 0.01,
            linear_penalty: 1.0,
            quadratic_penalty: 0.0,
        }];
        p
    };
    assert!(Mpc::new(good()).is_ok());
    let cases: Vec<(&str, Spoil)> = vec![
        ("MpcProblem.horizon = 0", Box::new(|p| p.horizon = 0)),
        ("MpcProblem.soft_every = 0", Box::new(|p| p.soft_every = 0)),
        (
            "MpcProblem.move_blocks = [2, 2]",
            Box::new(|p| p.move_blocks = vec![2, 2]),
        ),
        (
            "MpcProblem.move_blocks = [0, 5]",
            Box::new(|p| p.move_blocks = vec![0, 5]),
        ),
        ("MpcProblem.tolerance = 0", Box::new(|p| p.tolerance = 0.0)),
        (
            "MpcProblem.max_iterations = 0",
            Box::new(|p| p.max_iterations = 0),
        ),
        (
            "MpcProblem.input_bounds[0] = [1, 10]",
            Box::new(|p| p.input_bounds[0] = [1.0, 10.0]),
        ),
        (
            "MpcProblem.input_bounds[0] = [-10, -1]",
            Box::new(|p| p.input_bounds[0] = [-10.0, -1.0]),
        ),
        (
            "MpcProblem.input_bounds[0] = [NaN, 10]",
            Box::new(|p| p.input_bounds[0] = [f64::NAN, 10.0]),
        ),
        (
            "MpcProblem.input_bounds = 2 bounds",
            Box::new(|p| p.input_bounds.push([-1.0, 1.0])),
        ),
        (
            "MpcProblem.terminal = (3, 3)",
            Box::new(|p| p.terminal = DMatrix::identity(3, 3)),
        ),
        (
            "MpcProblem.plant",
            Box::new(|p| p.plant.gamma_w = DMatrix::zeros(3, 1)),
        ),
        (
            "MpcProblem.soft[0] 'deflection'.c = 3 entries",
            Box::new(|p| p.soft[0].c.push(0.0)),
        ),
        (
            "MpcProblem.soft[0] 'deflection'.d = 0 entries",
            Box::new(|p| p.soft[0].d.clear()),
        ),
        (
            "MpcProblem.soft[0] 'deflection'.linear_penalty = -1",
            Box::new(|p| p.soft[0].linear_penalty = -1.0),
        ),
        (
            "MpcProblem.soft[0] 'deflection'.quadratic_penalty = NaN",
            Box::new(|p| p.soft[0].quadratic_penalty = f64::NAN),
        ),
        (
            "MpcProblem.soft[0] 'deflection'.lower, upper = [0.02, 0.01]",
            Box::new(|p| p.soft[0].lower = 0.02),
        ),
    ];
    for (want, spoil) in cases {
        let mut p = good();
        spoil(&mut p);
        let e = Mpc::new(p).unwrap_err().to_string();
        assert!(e.starts_with(want), "{want}: {e}");
        assert!(e.contains("fix:"), "{e}");
    }
}

/// The controller can move to a simulation thread, as every [`crate::Controller`] must.
#[test]
fn the_mpc_is_send() {
    fn send<T: Send>() {}
    send::<Mpc>();
}
