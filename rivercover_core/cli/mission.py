"""`rivercover export` (a saved plan to a mission or survey-line file) and `rivercover upload`
(a mission file to the vehicle over MAVLink)."""
from __future__ import annotations

import sys

from . import add_command, stderr_printer
from ..mission import FORMATS
from ..mission.output import ExportSettings, export_plan
from ..pipeline import fence_settings
from ..model.plan import read_plan


def register(subparsers) -> None:
    _register_export(subparsers)
    _register_upload(subparsers)


# ---------------------------------------------------------------- export

def _register_export(subparsers) -> None:
    from ..options import EXPORT

    formats = "; ".join(f"{ext} {desc}" for ext, desc in FORMATS.items())
    add_command(subparsers, "export", EXPORT, _export, help="write a saved plan as a mission or survey-line file",
                description=f"Write a saved plan (rivercover plan ... -o plan.geojson) to a file chosen by its "
                            f"extension: {formats}.")


def _export(args) -> int:
    plan = read_plan(args.plan)
    water = None
    if args.water:
        from ..geo.river import load_river

        water = load_river(args.water, epsg=plan.epsg, around=plan.reach_points()).water
    deviation = plan.design.max_deviation if args.max_deviation is None else args.max_deviation
    written = export_plan(plan, args.output, ExportSettings(args.speed, args.max_items, deviation, args.rtl,
                                                            args.transit_speed),
                          log=stderr_printer(args, "export"), water=water, fence=fence_settings(args))
    for path in written.paths:
        print(path)
    return 0


# ---------------------------------------------------------------- upload

def _register_upload(subparsers) -> None:
    from ..options import UPLOAD

    add_command(subparsers, "upload", UPLOAD, _upload, help="upload a mission to the vehicle over MAVLink and verify it",
                description="Upload a .waypoints or .plan mission over MAVLink (pymavlink), then read it back and "
                            "compare it item by item.")


def _upload(args) -> int:
    from ..mission.signing import read_signing_key
    from ..mission.upload import LinkTimeouts, UploadOptions, load_mission_file, upload_file

    key = None if args.signing_key is None else read_signing_key(args.signing_key)
    mission = load_mission_file(args.mission, fence=not args.no_fence)
    say = stderr_printer(args, "upload")
    said: set[str] = set()
    result = upload_file(mission, args.connection,
                         timeouts=LinkTimeouts(heartbeat=args.timeout, item=args.item_timeout, retries=args.retries),
                         options=UploadOptions(clear=args.clear, verify=not args.no_verify, part=args.part,
                                               signing_key=key),
                         progress=None if say is None else _distinct_messages(say, said))
    for note in result.notes:  # what was done unusually (a part, an unsigned link): said even with --quiet, once
        if note not in said:
            print(f"upload: {note}", file=sys.stderr)
    print(result.summary())
    return 0


def _distinct_messages(say, said: set[str]):
    """Progress that says each message once in a row, and remembers what it said."""
    last = []

    def progress(_fraction: float, message: str = "") -> None:
        if message and (not last or last[-1] != message):
            last[:] = [message]
            said.add(message)
            say(message)

    return progress
