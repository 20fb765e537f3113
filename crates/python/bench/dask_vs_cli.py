"""The same study through the CLI on one machine and through `kangaroo.dask.ensemble` on a
two-worker LocalCluster: wall times and whether runs.csv is the same bytes.

    python crates/python/bench/dask_vs_cli.py path/to/kangaroo [count]
"""

import subprocess
import sys
import tempfile
import time
from pathlib import Path

from distributed import Client, LocalCluster

import kangaroo.dask


def main(cli, count=20):
    study = dict(count=count, modes="passive,fuzzy,pid", duration=2.0, speed_kmh=60)
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        t = time.perf_counter()
        subprocess.run([cli, "ensemble", "--count", str(count), "--modes", study["modes"], "--duration", "2",
                        "--speed", "60", "--threads", "2", "--quiet", "--out", str(d / "cli")], check=True,
                       capture_output=True)
        cli_s = time.perf_counter() - t
        with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, Client(cluster) as client:
            t = time.perf_counter()
            done = kangaroo.dask.ensemble(client, d / "dask", **study)
            dask_s = time.perf_counter() - t
        a, b = (d / "cli" / "runs.csv").read_bytes(), (d / "dask" / "runs.csv").read_bytes()
        same = "identical" if a == b else "DIFFERENT"
        print(f"{done['runs']} runs: CLI (2 threads) {cli_s:.2f} s, Dask (2 workers, {done['shards']} shards) "
              f"{dask_s:.2f} s; runs.csv {same} ({len(a)} bytes); distribution.csv "
              f"{'identical' if (d / 'cli' / 'distribution.csv').read_bytes() == (d / 'dask' / 'distribution.csv').read_bytes() else 'DIFFERENT'}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "kangaroo", *(int(a) for a in sys.argv[2:3]))
