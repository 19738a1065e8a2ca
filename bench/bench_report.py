"""Planned-vs-flown benchmark: a noisy 1 Hz run of each plan of the Jurua 30 km reach, compared with it.

Prints a table: method, track points, passes, seconds for the comparison (compare_to_plan), passes
not flown exactly once, swath coverage, mean |cross-track|, and the peak memory of the process.
Target: 60 s and 2 GB for a day's run (about 100,000 points). Not a test:
`.venv/bin/python bench/bench_report.py [--methods lcover,mcover]`.
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from paper_table import RIVERS, channel_of, markdown  # noqa: E402
from rivercover_core.coverage.planners import make_plan  # noqa: E402
from rivercover_core.survey.report import compare_to_plan  # noqa: E402

REACH = "jurua_2017_30km"
SPEED, GPS_SIGMA = 1.5, 0.8  # m/s along the path, m of GPS noise per axis


def noisy_run(path: np.ndarray, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Fixes every second of a vehicle driving the path at SPEED, with GPS noise."""
    along = np.r_[0.0, np.cumsum(np.hypot(*np.diff(path, axis=0).T))]
    s = np.arange(0.0, along[-1], SPEED)
    xy = np.column_stack([np.interp(s, along, path[:, 0]), np.interp(s, along, path[:, 1])])
    return s / SPEED, xy + np.random.default_rng(seed).normal(0.0, GPS_SIGMA, xy.shape)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--methods", default="lcover,mcover,optimal")
    args = parser.parse_args(argv)
    path = os.path.join(RIVERS, "cases.json")
    if not os.path.exists(path):
        print(f"skipped: {path} is missing (the real rivers live in ../shared/rivers beside the checkout)")
        return 0
    case = json.load(open(path))[REACH]
    channel = channel_of(case)
    rows = []
    for method in args.methods.split(","):
        plan = make_plan(channel, method, case["spacing_m"], start_lonlat=case["start"])
        t, xy = noisy_run(plan.path)
        started = time.perf_counter()
        rep = compare_to_plan(plan, t, xy, channel.water)
        seconds = time.perf_counter() - started
        summary = rep.summary()
        rows.append([REACH, method, f"{len(t):,}", len(rep.passes), f"{seconds:.1f}",
                     sum(1 for p in rep.passes if p.visits != 1), f"{100 * rep.coverage:.2f}%",
                     f"{summary['cross_track_mean_abs_m']:.3f}",
                     f"{resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0:.0f}"])
    print(markdown(["reach", "method", "track points", "passes", "compare s", "passes not flown once",
                    "coverage", "mean abs cross-track m", "peak MB"], rows))
    print(f"\nGPS noise {GPS_SIGMA} m per axis: the expected mean |cross-track| is "
          f"{GPS_SIGMA * np.sqrt(2 / np.pi):.3f} m.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
