"""Campaign results on disk: one row per job in a Parquet dataset, written as jobs finish.

Layout of a results folder::

    DIR/results.parquet/<job id>.parquet   a task's rows, one per job (pandas.read_parquet(DIR/results.parquet));
    DIR/results.parquet/<job id>+<k>.parquet   named by its first job, with k more
    DIR/trajectories/<job id>.parquet      recorded frames, where a scene records them
    DIR/ensembles.parquet                  a campaign with replicates: one row per ensemble
                                           (``fibrerun.campaigns.ensembles``), rewritten after each run
    DIR/campaign.yaml                      the campaign file as run

A task's rows go to one file (a file's fixed cost, about 5 ms here, once a task rather than
once a job); a job run again leaves the file of its earlier row, which is rewritten without
it. Should a crash come between the two, ``read`` keeps each job's latest row.

Every file is written by the client alone, atomically (a ``.name.tmp`` then ``os.replace``;
readers skip names starting with ``.`` or ``_``), with one explicit Arrow schema made from the typed fields: the job, the scene's parameters as
dotted columns, the run's summary (``fibrerun.simulation.summary.SUMMARY``), provenance;
units in the field metadata, the campaign's text and hash in the table metadata. A row with
a key the schema does not have is refused (``UnknownKeys``), never silently cut.
"""

from __future__ import annotations

import datetime
import json
import os
import socket
import types
import typing
import warnings
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow as pa
import pyarrow.dataset as ds
import pyarrow.parquet as pq
from pydantic import BaseModel

from fibrerun.analysis.suspension import SUSPENSION_ROW
from fibrerun.campaigns.provenance import PROVENANCE
from fibrerun.io import write_parquet_atomic, write_text_atomic
from fibrerun.scenes.schema import Scene
from fibrerun.simulation.summary import SUMMARY, Field, UnknownKeys


def _unwrap(annotation):
    """The one type a field holds (a model, int, float, ...), or ``str`` where it may hold a
    number or a word (``dt: 0.01 | auto``): such a setting is stored as written."""
    while typing.get_origin(annotation) in (typing.Union, types.UnionType, typing.Annotated):
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        if typing.get_origin(annotation) is not typing.Annotated and len(args) > 1:
            return str
        annotation = args[0]
    return annotation


def _scene_columns(model: type[BaseModel] = Scene, prefix: str = "") -> list[tuple[str, pa.DataType]]:
    """Dotted leaf columns of the scene schema, typed from the model's annotations."""
    columns = []
    for name, info in model.model_fields.items():
        annotation = _unwrap(info.annotation)
        key = prefix + name
        if isinstance(annotation, type) and issubclass(annotation, BaseModel):
            columns += _scene_columns(annotation, key + ".")
        elif annotation is int:
            columns.append((key, pa.int64()))
        elif annotation is float:
            columns.append((key, pa.float64()))
        else:  # literals, lists (effects as "a,b", kinks as JSON)
            columns.append((key, pa.string()))
    return columns


SCENE_COLUMNS = _scene_columns()
_TEXT_COLUMNS = {key for key, kind in SCENE_COLUMNS if kind == pa.string()}

SCENE_UNITS = {
    "fibre.outer_radius": "m",
    "fibre.wall_density": "kg/m^3",
    "fibre.youngs_modulus": "Pa",
    "fibre.bending_stiffness": "N m^2",
    "fibre.diameter": "m",
    "fibre.wall_thickness": "m",
    "fibre.coarseness": "kg/m",
    "fluid.viscosity": "Pa s",
    "fluid.density": "kg/m^3",
    "fluid.shear_rate": "1/s",
    "start.tilt_deg": "deg",
    "integrator.dt": "t* (or auto)",
    "stop.angle_deg": "deg",
    "stop.t_end": "t*",
    "record.every": "t*",
}

JOB: tuple[Field, ...] = (
    Field("campaign", pa.string()),
    Field("trial", pa.string()),
    Field("job_id", pa.string(), None, "the scene hash"),
    Field("status", pa.string(), None, "ok, diverged, or failed (the job raised: see error)"),
    Field("error", pa.string()),
    Field("params", pa.string(), None, "the swept values, key=value"),
)
_TS = pa.timestamp("us", tz="UTC")
TIMES: tuple[Field, ...] = (Field("started_at", _TS, "UTC"), Field("finished_at", _TS, "UTC"))


def _row_fields() -> tuple[Field, ...]:
    """A result row: the job, the scene as dotted columns, the run's summary (a lone fibre's or
    a suspension's), provenance, times."""
    fields = [*JOB, *(Field(key, kind, SCENE_UNITS.get(key)) for key, kind in SCENE_COLUMNS)]
    for column in (*SUMMARY, *SUSPENSION_ROW, *PROVENANCE, *TIMES):
        if column.name not in {f.name for f in fields}:
            fields.append(column)
    return tuple(fields)


FIELDS = _row_fields()
SCHEMA = pa.schema([f.arrow() for f in FIELDS])
OBSERVABLES = (
    "t90",
    "t180",
    "t270",
    "t360",
    "TG",
    "deflection_at_180",
    "max_deflection",
    "max_relative_speed",
    "max_tip_edge_slip_x",
    "max_profile_pct",
    "strain_min",
    "strain_max",
    "centroid_lag",
)


def scene_row(scene: Scene) -> dict[str, Any]:
    """The scene's parameters as dotted columns (lists as text)."""
    dumped = scene.model_dump(mode="json")
    row = {}
    for key, _ in SCENE_COLUMNS:
        value: Any = dumped
        for part in key.split("."):
            value = value.get(part) if isinstance(value, dict) else None
        if key == "effects":
            value = ",".join(value)
        elif isinstance(value, (list, dict)):
            value = json.dumps(value, sort_keys=True)
        elif key in _TEXT_COLUMNS and isinstance(value, (int, float)):
            value = repr(value)  # a number where a word may stand (dt: 0.01 | auto)
        row[key] = value
    return row


@dataclass
class ResultStore:
    """A campaign's results folder."""

    root: Path
    _files: dict[str, str] | None = field(default=None, init=False, repr=False, compare=False)

    @property
    def results_dir(self) -> Path:
        return self.root / "results.parquet"

    @property
    def trajectories_dir(self) -> Path:
        return self.root / "trajectories"

    @property
    def ensembles_path(self) -> Path:
        return self.root / "ensembles.parquet"

    def write_ensembles(self, table: pd.DataFrame) -> None:
        """Write the campaign's ensemble table (``fibrerun.campaigns.ensembles``) atomically."""
        write_parquet_atomic(self.ensembles_path, pa.Table.from_pandas(table, preserve_index=False))

    def prepare(self, campaign_text: str) -> None:
        self.results_dir.mkdir(parents=True, exist_ok=True)
        write_text_atomic(self.root / "campaign.yaml", campaign_text)
        for stray in self.root.rglob(".*.tmp"):  # left by a crash mid-write
            stray.unlink(missing_ok=True)

    def write(self, row: dict[str, Any], metadata: dict[str, str], trajectory: pa.Table | None = None) -> None:
        """Write one job's row (and frames) atomically; replaces an earlier row of that job."""
        self.write_rows([(row, trajectory)], metadata)

    def write_rows(self, results: list[tuple[dict[str, Any], pa.Table | None]], metadata: dict[str, str]) -> None:
        """Write jobs' rows to one file and each job's frames to its own, atomically; replaces
        earlier rows of those jobs."""
        for row, _ in results:
            unknown = set(row) - set(SCHEMA.names)
            if unknown:
                raise UnknownKeys(
                    f"the result row of job {row.get('job_id')} has keys the store does not know: "
                    f"{sorted(unknown)} (add them to fibrerun.simulation.summary.SUMMARY)"
                )
        for row, trajectory in results:
            if trajectory is not None:
                write_parquet_atomic(self.trajectories_dir / f"{row['job_id']}.parquet", trajectory)
        ids = [row["job_id"] for row, _ in results]
        rows = [{name: row.get(name) for name in SCHEMA.names} for row, _ in results]
        table = pa.Table.from_pylist(rows, schema=SCHEMA).replace_schema_metadata(metadata)
        name = f"{ids[0]}.parquet" if len(ids) == 1 else f"{ids[0]}+{len(ids) - 1}.parquet"
        files = self._where()
        earlier = {files[i] for i in ids if i in files} - {name}
        write_parquet_atomic(self.results_dir / name, table)
        for job_id in ids:
            files[job_id] = name
        for old in earlier:
            self._without(old, set(ids))

    def _where(self) -> dict[str, str]:
        """Which file holds each job's row (read once, then kept up to date by the writes)."""
        if self._files is None:
            self._files = {}
            for path in sorted(self.results_dir.glob("*.parquet")) if self.results_dir.is_dir() else []:
                if path.name.startswith((".", "_")):
                    continue
                if "+" not in path.name:  # one job's file: its name says which
                    self._files[path.stem] = path.name
                    continue
                try:
                    for job_id in pq.read_table(path, columns=["job_id"])["job_id"].to_pylist():
                        self._files[job_id] = path.name
                except (pa.ArrowException, OSError, KeyError):
                    pass  # unreadable: read() quarantines it
        return self._files

    def _without(self, name: str, ids: set[str]) -> None:
        """Rewrite result file ``name`` without the rows of ``ids`` (delete it if none is left)."""
        path = self.results_dir / name
        try:
            table = pq.read_table(path)
        except (pa.ArrowException, OSError):
            return  # unreadable: read() quarantines it; its rows are superseded anyway
        keep = [i for i, job_id in enumerate(table["job_id"].to_pylist()) if job_id not in ids]
        if keep:
            write_parquet_atomic(path, table.take(keep))
        else:
            path.unlink(missing_ok=True)

    @property
    def quarantine_dir(self) -> Path:
        return self.root / "quarantine"

    def read(self) -> pd.DataFrame:
        """All rows, one per job (an empty table with every column if nothing ran yet).

        A result file that cannot be read as a row (truncated, corrupt, not Parquet) is moved
        to ``quarantine/`` with a note of why, never deleted: its jobs then count as not done
        and run again. Columns a file lacks (an older fibrerun's) read as missing.
        """
        if not self.results_dir.is_dir():
            return SCHEMA.empty_table().to_pandas()
        try:  # the usual case, in one read
            return _latest(
                ds.dataset(self.results_dir, schema=SCHEMA, format="parquet", ignore_prefixes=[".", "_"]).to_table()
            )
        except (pa.ArrowException, OSError):
            pass
        tables = [SCHEMA.empty_table()]
        for path in sorted(self.results_dir.glob("*.parquet")):
            if path.name.startswith((".", "_")):
                continue
            try:
                table = pq.read_table(path)
                tables.append(
                    pa.table(
                        {
                            name: table[name].cast(SCHEMA.field(name).type)
                            if name in table.column_names
                            else pa.nulls(table.num_rows, SCHEMA.field(name).type)
                            for name in SCHEMA.names
                        },
                        schema=SCHEMA,
                    )
                )
            except (pa.ArrowException, OSError, KeyError) as exc:
                self.quarantine(path, f"{type(exc).__name__}: {exc}")
        return _latest(pa.concat_tables(tables))

    def quarantine(self, path: Path, why: str) -> Path:
        """Move an unreadable result file aside (``quarantine/<name>.<UTC time>``) with its reason."""
        stamp = datetime.datetime.now(datetime.UTC).strftime("%Y%m%dT%H%M%S.%fZ")
        target = self.quarantine_dir / f"{path.name}.{stamp}"
        target.parent.mkdir(parents=True, exist_ok=True)
        os.replace(path, target)
        write_text_atomic(target.with_name(target.name + ".why"), f"{path}\n{why}\n")
        warnings.warn(
            f"{path}: unreadable ({why}); moved to {target}; the jobs it held will run again",
            QuarantineWarning,
            stacklevel=2,
        )
        return target

    def quarantined(self) -> list[tuple[Path, str]]:
        """The quarantined files, each with the reason it was moved."""
        if not self.quarantine_dir.is_dir():
            return []
        return [
            (p, p.with_name(p.name + ".why").read_text(encoding="utf-8").splitlines()[-1])
            for p in sorted(self.quarantine_dir.glob("*.parquet.*"))
            if not p.name.endswith(".why")
        ]

    def ok_ids(self) -> set[str]:
        df = self.read()
        return set(df.loc[df["status"] == "ok", "job_id"])

    def lock(self) -> StoreLock:
        """Hold the folder for one campaign run (``with store.lock(): ...``)."""
        return StoreLock(self.root / ".lock")


def _latest(table: pa.Table) -> pd.DataFrame:
    """The rows as a DataFrame, each job's latest only (by ``finished_at``)."""
    df = table.to_pandas()
    if df["job_id"].is_unique:
        return df
    latest = df.sort_values("finished_at", kind="stable").drop_duplicates("job_id", keep="last")
    return latest.sort_index().reset_index(drop=True)


class QuarantineWarning(UserWarning):
    """A result file could not be read and was moved to quarantine/."""


class StoreBusy(RuntimeError):
    """Another live campaign run holds the results folder."""


@dataclass
class StoreLock:
    """An exclusive claim on a results folder: a ``.lock`` file holding the holder's host, pid
    and start time. A lock whose process is gone (same host) is stale and is taken over; any
    other is refused with ``StoreBusy`` naming its holder."""

    path: Path

    def __enter__(self) -> StoreLock:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        me = {
            "host": socket.gethostname(),
            "pid": os.getpid(),
            "since": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        }
        for _ in range(2):
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
            except FileExistsError:
                holder = self._holder()
                if holder is not None and not self._stale(holder):
                    raise StoreBusy(
                        f"{self.path.parent} is in use by pid {holder['pid']} on {holder['host']} "
                        f"since {holder['since']} (delete {self.path} if that run is gone)"
                    ) from None
                self.path.unlink(missing_ok=True)  # stale, or half-written by a run killed as it started
                continue
            with os.fdopen(fd, "w") as fh:
                json.dump(me, fh)
            return self
        raise StoreBusy(f"{self.path.parent}: another run claimed it at the same moment")

    def __exit__(self, *exc) -> None:
        self.path.unlink(missing_ok=True)

    def _holder(self) -> dict | None:
        try:
            return json.loads(self.path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None

    @staticmethod
    def _stale(holder: dict) -> bool:
        if holder.get("host") != socket.gethostname():
            return False  # cannot tell from here
        try:
            os.kill(int(holder["pid"]), 0)
        except ProcessLookupError:
            return True
        except PermissionError:
            return False
        return False


def status_report(root: Path) -> str:
    """Counts by status, each failure with its reason, quarantined files, and the total compute of a folder."""
    store = ResultStore(Path(root))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", QuarantineWarning)  # listed below instead
        df = store.read()
    counts = Counter(df["status"])
    lines = [f"{root}: {len(df)} jobs: " + (", ".join(f"{n} {s}" for s, n in sorted(counts.items())) or "none")]
    for row in df[df["status"] != "ok"].to_dict("records"):
        lines.append(f"  {row['status']:<8} {row['trial']} {row['params'] or ''} ({row['job_id']}): {row['error']}")
    for path, why in store.quarantined():
        lines.append(f"  quarantined {path}: {why}")
    lines.append(
        f"  compute: {df['wall_s'].sum():.1f} s of simulation, {int(df['element_steps'].fillna(0).sum()):.3e} element-steps, "
        f"{df['compile_s'].sum():.1f} s compiling or loading kernels"
    )
    return "\n".join(lines)
