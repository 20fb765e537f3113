"""examples/python/compare_modes.py runs and saves its figure."""

import runpy

import pytest


def test_compare_modes_saves_a_figure(root, tmp_path):
    pytest.importorskip("matplotlib")
    example = runpy.run_path(str(root / "examples" / "python" / "compare_modes.py"))
    fig = tmp_path / "modes.png"
    rms = example["main"](str(fig), duration=1.0)
    assert fig.stat().st_size > 10_000
    assert fig.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert set(rms) == {"passive", "fuzzy", "pid"} and all(v > 0 for v in rms.values())
