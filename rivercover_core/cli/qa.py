"""CLI: `qa SOUNDINGS... --water W --upstream ... --downstream ... --standard ORDER -o QA.tif`: the IHO S-44
(2020) QA of what was logged (grid, density, TVU, holidays, verdict per order), and `infill HOLIDAYS ...`:
a mission over the holidays."""
from __future__ import annotations

import sys

from . import add_command, print_json, stderr_printer
from .survey import _check_outputs, _progress


def cmd_qa(args) -> int:
    from .. import pipeline
    from ..options import QA

    _check_outputs(args, QA, "output", "holidays", "report", "png")
    say = stderr_printer(args, "qa")
    river = pipeline.load_water(args)
    channel = pipeline.reach_channel(river, args)
    qa, raster, stream = pipeline.qa_of(args, river, channel, progress=_progress(say))
    written, _ = pipeline.write_qa_outputs(qa, raster, args)
    if stream.last_xy is not None:
        qa.notes.append("last logged position: " + ",".join(f"{v:.7f}" for v in river.to_lonlat(stream.last_xy)))
    print_json({**qa.summary(), "files": written})
    return 0


def cmd_infill(args) -> int:
    from .. import pipeline
    from ..options import INFILL

    _check_outputs(args, INFILL, "output", "png")
    river = pipeline.load_water(args)
    channel = pipeline.reach_channel(river, args)
    infill, current, vehicle, landings = pipeline.infill_of(args, channel)
    quiet = getattr(args, "quiet", False)
    output = pipeline.write_plan_files(infill.plan, args, water=channel.river.water, rally_xy=list(landings),
                                       log=None if quiet else (lambda line: print(f"rivercover: {line}",
                                                                                  file=sys.stderr)))
    written = output.paths
    if args.png:
        from ..views.render import plot_plan

        plot_plan(infill.plan, channel.river.water, args.png, reach=channel.water,
                  marks=[("holidays", infill.holiday_points(), "xr")])
        written.append(args.png)
    print_json({**infill.summary(channel, current, vehicle), "files": written,
                **({"fences": output.fences} if output.fences else {})})
    return 0


def register(sub) -> None:
    from ..options import INFILL, QA

    add_command(sub, "qa", QA, cmd_qa,
                help="IHO S-44 (2020) QA of the soundings: grid, density, TVU, holidays, pass or fail per order",
                description="Grid the soundings (tables, LAS/LAZ, logs, or footprints from the track) over the "
                            "reach's water at the node size the order needs; per node count, mean, sd and TVU "
                            "ratio; holidays; the verdict of every order as JSON, a 4-band GeoTIFF, holiday "
                            "polygons and an HTML report.")
    add_command(sub, "infill", INFILL, cmd_infill,
                help="a mission over the holidays of a QA: lines each holiday's swath covers, one tour",
                description="Each holiday (rivercover qa --holidays) gets lines its swath covers, along the river "
                            "or along the holiday, whichever is quicker under the current; joined into one tour "
                            "from --start (or the log's last position, or the launch) to the launch or a landing "
                            "point, with fences and rally points, in every format. Holidays too small or too "
                            "shallow are listed, not planned.")
