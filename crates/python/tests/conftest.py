"""Shared fixtures: the repository root and the `kangaroo` command-line binary."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def cli() -> Path:
    """The CLI binary: $KANGAROO_BIN, else target/release or target/debug (built by
    `cargo test --workspace`, which scripts/test-all.sh runs first)."""
    given = os.environ.get("KANGAROO_BIN")
    candidates = [Path(given)] if given else [ROOT / "target" / p / "kangaroo" for p in ("release", "debug")]
    found = [c for c in candidates if c.is_file()]
    if not found:
        pytest.fail(f"no kangaroo binary at {', '.join(map(str, candidates))}: run `cargo build` first or set KANGAROO_BIN")
    return max(found, key=lambda p: p.stat().st_mtime)


def run_cli(cli: Path, *args: str) -> subprocess.CompletedProcess:
    """Runs the CLI, failing the test with its output if it fails."""
    p = subprocess.run([str(cli), *args], capture_output=True, text=True)
    assert p.returncode == 0, f"kangaroo {' '.join(args)} exited {p.returncode}:\n{p.stdout}\n{p.stderr}"
    return p
