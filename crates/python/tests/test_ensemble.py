"""Ensembles: kangaroo.ensemble, its shards on a Dask LocalCluster and the Slurm job array's
shard commands all give the rows of one unsharded CLI study, byte for byte."""

import os
import subprocess

import pytest

import kangaroo
from conftest import run_cli

STUDY = dict(count=6, modes="passive,pid", duration=0.5, speed_kmh=60)
FLAGS = ["--count", "6", "--modes", "passive,pid", "--duration", "0.5", "--speed", "60"]


@pytest.fixture(scope="module")
def cli_rows(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "study"
    run_cli(cli, "ensemble", *FLAGS, "--quiet", "--out", str(out))
    return (out / "runs.csv").read_text()


def test_python_ensemble_is_the_cli_study(tmp_path, cli_rows):
    done = kangaroo.ensemble(tmp_path / "py", **STUDY, threads=2)
    assert done["runs"] == 12 and done["failed"] == 0
    assert (tmp_path / "py" / "runs.csv").read_text() == cli_rows
    for f in ("distribution.csv", "distribution.json", "plan.json", "timing.csv"):
        assert (tmp_path / "py" / f).is_file()


def test_python_shards_merge_into_the_cli_study(tmp_path, cli_rows):
    dirs = [tmp_path / f"s{i}" for i in range(3)]
    for i, d in enumerate(dirs):
        kangaroo.ensemble(d, **STUDY, shard=f"{i}/3", threads=1)
    assert kangaroo.merge(dirs, tmp_path / "merged") == 12
    assert (tmp_path / "merged" / "runs.csv").read_text() == cli_rows


def test_a_bad_study_argument_is_a_model_error(tmp_path):
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.ensemble(tmp_path, **dict(STUDY, shard="3/3"))
    assert e.value.key == "shard"


def test_dask_ensemble_on_a_two_worker_local_cluster(tmp_path, cli_rows):
    distributed = pytest.importorskip("distributed")
    import kangaroo.dask

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            done = kangaroo.dask.ensemble(client, tmp_path / "dask", **STUDY)
    assert done == {"runs": 12, "shards": 2, "dir": str(tmp_path / "dask")}
    assert (tmp_path / "dask" / "runs.csv").read_text() == cli_rows


def test_the_slurm_array_commands_merge_into_the_cli_study(root, cli, tmp_path, cli_rows):
    slurm = root / "examples" / "slurm"
    env = dict(os.environ, KANGAROO=str(cli), STUDY=str(tmp_path), COUNT="6", MODES="passive,pid",
               DURATION="0.5", SPEED="60")
    for i in range(3):
        task = dict(env, SLURM_ARRAY_TASK_ID=str(i), SLURM_ARRAY_TASK_COUNT="3")
        subprocess.run(["bash", str(slurm / "ensemble.sbatch")], env=task, check=True)
    subprocess.run(["bash", str(slurm / "merge.sbatch")], env=dict(env, SHARDS="3"), check=True, capture_output=True)
    assert (tmp_path / "merged" / "runs.csv").read_text() == cli_rows


def test_the_slurm_merge_is_one_task_told_the_shard_count(root, cli, tmp_path):
    """The merge is its own script without --array (an array's tasks would race on one
    directory), and the shard count is required, never guessed from an array."""
    slurm = root / "examples" / "slurm"
    merge = (slurm / "merge.sbatch").read_text()
    assert "#SBATCH --array" not in merge and "#SBATCH --ntasks=1" in merge
    env = dict(os.environ, KANGAROO=str(cli), STUDY=str(tmp_path), SLURM_ARRAY_TASK_COUNT="4")
    env.pop("SHARDS", None)
    p = subprocess.run(["bash", str(slurm / "merge.sbatch")], env=env, capture_output=True, text=True)
    assert p.returncode != 0 and "give SHARDS" in p.stderr
    p = subprocess.run(["bash", str(slurm / "merge.sbatch")], env=dict(env, SHARDS="2", SLURM_ARRAY_TASK_ID="1"),
                       capture_output=True, text=True)
    assert p.returncode == 2 and "not as a job array" in p.stderr
    p = subprocess.run(["bash", str(slurm / "ensemble.sbatch"), "merge"], env=env, capture_output=True, text=True)
    assert p.returncode == 2 and "merge.sbatch" in p.stderr
    assert not (tmp_path / "merged").exists()


def test_an_unstable_grid_point_is_refused_unless_allowed(tmp_path):
    grid = ["variant.body=vertical,vertical_pitch"]
    study = dict(count=1, modes="passive", duration=0.05, grid=grid)
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.ensemble(tmp_path / "refused", **study)
    assert e.value.key == "grid" and e.value.value == "variant.body=vertical_pitch", str(e.value)
    assert "allow" in str(e.value)
    done = kangaroo.ensemble(tmp_path / "allowed", **study, allow_unstable=True)
    assert done["runs"] == 2
