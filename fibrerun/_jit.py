"""The one place that fixes Numba's options for every fibrerun kernel.

``kernel`` is ``numba.njit`` (nopython) with (``inlined_kernel`` the same, inlined into its
callers):

- ``cache=True``: compiled machine code is kept on disk between runs;
- ``nogil=True``: a kernel releases the GIL, so threads can overlap;
- ``error_model="numpy"``: a division by zero gives inf/nan instead of raising, which
  drops the zero-divisor branch that otherwise blocks vectorisation (the stability
  guards catch non-finite values instead);
- no ``fastmath``: the physics keeps IEEE semantics, so a scene gives the same numbers
  bit for bit, and NaN checks work. One exception, ``fused_kernel``: fused multiply-adds
  only, where a test shows them harmless.

Numba keys a cached function on the timestamp of its own source file only, so an edit in
a kernel that another kernel inlines would leave a stale cache behind. fibrerun therefore
keeps its cache in a folder named by a hash of all kernel sources (unless the user chose a
folder with ``NUMBA_CACHE_DIR``).

A kernel built by a factory (``make_implicit_advance`` and the like) is a closure; Numba
keys its cache entry on the pickled closure cells as well. A cell holding another kernel
pickles that kernel's identity, a random UUID per process, so such a kernel never hit the
cache and compiled again in every process (12 s for li-bdf2). Each fibrerun kernel therefore
gets an identity derived from what defines it (``_identity``).

The closures of one factory would share one cache index (Numba names it by the function's
qualified name and line). Numba updates an index by reading it, adding its entry under the
first free data-file number and writing it back, without a lock between processes: two
processes compiling two variants at once (pytest-xdist workers; li-bdf2 in 3-D with and
without contacts) both took data file 1, and each later loaded the other's machine code.
Each closure's qualified name therefore carries its identity, so each variant has its own
index and data files.

The integrators' advance kernels are compiled inside ``hot_loop_vectorisation()``, which
fixes LLVM's loop-vectoriser width (see there).
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import sys
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path

import llvmlite.binding as llvm
import numba
from numba import njit
from numba.core.serialize import dumps

JIT_OPTIONS = {"cache": True, "nogil": True, "error_model": "numpy", "fastmath": False}

# Doubles per vector in the hot loops: 4, one 256-bit register (LLVM's preferred width on x86).
HOT_LOOP_VECTOR_WIDTH = 4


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
    _cache_dir = _cache_root / "fibrerun" / "numba" / KERNEL_SOURCE_HASH
    numba.config.CACHE_DIR = str(_cache_dir)  # type: ignore[attr-defined]  # numba.config's attributes are set at import


def _identity(fn) -> str:
    """A dispatcher identity that is the same in every process for the same kernel: a hash of
    the kernel sources, the function's qualified name and its closure cells (kernels among
    them pickle as their own, already fixed, identities)."""
    digest = hashlib.sha256(f"{KERNEL_SOURCE_HASH}:{fn.__module__}.{fn.__qualname__}".encode())
    if fn.__closure__:
        digest.update(dumps(tuple(cell.cell_contents for cell in fn.__closure__)))
    return digest.hexdigest()


def _jit(fn, **options):
    """``njit(**options)(fn)`` with the identity ``_identity`` and, for a closure, a cache
    file of its own: its qualified name gains the identity before Numba names the file."""
    identity = _identity(fn)
    if fn.__closure__:
        fn.__qualname__ = f"{fn.__qualname__}_{identity[:16]}"
    dispatcher = njit(**options)(fn)
    dispatcher._set_uuid(identity)
    return dispatcher


def kernel(fn):
    """Compile ``fn`` as a fibrerun kernel (nopython, cached, numpy error model)."""
    return _jit(fn, **JIT_OPTIONS)


def parallel_kernel(fn):
    """A kernel whose ``numba.prange`` loops run on Numba's threads (``parallel=True``). Each
    such loop writes only its own iteration's entries, so its numbers are the same for any
    thread count."""
    return _jit(fn, parallel=True, **JIT_OPTIONS)


FUSED_OPTIONS = {**JIT_OPTIONS, "fastmath": {"contract"}}
"""``JIT_OPTIONS`` with LLVM's ``contract`` flag, and no other of fastmath's: ``a * b + c`` may
compile to one fused multiply-add, rounded once instead of twice."""


def fused_kernel(fn):
    """A kernel whose products and sums may fuse (``FUSED_OPTIONS``). Its numbers differ from
    the unfused kernel's in the last bits, and are the same from run to run on one machine
    (x86-64 CPUs have had FMA since 2013). IEEE semantics otherwise: no reassociation, NaN
    and inf kept. Used where a test shows it harmless (the 3-D thesis step)."""
    return _jit(fn, **FUSED_OPTIONS)


def inlined_kernel(fn):
    """A kernel that the hot loops call every step: Numba inlines it into its caller.

    A compiled call unpacks every array argument (a few ns each), so a step made of calls
    with twenty arrays each spent most of its time in calls; inlined, the caller's loop
    sees the kernel's loops. Still callable on its own, like any kernel."""
    return _jit(fn, inline="always", **JIT_OPTIONS)


MEMORY_CHECKS = 1024
"""The most runtime overlap checks LLVM may put in front of a vectorised loop."""

# LLVM's own limit on the copies a loop of known trip count is fully unrolled into: none.
_NO_UNROLL_LIMIT = 2**32 - 1

# One compilation at a time changes LLVM's options and file descriptor 2 (threads of one process).
_COMPILING = threading.RLock()


@contextlib.contextmanager
def hot_loop_vectorisation(
    width: int = HOT_LOOP_VECTOR_WIDTH, max_full_unroll: int | None = None, interleave: int | None = None
) -> Iterator[None]:
    """Compile the kernels first called inside this block with LLVM's loop vectoriser fixed
    at ``width`` doubles a vector, and its overlap checks kept at each loop.

    Left to its cost model, LLVM guards each vector loop of a step with a runtime check that
    its arrays do not overlap (they are views of one state array) and takes the vector path
    only above about 20 iterations, so a 10-element fibre ran every loop scalar; a fixed
    width drops that threshold (thesis step at N = 10: 156 -> 112 ns; at N = 60: 561 -> 500).
    LLVM also hoists those checks out of an enclosing loop, widened to all its iterations:
    for the tridiagonal sweep that walks up the rows of a batch the widened ranges always
    overlap, and that half of the solve ran scalar (``-hoist-runtime-checks=false``).
    ``max_full_unroll`` caps the copies LLVM fully unrolls a loop of known trip count into:
    a block kernel's loops across its 8 fibres were unrolled into scalar code before the
    vectoriser saw them (``LANE_BLOCK - 1`` keeps them loops, one vector each). A loop that
    reads and writes many rows (the 3-D chain's: 20 to 30 arrays) needs more overlap checks
    than LLVM's default cap of 128 pairs and ran scalar; the cap is raised to
    ``MEMORY_CHECKS`` (3-D thesis step at N = 40: 47 -> 36 ns per element-step).
    ``interleave`` fixes how many vectors an iteration of a vectorised loop takes: LLVM's
    choice of 4 leaves a loop of 20 elements one vector iteration and a scalar rest.
    Element-wise IEEE arithmetic gives the same bits in vector and scalar form (tested). A
    forced width also lets LLVM reorder a loop's floating-point sum (it takes the width as a
    hint that permits it): such a sum is added in partial sums, the same bits from run to run
    but not a scalar loop's (the block-tridiagonal solve is written without such sums, so that
    its lanes and its lone solve agree bit for bit). The options are global to LLVM, so they are set only while compiling
    and restored after. With a fixed width LLVM reports every loop it cannot vectorise
    ("remark: ... loop not vectorized", on stderr): those lines are dropped, anything else
    written to stderr meanwhile is passed on.
    """
    with _COMPILING:
        sys.stderr.flush()
        try:
            saved = os.dup(2)
        except OSError:  # no stderr to filter
            saved = None
        with tempfile.TemporaryFile() as captured:
            if saved is not None:
                os.dup2(captured.fileno(), 2)
            llvm.set_option("fibrerun", f"-force-vector-width={width}")
            llvm.set_option("fibrerun", "-hoist-runtime-checks=false")
            llvm.set_option("fibrerun", f"-vectorize-memory-check-threshold={MEMORY_CHECKS}")
            if max_full_unroll is not None:
                llvm.set_option("fibrerun", f"-unroll-full-max-count={max_full_unroll}")
            if interleave is not None:
                llvm.set_option("fibrerun", f"-force-vector-interleave={interleave}")
            try:
                yield
            finally:
                llvm.set_option("fibrerun", "-force-vector-width=0")
                llvm.set_option("fibrerun", "-hoist-runtime-checks=true")
                llvm.set_option("fibrerun", "-vectorize-memory-check-threshold=128")
                llvm.set_option("fibrerun", f"-unroll-full-max-count={_NO_UNROLL_LIMIT}")
                llvm.set_option("fibrerun", "-force-vector-interleave=0")
                if saved is not None:
                    sys.stderr.flush()
                    os.dup2(saved, 2)
                    os.close(saved)
                    captured.seek(0)
                    passed_on = [
                        line
                        for line in captured.read().decode(errors="replace").splitlines(keepends=True)
                        if "loop not vectorized" not in line
                    ]
                    sys.stderr.write("".join(passed_on))
