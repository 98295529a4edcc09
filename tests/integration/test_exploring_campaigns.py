"""Campaigns that explore (``fibrerun.campaigns.design``): sampled populations are drawn as
specified and reproducibly; refinement finds a boundary by bisection, on a real cluster, and
resumes without redoing jobs."""

import math

import numpy as np
import pandas as pd
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrerun.campaigns import load_campaign
from fibrerun.campaigns.design import Refine
from fibrerun.cli import main

BASE = {
    "fibre": {"elements": 10, "k_el": 1.0e4, "Re_p": 0.01, "density_ratio": 1.5},
    "start": {"tilt_deg": 0.0, "anchor": "centred"},
    "effects": ["drag", "inextensible", "bending", "no_slip"],
    "integrator": {"scheme": "li-bdf2", "dt": 0.02},
    "stop": {"angle_deg": 360.0},
}


def write(tmp_path, spec, name="c.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def test_samples_follow_their_distributions_and_repeat_with_the_seed(tmp_path):
    (tmp_path / "n.csv").write_text("N\n10\n20\n40\n")
    spec = {
        "name": "pop",
        "base": BASE,
        "sample": {
            "n": 400,
            "seed": 7,
            "fibre.k_el": {"loguniform": [1.0e3, 1.0e5]},
            "fibre.Re_p": {"uniform": [0.01, 0.02]},
            "start.tilt_deg": {"normal": [0.0, 5.0]},
            "fibre.wall_ratio": {"lognormal": [0.3, 0.1]},
            "fibre.elements": {"table": {"file": "n.csv", "column": "N"}},
            "stop.angle_deg": {"choice": [180.0, 360.5]},
        },
    }
    campaign = load_campaign(write(tmp_path, spec))
    assert len(campaign.jobs) == 400
    draws = pd.DataFrame([job.params for job in campaign.jobs])
    assert list(draws["sample"]) == list(range(400))
    log_k = np.log10(draws["fibre.k_el"])
    assert log_k.between(3, 5).all() and abs(log_k.mean() - 4.0) < 0.1  # uniform in the log: mean 4, sd 0.58
    assert draws["fibre.Re_p"].between(0.01, 0.02).all()
    assert abs(draws["start.tilt_deg"].std() - 5.0) < 0.5
    assert abs(np.median(draws["fibre.wall_ratio"]) - 0.3) < 0.01
    assert set(draws["fibre.elements"]) == {10, 20, 40}
    assert set(draws["stop.angle_deg"]) == {180.0, 360.5} and abs((draws["stop.angle_deg"] == 180.0).mean() - 0.5) < 0.1
    # each draw reaches its scene
    assert [job.resolved.elements for job in campaign.jobs] == list(draws["fibre.elements"])
    assert [job.resolved.groups.k_el for job in campaign.jobs] == pytest.approx(list(draws["fibre.k_el"]), rel=1e-12)
    again = load_campaign(write(tmp_path, spec, "again.yaml"))
    assert [j.id for j in again.jobs] == [j.id for j in campaign.jobs]
    other = load_campaign(write(tmp_path, {**spec, "sample": {**spec["sample"], "seed": 8}}, "other.yaml"))
    assert not {j.id for j in other.jobs} & {j.id for j in campaign.jobs}


@settings(max_examples=60, deadline=None)
@given(
    st.floats(0.5, 4.0),  # log10 of where the outcome changes
    st.sampled_from(["log", "linear"]),
    st.integers(2, 12),
    st.floats(1e-3, 0.1),
)
def test_refinement_brackets_the_change_within_the_tolerance(log_edge, scale, points, tolerance):
    """Bisection on a step function: the final bracket holds the edge and is no wider than the
    tolerance, and every run was at a grid point or a midpoint of a bracket around the edge."""
    refine = Refine("fibre.k_el", 1.0, 1.0e5, points, scale, "orbit_class", tolerance)
    edge = 10.0**log_edge
    outcomes = {v: v > edge for v in refine.grid()}
    for _ in range(200):
        new = refine.next_values(list(outcomes.items()))
        if not new:
            break
        assert all(v not in outcomes for v in new)
        outcomes.update({v: v > edge for v in new})
    [(below, above, low, high)] = refine.boundaries(list(outcomes.items()))
    assert below <= edge < above and (low, high) == (False, True)
    width = above / below - 1.0 if scale == "log" else (above - below) / (1.0e5 - 1.0)
    assert width <= tolerance
    steps = math.log2((math.log(1e5) if scale == "log" else 1.0) / tolerance) + 2
    assert len(outcomes) <= points + steps


def test_a_whole_number_key_is_refined_in_whole_numbers():
    refine = Refine("fibre.elements", 4, 100, 3, "log", "orbit_class", 1e-6, whole=True)
    outcomes = {v: v >= 37 for v in refine.grid()}
    while new := refine.next_values(list(outcomes.items())):
        assert all(isinstance(v, int) for v in new)
        outcomes.update({v: v >= 37 for v in new})
    assert refine.boundaries(list(outcomes.items()))[0][:2] == (36, 37)


def test_a_refined_campaign_finds_the_end_of_rigid_rotation_on_a_cluster_and_resumes(tmp_path, capsys):
    """N = 10 across four decades of k_el: the first grid, then a midpoint per round between
    the neighbours whose class differs, until they are 10 % apart; a second run does nothing."""
    spec = {
        "name": "edge",
        "base": BASE,
        "refine": {"key": "fibre.k_el", "range": [1.0e2, 1.0e6], "points": 5, "by": "orbit_class", "tolerance": 0.1},
    }
    path, out = write(tmp_path, spec), tmp_path / "out"
    assert main(["campaign", str(path), "--out", str(out), "--workers", "2", "--no-progress"]) == 0
    rows = pd.read_parquet(out / "results.parquet").sort_values("k_el")
    assert len(rows) > 5 and (rows["status"] == "ok").all()
    classes = list(rows["orbit_class"])
    assert classes[-1] == "I rigid" and classes[0] != "I rigid"
    # the class changes only where neighbours are within the tolerance
    k = rows["k_el"].to_numpy()
    for i in range(len(classes) - 1):
        if classes[i] != classes[i + 1]:
            assert k[i + 1] / k[i] - 1.0 <= 0.1
    first = capsys.readouterr().out
    assert "wall time" in first
    assert main(["campaign", str(path), "--out", str(out), "--workers", "2", "--no-progress"]) == 0
    assert f"({len(rows)} already done, 0 run)" in capsys.readouterr().out
    assert len(pd.read_parquet(out / "results.parquet")) == len(rows)


def test_a_forced_refinement_reruns_every_round_and_a_missing_outcome_is_no_boundary(tmp_path, capsys):
    spec = {
        "name": "edge",
        "base": BASE,
        "refine": {"key": "fibre.k_el", "range": [1.0e2, 1.0e6], "points": 3, "by": "orbit_class", "tolerance": 0.5},
    }
    path, out = write(tmp_path, spec), tmp_path / "out"
    assert main(["campaign", str(path), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    runs = len(pd.read_parquet(out / "results.parquet"))
    capsys.readouterr()
    assert main(["campaign", str(path), "--out", str(out), "--workers", "1", "--no-progress", "--force"]) == 0
    assert f"(0 already done, {runs} run)" in capsys.readouterr().out
    # rows whose class is missing (NaN as pandas reads a null) are alike: nothing to bisect
    campaign = load_campaign(path)
    rows = pd.DataFrame({"job_id": [j.id for j in campaign.jobs], "status": "ok", "orbit_class": [math.nan] * 3})
    assert campaign.refinement_jobs(rows) == []


def test_a_key_is_refined_in_whole_numbers_only_if_the_schema_says_so(tmp_path):
    base = {**BASE, "start": {**BASE["start"], "tilt_deg": 0}}  # an int in the file, a float in the schema
    tilt = load_campaign(
        write(
            tmp_path,
            {"name": "t", "base": base, "refine": {"key": "start.tilt_deg", "range": [0, 0.9], "scale": "linear"}},
        )
    )
    assert not tilt.refine.whole and len(tilt.jobs) == 9
    count = load_campaign(
        write(tmp_path, {"name": "n", "base": BASE, "refine": {"key": "fibre.elements", "range": [4, 40]}}, "n.yaml")
    )
    assert count.refine.whole and all(isinstance(j.params["fibre.elements"], int) for j in count.jobs)
