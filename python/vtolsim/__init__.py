"""vtolsim: automatic approach guidance for a VTOL aircraft (TR-64), from Python.

The same flight core, scene reader and study engine as the ``vtolsim`` program::

    import vtolsim
    scene = vtolsim.load_scene("scenes/run11-high50.toml")
    result = vtolsim.run(scene)
    result.summary["terminal"]          # as summary.json holds it
    result.to_pandas().plot(x="x_m", y="h_m")

Scenes take the scene file's keys as keyword arguments (``initial={"altitude_offset_m": 15}``)
and refuse bad values with a ValueError naming the key, as the reader does. docs/PYTHON.md
documents the whole API.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
from collections.abc import Callable, Iterable, Mapping
from typing import Any

from . import _vtolsim
from ._locate import data_dir, executable, shipped_data_dir
from ._study import Study, sweep
from ._vtolsim import Result, Scene, Simulation

__version__: str = _vtolsim.__version__
if shipped_data_dir() is not None:
    _vtolsim.set_shipped_data_dir(shipped_data_dir())
__all__ = [
    "Result", "Scene", "Simulation", "Study", "data_dir", "executable", "gains", "load_scene",
    "render", "run", "run_many", "scene_keys", "sweep", "table4", "trim",
]

GuidanceLaw = Callable[[dict], "tuple[float, float] | None"]


def load_scene(path: str | os.PathLike, **overrides: Any) -> Scene:
    """Reads a scene file, with keyword overrides of its keys (the same as ``Scene(path, ...)``).

    ``load_scene("scenes/run11.toml", initial={"altitude_offset_m": 15}, sim={"dt_s": 0.005})``.
    Raises FileNotFoundError for a missing file and ValueError (naming the file, line and key)
    for anything the scene reader refuses.
    """
    return Scene(path, **overrides)


def run(
    scene: Scene | str | os.PathLike,
    *,
    guidance: GuidanceLaw | None = None,
    keep_log: bool = True,
) -> Result:
    """Flies the scene (a Scene, or a scene file's path) to its stop and returns its Result.

    The stop is the start-flare range, or touchdown and rest for ``sim.stop = "touchdown"``.
    The GIL is released while it flies, so runs in several threads fly in parallel.
    ``guidance(state) -> (vxc_mps, vzc_mps) | None`` replaces the scene's guidance: it is
    asked at every instant of the run with the instant's log row (a dict of log.csv's
    columns, measured values in x_nav_m, h_nav_m, ...; its vxc_mps, vzc_mps are the built-in
    guidance's command) and returns the velocity command to fly, within the vehicle's command
    limits, or None for the built-in guidance's. It flies every phase, the flare and the
    terminal law included: return None outside the phases it is meant for (``state["phase"]``).
    ``keep_log=False`` keeps no log (a fifth faster; the summary is the same).
    """
    if isinstance(scene, (str, os.PathLike)):
        scene = Scene(scene)
    return _vtolsim.run(scene, guidance, keep_log)


def run_many(scenes: Iterable[Scene], *, jobs: int = 0, keep_log: bool = True) -> list[Result]:
    """Flies the scenes on ``jobs`` threads (0: one per core); results in the scenes' order.

    Each run is deterministic, so the results do not depend on ``jobs``. A kept log costs
    about 170 bytes a step (6 MB for a landing): ``keep_log=False`` for many long runs whose
    summaries are enough. Ctrl-C stops the list between batches of runs.
    """
    return _vtolsim.run_many(list(scenes), jobs, keep_log)


def table4(*, jobs: int = 0, **overrides: Any) -> list[dict]:
    """TR-64 Table 4: every report scene flown, a dict per run (``pandas.DataFrame(...)`` ready).

    Each row has run, scene, status, our terminal errors dh_m, dvx_mps, dvz_mps at the
    start-flare range and the report's report_dh_m, report_dvx_mps, report_dvz_mps.
    Keyword overrides apply to every scene (``aero={"trim_velocity": "air"}``).
    """
    from ._keys import settings_of

    return _vtolsim.table4(data_dir(), settings_of(overrides), jobs)


def gains(scene: Scene | None = None) -> dict:
    """The guidance gains eq. (14) synthesizes along the scene's approach (default: the report's).

    Returns x_m, c_vx_per_s, c_vz_per_s (numpy arrays, every metre from the approach's start
    to the start of its flare) and table3, the vehicle's stored schedule (or None).
    """
    return _vtolsim.gains(scene if scene is not None else Scene())


def trim(vx_mps: float, vz_mps: float, scene: Scene | None = None) -> dict:
    """The trim at (V_x, V_z) (V_z positive descending) from the vehicle's Tables B-II..B-IV.

    Returns theta_o_deg, de_o_cm, dc_o_cm, fuel_flow_kgps, the stability derivatives
    x_per_m, z_per_m, m_per_iyy (dicts over u, w, q, de, dc) and outside (clamped at the
    tables' edge).
    """
    return _vtolsim.trim(scene if scene is not None else Scene(), vx_mps, vz_mps)


def scene_keys() -> list[dict]:
    """Every numeric scene key with its default and range (as ``vtolsim scene-keys``)."""
    return _vtolsim.scene_keys()


def render(
    result_or_dir: Result | str | os.PathLike,
    video: str | os.PathLike,
    *,
    camera: str = "chase",
    force: bool = False,
    args: Iterable[str] = (),
) -> str:
    """Films a run over the runway to an MP4 (OSMesa and ffmpeg, through ``vtolsim render``).

    ``result_or_dir`` is a Result or a run directory holding log.csv. ``args`` are more
    options of ``vtolsim render`` (``["--width", "640", "--fps", "10"]``). The renderer is
    loaded only here, in a process of its own. Returns the video's path; raises ValueError
    for what the renderer refuses, RuntimeError if it fails.
    """
    with tempfile.TemporaryDirectory(prefix="vtolsim-render-") as staging:
        run_dir = result_or_dir
        if isinstance(result_or_dir, Result):
            run_dir = os.path.join(staging, "run")
            result_or_dir.write(run_dir)
        command = [executable(), "render", os.fspath(run_dir), "--video", os.fspath(video),
                   "--camera", camera, *(["--force"] if force else []), *args]
        done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode == 2:
        raise ValueError(done.stderr.strip())
    if done.returncode != 0:
        raise RuntimeError(f"vtolsim render failed ({done.returncode}): {done.stderr.strip()}")
    return os.fspath(video)


def _to_pandas(self: Result):
    """The log as a pandas DataFrame, a column per log.csv column (needs pandas)."""
    import pandas

    return pandas.DataFrame(self.log)


def _scene_as_dict(self: Scene) -> dict:
    """The resolved scene (every key, defaults included) as nested dicts (``to_toml`` parsed)."""
    import tomllib

    return tomllib.loads(self.to_toml())


_MISSING = object()


def _scene_get(self: Scene, key: str, default: Any = _MISSING) -> Any:
    """One key of the resolved scene, dotted as in a file: ``scene.get("sim.stop_x_m")``.

    A key the scene does not have is ``default`` if given, else a KeyError. Each call resolves
    the scene anew (about 0.4 ms): take what a loop needs before it.
    """
    value: Any = _scene_as_dict(self)
    for part in key.split("."):
        if not isinstance(value, Mapping) or part not in value:
            if default is _MISSING:
                raise KeyError(key)
            return default
        value = value[part]
    return value


Result.to_pandas = _to_pandas
Scene.as_dict = _scene_as_dict
Scene.get = _scene_get
