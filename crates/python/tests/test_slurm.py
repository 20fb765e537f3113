"""The Slurm example on a real Slurm (examples/slurm/test-local.sh): the job array of shards
and its one-task merge on a one-node cluster of this machine give the rows of the same study
run on one machine, byte for byte. Skipped where Slurm cannot be installed or started."""

import os
import signal
import subprocess

import pytest

SKIPPED = 77
# The script bounds each of its steps (the package install the longest); this is the backstop.
TIMEOUT_S = 1500


def test_the_slurm_example_on_a_one_node_cluster(root, cli):
    script = root / "examples" / "slurm" / "test-local.sh"
    p = subprocess.Popen(["bash", str(script)], env=dict(os.environ, KANGAROO=str(cli)),
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        out, err = p.communicate(timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        # SIGTERM first, so that the script stops the daemons it started.
        p.send_signal(signal.SIGTERM)
        try:
            out, err = p.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            p.kill()
            out, err = p.communicate()
        pytest.fail(f"test-local.sh did not finish in {TIMEOUT_S} s:\n{out}\n{err}")
    if p.returncode == SKIPPED:
        pytest.skip(err.strip().splitlines()[-1] if err.strip() else "test-local.sh skipped")
    assert p.returncode == 0, f"test-local.sh exited {p.returncode}:\n{out}\n{err}"
    assert "byte for byte" in out
