"""MAVLink upload against the vehicle emulator: how long each outcome takes, faults included.

tests/test_upload.py checks what each upload stores, sends and says (counted messages, not seconds);
this prints the wall time of the same scenarios with the tests' link timeouts (heartbeat 2 s, 0.2 s a
reply, 3 retries), and the bound the timeouts set where the upload ends in an error. Not a test:
`.venv/bin/python bench/bench_upload.py`.
"""
from __future__ import annotations

import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
sys.path.insert(0, os.path.join(HERE, "..", "tests"))

from pymavlink.dialects.v20 import ardupilotmega as mavlink2  # noqa: E402

from mavlink_emulator import Faults, VehicleEmulator  # noqa: E402
from rivercover_core.errors import RiverCoverError  # noqa: E402
from rivercover_core.mission.output import ExportSettings, plan_missions  # noqa: E402
from rivercover_core.mission.thin import route_from_plan  # noqa: E402
from rivercover_core.mission.upload import LinkTimeouts, upload_mission  # noqa: E402
from helpers import small_plan  # noqa: E402

FAST = LinkTimeouts(heartbeat=2.0, item=0.2, retries=3)
SILENT = FAST.item * (FAST.retries + 1)
SCENARIOS = [  # (what, faults, link timeouts, the bound the timeouts set, or None)
    ("clean link", Faults(), FAST, None),
    ("requests repeated and dropped", Faults(repeat_requests={3, 9}, drop_requests={5}), FAST, None),
    ("room for 4 items (NO_SPACE, bisection)", Faults(capacity=4), FAST, None),
    ("refusal at item 4 (DENIED)", Faults(reject_item=(4, mavlink2.MAV_MISSION_DENIED)), FAST, None),
    ("silent vehicle", Faults(silent=True), FAST, SILENT),
    ("stops asking after item 5", Faults(silent_after_item=5), FAST, SILENT),
    ("no heartbeat (1 s timeout)", Faults(no_heartbeat=True), LinkTimeouts(heartbeat=1.0, item=0.2, retries=2), 1.0),
]


def mission(points_per_pass: int = 12, passes: int = 2, max_items: int = 2000):
    plan = small_plan(n_passes=passes, points_per_pass=points_per_pass)
    return plan_missions(plan, route_from_plan(plan, 0.0), ExportSettings(max_items=max_items))[0]


def timed(items, faults, timeouts) -> tuple[float, str]:
    start = time.monotonic()
    with VehicleEmulator(faults) as vehicle:
        try:
            result = upload_mission(items, vehicle.connection_string, timeouts=timeouts)
            outcome = f"stored {result.items}" + (", verified" if result.verified else "")
        except RiverCoverError as error:
            outcome = "error: " + str(error).split(";")[0][:60]
    return time.monotonic() - start, outcome


def main() -> int:
    small, full = mission(), mission(points_per_pass=250, passes=4)[:655]
    print("### MAVLink upload against the emulator (tests' timeouts: heartbeat 2 s, 0.2 s a reply, 3 retries)\n")
    print("| scenario | items | seconds | timeouts' wait s | outcome |")
    print("|---|---:|---:|---:|---|")
    rows = [("full-size mission (655 items)", Faults(), FAST, None, full)]
    rows += [(what, faults, timeouts, bound, small) for what, faults, timeouts, bound in SCENARIOS]
    for what, faults, timeouts, bound, items in rows:
        seconds, outcome = timed(items, faults, timeouts)
        print(f"| {what} | {len(items)} | {seconds:.2f} | {'' if bound is None else f'{bound:.1f}'} | {outcome} |",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
