"""`rivercover export` (a saved plan to a mission or survey-line file) and `rivercover upload`
(a mission file to the vehicle over MAVLink)."""
from __future__ import annotations

import sys

from . import add_quiet, number_arg, stderr_printer
from ..mission import FORMATS
from ..mission.output import ExportSettings, export_plan
from ..pipeline import fence_settings
from ..coverage.plan import read_plan


def register(subparsers) -> None:
    _register_export(subparsers)
    _register_upload(subparsers)


# ---------------------------------------------------------------- export

def _register_export(subparsers) -> None:
    from . import add_options
    from ..options import EXPORT

    formats = "; ".join(f"{ext} {desc}" for ext, desc in FORMATS.items())
    p = subparsers.add_parser("export", help="write a saved plan as a mission or survey-line file",
                              description=f"Write a saved plan (rivercover plan ... -o plan.geojson) to a file "
                                          f"chosen by its extension: {formats}.")
    add_options(p, EXPORT)
    add_quiet(p)
    p.set_defaults(func=_export)


def _export(args) -> int:
    plan = read_plan(args.plan)
    water = None
    if args.water:
        from ..geo.river import load_river

        water = load_river(args.water, epsg=plan.epsg).water
    written = export_plan(plan, args.output, ExportSettings(args.speed, args.max_items, args.max_deviation, args.rtl,
                                                            args.transit_speed),
                          log=stderr_printer(args, "export"), water=water, fence=fence_settings(args))
    for path in written.paths:
        print(path)
    return 0


# ---------------------------------------------------------------- upload

def _register_upload(subparsers) -> None:
    p = subparsers.add_parser("upload", help="upload a mission to the vehicle over MAVLink and verify it",
                              description="Upload a .waypoints or .plan mission over MAVLink (pymavlink), then read "
                                          "it back and compare it item by item.")
    p.add_argument("mission", metavar="MISSION", help="mission file (.waypoints or .plan)")
    p.add_argument("--connection", required=True, metavar="LINK",
                   help="udpout:HOST:PORT | udpin:HOST:PORT | tcp:HOST:PORT | serial:DEVICE:BAUD "
                        "(e.g. tcp:127.0.0.1:5760 for SITL, udpin:0.0.0.0:14550)")
    p.add_argument("--timeout", type=number_arg("number", 0.0, strict=True), default=10.0, metavar="S",
                   help="seconds to wait for the vehicle's heartbeat (default 10)")
    p.add_argument("--item-timeout", type=number_arg("number", 0.0, strict=True), default=1.5, metavar="S",
                   help="seconds to wait for each reply before resending (default 1.5)")
    p.add_argument("--retries", type=number_arg("count", 0, integer=True), default=5, metavar="N",
                   help="resends after silence before giving up (default 5)")
    p.add_argument("--clear", action="store_true", help="send MISSION_CLEAR_ALL before uploading")
    p.add_argument("--no-verify", action="store_true", help="do not read the mission back")
    p.add_argument("--part", type=number_arg("count", 1, integer=True), metavar="N",
                   help="when the vehicle holds fewer items than the mission, the parts that fit are written beside "
                        "it as MISSION_01, MISSION_02, ... and part N is uploaded (default 1)")
    p.add_argument("--no-fence", action="store_true", help="upload the mission only, not the fence and rally points "
                                                           "of a .plan")
    p.add_argument("--signing-key", metavar="FILE",
                   help="sign every message (MAVLink 2 signing) with the vehicle's key: a file of the 32-byte "
                        "secret or its 64 hex digits")
    add_quiet(p)
    p.set_defaults(func=_upload)


def _upload(args) -> int:
    from ..mission.signing import read_signing_key
    from ..mission.upload import LinkTimeouts, UploadOptions, load_mission_file, upload_file

    key = None if args.signing_key is None else read_signing_key(args.signing_key)
    mission = load_mission_file(args.mission, fence=not args.no_fence)
    say = stderr_printer(args, "upload")
    result = upload_file(mission, args.connection,
                         timeouts=LinkTimeouts(heartbeat=args.timeout, item=args.item_timeout, retries=args.retries),
                         options=UploadOptions(clear=args.clear, verify=not args.no_verify, part=args.part,
                                               signing_key=key),
                         progress=None if say is None else _distinct_messages(say))
    for note in result.notes:  # what was done unusually (a part of the mission): said even with --quiet
        print(f"upload: {note}", file=sys.stderr)
    print(result.summary())
    return 0


def _distinct_messages(say):
    last = []

    def progress(_fraction: float, message: str = "") -> None:
        if message and (not last or last[-1] != message):
            last[:] = [message]
            say(message)

    return progress
