"""CLI: `synth`, `watermask` and `channel`, plus the river/channel options other commands share."""
from __future__ import annotations

import json
import sys

from ..errors import RiverCoverError
from ..fileio import atomic_write


def add_water_args(p, ends: bool = True) -> None:
    from . import parse_lonlat

    import argparse

    p.add_argument("water", metavar="WATER", help="water mask GeoTIFF or river polygon file (any CRS)")
    p.add_argument("--quiet", "-q", action="store_true", default=argparse.SUPPRESS, help="no progress output")
    p.add_argument("--water-values", type=float, nargs="+", metavar="V",
                   help="raster values that mean water (default: any non-zero value)")
    p.add_argument("--water-min", type=float, metavar="V",
                   help="raster values at or above V are water (occurrence or probability rasters, e.g. 50)")
    p.add_argument("--min-area", type=float, metavar="M2",
                   help="drop water specks and fill land holes smaller than this (m^2; default 9 pixels)")
    if ends:
        p.add_argument("--upstream", type=parse_lonlat, required=True, metavar="LON,LAT", help="upstream end (WGS84)")
        p.add_argument("--downstream", type=parse_lonlat, required=True, metavar="LON,LAT", help="downstream end (WGS84)")
        p.add_argument("--snap-tolerance", type=float, default=500.0, metavar="M",
                       help="how far an end may be from the water (default 500 m)")
        p.add_argument("--ds", type=float, metavar="M", help="station spacing (default width / 10)")


def river_from_args(args, around=None):
    """The River of the WATER argument; `around` (ReachPoints) reads a raster only round the reach."""
    from ..geo.river import load_river

    if args.min_area is not None and args.min_area < 0:
        raise RiverCoverError(f"--min-area must be >= 0, not {args.min_area}")
    return load_river(args.water, water_values=args.water_values, min_area_m2=args.min_area, around=around,
                      water_min=args.water_min)


def reach_points(args):
    """The ends, launch point (if any) and snap tolerance of a command's arguments."""
    from ..geo.window import ReachPoints

    start = getattr(args, "start", None)
    return ReachPoints(ends=(tuple(args.upstream), tuple(args.downstream)),
                       others=(tuple(start),) if start else (), snap_tolerance_m=args.snap_tolerance)


def channel_from_args(args, progress=None):
    from ..model.channel import build_channel

    if args.ds is not None and args.ds <= 0:
        raise RiverCoverError(f"--ds must be a positive station spacing in metres, not {args.ds}")
    if args.snap_tolerance < 0:
        raise RiverCoverError(f"--snap-tolerance must be >= 0 m, not {args.snap_tolerance}")
    river = river_from_args(args, around=reach_points(args))
    for note in river.warnings:
        print(f"rivercover: note: {note}", file=sys.stderr)
    return build_channel(river, args.upstream, args.downstream, ds=args.ds,
                         snap_tolerance=args.snap_tolerance, progress=progress)


def check_output(path: str, allowed: tuple[str, ...], option: str = "-o") -> None:
    import os

    ext = os.path.splitext(path)[1].lower()
    if ext not in allowed:
        raise RiverCoverError(f"{option} {path!r}: unsupported extension; use one of {', '.join(allowed)}")


def cmd_channel(args) -> int:
    from ..views.layers import channel_features, feature_collection, water_feature
    from ..views.render import plot_channel
    from ..geo.river import polygons_of

    check_output(args.output, (".geojson", ".json"))
    if args.png:
        check_output(args.png, (".png",), "--png")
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
    from ..views.layers import feature_collection, water_feature

    if args.index:
        return watermask_from_image(args)
    check_output(args.output, (".geojson", ".json"))
    if (args.upstream is None) != (args.downstream is None):
        raise RiverCoverError("give both --upstream and --downstream (to read only the water round the reach), or neither")
    river = river_from_args(args, around=reach_points(args) if args.upstream else None)
    with atomic_write(args.output) as fh:
        json.dump(feature_collection([water_feature(river)], "rivercover water"), fh)
    from . import print_json

    for note in river.warnings:
        print(f"rivercover: note: {note}", file=sys.stderr)
    print_json({"area_m2": round(river.water.area, 1), "islands": river.islands, "epsg": river.epsg,
                **({"water": river.water_rule} if river.water_rule else {}), "output": args.output})
    return 0


def watermask_from_image(args) -> int:
    """`watermask IMAGE --index ndwi --bands G,NIR`: the scene's water as a mask GeoTIFF or a polygon."""
    from . import print_json
    from ..geo.imagery import read_scene, write_water_mask
    from ..geo.river import WaterRule, project_to_utm, water_polygons
    from ..views.layers import feature_collection, water_feature

    check_output(args.output, (".tif", ".tiff", ".geojson", ".json"))
    if not args.bands:
        raise RiverCoverError(f"--index {args.index} needs --bands: the band numbers of GREEN and the other band")
    if args.min_area is not None and args.min_area < 0:
        raise RiverCoverError(f"--min-area must be >= 0, not {args.min_area}")
    found, transform, crs = read_scene(args.water, args.index, args.bands, args.threshold, args.min_area)
    summary = found.summary()
    if args.output.lower().endswith((".tif", ".tiff")):
        write_water_mask(args.output, found, transform, crs)
    else:
        geom = water_polygons(found.water, transform, crs, WaterRule(), min_area_m2=0, name=repr(args.water))
        river = project_to_utm(geom, crs, source=args.water)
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
    from . import parse_lonlat
    from ..geo.imagery import DEFAULT_THRESHOLD, INDEXES

    p = sub.add_parser("channel", help="channel model of a reach: centreline, widths, curvature, banks")
    add_water_args(p)
    p.add_argument("-o", "--output", required=True, help="channel GeoJSON to write")
    p.add_argument("--png", help="also draw the channel to this PNG")
    p.set_defaults(func=cmd_channel)

    p = sub.add_parser("watermask", help="water mask raster (or polygon, or a satellite scene) to a river polygon "
                                         "GeoJSON, islands as holes")
    add_water_args(p, ends=False)
    p.add_argument("--upstream", type=parse_lonlat, metavar="LON,LAT",
                   help="with --downstream: read only the water round the reach (for large rasters)")
    p.add_argument("--downstream", type=parse_lonlat, metavar="LON,LAT", help="the other end of the reach")
    p.add_argument("--snap-tolerance", type=float, default=500.0, metavar="M",
                   help="how far an end may be from the water (default 500 m)")
    p.add_argument("--index", choices=sorted(INDEXES), help="WATER is a multispectral scene: trace water with this "
                   "index (ndwi: --bands GREEN,NIR; mndwi: --bands GREEN,SWIR)")
    p.add_argument("--bands", metavar="B1,B2", help="band numbers (1-based) of the index's two bands, in order")
    p.add_argument("--threshold", default=DEFAULT_THRESHOLD, metavar="V|otsu",
                   help="index value above which a pixel is water, or otsu (default)")
    p.add_argument("-o", "--output", required=True, help="GeoJSON to write (with --index also a mask .tif)")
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
