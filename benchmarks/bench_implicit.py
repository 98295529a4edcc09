"""The implicit step's cost per step (issue 31), this checkout against another, side by side.

li-bdf2 in the plane and in 3-D, overdamped with inextensible bonds (what most sweeps run) and
with inertia and springs (Trial 3(a)'s model), from upright to one full turn; and a block of 8
planar fibres against the same 8 run alone. Each case runs in a fresh process per checkout (its
kernels compiled, or loaded from the cache, before the timed runs; best of ``--repeat`` runs),
the two checkouts alternating, so the VM's drift hits both alike. Printed: microseconds a step
for each, their ratio, and the relative difference of the period TG (or, for the blocks, whether
every fibre's numbers are its lone run's).

    python benchmarks/bench_implicit.py --against ../old-checkout [--repeat 5]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile

OVERDAMPED = ["drag", "bending", "no_slip", "inextensible"]
INERTIAL = ["drag", "inertia", "stretching", "bending", "no_slip"]


def scene(elements: int, effects: list[str], space: str = "plane", dt: float = 0.01, k_el: float = 2e6) -> dict:
    return {
        "fibre": {"elements": elements, "k_el": k_el, "Re_p": 0.15},
        "space": space,
        "effects": effects,
        "start": "upward",
        "integrator": {"scheme": "li-bdf2", "dt": dt},
        "stop": {"angle_deg": 360.0},
    }


CASES = {
    "plane, overdamped, N = 20": scene(20, OVERDAMPED),
    "plane, overdamped, N = 60": scene(60, OVERDAMPED),
    "plane, inertia, N = 60": scene(60, INERTIAL, dt=0.005),
    "3-D, overdamped, N = 20": scene(20, OVERDAMPED, "3d"),
    "3-D, overdamped, N = 60": scene(60, OVERDAMPED, "3d"),
    "3-D, inertia, N = 20": scene(20, INERTIAL, "3d", dt=0.005),
}
BLOCKS = {f"block of 8 / 8 alone, N = {n}": n for n in (20, 60)}

CHILD = """
import json, sys, time
from fibrerun import load_scene, run_scene
from fibrerun.simulation.driver import run_scenes
kind, spec, repeat = sys.argv[1], json.loads(sys.argv[2]), int(sys.argv[3])
if kind == "one":
    resolved = load_scene(spec)
    run_scene(resolved)
    runs = [run_scene(resolved).summary for _ in range(repeat)]
    print(json.dumps({"us": min(r["wall_s"] / r["steps"] for r in runs) * 1e6, "TG": runs[0]["TG"]}))
else:
    effects = ["drag", "bending", "no_slip", "inextensible"]
    scenes = [
        load_scene({"fibre": {"elements": spec, "k_el": 1e4 * (1 + i), "Re_p": 0.15}, "effects": effects,
                    "start": "upward", "integrator": {"scheme": "li-bdf2", "dt": 0.01}, "stop": {"t_end": 60.0}})
        for i in range(8)
    ]
    run_scenes(scenes), run_scene(scenes[0])
    block = alone = float("inf")
    for _ in range(repeat):
        tic = time.perf_counter(); together = run_scenes(scenes); block = min(block, time.perf_counter() - tic)
        tic = time.perf_counter(); lone = [run_scene(s) for s in scenes]; alone = min(alone, time.perf_counter() - tic)
    keys = ("t90", "t180", "deflection_final", "max_deflection")
    same = all(a.summary[k] == b.summary[k] for a, b in zip(together, lone) for k in keys)
    steps = sum(r.summary["steps"] for r in lone)
    print(json.dumps({"us": block / steps * 1e6, "ratio": block / alone, "same": same}))
"""


def measure(kind: str, spec, repeat: int, root: str | None) -> dict:
    env = dict(os.environ)
    if root is not None:
        env["PYTHONPATH"] = os.pathsep.join([root, *filter(None, [os.environ.get("PYTHONPATH")])])
    args = [sys.executable, "-c", CHILD, kind, json.dumps(spec), str(repeat)]
    # run outside any checkout: ``python -c`` puts its working directory first on sys.path
    done = subprocess.run(args, env=env, capture_output=True, text=True, check=True, cwd=tempfile.gettempdir())
    return json.loads(done.stdout.splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", metavar="ROOT", help="another checkout, timed alternately with this one")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs of each, the fastest kept")
    args = parser.parse_args()
    roots = [None] if args.against is None else [args.against, None]
    print(f"# {os.uname().nodename}, {os.cpu_count()} cores; li-bdf2, us a step (best of {args.repeat})")
    if args.against:
        print(f"# each pair: {args.against} / this checkout, measured alternately")
    for name, spec in CASES.items():
        old, new = (measure("one", spec, args.repeat, root) for root in roots) if args.against else (None, None)
        if old is None:
            new = measure("one", spec, args.repeat, None)
            print(f"{name:<30} {new['us']:9.2f} us   TG {new['TG']:.6f}")
            continue
        difference = abs(new["TG"] / old["TG"] - 1.0)
        print(
            f"{name:<30} {old['us']:9.2f} / {new['us']:7.2f} us  x{new['us'] / old['us']:.2f}   TG {new['TG']:.6f}, "
            f"relative difference {difference:.1e}"
        )
    for name, n in BLOCKS.items():
        cells = [measure("block", n, args.repeat, root) for root in roots]
        text = " / ".join(f"{c['ratio']:.2f}" for c in cells)
        same = all(c["same"] for c in cells)
        speed = f"  a fibre-step {cells[-1]['us']:.2f} us" + (
            f" (x{cells[1]['us'] / cells[0]['us']:.2f})" if len(cells) == 2 else ""
        )
        print(f"{name:<30} {text:>17}{speed}   every fibre its lone run's numbers: {same}")


if __name__ == "__main__":
    main()
