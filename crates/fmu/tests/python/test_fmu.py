"""The exported FMU under FMPy: validation, the passive leg on a sine road against
`kangaroo simulate`, a PID written in Python around the FMU against `--mode pid`, and the
valve-fed muscles (`pam.dynamics = valve`), whose pressure inputs are set-points.

Run by scripts/test-all.sh after `cargo build -p kangaroo-cli -p kangaroo-fmu` (the CLI finds
the shared library beside itself)."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.fmi3 import FMU3Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

ROOT = Path(__file__).resolve().parents[4]
ROAD = "sine:amplitude=0.01,frequency=1.5"
DURATION = 2.0
STEP = 1e-3
# The PID's output limits as numbers on both sides (the model's default takes them from the
# muscles' range, which a Python controller would have to recompute).
PID_SETS = ["--set", "pid.limits_from_pam=false"]
VALVE_SETS = ["--set", "pam.dynamics=valve"]
# The enumeration values of the `pam.dynamics` parameter and of `actuation = pam_pressure`.
DYNAMICS = {"ideal": 1, "lag": 2, "valve": 3}
PAM_PRESSURE = 3


def cli() -> Path:
    given = os.environ.get("KANGAROO_BIN")
    candidates = [Path(given)] if given else [ROOT / "target" / p / "kangaroo" for p in ("release", "debug")]
    found = [c for c in candidates if c.is_file()]
    assert found, f"no kangaroo binary at {candidates}: run `cargo build -p kangaroo-cli -p kangaroo-fmu`"
    return max(found, key=lambda p: p.stat().st_mtime)


def run(*args: str) -> None:
    p = subprocess.run([str(cli()), *args], capture_output=True, text=True)
    assert p.returncode == 0, f"kangaroo {' '.join(args)} exited {p.returncode}:\n{p.stdout}\n{p.stderr}"


@pytest.fixture(scope="module")
def work(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fmu")


_made: dict = {}


def export(tmp: Path, fmi: str, *sets: str) -> Path:
    """The FMU of the paper model with `sets`, exported once per module."""
    key = ("fmu", fmi, sets)
    if key not in _made:
        out = tmp / f"leg{fmi}-{len(_made)}.fmu"
        run(*sets, "fmu", "--out", str(out), "--fmi", fmi)
        _made[key] = out
    return _made[key]


def simulate(tmp: Path, mode: str, *sets: str) -> np.ndarray:
    """`kangaroo simulate` on the sine road, once per module."""
    key = ("simulate", mode, sets)
    if key not in _made:
        out = tmp / f"sim-{mode}-{len(_made)}"
        run(*sets, "simulate", "--mode", mode, "--road", ROAD, "--duration", str(DURATION), "--out", str(out))
        _made[key] = np.genfromtxt(out / "trajectory.csv", delimiter=",", names=True)
    return _made[key]


def relative(got: np.ndarray, want: np.ndarray) -> float:
    """Largest difference over the largest magnitude of the reference."""
    return float(np.abs(got - want).max() / np.abs(want).max())


@pytest.mark.parametrize("fmi", ["3", "2"])
def test_validate_fmu_reports_no_problem(work, fmi):
    problems = validate_fmu(str(export(work, fmi)))
    print(f"validate_fmu, FMI {fmi}.0: {problems}")
    assert problems == []


@pytest.mark.parametrize("fmi", ["3", "2"])
def test_passive_leg_on_a_sine_road_matches_kangaroo_simulate(work, fmi):
    ref = simulate(work, "passive")
    names = ["road_z_m", "road_vz_mps", "road_acc_mps2"]
    signal = np.zeros(len(ref), dtype=[("time", float)] + [(n, float) for n in names])
    signal["time"] = ref["t_s"]
    for n in names:
        signal[n] = ref[n]
    r = simulate_fmu(
        str(export(work, fmi)),
        start_values={"actuation": 1},  # line_force with zero commands: the passive leg
        input=signal,
        stop_time=DURATION,
        step_size=STEP,
        output_interval=STEP,
        output=["body_z_m", "body_acc_mps2"],
    )
    assert len(r) == len(ref)
    for name in ["body_z_m", "body_acc_mps2"]:
        rel = relative(r[name], ref[name])
        print(f"FMI {fmi}.0 {name}: max relative difference {rel:.3e}")
        assert rel < 1e-6, f"{name}: {rel:.3e}"


@pytest.mark.parametrize("sets", [(), tuple(VALVE_SETS)], ids=["lag", "valve"])
@pytest.mark.parametrize("actuation,mode", [(2, "zero-command"), (3, "bias")])
def test_the_fmu_at_rest_is_the_baseline_of_the_same_name(work, actuation, mode, sets):
    """pam_force with zero commands is `zero-command` (the realisation holds the bias tension
    against the muscles' friction); pam_pressure at the bias pressure, the start value of the
    pressure commands, is `bias` (the pressure held); under valve too, the chambers and the
    reservoir integrated by the FMU as by the run."""
    ref = simulate(work, mode, *sets)
    names = ["road_z_m", "road_vz_mps", "road_acc_mps2"]
    signal = np.zeros(len(ref), dtype=[("time", float)] + [(n, float) for n in names])
    signal["time"] = ref["t_s"]
    for n in names:
        signal[n] = ref[n]
    r = simulate_fmu(
        str(export(work, "3", *sets)),
        start_values={"actuation": actuation},
        input=signal,
        stop_time=DURATION,
        step_size=STEP,
        output_interval=STEP,
        output=["body_acc_mps2"],
    )
    rel = relative(r["body_acc_mps2"], ref["body_acc_mps2"])
    print(f"actuation {actuation} against --mode {mode} {' '.join(sets)}: max relative difference {rel:.3e}")
    assert rel < 1e-3, f"{rel:.3e}"


class Pid:
    """crates/control/src/pid.rs in Python: filtered derivative, clamping anti-windup."""

    def __init__(self, kp, ki, kd, limits, ts=1e-3, tf=0.01):
        self.kp, self.ki, self.kd, self.lo, self.hi, self.ts, self.tf = kp, ki, kd, *limits, ts, tf
        self.integral, self.deriv, self.prev = 0.0, 0.0, None

    def step(self, e):
        p = self.kp * e
        if self.prev is not None:
            self.deriv = (self.tf * self.deriv + self.kd * (e - self.prev)) / (self.tf + self.ts)
        di = self.ki * self.ts * e
        u = p + self.integral + di + self.deriv
        if not ((u > self.hi and di > 0.0) or (u < self.lo and di < 0.0)):
            self.integral += di
        self.prev = e
        return min(max(p + self.integral + self.deriv, self.lo), self.hi)


def test_python_pid_around_the_fmu_matches_pid_mode(work):
    ref = simulate(work, "pid", *PID_SETS)
    fmu = export(work, "3", *PID_SETS)
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    f = FMU3Slave(
        guid=md.guid,
        unzipDirectory=extract(str(fmu)),
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="leg",
    )
    f.instantiate()
    f.setInt64([vr["actuation"]], [2])  # pam_force: the muscles realise the commands
    f.enterInitializationMode()
    f.exitInitializationMode()
    # The model's [pid] gains and output limits (paper.toml), foot, calf, thigh.
    pids = [
        Pid(120.0, 3000.0, 6.0, (-750.0, 750.0)),
        Pid(-10.0, -1600.0, -15.0, (-200.0, 200.0)),
        Pid(-150.0, -5800.0, -4.0, (-850.0, 850.0)),
    ]
    road = [vr[n] for n in ["road_z_m", "road_vz_mps", "road_acc_mps2"]]
    commands = [vr[f"{line}_pam_command_n"] for line in ["foot", "calf", "thigh"]]
    outs = [vr["body_acc_mps2"], vr["foot_pam_force_n"]]
    got = []
    for k in range(len(ref)):
        f.setFloat64(road, [ref["road_z_m"][k], ref["road_vz_mps"][k], ref["road_acc_mps2"][k]])
        acc, foot = f.getFloat64(outs)
        got.append((acc, foot))
        if k + 1 < len(ref):
            f.setFloat64(commands, [pid.step(0.0 - acc) for pid in pids])
            f.doStep(k * STEP, STEP)
    f.terminate()
    f.freeInstance()
    got = np.array(got)
    # The only difference from --mode pid is the road over each step, extrapolated from the
    # inputs at its start with a backward-difference jerk (docs/model.md). From the second step
    # on its error is ~|d4z/dt4| h^4 in displacement and ~|d4z/dt4| h^3 in velocity: (wh)^3 =
    # 8e-7 of the road velocity at 1.5 Hz and h = 1 ms. The first step has no jerk estimate yet:
    # its road velocity is off by up to |d3z/dt3| h^2 / 2, (wh)^2 / 2 = 4.4e-5 relative, and that
    # one step's body acceleration shows it. Hence 1e-5 overall (4.4e-5 times the leg's
    # road-to-body gain, below 1 at 1.5 Hz, with margin) and 1e-6 after the first 0.1 s.
    w_h = 2 * np.pi * 1.5 * STEP
    for i, name in enumerate(["body_acc_mps2", "foot_pam_force_n"]):
        err = np.abs(got[:, i] - ref[name])
        rel = relative(got[:, i], ref[name])
        later = float(err[100:].max() / np.abs(ref[name]).max())
        when = ref["t_s"][err.argmax()]
        print(f"PID around the FMU, {name}: max relative difference {rel:.3e} (t = {when} s), after 0.1 s {later:.3e}")
        assert rel < min(1e-5, w_h**2 / 2), f"{name}: {rel:.3e}"
        assert later < 1e-6, f"{name} after 0.1 s: {later:.3e}"


@pytest.mark.parametrize("fmi", ["3", "2"])
def test_every_call_after_free_instance_is_an_error_and_the_host_survives(work, fmi):
    """Regression: a doStep, a getter or a second free after freeInstance crashed the host."""
    script = Path(__file__).with_name("after_free.py")
    p = subprocess.run(
        [sys.executable, str(script), str(export(work, fmi)), fmi], capture_output=True, text=True, timeout=120
    )
    print(p.stdout)
    assert p.returncode == 0, f"exit {p.returncode} (a negative code is the signal that killed the host):\n{p.stdout}\n{p.stderr}"
    assert "host survived" in p.stdout
    assert p.stdout.count(": error status") == 11


def test_an_unbounded_step_is_refused_at_export(work):
    """Regression: the FMU's doStep(0, 1e-3) with solver.step = 1e-300 never returned."""
    out = work / "unbounded.fmu"
    p = subprocess.run(
        [str(cli()), "--set", "solver.step=1e-300", "fmu", "--out", str(out)],
        capture_output=True, text=True, timeout=60,
    )
    assert p.returncode == 2 and "solver.step" in p.stderr, p.stderr
    assert not out.exists()


@pytest.mark.parametrize("fmi", ["3", "2"])
def test_the_valve_fmu_validates_and_outputs_the_chamber_and_supply_pressures(work, fmi):
    fmu = str(export(work, fmi, *VALVE_SETS))
    assert validate_fmu(fmu) == []
    md = read_model_description(fmu)
    var = {v.name: v for v in md.modelVariables}
    outputs = {u.variable.name for u in md.outputs}  # the ModelStructure's outputs
    for name in ["foot_pam_pressure_bar", "calf_pam_pressure_bar", "thigh_pam_pressure_bar", "supply_pressure_bar"]:
        assert var[name].causality == "output" and name in outputs, name
        assert var[name].unit == "bar", name
    for line in ["foot", "calf", "thigh"]:
        v = var[f"{line}_pam_pressure_command_bar"]
        assert v.causality == "input" and "set-point" in v.description
    dynamics = var["pam.dynamics"]
    assert dynamics.causality == "parameter" and int(dynamics.start) == DYNAMICS["valve"]
    assert {i.name: int(i.value) for i in dynamics.declaredType.items} == DYNAMICS


def foot_set_point_step(fmu: Path, fmi: str, dynamics=None, steps=300, at=100):
    """The foot, calf and supply pressure outputs [bar] at every communication point of a run
    with actuation pam_pressure (and the parameter `pam.dynamics` set to `dynamics`), the foot's
    set-point stepped from the bias 3 bar to 5 bar at step `at`."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU3Slave if fmi == "3" else FMU2Slave
    f = slave(guid=md.guid, unzipDirectory=extract(str(fmu)),
              modelIdentifier=md.coSimulation.modelIdentifier, instanceName="leg")
    f.instantiate()
    enums = [(vr["actuation"], PAM_PRESSURE)]
    if dynamics is not None:
        enums.append((vr["pam.dynamics"], DYNAMICS[dynamics]))
    if fmi == "3":
        f.setInt64([v for v, _ in enums], [x for _, x in enums])
        f.enterInitializationMode()
        get, set_ = f.getFloat64, f.setFloat64
    else:
        f.setInteger([v for v, _ in enums], [x for _, x in enums])
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        get, set_ = f.getReal, f.setReal
    f.exitInitializationMode()
    outs = [vr[n] for n in ["foot_pam_pressure_bar", "calf_pam_pressure_bar", "supply_pressure_bar"]]
    rows = []
    for k in range(steps + 1):
        if k == at:
            set_([vr["foot_pam_pressure_command_bar"]], [5.0])
        rows.append(get(outs))
        if k < steps:
            f.doStep(k * STEP, STEP)
    f.terminate()
    f.freeInstance()
    return np.array(rows)


@pytest.mark.parametrize("fmi,route", [("3", "export"), ("2", "export"), ("3", "parameter"), ("2", "parameter")])
def test_under_valve_a_set_point_step_moves_the_chamber_with_a_lag_and_the_supply_dips(work, fmi, route):
    """`--set pam.dynamics=valve` at export, or the parameter `pam.dynamics` = valve: the step
    of a pressure input is the set-point of the muscle's pressure loop, which fills the chamber
    in milliseconds (with ideal pressures the output has it at the next point), the other
    chambers held, the reservoir dipping and refilled by the compressor."""
    at = 100
    if route == "export":
        valve = foot_set_point_step(export(work, fmi, *VALVE_SETS), fmi)
    else:
        valve = foot_set_point_step(export(work, fmi), fmi, dynamics="valve")
    ideal = foot_set_point_step(export(work, fmi), fmi, dynamics="ideal")
    foot, calf, supply = valve.T
    print(f"FMI {fmi}.0, {route}: foot after 1, 2, 5, 10, 20 ms {foot[[at + 1, at + 2, at + 5, at + 10, at + 20]].round(4)} bar, "
          f"supply down to {supply.min():.5f} bar, {supply[-1]:.5f} bar at the end")
    np.testing.assert_allclose(valve[: at + 1], [[3.0, 3.0, 8.0]] * (at + 1), rtol=1e-12)
    np.testing.assert_allclose(ideal[at + 1:, 0], 5.0, rtol=1e-12)
    np.testing.assert_allclose(ideal[:, 2], 8.0, rtol=1e-12)
    assert 3.0 < foot[at + 1] < 3.0 + 0.25 * 2.0, "not at once"
    assert np.all(np.abs(foot[at + 20:] - 5.0) < 0.1), "the loop reaches its set-point and holds it"
    assert np.all(np.abs(calf - 3.0) < 0.01), "the calf's loop holds its chamber"
    assert 8.0 - 0.1 < supply.min() < 8.0 - 1e-3, "one step's air: a dip"
    assert supply[-1] > supply.min(), "the compressor refills the reservoir"
