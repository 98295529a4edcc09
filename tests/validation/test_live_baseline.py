"""Live cross-check: fibrerun against the Fortran reconstruction of the listing, run now.

Needs gfortran and the project's shared material beside the checkout
(../shared/baselines/wherrett-listing); skips, saying which is missing, without them.
The recorded numbers in tests/data/ keep the cross-check in the suite either way.
"""

import re
import shutil
import subprocess

import pytest

from fibrerun import load_scene, run_scene

from ..conftest import SHARED, TRIAL_1B, merged

SOURCE = SHARED / "baselines" / "wherrett-listing" / "fibre.f90"
pytestmark = pytest.mark.baseline


@pytest.fixture(scope="module")
def listing_binary(tmp_path_factory):
    if not SOURCE.exists():
        pytest.skip(f"the listing's reconstruction is not at {SOURCE}")
    compiler = shutil.which("gfortran")
    if compiler is None:
        pytest.skip("gfortran is not installed (apt-get install gfortran)")
    exe = tmp_path_factory.mktemp("listing") / "fibre_O3"
    subprocess.run([compiler, "-O3", "-march=native", "-o", str(exe), str(SOURCE)], check=True, timeout=120)
    return exe


def listing_crossings(exe, **keys):
    out = subprocess.run(
        [str(exe), *(f"{k}={v}" for k, v in keys.items())], capture_output=True, text=True, check=True, timeout=300
    ).stdout
    return {int(a): float(t) for a, t in re.findall(r"^t(\d+)=\s+([-0-9.]+)\s*$", out, re.M)}


CASES = {
    "sphere-centred": (
        dict(init="centred", inertia="sphere", corr=0, thomas="full", delta=1e-4),
        {"start": "centred"},
    ),
    "hollow-cylinder-kinked-corrected": (
        dict(
            init="upward",
            inertia="cylinder",
            corr=1,
            thomas="listing",
            radrat=0.6,
            rhofw=1500,
            kel=2000,
            kink=3,
            kinkfac=0.3,
            delta=5e-5,
            n=8,
        ),
        {
            "start": "upward",
            "fibre": {
                "elements": 8,
                "inertia": "cylinder",
                "wall_ratio": 0.6,
                "wall_density": 1500.0,
                "youngs_modulus": 20.0,
                "kinks": [{"at": 3 / 8, "factor": 0.3}],
            },
            "effects": TRIAL_1B["effects"] + ["angular_correction"],
            "integrator": {"tridiagonal": "listing"},
        },
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_same_crossings_as_the_listing(listing_binary, case):
    keys, overrides = CASES[case]
    ours = run_scene(load_scene(merged(merged(TRIAL_1B, integrator={"dt": keys["delta"]}), **overrides))).summary
    theirs = listing_crossings(listing_binary, amprho="wall", pi="exact", phistop=360, phievery=1, tmax=120, **keys)
    assert set(theirs) >= {90, 180, 270, 360}
    for angle in (90, 180, 270, 360):
        assert ours[f"t{angle}"] == pytest.approx(theirs[angle], abs=2e-4), angle
