"""kangaroo.reproduce writes the CLI's reproduction, and resumes from its cache."""

import pytest

import kangaroo
from conftest import run_cli

SAME = ["table6.csv", "table7.csv", "metrics.csv", "control.csv", "fig13a.csv", "fig12a.csv", "claims.csv"]


def test_reproduce_is_the_cli_reproduction_and_resumes(cli, tmp_path):
    run_cli(cli, "reproduce", "--quick", "--quiet", "--out", str(tmp_path / "cli"))
    done = kangaroo.reproduce(tmp_path / "py", quick=True, threads=2)
    assert done["jobs"] > 0 and done["resumed"] == 0
    assert "QUICK" in done["config"]
    for f in SAME:
        assert (tmp_path / "py" / f).read_text() == (tmp_path / "cli" / f).read_text(), f
    assert (tmp_path / "py" / "report.html").is_file()
    again = kangaroo.reproduce(tmp_path / "py", quick=True, resume=True)
    assert again["resumed"] == again["jobs"] == done["jobs"]
    assert (tmp_path / "py" / "table7.csv").read_text() == (tmp_path / "cli" / "table7.csv").read_text()


def test_a_bad_reproduce_argument_is_a_model_error(tmp_path):
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.reproduce(tmp_path, quick=True, sweep="fast")
    assert e.value.key == "sweep"
