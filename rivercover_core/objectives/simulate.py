"""Simulator: the time to drive a plan under a current model, leg by leg.

The vehicle holds its track and crabs into the cross-current: with c the current and t the unit
track direction, its ground speed is g = c.t + sqrt(V^2 - (c x t)^2). Each leg is cut into
sub-segments of at most `step` metres and the current is taken at their midpoints (one vectorised
call for the whole plan). Where V^2 < (c x t)^2 or g <= 0 the current beats the vehicle: that leg is
infeasible and its time infinite. Heading changes at the route's vertices cost Vehicle.turn_time.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..coverage.passes import length_outside
from ..coverage.plan import DOWN, SURVEY, UP
from .swath import plan_coverage

STEP = 10.0  # m, longest sub-segment
DUPLICATE = 1e-6  # m, consecutive points closer than this are one point


# ---------------------------------------------------------------- vectorised pieces


def ground_speed(current: np.ndarray, tangent: np.ndarray, speed: float) -> tuple[np.ndarray, np.ndarray]:
    """Ground speed along unit tangents (N, 2) holding the track in `current` (N, 2); and where it is possible."""
    g, ok, _ = _ground_speed_and_along(current, tangent, speed)
    return g, ok


def _ground_speed_and_along(current, tangent, speed):
    """ground_speed, and the current's component along the track (m/s)."""
    along = np.einsum("ij,ij->i", current, tangent)
    cross = current[:, 0] * tangent[:, 1] - current[:, 1] * tangent[:, 0]
    room = speed * speed - cross * cross
    g = along + np.sqrt(np.maximum(room, 0.0))
    return g, (room >= 0.0) & (g > 0.0), along


def dedupe(points: np.ndarray, tol: float = DUPLICATE) -> np.ndarray:
    """A polyline without consecutive points closer than tol (its first and last points kept)."""
    p = np.asarray(points, float).reshape(-1, 2)
    if len(p) < 2:
        return p
    keep = np.concatenate(([True], np.hypot(*np.diff(p, axis=0).T) >= tol))  # not np.r_: a hot path
    if not keep[-1]:
        kept = np.flatnonzero(keep)
        keep[-1] = True
        if len(kept) > 1:
            keep[kept[-1]] = False  # the end wins over a point just before it
    return p[keep]


@dataclass(frozen=True)
class Ragged:
    """Polylines stored end to end: points (M, 2); polyline i is points[start[i]:start[i + 1]]."""

    points: np.ndarray
    start: np.ndarray  # (K + 1,)

    @classmethod
    def of(cls, polylines) -> "Ragged":
        """From a list of (n_i, 2) arrays or one (K, n, 2) array; consecutive duplicates dropped."""
        if isinstance(polylines, np.ndarray) and polylines.ndim == 3:
            k, n = polylines.shape[:2]
            pts = polylines.reshape(-1, 2)
            owner = np.repeat(np.arange(k), n)
        else:
            lines = [np.asarray(p, float).reshape(-1, 2) for p in polylines]
            k = len(lines)
            if k == 0 or sum(len(p) for p in lines) == 0:
                return cls(points=np.empty((0, 2)), start=np.zeros(k + 1, np.int64))
            pts = np.concatenate(lines)
            owner = np.repeat(np.arange(k), [len(p) for p in lines])
        new_line = np.r_[True, owner[1:] != owner[:-1]]
        far = np.r_[True, np.hypot(*np.diff(pts, axis=0).T) >= DUPLICATE]
        keep = new_line | far
        # the last point of each polyline wins over a near-duplicate just before it
        last = np.r_[owner[1:] != owner[:-1], True]
        lost_end = last & ~keep
        if lost_end.any():
            idx = np.flatnonzero(keep)
            for j in np.flatnonzero(lost_end):
                before = idx[np.searchsorted(idx, j) - 1]
                if owner[before] == owner[j] and not new_line[before]:
                    keep[before] = False
                keep[j] = True
        pts, owner = pts[keep], owner[keep]
        start = np.r_[0, np.cumsum(np.bincount(owner, minlength=k))]
        return cls(points=pts, start=start)

    @property
    def count(self) -> int:
        return len(self.start) - 1

    def segments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Segment starts (S, 2), ends (S, 2) and owner polyline (S,), within polylines only."""
        n = len(self.points)
        if n < 2:
            return np.empty((0, 2)), np.empty((0, 2)), np.empty(0, np.int64)
        owner_pt = np.repeat(np.arange(self.count), np.diff(self.start))
        within = owner_pt[:-1] == owner_pt[1:]
        return self.points[:-1][within], self.points[1:][within], owner_pt[:-1][within]


@dataclass(frozen=True)
class Travel:
    """Per polyline: travel time (inf where the current beats the vehicle), length, metres where it
    does, the strongest current met there, and the length-weighted mean of the current's component
    along the track (m/s, > 0 where it pushes the vehicle on)."""

    time: np.ndarray
    length: np.ndarray
    blocked: np.ndarray
    worst_current: np.ndarray
    along_current: np.ndarray

    @property
    def feasible(self) -> np.ndarray:
        return self.blocked == 0.0


@dataclass(frozen=True)
class Steps:
    """The sub-segments of polylines (at most `step` long, the current taken at their midpoints), in order."""

    leg: np.ndarray  # (S,) the polyline of each
    length: np.ndarray  # (S,) metres
    dt: np.ndarray  # (S,) seconds, inf where the current beats the vehicle
    ok: np.ndarray  # (S,) where it does not
    current: np.ndarray  # (S, 2) the current at the midpoint
    along: np.ndarray  # (S,) its component along the track
    tangent: np.ndarray  # (S, 2) the unit track direction


def steps(lines: Ragged, current, speed: float, step: float = STEP) -> tuple[Steps, np.ndarray, np.ndarray]:
    """Every sub-segment of the polylines, one current evaluation for all; and their segments' lengths and owners."""
    a, b, owner = lines.segments()
    seg = b - a
    length = np.hypot(*seg.T)
    n_sub = np.maximum(1, np.ceil(length / step)).astype(np.int64)
    sub_owner = np.repeat(np.arange(len(a)), n_sub)
    first = np.repeat(np.cumsum(n_sub) - n_sub, n_sub)
    frac = (np.arange(len(sub_owner)) - first + 0.5) / n_sub[sub_owner]
    mid = a[sub_owner] + seg[sub_owner] * frac[:, None]
    tangent = seg / np.maximum(length, 1e-300)[:, None]
    c = current.velocity(mid) if len(mid) else np.empty((0, 2))
    g, ok, along_track = _ground_speed_and_along(c, tangent[sub_owner], speed)
    piece = (length / n_sub)[sub_owner]
    dt = np.where(ok, piece / np.where(ok, g, 1.0), np.inf)
    return (Steps(leg=owner[sub_owner], length=piece, dt=dt, ok=ok, current=c, along=along_track,
                  tangent=tangent[sub_owner]), length, owner)


def leg_times(leg: np.ndarray, piece: np.ndarray, dt: np.ndarray, ok: np.ndarray,
              k: int) -> tuple[np.ndarray, np.ndarray]:
    """Seconds of each of k polylines from its sub-segments' (inf where the current beats the vehicle), and
    the metres where it does."""
    time = np.bincount(leg, weights=np.where(np.isinf(dt), 0.0, dt), minlength=k)
    blocked = np.bincount(leg, weights=np.where(ok, 0.0, piece), minlength=k)
    return np.where(blocked > 0, np.inf, time), blocked


def travel_both_ways(lines: Ragged, current, speed: float, step: float = STEP) -> tuple[np.ndarray, np.ndarray]:
    """travel().time of every polyline and of its reverse, from one current evaluation: the reverse's
    sub-segments are the same with the track turned round (its numbers differ from travel() of the
    reversed polyline only in the last bits: the midpoints are computed from the other end)."""
    sub, _, _ = steps(lines, current, speed, step)
    back, ok_back, _ = _ground_speed_and_along(sub.current, -sub.tangent, speed)
    dt_back = np.where(ok_back, sub.length / np.where(ok_back, back, 1.0), np.inf)
    return (leg_times(sub.leg, sub.length, sub.dt, sub.ok, lines.count)[0],
            leg_times(sub.leg, sub.length, dt_back, ok_back, lines.count)[0])


def travel(lines: Ragged, current, speed: float, step: float = STEP) -> Travel:
    """Travel time of every polyline, one current evaluation for all their sub-segments."""
    k = lines.count
    sub, length, owner = steps(lines, current, speed, step)
    leg, piece, dt, ok, c = sub.leg, sub.length, sub.dt, sub.ok, sub.current
    time, blocked = leg_times(leg, piece, dt, ok, k)
    worst = np.zeros(k)
    if (~ok).any():
        np.maximum.at(worst, leg[~ok], np.hypot(*c[~ok].T))
    total = np.bincount(owner, weights=length, minlength=k)
    pushed = np.bincount(leg, weights=sub.along * piece, minlength=k)
    along = np.divide(pushed, total, out=np.zeros(k), where=total > 0)
    return Travel(time=time, length=total, blocked=blocked, worst_current=worst, along_current=along)


def heading_changes(lines: Ragged) -> tuple[np.ndarray, np.ndarray]:
    """Heading change (radians, signed, in [-pi, pi]) at every interior vertex, and its polyline."""
    a, b, owner = lines.segments()
    if len(a) < 2:
        return np.empty(0), np.empty(0, np.int64)
    heading = np.arctan2(b[:, 1] - a[:, 1], b[:, 0] - a[:, 0])
    same = owner[:-1] == owner[1:]
    turn = np.angle(np.exp(1j * (heading[1:] - heading[:-1])))
    return turn[same], owner[1:][same]


def turn_times(lines: Ragged, vehicle) -> np.ndarray:
    """Seconds of turning at the interior vertices of each polyline."""
    turn, owner = heading_changes(lines)
    return np.bincount(owner, weights=vehicle.turn_time(turn), minlength=lines.count)


# ---------------------------------------------------------------- a plan


@dataclass(frozen=True)
class LegResult:
    seq: int
    kind: str
    pass_id: int | None
    direction: str | None
    length_m: float
    travel_s: float
    turn_s: float  # turning at this leg's vertices (its first vertex included)
    blocked_m: float  # metres where the current beats the vehicle
    worst_current: float  # strongest current there, m/s
    along_current: float = 0.0  # mean current along the track, m/s (> 0 pushing the vehicle on)

    @property
    def time_s(self) -> float:
        return self.travel_s + self.turn_s

    @property
    def feasible(self) -> bool:
        return self.blocked_m == 0.0


@dataclass(frozen=True)
class Simulation:
    legs: tuple[LegResult, ...]
    gaps_m: float = 0.0  # straight hops added where consecutive legs do not meet

    @property
    def travel_time(self) -> float:
        return float(sum(leg.travel_s for leg in self.legs))

    @property
    def turn_time(self) -> float:
        return float(sum(leg.turn_s for leg in self.legs))

    @property
    def total_time(self) -> float:
        return self.travel_time + self.turn_time

    @property
    def feasible(self) -> bool:
        return all(leg.feasible for leg in self.legs)

    @property
    def infeasible(self) -> list[LegResult]:
        return [leg for leg in self.legs if not leg.feasible]


def driven_legs(plan) -> tuple[list[np.ndarray], float]:
    """Each leg's polyline as driven: from where the previous one ended (gaps become straight hops)."""
    out, gaps = [], 0.0
    position = np.asarray(plan.start, float)
    for leg in plan.legs:
        coords = dedupe(leg.coords)
        if len(coords) == 0:
            out.append(position[None])
            continue
        gap = float(np.hypot(*(coords[0] - position)))
        if gap >= DUPLICATE:
            coords = np.vstack([position, coords])
            gaps += gap
        else:
            coords = np.vstack([position, coords[1:]])  # the joint is exactly the previous end
        out.append(coords)
        position = coords[-1]
    return out, gaps


def route_turn_times(polylines: list[np.ndarray], vehicle) -> np.ndarray:
    """Turning time per polyline of a route driven end to end: each owns its interior vertices and
    the joint where it begins (polyline i starts where polyline i - 1 ends)."""
    if not polylines:
        return np.zeros(0)
    pts = np.concatenate([p if i == 0 else p[1:] for i, p in enumerate(polylines)])
    owner = np.concatenate([np.full(len(p) if i == 0 else len(p) - 1, i) for i, p in enumerate(polylines)])
    keep = np.r_[True, np.hypot(*np.diff(pts, axis=0).T) >= DUPLICATE] if len(pts) > 1 else np.ones(len(pts), bool)
    pts, owner = pts[keep], owner[keep]
    out = np.zeros(len(polylines))
    if len(pts) < 3:
        return out
    turn, _ = heading_changes(Ragged(points=pts, start=np.array([0, len(pts)])))
    np.add.at(out, owner[1:-1], vehicle.turn_time(turn))
    return out


def simulate(plan, current, vehicle, step: float = STEP) -> Simulation:
    """Time of every leg of the plan under the current, from its launch point."""
    polylines, gaps = driven_legs(plan)
    legs = Ragged.of(polylines)
    moved = travel(legs, current, vehicle.speed, step)
    turn_s = route_turn_times(polylines, vehicle)
    results = tuple(
        LegResult(seq=i, kind=leg.kind, pass_id=leg.pass_id, direction=leg.direction,
                  length_m=float(moved.length[i]), travel_s=float(moved.time[i]), turn_s=float(turn_s[i]),
                  blocked_m=float(moved.blocked[i]), worst_current=float(moved.worst_current[i]),
                  along_current=float(moved.along_current[i]))
        for i, leg in enumerate(plan.legs))
    return Simulation(legs=results, gaps_m=gaps)


# ---------------------------------------------------------------- reporting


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
    if getattr(current, "stream", None) is not None:  # a tide: timed from the survey's start (objectives/timed.py)
        from .timed import timed_run

        sim, timing = timed_run(plan, current, vehicle, step)
    else:
        sim, timing = simulate(plan, current, vehicle, step), {}
    path = plan.path
    warnings = list(getattr(current, "warnings", ()))
    warnings += [blocked_warning(plan.legs[r.seq], r, channel, vehicle) for r in sim.infeasible]
    coverage, notes = plan_coverage(plan, channel)  # documented there
    warnings += notes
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
