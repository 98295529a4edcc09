"""What 3-D costs: the planar and the 3-D kernels side by side, per element-step, in one run.

The same scene (a fibre in the x-y plane in simple shear) on the planar kernels and with
``space: 3d``: the thesis scheme and li-bdf2 at several N, and the rigid model. Each kernel is
compiled (or loaded) before its timed run; the compile time is printed apart. Best of five
timed chunks of steps, interleaved plane / 3-D, so that the VM's drift hits both alike.

A second table splits the thesis step in two: the same scenes without ``no_slip``, and the
no-slip condition's share (the difference). Each part's ratio says what that part costs in
3-D; the whole step's ratio lies between them.

    python benchmarks/bench_space.py
"""

from __future__ import annotations

import time

from fibrerun import load_scene
from fibrerun.simulation.driver import Stepper

CHAIN = ["drag", "inertia", "stretching", "bending", "no_slip"]


INTEGRATORS = {
    "thesis scheme": ("chain", {"scheme": "thesis", "dt": 1e-4}, 4000),
    "li-bdf2": ("chain", {"scheme": "li-bdf2", "dt": 0.005}, 400),
    "rigid model (RK4)": ("rigid", {"scheme": "thesis", "dt": 1e-4}, 4000),
}


def stepper(n: int, space: str, kernel: str, effects: list[str] = CHAIN) -> tuple[Stepper, float]:
    motion, integrator, _ = INTEGRATORS[kernel]
    scene = {
        "fibre": {"elements": n, "k_el": 2e4, "Re_p": 0.01},
        "motion": motion,
        "space": space,
        "start": {"tilt_deg": 10.0},
        "effects": effects,
        "integrator": integrator,
        "stop": {"t_end": 1e4},
    }
    tic = time.perf_counter()
    s = Stepper(load_scene(scene))
    return s, time.perf_counter() - tic


def best_times(steppers: dict[str, Stepper], steps: int, n: int) -> dict[str, float]:
    """Best of five chunks of ``steps`` steps, ns per element-step, the steppers interleaved."""
    best = dict.fromkeys(steppers, float("inf"))
    for _ in range(5):
        for name, s in steppers.items():
            tic = time.perf_counter()
            s.advance(steps)
            best[name] = min(best[name], (time.perf_counter() - tic) / steps / n * 1e9)
    return best


def no_slip_share() -> None:
    """The thesis step with and without the no-slip condition, plane and 3-D side by side."""
    rest = [effect for effect in CHAIN if effect != "no_slip"]
    steps = INTEGRATORS["thesis scheme"][2]
    print("\nthesis scheme, ns per element-step (plane / 3-D = ratio)")
    print(f"{'N':>4s} {'whole step':>22s} {'without no_slip':>22s} {'no_slip (difference)':>22s}")
    for n in (20, 40, 80):
        steppers = {
            f"{where} {part}": stepper(n, where, "thesis scheme", effects)[0]
            for where in ("plane", "3d")
            for part, effects in (("whole", CHAIN), ("rest", rest))
        }
        best = best_times(steppers, steps, n)
        for where in ("plane", "3d"):
            best[f"{where} no_slip"] = best[f"{where} whole"] - best[f"{where} rest"]
        cells = []
        for part in ("whole", "rest", "no_slip"):
            plane, space = best[f"plane {part}"], best[f"3d {part}"]
            cells.append(f"{plane:6.2f} / {space:6.2f} = {space / plane:4.2f}")
        print(f"{n:4d} " + " ".join(f"{cell:>22s}" for cell in cells))


def main() -> None:
    print(f"{'kernel':24s} {'N':>4s} {'plane ns':>9s} {'3-D ns':>8s} {'ratio':>6s}   compile plane / 3-D (s)")
    for kernel, sizes in (("thesis scheme", (10, 20, 40, 80)), ("li-bdf2", (10, 40)), ("rigid model (RK4)", (40,))):
        steps = INTEGRATORS[kernel][2]
        for n in sizes:
            (plane, c_plane), (space, c_space) = stepper(n, "plane", kernel), stepper(n, "3d", kernel)
            best = best_times({"plane": plane, "3d": space}, steps, n)
            print(
                f"{kernel:24s} {n:4d} {best['plane']:9.2f} {best['3d']:8.2f} {best['3d'] / best['plane']:6.2f}"
                f"   {c_plane:.2f} / {c_space:.2f}"
            )


if __name__ == "__main__":
    main()
    no_slip_share()
