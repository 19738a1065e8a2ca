"""CLI: `rivercover simulate PLAN --water W --upstream .. --downstream ..` prints the plan's time under a
current model as JSON; plus the current and vehicle options other commands (`plan`) share."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
from pyproj import Transformer

from ..errors import RiverCoverError


def add_current_args(p) -> None:
    from ..model import currents as cu
    from . import number_arg

    g = p.add_argument_group("current (default: the geometric model from the channel)")
    g.add_argument("--current-speed", type=number_arg("speed", 0.0), default=cu.MEAN_SPEED, metavar="M/S",
                   help=f"mean current speed of the reach (default {cu.MEAN_SPEED})")
    g.add_argument("--depth", type=number_arg("depth", 0.0, strict=True), metavar="M",
                   help=f"mean depth of the reach: the flow depth H (default {cu.DEPTH}); plan's --sensor reads it too")
    g.add_argument("--friction", type=number_arg("friction coefficient", 0.0, strict=True), default=cu.FRICTION,
                   metavar="CF", help=f"bed friction coefficient Cf, typically 0.002-0.01 (default {cu.FRICTION})")
    g.add_argument("--gamma", type=number_arg("number"), default=cu.GAMMA,
                   help=f"bend-flow coefficient Gamma = 1 + (A + F^2)/2 (default {cu.GAMMA})")
    g.add_argument("--current-raster", metavar="TIF",
                   help="current GeoTIFF: bands u, v (m/s east, north) or speed, direction (deg toward, from north)")
    g.add_argument("--current-points", metavar="CSV",
                   help="ADCP/drifter CSV: lon, lat, speed (m/s), direction (deg the water flows toward, from north)")


def add_vehicle_args(p, speed: bool = True) -> None:
    """Vehicle options; speed=False where the command has its own speed option (plan's --speed)."""
    from ..model import vehicle as ve
    from . import number_arg

    g = p.add_argument_group("vehicle")
    if speed:
        g.add_argument("--vehicle-speed", type=number_arg("speed", 0.0, strict=True), default=ve.SPEED, metavar="M/S",
                       help=f"speed through the water (default {ve.SPEED})")
    g.add_argument("--turn-rate", type=number_arg("rate", 0.0, strict=True), default=ve.TURN_RATE, metavar="DEG/S",
                   help=f"fastest heading change (default {ve.TURN_RATE})")
    g.add_argument("--min-turn-radius", type=number_arg("radius", 0.0), default=0.0, metavar="M",
                   help="smallest turn radius; caps the turn rate at speed / radius (default 0: no cap)")


def current_from_args(args, channel):
    from ..model.currents import DEPTH, CurrentOptions, current_model

    return current_model(channel, CurrentOptions(
        mean_speed=args.current_speed, depth=DEPTH if args.depth is None else args.depth, friction=args.friction,
        gamma=args.gamma,
        raster=args.current_raster, points=args.current_points))


def vehicle_from_args(args, speed: float | None = None):
    from ..model.vehicle import Vehicle

    return Vehicle(speed=speed if speed is not None else args.vehicle_speed, turn_rate=args.turn_rate, min_turn_radius=args.min_turn_radius)


def plan_in_crs(plan, epsg: int):
    """The plan with its coordinates in another metric CRS (a river loaded in a different UTM zone)."""
    if plan.epsg == epsg:
        return plan
    fwd = Transformer.from_crs(plan.epsg, epsg, always_xy=True)

    def move(xy):
        xy = np.asarray(xy, float)
        x, y = fwd.transform(xy[..., 0], xy[..., 1])
        return np.stack([x, y], axis=-1)

    legs = tuple(replace(leg, coords=move(leg.coords)) for leg in plan.legs)
    return replace(plan, legs=legs, epsg=epsg, start=tuple(move(np.asarray(plan.start))))


def cmd_simulate(args) -> int:
    from . import print_json
    from .river import channel_from_args
    from ..coverage.plan import read_plan
    from ..objectives.simulate import summary

    if args.step <= 0:
        raise RiverCoverError(f"--step must be a positive length in metres, not {args.step}")
    plan = read_plan(args.plan)
    channel = channel_from_args(args)
    plan = plan_in_crs(plan, channel.river.epsg)
    current = current_from_args(args, channel)
    vehicle = vehicle_from_args(args)
    out = summary(plan, channel, current, vehicle, legs=args.legs, step=args.step)
    out = {"plan": args.plan, **out}
    print_json(out)
    return 0


def register(subparsers) -> None:
    from . import parse_lonlat

    p = subparsers.add_parser(
        "simulate", help="time to drive a saved plan under a current model; JSON with per-leg times",
        description="Time along a plan under a current model (the vehicle crabs into the cross-current), "
                    "legs the current makes impossible, swath coverage of the reach and metres on land.")
    p.add_argument("plan", metavar="PLAN", help="plan GeoJSON written by 'rivercover plan -o'")
    p.add_argument("--water", required=True, metavar="W", help="water mask GeoTIFF or river polygon file (any CRS)")
    p.add_argument("--water-values", type=float, nargs="+", metavar="V",
                   help="raster values that mean water (default: any non-zero value)")
    p.add_argument("--min-area", type=float, metavar="M2", help="drop water specks smaller than this (m^2)")
    p.add_argument("--upstream", type=parse_lonlat, required=True, metavar="LON,LAT", help="upstream end (WGS84)")
    p.add_argument("--downstream", type=parse_lonlat, required=True, metavar="LON,LAT", help="downstream end (WGS84)")
    p.add_argument("--snap-tolerance", type=float, default=500.0, metavar="M",
                   help="how far an end may be from the water (default 500 m)")
    p.add_argument("--ds", type=float, metavar="M", help="station spacing (default width / 10)")
    add_current_args(p)
    add_vehicle_args(p)
    p.add_argument("--step", type=float, default=10.0, metavar="M", help="longest integration sub-segment (default 10 m)")
    p.add_argument("--legs", action="store_true", help="also print every leg's time")
    p.set_defaults(func=cmd_simulate)
