"""What hydrodynamic interaction costs (issue 15): free-draining against RPY, side by side, in one run.

1. Cost per step, N = 10 ... 200: the same stiff inextensible fibre in simple shear on li-bdf2,
   overdamped, free-draining and with ``hydrodynamic_interaction``, in the plane (and in 3-D up
   to N = 60). Each kernel is compiled (or loaded) before its timed run and the compile time is
   printed apart; best of three timed chunks of steps, interleaved free / RPY, so that the VM's
   drift hits both alike. The dense solve is O(N^3) a step against the block-tridiagonal O(N).
2. The stresslet level against the force-torque level (issue 29), the same fibre with
   ``hydrodynamic_interaction: {level: fts}`` and ``{level: ft}``, interleaved: time per step
   and the ratio, N = 10 ... 200 in the plane, and 3-D to N = 60.
3. Time to a converged Trial 3(a) with interaction (N = 60, k_el = 2e6, Re_p = 0.15, one turn,
   li-bdf2 in the plane): TG at dt = 0.05, 0.02, 0.01 with each run's wall time, against the
   free-draining run at the same dt.

    python benchmarks/bench_interaction.py [--stresslets]   (only part 2)
"""

from __future__ import annotations

import sys
import time

from fibrerun import load_scene, run_scene
from fibrerun.simulation.driver import Stepper

STIFF = ["drag", "inextensible", "bending", "no_slip"]
INTERACTION = "hydrodynamic_interaction"


def stepper(n: int, space: str, interaction: bool, level: str | None = None) -> tuple[Stepper, float]:
    scene = {
        "fibre": {"elements": n, "k_el": 1e5 * (n / 10) ** 4, "Re_p": 0.1},  # the same B at every N
        "space": space,
        "start": {"tilt_deg": 10.0},
        "effects": STIFF + ([INTERACTION] if interaction else []),
        "integrator": {"scheme": "li-bdf2", "dt": 0.01},
        "stop": {"t_end": 1e4},
    }
    if level is not None:
        scene[INTERACTION] = {"level": level}
    tic = time.perf_counter()
    s = Stepper(load_scene(scene))
    return s, time.perf_counter() - tic


def cost_per_step() -> None:
    print("1. li-bdf2, overdamped, inextensible: time per step")
    print(f"{'space':6s} {'N':>4s} {'free us':>9s} {'RPY us':>10s} {'ratio':>7s}   compile free / RPY (s)")
    for space, sizes in (("plane", (10, 20, 40, 60, 100, 140, 200)), ("3d", (10, 20, 40, 60))):
        for n in sizes:
            (free, c_free), (rpy, c_rpy) = stepper(n, space, False), stepper(n, space, True)
            steps = {"free": 2000, "rpy": max(3, int(2e5 / n**2))}
            best = {"free": float("inf"), "rpy": float("inf")}
            for _ in range(3):
                for name, s in (("free", free), ("rpy", rpy)):
                    tic = time.perf_counter()
                    s.advance(steps[name])
                    best[name] = min(best[name], (time.perf_counter() - tic) / steps[name] * 1e6)
            assert not (free.lanes.status.any() or rpy.lanes.status.any()), "a timed run stopped"
            print(
                f"{space:6s} {n:4d} {best['free']:9.2f} {best['rpy']:10.1f} {best['rpy'] / best['free']:7.0f}"
                f"   {c_free:.2f} / {c_rpy:.2f}"
            )


def stresslet_cost() -> None:
    print("\n2. li-bdf2 with interaction: the stresslet level against the force-torque level, time per step")
    print(f"{'space':6s} {'N':>4s} {'ft us':>10s} {'fts us':>10s} {'ratio':>7s}   compile ft / fts (s)")
    for space, sizes in (("plane", (10, 20, 40, 60, 100, 140, 200)), ("3d", (10, 20, 40, 60))):
        for n in sizes:
            (ft, c_ft), (fts, c_fts) = stepper(n, space, True, "ft"), stepper(n, space, True, "fts")
            steps = max(3, int(2e5 / n**2))
            best = {"ft": float("inf"), "fts": float("inf")}
            for _ in range(3):
                for name, s in (("ft", ft), ("fts", fts)):
                    tic = time.perf_counter()
                    s.advance(steps)
                    best[name] = min(best[name], (time.perf_counter() - tic) / steps * 1e6)
            assert not (ft.lanes.status.any() or fts.lanes.status.any()), "a timed run stopped"
            print(
                f"{space:6s} {n:4d} {best['ft']:10.1f} {best['fts']:10.1f} {best['fts'] / best['ft']:7.2f}"
                f"   {c_ft:.2f} / {c_fts:.2f}"
            )


def trial_3a() -> None:
    print("\n3. Trial 3(a) (N = 60, k_el = 2e6, Re_p = 0.15), li-bdf2 in the plane: TG and wall time")
    print(f"{'dt':>6s} {'TG free':>10s} {'wall s':>7s} {'TG RPY':>10s} {'wall s':>7s}")
    for dt in (0.05, 0.02, 0.01):
        row = []
        for interaction in (False, True):
            effects = ["drag", "inertia", "stretching", "bending", "no_slip"] + ([INTERACTION] if interaction else [])
            scene = {
                "fibre": {"elements": 60, "k_el": 2e6, "Re_p": 0.15},
                "start": "upward",
                "effects": effects,
                "integrator": {"scheme": "li-bdf2", "dt": dt},
                "stop": {"angle_deg": 360.0},
            }
            s = run_scene(load_scene(scene)).summary
            row += [s["TG"], s["wall_s"]]
        print(f"{dt:6.2f} {row[0]:10.4f} {row[1]:7.2f} {row[2]:10.4f} {row[3]:7.2f}")


def main() -> None:
    if "--stresslets" in sys.argv:
        stresslet_cost()
        return
    cost_per_step()
    stresslet_cost()
    trial_3a()


if __name__ == "__main__":
    main()
