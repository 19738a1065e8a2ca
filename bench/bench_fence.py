"""Geofence benchmark: the default mission parts of real plans, cut where each part's mission (655 items) and
its fence (the 672-byte store of a 16 KB board) fit, and the fence of each.

Prints a table: reach, method, part, mission items, fence items (of the 84 a 16 KB board takes) and bytes
(of its 672), island exclusions (polygons + circles), land inside the fence as a share of the area it
encloses, whether home is the launch; then per plan the parts, the seconds the split and its fences took,
and the peak memory of the process. Not a test: `.venv/bin/python bench/bench_fence.py`.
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
from rivercover_core.mission.output import DEFAULT_MAX_ITEMS, ExportSettings, FenceSettings, mission_parts  # noqa: E402
from rivercover_core.mission.thin import route_from_plan  # noqa: E402
from rivercover_core.model.channel import build_channel  # noqa: E402

RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(HERE, "..", "..", "shared", "rivers"))

CASES = [("congaree_long", "mcover", {}), ("congaree_long", "optimal", {}), ("jurua_2017_30km", "optimal", {}),
         ("tarauaca_2017_20km", "lmcover", {}), ("tarauaca_2017_20km", "mcover", {"tie_spacing": 300.0})]


def channel_of(case: dict):
    return build_channel(load_river(os.path.join(RIVERS, case["file"])), case["upstream"], case["downstream"])


def markdown(header: list[str], rows: list[list]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---:" for _ in header) + "|"]
    return "\n".join(lines + ["| " + " | ".join(map(str, r)) + " |" for r in rows])


def rows_of(name: str, method: str, case: dict, options: dict) -> tuple[list[list[str]], list[str]]:
    channel = channel_of(case)
    plan = make_plan(channel, method, case["spacing_m"], start_lonlat=case["start"], **options)
    settings = ExportSettings(max_items=DEFAULT_MAX_ITEMS, max_deviation=plan.design.max_deviation)
    route = route_from_plan(plan, settings.max_deviation)
    started = time.perf_counter()
    parts = mission_parts(plan, route, settings, FenceSettings().request(channel.river.water), [plan.start])
    seconds = time.perf_counter() - started
    label = method + (" + ties" if options else "")
    rows = []
    for k, part in enumerate(parts, start=1):
        fence = part.fence
        rows.append([name, label, k, part.last - part.first + 3, fence.vertex_count, fence.store_bytes,
                     f"{len(fence.exclusions)} + {len(fence.circles)}", f"{100 * fence.land_share:.1f}%",
                     "yes" if np.allclose(part.home_xy, plan.start) else "no"])
    worst = max(p.fence.land_share for p in parts)
    return rows, [name, label, len(parts), f"{100 * worst:.1f}%", f"{seconds:.1f}"]


def main() -> int:
    cases = json.load(open(os.path.join(RIVERS, "cases.json")))
    rows, totals = [], []
    for name, method, options in CASES:
        part_rows, total = rows_of(name, method, cases[name], options)
        rows += part_rows
        totals.append(total)
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(markdown(["reach", "method", "part", "items", "fence items", "fence bytes", "exclusions", "land share",
                    "home is the launch"], rows))
    print()
    print(markdown(["reach", "method", "parts", "most land", "split and fences s"], totals))
    print(f"\npeak memory {peak_mb:.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
