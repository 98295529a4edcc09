"""The rigid motion model: the chain's limit at high k_el, Jeffery's equation without
inertia, and the choice ``motion: auto`` makes."""

import pytest

from fibrerun import SceneError, load_scene, run_scene
from fibrerun.physics import Jeffery, chain_axis_ratio
from fibrerun.scenes.resolve import RIGID_B_343


def scene(motion, n=10, k_el=1e4, re_p=0.1, **extra):
    out = {
        "fibre": {"elements": n, "k_el": k_el, "Re_p": re_p},
        "motion": motion,
        "start": "upward",
        "integrator": {"scheme": "li-bdf2", "dt": 0.0005},
        "stop": {"angle_deg": 360.0},
    }
    out.update(extra)
    return out


def test_rigid_is_the_chains_limit_at_high_stiffness():
    rigid = run_scene(load_scene(scene("rigid"))).summary
    chain = run_scene(load_scene(scene("chain", k_el=1e8))).summary
    assert rigid["motion_model"] == "rigid" and chain["motion_model"] == "chain"
    assert rigid["t90"] == pytest.approx(chain["t90"], rel=2e-4)
    assert rigid["TG"] == pytest.approx(chain["TG"], rel=2e-5)
    assert rigid["centroid_lag"] == pytest.approx(chain["centroid_lag"], rel=1e-3)


def test_rigid_without_inertia_is_jefferys():
    for n in (5, 10, 60):
        s = run_scene(load_scene(scene("rigid", n=n, effects=["drag"], start="centred"))).summary
        assert s["TG"] == pytest.approx(Jeffery(chain_axis_ratio(n)).period, rel=1e-6)


def test_rigid_lag_is_analytic():
    s = run_scene(load_scene(scene("rigid", stop={"t_end": 30.0}))).summary
    assert s["centroid_lag"] == pytest.approx(0.1 / 6.0, rel=1e-6)


def test_trial_3a_rigid():
    s = run_scene(load_scene(scene("rigid", n=60, k_el=2e6, re_p=0.15))).summary
    assert s["TG"] == pytest.approx(266.70, rel=2e-4)  # the chain's period at k_el = 2e6 (its speed: bench_effects.py)


@pytest.mark.parametrize(
    "k_el,n,kinks,effects,expected",
    [
        (1e4, 10, [], None, "rigid"),  # B = 0.62
        (500.0, 10, [], None, "chain"),  # B = 0.031
        (2e6, 60, [], None, "rigid"),  # B = 0.234
        (5e5, 60, [], None, "chain"),  # B = 0.059
        (2e6, 60, [{"at": 0.5, "factor": 0.2}], None, "chain"),
        (1e4, 10, [], ["drag", "inertia", "stretching", "bending", "no_slip", "angular_correction"], "chain"),
    ],
)
def test_auto_motion(k_el, n, kinks, effects, expected):
    extra = {"effects": effects, "integrator": {"scheme": "thesis", "dt": 1e-5}} if effects else {}
    data = scene("auto", n=n, k_el=k_el, **extra)
    data["fibre"]["kinks"] = kinks
    resolved = load_scene(data)
    model, reason = resolved.plan.motion, resolved.plan.motion_reason
    assert model == expected, reason
    stiff = resolved.bending_numbers["B_343"] >= RIGID_B_343
    if kinks:
        assert stiff and "kinked" in reason
    elif effects:
        assert stiff and "angular correction" in reason
    else:
        assert stiff == (model == "rigid") and f"{resolved.bending_numbers['B_343']:.3g}" in reason


def test_rigid_with_angular_correction_is_refused():
    with pytest.raises(SceneError, match="no angular correction"):
        load_scene(
            scene(
                "rigid",
                effects=["drag", "inertia", "stretching", "bending", "no_slip", "angular_correction"],
                integrator={"scheme": "thesis", "dt": 1e-5},
            )
        )
