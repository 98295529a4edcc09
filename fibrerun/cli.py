"""The ``fibrerun`` command.

- ``fibrerun run SCENE.yaml [--json] [--out DIR]`` runs one scene;
- ``fibrerun campaign FILE [--dry-run] [--workers N] [--scheduler ADDRESS] [--out DIR] [--force]``
  runs a campaign on dask;
- ``fibrerun status DIR`` summarises a results folder;
- ``fibrerun report`` runs the thesis campaigns (what is not yet computed) and builds the report.

Exit status: 0 all ok, 1 a run diverged or failed, 2 bad input, 130 interrupted.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERRUPTED = 0, 1, 2, 130

JSON_KEYS_FIRST = ("t90", "t180", "t270", "t360", "TG", "deflection_at_180", "max_deflection", "steps", "status", "wall_s", "compile_s")


def _fmt(value, digits: int = 5) -> str:
    """Numbers to ``digits`` significant figures; None and NaN as '-'."""
    if value is None or (isinstance(value, float) and value != value):
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)


def _time(value) -> str:
    return "-" if value is None else f"{value:.4f}"


def format_summary(summary: dict, source: str) -> str:
    """The readable summary of one run."""
    s = summary
    lines = [
        f"fibrerun {s['fibrerun_version']}  {source}  (scene {s['scene_hash']})",
        f"  N = {s['N']}  k_el = {_fmt(s['k_el'])}  Re_p = {_fmt(s['Re_p'])}  a* = {_fmt(s['wall_ratio'])}"
        f"  C_tr = {_fmt(s['C_tr'])}  C_rot = {_fmt(s['C_rot'])}  B(3.42) = {_fmt(s['B_342'])}  B(3.43) = {_fmt(s['B_343'])}",
        f"  {s['motion_model']} model ({s['motion_reason']}), scheme {s['scheme']}, "
        + (f"adaptive tol = {_fmt(s['adaptive_tol'])} ({s['steps_rejected']} steps rejected)" if s["adaptive_tol"]
           else f"dt = {_fmt(s['dt'])}")
        + f", {s['steps']} steps to t* = {_fmt(s['t_final'])} (stopped by {s['stop_reason']})",
        "",
        "  angle   t*        quadrant",
    ]
    for k, quadrant in enumerate(s["quadrant_times"]):
        angle = 90 * (k + 1)
        lines.append(f"  {angle:>4}   {_time(s.get(f't{angle}')):>9}  {_time(quadrant):>9}")
    lines += [
        "",
        f"  TG = 2 (t360 - t180)      {_time(s['TG'])}",
        f"  deflection at 180 deg     {_fmt(s['deflection_at_180'])} fibre lengths   (max {_fmt(s['max_deflection'])})",
        f"  bond strain               {_fmt(s['strain_min'])} .. {_fmt(s['strain_max'])}",
        f"  centroid lag              {_fmt(s['centroid_lag'])} fibre lengths",
        f"  max relative speed        {_fmt(s['max_relative_speed'])} a_o G    (tip edge, x: {_fmt(s['max_tip_edge_slip_x'])})",
        f"  max profile               {_fmt(s['max_profile_pct'])} % of the midpoint length",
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


def _job_table(jobs, df=None) -> str:
    """One line per job: trial, swept values, groups, and results where there are some."""
    rows = []
    by_id = {} if df is None else {r["job_id"]: r for r in df.to_dict("records")}
    for job in jobs:
        g = job.resolved.describe()
        r = by_id.get(job.id, {})
        params = " ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in job.params.items())
        rows.append([job.id, job.trial, params, str(g["N"]), _fmt(g["k_el"]), _fmt(g["Re_p"]), _fmt(job.resolved.dt)]
                    + ([f"{job.cost:.2e}", "done" if r.get("status") == "ok" else ""] if df is None or not r else
                       [_fmt(r.get("t360")), _fmt(r.get("TG")), _fmt(r.get("deflection_at_180")), r.get("status", ""),
                        _fmt(r.get("wall_s"), 3)]))
    head = ["job", "trial", "sweep", "N", "k_el", "Re_p", "dt"]
    head += ["est. element-steps", ""] if df is None else ["t360", "TG", "defl. 180", "status", "wall s"]
    widths = [max(len(str(x)) for x in col) for col in zip(head, *rows)]
    lines = ["  ".join(str(x).ljust(w) for x, w in zip(line, widths)).rstrip() for line in [head, *rows]]
    return "\n".join(lines)


def _cmd_campaign(args) -> int:
    import time

    from fibrerun.campaigns import ResultStore, load_campaign, run_campaigns
    from fibrerun.campaigns.store import StoreBusy
    from fibrerun.scenes import SceneError

    if args.out and len(args.file) > 1:
        print("error: --out takes one campaign; give several a --results root", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.max_lanes is not None and args.max_lanes < 1:
        print("error: --max-lanes must be at least 1", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.dt is not None and args.scheme is None:
        print("error: --dt goes with --scheme", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        campaigns = [load_campaign(f) for f in args.file]
        if args.scheme:
            overridden = [c.with_integrator(args.scheme, _dt_value(args.dt)) for c in campaigns]
            for (campaign, kept), original in zip(overridden, campaigns):
                if kept:
                    print(f"{original.name}: {', '.join(kept)} kept on the thesis scheme (angular correction)",
                          file=sys.stderr)
            campaigns = [c for c, _ in overridden]
    except SceneError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    stores = [ResultStore(Path(args.out) if args.out else Path(args.results) / c.name) for c in campaigns]
    if args.dry_run:
        for campaign, store in zip(campaigns, stores):
            done = store.ok_ids()
            print(f"{campaign.name}: {len(campaign.jobs)} jobs ({len([j for j in campaign.jobs if j.id in done])} done), "
                  f"{sum(j.cost for j in campaign.jobs):.3e} element-steps estimated; results in {store.root}")
            print(_job_table(campaign.jobs))
        return EXIT_OK
    tic = time.perf_counter()
    try:
        reports = run_campaigns(list(zip(campaigns, stores)), workers=args.workers, scheduler=args.scheduler,
                                force=args.force, progress=not args.no_progress and sys.stderr.isatty(),
                                batch_cost=args.batch_cost, max_lanes=args.max_lanes)
    except StoreBusy as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    wall = time.perf_counter() - tic
    ok = True
    for campaign, store in zip(campaigns, stores):
        report = reports[campaign.name]
        df = store.read()
        if len(campaigns) > 1:
            print(f"# {campaign.name}")
        print(_job_table(campaign.jobs, df))
        print(f"results: {store.results_dir}  ({report.skipped} already done, {len(report.statuses)} run)")
        statuses = dict(zip(df["job_id"], df["status"]))
        ok = ok and all(statuses.get(j.id) == "ok" for j in campaign.jobs)
    print(f"wall time: {wall:.1f} s for {sum(len(r.statuses) for r in reports.values())} jobs run")
    if any(r.interrupted for r in reports.values()):
        print("interrupted: finished jobs are saved; run again to resume", file=sys.stderr)
        return EXIT_INTERRUPTED
    return EXIT_OK if ok else EXIT_FAILED


def _dt_value(text: str | None) -> float | str | None:
    return text if text in (None, "auto") else float(text)


def _cmd_status(args) -> int:
    from fibrerun.campaigns import status_report

    if not (Path(args.dir) / "results.parquet").is_dir():
        print(f"error: {args.dir}: no results.parquet folder here", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(status_report(Path(args.dir)))
    return EXIT_OK


def _cmd_report(args) -> int:
    import time

    from fibrerun.campaigns.store import StoreBusy
    from fibrerun.reports.thesis import MissingResults, build
    from fibrerun.scenes import SceneError

    tic = time.perf_counter()
    try:
        files, _ = build(Path(args.campaigns), Path(args.results), Path(args.out), run=not args.no_run,
                         workers=args.workers, progress=not args.no_progress and sys.stderr.isatty())
    except SceneError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except MissingResults as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_FAILED
    except StoreBusy as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"wrote {files[0]}, {files[1]} and {len(files) - 2} figures in {time.perf_counter() - tic:.0f} s")
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="fibrerun", description="Flexible fibres tumbling in shear flow (Wherrett 1996).")
    parser.add_argument("--version", action="version", version=f"fibrerun {__import__('fibrerun').__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run one scene and print its summary")
    run.add_argument("scene", help="scene YAML file")
    run.add_argument("--json", action="store_true", help="print one JSON object instead of the summary")
    run.add_argument("--out", metavar="DIR", help="write summary.json, scene.json and trajectory.parquet here")
    run.set_defaults(handler=_cmd_run)
    camp = sub.add_parser("campaign", help="run a campaign (a series of scenes) on dask")
    camp.add_argument("file", nargs="+", help="campaign YAML file(s); several share one cluster, longest jobs first")
    camp.add_argument("--dry-run", action="store_true", help="list the jobs and their estimated cost; run nothing")
    camp.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default: one per core)")
    camp.add_argument("--scheduler", metavar="ADDRESS", help="run on an existing dask cluster instead")
    camp.add_argument("--out", metavar="DIR", help="results folder of a single campaign (default: RESULTS/<campaign name>)")
    camp.add_argument("--results", default="results", metavar="ROOT", help="results root, one folder per campaign")
    camp.add_argument("--scheme", choices=["thesis", "li-euler", "li-bdf2"],
                      help="run every job with this integrator (where its effects allow); results in <name>.<scheme>")
    camp.add_argument("--dt", metavar="DT", help="with --scheme: the time step (a number or auto)")
    camp.add_argument("--force", action="store_true", help="rerun jobs that already have an ok row")
    camp.add_argument("--no-progress", action="store_true", help="no progress bar")
    camp.add_argument("--batch-cost", type=float, default=2.0e7, metavar="ELEMENT_STEPS",
                      help="group jobs cheaper than this into one task (default 2e7)")
    camp.add_argument("--max-lanes", type=int, default=None, metavar="B",
                      help="most fibres advanced together by one kernel call (default 16; 1: none)")
    camp.set_defaults(handler=_cmd_campaign)
    status = sub.add_parser("status", help="summarise a campaign's results folder")
    status.add_argument("dir", help="results folder")
    status.set_defaults(handler=_cmd_status)
    report = sub.add_parser("report", help="run the thesis campaigns (what is missing) and build reports/thesis.md, .html")
    report.add_argument("--campaigns", default="campaigns", help="folder of the thesis campaign files")
    report.add_argument("--results", default="results", help="results root (one folder per campaign)")
    report.add_argument("--out", default="reports", help="where thesis.md, thesis.html and figures/ go")
    report.add_argument("--no-run", action="store_true", help="build from the results there are; run nothing")
    report.add_argument("--workers", type=int, default=None)
    report.add_argument("--no-progress", action="store_true")
    report.set_defaults(handler=_cmd_report)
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
    except BrokenPipeError:  # the reader went away (| head): stop quietly
        sys.stdout = open(os.devnull, "w")
        return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
