"""Scenes from Python meet the scene reader itself: the same keys, ranges and messages."""

from __future__ import annotations

import pytest

import vtolsim
from conftest import SCENES


@pytest.mark.parametrize(
    "overrides, key",
    [
        ({"initial": {"altitude_offset_m": 1e9}}, "initial.altitude_offset_m"),
        ({"initial": {"no_such_key": 1.0}}, "initial.no_such_key"),
        ({"sim": {"model": "blimp"}}, "sim.model"),
        ({"initial.mass_factor": float("nan")}, "initial.mass_factor"),
        ({"sim": {"dt_s": -0.01}}, "sim.dt_s"),
        ({"vehicle": {"mass": {"operating_kg": 0.0}}}, "vehicle.mass.operating_kg"),
        ({"wind": {"wx_mps": "strong"}}, "wind.wx_mps"),
    ],
)
def test_bad_values_raise_value_error_naming_the_key(overrides, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        vtolsim.load_scene(SCENES / "run11-high50.toml", **overrides)


def test_a_bad_scene_file_is_refused_with_its_file_and_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[initial]\naltitude_offset_m = 1e9\n")
    with pytest.raises(ValueError, match=r"bad\.toml:2: .*initial\.altitude_offset_m"):
        vtolsim.load_scene(bad)


def test_a_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError):
        vtolsim.load_scene(tmp_path / "none.toml")


def test_an_unrepresentable_value_is_a_type_error():
    with pytest.raises(TypeError, match="initial.altitude_offset_m"):
        vtolsim.Scene(initial={"altitude_offset_m": object()})


def test_sections_and_dotted_keys_are_the_same_settings():
    a = vtolsim.load_scene(SCENES / "run11-high50.toml", initial={"altitude_offset_m": 12.5})
    b = vtolsim.load_scene(SCENES / "run11-high50.toml", **{"initial.altitude_offset_m": 12.5})
    assert a.settings == b.settings == ["initial.altitude_offset_m=12.5"]
    assert a.get("initial.altitude_offset_m") == 12.5
    assert a.to_toml() == b.to_toml()


def test_replace_keeps_the_scene_and_adds_settings(run11):
    lower = run11.replace(initial={"altitude_offset_m": -20.0})
    assert lower.get("initial.altitude_offset_m") == -20.0
    assert lower.name == run11.name
    assert run11.get("initial.altitude_offset_m") == 50.0  # run11 itself unchanged


def test_a_scene_of_keys_alone_has_the_defaults():
    scene = vtolsim.Scene()
    assert scene.get("sim.stop_x_m") == -600
    assert scene.vehicle == "YHC-1A"
    keys = {k["name"]: k for k in vtolsim.scene_keys()}
    assert keys["sim.dt_s"]["default"] == scene.get("sim.dt_s")


def test_the_resolved_scene_flies_the_same_run(tmp_path, run11):
    resolved = tmp_path / "resolved.toml"
    resolved.write_text(run11.to_toml())
    again = vtolsim.load_scene(resolved)
    assert vtolsim.run(again).terminal == vtolsim.run(run11).terminal
