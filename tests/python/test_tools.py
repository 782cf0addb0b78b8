"""table4, gains, trim, sweep and render against independent truth: the report's scenes, the
table files, and what the vtolsim program writes."""

from __future__ import annotations

import shutil

import numpy
import pytest

import vtolsim
from conftest import ROOT, read_json, report_scenes, run_cli

KT_MPS = 0.51444  # the knot the tables are read with (src/base/units.h)
LB_KG = 0.45359237


def test_table4_is_the_report_scenes_flown():
    rows = vtolsim.table4(jobs=2)
    scenes = [vtolsim.load_scene(p) for p in report_scenes()]
    assert sorted(r["run"] for r in rows) == sorted(s.report_run for s in scenes)
    by_run = {s.report_run: s for s in scenes}
    for row in rows:
        scene = by_run[row["run"]]
        terminal = vtolsim.run(scene).terminal
        assert row["status"] == "reached-stop"
        for key in ("dh_m", "dvx_mps", "dvz_mps"):
            assert row[key] == terminal[key]
            assert row[f"report_{key}"] == scene.expect[key]


def test_gains_are_the_cli_gains_between_its_points(tmp_path):
    g = vtolsim.gains()
    numpy.testing.assert_allclose(numpy.diff(g["x_m"]), 1.0)
    assert g["x_m"][0] == -3500 and g["x_m"][-1] == -600
    out = tmp_path / "gains.json"
    assert run_cli("gains", "--json", str(out), "--at", "-3210.5").returncode == 0
    for point in read_json(out)["points"]:
        assert numpy.interp(point["x_m"], g["x_m"], g["c_vz_per_s"]) == pytest.approx(point["c_vz_per_s"], abs=1e-12)
        assert numpy.interp(point["x_m"], g["x_m"], g["c_vx_per_s"]) == pytest.approx(point["c_vx_per_s"], abs=1e-12)
    table3 = numpy.loadtxt(ROOT / "tables" / "table3_stored_guidance.csv", delimiter=",", skiprows=1)
    numpy.testing.assert_array_equal(g["table3"]["cvz_per_s"], table3[:, 5])


def test_trim_at_a_breakpoint_is_table_b2s_row():
    # Table B-II, level flight at 20 kt: theta_o 8.19834 deg, de_o -.06503 in, dc_o 4.47346 in,
    # fuel 854.123 lb/h.
    t = vtolsim.trim(20 * KT_MPS, 0.0)
    assert t["theta_o_deg"] == pytest.approx(8.19834, abs=1e-9)
    assert t["de_o_cm"] == pytest.approx(-0.06503 * 2.54, abs=1e-9)
    assert t["dc_o_cm"] == pytest.approx(4.47346 * 2.54, abs=1e-9)
    # (The tables are read with 1 lb/h = 0.0001260 kg/s, units.h's rounding of 0.000125998.)
    assert t["fuel_flow_kgps"] == pytest.approx(854.123 * LB_KG / 3600, rel=2e-5)
    assert not t["outside"]
    assert vtolsim.trim(200.0, 0.0)["outside"]


SPEC = {
    "runs": 12,
    "seed": 7,
    "vary": {
        "initial.altitude_offset_m": {"dist": "normal", "mean": 0.0, "sd": 15.0},
        "wind.wx_mps": {"dist": "uniform", "low": -5.0, "high": 5.0},
    },
}


def test_a_sweep_of_a_dict_writes_what_vtolsim_sweep_writes(tmp_path):
    spec = {"base": str(ROOT / "scenes" / "run10-nominal.toml"), **SPEC}
    study = vtolsim.sweep(spec, jobs=2, out=tmp_path / "py")
    assert study.counts["cases"] == 12 and study.counts["failed"] == 0
    spec_file = tmp_path / "spec.toml"
    spec_file.write_text(
        f'base = "{spec["base"]}"\nruns = 12\nseed = 7\n[vary]\n'
        '"initial.altitude_offset_m" = { dist = "normal", mean = 0.0, sd = 15.0 }\n'
        '"wind.wx_mps" = { dist = "uniform", low = -5.0, high = 5.0 }\n'
    )
    done = run_cli("sweep", str(spec_file), "--out", str(tmp_path / "cli"), "--no-plots", "-j", "2")
    assert done.returncode == 0, done.stderr
    for name in ("cases.csv", "stations.csv", "envelope.csv", "stats.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert len(study.cases["case"]) == 12
    assert study.stats["columns"]["terminal.dh_m"]["mean"] == pytest.approx(numpy.mean(study.cases["terminal.dh_m"]))
    assert study.to_pandas().shape[0] == 12
    # Typed by column, not by value: the same spec gives the same types whatever it draws.
    assert study.cases["case"].dtype == numpy.int64 and study.cases["steps"].dtype == numpy.int64
    assert study.cases["status"].dtype == object and study.cases["touchdown.outcome"].dtype == object
    assert study.cases["limits.collective_max_s"].dtype == numpy.float64
    assert numpy.isnan(study.cases["touchdown.vz_mps"]).all()  # start-flare cases: no landing


def test_a_sweep_of_a_scene_object_flies_the_scene(run11):
    study = vtolsim.sweep({"base": run11.replace(sim={"stop_x_m": -2000.0}), **SPEC})
    assert study.out is None  # written to a temporary directory, removed
    assert set(study.cases["status"]) == {"reached-stop"}
    first = run11.replace(sim={"stop_x_m": -2000.0},
                          initial={"altitude_offset_m": study.cases["initial.altitude_offset_m"][0]},
                          wind={"wx_mps": study.cases["wind.wx_mps"][0]})
    assert vtolsim.run(first).terminal["dh_m"] == study.cases["terminal.dh_m"][0]


def test_a_sweep_into_a_users_directory_is_refused(tmp_path, run11):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(FileExistsError):
        vtolsim.sweep({"base": run11, **SPEC}, out=tmp_path)
    assert [p.name for p in tmp_path.iterdir()] == ["notes.txt"]


def test_a_bad_spec_is_a_value_error_naming_the_key(run11):
    with pytest.raises(ValueError, match="initial.no_such_key"):
        vtolsim.sweep({"base": run11, "runs": 2, "vary": {"initial.no_such_key": {"dist": "normal", "mean": 0.0, "sd": 1.0}}})


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="rendering needs ffmpeg")
def test_render_films_a_result(tmp_path, run11):
    result = vtolsim.run(run11.replace(sim={"max_time_s": 2.0}))
    video = vtolsim.render(result, tmp_path / "approach.mp4", camera="chase",
                           args=["--width", "160", "--height", "120", "--fps", "5"])
    assert (tmp_path / "approach.mp4").stat().st_size > 1000
    assert video == str(tmp_path / "approach.mp4")
    with pytest.raises(ValueError):
        vtolsim.render(result, tmp_path / "again.mp4", camera="no-such-camera")
