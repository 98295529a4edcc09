"""A campaign of 200 short jobs: per-job overhead and parallel efficiency on 2 workers.

Measured in one run: the jobs' own compute (in-process, serially, one ``run_scene`` each),
then campaigns of 200 and 400 such jobs on a LocalCluster of 1 and of 2 worker processes
(the embedded cluster of ``fibrerun campaign``, its start-up included): as by default (the
jobs, one N and dt, 16 to a task, advanced in blocks of 8 by the block kernel), with fibres not batched
but short jobs grouped into tasks (``--max-lanes 1``), and one job per task. The difference
between the two sizes gives the per-job cost free of the fixed cost of a campaign (cluster
start-up, kernels loaded on the workers); an efficiency above 1 is the block kernel's.

    python benchmarks/bench_campaign.py [--jobs 200]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import yaml


def campaign_spec(n_jobs: int) -> dict:
    return {
        "name": "bench200",
        "base": {
            "fibre": {"elements": 10, "k_el": 1.0e4, "Re_p": 0.1},
            "integrator": {"dt": 1.0e-4},
            "stop": {"t_end": 8.0},
        },
        "sweep": {"fibre.Re_p": {"linspace": [0.01, 0.5, n_jobs]}},
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=200)
    args = parser.parse_args()

    from fibrerun.campaigns import ResultStore, load_campaign, run_campaign
    from fibrerun.simulation import run_scene, run_scenes
    from fibrerun.simulation.batching import BLOCK_MIN

    with tempfile.TemporaryDirectory() as tmp:
        campaigns = {}
        for n_jobs in (args.jobs, 2 * args.jobs):
            path = Path(tmp) / f"bench{n_jobs}.yaml"
            path.write_text(yaml.safe_dump(campaign_spec(n_jobs)))
            campaigns[n_jobs] = load_campaign(path)
        small, large = campaigns[args.jobs], campaigns[2 * args.jobs]
        run_scene(small.jobs[0].resolved)  # compile or load both kernels (one fibre, a batch) before timing
        run_scenes([job.resolved for job in small.jobs[:BLOCK_MIN]])
        tic = time.perf_counter()
        for job in small.jobs:
            run_scene(job.resolved)
        per_job = (time.perf_counter() - tic) / args.jobs
        print(f"# {args.jobs} jobs, N = 10, 80 000 steps each; in-process serial: {1e3 * per_job:.1f} ms per job")
        print(
            f"{'workers':>7} {'tasks':>22} {f'wall {args.jobs} s':>10} {f'wall {2 * args.jobs} s':>10} "
            f"{'fixed s':>8} {'ms/job':>7} {'overhead ms/job':>16} {'efficiency':>10}"
        )
        for batch_cost, max_lanes, label in (
            (2.0e7, None, "16 fibres a task"),
            (2.0e7, 1, "short jobs grouped"),
            (1.0, 1, "one job a task"),
        ):
            marginal = {}
            for workers in (1, 2):
                walls = []
                for campaign in (small, large):
                    tic = time.perf_counter()
                    out = Path(tmp) / f"out-{max_lanes}-{batch_cost}-{workers}-{len(campaign.jobs)}"
                    run_campaign(
                        campaign,
                        ResultStore(out),
                        workers=workers,
                        progress=False,
                        batch_cost=batch_cost,
                        max_lanes=max_lanes,
                    )
                    walls.append(time.perf_counter() - tic)
                marginal[workers] = (walls[1] - walls[0]) / args.jobs
                fixed = walls[0] - marginal[workers] * args.jobs
                overhead = marginal[workers] * workers - per_job
                efficiency = per_job / (workers * marginal[workers])
                print(
                    f"{workers:>7} {label:>22} {walls[0]:>10.2f} {walls[1]:>10.2f} {fixed:>8.2f} "
                    f"{1e3 * marginal[workers]:>7.2f} {1e3 * overhead:>16.2f} {efficiency:>10.2f}"
                )
        print(
            "ms/job = (wall 400 - wall 200) / 200; overhead = ms/job x workers - serial ms per job; "
            "efficiency = serial / (workers x ms/job); fixed = cluster start-up and kernel loading"
        )


if __name__ == "__main__":
    main()
