"""CLI: `rivercover simulate PLAN --water W --upstream .. --downstream ..` prints the plan's time under a
current model as JSON."""
from __future__ import annotations


def cmd_simulate(args) -> int:
    from . import print_json
    from .. import pipeline
    from ..model.plan import plan_in_crs
    from ..mission.flown_plan import load_plan
    from ..objectives.summary import summary

    plan = load_plan(args.plan, args.spacing)
    channel = pipeline.reach_channel(pipeline.load_water(args), args)
    plan = plan_in_crs(plan, channel.river.epsg)
    out = summary(plan, channel, pipeline.current_of(channel, args), pipeline.vehicle_of(args),
                  legs=args.legs, step=args.step)
    print_json({"plan": args.plan, **out})
    return 0


def register(subparsers) -> None:
    from . import add_options
    from ..options import SIMULATE

    p = subparsers.add_parser(
        "simulate", help="time to drive a saved plan under a current model; JSON with per-leg times",
        description="Time along a plan under a current model (the vehicle crabs into the cross-current), "
                    "legs the current makes impossible, swath coverage of the reach and metres on land.")
    add_options(p, SIMULATE)
    p.set_defaults(func=cmd_simulate)
