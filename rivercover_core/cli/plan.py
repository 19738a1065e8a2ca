"""CLI: `plan`: water + ends + spacing -> a survey plan, written in the format of -o's extension."""
from __future__ import annotations

import os
import sys

from ..errors import RiverCoverError


def cmd_plan(args) -> int:
    from . import print_json
    from .river import channel_from_args, check_output
    from ..mission import FORMATS, write_output
    from ..coverage.planners import make_plan

    ext = os.path.splitext(args.output)[1].lower()
    if ext not in FORMATS:
        raise RiverCoverError(f"-o {args.output!r}: unknown format {ext or '(none)'!r}; use one of {', '.join(FORMATS)}")
    if args.png:
        check_output(args.png, (".png",), "--png")
    if args.speed <= 0:
        raise RiverCoverError(f"--speed must be a positive vehicle speed in m/s, not {args.speed}")
    shallow_out = shallow_path(args.output) if args.depth_raster and args.sensor == "multibeam" else None
    progress = None if args.quiet else _terminal_progress()
    channel = channel_from_args(args, progress=progress)
    from ..coverage.lanes import survey_spacing

    choice = survey_spacing(channel, args.spacing, sensor_from_args(args))
    options = {k: v for k, v in (("angle", args.angle), ("crossing_length", args.crossing_length),
                                 ("min_cluster_length", args.min_cluster_length)) if v is not None}
    options.update(_current_options(args, channel))
    plan = make_plan(channel, args.method, choice, start_lonlat=args.start, clearance=args.clearance,
                     max_deviation=args.max_deviation, progress=progress, **options)
    if progress:
        sys.stderr.write("\n")
    for note in plan.info.get("warnings", []):
        print(f"rivercover: warning: {note}", file=sys.stderr)
    written = write_output(plan, args.output, speed=args.speed, max_items=args.max_items,
                           max_deviation=plan.info["max_deviation_m"], rtl=args.rtl, transit_speed=args.transit_speed,
                           log=None if args.quiet else (lambda line: print(f"rivercover: {line}", file=sys.stderr)))
    summary = _summary(plan, channel, args, options)
    if shallow_out and plan.shallow is not None:
        written.append(write_shallow(plan, shallow_out))
    if args.png:
        from ..views.render import plot_plan

        plot_plan(plan, channel.river.water, args.png, reach=channel.water)
        written.append(args.png)
    summary["files"] = written
    print_json(summary)
    return 0


def _summary(plan, channel, args, options) -> dict:
    base = {
        "method": plan.method, "path_length_m": round(plan.length, 1), "survey_length_m": round(plan.survey_length, 1),
        "survey_legs": len(plan.passes), "reach_length_m": round(channel.length, 1),
        "median_width_m": round(channel.median_width, 1), "closed": plan.closed,
        "spacing_m": round(plan.spacing, 2), "clearance_m": round(plan.info["clearance_m"], 2),
        **{k: plan.info[k] for k in DESIGN_KEYS if k in plan.info},
    }
    for key in ("clusters", "segments"):
        if key in plan.info:
            base[key] = [{k: (round(v, 1) if isinstance(v, float) else v) for k, v in c.items()} for c in plan.info[key]]
    from ..objectives.simulate import summary as simulate_summary

    sim = simulate_summary(plan, channel, options.get("current"), options.get("vehicle"))
    base.update({k: v for k, v in sim.items() if k not in base})
    return base


DESIGN_KEYS = ("spacing_rule", "bank_strips_m2", "bank_strips_share", "shallow_m2", "shallow_share", "min_depth_m")


def sensor_from_args(args):
    """The sensor options, or None when no --sensor is given (then --spacing sets the spacing)."""
    from ..model.sensors import SensorOptions

    if args.sensor is None:
        for name in ("standard", "swath_angle", "depth_raster"):
            if getattr(args, name) is not None:
                raise RiverCoverError(f"--{name.replace('_', '-')} belongs to a sensor; give --sensor singlebeam or "
                                      f"multibeam with it, or leave it out and give --spacing")
        return None
    return SensorOptions(sensor=args.sensor, standard=args.standard, swath_angle=args.swath_angle,
                         overlap=args.overlap, depth=args.depth, depth_raster=args.depth_raster,
                         min_depth=args.min_depth)


def shallow_path(output: str) -> str:
    """Where the shallow-water layer goes: beside the plan, OUT_shallow.geojson."""
    return os.path.splitext(output)[0] + "_shallow.geojson"


def write_shallow(plan, path: str) -> str:
    from ..coverage.plan import shallow_feature
    from ..fileio import atomic_write
    import json

    doc = {"type": "FeatureCollection", "name": "rivercover shallow water", "features": [shallow_feature(plan)]}
    with atomic_write(path) as fh:
        json.dump(doc, fh)
    return path


def _current_options(args, channel) -> dict:
    """The current and vehicle models: the optimal planner plans with them, every plan is timed."""
    from .simulate import current_from_args, vehicle_from_args

    return {"current": current_from_args(args, channel), "vehicle": vehicle_from_args(args, speed=args.speed)}


def _terminal_progress():
    if not sys.stderr.isatty():
        return None
    last = [-1]

    def show(fraction, message=""):
        pct = int(fraction * 100)
        if pct != last[0]:
            last[0] = pct
            bar = "#" * (pct // 4)
            sys.stderr.write(f"\r[{bar:<25}] {pct:3d}% {message[:40]:<40}")
            sys.stderr.flush()

    return show


def register(sub) -> None:
    from .river import add_water_args
    from ..coverage.planners import METHODS

    p = sub.add_parser("plan", help="plan a coverage survey of a reach and write it (mission, lines, GeoJSON)")
    add_water_args(p)
    from . import parse_lonlat

    p.add_argument("--start", type=parse_lonlat, metavar="LON,LAT", help="launch point (default: the downstream end)")
    p.add_argument("--spacing", type=float, metavar="M",
                   help="line spacing, the sensor footprint (m); or let --sensor set it")
    add_sensor_args(p)
    p.add_argument("--method", choices=list(METHODS), default="mcover", help="coverage method (default mcover)")
    p.add_argument("--clearance", type=float, metavar="M",
                   help="keep survey passes this far off the banks (default 5 m, at most half the narrowest swath)")
    p.add_argument("--max-deviation", type=float, default=1.0, metavar="M",
                   help="waypoints are thinned to this cross-track deviation (default 1 m)")
    p.add_argument("--angle", type=float, help="Z-cover: zig-zag angle to the flow, degrees (default 30)")
    p.add_argument("--crossing-length", type=float, metavar="M", help="M-cover: along-channel span of a crossing (default half a width)")
    p.add_argument("--min-cluster-length", type=float, metavar="M", help="L-cover: shortest width cluster (default 5 widths)")
    p.add_argument("--speed", type=float, default=1.5, metavar="M/S", help="survey speed through the water (default 1.5 m/s)")
    p.add_argument("--transit-speed", type=float, metavar="M/S", help="speed on transit legs (a DO_CHANGE_SPEED each way)")
    p.add_argument("--max-items", type=int, default=700, help="vehicle mission item limit; longer missions are split (default 700)")
    p.add_argument("--rtl", action="store_true", help="end the mission with RETURN_TO_LAUNCH")
    from .simulate import add_current_args, add_vehicle_args

    add_current_args(p)
    add_vehicle_args(p, speed=False)
    p.add_argument("-o", "--output", required=True, help="output file; its extension picks the format")
    p.add_argument("--png", help="also draw the plan to this PNG")
    p.set_defaults(func=cmd_plan)


def add_sensor_args(p) -> None:
    """--sensor and its options; --depth is the current model's mean depth too (add_current_args)."""
    from ..model.sensors import IHO_STANDARDS, SENSORS, SensorOptions

    d = SensorOptions()
    g = p.add_argument_group("sensor (instead of --spacing)")
    g.add_argument("--sensor", choices=SENSORS, help="set the spacing from the sensor: singlebeam (with --standard) "
                                                      "or multibeam (with --swath-angle), and --depth or --depth-raster")
    g.add_argument("--standard", choices=list(IHO_STANDARDS),
                   help="singlebeam: IHO S-44 order; 1b: max(3 x mean depth, 25 m), 2: max(4 x mean depth, 200 m)")
    g.add_argument("--swath-angle", type=float, metavar="DEG", help="multibeam: total swath angle, e.g. 120")
    g.add_argument("--overlap", type=float, default=d.overlap, metavar="PCT",
                   help=f"multibeam: overlap of neighbouring swaths, percent (default {d.overlap:g})")
    g.add_argument("--depth-raster", metavar="TIF",
                   help="depth GeoTIFF (band 1, metres, any CRS; e.g. from 'rivercover depth'): multibeam lanes "
                        "placed by the local depth; singlebeam: its mean depth")
    g.add_argument("--min-depth", type=float, default=d.min_depth, metavar="M",
                   help=f"with --depth-raster: water shallower than this is not planned (default {d.min_depth:g} m)")
