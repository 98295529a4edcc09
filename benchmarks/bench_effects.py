"""Only what a scene calls for: cost per element-step of each specialisation, in one run.

Angular correction off and on; stretching by spring and by constraint (implicit scheme);
recording off and on; the general linear-flow code against the thesis's shear; the rigid model
against the chain. Each variant is compiled (or
loaded) before its timed run; medians of three.

    python benchmarks/bench_effects.py
"""

from __future__ import annotations

import os
import statistics

from fibrerun import load_scene, run_scene

BASE_EFFECTS = ["drag", "inertia", "stretching", "bending", "no_slip"]


def variant(n, scheme, dt, effects=BASE_EFFECTS, record=None, motion="chain", t_end=20.0, flow="simple_shear"):
    return {
        "fibre": {"elements": n, "k_el": 1e4, "Re_p": 0.1},
        "effects": effects,
        "motion": motion,
        "flow": flow,
        "integrator": {"scheme": scheme, "dt": dt},
        "stop": {"t_end": t_end},
        "record": record,
    }


# the general flow code, with flows that keep the fibre near the stagnation point for the run
WEAK_EXTENSION = {"gradient": [[0.05, 0.0, 0.0], [0.0, -0.05, 0.0], [0.0, 0.0, 0.0]]}
OSCILLATING = {"preset": "planar_extension", "oscillation": {"amplitude": 0.1, "frequency": 0.5}}


VARIANTS = {
    "thesis, no correction": variant(60, "thesis", 2e-4),
    "thesis, angular correction": variant(60, "thesis", 2e-4, BASE_EFFECTS + ["angular_correction"]),
    "thesis, recording every 0.01": variant(60, "thesis", 2e-4, record={"every": 0.01}),
    "thesis, steady linear flow": variant(60, "thesis", 2e-4, flow=WEAK_EXTENSION),
    "thesis, oscillating flow": variant(60, "thesis", 2e-4, flow=OSCILLATING),
    "li-bdf2, springs": variant(60, "li-bdf2", 0.01, t_end=200.0),
    "li-bdf2, inextensible": variant(
        60, "li-bdf2", 0.01, ["drag", "inertia", "inextensible", "bending", "no_slip"], t_end=200.0
    ),
    "li-bdf2, overdamped": variant(60, "li-bdf2", 0.01, ["drag", "stretching", "bending", "no_slip"], t_end=200.0),
    "li-bdf2, oscillating flow": variant(60, "li-bdf2", 0.01, t_end=200.0, flow=OSCILLATING),
    "rigid (RK4)": variant(60, "thesis", 2e-4, motion="rigid", t_end=2000.0),
}


def main() -> None:
    print(f"# {os.uname().nodename}, {os.cpu_count()} cores; N = 60; ns per element-step and per t* simulated")
    print(f"{'variant':<30} {'ns/elem-step':>12} {'ratio':>7} {'ms per t*':>10}")
    base = None
    for name, scene in VARIANTS.items():
        resolved = load_scene(scene)
        run_scene(load_scene({**scene, "stop": {"t_end": 0.1}}))  # compile or load
        samples = [run_scene(resolved).summary for _ in range(3)]
        per = statistics.median(1e9 * s["wall_s"] / s["element_steps"] for s in samples)
        per_t = statistics.median(1e3 * s["wall_s"] / s["t_final"] for s in samples)
        base = base or per
        print(f"{name:<30} {per:>12.1f} {per / base:>7.2f} {per_t:>10.3f}")
    print("ratio: against the thesis scheme without correction; ms per t*: the cost of simulating one unit of t*")


if __name__ == "__main__":
    main()
