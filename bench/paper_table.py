"""Survey time of every method on the real reaches under the geometric current, beside the paper's table.

Prints two markdown tables:
1. per reach of ../shared/rivers/cases.json with a launch point: method, passes, path km, simulated
   time, coverage of the reach, metres on land, time relative to L-cover; on the Congaree (the paper's
   field-trial reach, spacing 28 m) the paper's path length, duration and passes beside its rows;
2. on the Congaree, scenarios: mean current 0.3 / 0.5 / 0.8 m/s x vehicle 1.5 / 2.0 m/s x Gamma 2.5 / 5,
   each method's time and its ratio to L-cover (the optimal planner re-plans for each scenario).

Reference scenario: vehicle 1.5 m/s, mean current 0.5 m/s, H 3 m, Cf 0.006, Gamma 2.5.
Not a test: `.venv/bin/python bench/paper_table.py [--quick]` (--quick leaves out the 515 km Jurua).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from rivercover_core.model.channel import build_channel  # noqa: E402
from rivercover_core.model.currents import GeometricCurrent  # noqa: E402
from rivercover_core.coverage.planners import make_plan  # noqa: E402
from rivercover_core.geo.river import load_river  # noqa: E402
from rivercover_core.objectives.simulate import hms, summary  # noqa: E402
from rivercover_core.model.vehicle import Vehicle  # noqa: E402

RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(HERE, "..", "..", "shared", "rivers"))
REFERENCE = dict(mean_speed=0.5, depth=3.0, friction=0.006, gamma=2.5)
VEHICLE_SPEED = 1.5
METHODS = ["zcover", "tcover", "lcover", "mcover", "lmcover", "optimal"]
SCENARIO_METHODS = ["lcover", "mcover", "lmcover", "optimal"]
# PAPER.md: field trials on the Congaree, 4.12 km x 90 m reach
PAPER = {"mcover": ("16.6", "2 h 55 m", "4"), "lcover": ("16.3", "3 h 35 m", "3 and 5")}
PAPER_NOTE = "paper (4.12 km reach, field trial): M-cover / L-cover = 2 h 55 m / 3 h 35 m = 0.81"


def channel_of(case: dict):
    return build_channel(load_river(os.path.join(RIVERS, case["file"])), case["upstream"], case["downstream"])


def markdown(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(map(str, r)) + " |" for r in rows]
    return "\n".join(lines)


def method_rows(name: str, case: dict, channel, vehicle: Vehicle, current) -> list[list[str]]:
    results = {}
    for method in METHODS:
        started = time.perf_counter()
        plan = make_plan(channel, method, case["spacing_m"], start_lonlat=case["start"], current=current, vehicle=vehicle)
        results[method] = (summary(plan, channel, current, vehicle), time.perf_counter() - started)
    base = results["lcover"][0]["time_s"]
    rows = []
    for method, (out, seconds) in results.items():
        ratio = f"{out['time_s'] / base:.3f}" if out["time_s"] and base else "-"
        paper = PAPER.get(method, ("", "", "")) if name == "congaree_long" else ("", "", "")
        rows.append([name, method, out["passes"], f"{out['length_m'] / 1000:.2f}", out["time"],
                     f"{100 * out['coverage']:.1f}%", f"{out['on_land_m']:.0f}", ratio, f"{seconds:.1f}", *paper])
    return rows


def scenario_rows(case: dict, channel) -> list[list[str]]:
    fixed = {m: make_plan(channel, m, case["spacing_m"], start_lonlat=case["start"])
             for m in SCENARIO_METHODS if m != "optimal"}
    rows = []
    for mean in (0.3, 0.5, 0.8):
        for speed in (1.5, 2.0):
            for gamma in (2.5, 5.0):
                current = GeometricCurrent(channel, mean_speed=mean, depth=REFERENCE["depth"],
                                           friction=REFERENCE["friction"], gamma=gamma)
                vehicle = Vehicle(speed=speed)
                plans = dict(fixed)
                plans["optimal"] = make_plan(channel, "optimal", case["spacing_m"], start_lonlat=case["start"],
                                             current=current, vehicle=vehicle)
                out = {m: summary(p, channel, current, vehicle) for m, p in plans.items()}
                base = out["lcover"]["time_s"]
                rows.append([f"{mean:.1f}", f"{speed:.1f}", f"{gamma:g}",
                             *[scenario_cell(out[m], base) for m in SCENARIO_METHODS]])
    return rows


def scenario_cell(out: dict, base: float | None) -> str:
    """'3 h 50 m 25 s (0.898)': the time and its ratio to L-cover; or how many legs the current blocks."""
    if not out["feasible"]:
        n = len(out["infeasible_legs"])
        return f"infeasible ({n} leg{'' if n == 1 else 's'})"
    ratio = f" ({out['time_s'] / base:.3f})" if base else ""
    return hms(out["time_s"]) + ratio


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="leave out jurua_2017_full (515 km, minutes)")
    args = parser.parse_args(argv)
    path = os.path.join(RIVERS, "cases.json")
    if not os.path.exists(path):
        print(f"skipped: {path} is missing (the real rivers live in ../shared/rivers beside the checkout)")
        return 0
    cases = {k: v for k, v in json.load(open(path)).items() if v.get("start")}
    if args.quick:
        cases.pop("jurua_2017_full", None)
    vehicle = Vehicle(speed=VEHICLE_SPEED)
    rows, congaree = [], None
    for name, case in cases.items():
        channel = channel_of(case)
        congaree = (case, channel) if name == "congaree_long" else congaree
        current = GeometricCurrent(channel, **REFERENCE)
        rows += method_rows(name, case, channel, vehicle, current)
        print(f"... {name} done ({channel.length / 1000:.1f} km)", file=sys.stderr)
    print(f"### Survey time under the geometric current (vehicle {VEHICLE_SPEED} m/s, mean current "
          f"{REFERENCE['mean_speed']} m/s, H {REFERENCE['depth']} m, Cf {REFERENCE['friction']}, "
          f"Gamma {REFERENCE['gamma']})\n")
    print(markdown(["reach", "method", "passes", "path km", "time", "coverage", "on land m", "time / L-cover",
                    "plan+sim s", "paper path km", "paper duration", "paper passes"], rows))
    print(f"\nThe spacing is a maximum: Z-cover's legs steepen until they are at most a spacing apart (about 82 "
          f"degrees on the Congaree at 28 m). {PAPER_NOTE}.\n")
    if congaree:
        case, channel = congaree
        print("### Congaree (spacing 28 m): time relative to L-cover by scenario\n")
        print(markdown(["mean current m/s", "vehicle m/s", "Gamma", "L-cover", "M-cover", "LM-cover", "optimal"],
                       scenario_rows(case, channel)))
        print("\nInfeasible: the current beats the vehicle on some legs (the plan cannot be driven as it is).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
