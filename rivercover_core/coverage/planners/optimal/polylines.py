"""Optimal, helpers of the geometry: chainages, sf_lines specs, ramps and arcs round islands.

Pure functions on numpy arrays and shapely rings that `Geometry` (stage 3) lays its parts with: points put in
wherever chainages are far apart, the key and the lane fractions of an sf_lines spec, the ramp from a bank
back onto a lane, the way round the islands a straight hop meets; and the constants of the zones.
"""
from __future__ import annotations

import numpy as np
import shapely

from ...lines import MIN_HOP


def at_most_apart(s: np.ndarray, gap: float) -> np.ndarray:
    """Chainages s (monotonic) with points put in evenly wherever two are more than `gap` apart (gap <= 0: s)."""
    if gap <= 0 or len(s) < 2:
        return s
    k = np.maximum(1, np.ceil(np.abs(np.diff(s)) / gap)).astype(np.int64)
    if (k == 1).all():
        return s
    at = np.r_[0, np.cumsum(k)]
    return np.interp(np.arange(at[-1] + 1), at, s)


def spec_key(spec) -> tuple:
    """A hashable key of an sf_lines spec (s_from, f_from, s_to, f_to, moving)."""
    s_from, f_from, s_to, f_to, moving = spec
    span = None if moving is None else tuple(np.asarray(m, float).tobytes() for m in moving)
    return s_from, s_to, f_from.tobytes(), f_to.tobytes(), span


def spec_fractions(spec, stations: np.ndarray) -> np.ndarray:
    """(P, n) the lane fractions of an sf_lines spec's lines at its vertices' chainages."""
    s_from, f_from, s_to, f_to, moving = spec
    if moving is None:
        return f_from[:, None] + (f_to - f_from)[:, None] * ((stations - s_from) / (s_to - s_from))[None, :]
    a, b = (np.reshape(np.asarray(m, float), (-1, 1)) for m in moving)  # one span for all lines, or one each
    return f_from[:, None] + (f_to - f_from)[:, None] * np.clip((stations[None, :] - a) / (b - a), 0.0, 1.0)


FROM_ZONE, TO_ZONE = "from zone", "to zone"  # Geometry.replacement: a turn's end zones it keeps
FEW_ZONE_SLOPE = 0.6  # Geometry.across: a pass-through moves across in one zone by at most this share of its length
RAMP_SLOPE = 4.0  # a ramp runs this many times its offset along the lane: under 15 degrees, a free turn


def ramped(point: np.ndarray, part: np.ndarray) -> tuple[np.ndarray | None, np.ndarray]:
    """(ramp, rest): a lane part that begins a little off `point` (the clip moved it off a bank), joined to it
    by a straight ramp to the part's point RAMP_SLOPE offsets along, not by a hop across (two right-angle
    turns at every piece end: 1,000 s of a narrow 4 km river's turning). (None, part) where the part is too
    short for it."""
    gap = float(np.hypot(*(part[0] - point)))
    along = np.r_[0.0, np.cumsum(np.hypot(*np.diff(part, axis=0).T))]
    reach = RAMP_SLOPE * gap
    if reach > 0.5 * along[-1]:
        return None, part
    j = int(np.searchsorted(along, reach, side="right"))
    if j < len(part) and along[j] - reach < MIN_HOP:  # no hop of a few cm from the ramp's end to the part's next vertex:
        reach = along[j] - MIN_HOP  # the ramp meets the part a hop before it (meeting at the vertex, the two turns
        if reach <= along[j - 1]:  # there were one, 39 degrees on a ragged bank)
            return np.vstack([point, part[j]]), part[j:]
    meet = np.array([np.interp(reach, along, part[:, 0]), np.interp(reach, along, part[:, 1])])
    return np.vstack([point, meet]), np.vstack([meet, part[j:]])


def islands_in_turn(straight, rings) -> list[np.ndarray]:
    """Round each ring the straight hop meets, in its order along the hop, the shorter way."""
    out = []
    for ring in sorted(rings, key=lambda r: straight.project(shapely.centroid(shapely.polygons(r)))):
        meets = shapely.get_coordinates(shapely.intersection(straight, ring))
        if len(meets) < 2:
            continue
        along = shapely.line_locate_point(straight, shapely.points(meets))
        entry, leave = meets[np.argmin(along)], meets[np.argmax(along)]
        arc = min(ring_arcs(ring, entry, leave), key=lambda c: float(np.hypot(*np.diff(np.vstack([entry, c, leave]), axis=0).T).sum()))
        out += [entry[None], arc, leave[None]]
    return out


def ring_arcs(ring, a: np.ndarray, b: np.ndarray) -> list[np.ndarray]:
    """The vertices of a closed ring between the points nearest to a and to b, both ways round, each
    ordered from a's end to b's."""
    xy = shapely.get_coordinates(ring)
    pos = np.r_[0.0, np.cumsum(np.hypot(*np.diff(xy, axis=0).T))]
    la, lb = (float(v) for v in shapely.line_locate_point(ring, shapely.points([a, b])))
    lo, hi = min(la, lb), max(la, lb)
    inner = xy[(pos > lo) & (pos < hi)]
    outer = np.vstack([xy[(pos > hi) & (pos < pos[-1])], xy[pos < lo]])
    if la <= lb:
        return [inner, outer[::-1]]
    return [inner[::-1], outer]


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a
