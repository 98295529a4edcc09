"""Regime maps at sweep speed (issue 16), measured side by side in one run.

1. The held-out sweep: 200 runs of N = 20, k_el over four decades (1e3 to 1e7), one turn each
   from upright, li-bdf2 at dt = 0.01; beside it the same runs stopped once classified
   (``stop.classified``), on worker processes (``--processes``) rather than threads, with
   error-controlled steps (adaptive li-bdf2, tol 1e-4), and at dt: auto; wall time of ``fibrerun campaign`` on 2 local workers, cluster start-up included
   (a fresh process each, kernels already in the disk cache), each variant run ``--repeats``
   times in turn, and whether the early stop reads the whole turn's classes.
2. The regime map, ``campaigns/regimes-10k.yaml`` (10 000 runs, N = 10 to 100, mu_bar over four
   decades; li-euler with error-controlled steps, each run stopped once classified), or
   ``--map-runs`` of its jobs, on a local cluster of 2 workers (the default kind, then the
   other: threads or processes), then on an external dask scheduler (``dask scheduler`` with ``dask
   worker`` processes, the same ``--scheduler`` a user would give) with 1 and 2 worker
   processes: wall time, and the speed-up per worker.

    python benchmarks/bench_regimes.py [--map-runs 10000]
"""

from __future__ import annotations

import argparse
import contextlib
import os
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from fibrerun.campaigns.execute import THREADED_JOBS

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
SWEEP = {
    "name": "sweep200",
    "base": {
        "fibre": {
            "elements": 20,
            "outer_radius": 1.0e-5,
            "wall_ratio": 0.0,
            "wall_density": 1500.0,
            "youngs_modulus": 2.0e6,
            "inertia": "cylinder",
        },
        "fluid": {"viscosity": 1.0e-3, "density": 1000.0, "shear_rate": 1000.0},
        "start": "upward",
        "effects": ["drag", "inertia", "stretching", "bending", "no_slip"],
        "integrator": {"scheme": "li-bdf2", "dt": 0.01, "tridiagonal": "exact"},
        "stop": {"angle_deg": 360},
    },
    "sweep": {"fibre.youngs_modulus": {"logspace": [1.0e3, 1.0e7, 200]}},
}


def campaign(args: list[str]) -> float:
    """Wall time of one ``fibrerun campaign`` process, as its user sees it."""
    tic = time.perf_counter()
    done = subprocess.run([str(BIN / "fibrerun"), "campaign", *args, "--no-progress"], capture_output=True, text=True)
    wall = time.perf_counter() - tic
    if done.returncode != 0:
        raise SystemExit(f"fibrerun campaign {' '.join(args)} failed:\n{done.stderr[-2000:]}")
    return wall


@contextlib.contextmanager
def external_cluster(workers: int):
    """A ``dask scheduler`` and ``workers`` single-threaded ``dask worker`` processes."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    procs = [
        subprocess.Popen(
            [str(BIN / "dask"), "scheduler", "--port", str(port), "--dashboard-address", ":0"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    ]
    time.sleep(2.0)
    procs += [
        subprocess.Popen(
            [str(BIN / "dask"), "worker", address, "--nthreads", "1", "--nworkers", str(workers)],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    ]
    from dask.distributed import Client

    with Client(address, timeout="30s") as client:
        client.wait_for_workers(workers, timeout=60)
    try:
        yield address
    finally:
        for proc in reversed(procs):
            proc.terminate()
        for proc in procs:
            proc.wait(timeout=30)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map-runs", type=int, default=10000, help="jobs of regimes-10k.yaml to run (all: 10000)")
    parser.add_argument("--repeats", type=int, default=3, help="runs of each sweep variant, in turn")
    args = parser.parse_args()
    print(f"# {os.cpu_count()} cores; each line a fresh fibrerun process, kernels in the disk cache")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        fixed = SWEEP["base"]["integrator"]
        adaptive = {"scheme": "li-bdf2", "adaptive": {"tol": 1.0e-4}}
        variants = {  # name: (integrator, stop, extra arguments)
            "dt = 0.01, threads": (fixed, {"angle_deg": 360}, []),
            "dt = 0.01, stopped once classified": (fixed, {"angle_deg": 360, "classified": True}, []),
            "dt = 0.01, worker processes": (fixed, {"angle_deg": 360}, ["--processes"]),
            "adaptive, tol = 1e-4": (adaptive, {"angle_deg": 360}, []),
        }
        walls: dict[str, list[float]] = {name: [] for name in variants}
        for repeat in range(args.repeats):
            for k, (name, (integrator, stop, extra)) in enumerate(variants.items()):
                spec = {**SWEEP, "base": {**SWEEP["base"], "stop": stop, "integrator": integrator}}
                path = tmp / f"sweep-{k}.yaml"
                path.write_text(yaml.safe_dump(spec, sort_keys=False))
                if repeat == 0:
                    subprocess.run([str(BIN / "fibrerun"), "warm", str(path)], check=True, capture_output=True)
                out = str(tmp / f"sweep-{k}-{repeat}")
                walls[name].append(campaign([str(path), "--out", out, "--workers", "2", *extra]))
        for name, times in walls.items():
            print(
                f"200-run sweep (N = 20, li-bdf2, {name}): {min(times):.1f} s fastest, "
                f"{sorted(times)[len(times) // 2]:.1f} s median of {len(times)}, on 2 local workers"
            )
        import pandas as pd

        whole, early, adaptive_rows = (
            pd.read_parquet(tmp / f"sweep-{k}-0" / "results.parquet").set_index("fibre.youngs_modulus").sort_index()
            for k in (0, 1, 3)
        )
        same = int((whole["orbit_class"] == early["orbit_class"]).sum())
        print(
            f"stopped once classified: the whole turn's class in {same} of {len(whole)}, "
            f"{(early['steps'] / whole['steps']).mean():.2f} of the steps"
        )
        same = int((whole["orbit_class"] == adaptive_rows["orbit_class"]).sum())
        drift = (adaptive_rows["TG"] / whole["TG"] - 1.0).abs().max()
        print(
            f"adaptive li-bdf2: the class of dt = 0.01 in {same} of {len(whole)}, TG within {100 * drift:.2f} %, "
            f"{adaptive_rows['steps'].sum() / whole['steps'].sum():.3f} of the steps (three solves each)"
        )
        spec = {**SWEEP, "base": {**SWEEP["base"], "integrator": {**SWEEP["base"]["integrator"], "dt": "auto"}}}
        path = tmp / "sweep-auto.yaml"
        path.write_text(yaml.safe_dump(spec, sort_keys=False))
        subprocess.run([str(BIN / "fibrerun"), "warm", str(path)], check=True, capture_output=True)
        wall = campaign([str(path), "--out", str(tmp / "sweep-auto"), "--workers", "2"])
        print(f"200-run sweep (N = 20, li-bdf2, dt = auto): {wall:.1f} s on 2 local workers")

        text = (ROOT / "campaigns" / "regimes-10k.yaml").read_text()
        spec = yaml.safe_load(text)
        if args.map_runs < 10000:  # the map's first N values, 1000 runs each
            spec["sweep"]["fibre.elements"] = spec["sweep"]["fibre.elements"][: max(1, args.map_runs // 1000)]
        map_path = tmp / "map.yaml"
        map_path.write_text(yaml.safe_dump(spec, sort_keys=False))
        runs = len(spec["sweep"]["fibre.elements"]) * 1000
        local = campaign([str(map_path), "--out", str(tmp / "map-local"), "--workers", "2"])
        kind = "processes" if runs > THREADED_JOBS else "threads"
        print(f"regime map, {runs} runs: {local:.0f} s on 2 local worker {kind} ({1e3 * local / runs:.1f} ms a run)")
        other = "--threads" if kind == "processes" else "--processes"
        wall = campaign([str(map_path), "--out", str(tmp / "map-other"), "--workers", "2", other])
        print(f"regime map, {runs} runs: {wall:.0f} s on 2 local workers with {other}")
        scheduler_walls = {}
        for workers in (1, 2):
            with external_cluster(workers) as address:
                scheduler_walls[workers] = campaign(
                    [str(map_path), "--out", str(tmp / f"map-ext-{workers}"), "--scheduler", address]
                )
            print(
                f"regime map, {runs} runs: {scheduler_walls[workers]:.0f} s on an external scheduler, {workers} worker(s)"
            )
        speedup = scheduler_walls[1] / scheduler_walls[2]
        print(f"speed-up from 1 to 2 external workers: {speedup:.2f} ({speedup / 2:.2f} per worker)")
        rows = {
            name: pd.read_parquet(tmp / name / "results.parquet").sort_values("job_id")
            for name in ("map-local", "map-ext-2")
        }
        same = (rows["map-local"]["orbit_class"].to_numpy() == rows["map-ext-2"]["orbit_class"].to_numpy()).all()
        print(f"local and external maps give the same classes: {bool(same)}")
        print("classes:", rows["map-local"]["orbit_class"].value_counts().to_dict())


if __name__ == "__main__":
    main()
