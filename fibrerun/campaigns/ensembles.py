"""Ensembles: a campaign's replicates (``replicates: K``, ``fibrerun.campaigns.spec``) aggregated.

The jobs of one ensemble share their trial and every parameter but ``replicate``: they differ
only in the seeds their scene draws from. For each numeric key of a run's summary (a lone
fibre's, ``fibrerun.simulation.summary.SUMMARY``, or a suspension's,
``fibrerun.analysis.suspension.SUSPENSION_ROW``) the ensemble's row gives, over its replicates
that ran ``ok`` and have the key (n of them, independent by construction):

- ``<key>``: the mean, x_bar = sum x_i / n;
- ``<key>_se``: its standard error, s / sqrt(n), s the sample standard deviation (n - 1 in its
  denominator);
- ``<key>_ci_low``, ``<key>_ci_high``: the 95 % confidence interval x_bar -+ t s / sqrt(n), t
  Student's 0.975 quantile for n - 1 degrees of freedom (``scipy.stats.t``), exact for normally
  distributed x_i and the usual approximation otherwise;
- ``<key>_n``: n.

With n = 1 the error and the interval are not defined (NaN). A list-valued key (``A2``, the
crossing times) is not aggregated. Each row also has ``replicates`` (the ensemble's jobs) and
``ok`` (those that ran ``ok``), so that replicates that diverged are counted, not hidden.
Units are the keys' own.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pyarrow as pa
from scipy import stats

from fibrerun.analysis.suspension import SUSPENSION_ROW
from fibrerun.campaigns.spec import REPLICATE, Campaign, Job
from fibrerun.simulation.summary import SUMMARY

CONFIDENCE = 0.95
"""The confidence level of the intervals."""

NUMERIC_KEYS: tuple[str, ...] = tuple(
    dict.fromkeys(f.name for f in (*SUMMARY, *SUSPENSION_ROW) if f.type in (pa.float64(), pa.int64()))
)
"""The summary keys an ensemble aggregates: every scalar number of a run's summary."""

STATISTICS = ("", "_se", "_ci_low", "_ci_high", "_n")
"""The suffixes of an aggregated key's columns: the mean, its standard error, the interval, n."""


def t_quantile(dof: int, confidence: float = CONFIDENCE) -> float:
    """Student's t at the two-sided ``confidence`` level for ``dof`` degrees of freedom."""
    return float(stats.t.ppf(0.5 + confidence / 2.0, dof))


def statistics(values: np.ndarray) -> tuple[float, float, float, float, int]:
    """The mean, standard error, 95 % interval and count of the finite ``values``."""
    x = values[np.isfinite(values)]
    n = len(x)
    if n == 0:
        return (np.nan, np.nan, np.nan, np.nan, 0)
    mean = float(np.mean(x))
    if n == 1:
        return (mean, np.nan, np.nan, np.nan, 1)
    se = float(np.std(x, ddof=1) / np.sqrt(n))
    half = t_quantile(n - 1) * se
    return (mean, se, mean - half, mean + half, n)


def ensemble_of(job: Job) -> tuple[str, tuple]:
    """The ensemble a job belongs to: its trial and its parameters without ``replicate``."""
    return job.trial, tuple((k, v) for k, v in job.params.items() if k != REPLICATE)


def has_replicates(campaign: Campaign) -> bool:
    return any(REPLICATE in job.params for job in campaign.jobs)


def ensembles(campaign: Campaign, rows: pd.DataFrame) -> pd.DataFrame:
    """One row per ensemble of the campaign (in the order of its first job): ``trial``, each
    parameter but ``replicate`` as a column, ``replicates``, ``ok``, and the statistics of
    every numeric summary key that some replicate has. ``rows`` are the campaign's results
    (``ResultStore.read()``)."""
    by_id = rows.set_index("job_id") if "job_id" in rows.columns else pd.DataFrame(columns=["status"])
    groups: dict[tuple[str, tuple], list[Job]] = {}
    for job in campaign.jobs:
        groups.setdefault(ensemble_of(job), []).append(job)
    table = []
    for (trial, params), jobs in groups.items():
        ids = [j.id for j in jobs if j.id in by_id.index]
        done = by_id.loc[ids]
        done = done[done["status"] == "ok"]
        row: dict = {"trial": trial, **dict(params), "replicates": len(jobs), "ok": len(done)}
        for key in NUMERIC_KEYS:
            if key in done.columns and done[key].notna().any():
                values = pd.to_numeric(done[key], errors="coerce").to_numpy(dtype=float)
                row.update(zip((key + s for s in STATISTICS), statistics(values)))
        table.append(row)
    return pd.DataFrame(table)


__all__ = ["CONFIDENCE", "NUMERIC_KEYS", "ensemble_of", "ensembles", "has_replicates", "statistics", "t_quantile"]
