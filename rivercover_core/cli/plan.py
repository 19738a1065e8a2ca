"""CLI: `plan`: water + ends + spacing -> a survey plan, written in the format of -o's extension."""
from __future__ import annotations

import sys


def cmd_plan(args) -> int:
    from . import print_json
    from .. import pipeline
    from ..options import PLAN, PLAN_CLI_ONLY, by_name

    pipeline.check_extension(args.output, by_name(PLAN)["output"])
    if args.png:
        pipeline.check_extension(args.png, by_name(PLAN_CLI_ONLY)["png"])
    progress = None if args.quiet else _terminal_progress()
    from .river import river_from_args

    channel = pipeline.reach_channel(river_from_args(args), args, progress=progress)
    if args.endurance is not None:  # a landing point on land fails before the planning time is spent
        pipeline.landings_of(channel, args)
    plan, current, vehicle = pipeline.plan_survey(channel, args, progress=progress)
    if progress:
        sys.stderr.write("\n")
    for note in plan.warnings:
        print(f"rivercover: warning: {note}", file=sys.stderr)
    log = None if args.quiet else (lambda line: print(f"rivercover: {line}", file=sys.stderr))
    summary = pipeline.plan_summary(plan, channel, current, vehicle, pipeline.swath_model(channel, args))
    if args.endurance is None:
        output = pipeline.write_plan_files(plan, args, log=log, water=channel.river.water)
        written = output.paths
        if output.fences:
            summary["fences"] = output.fences
        if args.png:
            from ..views.render import plot_plan

            plot_plan(plan, channel.river.water, args.png, reach=channel.water)
    else:
        landings = pipeline.landings_of(channel, args)
        split = pipeline.split_sorties(plan, channel, current, vehicle, args, landings)
        timing = pipeline.sortie_timing(split, current, vehicle, summary)  # before any file is written
        outputs = pipeline.write_sorties_of(split, plan, args, water=channel.river.water, log=log)
        written = [p for out in outputs for p in out.paths]
        summary.update(pipeline.sortie_summary(split, outputs, channel, timing))
        for line in pipeline.carry_lines(split, channel) if log else ():
            log(line)
        if args.png:
            from ..views.render import plot_sorties

            plot_sorties(split.sorties, landings, channel.river.water, args.png, reach=channel.water)
    summary["files"] = written + ([args.png] if args.png else [])
    print_json(summary)
    return 0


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
    from . import add_command
    from ..options import PLAN, PLAN_CLI_ONLY

    add_command(sub, "plan", PLAN + PLAN_CLI_ONLY, cmd_plan,
                help="plan a coverage survey of a reach and write it (mission, lines, GeoJSON)")
