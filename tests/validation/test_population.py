"""A box of fibres that differ (issue 28): ``suspension.population`` draws each fibre's N and
stiffness. Checked against the box of each fibre alone (bit for bit while no contact acts), the
plain box (a population of one value is no population), and bad populations are refused at
their key."""

import numpy as np
import pandas as pd
import pytest

from fibrerun.scenes import SceneError
from fibrerun.scenes.resolve import load_scene
from fibrerun.simulation.suspension import run_suspension

EFFECTS = ["drag", "inextensible", "bending", "no_slip", "contacts"]
MIXED = {"fibre.elements": {"choice": [6, 9]}, "fibre.k_el": {"loguniform": [1.0e3, 1.0e5]}}


def box(t_end=1.0, side=120.0, **section):
    return {
        "fibre": {"elements": 8, "k_el": 3000.0, "Re_p": 0.1},
        "space": "3d",
        "effects": EFFECTS,
        "contacts": {"friction": 0.5},
        "integrator": {"scheme": "li-bdf2", "dt": 0.01},
        "stop": {"t_end": t_end},
        "record": {"every": 0.5},
        "suspension": {"box": [side, side, side], "fibres": 4, "seed": 7, **section},
    }


def test_the_fibres_take_their_drawn_n_and_stiffness_and_each_moves_as_it_would_alone(tmp_path):
    """Four fibres of N 6 or 9 and k_el drawn log-uniformly, far apart: each fibre's N, its
    constants and its bonds are its draw's, and its motion is that of a box holding it alone at
    the same start, bit for bit (no contact acts); the box's stress is the sum of theirs."""
    resolved = load_scene(box(population=MIXED))
    draws = resolved.scene.suspension.population_draws(4)
    assert {d["elements"] for d in draws} == {6, 9} and len({d["k_el"] for d in draws}) == 4
    assert [m.elements for m in resolved.members] == [d["elements"] for d in draws]
    assert [m.groups.k_el for m in resolved.members] == [d["k_el"] for d in draws]
    run = run_suspension(resolved)
    assert run.status == "ok" and run.stress.contacts_per_fibre.max() == 0.0
    assert run.summary["element_steps"] == run.summary["steps"] * sum(d["elements"] for d in draws)
    start = run.frames[run.frames.t == 0.0]
    stress = np.zeros(len(run.stress))
    for f, draw in enumerate(draws, start=1):
        mine = start[start.fibre == f]
        assert list(mine.element) == list(range(1, draw["elements"] + 1))
        mine[["element", "x", "y", "z"]].assign(fibre=1).to_parquet(tmp_path / f"f{f}.parquet")
        alone = box(placement={"file": str(tmp_path / f"f{f}.parquet")})
        alone["fibre"] = {**alone["fibre"], **draw}
        del alone["suspension"]["fibres"]
        lone = run_suspension(load_scene(alone))
        np.testing.assert_array_equal(lone.final_states[0], run.final_states[f - 1])
        stress += lone.stress.eta_sp.to_numpy()
    np.testing.assert_allclose(run.stress.eta_sp.to_numpy(), stress, rtol=1e-12, atol=1e-15)


def test_a_population_of_one_value_is_the_plain_box():
    """Drawn from the seed's own stream, a population leaves the placement as it was: one value
    for all gives the plain box's numbers, bit for bit (its hash differs: the scene says more)."""
    plain = load_scene(box(side=40.0))
    one = load_scene(box(side=40.0, population={"fibre.k_el": {"choice": [3000.0]}}))
    assert one.hash != plain.hash
    a, b = run_suspension(plain), run_suspension(one)
    for x, y in zip(a.final_states, b.final_states):
        np.testing.assert_array_equal(x, y)
    pd.testing.assert_frame_equal(a.stress, b.stress)


def test_the_draws_follow_the_seed():
    def draws(seed):
        return load_scene(box(population=MIXED, seed=seed)).scene.suspension.population_draws(4)

    assert draws(7) == draws(7) and draws(7) != draws(8)


@pytest.mark.parametrize(
    ("population", "section", "message"),
    [
        ({"k_el": {"choice": [1.0]}}, {}, "a population draws fibre keys"),
        ({"fibre.element_aspect": {"choice": [2.0]}}, {}, "every fibre of a box has the same element_aspect"),
        ({"fibre.k_el": {"uniform": [2.0, 1.0]}}, {}, r"fibre.k_el.uniform: uniform takes \[low, high\]"),
        ({"fibre.k_el": {"table": {"file": "t.csv", "column": "k"}}}, {}, "give choice"),
        ({"fibre.elements": {"uniform": [6.0, 9.0]}}, {}, "fibre.elements: Input should be a valid integer"),
        ({"fibre.elements": {"choice": [6, 70]}}, {}, "shorter than a fibre"),
        ({}, {}, "the population draws no key"),
    ],
)
def test_a_bad_population_is_refused_at_its_key(population, section, message):
    with pytest.raises(SceneError, match=r"suspension\.(population|box)") as err:
        load_scene(box(population=population, **section))
    assert err.match(message)


def test_a_drawn_n_beside_a_placement_file_is_refused(tmp_path):
    rows = [{"fibre": 1, "element": k + 1, "x": 50.0 + 2.0 * k, "y": 50.0, "z": 50.0} for k in range(8)]
    pd.DataFrame(rows).to_csv(tmp_path / "one.csv", index=False)
    scene = box(population={"fibre.elements": {"choice": [6, 9]}}, placement={"file": str(tmp_path / "one.csv")})
    del scene["suspension"]["fibres"]
    with pytest.raises(SceneError, match="a placement file fixes each fibre's N"):
        load_scene(scene)


def test_a_keys_draws_do_not_depend_on_the_other_keys_or_how_the_numbers_are_written():
    """Each key draws from its own stream: reordering the keys or adding one changes no other
    key's draws, and the same distribution written with other numerals is the same scene."""
    forward = load_scene(box(population=MIXED))
    backward = load_scene(box(population=dict(reversed(MIXED.items()))))
    assert backward.hash == forward.hash
    assert backward.scene.suspension.population_draws(4) == forward.scene.suspension.population_draws(4)
    alone = load_scene(box(population={"fibre.k_el": MIXED["fibre.k_el"]})).scene.suspension.population_draws(4)
    assert [d["k_el"] for d in alone] == [d["k_el"] for d in forward.scene.suspension.population_draws(4)]
    respelled = load_scene(box(population={**MIXED, "fibre.k_el": {"loguniform": [1000, 100000]}}))
    assert respelled.hash == forward.hash


def test_with_dt_auto_the_box_steps_at_its_most_demanding_fibres_step():
    """With inertia, dt: auto follows each fibre's drag relaxation (its Re_p): the box takes the
    smallest, and every fibre steps at it."""
    scene = box(population={"fibre.Re_p": {"choice": [0.01, 3.0]}})
    scene["effects"] = ["drag", "inertia", *EFFECTS[1:]]
    scene["integrator"] = {"scheme": "li-bdf2", "dt": "auto"}
    resolved = load_scene(scene)
    own = [m.dt for m in resolved._members(None)]
    assert len(set(own)) > 1 and resolved.dt == min(own)
    assert {m.dt for m in resolved.members} == {resolved.dt}


def test_each_fibres_orbit_constant_is_read_for_its_own_axis_ratio():
    from fibrerun.observables.suspension import orbit_constants
    from fibrerun.physics.jeffery import Jeffery, axis_angles

    rng = np.random.default_rng(3)
    axes = rng.normal(size=(3, 3))
    rows = [
        {"t": 0.0, "fibre": f + 1, "element": k + 1, **dict(zip("xyz", (2 * k - 1) * axes[f]))}
        for f in range(3)
        for k in range(2)
    ]
    ratios = [2.0, 5.0, 9.0]
    c = orbit_constants(pd.DataFrame(rows), ratios)
    p = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    theta, phi = axis_angles(p[:, 0], p[:, 1], p[:, 2])
    expected = [Jeffery(r).orbit_constant(theta[f], phi[f]) for f, r in enumerate(ratios)]
    np.testing.assert_allclose(c, expected, rtol=1e-14)
    assert not np.allclose(c, orbit_constants(pd.DataFrame(rows), ratios[0]))


def test_a_bad_population_in_a_file_names_its_line(tmp_path):
    import yaml

    path = tmp_path / "box.yaml"
    path.write_text(yaml.safe_dump(box(population={"fibre.k_el": {"normal": [1.0, -1.0]}}), sort_keys=False))
    line = next(i for i, text in enumerate(path.read_text().splitlines(), 1) if "population" in text)
    with pytest.raises(SceneError, match=rf"box\.yaml:{line}: suspension\.population: .*normal takes"):
        load_scene(path)


def test_the_cli_says_what_the_population_drew(tmp_path, capsys):
    import yaml

    from fibrerun.cli import main

    path = tmp_path / "box.yaml"
    path.write_text(yaml.safe_dump(box(t_end=0.1, population=MIXED), sort_keys=False))
    assert main(["run", str(path)]) == 0
    fibres = load_scene(path).population_fibres
    n = sorted({f.elements for f in fibres})
    assert f"a population: elements {n[0]} to {n[-1]}, k_el " in capsys.readouterr().out
