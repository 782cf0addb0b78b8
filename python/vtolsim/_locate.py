"""Where vtolsim's shipped data and its command-line program are.

The package lies in a prefix laid out as an install is (build/ is one too): the data in
PREFIX/share/vtolsim, the programs in PREFIX/bin. Nothing about the source tree is fixed here.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path


def _prefix() -> Path | None:
    for parent in Path(__file__).resolve().parents:
        if (parent / "share" / "vtolsim" / "vehicles").is_dir():
            return parent
    return None


def shipped_data_dir() -> str | None:
    """The share/vtolsim of the prefix the package lies in (None if there is none)."""
    prefix = _prefix()
    return str(prefix / "share" / "vtolsim") if prefix is not None else None


def data_dir() -> str:
    """$VTOLSIM_DATA if set, else the share/vtolsim of the prefix the package lies in."""
    env = os.environ.get("VTOLSIM_DATA")
    if env:
        return env
    shipped = shipped_data_dir()
    if shipped is None:
        raise RuntimeError(
            "vtolsim: cannot find the shipped data (share/vtolsim above "
            f"{Path(__file__).parent}); set VTOLSIM_DATA to the folder holding vehicles/ "
            "and tables/"
        )
    return shipped


def executable() -> str:
    """The vtolsim program of the same prefix, else the one on PATH."""
    prefix = _prefix()
    if prefix is not None and (prefix / "bin" / "vtolsim").is_file():
        return str(prefix / "bin" / "vtolsim")
    found = shutil.which("vtolsim")
    if found is None:
        raise RuntimeError("vtolsim: cannot find the vtolsim program (bin/vtolsim, or on PATH)")
    return found
