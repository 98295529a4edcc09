"""The one place that fixes Numba's options for every fibrerun kernel.

``kernel`` is ``numba.njit`` (nopython) with (``inlined_kernel`` the same, inlined into its
callers):

- ``cache=True``: compiled machine code is kept on disk between runs;
- ``nogil=True``: a kernel releases the GIL, so threads can overlap;
- ``error_model="numpy"``: a division by zero gives inf/nan instead of raising, which
  drops the zero-divisor branch that otherwise blocks vectorisation (the stability
  guards catch non-finite values instead);
- no ``fastmath``: the physics keeps IEEE semantics, so a scene gives the same numbers
  bit for bit, and NaN checks work.

Numba keys a cached function on the timestamp of its own source file only, so an edit in
a kernel that another kernel inlines would leave a stale cache behind. fibrerun therefore
keeps its cache in a folder named by a hash of all kernel sources (unless the user chose a
folder with ``NUMBA_CACHE_DIR``).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numba
from numba import njit

JIT_OPTIONS = {"cache": True, "nogil": True, "error_model": "numpy", "fastmath": False}


def _kernel_source_hash() -> str:
    here = Path(__file__).parent
    digest = hashlib.sha256()
    for path in [Path(__file__), *sorted((here / "kernels").glob("*.py"))]:
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


KERNEL_SOURCE_HASH = _kernel_source_hash()

if not os.environ.get("NUMBA_CACHE_DIR"):
    _cache_root = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    numba.config.CACHE_DIR = str(_cache_root / "fibrerun" / "numba" / KERNEL_SOURCE_HASH)


def kernel(fn):
    """Compile ``fn`` as a fibrerun kernel (nopython, cached, numpy error model)."""
    return njit(**JIT_OPTIONS)(fn)


def inlined_kernel(fn):
    """A kernel that the hot loops call every step: Numba inlines it into its caller.

    A compiled call unpacks every array argument (a few ns each), so a step made of calls
    with twenty arrays each spent most of its time in calls; inlined, the caller's loop
    sees the kernel's loops. Still callable on its own, like any kernel."""
    return njit(inline="always", **JIT_OPTIONS)(fn)

