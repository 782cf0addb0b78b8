"""vtolsim.sweep: a study (grid and/or Monte Carlo, docs/STUDIES.md) flown in this process.

It writes what ``vtolsim sweep SPEC --no-plots`` writes (cases.csv, stats.json, envelope.csv,
stations.csv, spec.toml, base.toml, study.json) and reads it back as a Study.
"""

from __future__ import annotations

import csv
import json
import os
import sys
import tempfile
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from . import _vtolsim
from ._keys import _toml_value, settings_of
from ._locate import data_dir

if TYPE_CHECKING:
    import numpy


@dataclass
class Study:
    """A study's results: ``cases`` (a numpy array per cases.csv column, a row per case),
    ``stats`` (stats.json), ``envelope`` (envelope.csv's columns), the counts by status, and
    ``out``, the directory they were written to (None when it was a temporary one)."""

    cases: dict[str, numpy.ndarray]
    stats: dict
    envelope: dict[str, numpy.ndarray]
    counts: dict = field(default_factory=dict)
    out: str | None = None

    def to_pandas(self):
        """cases as a pandas DataFrame (needs pandas)."""
        import pandas

        return pandas.DataFrame(self.cases)


# cases.csv's columns that are not real numbers (docs/STUDIES.md); every other column is, an
# empty cell being NaN (a quantity the case did not have, e.g. touchdown.* before the flare).
_INTEGER_COLUMNS = {"case", "steps"}
_TEXT_COLUMNS = {"status", "touchdown.outcome"}


def _read_columns(path: str) -> dict[str, numpy.ndarray]:
    import numpy

    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    columns: dict[str, numpy.ndarray] = {}
    for i, name in enumerate(header):
        values = [row[i] for row in body]
        if name in _INTEGER_COLUMNS:
            columns[name] = numpy.array([int(v) for v in values], dtype=numpy.int64)
        elif name in _TEXT_COLUMNS:
            columns[name] = numpy.array(values, dtype=object)
        else:
            columns[name] = numpy.array([float(v) if v != "" else numpy.nan for v in values])
    return columns


def _spec_toml(spec: Mapping[str, Any], folder: str) -> str:
    """A spec given as a dict, as a file in `folder` (a Scene base written beside it)."""
    lines, tables = [], []
    for key, value in spec.items():
        if key == "base" and isinstance(value, _vtolsim.Scene):
            base = os.path.join(folder, "base.toml")
            with open(base, "w") as f:
                f.write(value.to_toml())
            value = base
        elif key == "base":
            value = os.path.abspath(os.fspath(value))
        if isinstance(value, Mapping):
            tables.append((key, value))
        else:
            lines.append(f"{key} = {_toml_value(value, key)}")
    for name, table in tables:
        lines.append(f"[{name}]")
        for key, value in table.items():
            quoted = json.dumps(key)
            if isinstance(value, Mapping):
                inner = ", ".join(f"{k} = {_toml_value(v, k)}" for k, v in value.items())
                lines.append(f"{quoted} = {{ {inner} }}")
            else:
                lines.append(f"{quoted} = {_toml_value(value, key)}")
    return "\n".join(lines) + "\n"


def _progress_line(done: int, total: int) -> None:
    sys.stderr.write(f"\rsweep: {done}/{total} cases")
    if done == total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def sweep(
    spec: str | os.PathLike | Mapping[str, Any],
    *,
    out: str | os.PathLike | None = None,
    jobs: int = 0,
    force: bool = False,
    progress: bool | Callable[[int, int], None] = False,
    **overrides: Any,
) -> Study:
    """Flies every case of a study spec on ``jobs`` threads (0: one per core).

    ``spec`` is a spec file or the same as a dict: ``{"base": "scenes/run11.toml" or a Scene,
    "runs": 200, "seed": 1, "vary": {"initial.altitude_offset_m": {"dist": "normal",
    "mean": 0.0, "sd": 15.0}}}`` (a relative base is taken from the current directory).
    Keyword overrides apply to the base scene, as ``--set`` does. The files go to ``out``
    (new, empty, or written by vtolsim; ``force`` as ``--force``), or to a temporary directory
    removed afterwards. ``progress`` is True for a line on stderr, or ``progress(done, total)``.
    Ctrl-C stops it between batches, keeping nothing.
    """
    settings = settings_of(overrides)
    report = _progress_line if progress is True else (progress or None)
    with tempfile.TemporaryDirectory(prefix="vtolsim-sweep-") as scratch:
        spec_path = spec
        if isinstance(spec, Mapping):
            spec_path = os.path.join(scratch, "spec.toml")
            with open(spec_path, "w") as f:
                f.write(_spec_toml(spec, scratch))
        target = os.fspath(out) if out is not None else os.path.join(scratch, "study")
        counts = _vtolsim.sweep(os.fspath(spec_path), settings, data_dir(), target, jobs, force,
                                report)
        with open(os.path.join(target, "stats.json")) as f:
            stats = json.load(f)
        return Study(
            cases=_read_columns(os.path.join(target, "cases.csv")),
            stats=stats,
            envelope=_read_columns(os.path.join(target, "envelope.csv")),
            counts=counts,
            out=target if out is not None else None,
        )
