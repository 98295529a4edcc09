"""Campaign files: a base scene, named trials and/or a sweep, expanded into validated jobs.

```yaml
name: series3
description: Thesis Series 3, N = 60, k_el from 2e6 to 1e4
base: {fibre: {...}, fluid: {...}, integrator: {scheme: thesis, dt: 1.0e-5}, ...}
trials:                       # named overrides of the base (deep-merged)
  3a: {fibre: {youngs_modulus: 2.0e6}, integrator: {dt: 2.0e-6}}
sweep:                        # dotted keys; a list, {range: [start, stop, step]} (stop included),
  fibre.wall_ratio: [0.0, 0.5]          # {linspace: [from, to, count]}, {logspace: [from, to, count]}
sweep_mode: product           # or zip (all sweeps the same length)
sample: {n: 100, seed: 1, fibre.k_el: {loguniform: [1e3, 1e6]}}   # fibrerun.campaigns.design
refine: {key: fibre.k_el, range: [1e2, 1e6], by: orbit_class}     # ditto
replicates: 10                # each job run 10 times, each with its own seeds
max_jobs: 100000              # the most jobs the file may expand to
```

Each trial is crossed with the sweep, the samples and the refinement's first grid; with none of
them, the base is the one job. ``replicates: K`` makes each of those K jobs that differ only in
the seeds the scene draws from (``fibrerun.physics.capabilities.seed_keys``: a suspension's
placement), each seed derived from the identity of the job without replicates and the
replicate's index (``replicate_seed``), so that adding replicates later adds jobs and changes none of the
earlier ones; ``fibrerun.campaigns.ensembles`` aggregates them. A refined campaign grows as its jobs finish
(``Campaign.refinement_jobs``). A job's id is
the hash of its canonical validated scene and the model version, so ``1e-3`` and
``0.001`` are the same job. Errors name the campaign file, the line and the key as it
stands in the campaign (``trials.3a.fibre.youngs_modulus``).
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from fibrerun.campaigns.design import MAX_JOBS, Refine, parse_refine, parse_sample
from fibrerun.physics.capabilities import conflict, cost_factor, seed_keys
from fibrerun.scenes.resolve import ResolvedScene, resolve_scene, scene_hash, validate_scene
from fibrerun.scenes.yamlio import Located, SceneError, load_yaml_file

TOP_KEYS = (
    "name",
    "description",
    "base",
    "trials",
    "sweep",
    "sweep_mode",
    "sample",
    "refine",
    "replicates",
    "max_jobs",
)
REPLICATE = "replicate"
"""The parameter that numbers a job's replicates (0 ... K - 1)."""
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


@dataclass(frozen=True)
class Job:
    """One simulation of a campaign: its id, trial, swept values and resolved scene."""

    id: str
    trial: str
    params: dict[str, Any]
    resolved: ResolvedScene

    @property
    def label(self) -> str:
        """The trial, with its swept values where the campaign sweeps (``3d start.tilt_deg=30``)."""
        return " ".join(
            [self.trial, *(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in self.params.items())]
        )

    @property
    def cost(self) -> float:
        """Estimated element-steps (of all a suspension's fibres), weighed by the cost of what runs (``fibrerun.physics.
        capabilities``), for ordering and batching."""
        return (
            self.resolved.estimated_steps
            * self.resolved.elements
            * self.resolved.fibres
            * cost_factor(self.resolved.plan.on, self.resolved.elements)
        )


@dataclass(frozen=True)
class Campaign:
    name: str
    description: str
    source: str
    text: str
    jobs: tuple[Job, ...]
    refine: Refine | None = None
    build: Callable[[str, dict], Job] | None = field(default=None, compare=False, repr=False)

    @property
    def hash(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()[:16]

    def refinement_jobs(self, rows: pd.DataFrame) -> list[Job]:
        """The next round of a refined campaign, from its results so far (``store.read()``):
        for each trial, sweep point and sample whose jobs have all run, a job at the midpoint of
        every pair of neighbours along the refined key whose outcome differs (``Refine``)."""
        if self.refine is None or self.build is None:
            return []
        r = self.refine
        outcome = {  # a missing value (NaN as pandas reads it) is None, equal to another missing one
            row["job_id"]: (None if pd.isna(row[r.by]) else row[r.by]) if row["status"] == "ok" else row["status"]
            for row in rows.to_dict("records")
        }
        groups: dict[tuple, list[Job]] = {}
        for job in self.jobs:
            rest = tuple((k, v) for k, v in job.params.items() if k != r.key)
            groups.setdefault((job.trial, rest), []).append(job)
        known, new = {j.id for j in self.jobs}, []
        for (trial, rest), jobs in groups.items():
            if any(j.id not in outcome for j in jobs):
                continue
            for value in r.next_values([(j.params[r.key], outcome[j.id]) for j in jobs]):
                job = self.build(trial, {**dict(rest), r.key: value})
                if job.id not in known:
                    known.add(job.id)
                    new.append(job)
        return new

    def grown(self, rows: pd.DataFrame) -> Campaign:
        """A refined campaign as far as its results ``rows`` take it: each next round added
        while the one before has all its rows (the last round added may lack some)."""
        campaign, done = self, set(rows["job_id"])
        for _ in range(self.refine.max_rounds if self.refine else 0):
            new = campaign.refinement_jobs(rows)
            if not new:
                break
            campaign = campaign.extended(new)
            if any(job.id not in done for job in new):
                break
        return campaign

    def extended(self, jobs: list[Job]) -> Campaign:
        return Campaign(
            self.name, self.description, self.source, self.text, self.jobs + tuple(jobs), self.refine, self.build
        )

    def with_integrator(self, scheme: str, dt: float | str | None = None) -> tuple[Campaign, list[str]]:
        """The campaign with every job's integrator set to ``scheme`` (and ``dt``, if given),
        named ``<name>.<scheme>``; returns it and the trials kept on their own integrator
        because ``scheme`` cannot run their effects (``fibrerun.physics.capabilities``: the angular
        correction is the thesis scheme's). The listing's tridiagonal routine is the thesis
        scheme's no-slip solve: on an implicit scheme the no-slip condition holds exactly, so
        such a job moves with an exact solve."""
        if self.refine is not None:
            raise ValueError(
                f"{self.source}: --scheme does not combine with refine: set the integrator in the campaign"
            )
        jobs, kept = [], []
        for job in self.jobs:
            scene = job.resolved.scene.model_dump(mode="json")
            plan = job.resolved.plan
            if conflict([r for r in plan.on if r != "listing"], scheme, plan.space, plan.motion):
                jobs.append(job)
                kept.append(job.trial)
                continue
            moved = {"scheme": scheme, **({"dt": dt} if dt is not None else {})}
            if scheme != "thesis":
                moved["tridiagonal"] = "exact"
            scene["integrator"] = {**scene["integrator"], **moved}
            resolved = resolve_scene(validate_scene(Located(data=scene, source=f"{self.source} (--scheme {scheme})")))
            jobs.append(Job(id=resolved.hash, trial=job.trial, params=job.params, resolved=resolved))
        note = f"\n# run with --scheme {scheme}" + (f" --dt {dt}" if dt is not None else "") + "\n"
        return Campaign(f"{self.name}.{scheme}", self.description, self.source, self.text + note, tuple(jobs)), kept


def replicate_seed(identity: str, key: str, replicate: int) -> int:
    """The seed ``key`` of replicate ``replicate`` of the job whose scene without replicates has
    ``identity`` (``scene_hash(scene, versioned=False)``: the same across model versions, so
    that replicates stay paired when the model changes): 63 bits of SHA-256 of the three, so
    replicates never share a stream, and a replicate's seed does not depend on how many there
    are. A seed written in the base or a trial enters the identity (it changes every replicate's
    seed) and is not used itself."""
    digest = hashlib.sha256(f"{identity}:{key}:{replicate}".encode()).digest()
    return int.from_bytes(digest[:8], "big") >> 1


def _replicates(located: Located, data: dict, refine: Refine | None) -> int:
    """The ``replicates:`` count (1 without the key); refused beside ``refine``."""
    count = data.get("replicates", 1)
    if not (isinstance(count, int) and not isinstance(count, bool) and count >= 1):
        raise located.error(("replicates",), f"expected a whole number >= 1, got {count!r}")
    if "replicates" in data and refine is not None:
        raise located.error(
            ("replicates",), "refine bisects between single outcomes, and replicates give several: not both"
        )
    return count


def _sweep_values(located: Located, key: str, spec: Any) -> list:
    path = ("sweep", key)
    if isinstance(spec, list):
        values = spec
    elif isinstance(spec, dict) and len(spec) == 1 and next(iter(spec)) in ("range", "linspace", "logspace"):
        kind, args = next(iter(spec.items()))
        if not (
            isinstance(args, list)
            and len(args) == 3
            and all(isinstance(a, (int, float)) and not isinstance(a, bool) for a in args)
        ):
            raise located.error(path + (kind,), f"{kind} takes three numbers, got {args!r}")
        a, b, c = (float(v) for v in args)
        if kind == "range":
            if c == 0.0 or (b - a) / c < 0:
                raise located.error(path + (kind,), f"range [start, stop, step] never reaches stop: {args!r}")
            count = math.floor((b - a) / c + 1e-9) + 1
            values = [a + i * c for i in range(count)]
        else:
            if c != int(c) or c < 1:
                raise located.error(path + (kind,), f"the count must be a whole number >= 1, got {args[2]!r}")
            if kind == "logspace" and (a <= 0 or b <= 0):
                raise located.error(path + (kind,), f"logspace needs positive ends, got {args!r}")
            values = list(np.geomspace(a, b, int(c)) if kind == "logspace" else np.linspace(a, b, int(c)))
            values = [float(v) for v in values]
    else:
        raise located.error(
            path, f"expected a list of values or {{range|linspace|logspace: [a, b, c]}}, got {type(spec).__name__}"
        )
    if not values:
        raise located.error(path, "the sweep is empty")
    if any(isinstance(v, (dict, list)) for v in values):
        raise located.error(path, "sweep values must be plain values")
    return values


def _set_dotted(located: Located, scene: dict, key: str, value: Any, origin: tuple) -> None:
    parts = key.split(".")
    node = scene
    for i, part in enumerate(parts[:-1]):
        child = node.setdefault(part, {})
        if not isinstance(child, dict):
            raise located.error(origin, f"cannot set {key}: {'.'.join(parts[: i + 1])} is {child!r}, not a mapping")
        node = child
    node[parts[-1]] = value


def _deep_merge(base: dict, override: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in override.items():
        out[k] = _deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


def _origin(located: Located, prefix: tuple, into: Located) -> None:
    """Map the campaign's lines under ``prefix`` onto scene paths of ``into``."""
    for path, line in located.lines.items():
        if path[: len(prefix)] == prefix and len(path) > len(prefix):
            into.lines[path[len(prefix) :]] = line
            into.names[path[len(prefix) :]] = located.key_of(path)


def expand(located: Located) -> Campaign:
    """Validate a campaign file and expand it into jobs (validated, resolved scenes)."""
    data = located.data
    if not isinstance(data, dict):
        raise located.error((), f"a campaign must be a mapping, got {type(data).__name__}")
    for key in data:
        if key not in TOP_KEYS:
            raise located.error((key,), f"unknown key (allowed: {', '.join(TOP_KEYS)})")
    for key in ("name", "base"):
        if key not in data:
            raise located.error((key,), "missing: this key is required")
    name = data["name"]
    if not isinstance(name, str) or not NAME.match(name):
        raise located.error(("name",), f"expected a name of letters, digits, '_', '.', '-', got {name!r}")
    description = data.get("description", "")
    if not isinstance(description, str):
        raise located.error(("description",), f"expected text, got {description!r}")
    base = data["base"]
    if not isinstance(base, dict):
        raise located.error(("base",), f"expected a scene mapping, got {type(base).__name__}")
    trials = data.get("trials")
    if trials is None:
        trials = {}
        trial_names = ["base"]
    elif not isinstance(trials, dict) or not trials:
        raise located.error(("trials",), "expected a non-empty mapping of trial names to overrides")
    else:
        trials = {str(name): override for name, override in trials.items()}
        trial_names = list(trials)
        for trial, override in trials.items():
            if not isinstance(override, dict):
                raise located.error(
                    ("trials", trial), f"expected a mapping of overrides, got {type(override).__name__}"
                )
    sweep = data.get("sweep") or {}
    if "sweep" in data and (not isinstance(data["sweep"], dict) or not data["sweep"]):
        raise located.error(("sweep",), "expected a non-empty mapping of dotted keys to values")
    mode = data.get("sweep_mode", "product")
    if mode not in ("product", "zip"):
        raise located.error(("sweep_mode",), f"expected product or zip, got {mode!r}")
    axes = {key: _sweep_values(located, str(key), spec) for key, spec in sweep.items()}
    if mode == "zip" and len({len(v) for v in axes.values()}) > 1:
        lengths = ", ".join(f"{k}: {len(v)}" for k, v in axes.items())
        raise located.error(("sweep_mode",), f"zip needs sweeps of one length, got {lengths}")
    combos = list(zip(*axes.values()) if mode == "zip" else itertools.product(*axes.values())) if axes else [()]
    sample = parse_sample(located, data["sample"]) if "sample" in data else None
    refine = parse_refine(located, data["refine"], base) if "refine" in data else None
    limit = data.get("max_jobs", MAX_JOBS)
    if not (isinstance(limit, int) and not isinstance(limit, bool) and limit >= 1):
        raise located.error(("max_jobs",), f"expected a whole number >= 1, got {limit!r}")
    draws = sample.draws() if sample else [{}]
    grid = refine.grid() if refine else [None]
    replicates = _replicates(located, data, refine)
    count = len(trial_names) * len(combos) * len(draws) * len(grid) * replicates
    if count > limit:
        where = (
            ("replicates",)
            if replicates > 1
            else ("sample", "n")
            if sample
            else (("refine", "points") if refine else ("sweep",))
        )
        raise located.error(where, f"the campaign expands to {count} jobs, above max_jobs = {limit}")

    def build(trial: str, params: dict) -> Job:
        scene = _deep_merge(base, trials.get(trial, {}))
        at = Located(data=scene, source=located.source)
        at.lines[()] = located.lines.get(("base",), 1)
        at.names[()] = "base"
        _origin(located, ("base",), at)
        if trial in trials:
            at.lines[()] = located.lines[("trials", trial)]
            at.names[()] = f"trials.{trial}"
            _origin(located, ("trials", trial), at)
        for key, value in params.items():
            origin = (
                ("sweep", key)
                if key in axes
                else ("refine", "key")
                if refine and key == refine.key
                else ("sample", key)
            )
            if key in ("sample", REPLICATE):
                continue
            _set_dotted(located, scene, key, value, origin)
            path = tuple(key.split("."))
            at.lines[path] = located.lines[origin]
            at.names[path] = ".".join(origin)
        if REPLICATE in params:
            _seed(at, trial, params)
        resolved = resolve_scene(validate_scene(at))
        return Job(id=resolved.hash, trial=trial, params=params, resolved=resolved)

    origins: dict[tuple, tuple[tuple[str, ...], str]] = {}  # a point's seed keys and identity, once

    def _seed(at: Located, trial: str, params: dict) -> None:
        """Set each seed of the scene ``at`` for the replicate ``params`` names."""
        point = (trial, tuple((k, v) for k, v in params.items() if k != REPLICATE))
        if point not in origins:
            alone = resolve_scene(validate_scene(at))
            keys = seed_keys(alone.plan.on)
            if not keys:
                raise located.error(
                    ("replicates",),
                    "replicates need a seed source, and this scene draws nothing at random "
                    "(a suspension's placement does): its replicates would all be the same run",
                )
            for key in keys:
                if key in params_keys:
                    raise located.error(("replicates",), f"replicates set {key}: do not sweep or sample it as well")
            origins[point] = keys, scene_hash(alone.scene, versioned=False)
        keys, identity = origins[point]
        for key in keys:
            _set_dotted(located, at.data, key, replicate_seed(identity, key, params[REPLICATE]), ("replicates",))
            at.lines[tuple(key.split("."))] = located.lines[("replicates",)]
            at.names[tuple(key.split("."))] = "replicates"

    params_keys = {*axes, *(sample.distributions if sample else ()), *((refine.key,) if refine else ())}
    jobs: list[Job] = []
    seen: dict[str, str] = {}
    for trial in trial_names:
        for combo in combos:
            for draw in draws:
                for value in grid:
                    for replicate in range(replicates):
                        params = {
                            **dict(zip(axes, combo)),
                            **draw,
                            **({refine.key: value} if refine else {}),
                            **({REPLICATE: replicate} if "replicates" in data else {}),
                        }
                        job = build(trial, params)
                        if job.id in seen:
                            where = ("sweep",) if params and trial == seen[job.id].split(" ")[0] else ("trials", trial)
                            raise located.error(
                                where, f"{job.label} is the same scene as {seen[job.id]} (job {job.id})"
                            )
                        seen[job.id] = job.label
                        jobs.append(job)
    return Campaign(name, description, located.source, "", tuple(jobs), refine, build)


def load_campaign(path: str | Path) -> Campaign:
    """Read, validate and expand a campaign file; errors are SceneError (file:line: key)."""
    located = load_yaml_file(path)
    campaign = expand(located)
    text = Path(path).read_text(encoding="utf-8")
    return Campaign(
        campaign.name, campaign.description, campaign.source, text, campaign.jobs, campaign.refine, campaign.build
    )


__all__ = ["REPLICATE", "Campaign", "Job", "SceneError", "expand", "load_campaign", "replicate_seed"]
