"""Depth-adaptive multibeam lanes against the ideal line length (issue 14), in the README's Survey design.

For the Congaree with its synthetic bathymetry and a synthetic Kinoshita river with its depth truth
(`synth`): a multibeam plan (120 degrees, 10% overlap, minimum depth 1.5 m) by each complete method,
and L-cover at the constant spacing of the 10th-percentile depth. Coverage is the share of the water
at least 1.5 m deep under the swath computed from the true depth along the driven track; the ideal
line length is the sum over that water of cell area / (swath at the cell's depth x (1 - overlap)).
Run: `.venv/bin/python bench/bench_survey_design.py`.
"""
from __future__ import annotations

import json
import os
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from rivercover_core.coverage.planners import make_plan  # noqa: E402
from rivercover_core.geo.river import load_river  # noqa: E402
from rivercover_core.geo.synth import SynthParams, make_synth, write_synth  # noqa: E402
from rivercover_core.model.channel import build_channel  # noqa: E402
from rivercover_core.model.sensors import SensorOptions, read_depth_raster, survey_spacing  # noqa: E402
from rivercover_core.objectives.swath import swath_coverage  # noqa: E402

RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(HERE, "..", "..", "shared", "rivers"))
ANGLE, OVERLAP, MIN_DEPTH = 120.0, 10.0, 1.5
METHODS = ("lcover", "mcover", "lmcover", "optimal")


def reaches(folder: str):
    """(name, channel, depth raster path, launch lon/lat or None)."""
    cases_path = os.path.join(RIVERS, "cases.json")
    if os.path.exists(cases_path):
        c = json.load(open(cases_path))["congaree_long"]
        channel = build_channel(load_river(os.path.join(RIVERS, c["file"])), c["upstream"], c["downstream"])
        yield "congaree_long (synthetic depth)", channel, os.path.join(RIVERS, c["depth_raster_synthetic"]), c["start"]
    sr = make_synth(SynthParams(seed=3, width=80.0, length=2000.0))
    paths = write_synth(sr, folder)
    yield "synth seed 3, 80 m x 2 km", build_channel(load_river(paths["mask"]), sr.upstream, sr.downstream), \
        paths["depth"], None


def row(name, label, plan, raster, channel, seconds) -> str:
    seen = swath_coverage(plan.path, raster, channel.water, ANGLE, OVERLAP / 100, MIN_DEPTH)
    return (f"| {name} | {label} | {plan.spacing:.1f} | {plan.length / 1000:.2f} | {seen.ideal_length_m / 1000:.2f} | "
            f"{plan.length / seen.ideal_length_m:.3f} | {100 * seen.coverage:.1f}% | "
            f"{100 * plan.design.shallow_share:.1f}% | {seconds:.1f} |")


def main() -> int:
    print("| reach | plan | spacing m | path km | ideal km | path / ideal | deep water covered | shallow (not planned) | plan s |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as folder:
        for name, channel, depth_path, start in reaches(folder):
            sensor = SensorOptions(sensor="multibeam", swath_angle=ANGLE, overlap=OVERLAP, depth_raster=depth_path,
                                   min_depth=MIN_DEPTH)
            choice = survey_spacing(channel, None, sensor)
            raster = read_depth_raster(depth_path, channel)
            for method in METHODS:
                t = time.perf_counter()
                plan = make_plan(channel, method, choice, start_lonlat=start)
                print(row(name, f"{method}, depth-adaptive", plan, raster, channel, time.perf_counter() - t), flush=True)
            t = time.perf_counter()
            plan = make_plan(channel, "lcover", choice.spacing, start_lonlat=start)
            print(row(name, "lcover, constant (10th-percentile depth)", plan, raster, channel, time.perf_counter() - t))
    return 0


if __name__ == "__main__":
    sys.exit(main())
