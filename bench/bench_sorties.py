"""Sorties benchmark: the optimal tour of each real reach cut into sorties of a given endurance, from
the launch and landing points every 5 km along the centreline.

Prints a table: reach, endurance, landing points, sorties, the unsplit tour's time, the sorties'
total, the lower bound over the same cuts, how far above it, the longest sortie and the seconds
the split took. Not a test: `.venv/bin/python bench/bench_sorties.py [--endurance 300,120]`.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from rivercover_core.geo.river import load_river  # noqa: E402
from rivercover_core.model.channel import build_channel  # noqa: E402
from rivercover_core.coverage.planners import make_plan  # noqa: E402
from rivercover_core.coverage.sorties import landing_points, split_plan  # noqa: E402
from rivercover_core.errors import RiverCoverError  # noqa: E402
from rivercover_core.model.currents import CurrentOptions, current_model  # noqa: E402
from rivercover_core.model.vehicle import Vehicle  # noqa: E402

REACHES = ("congaree_long", "jurua_2017_30km", "tarauaca_2017_20km")
LANDING_EVERY_M = 5000.0
RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(HERE, "..", "..", "shared", "rivers"))


def channel_of(case: dict):
    return build_channel(load_river(os.path.join(RIVERS, case["file"])), case["upstream"], case["downstream"])


def table(header: list[str], rows: list[list]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    return "\n".join(lines + ["| " + " | ".join(map(str, r)) + " |" for r in rows])


def hours(seconds: float) -> str:
    return f"{seconds / 3600:.2f} h"


def rows_of(name: str, case: dict, endurances: list[float]) -> list[list[str]]:
    channel = channel_of(case)
    current, vehicle = current_model(channel, CurrentOptions()), Vehicle()
    plan = make_plan(channel, "optimal", case["spacing_m"], start_lonlat=case["start"], current=current, vehicle=vehicle)
    s = np.arange(0.0, channel.length, LANDING_EVERY_M)
    landings = landing_points(channel, plan.start, plan.to_lonlat(channel.to_xy(s, np.zeros_like(s))))
    rows = []
    for minutes in endurances:
        started = time.perf_counter()
        try:
            split = split_plan(plan, channel, current, vehicle, minutes * 60.0, landings)
        except RiverCoverError as exc:
            rows.append([name, f"{minutes:g} min", len(landings), f"refused: {exc}", "", "", "", "", "", ""])
            continue
        took = time.perf_counter() - started
        above = split.total_time_s - split.lower_bound_s
        rows.append([name, f"{minutes:g} min", len(landings), len(split.sorties), hours(split.unsplit_time_s),
                     hours(split.total_time_s), hours(split.lower_bound_s),
                     f"{above:.0f} s ({above / split.lower_bound_s:.1%})",
                     f"{max(x.time_s for x in split.sorties) / 60:.0f} min", f"{took:.1f}"])
    return rows


def real_cases() -> dict | None:
    """The real reaches' cases.json, or None (said why) when the rivers are not beside the checkout."""
    path = os.path.join(RIVERS, "cases.json")
    if os.path.exists(path):
        return json.load(open(path))
    print(f"skipped: {path} is missing (the real rivers live in ../shared/rivers beside the checkout)")
    return None


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--endurance", default="300,120", help="minutes, comma separated")
    endurances = [float(v) for v in parser.parse_args(argv).endurance.split(",")]
    cases = real_cases()
    if cases is not None:
        rows = [row for name in REACHES for row in rows_of(name, cases[name], endurances)]
        print(table(["reach", "endurance", "landing points", "sorties", "unsplit tour", "sorties' total",
                     "lower bound", "above the bound", "longest sortie", "split s"], rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
