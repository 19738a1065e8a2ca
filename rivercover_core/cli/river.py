"""CLI: `synth`, `watermask` and `channel`, plus the river/channel options other commands share."""
from __future__ import annotations

import json

from ..errors import RiverCoverError
from ..fileio import atomic_write


def river_from_args(args):
    from ..pipeline import load_water

    return load_water(args)


def channel_from_args(args, progress=None):
    from ..pipeline import reach_channel

    return reach_channel(river_from_args(args), args, progress=progress)


def cmd_channel(args) -> int:
    from ..geo.river import polygons_of
    from ..options import CHANNEL, by_name
    from ..pipeline import check_extension
    from ..views.layers import channel_features, feature_collection, water_feature
    from ..views.render import plot_channel

    check_extension(args.output, by_name(CHANNEL)["output"])
    if args.png:
        check_extension(args.png, by_name(CHANNEL)["png"])
    ch = channel_from_args(args)
    feats = [water_feature(ch.river, ch.water, reach=True)] + channel_features(ch)
    with atomic_write(args.output) as fh:
        json.dump(feature_collection(feats, "rivercover channel"), fh)
    if args.png:
        plot_channel(ch, args.png)
    summary = {"length_m": round(ch.length, 1), "median_width_m": round(ch.median_width, 1),
               "min_width_m": round(float(ch.width.min()), 1), "max_width_m": round(float(ch.width.max()), 1),
               "stations": len(ch.s), "ds_m": round(ch.ds, 2), "islands_in_reach": sum(len(p.interiors) for p in polygons_of(ch.water)),
               "epsg": ch.river.epsg, "output": args.output}
    from . import print_json

    print_json(summary)
    return 0


def cmd_watermask(args) -> int:
    from ..options import WATERMASK, by_name
    from ..pipeline import check_extension
    from ..views.layers import feature_collection, water_feature

    check_extension(args.output, by_name(WATERMASK)["output"])
    river = river_from_args(args)
    with atomic_write(args.output) as fh:
        json.dump(feature_collection([water_feature(river)], "rivercover water"), fh)
    from . import print_json

    print_json({"area_m2": round(river.water.area, 1), "islands": river.islands, "epsg": river.epsg,
                "output": args.output})
    return 0


def cmd_synth(args) -> int:
    from ..geo.synth import SynthParams, make_synth, write_synth

    if args.width <= 0 or args.length <= 0:
        raise RiverCoverError("--width and --length must be positive metres")
    if args.length < 4 * args.width:
        raise RiverCoverError(f"--length {args.length} m is too short for width {args.width} m; give at least 4 widths")
    p = SynthParams(seed=args.seed, length=args.length, width=args.width, theta0=args.theta0,
                    skewness=args.skewness, flatness=args.flatness, islands=args.islands,
                    width_variation=args.width_variation, lon=args.at[0], lat=args.at[1])
    river = make_synth(p)
    paths = write_synth(river, args.output)
    from . import print_json

    print_json({"length_m": round(river.length, 1), "islands": len(river.islands),
                "upstream": list(river.upstream), "downstream": list(river.downstream), "files": paths})
    return 0


def register(sub) -> None:
    from . import add_options, add_quiet, parse_lonlat
    from ..options import CHANNEL, WATERMASK

    p = sub.add_parser("channel", help="channel model of a reach: centreline, widths, curvature, banks")
    add_quiet(p)
    add_options(p, CHANNEL)
    p.set_defaults(func=cmd_channel)

    p = sub.add_parser("watermask", help="water mask raster (or polygon) to a river polygon GeoJSON, islands as holes")
    add_quiet(p)
    add_options(p, WATERMASK)
    p.set_defaults(func=cmd_watermask)

    p = sub.add_parser("synth", help="a synthetic meandering river (Kinoshita curve) with its truth")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="folder to write into")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--length", type=float, default=4000.0, help="reach length, m (default 4000)")
    p.add_argument("--width", type=float, default=100.0, help="mean width, m (default 100)")
    p.add_argument("--width-variation", type=float, default=0.25, help="relative width change along s")
    p.add_argument("--theta0", type=float, default=1.2, help="Kinoshita maximum angle, rad (default 1.2)")
    p.add_argument("--skewness", type=float, default=0.02)
    p.add_argument("--flatness", type=float, default=0.02)
    p.add_argument("--islands", type=int, default=0, help="number of islands in the channel")
    p.add_argument("--at", type=parse_lonlat, default=(-80.65, 33.76), metavar="LON,LAT",
                   help="where to put it (default -80.65,33.76)")
    p.set_defaults(func=cmd_synth)
