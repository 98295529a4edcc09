"""Running a campaign's jobs on dask: a LocalCluster of processes, or an existing cluster.

- Kernels are compiled once in the client before any job starts, then loaded by the workers
  (a LocalCluster's all at once, since they share the client's cache; an external cluster's
  one at a time, since they may compile into a shared folder), so no two compile at once.
- Jobs go longest first (estimated element-steps); jobs shorter than ``batch_cost`` are
  grouped so that each task outlasts the scheduler's overhead.
- Tasks go out through a bounded window; each job's row is written as it arrives,
  atomically, by the client alone, so a crash or Ctrl-C loses at most the jobs in flight.
- A job that diverges is a result (``diverged``); one that raises is ``failed``; neither
  stops the campaign. A task whose worker dies is rescheduled by dask.
"""

from __future__ import annotations

import datetime as dt
import logging
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from tqdm import tqdm

from fibrerun.campaigns.spec import Campaign, Job
from fibrerun.campaigns.store import ResultStore, scene_row

DEFAULT_BATCH_COST = 2.0e7
"""Element-steps (about half a second here) below which jobs are grouped into one task."""


def _now() -> dt.datetime:
    return dt.datetime.now(dt.timezone.utc)


def run_job(job_id: str, trial: str, params: dict, scene: dict) -> dict[str, Any]:
    """Run one job (worker side). Never raises: a failure is a row with status ``failed``."""
    from fibrerun.provenance import provenance
    from fibrerun.scenes.resolve import load_scene
    from fibrerun.simulation import run_scene

    started = _now()
    row: dict[str, Any] = {"job_id": job_id, "trial": trial}
    trajectory = None
    try:
        resolved = load_scene(scene, name=f"job {job_id}")
        if resolved.hash != job_id:
            raise RuntimeError(f"the worker resolved job {job_id} to {resolved.hash}: versions differ")
        result = run_scene(resolved)
        row.update(result.summary)
        if result.trajectory is not None:
            trajectory = result.trajectory.to_table({"job_id": job_id})
    except Exception as exc:  # a job's failure is a result; the campaign goes on
        row.update(status="failed", error=f"{type(exc).__name__}: {exc}")
    row.update(provenance())
    row.update(started_at=started, finished_at=_now())
    return {"row": row, "trajectory": trajectory}


def run_batch(specs: list[tuple]) -> list[dict[str, Any]]:
    """Run a group of jobs in one task (worker side)."""
    return [run_job(*spec) for spec in specs]


def warm_kernels(scenes: list[dict]) -> float:
    """Compile or load every distinct kernel the scenes need; returns the seconds taken."""
    from fibrerun.scenes.resolve import load_scene
    from fibrerun.simulation import compile_kernel

    return sum(compile_kernel(load_scene(scene)) for scene in scenes)


def batches(jobs: list[Job], batch_cost: float) -> list[list[Job]]:
    """Longest first; jobs cheaper than ``batch_cost`` packed into groups of about that cost."""
    ordered = sorted(jobs, key=lambda j: j.cost, reverse=True)
    groups: list[list[Job]] = []
    current: list[Job] = []
    for job in ordered:
        if job.cost >= batch_cost:
            groups.append([job])
            continue
        current.append(job)
        if sum(j.cost for j in current) >= batch_cost:
            groups.append(current)
            current = []
    if current:
        groups.append(current)
    return sorted(groups, key=lambda g: sum(j.cost for j in g), reverse=True)


def kernel_representatives(jobs: list[Job]) -> list[dict]:
    """One scene per distinct compiled kernel among the jobs."""
    seen: dict[tuple, dict] = {}
    for job in jobs:
        scene = job.resolved.scene
        key = (frozenset(scene.effects), scene.integrator.scheme, scene.integrator.tridiagonal)
        seen.setdefault(key, scene.model_dump(mode="json"))
    return list(seen.values())


@dataclass
class CampaignRun:
    """What a campaign run did: jobs skipped (already ok), run, and their statuses."""

    skipped: int = 0
    statuses: dict[str, str] = field(default_factory=dict)
    interrupted: bool = False


def _open_client(workers: int | None, scheduler: str | None):
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler, timeout="30s"), None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                           silence_logs=logging.ERROR)
    return Client(cluster), cluster


def run_campaign(
    campaign: Campaign,
    store: ResultStore,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    force: bool = False,
    progress: bool = True,
    batch_cost: float = DEFAULT_BATCH_COST,
    say: Callable[[str], None] = lambda msg: tqdm.write(msg, file=sys.stderr),
) -> CampaignRun:
    """Run the campaign's jobs that have no ``ok`` row yet (all with ``force``)."""
    from dask.distributed import as_completed

    done = set() if force else store.ok_ids()
    todo = [job for job in campaign.jobs if job.id not in done]
    report = CampaignRun(skipped=len(campaign.jobs) - len(todo))
    store.prepare(campaign.text)
    if not todo:
        return report
    metadata = {"campaign": campaign.name, "campaign_hash": campaign.hash, "campaign_source": campaign.source,
                "campaign_text": campaign.text}
    by_id = {job.id: job for job in todo}
    representatives = kernel_representatives(todo)
    warm_kernels(representatives)  # compile here, once: workers only load the cache

    client, cluster = _open_client(workers, scheduler)
    bar = tqdm(total=len(todo), unit="job", disable=not progress, file=sys.stderr, dynamic_ncols=True,
               desc=campaign.name, smoothing=0.1)
    failures = 0
    try:
        if cluster is not None:  # local workers share the client's cache: they only load, all at once
            client.run(warm_kernels, representatives)
        else:  # a remote cluster's workers may compile into a shared folder: one at a time
            for address in client.scheduler_info()["workers"]:
                client.run(warm_kernels, representatives, workers=[address])
        groups = batches(todo, batch_cost)
        window = max(2, 2 * len(client.scheduler_info()["workers"]))
        specs = [[(j.id, j.trial, j.params, j.resolved.scene.model_dump(mode="json")) for j in g] for g in groups]
        queue = iter(specs)
        pending = as_completed()
        for spec in [s for _, s in zip(range(window), queue)]:
            pending.add(client.submit(run_batch, spec, pure=False, retries=1))
        for future in pending:
            for result in future.result():
                row = result["row"]
                job = by_id[row["job_id"]]
                row.update(campaign=campaign.name, params=_params_text(job.params), **scene_row(job.resolved.scene))
                store.write(row, metadata, result["trajectory"])
                report.statuses[job.id] = row["status"]
                if row["status"] != "ok":
                    failures += 1
                    say(f"{row['status']}: {job.trial}{' ' + row['params'] if row['params'] else ''} ({job.id}): {row['error']}")
                bar.update(1)
                bar.set_postfix(failed=failures)
            nxt = next(queue, None)
            if nxt is not None:
                pending.add(client.submit(run_batch, nxt, pure=False, retries=1))
    except KeyboardInterrupt:
        report.interrupted = True
    finally:
        bar.close()
        client.close()
        if cluster is not None:
            cluster.close()
    return report


def _params_text(params: dict) -> str | None:
    return " ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in params.items()) or None
