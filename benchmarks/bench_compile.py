"""What a kernel costs to compile, apart from what it costs to run (issue 31).

Each variant is compiled in a fresh process with an empty Numba cache, twice over: alone (cold:
the process also compiles Numba's own helpers, as the first kernel of a run does), and after a
different kernel of the same family (marginal: what each further combination costs, as in a
sweep or the test suite). Seconds of wall time, and the part LLVM took (Numba's timers).

    python benchmarks/bench_compile.py                      # this checkout
    python benchmarks/bench_compile.py --repeat 3 --against ../old-checkout

``--against`` times another checkout of fibrerun (its root, put first on PYTHONPATH) beside this
one, each measurement of one alternating with the other's, and prints the ratio of the smallest
of each (this VM's speed drifts by a third over minutes: only interleaved ratios compare).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile

EFFECTS = ["drag", "inertia", "stretching", "bending", "no_slip"]
OVERDAMPED_INEXTENSIBLE = ["drag", "inextensible", "bending", "no_slip"]


def scene(scheme: str, effects=EFFECTS, space: str = "plane", **integrator) -> dict:
    return {
        "fibre": {"elements": 10, "k_el": 300.0, "Re_p": 0.15},
        "start": {"tilt_deg": 20.0},
        "space": space,
        "effects": list(effects),
        "integrator": {"scheme": scheme, **({"dt": 0.01} if "adaptive" not in integrator else {}), **integrator},
        "stop": {"t_end": 1.0},
    }


VARIANTS = {
    "li-euler": (scene("li-euler"), scene("li-bdf2")),
    "li-bdf2": (scene("li-bdf2"), scene("li-euler")),
    "li-bdf2 overdamped inextensible": (scene("li-bdf2", OVERDAMPED_INEXTENSIBLE), scene("li-bdf2")),
    "li-euler adaptive": (scene("li-euler", adaptive={"tol": 1e-4}), scene("li-euler")),
    "li-bdf2 3-D": (scene("li-bdf2", space="3d"), scene("li-euler", space="3d")),
    "thesis": ({**scene("thesis"), "integrator": {"scheme": "thesis", "dt": 1e-4}}, scene("li-bdf2")),
}
"""Each timed variant, and the kernel compiled before it for the marginal time."""

CHILD = """
import json, sys, time
from fibrerun import load_scene
from fibrerun.simulation import Stepper
timed, before = json.loads(sys.argv[1]), json.loads(sys.argv[2])
if before is not None:
    Stepper(load_scene(before))
tic = time.perf_counter()
kernel = Stepper(load_scene(timed)).kernel
wall = time.perf_counter() - tic
timers = kernel.get_metadata(kernel.signatures[0]).get("timers", {})
print(json.dumps({"wall": wall, "llvm": timers.get("llvm_lock", float("nan"))}))
"""


def measure(timed: dict, before: dict | None, root: str | None = None) -> dict:
    """One compile of ``timed`` (after ``before``) in a fresh process and cache, with the
    fibrerun of ``root`` (None: this one)."""
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache}
        if root is not None:
            env["PYTHONPATH"] = os.pathsep.join([root, *filter(None, [os.environ.get("PYTHONPATH")])])
        args = [sys.executable, "-c", CHILD, json.dumps(timed), json.dumps(before)]
        # in the cache folder, outside any checkout: ``python -c`` puts its working directory first on sys.path
        done = subprocess.run(args, env=env, capture_output=True, text=True, check=True, cwd=cache)
    return json.loads(done.stdout.splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="measurements of each, the smallest kept")
    parser.add_argument("--against", metavar="ROOT", help="another checkout, timed alternately with this one")
    args = parser.parse_args()
    roots = [None] if args.against is None else [args.against, None]
    print(f"# {os.uname().nodename}, {os.cpu_count()} cores; seconds to compile one kernel (LLVM's share)")
    if args.against:
        print(f"# each pair: {args.against} / this checkout, the smallest of {args.repeat} alternating measurements")
    print(f"{'variant':<34} {'cold s':>14} {'(llvm)':>7} {'marginal s':>14} {'(llvm)':>7}")
    for name, (timed, before) in VARIANTS.items():
        cells = []
        for after in (None, before):
            runs: dict = {root: [] for root in roots}
            for _ in range(args.repeat):
                for root in roots:
                    runs[root].append(measure(timed, after, root))
            best = [min(runs[root], key=lambda m: m["wall"]) for root in roots]
            wall = " / ".join(f"{b['wall']:.2f}" for b in best)
            llvm = " / ".join(f"{b['llvm']:.2f}" for b in best)
            cells.append(
                f"{wall:>14} {llvm:>7}"
                if len(best) == 1
                else f"{wall:>14} {llvm:>11}  x{best[1]['wall'] / best[0]['wall']:.2f}"
            )
        print(f"{name:<34} {cells[0]} {cells[1]}")


if __name__ == "__main__":
    main()
