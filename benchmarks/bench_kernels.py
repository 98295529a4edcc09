"""Thesis scheme: ns per element-step for N = 10 and 60, with and without the angular
correction, against the Fortran reconstruction of the listing, measured side by side.

Compile time is measured apart: cold (a fresh Numba cache, in a subprocess) and warm
(loading the on-disk cache). Run times exclude both. Repeats are interleaved
(ours, baseline, ours, ...) and medians are reported.

    python benchmarks/bench_kernels.py [--repeats 3] [--element-steps 3e7]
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
    return {"fibre": {"elements": n, "k_el": k_el, "Re_p": 0.15}, "effects": effects,
            "integrator": {"dt": dt}, "stop": {"t_end": t_end}}


def ours(n, k_el, dt, corr, steps):
    from fibrerun import load_scene, run_scene

    s = run_scene(load_scene(scene(n, k_el, dt, corr, steps * dt))).summary
    return 1e9 * s["wall_s"] / s["steps"]


def cold_compile_s(n, k_el, dt, corr):
    """compile_s of a one-step run in a fresh process with an empty Numba cache."""
    code = ("import json,sys; from fibrerun import load_scene, run_scene; "
            f"print(json.dumps(run_scene(load_scene({scene(n, k_el, dt, corr, dt)!r})).summary['compile_s']))")
    with tempfile.TemporaryDirectory() as cache:
        out = subprocess.run([sys.executable, "-c", code], env={**os.environ, "NUMBA_CACHE_DIR": cache},
                             capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def build_listing() -> Path | None:
    compiler = shutil.which("gfortran")
    if compiler is None or not LISTING_SOURCE.exists():
        return None
    exe = Path(tempfile.mkdtemp()) / "fibre_O3"
    subprocess.run([compiler, "-O3", "-march=native", "-o", str(exe), str(LISTING_SOURCE)], check=True)
    return exe


def listing(exe, n, k_el, dt, corr, steps):
    out = subprocess.run([str(exe), f"n={n}", f"kel={k_el}", "ao=1e-5", "G=1000", "rhofw=1500", f"delta={dt}",
                          f"steps={steps}", f"corr={int(corr)}", "thomas=full", "amprho=wall"],
                         capture_output=True, text=True, check=True).stdout
    return float(re.search(r"ns_per_step_wall=\s*([0-9.]+)", out).group(1))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--element-steps", type=float, default=3e7, help="work per timed run")
    args = parser.parse_args()
    exe = build_listing()
    print(f"# {os.uname().nodename}: {os.cpu_count()} cores; baseline: "
          + (f"gfortran -O3 -march=native {LISTING_SOURCE.name}" if exe else "not available (no gfortran or ../shared)"))
    header = f"{'case':<12} {'cold compile s':>14} {'ns/step':>9} {'ns/elem-step':>12} {'listing ns/step':>15} {'ratio':>7}"
    print(header)
    print("-" * len(header))
    for label, n, k_el, dt, corr in CASES:
        steps = int(args.element_steps / n)
        compile_s = cold_compile_s(n, k_el, dt, corr)
        ours(n, k_el, dt, corr, 1000)  # warm the cache and the caches
        mine, theirs = [], []
        for _ in range(args.repeats):
            mine.append(ours(n, k_el, dt, corr, steps))
            if exe:
                theirs.append(listing(exe, n, k_el, dt, corr, steps))
        m = statistics.median(mine)
        t = statistics.median(theirs) if theirs else float("nan")
        print(f"{label:<12} {compile_s:>14.2f} {m:>9.1f} {m / n:>12.2f} {t:>15.1f} {m / t:>7.2f}")
    print("ratio = fibrerun time per step / listing time per step (lower is faster), medians of", args.repeats)


if __name__ == "__main__":
    main()
