"""Ensembles on a Dask cluster: the shards of one study mapped over the workers and merged.

>>> from dask.distributed import Client, LocalCluster
>>> import kangaroo.dask
>>> with Client(LocalCluster(n_workers=2, threads_per_worker=1)) as client:
...     kangaroo.dask.ensemble(client, "study", count=8, modes="passive,pid", duration=2)

Each task runs one shard (``shard="i/n"``, as ``kangaroo ensemble --shard i/n``) in a
temporary directory on its worker and returns the shard's files; the client writes them under
``out/shards/`` and merges them into ``out`` (as ``kangaroo ensemble --merge``), so the
workers need no shared file system. The merged ``runs.csv`` has the same rows, byte for byte,
as the same study run unsharded on one machine. Needs ``dask[distributed]``.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, Dict, Optional

import kangaroo
from kangaroo import _kangaroo

__all__ = ["ensemble", "run_shard"]


def run_shard(index: int, count: int, model: Optional["kangaroo.Model"], study: Dict[str, Any]) -> Dict[str, bytes]:
    """Runs shard ``index/count`` of the study ``study`` (the keyword arguments of
    :func:`kangaroo.ensemble`) in a temporary directory; returns its files by name."""
    with tempfile.TemporaryDirectory(prefix="kangaroo-shard-") as d:
        kangaroo.ensemble(d, model=model, shard=f"{index}/{count}", **study)
        return {p.name: p.read_bytes() for p in Path(d).iterdir() if p.is_file()}


def ensemble(
    client: Any,
    out: "kangaroo.PathLike",
    model: Optional["kangaroo.Model"] = None,
    shards: Optional[int] = None,
    threads_per_shard: int = 1,
    **study: Any,
) -> Dict[str, Any]:
    """Runs the study described by ``study`` (the keyword arguments of
    :func:`kangaroo.ensemble`: ``road``, ``count``, ``seed_start``, ``modes``, ``grid``,
    ``speed_kmh``, ``duration``) on the Dask cluster of ``client`` in ``shards`` shards
    (default: one per worker thread), and merges them into ``out``.

    Returns ``{"runs": merged runs, "shards": n, "dir": out}``.
    """
    for key in ("shard", "resume", "out"):
        if key in study:
            raise kangaroo.ModelError(f"`{key}` is chosen by kangaroo.dask.ensemble; leave it out")
    # The checks of every function of the package, before any shard runs.
    out = Path(_kangaroo._path("out", out))
    if shards is None:
        shards = max(1, sum(client.nthreads().values()))
    shards = _kangaroo._count("shards", shards, 1)
    study = dict(study, threads=threads_per_shard)
    futures = [
        client.submit(run_shard, i, shards, model, study, pure=False, key=f"kangaroo-shard-{i}-of-{shards}-{os.getpid()}-{id(study)}")
        for i in range(shards)
    ]
    results = client.gather(futures)
    shard_root = out / "shards"
    if shard_root.exists():
        shutil.rmtree(shard_root)
    dirs = []
    for i, files in enumerate(results):
        d = shard_root / str(i)
        d.mkdir(parents=True)
        for name, data in files.items():
            (d / name).write_bytes(data)
        dirs.append(d)
    runs = kangaroo.merge(dirs, out)
    return {"runs": runs, "shards": shards, "dir": str(out)}
