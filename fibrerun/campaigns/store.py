"""Campaign results on disk: one row per job in a Parquet dataset, written as jobs finish.

Layout of a results folder::

    DIR/results.parquet/<job id>.parquet   one row each (pandas.read_parquet(DIR/results.parquet))
    DIR/trajectories/<job id>.parquet      recorded frames, where a scene records them
    DIR/campaign.yaml                      the campaign file as run

Every file is written by the client alone, atomically (a ``.name.tmp`` then ``os.replace``;
readers skip names starting with ``.`` or ``_``), with one explicit Arrow schema: scene
parameters as dotted columns, the dimensionless groups, the observables of
``fibrerun run --json``, run facts and provenance; units in the field metadata, the
campaign's text and hash in the table metadata.
"""

from __future__ import annotations

import json
import types
import typing
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow as pa
import pyarrow.dataset as ds
from pydantic import BaseModel

from fibrerun.io import write_parquet_atomic, write_text_atomic
from fibrerun.scenes.schema import Scene


def _unwrap(annotation):
    while typing.get_origin(annotation) in (typing.Union, types.UnionType, typing.Annotated):
        annotation = next(a for a in typing.get_args(annotation) if a is not type(None))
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

UNITS = {
    "fibre.outer_radius": "m", "fibre.wall_density": "kg/m^3", "fibre.youngs_modulus": "Pa",
    "fluid.viscosity": "Pa s", "fluid.density": "kg/m^3", "fluid.shear_rate": "1/s",
    "start.tilt_deg": "deg", "integrator.dt": "t*", "stop.angle_deg": "deg", "stop.t_end": "t*", "record.every": "t*",
    **{f"t{a}": "t*" for a in range(90, 721, 90)}, "TG": "t*", "t_final": "t*",
    "deflection_at_180": "fibre lengths", "max_deflection": "fibre lengths", "centroid_lag": "fibre lengths",
    "max_relative_speed": "a_o G", "max_tip_edge_slip_x": "a_o G", "max_profile_pct": "% of fibre length", "strain_min": "1", "strain_max": "1",
    "quadrant_times": "t*", "deflection_at_crossings": "fibre lengths", "dt": "t*", "stable_dt": "t*",
    "adaptive_tol": "fibre lengths", "wall_s": "s (a batched fibre's share of its batch)", "compile_s": "s", "element_steps": "element-steps",
    "lanes": "fibres advanced together",
}

_F, _I, _S = pa.float64(), pa.int64(), pa.string()
_TS = pa.timestamp("us", tz="UTC")
COLUMNS: list[tuple[str, pa.DataType]] = [
    ("campaign", _S), ("trial", _S), ("job_id", _S), ("status", _S), ("error", _S), ("params", _S),
    *SCENE_COLUMNS,
    ("N", _I), ("k_el", _F), ("Re_p", _F), ("wall_ratio", _F), ("density_ratio", _F),
    ("C_tr", _F), ("C_rot", _F), ("k_s", _F), ("k_b", _F), ("B_342", _F), ("B_343", _F),
    ("t90", _F), ("t180", _F), ("t270", _F), ("t360", _F), ("t450", _F), ("t540", _F), ("t630", _F), ("t720", _F),
    ("TG", _F), ("quadrant_times", pa.list_(_F)),
    ("deflection_at_180", _F), ("deflection_at_crossings", pa.list_(_F)), ("max_deflection", _F), ("max_relative_speed", _F),
    ("max_tip_edge_slip_x", _F), ("max_profile_pct", _F),
    ("strain_min", _F), ("strain_max", _F), ("centroid_lag", _F), ("t_final", _F), ("stop_reason", _S),
    ("scheme", _S), ("motion_model", _S), ("motion_reason", _S), ("dt", _F), ("adaptive_tol", _F), ("stable_dt", _F),
    ("steps", _I), ("steps_rejected", _I), ("element_steps", _I), ("wall_s", _F), ("compile_s", _F), ("lanes", _I),
    ("fibrerun_version", _S), ("model_version", _S), ("fibrerun_commit", _S), ("numba_version", _S), ("numpy_version", _S),
    ("python_version", _S), ("platform", _S), ("host", _S), ("started_at", _TS), ("finished_at", _TS),
]
SCHEMA = pa.schema([pa.field(n, t, metadata={"unit": UNITS[n]} if n in UNITS else None) for n, t in COLUMNS])
OBSERVABLES = ("t90", "t180", "t270", "t360", "TG", "deflection_at_180", "max_deflection", "max_relative_speed",
               "max_tip_edge_slip_x", "max_profile_pct", "strain_min", "strain_max", "centroid_lag")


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
        row[key] = value
    return row


@dataclass
class ResultStore:
    """A campaign's results folder."""

    root: Path

    @property
    def results_dir(self) -> Path:
        return self.root / "results.parquet"

    @property
    def trajectories_dir(self) -> Path:
        return self.root / "trajectories"

    def prepare(self, campaign_text: str) -> None:
        self.results_dir.mkdir(parents=True, exist_ok=True)
        write_text_atomic(self.root / "campaign.yaml", campaign_text)
        for stray in self.root.rglob(".*.tmp"):  # left by a crash mid-write
            stray.unlink(missing_ok=True)

    def write(self, row: dict[str, Any], metadata: dict[str, str], trajectory: pa.Table | None = None) -> None:
        """Write one job's row (and frames) atomically; replaces an earlier row of that job."""
        if trajectory is not None:
            write_parquet_atomic(self.trajectories_dir / f"{row['job_id']}.parquet", trajectory)
        full = {name: row.get(name) for name in SCHEMA.names}
        table = pa.Table.from_pylist([full], schema=SCHEMA).replace_schema_metadata(metadata)
        write_parquet_atomic(self.results_dir / f"{row['job_id']}.parquet", table)

    def read(self) -> pd.DataFrame:
        """All rows, one per job (an empty table with every column if nothing ran yet)."""
        if not self.results_dir.is_dir():
            return SCHEMA.empty_table().to_pandas()
        dataset = ds.dataset(self.results_dir, schema=SCHEMA, format="parquet", ignore_prefixes=[".", "_"])
        return dataset.to_table().to_pandas()

    def ok_ids(self) -> set[str]:
        df = self.read()
        return set(df.loc[df["status"] == "ok", "job_id"])


def status_report(root: Path) -> str:
    """Counts by status, each failure with its reason, and the total compute of a folder."""
    df = ResultStore(Path(root)).read()
    counts = Counter(df["status"])
    lines = [f"{root}: {len(df)} jobs: " + (", ".join(f"{n} {s}" for s, n in sorted(counts.items())) or "none")]
    for row in df[df["status"] != "ok"].itertuples():
        lines.append(f"  {row.status:<8} {row.trial} {row.params or ''} ({row.job_id}): {row.error}")
    lines.append(f"  compute: {df['wall_s'].sum():.1f} s of simulation, {int(df['element_steps'].fillna(0).sum()):.3e} element-steps, "
                 f"{df['compile_s'].sum():.1f} s compiling or loading kernels")
    return "\n".join(lines)
