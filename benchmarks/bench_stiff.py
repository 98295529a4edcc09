"""Trial 3(a), k_el = 2e6: the thesis scheme at its own dt against the linearly implicit
schemes, measured side by side in one run.

The converged TG is li-bdf2 at dt = 0.00125 and 0.0025 extrapolated (second order).
Compile time is excluded (each kernel is compiled, or loaded, before its timed run).

    python benchmarks/bench_stiff.py [--skip-thesis]
"""

from __future__ import annotations

import argparse
import os

from fibrerun import load_scene, run_scene


def trial_3a(scheme: str, dt: float) -> dict:
    return run_scene(
        load_scene(
            {
                "fibre": {"elements": 60, "k_el": 2.0e6, "Re_p": 0.15},
                "integrator": {"scheme": scheme, "dt": dt},
                "stop": {"angle_deg": 360.0},
            }
        )
    ).summary


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skip-thesis", action="store_true", help="skip the 150 s thesis-scheme run")
    args = parser.parse_args()
    fine, coarse = trial_3a("li-bdf2", 0.00125), trial_3a("li-bdf2", 0.0025)
    converged = fine["TG"] + (fine["TG"] - coarse["TG"]) / 3.0
    print(
        f"# {os.uname().nodename}, {os.cpu_count()} cores; Trial 3(a), converged TG = {converged:.5f} "
        f"(li-bdf2 Richardson, uncertainty {abs(fine['TG'] - coarse['TG']) / 3:.1e})"
    )
    runs = [("li-bdf2", 0.02), ("li-euler", 0.02), ("li-bdf2", 0.01)]
    if not args.skip_thesis:
        runs.append(("thesis", 2.0e-6))
    print(f"{'scheme':<9} {'dt':>8} {'steps':>11} {'wall s':>8} {'TG':>11} {'rel. error':>10}")
    results = {}
    for scheme, dt in runs:
        s = trial_3a(scheme, dt)
        results[(scheme, dt)] = s
        print(
            f"{scheme:<9} {dt:>8.1e} {s['steps']:>11d} {s['wall_s']:>8.2f} {s['TG']:>11.5f} "
            f"{abs(s['TG'] / converged - 1):>10.1e}"
        )
    if not args.skip_thesis:
        ratio = results[("thesis", 2.0e-6)]["wall_s"] / results[("li-bdf2", 0.02)]["wall_s"]
        print(
            f"li-bdf2 at dt = 0.02 takes 1/{ratio:.0f} of the thesis scheme's time, at "
            f"{abs(results[('li-bdf2', 0.02)]['TG'] / converged - 1):.1e} against "
            f"{abs(results[('thesis', 2.0e-6)]['TG'] / converged - 1):.1e} relative error"
        )


if __name__ == "__main__":
    main()
