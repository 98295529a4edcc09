"""Beyond the thesis: the peers side by side (issue 14), from the record that
``benchmarks/bench_peers.py --out benchmarks/figures`` leaves (a table and its figure).

The report does not run the peers (they are an optional extra and a separate build); it shows
the last record, with the machine and date it names."""

from __future__ import annotations

import csv
from pathlib import Path

from fibrerun.io import write_atomic
from fibrerun.reports.document import Block, Figure, Heading, Paragraph, Table
from fibrerun.reports.figures import Plotted


def peers_section(record: Path, fig_dir: Path) -> tuple[list[Block], list[Plotted]]:
    """The section, or a paragraph saying how to make the record when there is none."""
    heading = Heading(2, "Beyond the thesis: a bent filament relaxing, beside PyElastica and Cytosim")
    if not record.exists():
        return [heading, Paragraph(f"No record yet: run `python benchmarks/bench_peers.py --out {record.parent}`.")], []
    lines = record.read_text(encoding="utf-8").splitlines()
    stamp = lines[0].lstrip("# ")
    rows = [
        [r["code"], r["N"], f"{100 * float(r['error']):+.2f} %", f"{float(r['wall_s']):.3f}", r["steps"]]
        for r in csv.DictReader(lines[1:])
    ]
    figure = fig_dir / "peers-relaxation.png"
    image = record.with_suffix(".png").read_bytes()
    write_atomic(figure, lambda fh: fh.write(image))
    return [
        heading,
        Paragraph(
            "A slightly bent free filament relaxes in a quiescent viscous fluid (isotropic drag zeta per length, no "
            "inertia, no Brownian motion) by its first free-free mode, at sigma = EI beta^4 / (zeta L^4), beta = 4.7300. "
            "fibrerun's bead chain (overdamped, inextensible, li-bdf2; EI = 2 k_b*, zeta = 3 pi per a_o, L = 2N), "
            "PyElastica's Cosserat rod (an explicit drag force per Voronoi length, r/L = 1e-2, inertia number 1e-4, "
            "half its stable explicit step) and Cytosim's fibre (its drag made zeta per length through its viscosity, "
            "implicit Euler) each start from the same arc; sigma is fitted to the chord deflection from one to two "
            f"relaxation times. Recorded by {stamp}."
        ),
        Table(["code", "N", "error in sigma", "wall s", "steps"], rows, "Error in sigma against wall time, one core"),
        Paragraph(
            "fibrerun and PyElastica converge at second order in 1/N, Cytosim at first: it spreads a fibre's drag "
            "equally over its vertices, ends included (about -3/N). PyElastica's explicit, inertial steps cost it two "
            "orders of magnitude in time at equal error."
        ),
        Figure(figure, "Work against precision: |error in sigma| against wall time, one point per resolution"),
    ], [Plotted(figure, len(rows))]
