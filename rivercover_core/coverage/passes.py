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

from ..model.channel import Channel
from .lines import MIN_HOP, MIN_LINE, MIN_TURN_RADIUS, keeps_clearance, off_banks, linestrings_of, smooth_many_in_frame, tidy_many, whole_pieces


@dataclass(frozen=True)
class PassGeometry:
    """The shared geometry every planner uses to lay lines on a channel."""

    channel: Channel
    clearance: float = 5.0
    max_deviation: float = 1.0
    turn_radius: float = MIN_TURN_RADIUS  # survey lines are smoothed to it (lines.smooth_line)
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

    @cached_property
    def _bank_columns(self):
        """x and y of the right and left bank points, each contiguous (np.interp copies strided arrays)."""
        ch = self.channel
        return [tuple(np.ascontiguousarray(bank[:, j]) for j in (0, 1)) for bank in (ch.right_points, ch.left_points)]

    @property
    def smoothing_radius(self) -> float:
        """The turn radius, but no more than half the river's width: a narrow river's own bends are kept."""
        return min(self.turn_radius, 0.5 * self.channel.median_width)

    @cached_property
    def banks(self):
        """The river's outer shores (islands left out): what a joined lane is moved away from."""
        return shapely.multilinestrings(shapely.get_exterior_ring(shapely.get_parts(self.channel.river.water)))

    def keeps_clearance(self, line: shapely.LineString) -> bool:
        """Whether a survey line keeps the clearance, less the waypoint deviation (never below 0), from every shore."""
        return keeps_clearance(line, self.safe, self.shores, max(0.0, self.clearance - self.max_deviation))

    @cached_property
    def joinable(self):
        """Water half the clearance off the banks: where transits run, and so where a lane's pieces may join."""
        g = self.channel.water.buffer(-self.clearance / 2.0, quad_segs=4)
        g = g if not g.is_empty else self.channel.water
        shapely.prepare(g)
        return g

    @cached_property
    def join_water(self):
        """Where a lane's pieces may be joined into one survey line: the transits' water, and with a depth
        layout only where it is at least the minimum depth (a joined line is survey, not transit)."""
        if self.layout is None or self.layout.deep_water is None:
            return self.joinable
        g = shapely.intersection(self.joinable, self.layout.deep_water)
        shapely.prepare(g)
        return g

    @cached_property
    def shores(self):
        """Every shore of the river's water, islands' too: what a survey line keeps its clearance from."""
        return self.channel.river.water.boundary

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
        return self.stations_between_many([s0], [s1])[0]

    def stations_between_many(self, s0, s1) -> tuple[np.ndarray, np.ndarray]:
        """stations_between of many (s0, s1), end to end, and how many chainages each has."""
        s0, s1 = np.asarray(s0, float), np.asarray(s1, float)
        lo, hi = np.minimum(s0, s1), np.maximum(s0, s1)
        stations = self.channel.s  # ascending: the stations strictly between lo and hi
        first = np.searchsorted(stations, lo, "right")
        sizes = np.maximum(np.searchsorted(stations, hi, "left") - first, 0) + 2
        line = np.repeat(np.arange(len(s0)), sizes)
        at = np.arange(int(sizes.sum())) - (np.cumsum(sizes) - sizes)[line]
        at = np.where((s0 <= s1)[line], at, sizes[line] - 1 - at)  # from s1 back to s0 where s0 > s1
        inner = stations[np.clip(first[line] + at - 1, 0, len(stations) - 1)]
        return np.where(at == 0, lo[line], np.where(at == sizes[line] - 1, hi[line], inner)), sizes

    def at_fraction(self, s: np.ndarray, fraction) -> np.ndarray:
        """Points at chainage s, `fraction` of the way from the right bank to the left (clearance kept)."""
        ch = self.channel
        s = np.asarray(s, float)
        w, d = self._across(s, fraction)
        (rx, ry), (lx, ly) = self._bank_columns
        right = np.column_stack([np.interp(s, ch.s, rx), np.interp(s, ch.s, ry)])
        left = np.column_stack([np.interp(s, ch.s, lx), np.interp(s, ch.s, ly)])
        return right + (left - right) * (d / np.maximum(w, 1e-9))[:, None]

    def _across(self, s: np.ndarray, fraction) -> tuple[np.ndarray, np.ndarray]:
        """(width, distance from the right bank) of the points at_fraction places at chainage s."""
        fraction = np.broadcast_to(np.asarray(fraction, float), s.shape)
        w = self.channel.at(s, "width")
        margin = np.minimum(self.clearance + 0.05, w / 2)  # the clip to `safe` takes the rest
        return w, np.clip(fraction * w, margin, w - margin)

    def lane_offsets(self, s: np.ndarray, fraction) -> np.ndarray:
        """Signed offsets (left positive) of at_lane's points from the centreline: channel.to_xy(s, offset)
        places them (at the stations exactly, between them to second order)."""
        s = np.asarray(s, float)
        fraction = np.broadcast_to(np.asarray(fraction, float), s.shape)
        t = fraction if self.layout is None else self.layout.bank_fraction(s, fraction)
        return self._across(s, t)[1] - self.channel.at(s, "right")

    def line(self, s0: float, s1: float, fraction) -> np.ndarray:
        """A dense line from s0 to s1 at a constant (or per-station) fraction, never stepping backwards."""
        s = self.stations_between(s0, s1)
        xy = self.at_lane(s, fraction)
        return forward_only(self.channel, xy, ascending=s1 >= s0)

    def lines(self, s0, s1, fractions) -> list[np.ndarray]:
        """line() of many (s0, s1, constant fraction) at once: one projection on the centreline for all.
        A point whose projection lands more than a median width from its own station (on a delta, a
        lane out in a side arm is nearer the centreline kilometres on) is ordered by its station where
        it is one of a run spanning less than a median width: by the projection it dropped every later
        point of its line up to there (on the Colville delta a lane leaving an arm at 36.0 km lost all
        its water to 36.5 km, cut straight across land). Longer runs (a lane in another branch for km)
        keep the projection's order: by their stations, Colville's lanes at 1-6 km drove back into water
        others sweep (97.16% either way, 535 h 21 m against 494 h 55 m of survey)."""
        own, sizes = self.stations_between_many(s0, s1)
        xy = self.at_lane(own, np.repeat(np.asarray(fractions, float), sizes))
        chainage, _ = self.channel.to_sn(xy)
        line = np.repeat(np.arange(len(sizes)), sizes)
        away = short_runs(np.abs(chainage - own) > self.channel.median_width, own, line, self.channel.median_width)
        chainage = np.where(away, own, chainage)
        step = np.diff(chainage) * np.where(np.asarray(s1) >= np.asarray(s0), 1.0, -1.0)[line[1:]]
        back = np.bincount(line[1:][(line[1:] == line[:-1]) & ~(step > 0)], minlength=len(sizes)) > 0
        starts = np.cumsum(sizes) - sizes
        out = np.split(xy, starts[1:])  # forward already where no point steps back
        for n in np.flatnonzero(back & (sizes >= 3)):
            out[n] = out[n][forward_mask(chainage[starts[n]:starts[n] + sizes[n]], s1[n] >= s0[n])]
        return out

    def clip(self, xy: np.ndarray, min_length: float | None = None, safe=None, sn=None) -> list[np.ndarray]:
        """Smooth, cut to the safe water (or `safe`), join what the water allows, thin: the pieces in
        driving order (lines.py). `sn`: xy's channel.to_sn when known."""
        return self.clip_many([xy], min_length, [safe], [sn])[0]

    def clip_many(self, xys: list, min_length: float | None = None, safes=None, sns=None) -> list[list[np.ndarray]]:
        """clip() of many lines (each with its own safe water and to_sn, or None), smoothed in one pass."""
        safes, sns = safes or [None] * len(xys), sns or [None] * len(xys)
        long = [i for i, xy in enumerate(xys) if len(xy) >= 2]
        smooth = smooth_many_in_frame([xys[i] for i in long], self.channel, self.smoothing_radius, [sns[i] for i in long])
        out: list = [[] for _ in xys]
        if not long:
            return out
        safe = np.empty(len(long), dtype=object)
        safe[:] = [self.safe if safes[i] is None else safes[i] for i in long]
        lines = linestrings_of(smooth)
        inside = shapely.contains_properly(safe, lines)  # most lanes: the cut is the line, nothing to join or move
        raw = [[xy] if ok else self._cut(line, where) for xy, line, ok, where in zip(smooth, lines, inside, safe)]
        whole = MIN_HOP if min_length is None else min_length
        tidied = tidy_many(raw, self.max_deviation, [self._shortest_piece(whole, len(r)) for r in raw])
        flat = [p for pieces in tidied for p in pieces]
        clear = iter(shapely.contains_properly(self.safe, linestrings_of(flat)) if flat else [])
        for i, pieces in zip(long, tidied):  # a piece inside the safe water keeps the clearance: no look-up
            out[i] = [q for p in pieces for q in ([p] if next(clear) else self._within_tolerance(p))]
        return out

    def _shortest_piece(self, min_length: float, pieces: int) -> float:
        """The shortest piece of a clipped line kept: min_length, but MIN_LINE where water too shallow for a
        depth layout cuts a line in pieces (a lane over a deep pocket between shallows is no line: the
        Congaree's 4.7-9.3 m pieces at --min-depth 1.5 were LNW lines; the boat drives on to the next piece)."""
        shallow_cut = pieces > 1 and self.layout is not None and self.layout.deep_water is not None
        return max(min_length, MIN_LINE) if shallow_cut else min_length

    def _cut(self, line, safe) -> list[np.ndarray]:
        """The pieces of a line that leaves the safe water: joined where the water allows, off the banks."""
        pieces = whole_pieces(line, _ordered_parts(shapely.intersection(line, safe), line), self.join_water)
        return [off_banks(p, self.channel, safe, self.banks, self.clearance + self.max_deviation,
                          self.smoothing_radius) for p in pieces]

    def _within_tolerance(self, xy: np.ndarray) -> list[np.ndarray]:
        """A joined line that still runs into the clearance (an oblique bank) is cut there after all."""
        line = shapely.LineString(xy)
        if self.keeps_clearance(line):
            return [xy]
        parts = _ordered_parts(shapely.intersection(line, self.safe), line)
        return [p for p in parts if _length(p) >= self._shortest_piece(MIN_HOP, len(parts))]

    def survey_line(self, s0: float, s1: float, fraction) -> list[np.ndarray]:
        return self.clip(self.line(s0, s1, fraction))


def short_runs(flags: np.ndarray, s: np.ndarray, line: np.ndarray, limit: float) -> np.ndarray:
    """The flags of the runs of consecutive flagged points of one line that span less than `limit` of chainage s."""
    idx = np.flatnonzero(flags)
    out = np.zeros(len(flags), bool)
    if not len(idx):
        return out
    cut = np.flatnonzero((np.diff(idx) > 1) | (np.diff(line[idx]) != 0))
    starts, ends = np.r_[idx[0], idx[cut + 1]], np.r_[idx[cut], idx[-1]]
    for a, b in zip(starts, ends):
        out[a:b + 1] = abs(s[b] - s[a]) < limit
    return out


def interior_arc(channel, spacing: float) -> np.ndarray:
    """(N,) chainage along the river measured on the farther of the two curves one spacing in from the banks
    (across the sections, the interior's edges): each station step's length along the river there, its
    component along the flow (a ragged bank's points jump across the river, not along it)."""
    right, left = channel.right_points, channel.left_points
    inset = np.minimum(spacing / np.maximum(channel.width, 1e-9), 0.5)[:, None]
    tangent = channel.tangent[1:] + channel.tangent[:-1]
    tangent /= np.maximum(np.hypot(*tangent.T), 1e-12)[:, None]
    steps = [np.abs(np.einsum("ij,ij->i", np.diff(curve, axis=0), tangent))
             for curve in (right + (left - right) * inset, left + (right - left) * inset)]
    return np.r_[0.0, np.cumsum(np.maximum(*steps))]


def strip_fraction(j: int, k: int) -> float:
    """Centre of strip j of k, as a fraction of the width from the right bank."""
    return (j + 0.5) / k


def forward_only(channel, xy: np.ndarray, ascending: bool = True) -> np.ndarray:
    """Drop points that step back along the channel (crossed sections at a tight inner bend)."""
    if len(xy) < 3:
        return xy
    s, _ = channel.to_sn(xy)
    return xy[forward_mask(s, ascending)]


def forward_mask(s: np.ndarray, ascending: bool = True) -> np.ndarray:
    """Which points of a line with chainages s do not step back along the channel (its ends kept)."""
    s = s if ascending else -s
    keep = np.concatenate(([True], s[1:] > np.maximum.accumulate(s)[:-1]))
    keep[-1] = True
    return keep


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
    if not shapely.is_valid(swath):  # GEOS can buffer a route with millimetre zigzags into a self-touching polygon
        swath = shapely.make_valid(swath)
    return float(shapely.intersection(water, swath).area / water.area)


def length_outside(path_xy: np.ndarray, water, tolerance: float = 0.5) -> float:
    """Metres of the route outside the water grown by `tolerance`."""
    grown = water.buffer(tolerance, quad_segs=4)
    return float(shapely.difference(shapely.LineString(path_xy), grown).length)

