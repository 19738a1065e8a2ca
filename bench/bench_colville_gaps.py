"""Where optimal loses coverage to L-cover on the Colville delta (issue 16); prints markdown tables.

Both methods planned once in one process on bench_optimal's `colville_islands` case (60 m spacing).
Each plan's swath is its route buffered by spacing / 2 (as passes.reach_coverage); the water L-cover
sweeps and optimal does not is cut into its parts, each placed by its centroid's chainage
(channel.to_sn) and measured: by km, by distance to optimal's piece boundaries (one end zone:
ZONE_WIDTHS median widths), by whether an optimal transit runs beside it, and the largest parts.

Not a test: `.venv/bin/python bench/bench_colville_gaps.py` (about 2 minutes; needs ../shared/rivers).
"""
from __future__ import annotations

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np
import shapely

from bench_optimal import RIVERS, case_of

TOP = 6  # km bins and parts listed


def swept(plan, water, legs=None):
    """The water inside a plan's swath (its route, or only these legs, buffered by spacing / 2)."""
    line = (shapely.LineString(plan.path) if legs is None
            else shapely.multilinestrings([shapely.LineString(leg.coords) for leg in legs]))
    swath = shapely.buffer(line, plan.spacing / 2.0, quad_segs=4)
    return shapely.intersection(water, swath if shapely.is_valid(swath) else shapely.make_valid(swath))


def plans():
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.river import load_river
    from rivercover_core.model.channel import build_channel
    from rivercover_core.model.currents import GeometricCurrent
    from rivercover_core.model.vehicle import Vehicle

    case = case_of("colville_islands", "")
    channel = build_channel(load_river(case["file"]), case["upstream"], case["downstream"])
    current, vehicle = GeometricCurrent(channel), Vehicle(speed=1.5)
    return channel, {m: make_plan(channel, m, case["spacing_m"], current=current, vehicle=vehicle)
                     for m in ("lcover", "optimal")}


def km_of(legs, kinds) -> float:
    return sum(leg.length for leg in legs if (leg.kind == "survey") == (kinds == "survey")) / 1000.0


def main() -> int:
    if not os.path.exists(os.path.join(RIVERS, "colville_islands_mask.tif")):
        print("no ../shared/rivers/colville_islands_mask.tif: nothing to measure")
        return 0
    from rivercover_core.coverage.planners.optimal import ZONE_WIDTHS

    channel, by_method = plans()
    water = channel.water
    sweeps = {m: swept(p, water) for m, p in by_method.items()}
    print("### Optimal against L-cover on the Colville delta\n")
    print("| method | coverage | survey km | transit km |\n|---|---:|---:|---:|")
    for m, p in by_method.items():
        print(f"| {m} | {100 * sweeps[m].area / water.area:.2f}% | {km_of(p.legs, 'survey'):.1f} | "
              f"{km_of(p.legs, 'transit'):.1f} |")
    lost = shapely.get_parts(shapely.difference(sweeps["lcover"], sweeps["optimal"]))
    gained = shapely.difference(sweeps["optimal"], sweeps["lcover"]).area
    area = shapely.area(lost)
    s, _ = channel.to_sn(shapely.get_coordinates(shapely.centroid(lost)))
    optimal = by_method["optimal"]
    cuts = np.array(sorted({span.s1 for span in optimal.details.pieces[:-1]}))
    zone = ZONE_WIDTHS * channel.median_width
    near_cut = np.min(np.abs(s[:, None] - cuts[None, :]), axis=1) <= zone
    transits = [leg for leg in optimal.legs if leg.kind != "survey"]
    beside = shapely.intersects(lost, shapely.buffer(
        shapely.multilinestrings([shapely.LineString(t.coords) for t in transits]), optimal.spacing))
    lcover_survey = swept(by_method["lcover"], water, [leg for leg in by_method["lcover"].legs if leg.kind == "survey"])
    print(f"\nWater L-cover sweeps and optimal does not: {area.sum():,.0f} m2 in {len(lost)} parts "
          f"(optimal sweeps {gained:,.0f} m2 L-cover does not; water {water.area:,.0f} m2).\n")
    print("| of the lost water | m2 | share |\n|---|---:|---:|")
    for label, m2 in (("swept by L-cover's survey legs", shapely.intersection(
                          shapely.union_all(lost), lcover_survey).area),
                      (f"centroid within one end zone ({zone:.0f} m) of one of optimal's {len(cuts)} piece "
                       f"boundaries", area[near_cut].sum()),
                      ("beside an optimal transit (within one spacing)", area[beside].sum())):
        print(f"| {label} | {m2:,.0f} | {100 * m2 / area.sum():.0f}% |")
    bins = (s // 1000).astype(int)
    per_km = np.bincount(bins, weights=area)
    print("\n| km from the upstream end | m2 lost |\n|---:|---:|")
    for b in np.argsort(-per_km)[:TOP]:
        print(f"| {b}-{b + 1} | {per_km[b]:,.0f} |")
    print("\n| largest lost part m2 | at km | km to the nearest piece boundary |\n|---:|---:|---:|")
    for i in np.argsort(-area)[:TOP]:
        print(f"| {area[i]:,.0f} | {s[i] / 1000:.2f} | {np.min(np.abs(cuts - s[i])) / 1000:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
