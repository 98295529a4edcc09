"""Where a result came from: fibrerun version and git commit, library versions, host."""

from __future__ import annotations

import functools
import platform
import socket
import subprocess
import sys
from pathlib import Path

import pyarrow as pa

from fibrerun.simulation.summary import Field
from fibrerun.version import MODEL_VERSION, __version__


@functools.cache
def git_commit() -> str:
    """Commit of the fibrerun source tree, with ``-dirty`` if it has uncommitted changes;
    ``unknown`` outside a git checkout (an installed wheel)."""
    here = Path(__file__).resolve().parent
    try:
        commit = subprocess.run(
            ["git", "-C", str(here), "rev-parse", "HEAD"], capture_output=True, text=True, check=True, timeout=10
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(here), "status", "--porcelain", "--untracked-files=no", "--", "."],
            capture_output=True,
            text=True,
            check=True,
            timeout=10,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return commit + ("-dirty" if dirty else "")


LIBRARIES = ("numba", "numpy", "pandas", "pyarrow", "dask", "distributed")
"""The libraries whose versions every result row carries."""

PROVENANCE: tuple[Field, ...] = (
    Field("fibrerun_version", pa.string()),
    Field("model_version", pa.string(), None, "the salt of the scene hash (``fibrerun.version.MODEL_VERSION``)"),
    Field("fibrerun_commit", pa.string(), None, "the git commit of the source, -dirty with uncommitted changes"),
    *(Field(f"{name}_version", pa.string()) for name in LIBRARIES),
    Field("python_version", pa.string()),
    Field("platform", pa.string()),
    Field("host", pa.string()),
)


@functools.cache
def provenance() -> dict[str, str]:
    """Versions and host to stamp on every result row (keys of ``PROVENANCE``)."""
    from importlib.metadata import version

    return {
        "fibrerun_version": __version__,
        "model_version": MODEL_VERSION,
        "fibrerun_commit": git_commit(),
        **{f"{name}_version": version(name) for name in LIBRARIES},
        "python_version": sys.version.split()[0],
        "platform": platform.platform(),
        "host": socket.gethostname(),
    }
