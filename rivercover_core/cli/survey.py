"""CLI: `importlog`, `report` and `depth`: what the vehicle brought back, against the plan and as a depth map."""
from __future__ import annotations

import argparse
import os

from . import add_quiet, stderr_printer
from ..errors import RiverCoverError

POSITION_SOURCES = ("AUTO", "GLOBAL_POSITION_INT", "GPS_RAW_INT", "GPS", "POS")
DEPTH_SOURCES = ("AUTO", "DISTANCE_SENSOR", "RANGEFINDER", "RFND")


def _float(text: str, positive: bool = False, what: str = "a number") -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not {what}") from None
    if positive and not value > 0:
        raise argparse.ArgumentTypeError(f"{text!r} must be greater than 0")
    return value


def _positive(text: str) -> float:
    return _float(text, positive=True, what="a positive number")


def _share(text: str) -> float:
    value = _float(text, what="a share between 0 and 0.5")
    if not 0 <= value <= 0.5:
        raise argparse.ArgumentTypeError(f"{text!r} must be between 0 and 0.5")
    return value


def _orientation(text: str) -> int | None:
    if text.lower() in ("any", "all"):
        return None
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a MAV_SENSOR_ORIENTATION number (25 = down) or 'any'") from None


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


def _check_ext(path: str, allowed: tuple[str, ...], option: str) -> None:
    if os.path.splitext(path)[1].lower() not in allowed:
        raise RiverCoverError(f"{option} {path!r}: unsupported extension; use {' or '.join(allowed)}")


def add_log_args(p, csv: bool = False, flag: bool = False) -> None:
    """The log (positional, or --log when `flag`) and how to read it."""
    what = "ArduPilot telemetry log (.tlog), DataFlash log (.bin)" + (" or sounding CSV (lon, lat, depth[, time])" if csv else "")
    if flag:
        p.add_argument("--log", required=True, metavar="LOG", help=what)
    else:
        p.add_argument("log", metavar="LOG_OR_CSV" if csv else "LOG", help=what)
    p.add_argument("--position-source", choices=POSITION_SOURCES, default="AUTO", type=str.upper, metavar="MSG",
                   help="position messages (default auto: GLOBAL_POSITION_INT, else GPS_RAW_INT; GPS, else POS in .bin)")
    p.add_argument("--depth-source", choices=DEPTH_SOURCES, default="AUTO", type=str.upper, metavar="MSG",
                   help="range messages (default auto: DISTANCE_SENSOR, else RANGEFINDER; RFND in .bin)")
    p.add_argument("--draft", type=float, default=0.0, metavar="M",
                   help="metres added to every range: transducer depth below the surface, or any offset (default 0)")
    p.add_argument("--min-range", type=float, metavar="M",
                   help="ranges at or below this are dropouts (default: the sensor's own minimum, else 0)")
    p.add_argument("--max-range", type=float, metavar="M",
                   help="ranges at or above this are dropouts (default: the sensor's own maximum)")
    p.add_argument("--orientation", type=_orientation, default=25, metavar="N|any",
                   help="rangefinder orientation to keep (MAV_SENSOR_ORIENTATION; default 25 = looking down)")
    p.add_argument("--sensor-id", type=int, metavar="N", help="keep only this rangefinder id / instance")
    p.add_argument("--sysid", type=int, metavar="N",
                   help="the vehicle's MAVLink system id in a .tlog (default: the one sending most positions)")
    p.add_argument("--max-gap", type=_positive, default=2.0, metavar="S",
                   help="a range is positioned only between fixes at most this far apart in time (default 2 s)")
    if csv:
        p.add_argument("--csv-epsg", type=int, metavar="EPSG",
                       help="CRS of a CSV's x/y (easting/northing) columns when they are not lon/lat degrees")


def log_options(args) -> dict:
    return dict(position_source=args.position_source, depth_source=args.depth_source, draft=args.draft,
                min_range=args.min_range, max_range=args.max_range, orientation=args.orientation,
                sensor_id=args.sensor_id, system_id=args.sysid, max_gap_s=args.max_gap)


def read_log_of(args, say):
    from ..survey.logs import read_log

    log = read_log(args.log, **log_options(args))
    for note in log.notes:
        if say is not None:
            say(note)
    return log


# ---------------------------------------------------------------- importlog


def cmd_importlog(args) -> int:
    from . import print_json
    from ..survey.logs import write_log_geojson, write_soundings_csv

    _check_ext(args.output, (".geojson", ".json"), "-o")
    if args.csv:
        _check_ext(args.csv, (".csv",), "--csv")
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

    _check_ext(args.output, (".geojson", ".json"), "-o")
    if args.png:
        _check_ext(args.png, (".png",), "--png")
    plan = load_plan(args.plan, args.spacing)
    water = None
    if args.water:
        from ..geo.river import load_river

        water = load_river(args.water, epsg=plan.epsg).water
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
    from ..survey.logs import read_soundings
    from ..geo.river import load_river

    _check_ext(args.output, (".tif", ".tiff"), "-o")
    if args.png:
        _check_ext(args.png, (".png",), "--png")
    if (args.upstream is None) != (args.downstream is None):
        raise RiverCoverError("give both --upstream and --downstream (the channel's ends), or neither")
    say = stderr_printer(args, "depth")
    soundings, notes = read_soundings(args.log, csv_epsg=args.csv_epsg, **log_options(args))
    for note in notes:
        if say is not None:
            say(note)
    river = load_river(args.water)
    to_sn = None
    if args.upstream is not None:
        from ..model.channel import build_channel

        to_sn = build_channel(river, args.upstream, args.downstream, snap_tolerance=args.snap_tolerance).to_sn
    dmap = depth_map_from_soundings(soundings, river, to_sn=to_sn, resolution=args.resolution,
                                    holdout=args.holdout, seed=args.seed, progress=_progress(say))
    write_depth_geotiff(dmap, args.output)
    if args.png:
        from ..survey.logs import track_xy
        from ..views.render import plot_depth_map

        plot_depth_map(dmap, args.png, soundings_xy=track_xy(soundings, dmap.epsg))
    print_json({**dmap.summary(), "notes": list(notes), "output": args.output, "png": args.png})
    return 0


def register(sub) -> None:
    from . import parse_lonlat

    p = sub.add_parser("importlog", help="track and soundings of an ArduPilot log to GeoJSON (and a sounding CSV)",
                       description="Read a .tlog or .bin: the track (positions) and the soundings (ranges + draft, "
                                   "positioned by interpolation, dropouts removed).")
    add_log_args(p)
    p.add_argument("-o", "--output", required=True, metavar="OUT.geojson",
                   help="GeoJSON (WGS84) with the track and one point a sounding")
    p.add_argument("--csv", metavar="SOUNDINGS.csv", help="also write the soundings as lon, lat, depth, time")
    p.add_argument("--no-soundings", action="store_true", help="leave the sounding points out of the GeoJSON")
    add_quiet(p)
    p.set_defaults(func=cmd_importlog)

    p = sub.add_parser("report", help="planned vs flown: cross-track error, time, speed and coverage per pass",
                       description="Match the log's track to the plan's survey passes; per pass cross-track error, "
                                   "time, speed, and the swath achieved (track buffered by spacing / 2) with its gaps.")
    add_log_args(p)
    p.add_argument("--plan", required=True, metavar="PLAN",
                   help="the saved plan (.geojson written by rivercover), or the mission that flew (.waypoints, .plan)")
    p.add_argument("--spacing", type=_positive, metavar="M",
                   help="line spacing of a mission file given as --plan (a saved plan carries its own)")
    p.add_argument("-o", "--output", required=True, metavar="REPORT.geojson", help="report GeoJSON (WGS84) to write")
    p.add_argument("--png", metavar="REPORT.png", help="also draw the report to this PNG")
    p.add_argument("--water", metavar="WATER", help="water mask or polygon: coverage is clipped to it and also given for it")
    p.add_argument("--max-offset", type=_positive, metavar="M",
                   help="farthest a point may be from a pass to count as on it (default: the plan's spacing)")
    p.add_argument("--heading-tolerance", type=_positive, default=45.0, metavar="DEG",
                   help="largest angle between the track and a pass for a point to count as on it (default 45)")
    add_quiet(p)
    p.set_defaults(func=cmd_report)

    p = sub.add_parser("depth", help="depth map (GeoTIFF: mean and std) of the soundings by Gaussian-process regression",
                       description="Gaussian-process depth map over the water: a kernel aligned with the channel "
                                   "(the centreline between --upstream and --downstream, else the soundings' principal "
                                   "axis), mean and standard deviation bands, hold-out RMSE reported.")
    add_log_args(p, csv=True)
    p.add_argument("--water", required=True, metavar="WATER", help="water mask GeoTIFF or river polygon file")
    p.add_argument("-o", "--output", required=True, metavar="DEPTH.tif", help="GeoTIFF to write (2 bands, float32)")
    p.add_argument("--png", metavar="DEPTH.png", help="also draw the mean depth and its standard deviation to this PNG")
    p.add_argument("--upstream", type=parse_lonlat, metavar="LON,LAT", help="upstream end of the reach (WGS84)")
    p.add_argument("--downstream", type=parse_lonlat, metavar="LON,LAT", help="downstream end of the reach (WGS84)")
    p.add_argument("--snap-tolerance", type=float, default=500.0, metavar="M",
                   help="how far an end may be from the water (default 500 m)")
    p.add_argument("--resolution", type=_positive, default=2.0, metavar="M", help="grid cell size (default 2 m)")
    p.add_argument("--holdout", type=_share, default=0.1, metavar="F",
                   help="share of soundings held out to measure the error (default 0.1)")
    p.add_argument("--seed", type=int, default=0, help="seed of the hold-out draw and the fitting subsample")
    add_quiet(p)
    p.set_defaults(func=cmd_depth)
