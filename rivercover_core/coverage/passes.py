"""Passes: survey lines in the channel frame, mapped to the plane, clipped to the water minus clearance.

Stage 4. A pass j of k over [s0, s1] runs along the centre of the j-th of k equal strips of the local
width, counted from the right bank, kept `clearance` off both banks. Waypoints are placed by a
maximum cross-track deviation (Douglas-Peucker), not one per station.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import shapely



@dataclass(frozen=True)
class PassGeometry:
    """The shared geometry every planner uses to lay lines on a channel."""

    channel: object
    clearance: float = 5.0
    max_deviation: float = 1.0
    layout: object = None  # a lanes.DepthLayout: lanes placed by the local depth; None: equal strips

    @cached_property
    def safe(self):
        """Water at least `clearance` from every bank and island: where survey passes may run."""
        g = self.channel.water.buffer(-self.clearance, quad_segs=4) if self.clearance > 0 else self.channel.water
        if g.is_empty:
            g = self.channel.water.buffer(-min(self.clearance, 0.25 * float(self.channel.width.min())))
        if self.layout is not None and self.layout.deep_water is not None:
            g = shapely.intersection(g, self.layout.deep_water)
        shapely.prepare(g)
        return g

    @property
    def lane_width(self) -> np.ndarray:
        """Per station, the width the pass counts read: the water's, or lanes needed x spacing (depth layout)."""
        return self.channel.width if self.layout is None else self.layout.lane_width

    def at_lane(self, s: np.ndarray, fraction) -> np.ndarray:
        """Points of lanes at chainage s: `fraction` of the lanes from the right bank (equal strips of the
        width, or by the depth layout)."""
        if self.layout is None:
            return self.at_fraction(s, fraction)
        s = np.asarray(s, float)
        return self.at_fraction(s, self.layout.bank_fraction(s, np.broadcast_to(np.asarray(fraction, float), s.shape)))

    def stations_between(self, s0: float, s1: float) -> np.ndarray:
        """Chainages from s0 to s1 (either order): both ends and every station between."""
        lo, hi = sorted((s0, s1))
        inner = self.channel.s[(self.channel.s > lo) & (self.channel.s < hi)]
        s = np.r_[lo, inner, hi]
        return s if s0 <= s1 else s[::-1]

    def at_fraction(self, s: np.ndarray, fraction) -> np.ndarray:
        """Points at chainage s, `fraction` of the way from the right bank to the left (clearance kept)."""
        ch = self.channel
        s = np.asarray(s, float)
        fraction = np.broadcast_to(np.asarray(fraction, float), s.shape)
        w = ch.at(s, "width")
        rp, lp = ch.right_points, ch.left_points
        right = np.column_stack([np.interp(s, ch.s, rp[:, 0]), np.interp(s, ch.s, rp[:, 1])])
        left = np.column_stack([np.interp(s, ch.s, lp[:, 0]), np.interp(s, ch.s, lp[:, 1])])
        margin = np.minimum(self.clearance + 0.05, w / 2)  # the clip to `safe` below takes the rest
        d = np.clip(fraction * w, margin, w - margin)
        return right + (left - right) * (d / np.maximum(w, 1e-9))[:, None]

    def line(self, s0: float, s1: float, fraction) -> np.ndarray:
        """A dense line from s0 to s1 at a constant (or per-station) fraction, never stepping backwards."""
        s = self.stations_between(s0, s1)
        xy = self.at_lane(s, fraction)
        return forward_only(self.channel, xy, ascending=s1 >= s0)

    def clip(self, xy: np.ndarray, min_length: float | None = None) -> list[np.ndarray]:
        """Thin by max deviation, then cut to the safe water: the pieces, in driving order."""
        if len(xy) < 2:
            return []
        line = shapely.simplify(shapely.LineString(xy), self.max_deviation, preserve_topology=False)
        pieces = _ordered_parts(shapely.intersection(line, self.safe), line)
        min_length = 0.5 if min_length is None else min_length
        return [p for p in pieces if _length(p) >= min_length]

    def survey_line(self, s0: float, s1: float, fraction) -> list[np.ndarray]:
        return self.clip(self.line(s0, s1, fraction))


def strip_fraction(j: int, k: int) -> float:
    """Centre of strip j of k, as a fraction of the width from the right bank."""
    return (j + 0.5) / k


def forward_only(channel, xy: np.ndarray, ascending: bool = True) -> np.ndarray:
    """Drop points that step back along the channel (crossed sections at a tight inner bend)."""
    if len(xy) < 3:
        return xy
    s, _ = channel.to_sn(xy)
    s = s if ascending else -s
    keep = np.r_[True, s[1:] > np.maximum.accumulate(s)[:-1]]
    keep[-1] = True
    return xy[keep]


def _length(xy: np.ndarray) -> float:
    return float(np.hypot(*np.diff(xy, axis=0).T).sum()) if len(xy) > 1 else 0.0


def _ordered_parts(geom, line) -> list[np.ndarray]:
    """The line pieces of an intersection, in the order the original line runs through them."""
    parts = [g for g in shapely.get_parts(geom) if g.geom_type == "LineString" and not g.is_empty]
    if len(parts) > 1:
        starts = shapely.points([np.asarray(g.coords)[0] for g in parts])
        parts = [parts[i] for i in np.argsort(shapely.line_locate_point(line, starts))]
    return [np.asarray(g.coords) for g in parts]


def reach_coverage(path_xy: np.ndarray, water, spacing: float) -> float:
    """Share of the water inside the swath (the route buffered by spacing / 2)."""
    swath = shapely.buffer(shapely.LineString(path_xy), spacing / 2.0, quad_segs=4)
    return float(shapely.intersection(water, swath).area / water.area)


def length_outside(path_xy: np.ndarray, water, tolerance: float = 0.5) -> float:
    """Metres of the route outside the water grown by `tolerance`."""
    grown = water.buffer(tolerance, quad_segs=4)
    return float(shapely.difference(shapely.LineString(path_xy), grown).length)

