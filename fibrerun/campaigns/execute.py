"""Running a campaign's jobs on dask: a LocalCluster of threads or of processes, or an
existing cluster.

- A LocalCluster's workers are threads of the client's process for a campaign of up to
  ``THREADED_JOBS`` jobs, processes for more (``local_processes``; ``processes`` forces
  either). Threads start at once and share the client's compiled kernels, which release the
  GIL, but the jobs' Python (scene, driver, summary) and the client's writing take turns on
  it; processes take about 2 s to import fibrerun and load the kernels, started in the
  background while the client plans the tasks and compiles, and isolate the jobs.
- Kernels are compiled once in the client before any job starts, then loaded by the workers
  (a local cluster's by their first task, since they share the client's cache; an external
  cluster's one worker at a time, since they may compile into a shared folder), so no two
  compile at once.
- Jobs that a scheme can advance together (same N, dt, effects: ``batch_key``) go to one
  task as one batched kernel, up to ``MAX_LANES`` fibres; other jobs shorter than
  ``batch_cost`` are grouped so that each task outlasts the scheduler's overhead; groups are
  split while there are fewer tasks than workers; tasks go longest first (estimated
  element-steps).
- Tasks go out through a bounded window; a task's rows are written as it arrives, in one
  file, atomically, by the client alone, so a crash or Ctrl-C loses at most the jobs in flight.
- A job that diverges is a result (``diverged``); one that raises is ``failed``; neither
  stops the campaign. A task whose worker dies is rescheduled by dask.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import logging
import sys
from collections import Counter
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

from tqdm import tqdm

from fibrerun.campaigns.ensembles import ensembles, has_replicates
from fibrerun.campaigns.spec import Campaign, Job
from fibrerun.campaigns.store import ResultStore, scene_row

DEFAULT_BATCH_COST = 2.0e7
"""Element-steps (about half a second here) below which jobs are grouped into one task."""


def _now() -> dt.datetime:
    return dt.datetime.now(dt.UTC)


def _job_row(job_id: str, trial: str, run, started: dt.datetime | None = None) -> dict[str, Any]:
    """Run one job through ``run`` (a callable giving its RunResult) into a result row."""
    from fibrerun.campaigns.provenance import provenance

    started = started or _now()
    row: dict[str, Any] = {"job_id": job_id, "trial": trial}
    trajectory = None
    try:
        result = run()
        row.update(result.summary)
        if result.resolved.scene.record is not None:
            trajectory = result.frames_table({"job_id": job_id})
    except Exception as exc:  # a job's failure is a result; the campaign goes on
        row.update(status="failed", error=f"{type(exc).__name__}: {exc}")
    row.update(provenance())
    row.update(started_at=started, finished_at=_now())
    return {"row": row, "trajectory": trajectory}


def _resolve(job_id: str, scene: dict):
    from fibrerun.scenes.resolve import load_scene

    resolved = load_scene(scene, name=f"job {job_id}")
    if resolved.hash != job_id:
        raise RuntimeError(f"the worker resolved job {job_id} to {resolved.hash}: versions differ")
    return resolved


def _simulate(resolved):
    """A job's run: a suspension's box (``fibrerun.analysis.suspension``) on one Numba thread,
    the campaign's parallelism being its jobs, else the lone fibre (no warning: the row
    records a divergence)."""
    if resolved.is_suspension:
        from fibrerun.analysis.suspension import simulate_suspension

        return simulate_suspension(resolved, threads=1)
    from fibrerun.simulation import run_scene

    return run_scene(resolved, warn=False)


def run_job(job_id: str, trial: str, params: dict, scene: dict) -> dict[str, Any]:
    """Run one job (worker side). Never raises: a failure is a row with status ``failed``, a
    divergence one with ``diverged``."""
    return _job_row(job_id, trial, lambda: _simulate(_resolve(job_id, scene)))


def run_batch(specs: list[tuple], max_lanes: int | None = None) -> list[dict[str, Any]]:
    """Run a group of jobs in one task (worker side); lone fibres of one lane key share a
    batched kernel, suspensions run one by one. If the batch as a whole fails, each job is run
    (and fails) on its own."""
    from fibrerun.simulation import run_scenes

    if len(specs) > 1:
        started = _now()
        try:
            resolved = [_resolve(spec[0], spec[3]) for spec in specs]
            lone = [(spec, r) for spec, r in zip(specs, resolved) if not r.is_suspension]
            results = run_scenes([r for _, r in lone], *([max_lanes] if max_lanes else []), warn=False)
        except Exception:  # find out which job it was: run them one by one
            pass
        else:
            rows = {spec[0]: _job_row(spec[0], spec[1], lambda r=r: r, started) for (spec, _), r in zip(lone, results)}
            return [rows.get(spec[0]) or run_job(*spec) for spec in specs]
    return [run_job(*spec) for spec in specs]


def warm_kernels(scenes: list[tuple[dict, bool]]) -> float:
    """Compile or load every distinct kernel the (scene, batched) pairs need; returns the
    seconds taken."""
    from fibrerun.scenes.resolve import load_scene
    from fibrerun.simulation import compile_kernel

    return sum(compile_kernel(load_scene(scene), batched) for scene, batched in scenes)


def batches(jobs: list[Job], batch_cost: float, workers: int = 1, max_lanes: int | None = None) -> list[list[Job]]:
    """Tasks, longest first: fibres of one batch key together (``lane_groups``), the other
    jobs alone, or packed into groups of about ``batch_cost`` when cheaper than that; then
    groups are split while there are fewer tasks than workers (``spread``)."""
    from fibrerun.simulation import batch_key

    by_key: dict[tuple, list[Job]] = {}
    for job in jobs:
        key = batch_key(job.resolved) if max_lanes != 1 else None
        by_key.setdefault(key or ("alone", job.id), []).append(job)
    groups: list[list[Job]] = []
    singles: list[Job] = []
    for members in by_key.values():
        if len(members) == 1:
            singles.extend(members)
        else:
            groups.extend(lane_groups(members, max_lanes))
    current: list[Job] = []
    for job in sorted(singles, key=lambda j: j.cost, reverse=True):
        if job.cost >= batch_cost:
            groups.append([job])
            continue
        current.append(job)
        if sum(j.cost for j in current) >= batch_cost:
            groups.append(current)
            current = []
    if current:
        groups.append(current)
    return sorted(spread(groups, workers), key=lambda g: sum(j.cost for j in g), reverse=True)


def lane_groups(jobs: list[Job], max_lanes: int | None = None) -> list[list[Job]]:
    """Jobs of one batch key in batches of similar length, as few as ``max_lanes`` (default
    ``MAX_LANES``) allows."""
    from fibrerun.simulation import MAX_LANES

    ordered = sorted(jobs, key=lambda j: j.cost, reverse=True)
    return _split(ordered, -(-len(ordered) // (max_lanes or MAX_LANES)))


def spread(groups: list[list[Job]], workers: int) -> list[list[Job]]:
    """Split the costliest group of several jobs in two while there are fewer groups than
    workers: a batch is faster per fibre, but not faster than two workers."""
    groups = [sorted(g, key=lambda j: j.cost, reverse=True) for g in groups]
    while len(groups) < workers:
        splittable = [g for g in groups if len(g) > 1]
        if not splittable:
            break
        largest = max(splittable, key=lambda g: sum(j.cost for j in g))
        groups.remove(largest)
        groups.extend(_split(largest, 2))
    return groups


def _split(ordered: list[Job], count: int) -> list[list[Job]]:
    """``count`` consecutive runs of near-equal size (the first ones one longer)."""
    size, extra = divmod(len(ordered), count)
    bounds = [0]
    for k in range(count):
        bounds.append(bounds[-1] + size + (k < extra))
    return [ordered[a:b] for a, b in zip(bounds, bounds[1:])]


def kernel_representatives(groups: list[list[Job]], max_lanes: int | None = None) -> list[tuple[dict, bool]]:
    """One (scene, batched) pair per distinct compiled kernel among the tasks, by the
    schemes' own ``kernel_key``: ``batched`` where ``run_scenes`` (with ``max_lanes``) will
    give a job's batch key a block (the thesis scheme's block kernel is compiled for its N),
    and the lone kernel beside it, which a block's last fibres go on with."""
    from fibrerun.simulation import MAX_LANES, batch_key, batched_block, block_min, kernel_key, lane_blocks

    width = max_lanes or MAX_LANES
    seen: dict[tuple, tuple[dict, bool]] = {}
    for group in groups:
        sharing = Counter(batch_key(job.resolved) for job in group)
        for job in group:
            key_of_batch = batch_key(job.resolved)
            batched = key_of_batch is not None and any(
                batched_block(size, width, block_min(job.resolved))
                for size in lane_blocks(sharing[key_of_batch], width)
            )
            scene = job.resolved.scene.model_dump(mode="json")
            for kind in {batched, False}:
                seen.setdefault(kernel_key(job.resolved, kind), (scene, kind))
    return list(seen.values())


@dataclass
class CampaignRun:
    """What a campaign run did: jobs skipped (already ok), run, and their statuses; the
    campaign as it ended (a refined one grows by its rounds)."""

    skipped: int = 0
    statuses: dict[str, str] = field(default_factory=dict)
    interrupted: bool = False
    campaign: Campaign | None = None


THREADED_JOBS = 500
"""Most jobs a campaign runs on local threads rather than processes. Measured here on 2
workers (``benchmarks/bench_regimes.py``): the 200-run sweep in 8.0 s on threads, 8.9 s on
processes; 3000 runs of the regime map (5 to 30 ms each, li-euler adaptive) 38 to 40 s on
threads, 23 to 27 s on processes."""


def local_processes(jobs: int, processes: bool | None = None) -> bool:
    """Whether a local cluster for ``jobs`` jobs has worker processes (``processes`` if given)."""
    return jobs > THREADED_JOBS if processes is None else processes


class _Cluster:
    """The dask client, opened in a background thread from the first round on, and closed once."""

    def __init__(self, workers: int | None, scheduler: str | None, processes: bool | None = None):
        from dask.system import CPU_COUNT

        self.local = scheduler is None
        self._workers = workers or CPU_COUNT
        self._scheduler = scheduler
        self._choice = processes
        self._processes = False
        self._pool = ThreadPoolExecutor(1, thread_name_prefix="fibrerun-cluster")
        self._opening: Future | None = None

    def start(self, jobs: int) -> None:
        """Open the cluster for a first round of ``jobs`` jobs (later calls: nothing)."""
        if self._opening is None:
            self._processes = local_processes(jobs, self._choice)
            self._opening = self._pool.submit(self._open)

    def _open(self):
        from dask.distributed import Client, LocalCluster

        if self._scheduler:
            return Client(self._scheduler, timeout="30s"), None
        preload = {"preload": ["fibrerun.simulation"]} if self._processes else {}  # imported while the client compiles
        cluster = LocalCluster(
            n_workers=self._workers,
            threads_per_worker=1,
            processes=self._processes,
            dashboard_address=":0",
            silence_logs=logging.ERROR,
            **preload,
        )
        return Client(cluster), cluster

    @property
    def client(self):
        assert self._opening is not None, "start the cluster first"
        return self._opening.result()[0]

    @property
    def workers(self) -> int:
        """How many workers take tasks (a LocalCluster's without waiting for them to start)."""
        return self._workers if self.local else len(self.client.scheduler_info()["workers"])

    def close(self) -> None:
        opening, self._opening = self._opening, None
        self._pool.shutdown()
        if opening is not None and opening.exception() is None:
            _close(*opening.result())


def run_campaign(campaign: Campaign, store: ResultStore, **options) -> CampaignRun:
    """Run the campaign's jobs that have no ``ok`` row yet (all with ``force``); see
    ``run_campaigns`` for the options."""
    return run_campaigns([(campaign, store)], **options)[campaign.name]


def run_campaigns(
    campaigns: list[tuple[Campaign, ResultStore]],
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    processes: bool | None = None,
    force: bool = False,
    progress: bool = True,
    batch_cost: float = DEFAULT_BATCH_COST,
    max_lanes: int | None = None,
    say: Callable[[str], None] = lambda msg: tqdm.write(msg, file=sys.stderr),
) -> dict[str, CampaignRun]:
    """Run several campaigns' missing jobs on one cluster, longest first across all of them.

    A job that two campaigns share (the same scene) runs once; its row goes to each
    campaign's store. Each results folder is held for the run (``StoreBusy`` if another
    live run holds it). Without a ``scheduler``, ``workers`` local workers run the jobs:
    threads of this process or processes (``processes``; None: ``local_processes``).
    ``max_lanes`` caps the fibres of one batched kernel call (1: none batched; default
    ``fibrerun.simulation.MAX_LANES``). Returns each campaign's ``CampaignRun`` by name.
    """
    with contextlib.ExitStack() as locks:
        for root in dict.fromkeys(store.root.resolve() for _, store in campaigns):
            locks.enter_context(ResultStore(root).lock())
        return _run_locked(
            list(campaigns),
            workers=workers,
            scheduler=scheduler,
            processes=processes,
            force=force,
            progress=progress,
            batch_cost=batch_cost,
            max_lanes=max_lanes,
            say=say,
        )


def _run_locked(
    campaigns, *, workers, scheduler, processes, force, progress, batch_cost, max_lanes, say
) -> dict[str, CampaignRun]:
    """Run the missing jobs; then, for refined campaigns, each next round (``Campaign.
    refinement_jobs``) on the same cluster, until none is left or ``max_rounds`` is reached."""
    reports: dict[str, CampaignRun] = {}
    owners: dict[str, list[tuple[Campaign, ResultStore, Job]]] = {}
    for campaign, store in campaigns:
        reports[campaign.name] = CampaignRun(campaign=campaign)
        store.prepare(campaign.text)
        _add_missing(owners, campaign, store, list(campaign.jobs), reports[campaign.name], force)
    cluster = _Cluster(workers, scheduler, processes)
    try:
        rounds = 0
        while True:
            if owners:
                cluster.start(len(owners))
                if not _run_round(cluster, campaigns, owners, reports, progress, batch_cost, max_lanes, say):
                    break
            rounds += 1
            grown = _next_round(campaigns, reports, rounds, force)
            if grown is None:
                break
            owners = grown
    finally:
        cluster.close()
    for campaign, store in campaigns:
        if has_replicates(campaign):
            store.write_ensembles(ensembles(campaign, store.read()))
    return reports


def _add_missing(owners, campaign: Campaign, store: ResultStore, jobs: list[Job], report: CampaignRun, force=False):
    """Add to ``owners`` the ``jobs`` without an ``ok`` row (all with ``force``), with the
    campaign and store they belong to; count the others as skipped."""
    done = set() if force else store.ok_ids()
    for job in jobs:
        if job.id in done:
            report.skipped += 1
        else:
            owners.setdefault(job.id, []).append((campaign, store, job))


def _next_round(
    campaigns, reports, rounds: int, force: bool
) -> dict[str, list[tuple[Campaign, ResultStore, Job]]] | None:
    """Grow each refined campaign (in place in ``campaigns`` and its report) by its next round
    and return the new jobs to run: not yet done, or all with ``force`` (a forced run's rounds
    are bisected from its own new rows); none when a resumed run had them all; None when no
    campaign grows. A campaign past its ``max_rounds`` grows no more."""
    owners: dict[str, list[tuple[Campaign, ResultStore, Job]]] = {}
    grown = False
    for i, (campaign, store) in enumerate(campaigns):
        if campaign.refine is None or rounds > campaign.refine.max_rounds:
            continue
        new = campaign.refinement_jobs(store.read())
        if new:
            grown = True
            campaigns[i] = (campaign.extended(new), store)
            reports[campaign.name].campaign = campaigns[i][0]
            _add_missing(owners, campaigns[i][0], store, new, reports[campaign.name], force)
    return owners if grown else None


def _run_round(cluster: _Cluster, campaigns, owners, reports, progress, batch_cost, max_lanes, say) -> bool:
    """Run the jobs of ``owners`` on the cluster, writing each row to its campaigns' stores;
    False if interrupted."""
    from dask.distributed import as_completed

    todo = [entries[0][2] for entries in owners.values()]
    groups = batches(todo, batch_cost, cluster.workers, max_lanes)
    representatives = kernel_representatives(groups, max_lanes)
    warm_kernels(representatives)  # compile here, once: workers only load the cache
    client = cluster.client

    names = ", ".join(c.name for c, _ in campaigns)
    bar = tqdm(
        total=len(todo),
        unit="job",
        disable=not progress,
        file=sys.stderr,
        dynamic_ncols=True,
        desc=names if len(names) < 40 else f"{len(campaigns)} campaigns",
        smoothing=0.1,
    )
    failures = 0
    try:
        if not cluster.local:  # a remote cluster's workers may compile into a shared folder: one at a time
            for address in client.scheduler_info()["workers"]:
                client.run(warm_kernels, representatives, workers=[address])
        window = max(2, 2 * len(client.scheduler_info()["workers"]))
        specs = [[(j.id, j.trial, j.params, j.resolved.scene.model_dump(mode="json")) for j in g] for g in groups]
        queue = iter(specs)
        pending = as_completed()
        for spec in [s for _, s in zip(range(window), queue)]:
            pending.add(client.submit(run_batch, spec, max_lanes, pure=False, retries=1))
        for future in pending:
            rows: dict[tuple[int, int], tuple[Campaign, ResultStore, list]] = {}  # a task's rows by store, one file
            for result in future.result():
                for campaign, store, job in owners[result["row"]["job_id"]]:
                    row = {
                        **result["row"],
                        "campaign": campaign.name,
                        "params": _params_text(job.params),
                        "trial": job.trial,
                        **scene_row(job.resolved.scene),
                    }
                    rows.setdefault((id(campaign), id(store)), (campaign, store, []))[2].append(
                        (row, result["trajectory"])
                    )
                    reports[campaign.name].statuses[job.id] = row["status"]
                    if row["status"] != "ok":
                        failures += 1
                        where = f"{campaign.name} " if len(campaigns) > 1 else ""
                        say(
                            f"{row['status']}: {where}{job.trial}{' ' + row['params'] if row['params'] else ''} "
                            f"({job.id}): {row['error']}"
                        )
                bar.update(1)
                bar.set_postfix(failed=failures)
            nxt = next(queue, None)
            if nxt is not None:  # before the writing, so that no worker waits for it
                pending.add(client.submit(run_batch, nxt, max_lanes, pure=False, retries=1))
            for campaign, store, written in rows.values():
                metadata = {
                    "campaign": campaign.name,
                    "campaign_hash": campaign.hash,
                    "campaign_source": campaign.source,
                    "campaign_text": campaign.text,
                }
                store.write_rows(written, metadata)
    except KeyboardInterrupt:
        for report in reports.values():
            report.interrupted = True
        return False
    finally:
        bar.close()
    return True


def _quiet_heartbeats() -> None:
    """Worker side, as the cluster closes: a heartbeat that meets the closed scheduler is logged
    with its traceback (``Failed to communicate with scheduler during heartbeat``), which is
    shutdown, not news."""
    logging.getLogger("distributed.worker").setLevel(logging.CRITICAL)


def _close(client, cluster) -> None:
    """Close the client and a cluster of our own without the workers' shutdown tracebacks."""
    if cluster is not None:
        with contextlib.suppress(Exception):  # a client broken by Ctrl-C still closes below
            client.run(_quiet_heartbeats)
    client.close()
    if cluster is not None:
        cluster.close()


def _params_text(params: dict) -> str | None:
    return " ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in params.items()) or None
