"""The report regenerates every figure and both documents from a small fixture campaign set.

The fixture is the project's own thesis campaign files scaled down: N = 6, every thesis-scheme
dt x 10 and E (or k_el) / 10 where that keeps k_el dt, hence the stability margin; same trials.
"""

from pathlib import Path

import pytest
import yaml
from PIL import Image

from fibrerun.reports.thesis import CAMPAIGNS, build
from fibrerun.scenes.yamlio import load_yaml_file

ROOT = Path(__file__).resolve().parents[2]
EXPECTED = ["fig-3.16.png", "fig-3.17.png", "fig-3.18.png", "fig-3.19.png", "fig-3.20.png", "fig-3.21.png",
            "fig-3.22.png", "fig-3.23.png", "fig-3.24.png", "fig-3.25.png", "fig-E.26.png", "trial-3c.gif",
            "work-precision-time.png", "work-precision-steps.png"]


def shrink(node, fast_flow):
    if isinstance(node, dict):
        out = {k: shrink(v, fast_flow) for k, v in node.items()}
        if "elements" in out:
            out["elements"] = 6
        if out.get("dt") is not None and not isinstance(out["dt"], str) and out.get("scheme", "thesis") == "thesis":
            out["dt"] = out["dt"] * 10
        if "youngs_modulus" in out and fast_flow:
            out["youngs_modulus"] = out["youngs_modulus"] / 10
        if "k_el" in out:  # scenes given by their groups
            out["k_el"] = out["k_el"] / 10
        return out
    if isinstance(node, list):
        return [shrink(v, fast_flow) for v in node]
    return node


@pytest.fixture(scope="module")
def fixture_report(tmp_path_factory):
    root = tmp_path_factory.mktemp("report")
    (root / "campaigns").mkdir()
    for name in CAMPAIGNS:
        data = load_yaml_file(ROOT / "campaigns" / f"{name}.yaml").data
        fast = data["base"].get("fluid", {}).get("shear_rate") == 1000.0
        (root / "campaigns" / f"{name}.yaml").write_text(yaml.safe_dump(shrink(data, fast), sort_keys=False))
    files, made = build(root / "campaigns", root / "results", root / "reports", workers=2, progress=False)
    return root / "reports", files, made


def test_every_figure_is_written_and_holds_data(fixture_report):
    out, files, made = fixture_report
    names = sorted(p.path.name for p in made)
    assert names == sorted(EXPECTED)
    for plotted in made:
        assert plotted.path.stat().st_size > 2000, plotted.path
        assert plotted.points > 10, plotted.path
    assert Image.open(out / "figures" / "trial-3c.gif").n_frames > 10


def test_documents_hold_every_table(fixture_report):
    out, files, _ = fixture_report
    md = (out / "thesis.md").read_text()
    html = (out / "thesis.html").read_text()
    for caption in ("Table 3.6", "Table 3.7", "Table 3.10", "Table 3.12", "Table 3.13", "Table E.15", "Series 3: periods",
                    "Time-step convergence", "Series 4", "Run metadata", "Differences over 1 %",
                    "What accuracy costs in time", "Observed order of convergence"):
        assert caption in md and caption in html, caption
    assert html.count("data:image/png;base64,") == 13 and "data:image/gif;base64," in html
    assert "figures/fig-3.16.png" in md
