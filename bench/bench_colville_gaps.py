"""Where optimal loses coverage to L-cover on the Colville delta (issue 16); prints markdown tables.

Both methods planned once in one process on bench_optimal's `colville_islands` case (60 m spacing).
Each plan's swath is its route buffered by spacing / 2 (as passes.reach_coverage); the water L-cover
sweeps and optimal does not is cut into its parts, each placed by its centroid's chainage
(channel.to_sn) and measured: by km, by distance to optimal's piece boundaries (one end zone:
ZONE_WIDTHS median widths), by whether an optimal transit runs beside it, and the largest parts.

Not a test: `.venv/bin/python bench/bench_colville_gaps.py [--png PATH KM0 KM1]` (about 2 minutes; needs
../shared/rivers); --png renders both plans from chainage KM0 to KM1 side by side (the lost water red).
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


def render(path: str, channel, by_method: dict, lost, km0: float, km1: float) -> None:
    """Both plans' routes (survey blue, transit orange) over the water from km0 to km1, the lost water red."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from shapely.plotting import plot_polygon

    inside = (channel.s >= 1000 * km0) & (channel.s <= 1000 * km1)
    banks = np.vstack([channel.left_points[inside], channel.right_points[inside]])
    (x0, y0), (x1, y1) = banks.min(axis=0) - 100, banks.max(axis=0) + 100
    box = shapely.box(x0, y0, x1, y1)
    polygons = lambda g: shapely.multipolygons([q for q in shapely.get_parts(g) if q.geom_type == "Polygon"])
    fig, axes = plt.subplots(1, len(by_method), figsize=(11 * len(by_method), 11), sharex=True, sharey=True)
    for ax, (method, plan) in zip(axes, by_method.items()):
        plot_polygon(polygons(shapely.intersection(channel.water, box)), ax=ax, add_points=False,
                     facecolor="#cfe8ff", edgecolor="k", linewidth=0.3)
        plot_polygon(polygons(shapely.intersection(lost, box)), ax=ax, add_points=False, facecolor="red",
                     edgecolor="none", alpha=0.5)
        for leg in plan.legs:
            xy = np.asarray(leg.coords)
            ax.plot(xy[:, 0], xy[:, 1], color="b" if leg.kind == "survey" else "orange", lw=0.6)
        ax.set_title(method)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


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
    if "--png" in sys.argv:
        at = sys.argv.index("--png")
        render(sys.argv[at + 1], channel, by_method, shapely.union_all(lost), float(sys.argv[at + 2]), float(sys.argv[at + 3]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
