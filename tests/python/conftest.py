"""Shared fixtures of the Python package's tests (registered in CTest as PythonPackage).

CTest runs them with PYTHONPATH=build/python and VTOLSIM_EXE, the vtolsim program of the same
build, against which the package is compared.
"""

from __future__ import annotations

import csv
import json
import os
import subprocess
from pathlib import Path

import numpy
import pytest

import vtolsim

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "scenes"


def vtolsim_exe() -> str:
    return os.environ.get("VTOLSIM_EXE") or vtolsim.executable()


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([vtolsim_exe(), *args], capture_output=True, text=True, check=False)


def read_log_csv(path: Path) -> dict[str, numpy.ndarray]:
    """log.csv parsed with the standard library: a float array per column, the phase as str."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    columns = {}
    for i, name in enumerate(header):
        values = [row[i] for row in body]
        columns[name] = numpy.array(values) if name == "phase" else numpy.array([float(v) for v in values])
    return columns


def read_json(path: Path) -> dict:
    with open(path) as f:
        return json.load(f)


def report_scenes() -> list[Path]:
    """The Table 4 scenes: every scene file with a run number and the report's values."""
    scenes = sorted(p for p in SCENES.glob("*.toml") if vtolsim.load_scene(p).expect is not None)
    assert len(scenes) == 15, "the 15 Table 4 scenes vtolsim ships (runs 10-16, 19-26)"
    return scenes


@pytest.fixture(scope="session")
def run11() -> vtolsim.Scene:
    return vtolsim.load_scene(SCENES / "run11-high50.toml")
