"""The whole thesis reproduction (Series 1-4 and the Appendix E bending series) end to end,
on the thesis scheme and on the stiff-stable li-bdf2, against the issue's 2 min and 20 s.

Each is one ``fibrerun campaign`` command over the five campaign files (one LocalCluster,
jobs longest first across all campaigns, compatible fibres batched), into a fresh results
folder, timed from the command's start to its end: cluster start-up, kernel loading and
Parquet writes included; kernels come from the on-disk cache (a cold compile is measured
apart in bench_kernels.py). li-bdf2 runs every trial that its effects allow (the angular
correction and the listing's solver are the thesis scheme's alone; those trials stay on it).

Accuracy of the li-bdf2 run: each crossing time and TG against the thesis-scheme run of
the same trial, whose own time-step error is below 1e-4 (campaigns/convergence.yaml), next
to the precision the thesis printed them with (half a unit of the last digit: 266.6 is
+-0.05, 1.9e-4 relative).

    python benchmarks/bench_reproduction.py [--dt 0.005] [--workers 2]
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
CAMPAIGNS = ["series1", "series2", "series3", "series4", "bending"]
TARGETS = {"thesis": 120.0, "li-bdf2": 20.0}
OBSERVED = ["t90", "t180", "t270", "t360", "TG"]


def reproduce(results: Path, workers: int, scheme: str | None, dt: str) -> float:
    cmd = [str(Path(sys.executable).parent / "fibrerun"), "campaign", *(str(ROOT / "campaigns" / f"{c}.yaml") for c in CAMPAIGNS),
           "--results", str(results), "--workers", str(workers), "--no-progress"]
    if scheme:
        cmd += ["--scheme", scheme, "--dt", dt]
    tic = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - tic


def table(results: Path, suffix: str = "") -> pd.DataFrame:
    frames = [pd.read_parquet(results / f"{c}{suffix}" / "results.parquet").assign(campaign=c) for c in CAMPAIGNS]
    return pd.concat(frames).set_index(["campaign", "trial"]).sort_index()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dt", default="0.005", help="li-bdf2 time step (t*)")
    parser.add_argument("--workers", type=int, default=os.cpu_count())
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        results = Path(tmp)
        walls = {"thesis": reproduce(results, args.workers, None, args.dt),
                 "li-bdf2": reproduce(results, args.workers, "li-bdf2", args.dt)}
        thesis, stiff = table(results), table(results, ".li-bdf2")
    print(f"# {os.uname().nodename}: {os.cpu_count()} cores, {args.workers} workers; "
          f"{len(thesis)} jobs of {', '.join(CAMPAIGNS)}")
    print(f"{'scheme':<9} {'wall s':>7} {'target s':>8} {'ratio':>6} {'CPU s in kernels':>16} {'jobs batched':>12}")
    for scheme, df in (("thesis", thesis), ("li-bdf2", stiff)):
        wall = walls[scheme]
        print(f"{scheme:<9} {wall:>7.1f} {TARGETS[scheme]:>8.0f} {wall / TARGETS[scheme]:>6.2f} {df['wall_s'].sum():>16.1f} "
              f"{int((df['lanes'] > 1).sum()):>12}")
    moved = stiff[stiff["scheme"] == "li-bdf2"]
    diff = (moved[OBSERVED] / thesis.loc[moved.index, OBSERVED] - 1.0).abs()
    worst = diff.max(axis=1)
    print(f"\nli-bdf2 at dt = {args.dt}: {len(moved)} of {len(stiff)} jobs moved (the rest need the thesis scheme); "
          f"|relative difference| from the thesis scheme over t90..t360 and TG:")
    print(f"  median {worst.median():.1e}, largest {worst.max():.1e} ({' '.join(worst.idxmax())}); "
          f"{int((worst > 1.9e-4).sum())} jobs beyond 1.9e-4 (the thesis's printed precision of 266.6)")
    if not math.isnan(worst.max()):
        print("  per job:", ", ".join(f"{c}/{t} {v:.0e}" for (c, t), v in worst.items()))


if __name__ == "__main__":
    main()
