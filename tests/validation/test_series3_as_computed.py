"""Series 3 as the thesis's program computed it: the printed tridiagonal routine at the thesis's dt.

The reduced, real subset CI affords: Trials 3(d) and 3(e) from ``campaigns/series3.yaml`` as they
stand (seconds each). Thesis values: Sec. 3.3.1 (fibrerun/data/thesis-reference.yaml); listing
values: the Fortran reconstruction with ``thomas=listing`` (tests/data/baseline-crossings.yaml).
"""

from pathlib import Path

import pytest
import yaml

from fibrerun import load_scene, run_scene
from fibrerun.campaigns import load_campaign
from fibrerun.reports.reference import thesis_reference

from ..conftest import ROOT

LISTING = yaml.safe_load((Path(__file__).parents[1] / "data" / "baseline-crossings.yaml").read_text())
SERIES3 = {job.trial: job for job in load_campaign(ROOT / "campaigns" / "series3.yaml").jobs}
THESIS = thesis_reference()["series3"]
INSTANTS = thesis_reference()["instants"]


@pytest.fixture(scope="module")
def as_computed():
    return {trial: run_scene(SERIES3[trial].resolved).summary for trial in ("3d", "3e")}


def test_the_thesis_trials_run_the_printed_routine_at_the_thesis_step():
    for trial, published in THESIS["trials"].items():
        integrator = SERIES3[trial].resolved.scene.integrator
        assert (integrator.scheme, integrator.tridiagonal, integrator.dt) == ("thesis", "listing", published["dt"])


@pytest.mark.parametrize("trial", ["3d", "3e"])
def test_as_computed_equals_the_listing_reconstruction(as_computed, trial):
    for angle, t in LISTING[f"trial_{trial}_listing"]["t"].items():
        assert as_computed[trial][f"t{angle}"] == pytest.approx(t, abs=5e-4), angle


def test_trial_3e_period_and_midpoint_as_published(as_computed):
    s = as_computed["3e"]
    # TG = 148 and the ends passing the midpoint at t* = 70, both printed to the unit
    assert abs(s["TG"] - THESIS["trials"]["3e"]["TG"]) < 0.5
    assert abs(s["t180"] - INSTANTS["3e_midpoint"]["t_star"]) < 0.5


def test_trial_3d_turn_within_a_percent_only_with_the_printed_routine(as_computed):
    """210 was read by eye (Sec. 3.3.1); the exact solve's first turn is 3.4 % longer."""
    published = THESIS["trials"]["3d"]["TG"]
    assert abs(as_computed["3d"]["t360"] / published - 1.0) < 0.01
    scene = SERIES3["3d"].resolved.scene.model_dump(mode="json")
    scene["integrator"]["tridiagonal"] = "exact"
    exact = run_scene(load_scene(scene)).summary
    assert abs(exact["t360"] / published - 1.0) > 0.03
