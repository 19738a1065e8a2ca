"""Tie (cross) lines: lines across the channel that check the main survey lines where they cross.

IHO S-44 (5th edition, 2008) asks for cross lines at intervals of at most 15 times the main line
spacing; US Army Corps of Engineers practice (EM 1110-2-1003, Hydrographic Surveying) is about five
times. A tie runs across the channel from clearance to clearance, perpendicular to the centreline,
at stations equally spaced no further apart than the tie interval. Each is flown where it costs
least in the tour: at the point of the route nearest to one of its ends, the boat leaves the route,
flies the tie and comes back (the detour is counted against the straight distances; the transits
to and from it are routed on the water).
"""
from __future__ import annotations

import numpy as np
import shapely

from ..errors import RiverCoverError
from ..options import IHO_MAX_RATIO, USACE_RATIO
from .lines import dedupe
from .plan import TIE, TRANSIT, Leg

MIN_PIECE = 10.0  # m: the shortest piece of a survey line a tie may leave on either side of it



def tie_interval(spacing: float, tie_spacing: float | None = None, tie_ratio: float | None = None) -> float | None:
    """Metres along the centreline between ties, from --tie-spacing M or --tie-ratio R (x spacing)."""
    if tie_spacing is not None and tie_ratio is not None:
        raise RiverCoverError("give --tie-spacing or --tie-ratio, not both")
    if tie_spacing is not None:
        if not np.isfinite(tie_spacing) or tie_spacing <= 0:
            raise RiverCoverError(f"--tie-spacing must be a positive distance along the river in metres, not {tie_spacing}")
        return float(tie_spacing)
    if tie_ratio is not None:
        if not np.isfinite(tie_ratio) or tie_ratio <= 0:
            raise RiverCoverError(f"--tie-ratio must be a positive multiple of the line spacing "
                                  f"(IHO S-44: at most {IHO_MAX_RATIO:g}, USACE: {USACE_RATIO:g}), not {tie_ratio}")
        return float(tie_ratio) * float(spacing)
    return None


def tie_stations(length: float, interval: float) -> np.ndarray:
    """Chainages of the ties: equally spaced, at most `interval` apart, half a step in from the ends."""
    n = max(1, int(np.ceil(length / interval)))
    return (np.arange(n) + 0.5) * (length / n)


def tie_lines(geometry, interval: float) -> list[tuple[float, np.ndarray]]:
    """(chainage, line) of every tie: the cross-section cut to the clearance (the longest piece where
    an island splits it), thinned like the survey lines."""
    out = []
    for s in tie_stations(geometry.channel.length, interval):
        across = geometry.at_fraction(np.full(2, s), np.array([0.0, 1.0]))
        pieces = geometry.clip(np.linspace(across[0], across[1], 16))
        if pieces:
            out.append((float(s), max(pieces, key=lambda p: shapely.LineString(p).length)))
    return out


def with_ties(legs: list[Leg], ties: list[tuple[float, np.ndarray]], router) -> list[Leg]:
    """The legs with each tie flown from the point of the route nearest to one of its ends and back."""
    legs = list(legs)
    for number, (_, tie) in enumerate(ties):
        i, at, reverse = _cheapest_insertion(legs, tie)
        at = _off_the_ends(at, legs[i].length)
        legs[i:i + 1] = _insert(legs[i], at, tie[::-1] if reverse else tie, number, router)
    return legs


def _cheapest_insertion(legs: list[Leg], tie: np.ndarray) -> tuple[int, float, bool]:
    """(leg index, distance along it, fly the tie reversed) minimising leave + tie + come back."""
    lines = np.array([shapely.LineString(np.repeat(np.asarray(leg.coords, float), 2, axis=0) if len(leg.coords) < 2
                                         else leg.coords) for leg in legs], dtype=object)
    best = None
    for reverse, near, far in ((False, tie[0], tie[-1]), (True, tie[-1], tie[0])):
        along = shapely.line_locate_point(lines, shapely.Point(near))
        points = shapely.get_coordinates(shapely.line_interpolate_point(lines, along))
        cost = np.hypot(*(points - near).T) + np.hypot(*(points - far).T)
        i = int(np.argmin(cost))
        if best is None or cost[i] < best[0]:
            best = (cost[i], i, float(along[i]), reverse)
    return best[1], best[2], best[3]


def _off_the_ends(at: float, length: float) -> float:
    """A split MIN_PIECE from a leg's end moves to that end: no sliver of a survey line before or after a tie."""
    if at < MIN_PIECE:
        return 0.0
    return length if length - at < MIN_PIECE else at


def _insert(leg: Leg, at: float, tie: np.ndarray, number: int, router) -> list[Leg]:
    """Leg split at `at` metres: its first part, out to the tie, the tie, back, its second part."""
    first, second = _split(np.asarray(leg.coords, float), at)
    point = first[-1]
    out = [leg.__class__(**{**leg.__dict__, "coords": first})] if len(first) > 1 else []
    going, coming = router.connect(point, tie[0]), router.connect(tie[-1], point)
    out += [Leg(kind=TRANSIT, coords=c) for c in (going,) if len(c) > 1]
    out.append(Leg(kind=TIE, coords=tie, pass_id=number + 1, direction=None, bend=None))
    out += [Leg(kind=TRANSIT, coords=c) for c in (coming,) if len(c) > 1]
    out += [leg.__class__(**{**leg.__dict__, "coords": second})] if len(second) > 1 else []
    return out


def _split(xy: np.ndarray, at: float) -> tuple[np.ndarray, np.ndarray]:
    """The polyline cut at `at` metres along it: (up to the cut, from the cut), sharing the cut point."""
    if len(xy) < 2:
        return xy, xy
    cumulative = np.r_[0.0, np.cumsum(np.hypot(*np.diff(xy, axis=0).T))]
    at = float(np.clip(at, 0.0, cumulative[-1]))
    k = int(np.clip(np.searchsorted(cumulative, at, side="right") - 1, 0, len(xy) - 2))
    t = (at - cumulative[k]) / max(cumulative[k + 1] - cumulative[k], 1e-12)
    cut = xy[k] + t * (xy[k + 1] - xy[k])
    first = np.vstack([xy[:k + 1], cut])
    second = np.vstack([cut, xy[k + 1:]])
    return dedupe(first), dedupe(second)

