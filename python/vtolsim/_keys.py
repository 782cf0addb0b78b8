"""Python keyword arguments as the scene reader's KEY=VALUE settings (`--set`).

A keyword is a section of the scene file holding a dict (``initial={"altitude_offset_m": 15}``),
a dotted key (``**{"initial.altitude_offset_m": 15}``) or a top-level key (``name="x"``);
``vehicle={"fcs": {"k_vz": 1.2}}`` and ``gust=[{...}, {...}]`` nest as the file does. The values
become TOML values, so that the reader checks them exactly as it checks a file's.
"""

from __future__ import annotations

import json
import numbers
from collections.abc import Mapping
from typing import Any


def _toml_value(value: Any, key: str) -> str:
    if hasattr(value, "tolist"):  # numpy scalars and arrays: Python's own
        value = value.tolist()
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))  # round-trip digits; inf and nan are TOML too
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v, key) for v in value) + "]"
    raise TypeError(f"{key}: a scene value is a number, a bool, a str or a list, not {type(value).__name__}")


def settings_of(overrides: Mapping[str, Any]) -> list[str]:
    """The KEY=VALUE settings of keyword overrides, in the order given."""
    settings: list[str] = []

    def walk(key: str, value: Any) -> None:
        if isinstance(value, Mapping):
            for k, v in value.items():
                walk(f"{key}.{k}", v)
        elif key == "gust" and isinstance(value, (list, tuple)):
            for i, gust in enumerate(value, start=1):
                if not isinstance(gust, Mapping):
                    raise TypeError("gust: a list of dicts, one per [[gust]]")
                walk(f"gust.{i}", gust)
        else:
            settings.append(f"{key}={_toml_value(value, key)}")

    for key, value in overrides.items():
        walk(key, value)
    return settings
