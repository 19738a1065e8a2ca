"""Tidal planning on the Congaree with the synthetic tide (issue #28): the time to choose the start of the
tide-blind optimal plan, the time to plan tide-aware, and the survey times (hours) they give.

    .venv/bin/python bench/bench_tide.py
"""
from __future__ import annotations

import json
import os
import sys
import time
from types import SimpleNamespace

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
RIVERS = os.path.join(ROOT, "..", "shared", "rivers")
WINDOW = "2027-03-01T00:00Z/2027-03-01T12:25Z"


def main() -> int:
    from rivercover_core.coverage.planners.tidal import plan_tidal
    from rivercover_core.geo.river import load_river
    from rivercover_core.model.channel import build_channel
    from rivercover_core.model.currents import GeometricCurrent
    from rivercover_core.model.tide import parse_window, tidal_current
    from rivercover_core.model.vehicle import Vehicle
    from rivercover_core.objectives.timed import Route, choose_start

    case = json.load(open(os.path.join(RIVERS, "cases.json")))["congaree_long"]
    ch = build_channel(load_river(os.path.join(RIVERS, case["file"])), case["upstream"], case["downstream"])
    values = SimpleNamespace(tide=os.path.join(RIVERS, "tide_synthetic.csv"), tide_constituents=None, tide_celerity=8.0,
                             tide_decay=0.2, start_time=None, start_window=None, depth=None)
    tide = tidal_current(ch, GeometricCurrent(ch, mean_speed=0.3), values)
    vehicle, window = Vehicle(speed=1.5), parse_window(WINDOW)
    t0 = time.perf_counter()
    result = plan_tidal(ch, case["spacing_m"], tide, vehicle, window, start_lonlat=case["start"])
    t1 = time.perf_counter()
    choose_start(Route.of(result.blind.plan, tide, vehicle), *window)
    t2 = time.perf_counter()
    print(json.dumps({"bench": "tide", "tide_aware_plan_s": round(t1 - t0, 1), "start_choice_s": round(t2 - t1, 2),
                      "tide_blind_best_h": round(result.blind.choice.best_time / 3600, 3),
                      "tide_blind_worst_h": round(result.blind.choice.worst_time / 3600, 3),
                      "tide_aware_h": round(result.choice.best_time / 3600, 3), "ratio": round(result.ratio, 4)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
