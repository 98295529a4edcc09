"""The whole thesis reproduction (Series 1-4 and the Appendix E bending series) end to end,
on the thesis scheme and on the stiff-stable li-bdf2, against the issue's 2 min and 20 s.

Each is one ``fibrerun campaign`` command over the five campaign files (one LocalCluster,
jobs longest first across all campaigns, compatible fibres batched), into a fresh results
folder, timed from the command's start to its end: cluster start-up, kernel loading and
Parquet writes included; every kernel is compiled (or loaded) once before the timed runs, so
they load it from the on-disk cache (a cold compile is measured apart in bench_kernels.py).
li-bdf2 runs every trial that its effects allow (the angular correction is the thesis
scheme's alone; those trials stay on it), with the exact no-slip solve.

Accuracy of the li-bdf2 run: each crossing time and TG against the thesis-scheme run of the
same trial, next to the precision the thesis printed them with (half a unit of the last
digit: 266.6 is +-0.05, 1.9e-4 relative). The thesis trials run the listing's printed
tridiagonal routine, whose own first-order time-step error (up to 2.6 % for 3(d), see the
report) is then part of the difference; their companions ``<trial>/model/dt=...`` already
run li-bdf2.

    python benchmarks/bench_reproduction.py [--dt 0.005 0.0025] [--workers 2]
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
    cmd = [
        str(Path(sys.executable).parent / "fibrerun"),
        "campaign",
        *(str(ROOT / "campaigns" / f"{c}.yaml") for c in CAMPAIGNS),
        "--results",
        str(results),
        "--workers",
        str(workers),
        "--no-progress",
    ]
    if scheme:
        cmd += ["--scheme", scheme, "--dt", dt]
    tic = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - tic


def table(results: Path, suffix: str = "") -> pd.DataFrame:
    frames = [pd.read_parquet(results / f"{c}{suffix}" / "results.parquet").assign(campaign=c) for c in CAMPAIGNS]
    return pd.concat(frames).set_index(["campaign", "trial"]).sort_index()


def differences(df: pd.DataFrame, thesis: pd.DataFrame) -> pd.Series:
    """Per job moved to li-bdf2: the largest |relative difference| from the thesis-scheme run."""
    moved = df[(df["scheme"] == "li-bdf2") & (thesis.loc[df.index, "scheme"] == "thesis")]
    return (moved[OBSERVED] / thesis.loc[moved.index, OBSERVED] - 1.0).abs().max(axis=1)


def warm(dts: list[str]) -> None:
    """Compile every kernel the timed runs will use, so that they only load it."""
    from fibrerun.campaigns import load_campaign
    from fibrerun.campaigns.execute import batches, kernel_representatives, warm_kernels

    campaigns = [load_campaign(ROOT / "campaigns" / f"{c}.yaml") for c in CAMPAIGNS]
    variants = [campaigns] + [[c.with_integrator("li-bdf2", float(dt))[0] for c in campaigns] for dt in dts]
    for variant in variants:
        jobs = [job for c in variant for job in c.jobs]
        warm_kernels(kernel_representatives(batches(jobs, 2.0e7, os.cpu_count())))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dt", nargs="+", default=["0.005", "0.0025"], help="li-bdf2 time steps (t*)")
    parser.add_argument("--workers", type=int, default=os.cpu_count())
    args = parser.parse_args()
    warm(args.dt)
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        runs = [("thesis", None, reproduce(root / "thesis", args.workers, None, ""), table(root / "thesis"))]
        for dt in args.dt:
            wall = reproduce(root / dt, args.workers, "li-bdf2", dt)
            runs.append(("li-bdf2", dt, wall, table(root / dt, ".li-bdf2")))
    thesis = runs[0][3]
    print(
        f"# {os.uname().nodename}: {os.cpu_count()} cores, {args.workers} workers; "
        f"{len(thesis)} jobs of {', '.join(CAMPAIGNS)}"
    )
    print(
        f"{'scheme':<9} {'dt':>7} {'wall s':>7} {'target s':>8} {'ratio':>6} {'CPU s in kernels':>16} "
        f"{'batched':>7} {'median diff':>11} {'largest diff':>12} {'> 1.9e-4':>8}"
    )
    for scheme, dt, wall, df in runs:
        line = (
            f"{scheme:<9} {dt or 'thesis':>7} {wall:>7.1f} {TARGETS[scheme]:>8.0f} {wall / TARGETS[scheme]:>6.2f} "
            f"{df['wall_s'].sum():>16.1f} {int((df['lanes'] > 1).sum()):>7}"
        )
        if dt is not None:
            worst = differences(df, thesis)
            line += f" {worst.median():>11.1e} {worst.max():>12.1e} {int((worst > 1.9e-4).sum()):>8}"
        print(line)
    print(
        f"li-bdf2 runs the {int((runs[-1][3]['scheme'] == 'li-bdf2').sum())} jobs its effects allow; the others "
        "(angular correction) stay on the thesis scheme. diff: |relative difference| from "
        "the thesis-scheme run over t90..t360 and TG, per job (median, largest, count above 1.9e-4, the printed "
        "precision of TG = 266.6)"
    )
    for _, dt, _, df in runs[1:]:
        worst = differences(df, thesis)
        if not worst.empty and not math.isnan(worst.max()):
            print(f"  dt = {dt}:", ", ".join(f"{c}/{t} {v:.0e}" for (c, t), v in worst.items()))


if __name__ == "__main__":
    main()
