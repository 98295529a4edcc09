"""Thesis scheme: time per step of one fibre and per element-step of a batch of fibres, for
N = 10 and 60, with and without the angular correction, against the Fortran reconstruction
of the listing (gfortran -O3 -march=native), measured side by side in one run.

One fibre: fibrerun's ``run_scene`` against the listing, ns per step (issue target: ratio
at most 0.5). A batch: ``run_scenes`` of ``--lanes`` fibres of the same N and dt (k_el
differing by 1 % each, as a sweep would; 16 run as two blocks of 8 in the block kernel), ns
per element-step against the listing's ns per element-step of one fibre (target: at most
0.25), all on one core.

Compile time is measured apart: cold (a fresh Numba cache, in a subprocess). Run times
exclude it. Repeats are interleaved (ours, baseline, ours, ...) and medians are reported.

    python benchmarks/bench_kernels.py [--repeats 3] [--element-steps 3e7] [--lanes 16]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LISTING_SOURCE = ROOT.parent / "shared" / "baselines" / "wherrett-listing" / "fibre.f90"

CASES = [  # (label, N, k_el, dt, angular correction)
    ("N=10", 10, 1e4, 1e-5, False),
    ("N=10 +corr", 10, 1e4, 1e-5, True),
    ("N=60", 60, 2e6, 2e-6, False),
    ("N=60 +corr", 60, 2e6, 2e-6, True),
]


def scene(n, k_el, dt, corr, t_end):
    effects = ["drag", "inertia", "stretching", "bending", "no_slip"] + (["angular_correction"] if corr else [])
    return {
        "fibre": {"elements": n, "k_el": k_el, "Re_p": 0.15},
        "effects": effects,
        "integrator": {"dt": dt},
        "stop": {"t_end": t_end},
    }


def ours(n, k_el, dt, corr, steps):
    from fibrerun import load_scene, run_scene

    s = run_scene(load_scene(scene(n, k_el, dt, corr, steps * dt))).summary
    return 1e9 * s["wall_s"] / s["steps"]


def ours_batched(n, k_el, dt, corr, steps, lanes):
    """ns per element-step of ``lanes`` fibres advanced together."""
    from fibrerun import load_scene
    from fibrerun.simulation import lane_blocks, run_scenes

    out = run_scenes([load_scene(scene(n, k_el * (1 - 0.01 * b), dt, corr, steps * dt)) for b in range(lanes)])
    assert sorted(r.summary["lanes"] for r in out) == sorted(size for size in lane_blocks(lanes) for _ in range(size))
    return 1e9 * sum(r.summary["wall_s"] for r in out) / sum(r.summary["element_steps"] for r in out)


def cold_compile_s(n, k_el, dt, corr):
    """compile_s of a one-step run in a fresh process with an empty Numba cache."""
    code = (
        "import json,sys; from fibrerun import load_scene, run_scene; "
        f"print(json.dumps(run_scene(load_scene({scene(n, k_el, dt, corr, dt)!r})).summary['compile_s']))"
    )
    with tempfile.TemporaryDirectory() as cache:
        out = subprocess.run(
            [sys.executable, "-c", code],
            env={**os.environ, "NUMBA_CACHE_DIR": cache},
            capture_output=True,
            text=True,
            check=True,
        )
    return json.loads(out.stdout)


def build_listing() -> Path | None:
    compiler = shutil.which("gfortran")
    if compiler is None or not LISTING_SOURCE.exists():
        return None
    exe = Path(tempfile.mkdtemp()) / "fibre_O3"
    subprocess.run([compiler, "-O3", "-march=native", "-o", str(exe), str(LISTING_SOURCE)], check=True)
    return exe


def listing(exe, n, k_el, dt, corr, steps):
    out = subprocess.run(
        [
            str(exe),
            f"n={n}",
            f"kel={k_el}",
            "ao=1e-5",
            "G=1000",
            "rhofw=1500",
            f"delta={dt}",
            f"steps={steps}",
            f"corr={int(corr)}",
            "thomas=full",
            "amprho=wall",
        ],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    return float(re.search(r"ns_per_step_wall=\s*([0-9.]+)", out).group(1))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--element-steps", type=float, default=3e7, help="work per timed run")
    parser.add_argument("--lanes", type=int, default=16, help="fibres in the batched runs")
    args = parser.parse_args()
    from fibrerun.kernels.layout import LANE_BLOCK

    exe = build_listing()
    print(
        f"# {os.uname().nodename}: {os.cpu_count()} cores; baseline: "
        + (f"gfortran -O3 -march=native {LISTING_SOURCE.name}" if exe else "not available (no gfortran or ../shared)")
    )
    header = (
        f"{'case':<12} {'cold compile s':>14} {'ns/step':>9} {'listing ns/step':>15} {'ratio':>6} "
        f"{'batched ns/elem-step':>20} {'listing ns/elem-step':>20} {'ratio':>6}"
    )
    print(header)
    print("-" * len(header))
    for label, n, k_el, dt, corr in CASES:
        steps = int(args.element_steps / n)
        compile_s = cold_compile_s(n, k_el, dt, corr)
        ours(n, k_el, dt, corr, 1000)  # warm the caches
        ours_batched(n, k_el, dt, corr, 100, args.lanes)
        mine, batched, theirs = [], [], []
        for _ in range(args.repeats):
            mine.append(ours(n, k_el, dt, corr, steps))
            batched.append(ours_batched(n, k_el, dt, corr, steps // args.lanes, args.lanes))
            if exe:
                theirs.append(listing(exe, n, k_el, dt, corr, steps))
        m, bt = statistics.median(mine), statistics.median(batched)
        t = statistics.median(theirs) if theirs else float("nan")
        print(
            f"{label:<12} {compile_s:>14.2f} {m:>9.1f} {t:>15.1f} {m / t:>6.2f} {bt:>20.2f} {t / n:>20.2f} "
            f"{bt / (t / n):>6.2f}"
        )
    print(
        f"ratios: fibrerun / listing (lower is faster), medians of {args.repeats}; batched = {args.lanes} fibres "
        f"in blocks of {LANE_BLOCK} (fibrerun.simulation.lane_blocks), per element-step, on one core"
    )


if __name__ == "__main__":
    main()
