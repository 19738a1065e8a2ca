"""CLI: `resume PLAN --log RUN -o REST.EXT`: what an interrupted run did not survey, as a mission from
where its log ends to the launch or a landing point."""
from __future__ import annotations

import numpy as np


def cmd_resume(args) -> int:
    from . import print_json
    from .plan import _export_options
    from .river import channel_from_args, check_output
    from .simulate import current_from_args, plan_in_crs, vehicle_from_args
    from .survey import _say, read_log_of
    from ..coverage.passes import PassGeometry
    from ..coverage.plan import read_plan
    from ..coverage.route import Router
    from ..coverage.sorties import landing_points
    from ..mission import output_extension, write_output
    from ..objectives.simulate import summary as simulate_summary
    from ..survey.report import report_track
    from ..survey.resume import check_min_seen, plan_rest, resume_start

    output_extension(args.output)
    if args.png:
        check_output(args.png, (".png",), "--png")
    channel = channel_from_args(args)
    plan = plan_in_crs(read_plan(args.plan), channel.river.epsg)
    check_min_seen(args.min_seen)
    landings = landing_points(channel, plan.start, args.landing)
    start = None if args.start is None else resume_start(
        channel.river.water, channel.river.from_lonlat(np.asarray(args.start, float)), given=True)
    report = report_track(plan, read_log_of(args, _say(args, "resume")).track, channel.water)
    router = Router(PassGeometry(channel, plan.info.get("clearance_m", 5.0), plan.info.get("max_deviation_m", 1.0)))
    current, vehicle = current_from_args(args, channel), vehicle_from_args(args, speed=args.speed)
    rest = plan_rest(plan, report, router, current, vehicle, landings, start=start, min_seen=args.min_seen)
    written = write_output(rest.plan, args.output, **_export_options(args, rest.plan))
    if args.png:
        from ..views.render import plot_plan

        plot_plan(rest.plan, channel.river.water, args.png, reach=channel.water,
                  marks=[("flown track", report.track_xy[::10], ".k")])
        written.append(args.png)
    sim = simulate_summary(rest.plan, channel, current, vehicle)
    out = {**rest.summary(channel.water), **{k: sim[k] for k in ("time_s", "time", "length_m", "on_land_m")},
           "end": np.round(plan.to_lonlat(np.asarray(landings[rest.end_landing])), 7).tolist(), "files": written}
    print_json(out)
    return 0


def register(sub) -> None:
    from . import number_arg, parse_lonlat
    from .river import add_water_args
    from .simulate import add_current_args, add_vehicle_args
    from .survey import add_log_args
    from ..survey.resume import MIN_SEEN

    p = sub.add_parser("resume", help="after an interrupted run: the passes it did not survey, as a mission from "
                                      "where its log ends",
                       description="Planned versus flown (as `report`): every pass seen less than --min-seen is "
                                   "re-planned where the run did not fly it, from where the log ends (or --start) "
                                   "to the launch or a --landing point.")
    p.add_argument("plan", metavar="PLAN", help="the saved plan (.geojson written by 'rivercover plan -o')")
    add_log_args(p, flag=True)
    add_water_args(p, flag=True)
    p.add_argument("--min-seen", type=number_arg("share", 0.0, strict=True), default=MIN_SEEN, metavar="F",
                   help=f"a pass with less of its swath seen is surveyed again (default {MIN_SEEN})")
    p.add_argument("--start", type=parse_lonlat, metavar="LON,LAT", help="where the rest begins (default: where the log ends)")
    p.add_argument("--landing", type=parse_lonlat, action="append", metavar="LON,LAT",
                   help="a landing point where the rest may end (repeatable; the plan's launch point is always one)")
    p.add_argument("--speed", type=float, default=1.5, metavar="M/S", help="survey speed through the water (default 1.5 m/s)")
    p.add_argument("--transit-speed", type=float, metavar="M/S", help="speed on transit legs")
    p.add_argument("--max-items", type=int, default=700, help="vehicle mission item limit; longer missions are split (default 700)")
    p.add_argument("--rtl", action="store_true", help="end the mission with RETURN_TO_LAUNCH")
    add_current_args(p)
    add_vehicle_args(p, speed=False)
    p.add_argument("-o", "--output", required=True, help="the rest mission; its extension picks the format")
    p.add_argument("--png", help="also draw the rest and the flown track to this PNG")
    p.set_defaults(func=cmd_resume)
