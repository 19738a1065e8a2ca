"""The line spacing as a maximum: what it costs, reach by reach, and what it buys.

Per real reach with a launch point (cases.json, its spacing) and method: the path length and the survey
time under the reference geometric current (as paper_table.py: vehicle 1.5 m/s, mean current 0.5 m/s),
the interior holidays (objectives/holidays.py: the water one spacing off every shore that no line
buffered by spacing / 2 reaches), their stripes and the widest, and the largest gap between neighbouring
lines off the bank strips (across the sections for the longitudinal methods, along the river for
T-cover's and Z-cover's lines). Beside each, the same of main at 84bdb46, before the spacing was a
maximum (BEFORE, measured with this script's own code on that commit), and the change in time.

Not a test: `.venv/bin/python bench/bench_spacing.py [--reaches a,b] [--methods m,n] [--json]`; `make bench` runs it
(bench/run_all.py takes every bench_*.py).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from bench_sorties import real_cases  # noqa: E402
from rivercover_core.coverage.planners import make_plan  # noqa: E402
from rivercover_core.geo.river import load_river  # noqa: E402
from rivercover_core.model.channel import build_channel  # noqa: E402
from rivercover_core.model.currents import GeometricCurrent  # noqa: E402
from rivercover_core.model.vehicle import Vehicle  # noqa: E402
from rivercover_core.objectives.holidays import neighbour_gaps, plan_holidays  # noqa: E402
from rivercover_core.objectives.summary import hms, summary  # noqa: E402

RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(HERE, "..", "..", "shared", "rivers"))
REACHES = ["congaree_long", "jurua_2017_30km", "tarauaca_2017_20km"]
METHODS = ["zcover", "tcover", "lcover", "mcover", "lmcover", "optimal"]
REFERENCE = dict(mean_speed=0.5, depth=3.0, friction=0.006, gamma=2.5)
VEHICLE_SPEED = 1.5
with open(os.path.join(HERE, "data", "spacing_before.json")) as fh:
    BEFORE = json.load(fh)  # main at 84bdb46, measured by this script's own code on that commit


def measure(case: dict, channel, method: str, current, vehicle) -> dict:
    started = time.perf_counter()
    plan = make_plan(channel, method, case["spacing_m"], start_lonlat=case["start"], current=current, vehicle=vehicle)
    planned = time.perf_counter() - started
    out = summary(plan, channel, current, vehicle)
    started = time.perf_counter()
    holes = plan_holidays(plan, channel.water)
    measured = time.perf_counter() - started
    gaps = neighbour_gaps([leg.coords for leg in plan.passes], channel, plan.spacing,
                          across=method not in ("tcover", "zcover"))
    return {"path_m": round(plan.length, 1), "time_s": out["time_s"], "passes": out["passes"],
            "holidays_m2": round(holes.area_m2, 1), "share": round(holes.share, 5), "stripes": holes.stripes,
            "widest_m": round(holes.widest_m, 2), "gap_m": round(float(gaps.max()) if len(gaps) else 0.0, 2),
            "plan_s": round(planned, 1), "measure_s": round(measured, 2)}


def markdown(header: list[str], rows: list[list]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    return "\n".join(lines + ["| " + " | ".join(map(str, r)) + " |" for r in rows])


def row(name: str, method: str, case: dict, now: dict) -> list:
    was = BEFORE.get(name, {}).get(method)
    change = (f"{100 * (now['time_s'] / was['time_s'] - 1):+.1f}%" if was and was["time_s"] and now["time_s"] else "-")
    before = (f"{was['path_m'] / 1000:.2f} km, {hms(was['time_s'])}, {was['holidays_m2']:,.0f} m2 "
              f"({was['stripes']}, {was['widest_m']:.1f} m), gap {was['gap_m']:.1f} m") if was else "-"
    return [name, f"{case['spacing_m']:g}", method, now["passes"], f"{now['path_m'] / 1000:.2f}", hms(now["time_s"]),
            f"{now['holidays_m2']:,.1f}", now["stripes"], f"{now['widest_m']:.2f}", f"{now['gap_m']:.1f}", change, before]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reaches", default=",".join(REACHES))
    parser.add_argument("--methods", default=",".join(METHODS))
    parser.add_argument("--json", action="store_true", help="print the measures as JSON (what BEFORE holds)")
    args = parser.parse_args(argv)
    cases = real_cases()
    if cases is None:
        return 0
    vehicle = Vehicle(speed=VEHICLE_SPEED)
    results, rows = {}, []
    for name in args.reaches.split(","):
        case = cases[name]
        channel = build_channel(load_river(os.path.join(RIVERS, case["file"])), case["upstream"], case["downstream"])
        current = GeometricCurrent(channel, **REFERENCE)
        for method in args.methods.split(","):
            now = measure(case, channel, method, current, vehicle)
            results.setdefault(name, {})[method] = now
            rows.append(row(name, method, case, now))
            print(f"... {name} {method}: plan {now['plan_s']} s, holidays measured in {now['measure_s']} s",
                  file=sys.stderr, flush=True)
    if args.json:
        print(json.dumps(results, indent=1))
        return 0
    print(f"### Spacing as a maximum: cost and interior holidays (vehicle {VEHICLE_SPEED} m/s, mean current "
          f"{REFERENCE['mean_speed']} m/s)\n")
    print(markdown(["reach", "spacing m", "method", "passes", "path km", "time", "holidays m2", "stripes",
                    "widest m", "largest gap m", "time vs 84bdb46", "84bdb46: path, time, holidays (stripes, widest), gap"],
                   rows))
    print("\nholidays: the water one spacing off every shore (banks, islands, end sections) that no survey line "
          "buffered by spacing / 2 reaches; stripes: its pieces of 1 m2 or more; gap: between neighbouring lines, "
          "middle in that water.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
