"""The facts of driving a plan (summary): its time, travel and turning, distance, passes, the coverage of the
reach, metres on land and the legs the current makes impossible, under a steady current (simulate.py)
or a tide timed from the survey's start (timed.py, which builds on simulate.py).

Takes a plan, its channel, a current model and a vehicle; gives a dict of plain numbers and warnings (what
`rivercover simulate` prints and the plan's summary holds).
"""
from __future__ import annotations

import numpy as np

from ..model.plan import DOWN, SURVEY, UP
from .simulate import STEP, LegResult, simulate
from .swath import length_outside, plan_coverage
from .timed import timed_run


def _rounded(value: float | None, sign: float) -> float | None:
    return None if value is None else round(sign * value, 3)


def hms(seconds: float | None) -> str:
    if seconds is None or not np.isfinite(seconds):
        return "infeasible"
    s = int(round(seconds))
    h, rem = divmod(s, 3600)
    m, sec = divmod(rem, 60)
    return f"{h} h {m:02d} m {sec:02d} s" if h else f"{m} m {sec:02d} s"


def where_on_reach(channel, coords) -> tuple[float, float]:
    """Chainage range (km from the upstream end) of a polyline."""
    s, _ = channel.to_sn(np.asarray(coords, float))
    return float(s.min()) / 1000.0, float(s.max()) / 1000.0


def blocked_warning(leg, result: LegResult, channel, vehicle) -> str:
    s0, s1 = where_on_reach(channel, leg.coords)
    what = f"survey pass {leg.pass_id}" if leg.kind == SURVEY and leg.pass_id is not None else leg.kind
    way = f", {leg.direction}stream" if leg.direction in ("up", "down") else ""
    return (f"leg {result.seq} ({what}{way}, {s0:.2f}-{s1:.2f} km from the upstream end): the current beats "
            f"the vehicle over {result.blocked_m:.0f} m (up to {result.worst_current:.2f} m/s against "
            f"{vehicle.speed:.2f} m/s through the water); it cannot be driven this way")


def mean_along(results, legs, direction: str) -> float | None:
    """Length-weighted mean current along the track over the survey legs run `direction`."""
    chosen = [r for r, leg in zip(results, legs) if leg.kind == SURVEY and leg.direction == direction and r.length_m > 0]
    total = sum(r.length_m for r in chosen)
    return sum(r.along_current * r.length_m for r in chosen) / total if total > 0 else None


def summary(plan, channel, current, vehicle, legs: bool = False, step: float = STEP) -> dict:
    """Plain facts about driving the plan: time (total, travel, turning), distance, passes, coverage of
    the reach (and of its deep water: swath.plan_coverage), metres on land, legs the current makes
    impossible; per-leg times if `legs`."""
    if hasattr(current, "check_covers"):  # a tide or a field over time: timed from the survey's start (timed.py)
        sim, timing = timed_run(plan, current, vehicle, step)
    else:
        sim, timing = simulate(plan, current, vehicle, step), {}
    path = plan.path
    warnings = list(getattr(current, "warnings", ()))
    warnings += [blocked_warning(plan.legs[r.seq], r, channel, vehicle) for r in sim.infeasible]
    coverage, notes = plan_coverage(plan, channel)  # documented there
    warnings += notes
    warnings += timing.pop("warnings", [])  # survey lines a tide's level leaves too shallow at this start
    total = sim.total_time
    out = {
        "method": plan.method,
        "passes": plan.pass_count,
        "survey_legs": len(plan.passes),
        "length_m": round(plan.length, 1),
        "survey_length_m": round(plan.survey_length, 1),
        "time_s": round(total, 1) if np.isfinite(total) else None,
        "time": hms(total),
        "travel_s": round(sim.travel_time, 1) if np.isfinite(sim.travel_time) else None,
        "turn_s": round(sim.turn_time, 1),
        "mean_ground_speed_m_s": round(plan.length / total, 3) if np.isfinite(total) and total > 0 else None,
        "feasible": sim.feasible,
        "infeasible_legs": [{"seq": r.seq, "kind": r.kind, "pass_id": r.pass_id, "direction": r.direction,
                             "blocked_m": round(r.blocked_m, 1), "worst_current_m_s": round(r.worst_current, 3)}
                            for r in sim.infeasible],
        "current_against_upstream_m_s": _rounded(mean_along(sim.legs, plan.legs, UP), -1.0),
        "current_with_downstream_m_s": _rounded(mean_along(sim.legs, plan.legs, DOWN), 1.0),
        **coverage,
        "on_land_m": round(length_outside(path, channel.river.water), 1) if len(path) > 1 else 0.0,
        "gaps_m": round(sim.gaps_m, 1),
        "current": current.describe(),
        "vehicle": vehicle.describe(),
        "warnings": warnings,
        **timing,
    }
    if legs:
        out["legs"] = [{"seq": r.seq, "kind": r.kind, "pass_id": r.pass_id, "direction": r.direction,
                        "length_m": round(r.length_m, 1),
                        "time_s": round(r.time_s, 1) if np.isfinite(r.time_s) else None,
                        "turn_s": round(r.turn_s, 1), "along_current_m_s": round(r.along_current, 3),
                        "feasible": r.feasible} for r in sim.legs]
    return out
