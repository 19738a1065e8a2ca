"""Geofence benchmark: the default mission parts (655 items) of real plans and the fence of each.

Prints a table: reach, method, part, mission items, fence items (of the 84 a 16 KB board stores),
island exclusions, land inside the fence (m^2 and as a share of the area it encloses), seconds to
fit the fence, and the peak memory of the process. Not a test: `.venv/bin/python bench/bench_fence.py`.
"""
from __future__ import annotations

import json
import os
import resource
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from rivercover_core.coverage.planners import make_plan  # noqa: E402
from rivercover_core.geo.river import load_river  # noqa: E402
from rivercover_core.mission.fence import fence_for  # noqa: E402
from rivercover_core.mission.output import DEFAULT_MAX_ITEMS, ExportSettings, _missions_and_ranges  # noqa: E402
from rivercover_core.mission.thin import route_from_plan  # noqa: E402
from rivercover_core.model.channel import build_channel  # noqa: E402

RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(HERE, "..", "..", "shared", "rivers"))

CASES = [("congaree_long", "mcover"), ("congaree_long", "optimal"), ("jurua_2017_30km", "optimal"),
         ("tarauaca_2017_20km", "lmcover")]


def channel_of(case: dict):
    return build_channel(load_river(os.path.join(RIVERS, case["file"])), case["upstream"], case["downstream"])


def markdown(header: list[str], rows: list[list]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---:" for _ in header) + "|"]
    return "\n".join(lines + ["| " + " | ".join(map(str, r)) + " |" for r in rows])


def rows_of(name: str, method: str, case: dict) -> list[list[str]]:
    channel = channel_of(case)
    plan = make_plan(channel, method, case["spacing_m"], start_lonlat=case["start"])
    settings = ExportSettings(max_items=DEFAULT_MAX_ITEMS, max_deviation=plan.design.max_deviation)
    route = route_from_plan(plan, settings.max_deviation)
    rows = []
    for k, (items, (a, b)) in enumerate(_missions_and_ranges(plan, route, settings), start=1):
        xy = route.xy[a:b + 1] if k > 1 else np.vstack([np.asarray(plan.start), route.xy[a:b + 1]])
        started = time.perf_counter()
        fence = fence_for(xy, channel.river.water)
        seconds = time.perf_counter() - started
        share = fence.land_area_m2 / fence.inclusion.area
        rows.append([name, method, k, len(items), fence.vertex_count, len(fence.exclusions),
                     f"{fence.land_area_m2:,.0f}", f"{100 * share:.1f}%", f"{seconds:.2f}"])
    return rows


def main() -> int:
    cases = json.load(open(os.path.join(RIVERS, "cases.json")))
    rows = []
    for name, method in CASES:
        rows += rows_of(name, method, cases[name])
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(markdown(["reach", "method", "part", "items", "fence items", "exclusions", "land m2", "land share",
                    "fence s"], rows))
    print(f"\npeak memory {peak_mb:.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
