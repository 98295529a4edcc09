"""The ``fibrerun`` command.

- ``fibrerun run SCENE.yaml [--json] [--out DIR]`` runs one scene;
- ``fibrerun campaign FILE [--dry-run] [--workers N] [--processes | --threads] [--scheduler ADDRESS] [--out DIR] [--force]``
  runs a campaign on dask;
- ``fibrerun status DIR`` summarises a results folder;
- ``fibrerun warm [FILE ...]`` compiles the kernels the files need, ahead of their runs;
- ``fibrerun report`` runs the thesis campaigns (what is not yet computed) and builds the report.

Exit status: 0 all ok, 1 a run diverged or failed, 2 bad input, 130 interrupted.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from pathlib import Path

from fibrerun.physics.capabilities import SCHEMES

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERRUPTED = 0, 1, 2, 130


def _progress_bar(resolved):
    """A bar towards t_end or the stop angle, whichever the run will reach first, with its
    ETA; None when stderr is not a terminal."""
    if not sys.stderr.isatty():
        return None, lambda t, phi: None
    from tqdm import tqdm

    from fibrerun.physics import Jeffery

    t_end, angle = resolved.t_end, resolved.scene.stop.angle_deg
    # phi turns as unevenly as Jeffery's orbit: measured in the rigid chain's time, it advances evenly
    rigid_time = Jeffery(resolved.axis_ratio).crossing_time
    start = rigid_time(max(0.0, resolved.scene.start.tilt))
    stop = rigid_time(angle) if angle else math.inf
    bar = tqdm(
        total=1000,
        file=sys.stderr,
        dynamic_ncols=True,
        leave=False,
        bar_format="{desc}: {percentage:3.0f}%|{bar}| [{elapsed}<{remaining}]",
    )

    def update(t: float, phi: float) -> None:
        done = max(t / t_end, (rigid_time(max(0.0, phi)) - start) / (stop - start) if stop > start else 0.0)
        bar.update(max(0, min(1000, int(1000 * done)) - bar.n))
        bar.set_description_str(f"t* {t:.4g}, phi {phi:.1f} deg", refresh=False)

    return bar, update


def _cmd_run(args) -> int:
    from fibrerun.campaigns.provenance import provenance
    from fibrerun.io import write_json_atomic, write_parquet_atomic, write_text_atomic
    from fibrerun.scenes import SceneError, load_scene
    from fibrerun.simulation import run_scene
    from fibrerun.simulation.summary import format_summary

    try:
        resolved = load_scene(Path(args.scene))
    except SceneError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if resolved.is_suspension:
        return _run_suspension(resolved, args)
    bar, update = _progress_bar(resolved)
    try:
        result = run_scene(resolved, progress=update)
    finally:
        if bar is not None:
            bar.close()
    summary = {**result.summary, **provenance()}
    if args.out:
        out = Path(args.out)
        write_json_atomic(out / "summary.json", summary)
        write_text_atomic(out / "scene.json", resolved.scene.model_dump_json(indent=2) + "\n")
        if result.trajectory is not None:
            write_parquet_atomic(out / "trajectory.parquet", result.trajectory.to_table({"scene_hash": resolved.hash}))
    if args.json:
        print(json.dumps(summary, allow_nan=False))
    else:
        print(format_summary(summary, args.scene))
    return EXIT_OK if result.status == "ok" else EXIT_FAILED


def _run_suspension(resolved, args) -> int:
    """``fibrerun run`` of a suspension scene: the summary, and with ``--out`` the frames
    (trajectory.parquet, a ``fibre`` column) and the stress and contacts at every frame
    (stress.parquet)."""
    from fibrerun.analysis.suspension import format_suspension, simulate_suspension
    from fibrerun.campaigns.provenance import provenance
    from fibrerun.io import write_json_atomic, write_parquet_atomic, write_text_atomic
    from fibrerun.simulation.placement import PlacementError

    try:
        result = simulate_suspension(resolved)
    except PlacementError as exc:
        print(f"error: {args.scene}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    summary = {**result.summary, **provenance()}
    if args.out:
        import pyarrow as pa

        out = Path(args.out)
        meta = {b"scene_hash": resolved.hash.encode()}
        write_json_atomic(out / "summary.json", summary)
        write_text_atomic(out / "scene.json", resolved.scene.model_dump_json(indent=2) + "\n")
        write_parquet_atomic(out / "trajectory.parquet", result.frames_table({"scene_hash": resolved.hash}))
        stress = pa.Table.from_pandas(result.stress, preserve_index=False)
        write_parquet_atomic(out / "stress.parquet", stress.replace_schema_metadata(meta))
    if args.json:
        print(json.dumps(summary, allow_nan=False))
    else:
        print(format_suspension(result.summary, args.scene, resolved))
    return EXIT_OK if result.status == "ok" else EXIT_FAILED


_LONE_COLUMNS = (("t360", "t360"), ("TG", "TG"), ("defl. 180", "deflection_at_180"))
_BOX_COLUMNS = (("eta_sp", "eta_sp"), ("+-", "eta_sp_err"), ("N1", "N1"), ("contacts/fibre", "contacts_per_fibre"))


def _result_columns(jobs) -> tuple[tuple[str, str], ...]:
    """The result columns a table of ``jobs`` shows: a lone fibre's, a suspension's, or both."""
    boxes = {job.resolved.is_suspension for job in jobs}
    return (_LONE_COLUMNS if False in boxes else ()) + (_BOX_COLUMNS if True in boxes else ())


def _aligned(head: list[str], rows: list[list]) -> str:
    """``head`` and ``rows`` as text columns, each as wide as its widest cell."""
    widths = [max(len(str(x)) for x in col) for col in zip(head, *rows)]
    return "\n".join("  ".join(str(x).ljust(w) for x, w in zip(line, widths)).rstrip() for line in [head, *rows])


def _job_table(jobs, df=None) -> str:
    """One line per job: trial, swept values, groups, and results where there are some (a
    lone fibre's crossings, a suspension's averages)."""
    from fibrerun.simulation.summary import format_number as _fmt

    columns = _result_columns(jobs)
    rows = []
    by_id = {} if df is None else {r["job_id"]: r for r in df.to_dict("records")}
    for job in jobs:
        g = job.resolved.describe()
        r = by_id.get(job.id, {})
        params = " ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in job.params.items())
        rows.append(
            [job.id, job.trial, params, str(g["N"]), _fmt(g["k_el"]), _fmt(g["Re_p"]), _fmt(job.resolved.dt)]
            + (
                [f"{job.cost:.2e}", "done" if r.get("status") == "ok" else ""]
                if df is None or not r
                else [*(_fmt(r.get(key), 4) for _, key in columns), r.get("status", ""), _fmt(r.get("wall_s"), 3)]
            )
        )
    head = ["job", "trial", "sweep", "N", "k_el", "Re_p", "dt"]
    head += ["est. element-steps", ""] if df is None else [*(name for name, _ in columns), "status", "wall s"]
    return _aligned(head, rows)


def _ensemble_table(campaign, df) -> str:
    """One line per ensemble of a campaign with replicates: trial, swept values, replicates run
    ok, and each result column's mean +- the half-width of its 95 % interval."""
    from fibrerun.campaigns.ensembles import ensemble_of, ensembles
    from fibrerun.simulation.summary import format_number as _fmt

    columns = [c for c in _result_columns(campaign.jobs) if c[0] != "+-"]
    params = list(dict.fromkeys(k for job in campaign.jobs for k, _ in ensemble_of(job)[1]))
    head = ["trial", "sweep", "ok", *(f"{name} (95 %)" for name, _ in columns)]
    rows = []
    for r in ensembles(campaign, df).to_dict("records"):
        cells = [r["trial"], " ".join(f"{k}={_fmt(r[k])}" for k in params), f"{r['ok']}/{r['replicates']}"]
        for _, key in columns:
            mean, high = r.get(key, math.nan), r.get(key + "_ci_high", math.nan)
            interval = f" +- {_fmt(high - mean, 2)}" if math.isfinite(high) else ""
            cells.append(_fmt(mean, 4) + interval if math.isfinite(mean) else "")
        rows.append(cells)
    return _aligned(head, rows)


def _cmd_campaign(args) -> int:
    import time

    from fibrerun.campaigns import ResultStore, load_campaign, run_campaigns
    from fibrerun.campaigns.ensembles import has_replicates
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
            for (_, kept), original in zip(overridden, campaigns):
                if kept:
                    print(
                        f"{original.name}: {', '.join(kept)} kept on their own integrator ({args.scheme} cannot "
                        f"run their effects)",
                        file=sys.stderr,
                    )
            campaigns = [c for c, _ in overridden]
    except SceneError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    stores = [ResultStore(Path(args.out) if args.out else Path(args.results) / c.name) for c in campaigns]
    if args.dry_run:
        for campaign, store in zip(campaigns, stores):
            done = store.ok_ids()
            print(
                f"{campaign.name}: {len(campaign.jobs)} jobs ({len([j for j in campaign.jobs if j.id in done])} done), "
                f"{sum(j.cost for j in campaign.jobs):.3e} element-steps estimated; results in {store.root}"
            )
            print(_job_table(campaign.jobs))
        return EXIT_OK
    tic = time.perf_counter()
    try:
        reports = run_campaigns(
            list(zip(campaigns, stores)),
            workers=args.workers,
            scheduler=args.scheduler,
            processes=args.processes,
            force=args.force,
            progress=not args.no_progress and sys.stderr.isatty(),
            batch_cost=args.batch_cost,
            max_lanes=args.max_lanes,
        )
    except StoreBusy as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    wall = time.perf_counter() - tic
    ok = True
    for campaign, store in zip(campaigns, stores):
        report = reports[campaign.name]
        campaign = report.campaign or campaign  # a refined campaign as it grew
        df = store.read()
        if len(campaigns) > 1:
            print(f"# {campaign.name}")
        print(_job_table(campaign.jobs, df))
        if has_replicates(campaign):
            print(f"ensembles ({store.ensembles_path}):")
            print(_ensemble_table(campaign, df))
        print(f"results: {store.results_dir}  ({report.skipped} already done, {len(report.statuses)} run)")
        statuses = dict(zip(df["job_id"], df["status"]))
        ok = ok and all(statuses.get(j.id) == "ok" for j in campaign.jobs)
    print(f"wall time: {wall:.1f} s for {sum(len(r.statuses) for r in reports.values())} jobs run")
    if any(r.interrupted for r in reports.values()):
        print("interrupted: finished jobs are saved; run again to resume", file=sys.stderr)
        return EXIT_INTERRUPTED
    return EXIT_OK if ok else EXIT_FAILED


def _warm_sources(paths: list[str]) -> list[tuple[dict, bool]]:
    """(scene, batched) pairs for the kernels the files need: a scene file's own kernel, and
    each distinct kernel a campaign's tasks will run."""
    from fibrerun.campaigns.execute import batches, kernel_representatives
    from fibrerun.campaigns.spec import load_campaign
    from fibrerun.scenes import load_scene
    from fibrerun.scenes.yamlio import load_yaml_file

    pairs = []
    for path in paths:
        data = load_yaml_file(path).data
        if isinstance(data, dict) and "fibre" in data:
            pairs.append((load_scene(Path(path)).scene.model_dump(mode="json"), False))
        else:
            campaign = load_campaign(path)
            pairs += kernel_representatives(batches(list(campaign.jobs), 2.0e7, os.cpu_count() or 1))
    return pairs


def _cmd_warm(args) -> int:
    from fibrerun.scenes import SceneError, load_scene
    from fibrerun.simulation import compile_kernel, kernel_key
    from fibrerun.simulation.schemes import scheme_of

    paths = args.files or sorted(
        str(p) for p in [*Path("campaigns").glob("*.yaml"), *Path("campaigns/scenes").glob("*.yaml")]
    )
    try:
        pairs = _warm_sources(paths)
    except SceneError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    seen, total = set(), 0.0
    for scene, batched in pairs:
        resolved = load_scene(scene)
        key = kernel_key(resolved, batched)
        if key in seen:
            continue
        seen.add(key)
        seconds = compile_kernel(resolved, batched)
        total += seconds
        print(f"{seconds:6.2f} s  {scheme_of(resolved).describe(key)}")
    print(f"{len(seen)} kernels compiled or loaded in {total:.1f} s, for {len(paths)} files")
    return EXIT_OK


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
    from fibrerun.reports.data import MissingResults
    from fibrerun.reports.thesis import build
    from fibrerun.scenes import SceneError

    tic = time.perf_counter()
    try:
        files, _ = build(
            Path(args.campaigns),
            Path(args.results),
            Path(args.out),
            run=not args.no_run,
            workers=args.workers,
            progress=not args.no_progress and sys.stderr.isatty(),
        )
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


def _cmd_export(args) -> int:
    from fibrerun.reports.frames import NoFrames, export_vtk, read_run

    try:
        written = export_vtk(read_run(args.run), args.vtk)
    except (NoFrames, ImportError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"wrote {len(written) - 1} frames and {written[-1]} (open it in ParaView)")
    return EXIT_OK


def _cmd_animate(args) -> int:
    from fibrerun.reports.frames import NoFrames, animate, read_run, snapshot

    if args.every < 1:
        print("error: --every must be at least 1", file=sys.stderr)
        return EXIT_BAD_INPUT
    run_path = Path(args.run)
    try:
        run = read_run(run_path)
        if args.snapshot:
            print(f"wrote {snapshot(run, args.snapshot)}")
            return EXIT_OK
        default = (run_path if run_path.is_dir() else run_path.parent) / "animation.gif"
        print(f"wrote {animate(run, args.out or default, every=args.every)} ({len(run.times[:: args.every])} frames)")
    except NoFrames as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="fibrerun", description="Flexible fibres tumbling in shear flow (Wherrett 1996)."
    )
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
    camp.add_argument("--workers", type=int, default=None, help="local workers (default: one per core)")
    kind = camp.add_mutually_exclusive_group()
    kind.add_argument(
        "--processes",
        action="store_const",
        const=True,
        default=None,
        help="local workers as processes (default beyond 500 jobs: each job isolated, about 2 s to start)",
    )
    kind.add_argument(
        "--threads",
        action="store_const",
        const=False,
        dest="processes",
        help="local workers as threads of this process (default up to 500 jobs: they start at once)",
    )
    camp.add_argument("--scheduler", metavar="ADDRESS", help="run on an existing dask cluster instead")
    camp.add_argument(
        "--out", metavar="DIR", help="results folder of a single campaign (default: RESULTS/<campaign name>)"
    )
    camp.add_argument("--results", default="results", metavar="ROOT", help="results root, one folder per campaign")
    camp.add_argument(
        "--scheme",
        choices=SCHEMES,
        help="run every job with this integrator (where its effects allow); results in <name>.<scheme>",
    )
    camp.add_argument("--dt", metavar="DT", help="with --scheme: the time step (a number or auto)")
    camp.add_argument("--force", action="store_true", help="rerun jobs that already have an ok row")
    camp.add_argument("--no-progress", action="store_true", help="no progress bar")
    camp.add_argument(
        "--batch-cost",
        type=float,
        default=2.0e7,
        metavar="ELEMENT_STEPS",
        help="group jobs cheaper than this into one task (default 2e7)",
    )
    camp.add_argument(
        "--max-lanes",
        type=int,
        default=None,
        metavar="B",
        help="most fibres advanced together by one kernel call (default 16; 1: none)",
    )
    camp.set_defaults(handler=_cmd_campaign)
    warm = sub.add_parser("warm", help="compile the kernels that scene and campaign files need (make setup runs it)")
    warm.add_argument(
        "files", nargs="*", help="scene or campaign files (default: campaigns/*.yaml, campaigns/scenes/*.yaml)"
    )
    warm.set_defaults(handler=_cmd_warm)
    status = sub.add_parser("status", help="summarise a campaign's results folder")
    status.add_argument("dir", help="results folder")
    status.set_defaults(handler=_cmd_status)
    export = sub.add_parser("export", help="write a run's frames as ParaView files (one per frame, and a .pvd)")
    export.add_argument("run", help="a run's folder (fibrerun run --out DIR) or a trajectory.parquet")
    export.add_argument("--vtk", required=True, metavar="OUT_DIR", help="where the .vtu files and frames.pvd go")
    export.set_defaults(handler=_cmd_export)
    anim = sub.add_parser("animate", help="animate a run's frames (GIF, or MP4 where ffmpeg is installed)")
    anim.add_argument("run", help="a run's folder (fibrerun run --out DIR) or a trajectory.parquet")
    anim.add_argument("--out", metavar="FILE", help="the .gif or .mp4 to write (default: RUN/animation.gif)")
    anim.add_argument("--every", type=int, default=1, metavar="K", help="draw every K-th frame (default 1)")
    anim.add_argument("--snapshot", metavar="PNG", help="write a picture of the last frame instead")
    anim.set_defaults(handler=_cmd_animate)
    report = sub.add_parser(
        "report", help="run the thesis campaigns (what is missing) and build reports/thesis.md, .html"
    )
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
