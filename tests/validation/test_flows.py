"""Linear flows beyond the thesis's shear (issue 14, the plane): each against a closed form.

A rigid, inertialess chain of N free-draining elements turns as Jeffery's ellipsoid in any
linear flow, ``phi' = -Omega + lambda q.E.p`` with ``lambda = (N^2 - 1) / (N^2 + 3)`` (derived
in ``fibrerun.kernels.rigid``). So, with psi the angle from the stretching axis x:

- planar extension U = (x, -y): ``tan psi = tan psi0 exp(-2 lambda t)``;
- uniaxial extension U = (x, -y/2, -z/2), in the x-y plane: ``tan psi = tan psi0 exp(-3/2 lambda t)``;
- rigid rotation U = (y, -x): ``phi = phi0 + t``, and a flexible chain turns with it undeformed;
- oscillating shear, the gradient times f(t): ``phi(t) = phi_Jeffery(F(t))``, F = int f dt.
"""

import math

import numpy as np
import pytest

from fibrerun import SceneError, load_scene, run_scene
from fibrerun.physics import Jeffery, chain_axis_ratio

N = 10
LAMBDA = (N * N - 1) / (N * N + 3)
OVERDAMPED = ["drag", "stretching", "bending", "no_slip"]
RIGID = {"motion": "rigid", "effects": ["drag", "bending", "no_slip"], "integrator": {"scheme": "li-bdf2", "dt": 0.01}}


def scene(flow, k_el=1e5, t_end=2.0, tilt=10.0, **extra):
    return {
        "fibre": {"elements": N, "k_el": k_el, "Re_p": 0.01},
        "flow": flow,
        "start": {"tilt_deg": tilt, "anchor": "centred"},
        "stop": {"t_end": t_end},
        "record": {"every": 0.1},
        **extra,
    }


def end_to_end(result):
    traj = result.trajectory
    return traj.t, traj.x[:, -1] - traj.x[:, 0], traj.y[:, -1] - traj.y[:, 0]


def psi(result):
    """The angle from the x axis of the end-to-end vector, and the times."""
    t, ex, ey = end_to_end(result)
    return t, np.arctan2(ey, ex)


@pytest.mark.parametrize("flow,rate", [("planar_extension", 2.0), ("uniaxial_extension", 1.5)])
def test_a_rigid_chain_aligns_with_extension_as_jeffery(flow, rate):
    t, angle = psi(run_scene(load_scene(scene(flow, **RIGID))))
    exact = np.arctan(math.tan(math.radians(80.0)) * np.exp(-rate * LAMBDA * t))  # tilt 10 deg from +y
    assert np.max(np.abs(angle - exact)) < 1e-8
    assert angle[-1] < 0.25 * angle[0]  # it did turn towards the stretching axis


def test_a_stiff_chain_approaches_the_rigid_alignment_as_k_el_grows():
    """The chain in planar extension stretches by about 1/k_el, and turns as the rigid chain to that order."""
    rigid = psi(run_scene(load_scene(scene("planar_extension", **RIGID))))[1]
    gaps = []
    for k_el in (1e4, 1e5):
        chain = run_scene(
            load_scene(
                scene("planar_extension", k_el=k_el, effects=OVERDAMPED, integrator={"scheme": "li-bdf2", "dt": 0.0025})
            )
        )
        gaps.append(np.max(np.abs(psi(chain)[1] - rigid)))
    assert gaps[1] < 3e-4 and gaps[1] < 0.2 * gaps[0]


def test_the_thesis_scheme_in_extension_follows_the_rigid_chain_with_inertia():
    base = scene("planar_extension")
    chain = run_scene(load_scene({**base, "integrator": {"scheme": "thesis", "dt": "auto"}}))
    rigid = run_scene(load_scene({**base, "motion": "rigid", "integrator": {"scheme": "li-bdf2", "dt": 0.01}}))
    assert chain.status == "ok"
    assert np.max(np.abs(psi(chain)[1] - psi(rigid)[1])) < 2e-3  # 1/k_el stretching, the explicit step


def test_rigid_rotation_turns_any_chain_with_the_fluid():
    t, ex, ey = end_to_end(run_scene(load_scene(scene("rotation", k_el=100.0, t_end=5.0, **RIGID))))
    assert np.max(np.abs(np.unwrap(np.arctan2(ex, ey)) - (math.radians(10.0) + t))) < 1e-12
    errors = []
    for dt in (0.01, 0.005):
        soft = run_scene(
            load_scene(
                scene("rotation", k_el=100.0, t_end=5.0, effects=OVERDAMPED, integrator={"scheme": "li-bdf2", "dt": dt})
            )
        )
        t, ex, ey = end_to_end(soft)
        errors.append(np.max(np.abs(np.unwrap(np.arctan2(ex, ey)) - (math.radians(10.0) + t))))
        assert soft.summary["max_deflection"] < 1e-5 and abs(soft.summary["strain_max"]) < 1e-4  # no deformation
    assert errors[0] < 1e-3 and 3.0 < errors[0] / errors[1] < 5.0  # li-bdf2's second order


@pytest.mark.parametrize("mean", [0.0, 0.3])
def test_a_rigid_chain_in_oscillating_shear_follows_jeffery_in_the_integrated_strain(mean):
    amplitude, frequency = 1.0, 0.05
    flow = {"preset": "simple_shear", "oscillation": {"amplitude": amplitude, "frequency": frequency, "mean": mean}}
    t, ex, ey = end_to_end(run_scene(load_scene(scene(flow, t_end=60.0, tilt=0.0, **RIGID))))
    omega = 2 * math.pi * frequency
    strain = mean * t + amplitude * np.sin(omega * t) / omega
    expected = Jeffery(chain_axis_ratio(N)).phi(strain)
    assert np.max(np.abs(np.degrees(np.unwrap(np.arctan2(ex, ey))) - expected)) < 1e-6


@pytest.mark.parametrize(
    "integrator, space",
    [
        ({"scheme": "thesis", "dt": 1e-4}, {}),
        ({"scheme": "li-bdf2", "dt": 0.01}, {}),
        ({"scheme": "thesis", "dt": 1e-4}, {"space": "3d", "start": {"direction": [0.2, 1.0, 0.3]}}),
    ],
    ids=["thesis", "li-bdf2", "thesis-3d"],
)
def test_the_general_flow_code_with_the_thesis_shear_gives_its_crossings(integrator, space):
    """A modulation of 1 + 0 cos takes the general-flow kernels with U = y: they must agree to the last bit."""
    base = {
        "fibre": {"elements": N, "k_el": 1e4, "Re_p": 0.1},
        "start": "centred",
        "stop": {"angle_deg": 360},
        "integrator": integrator,
        **space,
    }
    thesis = load_scene(base)
    general = load_scene({**base, "flow": {"oscillation": {"amplitude": 0.0, "frequency": 1.0, "mean": 1.0}}})
    assert thesis.plan.flow.kind != general.plan.flow.kind
    a, b = run_scene(thesis).summary, run_scene(general).summary
    assert [a[f"t{k}"] for k in (90, 180, 270, 360)] == [b[f"t{k}"] for k in (90, 180, 270, 360)]
    assert a["centroid_lag"] is not None and b["centroid_lag"] is None  # a reading of the thesis's shear only
    assert a["max_relative_speed"] == b["max_relative_speed"]


GOOD = """fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1}
stop: {t_end: 1.0}
space: plane
flow:
"""


@pytest.mark.parametrize(
    "flow,line,key,words",
    [
        ("  gradient: [[1, 0, 0], [0, 0, 0], [0, 0, 0]]\n", 5, "flow.gradient", "trace is 1"),
        ("  gradient: [[0, 1, 0.5], [0, 0, 0], [0, 0, 0]]\n", 5, "flow.gradient", "g_xz = 0.5"),
        ("  gradient: [[0, 1], [0, 0]]\n", 5, "flow.gradient", "3x3"),
        ("  oscillation: {amplitude: 1.0}\n", 5, "flow.oscillation.frequency", "missing"),
        ("  preset: couette\n", 5, "flow.preset", "simple_shear"),
    ],
)
def test_bad_flows_name_the_line_and_key(tmp_path, flow, line, key, words):
    path = tmp_path / "scene.yaml"
    path.write_text(GOOD + flow)
    with pytest.raises(SceneError) as info:
        load_scene(path)
    assert (info.value.line, info.value.key) == (line, key) and words in info.value.message, str(info.value)
