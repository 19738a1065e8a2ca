"""Tie (cross) lines: lines across the channel that check the main survey lines where they cross.

IHO S-44 (5th edition, 2008) asks for cross lines at intervals of at most 15 times the main line
spacing; US Army Corps of Engineers practice (EM 1110-2-1003, Hydrographic Surveying) is about five
times. A tie runs across the channel from clearance to clearance, perpendicular to the centreline,
at stations equally spaced no further apart than the tie interval. Each is flown where it costs
least in the tour (costs counted on straight distances; the transits to and from ties are routed on
the water):
- on a transit of the route that runs along the river past tie stations, the ties are flown in turn
  instead, crossing over on one and back on the next with a run along the bank between (a zigzag
  that costs about the ties' length more than the transit), where that beats flying them apart;
- every other tie from the point of the route nearest to one of its ends: the boat leaves the route,
  flies the tie and comes back.
Ties are numbered 1, 2, ... from the upstream end (the channel's chainage runs from it), whatever order
they are flown in: Leg.tie, a series of their own beside the survey passes' pass_id (names.leg_names
makes TIE_001 of tie 1).
"""
from __future__ import annotations

import numpy as np
import shapely

from ..errors import RiverCoverError
from ..options import IHO_MAX_RATIO, USACE_RATIO
from .lines import dedupe
from ..model.plan import TIE, TRANSIT, Leg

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
    """The legs with the ties flown where they cost least: zigzags on transits along the river, then
    the others out from the route and back, neighbouring ties paired where that is shorter."""
    if not ties:
        return list(legs)
    legs, left = _zigzags(list(legs), ties, router)
    for flown in _excursions(legs, ties, left):
        i, at, reverse, _ = _cheapest_insertion(legs, flown[0][1][0], flown[-1][1][-1])
        flown = [(n, tie[::-1]) for n, tie in flown[::-1]] if reverse else flown
        legs[i:i + 1] = _insert(legs[i], _off_the_ends(at, legs[i].length), flown, router)
    return legs


def _zigzags(legs: list[Leg], ties, router) -> tuple[list[Leg], list[int]]:
    """Transit legs replaced by zigzags over the ties they pass where that is cheaper than flying those
    ties out and back; the numbers of the ties left to fly out and back."""
    stations = np.array([s for s, _ in ties])
    left = set(range(len(ties)))
    out = []
    for leg in legs:
        chain = _passed_ties(leg, router.channel, stations, left) if leg.kind == TRANSIT else []
        flown = _zigzag(leg.coords[0], [(n, ties[n][1]) for n in chain])
        zigzag = _length(np.vstack([leg.coords[0], *[t[[0, -1]] for _, t in flown], leg.coords[-1]]))
        if chain and zigzag - leg.length < sum(_out_and_back(legs, [(n, ties[n][1])]) for n in chain):
            out += _excursion_legs(flown, router, leg.coords[0], leg.coords[-1])
            left -= set(chain)
        else:
            out.append(leg)
    return out, sorted(left)


def _passed_ties(leg: Leg, channel, stations: np.ndarray, left: set) -> list[int]:
    """The tie numbers (not yet placed) whose stations a transit passes along the river, or comes within
    half a tie step of (the first station is half a step from the reach's end), in its order."""
    s = channel.to_sn(np.asarray(leg.coords, float)[[0, -1]])[0]
    reach = stations[0]
    inside = [n for n in sorted(left) if min(s) - reach <= stations[n] <= max(s) + reach]
    return inside if s[1] >= s[0] else inside[::-1]


def _zigzag(position: np.ndarray, chain: list[tuple[int, np.ndarray]]) -> list[tuple[int, np.ndarray]]:
    """The ties of a chain as flown from `position`: each entered at its end nearer the boat."""
    flown = []
    for number, tie in chain:
        tie = tie if np.hypot(*(tie[0] - position)) <= np.hypot(*(tie[-1] - position)) else tie[::-1]
        flown.append((number, tie))
        position = tie[-1]
    return flown


def _excursions(legs: list[Leg], ties, left: list[int]) -> list[list[tuple[int, np.ndarray]]]:
    """The ties left, each flown alone or, where shorter, with its neighbour: over on one, a run along
    the bank, back on the other."""
    out, queue = [], list(left)
    while queue:
        number = queue.pop(0)
        single = [(number, ties[number][1])]
        if queue and queue[0] == number + 1:
            after = ties[number + 1][1]
            pairs = [[(number, a), (number + 1, b)] for a, b in ((single[0][1], after[::-1]), (single[0][1][::-1], after))]
            pair = min(pairs, key=lambda p: _out_and_back(legs, p))
            if _out_and_back(legs, pair) < _out_and_back(legs, single) + _out_and_back(legs, [(number + 1, after)]):
                out.append(pair)
                queue.pop(0)
                continue
        out.append(single)
    return out


def _out_and_back(legs: list[Leg], flown: list[tuple[int, np.ndarray]]) -> float:
    """Metres an excursion over these ties (straight between them) adds to the route, flown from its best point."""
    inside = _length(np.vstack([t[[0, -1]] for _, t in flown]))
    return inside + _cheapest_insertion(legs, flown[0][1][0], flown[-1][1][-1])[3]


def _excursion_legs(flown: list[tuple[int, np.ndarray]], router, start: np.ndarray, end: np.ndarray) -> list[Leg]:
    """The legs from `start` over the ties in turn to `end`: ties, and transits routed on the water."""
    out, position = [], np.asarray(start, float)
    for number, tie in flown:
        out += [Leg(kind=TRANSIT, coords=c) for c in (router.connect(position, tie[0]),) if len(c) > 1]
        out.append(Leg(kind=TIE, coords=tie, tie=number + 1, direction=None, bend=None))
        position = tie[-1]
    out += [Leg(kind=TRANSIT, coords=c) for c in (router.connect(position, end),) if len(c) > 1]
    return out


def _length(xy: np.ndarray) -> float:
    return float(np.hypot(*np.diff(np.asarray(xy, float), axis=0).T).sum())


def _cheapest_insertion(legs: list[Leg], first: np.ndarray, last: np.ndarray) -> tuple[int, float, bool, float]:
    """(leg index, distance along it, fly the excursion reversed, leave + come back) for an excursion
    from `first` to `last`, minimising leave + come back."""
    lines = np.array([shapely.LineString(np.repeat(np.asarray(leg.coords, float), 2, axis=0) if len(leg.coords) < 2
                                         else leg.coords) for leg in legs], dtype=object)
    best = None
    for reverse, near, far in ((False, first, last), (True, last, first)):
        along = shapely.line_locate_point(lines, shapely.Point(near))
        points = shapely.get_coordinates(shapely.line_interpolate_point(lines, along))
        cost = np.hypot(*(points - near).T) + np.hypot(*(points - far).T)
        i = int(np.argmin(cost))
        if best is None or cost[i] < best[0]:
            best = (cost[i], i, float(along[i]), reverse)
    return best[1], best[2], best[3], float(best[0])


def _off_the_ends(at: float, length: float) -> float:
    """A split MIN_PIECE from a leg's end moves to that end: no sliver of a survey line before or after a tie."""
    if at < MIN_PIECE:
        return 0.0
    return length if length - at < MIN_PIECE else at


def _insert(leg: Leg, at: float, flown: list[tuple[int, np.ndarray]], router) -> list[Leg]:
    """Leg split at `at` metres: its first part, out over the ties and back, its second part."""
    first, second = _split(np.asarray(leg.coords, float), at)
    out = [leg.__class__(**{**leg.__dict__, "coords": first})] if len(first) > 1 else []
    out += _excursion_legs(flown, router, first[-1], first[-1])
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

