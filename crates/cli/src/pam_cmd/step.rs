//! `kangaroo pam step`: a pressure step of one muscle through its valve.

use crate::Failure;
use crate::pam_cmd::flags::StepArgs;
use crate::pam_cmd::setup::{Setup, ranges};
use anyhow::anyhow;
use kangaroo_actuators::{ATMOSPHERE, AirState, BAR, PneumaticMuscle, ValveDrive};

/// The output interval of `pam step` \[s\].
const ROW_INTERVAL: f64 = 1e-4;

/// Fewest RK4 steps per output row of `pam step`: a 10 µs step. Against a 1 µs reference the
/// chamber pressure of the default 3 → 6 bar step differs by less than 1e-8 bar open and 1e-5
/// bar on the pressure loop (test `the_step_converges`); the stiffest rate is the laminar
/// branch's, about 10³ 1/s, well inside RK4's stability bound at this step. A faster valve
/// (a larger conductance, a wider spool bandwidth) takes more steps: [`substeps`].
const SUBSTEPS: usize = 10;

/// Most RK4 steps of one `pam step` run (≈ 1 s of CPU).
const MAX_STEPS: f64 = 1e8;

/// RK4 steps per row for the valve of `setup` at `length`: at least [`SUBSTEPS`], and enough
/// that the step times the fastest rate ([`PneumaticMuscle::fastest_rate`]) stays at 1, well
/// inside RK4's stability bound of ≈ 2.8, so a stiff valve is resolved rather than unstable.
fn substeps(muscle: &PneumaticMuscle, length: f64, supply: f64) -> usize {
    let rate = muscle.fastest_rate(length, supply);
    SUBSTEPS.max((ROW_INTERVAL * rate).ceil() as usize)
}

/// One output row of `pam step`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Row {
    t: f64,
    /// Gauge pressure \[Pa\].
    pressure: f64,
    /// Net mass flow into the chamber [kg/s].
    mass_flow: f64,
    force: f64,
}

/// The step of `a` with `substeps` RK4 steps per row.
fn step_rows(setup: &Setup, a: &StepArgs, substeps: usize) -> Result<Vec<Row>, Failure> {
    let pam = setup.pam(a.muscle)?;
    let muscle = PneumaticMuscle::new(*pam.params(), setup.pneumatics)?;
    let length = pam.params().nominal_length * (1.0 - a.contraction_pct / 100.0);
    let supply = setup.pneumatics.supply.pressure + ATMOSPHERE;
    let (from, to) = (a.from_bar * BAR, a.to_bar * BAR);
    let (drive, mut state) = if a.setpoint {
        (ValveDrive::Setpoint(to), AirState::at_gauge(from))
    } else {
        let open = if to > from { 1.0 } else { -1.0 };
        (
            ValveDrive::Spool(open),
            AirState {
                spool: open,
                ..AirState::at_gauge(from)
            },
        )
    };
    let rows = (a.duration / ROW_INTERVAL).round() as usize;
    let h = ROW_INTERVAL / substeps as f64;
    let mut out = Vec::with_capacity(rows + 1);
    for k in 0..=rows {
        let now = muscle.derivative(&state, drive, length, 0.0, supply);
        out.push(Row {
            t: k as f64 * ROW_INTERVAL,
            pressure: state.gauge(),
            mass_flow: now.flows.net_in(),
            force: pam.static_force(length, state.gauge()),
        });
        if k == rows {
            break;
        }
        for _ in 0..substeps {
            state = muscle.rk4_step(&state, drive, length, 0.0, supply, h).0;
        }
    }
    Ok(out)
}

/// Checks the flags of `pam step` against the muscle and the supply.
fn check_step(setup: &Setup, a: &StepArgs) -> Result<(), Failure> {
    let pam = setup.pam(a.muscle)?;
    let (bar, pct) = ranges(&pam);
    let supply = setup.pneumatics.supply.pressure / BAR;
    for (flag, v) in [("--from-bar", a.from_bar), ("--to-bar", a.to_bar)] {
        if !(bar.0..=bar.1).contains(&v) {
            return Err(anyhow!(
                "{flag} {v}: outside the muscle's {} to {} bar (pam.muscle.max_pressure)",
                bar.0,
                bar.1
            )
            .into());
        }
        if v >= supply {
            return Err(anyhow!(
                "{flag} {v}: at or above the supply's {supply} bar, which the valve cannot fill \
                 to; raise pam.supply.pressure"
            )
            .into());
        }
    }
    if a.from_bar == a.to_bar {
        return Err(anyhow!("--from-bar and --to-bar are both {}: give a step", a.to_bar).into());
    }
    if !(pct.0..=pct.1).contains(&a.contraction_pct) {
        return Err(anyhow!(
            "--contraction-pct {}: outside the muscle's {} to {} %",
            a.contraction_pct,
            pct.0,
            pct.1
        )
        .into());
    }
    if !(a.duration >= ROW_INTERVAL && a.duration <= 10.0) {
        return Err(anyhow!(
            "--duration {} s: give a time of at least one row, {ROW_INTERVAL} s, and at most 10 s",
            a.duration
        )
        .into());
    }
    Ok(())
}

/// The first time [s] the pressure of `rows` crosses `level` \[Pa\] in the direction of the step,
/// linearly interpolated between rows.
fn crossing(rows: &[Row], level: f64, rising: bool) -> Option<f64> {
    rows.windows(2).find_map(|w| {
        let (a, b) = (w[0], w[1]);
        let crossed = if rising {
            a.pressure < level && b.pressure >= level
        } else {
            a.pressure > level && b.pressure <= level
        };
        crossed.then(|| a.t + (b.t - a.t) * (level - a.pressure) / (b.pressure - a.pressure))
    })
}

/// `kangaroo pam step`.
pub fn step(setup: &Setup, a: &StepArgs) -> Result<(), Failure> {
    check_step(setup, a)?;
    let pam = setup.pam(a.muscle)?;
    let muscle = PneumaticMuscle::new(*pam.params(), setup.pneumatics)?;
    let length = pam.params().nominal_length * (1.0 - a.contraction_pct / 100.0);
    let supply = setup.pneumatics.supply.pressure + ATMOSPHERE;
    let substeps = substeps(&muscle, length, supply);
    let steps = substeps as f64 * (a.duration / ROW_INTERVAL).round();
    if steps > MAX_STEPS {
        return Err(anyhow!(
            "the valve's fastest rate, {:.3e} 1/s (pam.valve.sonic_conductance {:e} m3/(s·Pa), \
             pam.valve.bandwidth_hz {} Hz, a {:.3e} m3 chamber), needs {steps:.3e} RK4 steps \
             over --duration {} s, more than {MAX_STEPS:e}: shorten --duration or give a slower \
             valve",
            muscle.fastest_rate(length, supply),
            setup.pneumatics.valve.sonic_conductance,
            setup.pneumatics.valve.bandwidth_hz,
            muscle.chamber_volume(length),
            a.duration
        )
        .into());
    }
    let rows = step_rows(setup, a, substeps)?;
    let mut out = String::from("t_s,pressure_bar,mass_flow_kgps,force_n\n");
    for r in &rows {
        out.push_str(&format!(
            "{:.4},{:.6},{:.6e},{:.3}\n",
            r.t,
            r.pressure / BAR,
            r.mass_flow,
            r.force
        ));
    }
    crate::pam_cmd::print(&out)?;
    let max = pam.params().muscle.max_pressure;
    if let Some(r) = rows.iter().find(|r| r.pressure > max)
        && !a.setpoint
    {
        eprintln!(
            "note: the chamber passes the muscle's {} bar (pam.muscle.max_pressure) at {:.4} s, \
             towards the supply's {} bar; force_n holds its {} bar value from there",
            max / BAR,
            r.t,
            setup.pneumatics.supply.pressure / BAR,
            max / BAR
        );
    }
    let (from, to) = (a.from_bar * BAR, a.to_bar * BAR);
    let rising = to > from;
    let t10 = crossing(&rows, from + 0.1 * (to - from), rising);
    let t90 = crossing(&rows, from + 0.9 * (to - from), rising);
    match (t10, t90) {
        (Some(t10), Some(t90)) => eprintln!(
            "note: 10–90 % of the {} → {} bar step in {:.2} ms ({:.2} to {:.2} ms){}",
            a.from_bar,
            a.to_bar,
            (t90 - t10) * 1e3,
            t10 * 1e3,
            t90 * 1e3,
            if t90 - t10 < 2.0 * ROW_INTERVAL {
                ", faster than the rows resolve (0.1 ms apart): an estimate"
            } else {
                ""
            }
        ),
        _ => eprintln!(
            "note: the pressure does not reach 90 % of the {} → {} bar step within {} s",
            a.from_bar, a.to_bar, a.duration
        ),
    }
    if !a.setpoint {
        eprintln!("note: {}", flow_check(setup, a, rows[0].mass_flow));
    }
    Ok(())
}

/// The ISO 6358 flow at the start of an open step, written out from the formula, beside the
/// flow of the first row.
fn flow_check(setup: &Setup, a: &StepArgs, first: f64) -> String {
    let valve = &setup.pneumatics.valve;
    let supply = setup.pneumatics.supply.pressure + ATMOSPHERE;
    let chamber = a.from_bar * BAR + ATMOSPHERE;
    let (p1, p2, sign) = if a.to_bar > a.from_bar {
        (supply, chamber, 1.0)
    } else {
        (chamber, ATMOSPHERE, -1.0)
    };
    let (b, m) = (valve.critical_ratio, valve.subsonic_index);
    let r = p2 / p1;
    let choked = valve.sonic_conductance * kangaroo_actuators::RHO_ANR * p1;
    let (regime, formula) = if r <= b {
        ("choked", choked)
    } else {
        let x = (r - b) / (1.0 - b);
        ("subsonic", choked * (1.0 - x * x).powf(m))
    };
    format!(
        "ISO 6358 at t = 0: p2/p1 = {r:.4} ({regime}, b = {b}): into the chamber (negative: out of it) C ρ0 p1 {}= {:.6e} kg/s, \
         the first row {:.6e} kg/s",
        if regime == "choked" {
            ""
        } else {
            "[1 − ((p2/p1 − b)/(1 − b))²]^m "
        },
        sign * formula,
        first
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pam_cmd::flags::Muscle;
    use crate::pam_cmd::setup::setup;

    fn args(setpoint: bool) -> StepArgs {
        StepArgs {
            from_bar: 3.0,
            to_bar: 6.0,
            contraction_pct: 10.0,
            duration: 0.05,
            muscle: Muscle::Foot,
            setpoint,
        }
    }

    #[test]
    fn the_step_converges() {
        let s = setup(&[]);
        for setpoint in [false, true] {
            let a = args(setpoint);
            let reference = step_rows(&s, &a, 100).unwrap_or_else(|_| panic!("runs"));
            for (substeps, bound) in [(SUBSTEPS, 1e-5), (1, 1e-2)] {
                let rows = step_rows(&s, &a, substeps).unwrap_or_else(|_| panic!("runs"));
                let worst = rows
                    .iter()
                    .zip(&reference)
                    .map(|(r, q)| (r.pressure - q.pressure).abs() / BAR)
                    .fold(0.0, f64::max);
                println!("setpoint {setpoint}, {substeps} steps a row: {worst:.3e} bar");
                assert!(worst < bound, "{substeps}: {worst} bar");
            }
        }
    }

    /// A valve far faster than the default (a conductance 3600× the default's, a spool of
    /// 100 kHz) takes more steps a row, so it stays resolved: the open fill settles on the
    /// supply with no flow left, and the pressure loop reaches its set-point, both without the
    /// pressure ever leaving the supply–atmosphere range.
    #[test]
    fn a_stiff_valve_takes_the_steps_it_needs() {
        for (sets, setpoint) in [
            (&["pam.valve.sonic_conductance=1e-4"][..], false),
            (&["pam.valve.bandwidth_hz=1e5"][..], true),
        ] {
            let s = setup(sets);
            let a = args(setpoint);
            let pam = s.pam(a.muscle).unwrap_or_else(|_| panic!("muscle"));
            let muscle = PneumaticMuscle::new(*pam.params(), s.pneumatics).unwrap();
            let length = pam.params().nominal_length * 0.9;
            let supply = s.pneumatics.supply.pressure + ATMOSPHERE;
            let n = substeps(&muscle, length, supply);
            assert!(n > SUBSTEPS, "{sets:?}: {n} steps a row");
            let rows = step_rows(&s, &a, n).unwrap_or_else(|_| panic!("runs"));
            let last = rows.last().unwrap();
            let target = if setpoint {
                6.0 * BAR
            } else {
                s.pneumatics.supply.pressure
            };
            assert!(
                (last.pressure - target).abs() < 0.02 * BAR,
                "{sets:?}: {:?}",
                last
            );
            assert!(last.mass_flow.abs() < 1e-3, "{sets:?}: {:?}", last);
            assert!(
                rows.iter()
                    .all(|r| r.pressure >= -1e-9 && r.pressure <= supply - ATMOSPHERE + 1e-6)
            );
        }
    }
}
