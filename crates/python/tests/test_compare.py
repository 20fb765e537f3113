"""kangaroo.compare gives the CLI's compare.json."""

import json

import pytest

import kangaroo
from conftest import run_cli


def test_compare_is_the_cli_comparison(cli, tmp_path):
    run_cli(cli, "compare", "--road", "iso8608:class=C", "--speed", "60", "--duration", "1", "--seed", "2",
            "--systems", "passive,pid,quarter-car", "--out", str(tmp_path / "cli"))
    ours = kangaroo.compare(road="iso8608:class=C", speed_kmh=60, duration=1, seed=2,
                            systems=["passive", "pid", "quarter-car"], out=tmp_path / "py")
    theirs = json.loads((tmp_path / "cli" / "compare.json").read_text())
    assert json.loads(json.dumps(ours)) == json.loads(json.dumps(theirs))
    assert (tmp_path / "py" / "compare.csv").read_text() == (tmp_path / "cli" / "compare.csv").read_text()


def test_an_unknown_system_is_a_model_error():
    with pytest.raises(kangaroo.ModelError):
        kangaroo.compare(systems="passive,skyhoook", duration=0.1)
