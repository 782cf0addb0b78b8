"""What a user gets wrong in the first hour is told plainly, as the right Python exception."""

from __future__ import annotations

import os

import numpy
import pytest

import vtolsim
from conftest import ROOT, SCENES


def test_none_for_a_scene_is_a_type_error(run11):
    for call in (lambda: vtolsim.run(None), lambda: vtolsim.Simulation(None),
                 lambda: vtolsim._vtolsim.gains(None)):
        with pytest.raises(TypeError):
            call()
    with pytest.raises(TypeError, match="not None"):
        vtolsim.run_many([run11, None])


def test_a_path_flies_as_its_scene(run11):
    assert vtolsim.run(SCENES / "run11-high50.toml").summary == vtolsim.run(run11).summary


def test_a_directory_is_not_a_scene_file():
    with pytest.raises(IsADirectoryError):
        vtolsim.load_scene(SCENES)


def test_a_guidance_law_returning_the_wrong_thing_is_a_type_error(run11):
    with pytest.raises(TypeError, match=r"must return \(vxc_mps, vzc_mps\) or None, not \(1\.0,\)"):
        vtolsim.run(run11, guidance=lambda state: (1.0,))


def test_a_non_finite_command_is_a_value_error_naming_the_time(run11):
    with pytest.raises(ValueError, match=r"t = 0\.00 s is not finite"):
        vtolsim.run(run11, guidance=lambda state: (float("nan"), 0.0))
    with pytest.raises(ValueError, match="not finite"):
        vtolsim.Simulation(run11).step(vxc=25.0, vzc=float("inf"))


def test_a_failed_simulation_takes_no_more_steps(run11):
    sim = vtolsim.Simulation(run11.replace(sim={"max_time_s": 5.0}))
    for _ in range(500):
        if not sim.step(vxc=1000.0, vzc=0.0):  # nose down, hard: it leaves the envelope
            break
    else:
        pytest.fail("the run did not leave the envelope")
    assert sim.fault
    with pytest.raises(ValueError, match="make a new Simulation"):
        sim.step()


def test_writing_a_run_that_kept_no_log_is_refused(tmp_path, run11):
    with pytest.raises(ValueError, match="kept no log"):
        vtolsim.run(run11, keep_log=False).write(tmp_path / "run")
    assert not (tmp_path / "run").exists()


def test_replace_after_a_chdir_finds_the_scene_and_its_vehicle(tmp_path, monkeypatch):
    (tmp_path / "sub" / "veh").mkdir(parents=True)
    vehicle = (ROOT / "vehicles" / "yhc-1a.toml").read_text()
    vehicle = vehicle.replace('folder = "../tables"', f'folder = "{ROOT / "tables"}"')
    (tmp_path / "sub" / "veh" / "mine.toml").write_text(vehicle)
    (tmp_path / "sub" / "scene.toml").write_text('[vehicle]\nfile = "veh/mine.toml"\n')
    monkeypatch.chdir(tmp_path)
    scene = vtolsim.load_scene("sub/scene.toml")
    monkeypatch.chdir(tmp_path / "sub")
    again = scene.replace(initial={"altitude_offset_m": 10.0})
    assert again.get("initial.altitude_offset_m") == 10.0
    assert os.path.isabs(again.path)


def test_numpy_values_are_taken_as_python_values():
    scene = vtolsim.Scene(initial={"altitude_offset_m": numpy.float32(12.5)},
                          wind={"profile_h_m": numpy.array([0.0, 100.0]),
                                "profile_wx_mps": numpy.array([0.0, -5.0])})
    assert scene.get("initial.altitude_offset_m") == 12.5
    assert scene.get("wind.profile_wx_mps") == [0.0, -5.0]


def test_reprs_say_what_they_are(run11):
    assert repr(run11).startswith("<vtolsim.Scene run11-high50 (")
    assert repr(vtolsim.run(run11)).startswith("<vtolsim.Result run11-high50: reached-stop, dh +0.404 m")


def test_a_landing_has_its_touchdown(run11):
    result = vtolsim.run(SCENES / "landing.toml")
    assert result.status == "landed"
    assert result.touchdown["outcome"] == "landed"
    assert result.terminal is not None  # it passed the start-flare range on the way
    assert vtolsim.run(run11).touchdown is None


def test_the_log_cannot_be_changed_behind_the_results_back(run11):
    log = vtolsim.run(run11).log
    with pytest.raises(ValueError):
        log["h_m"][0] = 0.0
