"""CLI: `resume PLAN --log RUN -o REST.EXT`: what an interrupted run did not survey, as a mission from
where its log ends to the launch or a landing point."""
from __future__ import annotations

import sys

import numpy as np


def cmd_resume(args) -> int:
    from . import print_json
    from .. import pipeline
    from . import stderr_printer
    from .survey import read_log_of
    from ..coverage.plan import plan_in_crs
    from ..errors import RiverCoverError
    from ..objectives.simulate import summary as simulate_summary
    from ..options import RESUME, by_name
    from ..survey.resume import resume_start

    options = by_name(RESUME)
    pipeline.check_extension(args.output, options["output"])
    if args.png:
        pipeline.check_extension(args.png, options["png"])
    plan = resume_plan(args.plan)
    for option in RESUME:  # what the user did not give, as the plan was written
        if option.name in pipeline.CARRIED_SETTINGS and option.name != "start":
            setattr(args, option.name, pipeline.carried_value(args, option.name, plan, option.default))
    missing = [o.cli_flag for o in RESUME if o.name in ("water", "upstream", "downstream") and getattr(args, o.name) is None]
    if missing:
        raise RiverCoverError(f"{args.plan} does not say which river it is for; give {', '.join(missing)}")
    channel = pipeline.reach_channel(pipeline.load_water(args), args)
    plan = plan_in_crs(plan, channel.river.epsg)
    landings = pipeline.landings_of(channel, args, launch=plan.start)
    start = None if args.start is None else resume_start(
        channel.river.water, channel.river.from_lonlat(np.asarray(args.start, float)), given=True)
    track = read_log_of(args, stderr_printer(args, "resume")).track
    rest, current, vehicle = pipeline.rest_of(plan, channel, args, track, landings, start=start)
    output = pipeline.write_plan_files(rest.plan, args, water=channel.river.water, rally_xy=list(landings),
                                       log=None if getattr(args, "quiet", False) else
                                       (lambda line: print(f"rivercover: {line}", file=sys.stderr)))
    written = output.paths
    if args.png:
        from ..views.render import plot_plan

        plot_plan(rest.plan, channel.river.water, args.png, reach=channel.water,
                  marks=[("flown track", rest.report.track_xy[::10], ".k")])
        written.append(args.png)
    sim = simulate_summary(rest.plan, channel, current, vehicle)
    print_json({**rest.summary(channel.water), **{k: sim[k] for k in ("time_s", "time", "length_m", "on_land_m")},
                "end": np.round(plan.to_lonlat(np.asarray(landings[rest.end_landing])), 7).tolist(),
                "files": written, **({"fences": output.fences} if output.fences else {})})
    return 0


def resume_plan(path: str):
    """The plan of the interrupted run: a saved plan, or the one a RiverCover mission file carries."""
    from ..errors import RiverCoverError
    from ..mission.flown_plan import carried_plan, is_mission_file
    from ..coverage.plan import read_plan

    if not is_mission_file(path):
        return read_plan(path)
    plan = carried_plan(path)
    if plan is None:
        raise RiverCoverError(f"{path} carries no RiverCover plan (a mission from another planner, or a .waypoints "
                              "without its .rivercover.geojson beside it); give the saved plan (.geojson) instead")
    return plan


def register(sub) -> None:
    from . import add_options, add_quiet
    from .survey import add_log_args
    from ..options import RESUME

    p = sub.add_parser("resume", help="after an interrupted run: the passes it did not survey, as a mission from "
                                      "where its log ends",
                       description="Planned versus flown (as `report`): every pass seen less than --min-seen is "
                                   "re-planned where the run did not fly it, from where the log ends (or --start) "
                                   "to the launch or a --landing point.")
    add_quiet(p)
    add_log_args(p)
    add_options(p, RESUME)
    from .. import pipeline
    from ..options import POINTS

    # options the plan carries: None when not given, so that the plan's own values fill them
    p.set_defaults(func=cmd_resume, **{o.name: None for o in RESUME
                                       if o.name in pipeline.CARRIED_SETTINGS and o.kind != POINTS})
