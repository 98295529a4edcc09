"""Readings of recorded frames the thesis describes in words, and the evidence for each
difference the report flags.

The thesis read deflections, profiles, instants and speeds off plots without saying how
(``not_stated`` in the data file). The functions here measure one stated thing each on a
``Trajectory`` (lengths in a_o, t* = tG, frames as recorded); ``explain`` turns a flagged
difference into the report's paragraph and table of evidence.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from fibrerun.observables import Deflection, Orientation
from fibrerun.reports.compare import num, pct, rel
from fibrerun.reports.document import Block, Paragraph, Table

if TYPE_CHECKING:  # the report hands itself in; only for the annotation
    from fibrerun.reports.thesis import ThesisReport


def phi_instants(traj, window: tuple[float, float]) -> tuple[float, float]:
    """t* at which phi first reaches each end of ``window`` (degrees), interpolated."""
    o = Orientation().compute(traj)
    start, end = (float(np.interp(a, o.phi, o.t)) for a in window)  # phi rises monotonically over a turn
    return start, end


def bent_interval(traj, criterion: float, window: tuple[float, float]) -> tuple[float, float, float, float]:
    """(first, last) t* of the frames around the largest deflection inside the ``window``
    of t* whose deflection from the chord exceeds ``criterion`` fibre lengths, the largest
    deflection and its t*."""
    d = Deflection().compute(traj)
    inside = np.flatnonzero((d.t >= window[0]) & (d.t <= window[1]))
    peak = int(inside[np.argmax(d.deflection[inside])])
    over = d.deflection > criterion
    lo = hi = peak
    while lo > 0 and over[lo - 1]:
        lo -= 1
    while hi < over.size - 1 and over[hi + 1]:
        hi += 1
    return float(d.t[lo]), float(d.t[hi]), float(d.deflection[peak]), float(d.t[peak])


def ends_pass_middle(traj) -> float:
    """First t* after the fibre first lies along the flow (phi = 90 deg) at which element 1
    passes the middle element along the flow direction (x), interpolated between frames."""
    o = Orientation().compute(traj)
    start = int(np.argmax(o.phi >= 90.0))
    gap = traj.x[:, 0] - traj.x[:, traj.x.shape[1] // 2]
    sign = np.sign(gap[start:])
    change = np.flatnonzero(sign[1:] != sign[:-1])
    if not change.size:
        return math.nan
    i = start + int(change[0])
    return float(traj.t[i] + (traj.t[i + 1] - traj.t[i]) * gap[i] / (gap[i] - gap[i + 1]))


def straightest_after(traj, t_from: float) -> float:
    """t* of the first local maximum of the end-to-end length after ``t_from``."""
    ends = np.hypot(traj.x[:, -1] - traj.x[:, 0], traj.y[:, -1] - traj.y[:, 0])
    after = np.flatnonzero(traj.t > t_from)
    for i in after[1:-1]:
        if ends[i] >= ends[i - 1] and ends[i] > ends[i + 1]:
            return float(traj.t[i])
    return math.nan


def deflection_readings(traj, t: float) -> dict[str, float]:
    """Deflection of the frame nearest t by several definitions, in fibre lengths (L = 2N)."""
    i = int(np.argmin(np.abs(traj.t - t)))
    x, y = traj.x[i], traj.y[i]
    n = x.size
    length = 2.0 * n
    ex, ey = x[-1] - x[0], y[-1] - y[0]
    chord = math.hypot(ex, ey)
    signed = ((x - x[0]) * ey - (y - y[0]) * ex) / chord
    m = n // 2
    tx, ty = x[m] - x[m - 1], y[m] - y[m - 1]
    from_tangent = np.abs((x - x[m]) * ty - (y - y[m]) * tx) / math.hypot(tx, ty)
    return {
        "from the chord": float(np.abs(signed).max() / length),
        "width across the chord": float((signed.max() - signed.min()) / length),
        "from the centre tangent": float(from_tangent.max() / length),
        "tips from the centre tangent": float((from_tangent[0] + from_tangent[-1]) / length),
        "from the vertical through element 1": float(np.abs(x - x[0]).max() / length),
        "shortening 1 - chord / 2 (N - 1)": float(1.0 - chord / (2.0 * (n - 1))),
    }


def deflection_instants(traj, t180: float) -> dict[str, float]:
    """Instants at which to read the deflection at phi = 180 deg: the step-resolved crossing,
    the whole t* nearest it (the thesis's plots label whole times), and the largest chord
    deflection within 5 t* of it."""
    d = Deflection().compute(traj)
    near = np.flatnonzero(np.abs(d.t - t180) <= 5.0)
    return {
        "phi = 180 deg": t180,
        "nearest whole t*": float(round(t180)),
        "largest within 5 t*": float(d.t[near[np.argmax(d.deflection[near])]]),
    }


# ------------------------------------------------------------------ explanations


def explain(why: str, report: ThesisReport) -> list[Block]:
    """The paragraph (and table) that says why the differences marked ``why`` arise."""
    return EXPLANATIONS[why](report)


def _frames(report: ThesisReport) -> list[Block]:
    every = report.record_every("series1")
    return [
        Paragraph(
            f"**Time near the flow direction, 1(a).** fibrerun counts recorded frames (every {every:g} t*) over the first "
            "turn, start-up included; the thesis does not say how it counted."
        )
    ]


def _lag(report: ThesisReport) -> list[Block]:
    r = report.rows["series2"]["2i"]
    analytic = r["Re_p"] / 6.0 - 0.25 * r["dt"]
    pub = report.ref["series1"]["trial_1c"]["translational_lag_fibre_lengths"]
    return [
        Paragraph(
            f"**Lag at Re_p = 1.** The centroid obeys C_tr xc'' = 6 pi (yc - xc') exactly (the internal forces cancel), "
            f"so the lag is yc C_tr / (6 pi L) = Re_p / 6 for solid cylinders, less the explicit scheme's half step "
            f"(yc dt / 2L = dt / 4 for the upward start): {analytic:.5f} here, and fibrerun's {r['centroid_lag']:.5f} is "
            f"that. The thesis's {pub[1.0]} is ten times its {pub[0.1]} at Re_p = 0.1 (it found the lag proportional to "
            f"C_tr), which is itself {pct(rel(pub[0.1], 0.1 / 6.0), 1)} from Re_p / 6."
        )
    ]


def _by_eye(report: ThesisReport) -> list[Block]:
    r = report.rows["series3"]["3d"]
    pub = report.ref["series3"]["trials"]["3d"]["TG"]
    frames = report.ref["instants"]["fig_3_21_frames"]
    spacing = frames["span"] / (frames["frames"] - 1)
    conv = report.ladder("series3", "3d")
    return [
        Paragraph(
            f"**Period of 3(d).** The thesis estimated TG by eye, from the one of {frames['frames']} frames "
            f"{spacing:g} t* apart (Fig. 3.21) that it took for phi = 180 deg, and does not say how it turned that into a "
            f"period. As computed, TG = 2 (t360 - t180) = {r['TG']:.2f} ({pct(rel(r['TG'], pub))}), but the first turn "
            f"t360 = {r['t360']:.2f} is {pct(rel(r['t360'], pub))} from the published {pub:g}; 2 t180 = {2 * r['t180']:.2f}. "
            f"The converged model gives TG = {conv.converged('TG')[0]:.2f} and t360 = {conv.converged('t360')[0]:.2f}: "
            f"the printed routine shortens them by {conv.converged('TG')[0] - r['TG']:.1f} and "
            f"{conv.converged('t360')[0] - r['t360']:.1f} t*"
            + (
                f", and the thesis's {pub:g} lies between the two readings of its own program."
                if min(r["TG"], r["t360"]) < pub < max(r["TG"], r["t360"])
                else "."
            )
        )
    ]


def _stretching(report: ThesisReport) -> list[Block]:
    bend = report.rows["bending"]
    t312 = report.ref["bending_number"]["table_3_12"]
    k_el, pub = t312["k_el"][0], t312["TG"][0]
    r, inext = bend[f"k{k_el}"], bend[f"k{k_el}-inextensible"]
    ladder = sorted(
        (row["k_el"], row["TG"]) for name, row in bend.items() if name[1:].isdigit() and row["status"] == "ok"
    )
    ks, tgs = np.array([k for k, _ in ladder]), np.array([t for _, t in ladder])
    rising = np.flatnonzero(np.diff(tgs) <= 0)
    top = int(rising[0]) + 1 if rising.size else ks.size  # TG rises with k_el up to here
    needed = float(np.exp(np.interp(pub, tgs[:top], np.log(ks[:top]))))
    readings_ = {
        "TG = 2 (t360 - t180)": r["TG"],
        "first turn t360": r["t360"],
        "second turn t720 - t360": r["t720"] - r["t360"],
        "2 t180": 2.0 * r["t180"],
        "inextensible bonds (li-bdf2), TG": inext["TG"],
    }
    converged = report.ladder("bending", f"k{k_el}").converged("TG")[0]
    return [
        Paragraph(
            f"**k_el = {k_el} at N = 10: not reproduced.** Its bonds stretch by up to {100 * r['strain_max']:.0f} % (strain "
            f"{r['strain_min']:.2f} .. {r['strain_max']:.2f}), far outside the small strains the linear spring stands for, "
            f"and the first turn is irregular (quadrants of {', '.join(f'{q:.1f}' for q in r['quadrant_times'][:4])} t*). "
            f"The thesis notes 'the slow change in the period for the first three data points' and ascribes it to axial "
            f"stretching (Sec. 3.4). fibrerun's number is not time-step error (converged model TG = {converged:.2f}), and "
            f"no reading below gives the published {pub}. Over the bending campaign's k_el ladder TG rises with k_el, and "
            f"reaches {pub} at k_el = {needed:.1f} (interpolated in log k_el): the published value would need a fibre "
            f"{needed / k_el:.2f} times as stiff as stated, a factor that is no constant of the model."
        ),
        Table(
            ["reading", "thesis", "as computed", "difference"],
            [[name, num(pub, 3), f"{v:.2f}", pct(rel(v, pub))] for name, v in readings_.items()],
            f"Trial k_el = {k_el} read several ways",
        ),
    ]


def _deflection(report: ThesisReport) -> list[Block]:
    rows3 = report.rows["series3"]
    pub = report.ref["series3"]["trials"]
    table = []
    names: list[str] = []
    for t in ("3b", "3c"):
        traj = report.traj("series3", t)
        for when, instant in deflection_instants(traj, rows3[t]["t180"]).items():
            values = deflection_readings(traj, instant)
            names = list(values)
            table.append(
                [t, num(pub[t]["deflection_at_180"], 3), f"{when} (t* = {instant:.1f})"]
                + [num(v, 3) for v in values.values()]
            )
    return [
        Paragraph(
            "**Deflection at phi = 180 deg (3(b), 3(c)): not reproduced.** The thesis gives no formula for the deflection it "
            "read off Fig. 3.19 (data file: not stated). fibrerun's is the largest distance of an element centre from the "
            "end-to-end chord at the step-resolved crossing; the printed routine and the exact solve give nearly the same "
            "(table of Series 3). The table measures the same runs at three instants and six ways: a reading that fits "
            "one trial misses the other. At phi = 180 deg the fibre is S-shaped, its middle on the chord, so the measure "
            "chosen changes the number several fold."
        ),
        Table(
            ["trial", "thesis", "instant", *names],
            table,
            "Deflection near phi = 180 deg by several definitions (fibre lengths), as computed",
        ),
    ]


def _kink(report: ThesisReport) -> list[Block]:
    rows3, rows4 = report.rows["series3"], report.rows["series4"]
    kinked = list(report.ref["series4"]["kink_position_fraction_from_left"])
    shorter = [-rel(rows4[t]["t360"], rows3["3c"]["t360"]) for t in kinked]
    conv_3c = report.ladder("series3", "3c").converged("t360")[0]
    shorter_conv = [-rel(report.ladder("series4", t).converged("t360")[0], conv_3c) for t in kinked]
    bent = [rows4[t]["deflection_at_180"] for t in kinked]
    how = report.ref["common"]["how_results_were_measured"][1]
    window = report.ref["instants"]["tumbling_4"]
    return [
        Paragraph(
            f"**Series 4 against 3(c).** As computed, a kink shortens the first turn by {pct(min(shorter))} to "
            f"{pct(max(shorter))} against 3(c)'s (the converged model by {pct(min(shorter_conv))} to "
            f"{pct(max(shorter_conv))}): the off-centre kinks bend "
            f"the fibre far more in the tumble, a deflection at phi = 180 deg of up to {max(bent):.3f} fibre lengths "
            f"against 3(c)'s {rows3['3c']['deflection_at_180']:.3f}. The thesis judged the periods unchanged from plots of the "
            f"tumble (t* = {window['t_from']:g} to {window['t_to']:g}) and says '{how['quote']}' ({how['where']}, p. "
            f"{how['page']}): a change of at most {max(shorter) * rows3['3c']['t360']:.1f} t* in a "
            f"{rows3['3c']['t360']:.0f} t* period does not show in plots of a {window['t_to'] - window['t_from']:g} t* window."
        )
    ]


def _quadrant(report: ThesisReport) -> list[Block]:
    rows2 = report.rows["series2"]
    table, worst, shift = [], 0.0, 0.0
    for trial, pub in report.ref["series2"]["trials"].items():
        ours = {a: rows2[trial][f"t{a}"] for a in (90, 180, 270, 360)}
        worst = max([worst] + [abs(rel(ours[a], pub["t"][a])) for a in ours])
        for a, d in pub["dt_quadrant"].items():
            mine = ours[a] - ours[a - 90]
            if abs(rel(mine, d)) > 0.01:
                ends = (ours[a - 90] - pub["t"][a - 90], ours[a] - pub["t"][a])
                shift = max(shift, abs(ends[0] - ends[1]))
                table.append([trial, f"{a}", num(d, 3), f"{mine:.2f}", f"{ends[0]:+.2f}", f"{ends[1]:+.2f}"])
    return [
        Paragraph(
            f"**Quadrant times of Series 2.** A quadrant time is the difference of two crossing times, each within "
            f"{100 * worst:.2f} % of the thesis's (Table E.15 above); the flagged quadrants are those whose two crossings "
            f"differ from the thesis's in opposite directions or by unequal amounts, by up to {shift:.2f} t* between "
            f"them, more than 1 % of a quadrant."
        ),
        Table(
            [
                "trial",
                "quadrant ending at (deg)",
                "thesis dt*",
                "as computed",
                "start crossing - thesis (t*)",
                "end crossing - thesis (t*)",
            ],
            table,
            "The flagged quadrant times and the crossings that bound them",
        ),
    ]


EXPLANATIONS = {
    "frames": _frames,
    "lag": _lag,
    "by eye": _by_eye,
    "stretching": _stretching,
    "deflection": _deflection,
    "kink": _kink,
    "quadrant": _quadrant,
}
