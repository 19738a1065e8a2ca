"""CLI: `synth`, `watermask` and `channel`, plus the river/channel options other commands share."""
from __future__ import annotations

import json
import sys

from ..errors import RiverCoverError
from ..fileio import atomic_write


def river_from_args(args):
    """The river of the WATER argument (read round the reach when the ends are given); its notes on stderr."""
    from ..pipeline import load_water

    river = load_water(args)
    for note in river.warnings:
        print(f"rivercover: note: {note}", file=sys.stderr)
    return river


def channel_from_args(args, progress=None):
    from ..pipeline import reach_channel

    return reach_channel(river_from_args(args), args, progress=progress)


def cmd_channel(args) -> int:
    from ..geo.vectors import polygons_of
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
               "epsg": ch.river.epsg, **({"water": ch.river.water_rule} if ch.river.water_rule else {}),
               "output": args.output}
    from . import print_json

    print_json(summary)
    return 0


def cmd_watermask(args) -> int:
    from ..options import WATERMASK, by_name
    from ..pipeline import check_extension
    from ..views.layers import feature_collection, water_feature

    check_extension(args.output, by_name(WATERMASK)["output"])
    if args.index:
        return watermask_from_image(args)
    if args.output.lower().endswith((".tif", ".tiff")):
        raise RiverCoverError(f"-o {args.output!r}: a mask GeoTIFF is written from a scene (--index); give a .geojson")
    river = river_from_args(args)
    with atomic_write(args.output) as fh:
        json.dump(feature_collection([water_feature(river)], "rivercover water"), fh)
    from . import print_json

    print_json({"area_m2": round(river.water.area, 1), "islands": river.islands, "epsg": river.epsg,
                **({"water": river.water_rule} if river.water_rule else {}), "output": args.output})
    return 0


def watermask_from_image(args) -> int:
    """`watermask IMAGE --index ndwi --bands G,NIR`: the scene's water as a mask GeoTIFF or a polygon."""
    from . import print_json
    from ..geo.imagery import read_scene, river_of_scene, write_water_mask
    from ..views.layers import feature_collection, water_feature

    if not args.bands:
        raise RiverCoverError(f"--index {args.index} needs --bands: the band numbers of GREEN and the other band")
    found, transform, crs = read_scene(args.water, args.index, args.bands, args.threshold, args.min_area)
    summary = found.summary()
    if args.output.lower().endswith((".tif", ".tiff")):
        write_water_mask(args.output, found, transform, crs)
    else:
        river = river_of_scene(found, transform, crs, source=args.water, name=repr(args.water))
        with atomic_write(args.output) as fh:
            json.dump(feature_collection([water_feature(river)], "rivercover water"), fh)
        summary.update({"area_m2": round(river.water.area, 1), "islands": river.islands, "epsg": river.epsg})
    print_json({**summary, "output": args.output})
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
    from . import add_command, parse_lonlat
    from ..options import CHANNEL, WATERMASK

    add_command(sub, "channel", CHANNEL, cmd_channel, help="channel model of a reach: centreline, widths, curvature, banks")

    add_command(sub, "watermask", WATERMASK, cmd_watermask,
                help="water mask raster (or polygon, or a satellite scene) to a river polygon GeoJSON, islands as holes")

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
