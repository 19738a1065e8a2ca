"""Tidal planning on the Congaree with the synthetic tide (issue #28): the time to choose the start of the
tide-blind optimal plan, the time to plan tide-aware, and the survey times (hours) they give; and the same tide as a
current field over time (--current-field): the time to read it, prepare it and choose the start through it.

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
    print(json.dumps(field_bench(ch, tide, result.blind.plan, vehicle, window)))
    return 0


def field_bench(ch, tide, plan, vehicle, window, cell: float = 20.0) -> dict:
    """The same tide as a current field (--current-field: GeoTIFFs on a `cell` m grid every 10 min over the day):
    the time to read it, to prepare it at the route's sub-segments and to choose the start, and the best time
    against the tide model's."""
    import tempfile
    from datetime import datetime, timezone

    import numpy as np
    import rasterio
    from rasterio.transform import from_origin

    from rivercover_core.model.tide_field import read_current_field
    from rivercover_core.objectives.timed import Route, choose_start

    s = ch.s
    banks = np.vstack([ch.to_xy(s, ch.at(s, "left")), ch.to_xy(s, -ch.at(s, "right"))])
    lo, hi = banks.min(0) - 3 * cell, banks.max(0) + 3 * cell
    cols, rows = (int(v) for v in np.ceil((hi - lo) / cell))
    transform = from_origin(lo[0], lo[1] + rows * cell, cell, cell)
    cc, rr = np.meshgrid(np.arange(cols) + 0.5, np.arange(rows) + 0.5)
    points = np.column_stack(transform * (cc.ravel(), rr.ravel()))
    prepared = tide.prepared(points)
    with tempfile.TemporaryDirectory() as folder:
        for t in np.arange(window[0], window[0] + 24 * 3600 + 1, 600.0):
            v = prepared.velocity(np.full(len(points), t)).reshape(rows, cols, 2).astype("float32")
            name = datetime.fromtimestamp(t, tz=timezone.utc).strftime("current_%Y%m%dT%H%MZ.tif")
            with rasterio.open(os.path.join(folder, name), "w", driver="GTiff", width=cols, height=rows, count=2,
                               dtype="float32", crs=f"EPSG:{ch.river.epsg}", transform=transform) as ds:
                ds.write(v[..., 0], 1)
                ds.write(v[..., 1], 2)
        t0 = time.perf_counter()
        field = read_current_field(folder, ch)
        t1 = time.perf_counter()
    route = Route.of(plan, field, vehicle)
    t2 = time.perf_counter()
    choice = choose_start(route, *window)
    t3 = time.perf_counter()
    by_tide = choose_start(Route.of(plan, tide, vehicle), *window)
    return {"bench": "tide_field", "grid": f"{rows} x {cols} x {len(field.time)} steps of {cell:g} m, 10 min",
            "read_s": round(t1 - t0, 2), "prepare_s": round(t2 - t1, 2), "start_choice_s": round(t3 - t2, 2),
            "sub_segments": int(len(route.sub.length)), "best_h": round(choice.best_time / 3600, 3),
            "tide_model_best_h": round(by_tide.best_time / 3600, 3),
            "ratio_to_tide_model": round(choice.best_time / by_tide.best_time, 4)}


if __name__ == "__main__":
    sys.exit(main())
