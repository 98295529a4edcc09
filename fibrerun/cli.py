"""The ``fibrerun`` command.

``fibrerun run SCENE.yaml [--json] [--out DIR]`` runs one scene. Exit status: 0 ok,
1 the run diverged, 2 bad input, 130 interrupted.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERRUPTED = 0, 1, 2, 130

JSON_KEYS_FIRST = ("t90", "t180", "t270", "t360", "TG", "deflection_at_180", "max_deflection", "steps", "status", "wall_s", "compile_s")


def _fmt(value, digits: int = 4) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}g}" if abs(value) < 1e-3 or abs(value) >= 1e5 else f"{value:.{digits}f}"
    return str(value)


def format_summary(summary: dict, source: str) -> str:
    """The readable summary of one run."""
    s = summary
    lines = [
        f"fibrerun {s['fibrerun_version']}  {source}  (scene {s['scene_hash']})",
        f"  N = {s['N']}  k_el = {_fmt(s['k_el'])}  Re_p = {_fmt(s['Re_p'])}  a* = {_fmt(s['wall_ratio'])}"
        f"  C_tr = {_fmt(s['C_tr'])}  C_rot = {_fmt(s['C_rot'])}  B(3.42) = {_fmt(s['B_342'])}  B(3.43) = {_fmt(s['B_343'])}",
        f"  scheme {s['scheme']}, dt = {_fmt(s['dt'])}, {s['steps']} steps to t* = {_fmt(s['t_final'])} "
        f"(stopped by {s['stop_reason']})",
        "",
        "  angle   t*        quadrant",
    ]
    for k, dt_q in enumerate(s["quadrant_times"]):
        angle = 90 * (k + 1)
        lines.append(f"  {angle:>4}   {_fmt(s.get(f't{angle}')):>8}  {_fmt(dt_q):>8}")
    lines += [
        "",
        f"  TG = 2 (t360 - t180)      {_fmt(s['TG'])}",
        f"  deflection at 180 deg     {_fmt(s['deflection_at_180'])} fibre lengths   (max {_fmt(s['max_deflection'])})",
        f"  bond strain               {_fmt(s['strain_min'])} .. {_fmt(s['strain_max'])}",
        f"  centroid lag              {_fmt(s['centroid_lag'])} fibre lengths",
        f"  max relative speed        {_fmt(s['max_relative_speed'])} a_o G    max profile {_fmt(s['max_profile_pct'])} %",
        "",
        f"  status {s['status']}" + (f": {s['error']}" if s["error"] else ""),
        f"  wall {s['wall_s']:.3f} s ({1e9 * s['wall_s'] / max(1, s['element_steps']):.1f} ns per element-step), "
        f"compile/load {s['compile_s']:.2f} s",
    ]
    return "\n".join(lines)


def _cmd_run(args) -> int:
    from fibrerun.io import write_json_atomic, write_parquet_atomic, write_text_atomic
    from fibrerun.provenance import provenance
    from fibrerun.scenes import SceneError, load_scene
    from fibrerun.simulation import run_scene

    try:
        resolved = load_scene(Path(args.scene))
    except SceneError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    result = run_scene(resolved)
    summary = {**result.summary, **provenance()}
    if args.out:
        out = Path(args.out)
        write_json_atomic(out / "summary.json", summary)
        write_text_atomic(out / "scene.json", resolved.scene.model_dump_json(indent=2) + "\n")
        if result.trajectory is not None:
            write_parquet_atomic(out / "trajectory.parquet", result.trajectory.to_table({"scene_hash": resolved.hash}))
    if args.json:
        ordered = {k: summary[k] for k in JSON_KEYS_FIRST} | summary
        print(json.dumps(ordered, allow_nan=False))
    else:
        print(format_summary(summary, args.scene))
    return EXIT_OK if result.status == "ok" else EXIT_FAILED


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="fibrerun", description="Flexible fibres tumbling in shear flow (Wherrett 1996).")
    parser.add_argument("--version", action="version", version=f"fibrerun {__import__('fibrerun').__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run one scene and print its summary")
    run.add_argument("scene", help="scene YAML file")
    run.add_argument("--json", action="store_true", help="print one JSON object instead of the summary")
    run.add_argument("--out", metavar="DIR", help="write summary.json, scene.json and trajectory.parquet here")
    run.set_defaults(handler=_cmd_run)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return EXIT_BAD_INPUT if exc.code else EXIT_OK
    try:
        return args.handler(args)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
