"""Series 1 and the Fortran reconstruction of the listing: published and cross-checked numbers.

Thesis values: Tables 3.6, 3.7, Sec. 3.2.1 and Table E.15 (fibrerun/data/thesis-reference.yaml).
Listing values: tests/data/baseline-crossings.yaml (see the README there).
"""

from pathlib import Path

import pytest
import yaml

from fibrerun import load_scene, run_scene
from fibrerun.observables import CentroidDrift
from fibrerun.reports.reference import thesis_reference

from ..conftest import SCENES, TRIAL_1B, merged

LISTING = yaml.safe_load((Path(__file__).parents[1] / "data" / "baseline-crossings.yaml").read_text())
THESIS = thesis_reference()
ANGLES = (90, 180, 270, 360)


def crossings(summary):
    return {a: summary[f"t{a}"] for a in ANGLES if summary.get(f"t{a}") is not None}


def assert_matches_listing(summary, case, tol=2e-4):
    for angle, t in LISTING[case]["t"].items():
        assert summary[f"t{angle}"] == pytest.approx(t, abs=tol), (case, angle)


def test_trial_1b_reproduces_table_3_7_and_the_listing():
    s = run_scene(load_scene(SCENES / "trial-1b.yaml")).summary
    for angle, published in THESIS["series1"]["trial_1b"]["t"].items():
        assert s[f"t{angle}"] == pytest.approx(published, rel=5e-3), angle
    assert_matches_listing(s, "trial_1b")
    assert s["TG"] == pytest.approx(THESIS["series1"]["trial_1b"]["yamamoto_matsuoka_period"], rel=1e-3)


def test_trial_1a_needs_the_listing_solver():
    s = run_scene(load_scene(SCENES / "trial-1a.yaml")).summary
    assert s["t360"] == pytest.approx(THESIS["series1"]["trial_1a"]["t"][360], rel=5e-3)
    assert_matches_listing(s, "trial_1a_listing")
    exact = run_scene(
        load_scene(merged(load_scene(SCENES / "trial-1a.yaml").scene.model_dump(), integrator={"tridiagonal": "exact"}))
    ).summary
    assert exact["t360"] == pytest.approx(46.89, abs=0.01)  # the exact solve misses 47.4 by 1.1 %


def test_trial_1c_translates_with_the_fluid_and_lags_as_published():
    result = run_scene(load_scene(SCENES / "trial-1c.yaml"))
    s = result.summary
    drift = CentroidDrift().compute(result.trajectory)
    assert drift.speed == pytest.approx(1.0, rel=1e-9)  # one fibre length per dt* = 2
    assert drift.yc == pytest.approx(drift.yc[0], abs=1e-9)  # half a fibre length above the x axis
    published = THESIS["series1"]["trial_1c"]["translational_lag_fibre_lengths"][0.1]
    assert s["centroid_lag"] == pytest.approx(published, rel=0.03)
    # yc C_tr / (6 pi L) = Re_p / 6, less the explicit scheme's half-step lag yc dt / (2 L)
    assert s["centroid_lag"] == pytest.approx(s["Re_p"] / 6.0 - 0.5 * s["dt"] * 10 / 20, rel=1e-6)
    assert_matches_listing(s, "trial_1c")


def test_listing_reproduction_of_trial_2c():
    """With every listing option on, fibrerun reproduces the reconstruction and Table E.15's 2(c)."""
    scene = merged(
        TRIAL_1B,
        start="upward",
        fibre={"inertia": "cylinder"},
        effects=TRIAL_1B["effects"] + ["angular_correction"],
        integrator={"tridiagonal": "listing"},
        listing={"wall_mass_density": "fluid", "pi": "listing"},
    )
    s = run_scene(load_scene(scene)).summary
    assert_matches_listing(s, "trial_2c_listing_defaults")
    for angle, published in THESIS["series2"]["trials"]["2c"]["t"].items():
        assert s[f"t{angle}"] == pytest.approx(published, rel=5e-3)


def test_kinked_flexible_fibre_matches_the_listing():
    scene = merged(
        TRIAL_1B,
        start="upward",
        fibre={"elements": 12, "inertia": "cylinder", "youngs_modulus": 5.0, "kinks": [{"at": 4 / 12, "factor": 0.2}]},
        integrator={"dt": 1e-4},
    )
    assert_matches_listing(run_scene(load_scene(scene)).summary, "kinked_flexible_n12", tol=5e-4)


def test_trial_3e_matches_the_listing_and_the_eye_estimate():
    s = run_scene(load_scene(SCENES / "trial-3e.yaml")).summary
    assert_matches_listing(s, "trial_3e", tol=5e-4)
    assert s["TG"] == pytest.approx(THESIS["series3"]["trials"]["3e"]["TG"], rel=0.03)  # read off plots


def test_trial_3a_first_quarter():
    """The reduced, real subset of Trial 3(a) that the default run affords (3.3e7 steps)."""
    s = run_scene(
        load_scene(
            merged(load_scene(SCENES / "trial-3a.yaml").scene.model_dump(), stop={"angle_deg": 90.0}, record=None)
        )
    ).summary
    assert s["t90"] == pytest.approx(THESIS["series3"]["trial_3a_times"]["t"][90], rel=2e-3)
    assert_matches_listing(s, "trial_3a_to_90")


@pytest.mark.slow
def test_trial_3a_period():
    s = run_scene(load_scene(SCENES / "trial-3a.yaml")).summary
    assert s["TG"] == pytest.approx(THESIS["series3"]["trials"]["3a"]["TG"], rel=2e-3)
    for angle, published in THESIS["series3"]["trial_3a_times"]["t"].items():
        assert s[f"t{angle}"] == pytest.approx(published, rel=5e-3)
    assert s["deflection_at_180"] < THESIS["series3"]["trials"]["3a"]["deflection_at_180"]
