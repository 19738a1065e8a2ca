"""CLI: `importlog`, `report` and `depth`: what the vehicle brought back, against the plan and as a depth map."""
from __future__ import annotations

from . import add_command, add_options, stderr_printer
from ..errors import RiverCoverError
from ..options import DEPTH, IMPORTLOG, LOG_READING, REPORT, by_name, with_changes
from ..pipeline import check_extension


def _progress(say):
    if say is None:
        return None
    last = []

    def progress(_fraction: float, message: str = "") -> None:
        stage = message.split(" ")[:2]
        if message and (not last or last[-1] != stage):
            last[:] = [stage]
            say(message)

    return progress


def add_log_args(p) -> None:
    """The log, as --log, and how to read it (options.LOG_READING), for a command whose table lacks them."""
    add_options(p, with_changes(LOG_READING, log={"positional": False, "flag": "--log"}))


def read_log_of(args, say):
    from ..survey.logs import log_options_of, read_log

    log = read_log(args.log, **log_options_of(args))
    for note in log.notes:
        if say is not None:
            say(note)
    return log


# ---------------------------------------------------------------- importlog


def cmd_importlog(args) -> int:
    from . import print_json
    from ..survey.logs import write_log_geojson, write_soundings_csv

    _check_outputs(args, IMPORTLOG, "output", "csv")
    say = stderr_printer(args, "importlog")
    log = read_log_of(args, say)
    if args.csv and len(log.soundings) == 0:
        raise RiverCoverError(f"log {args.log!r} has no soundings to write to {args.csv!r}")
    write_log_geojson(log, args.output, with_soundings=not args.no_soundings)
    if args.csv:
        write_soundings_csv(log.soundings, args.csv)
    d = log.soundings.depth
    print_json({
        "track_points": len(log.track), "track_duration_s": round(log.track.duration, 3),
        "time_base": log.track.time_base, "soundings": len(log.soundings),
        "depth_min_m": round(float(d.min()), 3) if len(d) else None,
        "depth_max_m": round(float(d.max()), 3) if len(d) else None,
        "notes": list(log.notes), "output": args.output, "csv": args.csv,
    })
    return 0


# ---------------------------------------------------------------- report


def cmd_report(args) -> int:
    from . import print_json
    from ..mission.flown_plan import load_plan
    from ..survey.report import report_track, write_report_geojson, write_report_png

    _check_outputs(args, REPORT, "output", "png")
    plan = load_plan(args.plan, args.spacing)
    water = None
    if args.water:
        from ..geo.river import load_river

        water = load_river(args.water, water_values=args.water_values, min_area_m2=args.min_area, epsg=plan.epsg,
                           water_min=args.water_min, around=plan.reach_points()).water
    say = stderr_printer(args, "report")
    log = read_log_of(args, say)
    rep = report_track(plan, log.track, water, max_offset=args.max_offset,
                       heading_tolerance_deg=args.heading_tolerance)
    write_report_geojson(rep, args.output)
    if args.png:
        write_report_png(rep, args.png, water)
    print_json({**rep.summary(), "output": args.output, "png": args.png})
    return 0


# ---------------------------------------------------------------- depth


def cmd_depth(args) -> int:
    from ..survey.bathymetry import depth_map_from_soundings, write_depth_geotiff
    from . import print_json
    from ..survey.logs import log_options_of, read_soundings
    from ..geo.river import load_river
    from ..pipeline import reach_channel

    _check_outputs(args, DEPTH, "output", "png")
    if (args.upstream is None) != (args.downstream is None):
        raise RiverCoverError("give both --upstream and --downstream (the channel's ends), or neither")
    say = stderr_printer(args, "depth")
    soundings, notes = read_soundings(args.log, csv_epsg=args.csv_epsg, **log_options_of(args))
    for note in notes:
        if say is not None:
            say(note)
    river = load_river(args.water, water_values=args.water_values, min_area_m2=args.min_area,
                       water_min=args.water_min)
    to_sn = None if args.upstream is None else reach_channel(river, args).to_sn
    dmap = depth_map_from_soundings(soundings, river, to_sn=to_sn, resolution=args.resolution, holdout=args.holdout,
                                    seed=args.seed, n_fit=args.fit_soundings, progress=_progress(say))
    write_depth_geotiff(dmap, args.output)
    if args.png:
        from ..survey.logs import track_xy
        from ..views.render import plot_depth_map

        plot_depth_map(dmap, args.png, soundings_xy=track_xy(soundings, dmap.epsg))
    print_json({**dmap.summary(), "notes": list(notes), "output": args.output, "png": args.png})
    return 0


def _check_outputs(args, options, *names) -> None:
    """The output files given have extensions their options allow."""
    table = by_name(options)
    for name in names:
        if getattr(args, name):
            check_extension(getattr(args, name), table[name])


def register(sub) -> None:
    add_command(sub, "importlog", IMPORTLOG, cmd_importlog,
                help="track and soundings of an ArduPilot log to GeoJSON (and a sounding CSV)",
                description="Read a .tlog or .bin: the track (positions) and the soundings (ranges + draft, "
                            "positioned by interpolation, dropouts removed).")
    add_command(sub, "report", REPORT, cmd_report,
                help="planned vs flown: cross-track error, time, speed and coverage per pass",
                description="Match the log's track to the plan's survey passes; per pass cross-track error, "
                            "time, speed, and the swath achieved (track buffered by spacing / 2) with its gaps.")
    add_command(sub, "depth", DEPTH, cmd_depth,
                help="depth map (GeoTIFF: mean and std) of the soundings by Gaussian-process regression",
                description="Gaussian-process depth map over the water: a kernel aligned with the channel "
                            "(the centreline between --upstream and --downstream, else the soundings' principal "
                            "axis), mean and standard deviation bands, hold-out RMSE reported.")
