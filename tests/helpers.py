"""Checks shared by the test modules (imported as `from helpers import ...`)."""
from __future__ import annotations

import numpy as np
import shapely

from rivercover_core.objectives.swath import length_outside, reach_coverage
from rivercover_core.model.plan import SURVEY, TRANSIT, Leg, Plan

LAND_TOLERANCE = 0.5  # metres: the summary's tolerance for a path on the land's edge


def assert_valid_plan(plan, channel, water=None, label: str = "") -> float:
    """What every plan must be, whatever its method: not one metre on the land of `water` (default the
    river's water), survey lines outside the clearance band along the banks (less the waypoint deviation),
    legs that join end to start, and back at the launch point when the method promises it. Returns the
    plan's coverage of the reach at its spacing."""
    water = channel.river.water if water is None else water
    path = plan.path
    on_land = length_outside(path, water, tolerance=LAND_TOLERANCE)
    keep_off = channel.water.buffer(-(plan.design.clearance - plan.design.max_deviation) + 0.01)
    inside_clearance = sum(shapely.difference(leg.line, keep_off).length for leg in plan.passes)
    coverage = reach_coverage(path, channel.water, plan.spacing)
    print(f"{label} {plan.method}: {plan.length / 1000:.2f} km, coverage {coverage:.4f}, on land {on_land:.2f} m, "
          f"inside the clearance {inside_clearance:.2f} m")
    assert on_land == 0.0, f"{label} {plan.method}: {on_land:.2f} m on land"
    assert inside_clearance < 0.01, f"{label} {plan.method}: {inside_clearance:.2f} m inside the clearance"
    for before, after in zip(plan.legs[:-1], plan.legs[1:]):
        assert np.hypot(*(np.asarray(after.coords[0]) - before.coords[-1])) < 0.01, f"{label} {plan.method}: a gap"
    if plan.closed:
        assert np.hypot(*(np.asarray(plan.end) - plan.start)) < 0.01, f"{label} {plan.method}: not back at the launch"
    return coverage


def small_plan(n_passes: int = 2, points_per_pass: int = 12) -> Plan:
    """A made-up plan of wavy passes 400 m long (UTM 17N), for mission and upload tests that need no river."""
    x0, y0 = 500_000.0, 3_740_000.0
    legs, here = [], np.array([x0, y0 - 20])
    for k in range(n_passes):
        x = np.linspace(x0, x0 + 400, points_per_pass)
        xy = np.c_[x, y0 + 20 * k + 30 * np.sin(x / 40)]
        xy = xy if k % 2 == 0 else xy[::-1]
        legs += [Leg(TRANSIT, np.array([here, xy[0]])), Leg(SURVEY, xy, pass_id=k + 1, direction="up")]
        here = xy[-1]
    return Plan(method="test", legs=tuple(legs), epsg=32617, spacing=20, start=(x0, y0 - 20), closed=False)
