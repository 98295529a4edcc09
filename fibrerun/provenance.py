"""Where a result came from: fibrerun version and git commit, library versions, host."""

from __future__ import annotations

import functools
import platform
import socket
import subprocess
import sys
from pathlib import Path

from fibrerun import MODEL_VERSION, __version__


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
            capture_output=True, text=True, check=True, timeout=10,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return commit + ("-dirty" if dirty else "")


@functools.cache
def provenance() -> dict[str, str]:
    """Versions and host to stamp on every result row."""
    import numba
    import numpy

    return {
        "fibrerun_version": __version__,
        "model_version": MODEL_VERSION,
        "fibrerun_commit": git_commit(),
        "numba_version": numba.__version__,
        "numpy_version": numpy.__version__,
        "python_version": sys.version.split()[0],
        "platform": platform.platform(),
        "host": socket.gethostname(),
    }
