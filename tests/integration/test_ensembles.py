"""Replicates and their ensembles (issues 28 and 30): ``replicates: K`` expands a job into K
seeded jobs, and the campaign's ensemble table gives each numeric key's mean, standard error and
95 % interval."""

import math

import numpy as np
import pandas as pd
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrerun.campaigns import load_campaign
from fibrerun.campaigns.ensembles import ensembles, statistics, t_quantile
from fibrerun.campaigns.spec import replicate_seed
from fibrerun.cli import main
from fibrerun.scenes import SceneError
from fibrerun.scenes.resolve import scene_hash

BOX = {
    "fibre": {"elements": 10, "k_el": 3000.0, "Re_p": 0.1},
    "space": "3d",
    "effects": ["drag", "inextensible", "bending", "no_slip", "contacts"],
    "contacts": {"friction": 0.5},
    "suspension": {"fibres": 8, "nL3": 4.0},
    "integrator": {"scheme": "li-bdf2", "dt": 0.01},
    "stop": {"t_end": 0.5},
}

LONE = {k: v for k, v in BOX.items() if k not in ("suspension", "contacts")} | {"effects": BOX["effects"][:-1]}


def write(tmp_path, spec, name="campaign.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def boxes(replicates, **extra):
    return {"name": "boxes", "base": BOX, "sweep": {"contacts.friction": [0.0, 0.5]}, "replicates": replicates, **extra}


def test_student_t_quantiles_are_the_tabulated_ones():
    """t_0.975 for 1, 2, 4 and 30 degrees of freedom, from a printed table (four figures), and the
    normal limit 1.95996."""
    for dof, tabulated in ((1, 12.706), (2, 4.303), (4, 2.776), (30, 2.042)):
        assert t_quantile(dof) == pytest.approx(tabulated, abs=6e-4)
    assert t_quantile(10**7) == pytest.approx(1.959964, abs=1e-5)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=2, max_size=40))
def test_statistics_are_the_textbook_ones(values):
    """The mean, s / sqrt(n) with n - 1 in s, and mean -+ t s / sqrt(n), against plain NumPy."""
    x = np.array(values)
    mean, se, low, high, n = statistics(np.append(x, [np.nan, np.inf]))  # non-finite values are left out
    assert n == len(x)
    assert mean == pytest.approx(np.mean(x), rel=1e-12, abs=1e-9)
    s = math.sqrt(sum((v - np.mean(x)) ** 2 for v in x) / (len(x) - 1))
    assert se == pytest.approx(s / math.sqrt(len(x)), rel=1e-9, abs=1e-9)
    assert high - mean == pytest.approx(mean - low, rel=1e-9, abs=1e-6)
    assert high - mean == pytest.approx(t_quantile(len(x) - 1) * se, rel=1e-9, abs=1e-9)


def test_one_replicate_has_a_mean_and_no_interval():
    mean, se, low, high, n = statistics(np.array([2.5]))
    assert (mean, n) == (2.5, 1) and all(math.isnan(v) for v in (se, low, high))
    assert statistics(np.array([np.nan]))[4] == 0


def test_the_interval_covers_the_mean_95_times_in_100():
    """Coverage over 4000 ensembles of 5 normal draws: 0.95 within three binomial standard
    deviations, sqrt(0.95 * 0.05 / 4000) = 0.0034 each (a wrong quantile, 1.96 for t_4 = 2.78,
    covers 0.88)."""
    rng = np.random.default_rng(7)
    trials = 4000
    covered = sum(low <= 0.0 <= high for _, _, low, high, _ in (statistics(rng.normal(size=5)) for _ in range(trials)))
    assert abs(covered / trials - 0.95) < 3 * math.sqrt(0.95 * 0.05 / trials)


def test_replicates_expand_each_job_with_seeds_from_its_hash(tmp_path):
    """K jobs per sweep point, numbered ``replicate``, each with its own seed derived from the
    job without replicates; more replicates later add jobs and leave the first ones unchanged."""
    three = load_campaign(write(tmp_path, boxes(3)))
    assert len(three.jobs) == 6 and [j.params["replicate"] for j in three.jobs] == [0, 1, 2] * 2
    plain = load_campaign(write(tmp_path, {k: v for k, v in boxes(3).items() if k != "replicates"}, "plain.yaml"))
    for job in three.jobs:
        base = next(p for p in plain.jobs if p.params["contacts.friction"] == job.params["contacts.friction"])
        seed = replicate_seed(
            scene_hash(base.resolved.scene, versioned=False), "suspension.seed", job.params["replicate"]
        )
        assert job.resolved.scene.suspension.seed == seed
    assert len({j.resolved.scene.suspension.seed for j in three.jobs}) == 6
    five = load_campaign(write(tmp_path, boxes(5), "five.yaml"))
    assert {j.id for j in three.jobs} < {j.id for j in five.jobs} and len(five.jobs) == 10


@pytest.mark.parametrize(
    ("change", "line", "message"),
    [
        ({"replicates": 0}, "replicates", "expected a whole number >= 1"),
        ({"replicates": True}, "replicates", "expected a whole number >= 1"),
        ({"sweep": {"suspension.seed": [1, 2]}}, "replicates", "replicates set suspension.seed"),
        ({"replicates": 60_000}, "replicates", "expands to 120000 jobs, above max_jobs = 100000"),
        (
            {"base": LONE, "sweep": {"fibre.k_el": [100.0, 500.0]}},
            "replicates",
            "replicates need a seed source",
        ),
    ],
)
def test_bad_replicates_name_the_file_line_and_key(tmp_path, change, line, message):
    spec = {**boxes(2), **change}
    path = write(tmp_path, spec)
    with pytest.raises(SceneError) as err:
        load_campaign(path)
    text = str(err.value)
    number = next(i for i, row in enumerate(path.read_text().splitlines(), 1) if row.startswith(line + ":"))
    assert f"{path}:{number}: {line}" in text and message in text


def test_replicates_do_not_combine_with_refine(tmp_path):
    spec = {
        "name": "refined",
        "base": BOX,
        "refine": {
            "key": "contacts.friction",
            "range": [0.0, 1.0],
            "points": 3,
            "scale": "linear",
            "by": "orbit_class",
        },
        "replicates": 2,
    }
    with pytest.raises(SceneError, match="refine bisects between single outcomes"):
        load_campaign(write(tmp_path, spec))


def test_a_campaign_of_replicates_writes_its_ensembles(tmp_path, capsys):
    """Two friction coefficients, three seeded boxes each, on a local cluster: ensembles.parquet
    has one row per coefficient, each key's statistics those of its three rows, and the CLI
    prints each ensemble's mean and interval."""
    path = write(tmp_path, boxes(3))
    out = tmp_path / "out"
    assert main(["campaign", str(path), "--out", str(out), "--workers", "2", "--no-progress"]) == 0
    printed = capsys.readouterr().out
    rows = pd.read_parquet(out / "results.parquet")
    table = pd.read_parquet(out / "ensembles.parquet")
    assert list(table["contacts.friction"]) == [0.0, 0.5] and set(table["ok"]) == {3} and "replicate" not in table
    campaign = load_campaign(path)
    for ensemble in table.to_dict("records"):
        ids = [j.id for j in campaign.jobs if j.params["contacts.friction"] == ensemble["contacts.friction"]]
        for key in ("eta_sp", "N1", "contacts_per_fibre", "floc_index", "steps"):
            values = rows.set_index("job_id").loc[ids, key].to_numpy(dtype=float)
            expected = statistics(values)
            assert [ensemble[key + s] for s in ("", "_se", "_ci_low", "_ci_high", "_n")] == list(expected), key
    assert (table["eta_sp_se"] > 0).all()  # the replicates differ: each box placed from its own seed
    assert "ensembles (" in printed and "3/3" in printed and "+-" in printed
    pd.testing.assert_frame_equal(ensembles(campaign, rows), table)
    nothing = ensembles(campaign, rows.iloc[:0])  # before any job has a row (a run interrupted at once)
    assert list(nothing["ok"]) == [0, 0] and list(nothing["replicates"]) == [3, 3]
