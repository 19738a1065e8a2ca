"""Survey lines as the vehicle gets them (thinned waypoints), per reach and method: heading changes above
30 degrees inside lines, the 5th-percentile radius through three consecutive waypoints, the shortest
survey line, lines under 10 m, path length and coverage; then the Congaree with tie lines and with
--passes 4, and narrow synthetic rivers from ragged raster masks with the default clearance. Not a test:
`.venv/bin/python bench/bench_survey_lines.py [--quick]` (--quick: Congaree only).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from rivercover_core.mission.thin import plan_line_quality  # noqa: E402
from rivercover_core.objectives.swath import length_outside, reach_coverage  # noqa: E402
from rivercover_core.coverage.planners import make_plan  # noqa: E402
from rivercover_core.geo.river import load_river  # noqa: E402
from rivercover_core.geo.synth import SynthParams, make_synth, write_mask  # noqa: E402
from rivercover_core.model.channel import build_channel  # noqa: E402

RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(HERE, "..", "..", "shared", "rivers"))

REACHES = ("congaree_long", "jurua_2017_30km", "tarauaca_2017_20km")
METHODS = ("lcover", "mcover", "lmcover", "optimal", "tcover", "zcover")
HEADER = ["reach", "method", "options", "path km", "coverage", "on land m", "lines", "turns > 30 deg",
          "radius p5 m", "shortest line m", "lines < 10 m", "ties", "tie km"]


# narrow rivers from speckled raster masks (make fuzz's first failures were of this kind), planned with
# the default clearance: (label, parameters, spacing)
NARROW = (("synth 10 m, ragged", SynthParams(seed=0, width=10.0, length=160.0, width_variation=0.3, theta0=0.7), 4.5),
          ("synth 23 m, ragged", SynthParams(seed=808, width=22.8, length=500.0, width_variation=0.15, theta0=0.73), 9.2))


def narrow_reaches(folder: str):
    for label, params, spacing in NARROW:
        sr = make_synth(params)
        mask = write_mask(sr, os.path.join(folder, f"{params.seed}.tif"), geographic=True, speckle=0.02, seed=params.seed)
        channel = build_channel(load_river(mask), sr.upstream, sr.downstream)
        yield label, channel, {"spacing_m": spacing, "start": None}


def channel_of(case: dict):
    return build_channel(load_river(os.path.join(RIVERS, case["file"])), case["upstream"], case["downstream"])


def markdown(header: list[str], rows: list[list]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    return "\n".join(lines + ["| " + " | ".join(map(str, r)) + " |" for r in rows])


def row(name: str, method: str, channel, case: dict, label: str = "", **options) -> list[str]:
    plan = make_plan(channel, method, case["spacing_m"], start_lonlat=case["start"], **options)
    q = plan_line_quality(plan)
    ties = plan.ties
    return [name, method, label, f"{plan.length / 1000:.2f}",
            f"{reach_coverage(plan.path, channel.water, plan.spacing):.1%}",
            f"{length_outside(plan.path, channel.river.water):.0f}", q.lines, q.sharp_turns,
            f"{q.radius_p5_m:.0f}", f"{q.shortest_m:.1f}", q.short_lines, len(ties),
            f"{sum(t.length for t in ties) / 1000:.2f}" if ties else ""]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    cases = json.load(open(os.path.join(RIVERS, "cases.json")))
    rows = []
    for name in REACHES[:1] if args.quick else REACHES:
        case = cases[name]
        channel = channel_of(case)
        rows += [row(name, method, channel, case) for method in METHODS]
        if name == "congaree_long":
            rows += [row(name, method, channel, case, "--tie-spacing 150", tie_spacing=150.0)
                     for method in ("lcover", "mcover", "lmcover")]
            rows.append(row(name, "lcover", channel, case, "--tie-ratio 5", tie_ratio=5.0))
            rows.append(row(name, "mcover", channel, case, "--passes 4", passes=4))
    with tempfile.TemporaryDirectory() as folder:
        for name, channel, case in narrow_reaches(folder):
            rows += [row(name, method, channel, case, "default clearance") for method in METHODS[:4]]
    print(markdown(HEADER, rows))


if __name__ == "__main__":
    main()
