"""A campaign of 200 short jobs: per-job overhead and parallel efficiency on 2 workers.

Measured in one run: the jobs' own compute (in-process, serially), then the campaign on
1 and on 2 LocalCluster workers, with short jobs batched (the default) and one job per task.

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
        "base": {"fibre": {"elements": 10, "k_el": 1.0e4, "Re_p": 0.1}, "integrator": {"dt": 1.0e-4},
                 "stop": {"t_end": 2.0}},
        "sweep": {"fibre.Re_p": {"linspace": [0.01, 0.5, n_jobs]}},
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=200)
    args = parser.parse_args()

    from fibrerun.campaigns import ResultStore, load_campaign, run_campaign
    from fibrerun.simulation import run_scene

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.yaml"
        path.write_text(yaml.safe_dump(campaign_spec(args.jobs)))
        campaign = load_campaign(path)
        run_scene(campaign.jobs[0].resolved)  # warm
        tic = time.perf_counter()
        compute = sum(run_scene(job.resolved).summary["wall_s"] for job in campaign.jobs)
        serial = time.perf_counter() - tic
        print(f"# {args.jobs} jobs, N = 10, 20 000 steps each; in-process serial: {serial:.2f} s "
              f"({1e3 * serial / args.jobs:.2f} ms per job, of which {1e3 * compute / args.jobs:.2f} ms stepping)")
        print(f"{'workers':>7} {'batching':>9} {'wall s':>8} {'overhead ms/job':>16} {'efficiency':>10}")
        for batch_cost, label in ((2.0e7, "on"), (1.0, "off")):
            times = {}
            for workers in (1, 2):
                store = ResultStore(Path(tmp) / f"out-{label}-{workers}")
                tic = time.perf_counter()
                run_campaign(campaign, store, workers=workers, progress=False, batch_cost=batch_cost)
                times[workers] = time.perf_counter() - tic
                overhead = (times[workers] * workers - serial) / args.jobs
                eff = times[1] / (workers * times[workers])
                print(f"{workers:>7} {label:>9} {times[workers]:>8.2f} {1e3 * overhead:>16.2f} {eff:>10.2f}")
        print("overhead = (wall x workers - serial compute) / jobs, cluster start-up included; "
              "efficiency = T(1 worker) / (2 T(2 workers))")


if __name__ == "__main__":
    main()
