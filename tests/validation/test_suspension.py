"""A suspension in the periodic box: one fibre is the lone fibre, the numbers do not depend on
the thread count, a pushed pair parts symmetrically, the dilute stress is the Jeffery-orbit
average of the rigid chain's stresslet (derived in closed form), and bad scenes are refused.

Every run here takes the one kernel of li-bdf2 in 3-D with inextensible bonds and contacts."""

import math

import numpy as np
import pandas as pd
import pytest
import yaml

from fibrerun.kernels.layout import PX, PZ
from fibrerun.observables.crossings import count_crossings
from fibrerun.observables.suspension import fibre_deflections, fibre_periods, orbit_constants
from fibrerun.scenes import SceneError
from fibrerun.scenes.resolve import load_scene
from fibrerun.simulation import Stepper
from fibrerun.simulation.placement import PlacementError, place_fibres
from fibrerun.simulation.suspension import run_suspension

EFFECTS = ["drag", "inextensible", "bending", "no_slip", "contacts"]


def scene(n=10, box=(40.0, 40.0, 40.0), t_end=2.0, dt=0.005, k_el=3000.0, **section):
    return {
        "fibre": {"elements": n, "k_el": k_el, "Re_p": 0.1},
        "space": "3d",
        "effects": EFFECTS,
        "contacts": {"friction": 0.5},
        "integrator": {"scheme": "li-bdf2", "dt": dt},
        "stop": {"t_end": t_end},
        "suspension": {"box": list(box), **({"fibres": 1} if "nL3" not in section else {}), **section},
    }


def test_one_fibre_in_the_box_is_the_lone_fibre_bit_for_bit():
    resolved = load_scene(scene(t_end=3.0, seed=4))
    alone = run_suspension(resolved)
    lone_scene = scene(t_end=3.0)
    del lone_scene["suspension"], lone_scene["contacts"]
    lone_scene["effects"] = EFFECTS[:-1]
    stepper = Stepper(load_scene(lone_scene))
    start = alone.frames[alone.frames.t == 0.0]
    stepper.state[PX : PZ + 1] = start[["x", "y", "z"]].to_numpy().T
    stepper.state[PZ + 1 : PZ + 5] = start[["qw", "qx", "qy", "qz"]].to_numpy().T
    stepper.advance(alone.summary["steps"])
    np.testing.assert_array_equal(alone.final_states[0], stepper.state)


def test_the_numbers_are_the_same_for_any_thread_count():
    resolved = load_scene(scene(nL3=12.0, seed=2, t_end=1.0))
    one, two = run_suspension(resolved, threads=1), run_suspension(resolved, threads=2)
    assert one.summary["contacts_per_fibre"] > 1.0  # they touch
    for a, b in zip(one.final_states, two.final_states):
        np.testing.assert_array_equal(a, b)
    assert one.stress.equals(two.stress)


def placement_file(folder, centres, axes=None, n=10, name="placed.csv"):
    """A placement file of straight fibres of n elements about ``centres`` along ``axes`` (x)."""
    axes = np.tile([1.0, 0.0, 0.0], (len(centres), 1)) if axes is None else np.asarray(axes)
    along = 2.0 * np.arange(n) - (n - 1.0)
    rows = [
        {"fibre": f + 1, "element": k + 1, **dict(zip("xyz", c + s * a))}
        for f, (c, a) in enumerate(zip(centres, axes))
        for k, s in enumerate(along)
    ]
    pd.DataFrame(rows).to_csv(folder / name, index=False)
    return folder / name


def test_a_frictionless_pair_pushed_together_parts_symmetrically(tmp_path):
    """Two parallel fibres along x in fluid at rest, overlapping by a tenth of a radius across
    z: the repulsion moves them apart in z by the same amount, and nothing else moves."""
    centres = np.array([[20.0, 20.0, 20.0 - 0.95], [20.0, 20.0, 20.0 + 0.95]])
    along = np.outer([1.0, 0.0, 0.0], 2.0 * np.arange(10) - 9.0)
    quiescent = {
        **scene(t_end=1.0, dt=0.002),
        "flow": "quiescent",
        "contacts": {"friction": 0.0},
        "suspension": {"box": [40.0, 40.0, 40.0], "placement": {"file": str(placement_file(tmp_path, centres))}},
    }
    run = run_suspension(load_scene(quiescent))
    lower, upper = (s[PX : PZ + 1] - c[:, None] - along for s, c in zip(run.final_states, centres))
    assert upper[2].mean() > 0.05  # they parted
    np.testing.assert_allclose(upper[2], -lower[2], rtol=1e-12)
    np.testing.assert_allclose(lower[[0, 1]], 0.0, atol=1e-12)
    np.testing.assert_allclose(upper[[0, 1]], 0.0, atol=1e-12)


def test_the_dilute_stress_is_the_rigid_chains_jeffery_average():
    """A stiff fibre alone, in the shear plane: eta_sp V averaged over whole half periods is
    the rigid free-draining chain's stresslet averaged over its orbit, 2 pi N (r_e + 2/3), with
    r_e^2 = (N^2 + 1) / 2 (derived in closed form: ``fibrerun.physics.stress``); its period,
    read from the frames, Jeffery's 2 pi (r_e + 1 / r_e)."""
    n, side = 5, 30.0
    stiff = scene(n=n, box=(side, side, side), t_end=55.0, dt=0.002, k_el=1e6, seed=3, placement="planar")
    run = run_suspension(load_scene({**stiff, "record": {"every": 0.02}}))
    ends = run.frames[run.frames.element.isin([1, n])]
    py = ends.groupby("t").y.agg(lambda v: v.iloc[-1] - v.iloc[0]).to_numpy()
    t, s = run.stress.t.to_numpy(), run.stress.eta_sp.to_numpy() * side**3
    aligned = np.nonzero(np.sign(py[1:]) != np.sign(py[:-1]))[0]
    assert len(aligned) >= 3  # whole half periods
    a, b = aligned[0], aligned[-1]
    mean = np.trapezoid(s[a : b + 1], t[a : b + 1]) / (t[b] - t[a])
    r_e = math.sqrt((n * n + 1) / 2)
    assert mean == pytest.approx(2 * math.pi * n * (r_e + 2 / 3), rel=1e-3)
    # the fibre's period read from its frames, as in a box of many: Jeffery's for r_e
    assert fibre_periods(run.frames)[0] == pytest.approx(2 * math.pi * (r_e + 1 / r_e), rel=1e-5)  # 1.4e-7 here
    assert fibre_deflections(run.frames).max() < 1e-3


@pytest.mark.parametrize(
    "change, key",
    [
        ({"suspension": {"box": [15.0, 40.0, 40.0], "fibres": 2}}, "suspension.box"),
        ({"contacts": {"friction": -0.1}}, "contacts.friction"),
        (
            {
                "integrator": {"scheme": "thesis", "dt": 1e-4},
                "effects": [*EFFECTS[:1], "inertia", "stretching", "bending", "no_slip", "contacts"],
            },
            "effects",
        ),
        ({"flow": "planar_extension"}, "flow"),
    ],
)
def test_a_scene_the_box_cannot_hold_is_refused_at_its_key(change, key):
    bad = {**scene(), **change}
    with pytest.raises(SceneError, match=key.replace(".", r"\.")):
        load_scene(bad)


def test_a_box_too_full_says_the_highest_density_reached():
    section = load_scene(scene(box=(20.0, 20.0, 20.0), nL3=40.0, clearance=0.5, attempts=50)).scene.suspension
    with pytest.raises(PlacementError, match=r"highest density reached is n L\^3 = \d"):
        place_fibres(section, 10)


def _frame(t, fibres):
    """A frames table of straight fibres given as (start, direction, elements)."""
    rows = []
    for f, (start, direction, n) in enumerate(fibres, start=1):
        for k in range(n):
            x, y, z = np.asarray(start) + 2.0 * k * np.asarray(direction)
            rows.append({"t": t, "fibre": f, "element": k + 1, "x": x, "y": y, "z": z})
    return pd.DataFrame(rows)


@pytest.mark.parametrize("z1, crossings", [(-1.0, 1), (3.0, 0)])
def test_the_crossing_count_sees_one_centreline_pass_through_another(z1, crossings):
    """Fibre 2 across fibre 1, above it, then below it (through it) or further above: one
    crossing, or none; the same with fibre 2 moved to its image across the y face."""
    box = (40.0, 40.0, 40.0)
    for shift_y in (0.0, 40.0):
        frames = pd.concat(
            [
                _frame(0.0, [((10.0, 20.0, 20.0), (1, 0, 0), 6), ((15.0, 15.0 + shift_y, 21.0), (0, 1, 0), 6)]),
                _frame(0.1, [((10.0, 20.0, 20.0), (1, 0, 0), 6), ((15.0, 15.0 + shift_y, 20.0 + z1), (0, 1, 0), 6)]),
            ]
        )
        assert count_crossings(frames, box, shear=0.0) == crossings


def test_no_fibre_passes_through_another_in_a_dense_box():
    """n L^3 = 50 (50 flexible fibres of N = 20 in a 40^3 box, friction 0.5), 20 strain units
    here, 100 for stiff and flexible fibres in the slow test below: no centreline crosses
    another between frames 0.05 apart (without the repulsion, 7 do: the next test)."""
    run = run_suspension(load_scene(_dense(3000.0, 20.0)))
    assert run.status == "ok" and run.summary["contacts_per_fibre"] > 1.0
    assert count_crossings(run.frames, (40.0, 40.0, 40.0)) == 0


@pytest.mark.slow
@pytest.mark.parametrize("k_el", [3000.0, 1e6])
def test_no_fibre_passes_through_another_in_a_dense_box_for_100_strain_units(k_el):
    run = run_suspension(load_scene(_dense(k_el, 100.0)))
    assert run.status == "ok"
    assert count_crossings(run.frames, (40.0, 40.0, 40.0)) == 0


def _dense(k_el: float, t_end: float) -> dict:
    dense = scene(n=20, t_end=t_end, dt=0.005, k_el=k_el, nL3=50.0, seed=5, clearance=0.05)
    return {**dense, "record": {"every": 0.05}}


def test_with_a_repulsion_too_weak_to_hold_them_fibres_do_cross():
    """The control of the dense test: without a repulsion that holds them, the count finds
    centrelines passing through each other within 20 strain units."""
    weak = {**_dense(3000.0, 20.0), "contacts": {"repulsion": 1e-6, "friction": 0.0}}
    assert count_crossings(run_suspension(load_scene(weak)).frames, (40.0, 40.0, 40.0)) > 0


def test_a_placement_file_with_fibres_of_another_n_is_refused_at_its_line(tmp_path):
    path = placement_file(tmp_path, [[20.0, 20.0, 18.0], [20.0, 20.0, 22.0]], n=8)
    section = {"box": [40.0, 40.0, 40.0], "placement": {"file": path.name}}
    scene_file = tmp_path / "box.yaml"
    scene_file.write_text(yaml.safe_dump({**scene(), "suspension": section}, sort_keys=False))
    line = next(k for k, text in enumerate(scene_file.read_text().splitlines(), 1) if "placement" in text)
    with pytest.raises(SceneError, match=rf"box\.yaml:{line}: suspension\.placement: .*fibres of 8 elements"):
        load_scene(scene_file)


def test_a_run_goes_on_from_the_last_frame_of_another(tmp_path):
    """A box's frames as the next run's placement file: the next run starts where the first
    ended, its M and N from the file, its identity from the numbers."""
    first = run_suspension(load_scene(scene(nL3=12.0, seed=2, t_end=0.5)))
    first.frames.to_parquet(tmp_path / "trajectory.parquet")
    section = {"box": [40.0, 40.0, 40.0], "placement": {"file": str(tmp_path / "trajectory.parquet")}}
    resolved = load_scene({**scene(t_end=0.1), "suspension": section})
    assert resolved.fibres == first.summary["fibres"]
    start = run_suspension(resolved).frames
    end = first.frames[first.frames.t == first.frames.t.max()]
    np.testing.assert_array_equal(start[start.t == 0.0][["x", "y", "z"]].to_numpy(), end[["x", "y", "z"]].to_numpy())
    moved = first.frames.assign(x=first.frames.x + 1.0)
    moved.to_parquet(tmp_path / "trajectory.parquet")
    assert load_scene({**scene(t_end=0.1), "suspension": section}).hash != resolved.hash


def _pair_placement(folder, centre, offset, n=6, name="pair.csv"):
    """Two straight fibres, the second the first inverted through ``centre`` (r -> 2c - r,
    element order reversed, so that each element keeps its axis along its bonds): in simple
    shear the pair is symmetric under that inversion, seen from the frame moving with the
    flow at c."""
    axis = np.array([1.0, 0.4, 0.6]) / np.linalg.norm([1.0, 0.4, 0.6])
    first = np.asarray(centre) + np.asarray(offset) + np.outer(2.0 * np.arange(n) - (n - 1.0), axis)
    second = (2.0 * np.asarray(centre) - first)[::-1]
    rows = [
        {"fibre": f + 1, "element": k + 1, **dict(zip("xyz", p))}
        for f, fibre in enumerate((first, second))
        for k, p in enumerate(fibre)
    ]
    pd.DataFrame(rows).to_csv(folder / name, index=False)
    return folder / name


def _pair_run(path, t_end=30.0):
    stiff = scene(n=6, t_end=t_end, dt=0.005, k_el=1e6)
    section = {"box": [60.0, 60.0, 60.0], "placement": {"file": str(path)}}
    return run_suspension(load_scene({**stiff, "suspension": section, "record": {"every": 0.5}}))


def test_two_rigid_fibres_colliding_in_shear_leave_with_the_orbit_constants_of_their_symmetry(tmp_path):
    """A head-on collision of two stiff fibres, the second the first inverted through the box's
    centre: the collision changes their orbit constants by 9 %, and they leave with equal ones,
    as the inversion demands, to round-off (1e-12 here; before the partners' velocities entered
    the stiffness's share the two parted unequal by 2e-6)."""
    run = _pair_run(_pair_placement(tmp_path, (30.0, 30.0, 30.0), (8.0, -0.6, 0.0)))
    assert run.status == "ok" and run.stress.contacts_per_fibre.max() > 5.0
    first, last = (orbit_constants(run.frames[run.frames.t == t], run.resolved.axis_ratio) for t in (0.0, 30.0))
    assert first[0] == pytest.approx(first[1], rel=1e-14)
    assert last[0] < 0.95 * first[0]  # they collided
    assert last[0] == pytest.approx(last[1], rel=1e-10)


def test_a_collision_is_the_same_at_any_height_in_the_box(tmp_path):
    """The same pair 20 a_o lower in the box, where the flow carries it 20 a_o G slower: the
    fibres' motion relative to each other is the same (Galilean invariance of the contacts)."""
    high = _pair_run(_pair_placement(tmp_path, (30.0, 30.0, 30.0), (8.0, -0.6, 0.0)), t_end=27.0)
    low = _pair_run(_pair_placement(tmp_path, (30.0, 10.0, 30.0), (8.0, -0.6, 0.0)), t_end=27.0)
    for run in (high, low):
        assert run.stress.contacts_per_fibre.max() > 5.0
    relative = [s[1][PX : PZ + 1] - s[0][PX : PZ + 1] for s in (high.final_states, low.final_states)]
    np.testing.assert_allclose(relative[0], relative[1], rtol=0, atol=1e-9)


def test_the_readings_say_none_where_they_cannot_be_read():
    """Frames 0.1 t* apart: no crossing count (a turn between frames can read as one); a fluid
    at rest: no C_I (every term of Folgar & Tucker's model vanishes). The orbit-constant
    distribution holds every fibre and frame after the transient."""
    from fibrerun.analysis.suspension import ORBIT_BINS, simulate_suspension

    sparse = simulate_suspension(load_scene({**scene(nL3=3.0, seed=1, t_end=0.5), "record": {"every": 0.1}}))
    assert sparse.summary["crossings"] is None and sparse.summary["C_I"] is not None
    distribution = sparse.summary["orbit_constant_distribution"]
    assert len(distribution) == ORBIT_BINS and sum(distribution) == pytest.approx(1.0, abs=1e-12)
    resting = simulate_suspension(load_scene({**scene(nL3=3.0, seed=1, t_end=0.5), "flow": "quiescent"}))
    assert resting.summary["C_I"] is None and resting.summary["crossings"] == 0
