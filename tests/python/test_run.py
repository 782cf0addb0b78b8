"""vtolsim.run against the vtolsim program: the same run, to the last bit."""

from __future__ import annotations

import numpy
import pytest

import vtolsim
from conftest import read_json, read_log_csv, report_scenes, run_cli


def without_command(summary: dict) -> dict:
    """A summary with the one field that says how the run was started left out."""
    out = dict(summary)
    out["provenance"] = {k: v for k, v in summary["provenance"].items() if k != "command"}
    return out


@pytest.mark.parametrize("scene_file", report_scenes(), ids=lambda p: p.stem)
def test_every_table4_scene_flies_as_the_cli_flies_it(tmp_path, scene_file):
    out = tmp_path / "run"
    done = run_cli("run", str(scene_file), "--out", str(out), "--no-plots")
    assert done.returncode == 0, done.stderr
    result = vtolsim.run(vtolsim.load_scene(scene_file))
    summary = read_json(out / "summary.json")
    # The terminal errors to the last bit, and the whole summary.json.
    assert result.terminal == summary["terminal"]
    assert without_command(result.summary) == without_command(summary)
    assert result.summary["provenance"]["command"].startswith("python: vtolsim.run(")
    # The log equals log.csv parsed, every column, every row.
    log = read_log_csv(out / "log.csv")
    assert list(result.log) == list(log)
    for name, column in log.items():
        assert numpy.array_equal(result.log[name], column), name


def test_the_result_describes_the_run(run11):
    result = vtolsim.run(run11)
    assert result.status == "reached-stop" and result.succeeded and result.reason == ""
    assert result.steps + 1 == len(result.log["t_s"])
    assert result.scene.name == run11.name
    numpy.testing.assert_array_equal(numpy.diff(result.log["t_s"]) > 0, True)
    frame = result.to_pandas()
    assert frame.shape == (len(result.log["t_s"]), len(result.log))
    assert frame["phase"].iloc[0] == "level"


def test_without_a_log_the_summary_is_the_same(run11):
    full, bare = vtolsim.run(run11), vtolsim.run(run11, keep_log=False)
    assert bare.summary == full.summary
    assert len(bare.log["t_s"]) == 0


def test_a_failed_run_says_why(run11):
    result = vtolsim.run(run11.replace(sim={"max_time_s": 10.0}))
    assert result.status == "timeout" and not result.succeeded
    assert "within 10 s" in result.reason
    assert result.terminal is None


def test_write_puts_the_run_files_in_place_and_keeps_a_users_file(tmp_path, run11):
    result = vtolsim.run(run11)
    out = tmp_path / "run"
    result.write(out, log_every=10)
    assert {p.name for p in out.iterdir()} >= {"log.csv", "summary.json", "scene.toml", "schedule.csv"}
    assert read_json(out / "summary.json") == result.summary
    # A directory holding a file vtolsim did not write is refused, the file untouched.
    theirs = tmp_path / "theirs"
    theirs.mkdir()
    (theirs / "log.csv").write_text("mine\n")
    with pytest.raises(FileExistsError):
        result.write(theirs)
    assert (theirs / "log.csv").read_text() == "mine\n"
