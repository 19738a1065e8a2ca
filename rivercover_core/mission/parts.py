"""Mission parts that fit the vehicle: the route cut where each part's mission and its fence fit their stores.

A route longer than one mission is cut into consecutive parts that share their end waypoints. A part's
mission must fit `max_items`; with a fence, its fence must also fit the fence store (a FenceBudget: items
and bytes) and leave at most MAX_LAND_SHARE of what it encloses on land. Parts are filled greedily: as
many waypoints as the items allow and, where the fence of that stretch does not fit or leaves more land
inside, the longest part from the same start whose fence does (a bisection on its last waypoint: a longer
stretch of a winding river needs more vertices to follow, and its chords cut across more land). A cut
moves back to the last leg joint where one lies in the second half of the part, so that survey lines are
split between missions only when they must be.

Every part gets a home and rally points inside its fence: the launch where the fence holds it, else the
part's first waypoint (where the boat is armed for it: ArduPilot sets home where it arms); rally points at
the launch and the landing points the fence holds, and at the part's last waypoint, so that an RTL where
the part ends has a rally point on its own water (ArduPilot Rover ignores rally points outside the fence,
and an RTL to a home outside it breaches it).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import RiverCoverError
from .fence import Fence, FenceBudget, fence_or_none, why_no_fence
from .thin import Route

MAX_LAND_SHARE = 0.25  # of what a part's fence encloses
# a part's end is searched to within 1/12 of its length: parts a few waypoints short of the longest that
# fits cost little, and every attempt fits a fence
PART_RESOLUTION = 12


@dataclass(frozen=True)
class FenceRequest:
    """What every part's fence must be: within `budget`, the route `margin` metres inside, on `water`."""

    water: object
    budget: FenceBudget = FenceBudget()
    margin: float = 2.0
    max_land_share: float = MAX_LAND_SHARE


@dataclass(frozen=True)
class Part:
    """Waypoints first..last (inclusive) of the route, their fence, the mission's home and rally points."""

    first: int
    last: int
    fence: Fence | None = None
    home_xy: tuple[float, float] | None = None
    rally_xy: tuple[tuple[float, float], ...] = ()
    notes: tuple[str, ...] = ()


def split_route(route: Route, step_items: np.ndarray, capacity: int, head_items: int, launch_xy,
                fencing: FenceRequest | None = None, rally_xy=()) -> list[Part]:
    """The route cut into parts (see the module's docstring). step_items[j] is what waypoint j adds to a
    mission (itself and any speed change or RTL that goes with it); a part costs head_items more.
    `rally_xy`: the launch and landing points, the rally points a part's fence may hold."""
    n = len(step_items)
    if n == 0:
        return []
    if capacity < head_items + int(np.max(step_items[1:], initial=0)):
        raise RiverCoverError(f"--max-items {capacity} is too small for a mission; give at least "
                              f"{head_items + int(np.max(step_items[1:], initial=0))}")
    cost = np.concatenate([[0], np.cumsum(step_items[1:])])  # cost[j] = items of waypoints 1..j
    joints = np.flatnonzero(route.leg[1:] != route.leg[:-1])  # j: the last waypoint of a leg
    launch = np.asarray(launch_xy, float)
    parts, a, hint = [], 0, None
    while True:
        b = min(int(np.searchsorted(cost, cost[a] + capacity - head_items, side="right")) - 1, n - 1)
        if b < n - 1:
            b = _prefer_leg_joint(joints, a, b)
        fence = None
        if fencing is not None:
            by_items = b
            b, fence = _fenced_end(route, a, b, joints, len(parts), launch, fencing, hint)
            hint = b - a if b < by_items else None
        parts.append(_with_home_and_rally(Part(a, b, fence), route, launch, rally_xy, fencing, len(parts) + 1))
        if b >= n - 1:
            return parts
        a = b


def _prefer_leg_joint(joints: np.ndarray, a: int, b: int) -> int:
    halfway = a + (b - a + 1) // 2
    k = int(np.searchsorted(joints, b, side="right")) - 1
    if k >= 0 and joints[k] >= max(halfway, a + 1):
        return int(joints[k])
    return b


def part_route(route: Route, a: int, b: int, index: int, launch: np.ndarray) -> np.ndarray:
    """The waypoints a part drives; the first part also drives from the launch to its first waypoint."""
    xy = route.xy[a:b + 1]
    return np.vstack([launch, xy]) if index == 0 else xy


def _fenced_end(route: Route, a: int, b: int, joints, index: int, launch, fencing: FenceRequest, hint: int | None):
    """(last waypoint, fence) of the part from waypoint a: b when its fence fits with little land, else the
    longest part from a whose fence does, to within 1/PART_RESOLUTION of its length (the longest that fits
    at all, where no part fits with little land). `hint`: the length of the part before, where a fence cut
    it (the next one is likely about as long: tried first, then a little longer)."""
    tried: dict = {}

    def probe(end: int):
        if end not in tried:
            tried[end] = fence_or_none(part_route(route, a, end, index, launch), fencing.water, fencing.budget,
                                       fencing.margin)
        return tried[end]

    def good(end: int) -> bool:
        fence = probe(end)
        return isinstance(fence, Fence) and fence.land_share <= fencing.max_land_share

    if good(b):
        return b, tried[b]
    good_end, bad_end = None, b
    for guess in ([a + hint, a + int(np.ceil(hint * (1 + 1.5 / PART_RESOLUTION)))] if hint else []):
        if a < guess < bad_end and (good_end is None or guess > good_end):
            if good(guess):
                good_end = guess
            else:
                bad_end = guess
                break
    low = good_end if good_end is not None else a
    while bad_end - low > max(1, (low - a) // PART_RESOLUTION):
        middle = (low + bad_end) // 2
        if good(middle):
            good_end = low = middle
        else:
            bad_end = middle
    fitting = [end for end, f in tried.items() if isinstance(f, Fence)]
    if good_end is not None:
        end = _prefer_leg_joint(joints, a, good_end)
        return (end, tried[end]) if end != good_end and good(end) else (good_end, tried[good_end])
    if fitting:  # no part from a has little land: the longest that fits at all, its land reported
        end = max(fitting)
        return end, tried[end]
    if isinstance(probe(a + 1), Fence):
        return a + 1, tried[a + 1]
    why = why_no_fence(part_route(route, a, a + 1, index, launch), fencing.water, fencing.budget, fencing.margin)
    raise RiverCoverError(why.replace("this part", f"part {index + 1:02d}", 1))


def _with_home_and_rally(part: Part, route: Route, launch, rally_xy, fencing: FenceRequest | None,
                         number: int) -> Part:
    if part.fence is None:
        return Part(part.first, part.last, None, tuple(map(float, launch)),
                    tuple(tuple(map(float, p)) for p in np.asarray(rally_xy, float).reshape(-1, 2)))
    fence, margin = part.fence, fencing.margin
    candidates = np.asarray(rally_xy, float).reshape(-1, 2) if len(rally_xy) else launch.reshape(1, 2)
    rally = [tuple(map(float, p)) for p in candidates if fence.holds_point(p, margin)]
    end = tuple(map(float, route.xy[part.last]))
    if not any(np.hypot(*(np.asarray(p) - end)) < 1.0 for p in rally):
        rally.append(end)  # where the part ends: an RTL there stays on its water
    notes = []
    home = tuple(map(float, launch))
    if not fence.holds_point(launch, margin):
        home = tuple(map(float, route.xy[part.first]))
        notes.append(f"part {number:02d}: the launch is {_outside_by(fence, launch):,.0f} m outside its fence, so its "
                     "home is its first waypoint (arm the boat there: ArduPilot sets home where it arms)")
    return Part(part.first, part.last, fence, home, tuple(rally), tuple(notes))


def part_plan(plan, route: Route, part: Part, number: int, of: int):
    """The plan of one mission part, as its mission flies it: the thinned legs between its first and last
    waypoints (a leg split between parts cut at the waypoint), from its home. What the part's files carry,
    so that resume and report given the mission that flew know its lines and the options it was planned with."""
    from dataclasses import replace

    from ..coverage.plan import Origin

    index = np.arange(part.first, part.last + 1)
    legs = []
    for k in dict.fromkeys(route.leg[index].tolist()):
        at = index[route.leg[index] == k]
        if at[0] > part.first:
            at = np.r_[at[0] - 1, at]  # the leg begins where the one before ended
        if len(at) >= 2:
            legs.append(replace(plan.legs[k], coords=route.xy[at]))
    origin = replace(plan.origin or Origin(), part=number) if of > 1 else plan.origin
    return replace(plan, legs=tuple(legs), start=tuple(map(float, part.home_xy)), closed=False if of > 1 else plan.closed,
                   origin=origin)


def _outside_by(fence: Fence, xy) -> float:
    from shapely.geometry import Point

    return float(fence.inclusion.distance(Point(np.asarray(xy, float))))
