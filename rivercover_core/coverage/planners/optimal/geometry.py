"""Optimal, stage 3: the geometry of the parts of a tour.

Takes the request (channel, router, survey water) and the pieces; gives `Geometry`, the exact polylines of
every lane middle, end zone, turn and pass-through (and what replaces joins across land), laid once and
shared by the cost tables (stages 4-5) and the build of the plan (stage 8), so the plan's simulated time
is the optimum found.
"""
from __future__ import annotations

from functools import cached_property

import numpy as np
import shapely

from ...lines import linestrings_of
from ....model.plan import SURVEY, TRANSIT
from ....objectives.simulate import Ragged, dedupe
from ....options import OPTIMAL_MAX_JUMP as MAX_JUMP_SPACINGS
from .pieces import SAFE_BLOCK, Piece
from .states import slack_mask
from .polylines import (at_most_apart, spec_key, spec_fractions, TO_ZONE, FROM_ZONE, FEW_ZONE_SLOPE, ramped,
                        islands_in_turn, ring_arcs, _frozen)


class Geometry:
    """The exact polylines of every part of a tour (shared by the cost tables and the plan)."""

    def __init__(self, request, pieces: list[Piece], route_joins: bool | str = False):
        self.request = request
        self.route_joins = route_joins  # time joins that cross land as the transit round it (True), round one
        # island only (ISLANDS_ONLY), or leave them out (False)
        self.g = request.geometry
        self.router = request.router
        self.pieces = pieces
        self.length = float(request.channel.length)
        self.ds = request.channel.ds  # a median over every station: once
        self._middles: dict = {}
        self._safe: dict = {}
        self._routes: dict = {}  # transits that replace joins across land, by their ends
        self._laid: dict = {}  # sf_lines laid ahead (prefetch_joins), until asked for
        self._wanted: list | None = None  # sf_lines asked for while prefetching
        self._distinct: dict = {}  # Geometry.distinct's answers
        self.joins: dict = {}  # (table, piece) -> (x, y, polylines) of the joins timed
        jump = request.options.get("max_jump", MAX_JUMP_SPACINGS)
        self.max_jump = None if jump is None else float(jump) * request.spacing  # metres across, per pass-through

    def node(self, xy: np.ndarray) -> np.ndarray:
        """Points where parts meet, moved across their sections to open water where they are not on the
        water (a lane over an island): the transits routed from them then start and end on the water.
        A pure function of each point, so the two parts that share a point get the same one."""
        xy = np.asarray(xy, float)
        if not len(xy):
            return xy
        off = ~shapely.contains_xy(self.router.water, xy[:, 0], xy[:, 1])
        if not off.any():
            return xy
        out = xy.copy()
        out[off] = self.router.onto_open_water(xy[off])
        return out

    @cached_property
    def _smoothing(self) -> tuple[np.ndarray, np.ndarray]:
        """(offsets m, weights): the Gaussian the lanes are smoothed with along the channel (sigma half the
        smoothing radius, as lines.smooth_many_in_frame smooths every planner's lanes), sampled a station
        apart at most and finer than half its sigma; ((0,), (1,)) without smoothing."""
        sigma = 0.5 * self.g.smoothing_radius
        if sigma <= 0:
            return np.zeros(1), np.ones(1)
        step = max(min(self.ds, sigma / 2.0), 1e-3)
        half = np.ceil(4 * sigma / step)
        offsets = np.arange(-half, half + 1) * step
        weights = np.exp(-0.5 * (offsets / sigma) ** 2)
        return offsets, weights / weights.sum()

    def lane_points(self, s, fraction) -> np.ndarray:
        """Where the smoothed lanes pass chainages s at lane fractions `fraction`. The points the parts of a
        tour share (a middle's ends, its zones' ends) lie there: pinned to the raw lane point,
        which on a ragged mask jumps with the width from station to station, each part smoothed itself
        towards it and the survey line kinked where a middle met its zone (39-55 degrees, 2-5 times a plan
        on 80 m rivers from 4 m pixels with ragged banks; L-cover, whose lanes run whole, none)."""
        s, fraction = np.asarray(s, float), np.asarray(fraction, float)
        around = self.around(s)
        return self.smoothed(s, fraction, around, np.broadcast_to(fraction[:, None], around.shape))

    def around(self, s: np.ndarray) -> np.ndarray:
        """(N, K): the chainages the smoothing averages about each of s (N,) (beyond the reach's ends too)."""
        return np.asarray(s, float)[:, None] + self._smoothing[0][None, :]

    def smoothed(self, s: np.ndarray, fraction: np.ndarray, around: np.ndarray, fractions: np.ndarray) -> np.ndarray:
        """(N, 2): the lane points at chainages s (N,) and lane fractions `fraction`, moved across the channel
        to the lanes' offsets at the (N, K) chainages `around` and `fractions` averaged by the smoothing's
        weights: smoothed in the channel's frame, as lines.smooth_many_in_frame smooths every planner's lanes,
        so the river's own bends are kept (averaged in the plane, the lanes cut a tight Congaree bend at
        2.15 km by up to 8 m and left 0.1% of the reach unswept)."""
        ch, weights = self.request.channel, self._smoothing[1]
        mean = self.reflected_offsets(around, fractions) @ weights
        return self.g.at_lane(s, fraction) + ch.to_xy(s, mean) - ch.to_xy(s, self.g.lane_offsets(s, fraction))

    def reflected_offsets(self, around: np.ndarray, fractions: np.ndarray) -> np.ndarray:
        """The lanes' offsets at chainages `around`, beyond the reach's ends by odd reflection about them (as
        lines.smooth_line and smooth_many_in_frame smooth): a lane ends where it is, its direction kept (held at
        the end value instead, the lanes were pulled off the flared end sections' corners)."""
        fractions = np.broadcast_to(np.asarray(fractions, float), around.shape)
        below, beyond = around < 0.0, around > self.length
        mirrored = np.clip(np.where(below, -around, np.where(beyond, 2.0 * self.length - around, around)), 0.0, self.length)
        n = self.g.lane_offsets(mirrored.ravel(), fractions.ravel()).reshape(around.shape)
        outside = below | beyond
        if outside.any():
            ends = np.where(below[outside], 0.0, self.length)
            n[outside] = 2.0 * self.g.lane_offsets(ends, fractions[outside]) - n[outside]
        return n

    def sf_lines(self, s_from: float, f_from, s_to: float, f_to, moving=None) -> np.ndarray:
        """(P, n, 2): lines in the (s, fraction) frame from (s_from, f_from[i]) to (s_to, f_to[i]), moving
        across between the chainages `moving` (a, b) only, scalars or one per line (default: all the way)."""
        f_from, f_to = np.asarray(f_from, float), np.asarray(f_to, float)
        if moving is None and len(f_from) > 1 and np.array_equal(f_from, f_to):  # a turn's zone, the same for every lane it turns to
            lines, inverse = self.distinct(f_from)
            if len(lines) < len(f_from):  # laid once a line (each row is computed on its own: the same numbers)
                return self.sf_lines(s_from, lines, s_to, lines)[inverse]
        spec = (s_from, f_from, s_to, f_to, moving)
        key = spec_key(spec)
        if key in self._laid:
            return self._laid.pop(key)
        if self._wanted is not None:  # only noting what is asked (prefetch_joins): a stand-in, thrown away
            self._wanted.append(spec)
            return np.zeros((len(f_from), 2, 2))
        return self.lay_sf_lines([spec])[0]

    def distinct(self, fractions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """np.unique(fractions, return_inverse=True), kept by value: every piece of a kind asks the same."""
        key = fractions.tobytes()
        if key not in self._distinct:
            lines, inverse = np.unique(fractions, return_inverse=True)
            self._distinct[key] = (_frozen(lines), _frozen(inverse.ravel()))
        return self._distinct[key]

    def spec_stations(self, specs: list) -> list[np.ndarray]:
        """The chainages of each sf_lines spec's vertices: every station between its ends, and where its lines
        start and stop moving across; at most a smoothing radius apart (a station of a wide river is 30 m: a
        crossing's corner or a lane's jog at a bank's pixel step fell on one vertex, a turn of 33-36 degrees)."""
        ss, sizes = self.g.stations_between_many([spec[0] for spec in specs], [spec[2] for spec in specs])
        out = np.split(ss, np.cumsum(sizes)[:-1])
        for n, (s_from, _, s_to, _, moving) in enumerate(specs):
            if moving is not None:
                merged = np.unique(np.r_[out[n], np.ravel(moving[0]), np.ravel(moving[1])])
                out[n] = merged if s_from < s_to else merged[::-1]
            out[n] = at_most_apart(out[n], self.g.smoothing_radius)
        return out

    def lay_sf_lines(self, specs: list) -> list[np.ndarray]:
        """sf_lines of many (s_from, f_from, s_to, f_to, moving), those of one station count in one call: every
        row is computed on its own (pointwise, and smoothed along itself), so the same numbers as one by one."""
        out: list = [None] * len(specs)
        stations = self.spec_stations(specs)
        by_count: dict[int, list[int]] = {}
        for n, ss in enumerate(stations):
            by_count.setdefault(len(ss), []).append(n)
        for members in by_count.values():
            ff = [spec_fractions(specs[n], stations[n]) for n in members]
            ss = [np.broadcast_to(stations[n], f.shape) for n, f in zip(members, ff)]
            s_all, f_all = np.concatenate(ss), np.concatenate(ff)
            # the lines smoothed along the channel as the middles are, their corners where they start and stop
            # moving across too (smoothing the stations themselves hardly did: sigma under one station); beyond
            # its ends a line runs on along its end lanes, and its ends, shared with the neighbouring parts,
            # are on the smoothed lanes (lane_points). Each spec's fractions on its own: the same numbers alone.
            around, fractions = [], []
            for n, f in zip(members, ff):
                near = self.around(stations[n])  # (m, K)
                ends = (specs[n][0], specs[n][2])
                at = spec_fractions(specs[n], np.clip(near, min(ends), max(ends)).ravel())  # (lines, m K)
                around.append(np.broadcast_to(near, (len(f),) + near.shape).reshape(-1, near.shape[1]))
                fractions.append(at.reshape(-1, near.shape[1]))
            xy = self.smoothed(s_all.ravel(), f_all.ravel(), np.concatenate(around),
                               np.concatenate(fractions)).reshape(-1, len(stations[members[0]]), 2)
            xy[:, 0] = self.node(self.lane_points(s_all[:, 0], f_all[:, 0]))
            xy[:, -1] = self.node(self.lane_points(s_all[:, -1], f_all[:, -1]))
            for n, part in zip(members, np.split(xy, np.cumsum([len(f) for f in ff])[:-1])):
                out[n] = part
        return out

    def prefetch_joins(self, make) -> None:
        """Lay at once every sf_lines that `make()` asks for (its results are thrown away), for the calls
        that ask again: a piece's joins are a few small arrays each, laid one by one they cost their overheads."""
        self._wanted = []
        try:
            make()
            specs = self._wanted
        finally:
            self._wanted = None
        unique = {spec_key(spec): spec for spec in specs}
        self._laid.update(zip(unique, self.lay_sf_lines(list(unique.values()))))

    # middles: a lane between its end zones, down the river; up is the same reversed
    def middle(self, piece: Piece, line: int) -> list[tuple[str, np.ndarray]]:
        """Legs (kind, coords) of a lane between its end zones, driven down the river."""
        if (piece.index, line) not in self._middles:
            self.lay_middles([piece])
        return self._middles[(piece.index, line)]

    def lay_middles(self, pieces: list[Piece]) -> None:
        """The middles of every lane of these pieces, their survey lines laid and clipped all at once."""
        keys = [(p, x) for p in pieces for x in range(len(p.lines))]
        if not keys:
            return
        s0 = [p.s0 + p.h for p, _ in keys]
        s1 = [p.s1 - p.h for p, _ in keys]
        f = [p.lines[x] for p, x in keys]
        dense = self.g.lines(s0, s1, f)
        starts, ends = self.point_pairs(s0, s1, f)
        for line, start, end in zip(dense, starts, ends):  # each smoothed to the ends it shares with its zones
            line[0], line[-1] = start, end
        sizes = np.cumsum([len(xy) for xy in dense])[:-1]
        s, n = (np.split(v, sizes) for v in self.request.channel.to_sn(np.concatenate(dense)))  # one projection
        # each cut to the survey water about its piece, smoothed and made whole as every planner's lanes are
        parts = self.g.clip_many(dense, 2 * self.g.max_deviation, [self.safe_near(p) for p, _ in keys], list(zip(s, n)))
        whole = [n for n, cut in enumerate(parts) if len(cut) == 1]  # most lanes: one survey line, end to end
        if whole:
            first = np.array([parts[n][0][0] for n in whole])
            last = np.array([parts[n][0][-1] for n in whole])
            meets = (np.hypot(*(first - starts[whole]).T) < 0.01) & (np.hypot(*(last - ends[whole]).T) < 0.01)
            whole = [n for n, ok in zip(whole, meets) if ok]
        lines = []
        for n in whole:  # joined_up's one leg: the line, its ends moved onto the lane's end points
            line = np.array(parts[n][0], float)
            line[0], line[-1] = starts[n], ends[n]
            lines.append(line)
        ragged = Ragged.of(lines)  # simulate.dedupe of each
        for n, a, b in zip(whole, ragged.start[:-1], ragged.start[1:]):
            p, x = keys[n]
            self._middles[(p.index, x)] = [(SURVEY, ragged.points[a:b])]
        for (p, x), cut, start, end in zip(keys, parts, starts, ends):
            if (p.index, x) not in self._middles:
                self._middles[(p.index, x)] = self.joined_up(cut, start, end)

    def point_pairs(self, s0, s1, f) -> tuple[np.ndarray, np.ndarray]:
        """point(s0[i], f[i]) and point(s1[i], f[i]) of many lanes at once."""
        both = self.node(self.lane_points(np.r_[s0, s1], np.r_[f, f]))
        return both[:len(f)], both[len(f):]

    def safe_near(self, piece: Piece):
        """The survey water (clearance kept) about one piece: clipping a lane against it costs what the
        piece's water costs, not the whole river's."""
        if piece.index not in self._safe:
            block = piece.index // SAFE_BLOCK  # first clipped to a block of pieces: each clip costs what its input does
            if ("block", block) not in self._safe:
                group = self.pieces[block * SAFE_BLOCK:(block + 1) * SAFE_BLOCK]
                self._safe[("block", block)] = shapely.clip_by_rect(self.g.safe, *self.box(group[0].s0, group[-1].s1))
            near = shapely.clip_by_rect(self._safe[("block", block)], *self.box(piece.s0, piece.s1))
            if not near.is_valid:
                near = shapely.make_valid(near)
            shapely.prepare(near)
            self._safe[piece.index] = near
        return self._safe[piece.index]

    def box(self, s0: float, s1: float) -> tuple[float, float, float, float]:
        """A rectangle holding the banks from chainage s0 to s1 (a station's spacing and 10 m more)."""
        ch = self.request.channel
        sel = (ch.s >= s0 - self.ds) & (ch.s <= s1 + self.ds)
        banks = np.vstack([ch.left_points[sel], ch.right_points[sel]])
        (x0, y0), (x1, y1) = banks.min(axis=0) - 10.0, banks.max(axis=0) + 10.0
        return x0, y0, x1, y1

    def joined_up(self, parts: list[np.ndarray], start: np.ndarray, end: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """A lane's survey pieces from its start to its end point, the gaps between them transits. Where the
        clip moved the lane's ends off its line (off a bank), the first and last gaps are ramps (ramped)."""
        parts = [np.asarray(part, float).copy() for part in parts]
        head = tail = None
        if parts and np.hypot(*(parts[0][0] - start)) >= 0.01:
            head, rest = ramped(start, parts[0])
            head, parts[0] = (None, parts[0]) if head is None or self.off_water(head[None])[0] else (head, rest)
        if parts and np.hypot(*(parts[-1][-1] - end)) >= 0.01:
            tail, rest = ramped(end, parts[-1][::-1])
            tail, parts[-1] = (None, parts[-1]) if tail is None or self.off_water(tail[None])[0] else (tail[::-1], rest[::-1])
        legs: list[tuple[str, np.ndarray]] = []
        position = start
        for part in parts:
            if head is not None:
                legs.append((SURVEY if self.surveyable(head) else TRANSIT, head))
                head = None
            elif np.hypot(*(part[0] - position)) >= 0.01:
                legs.append((TRANSIT, self.detour(position, part[0])))
            else:
                part[0] = position
            legs.append((SURVEY, part))
            position = part[-1]
        if tail is not None:
            legs.append((SURVEY if self.surveyable(tail) else TRANSIT, tail))
        elif np.hypot(*(end - position)) >= 0.01 or not legs:
            legs.append((TRANSIT, self.detour(position, end)))
        else:
            kind, coords = legs[-1]
            coords[-1] = end
        return [(kind, dedupe(coords)) for kind, coords in legs]

    def middle_path(self, piece: Piece, line: int, up: bool) -> np.ndarray:
        legs = self.middle(piece, line)
        if len(legs) == 1:  # a middle's legs have no repeated points (joined_up, lay_middles)
            pts = legs[0][1]
        else:
            pts = dedupe(np.concatenate([c if i == 0 else c[1:] for i, (_, c) in enumerate(legs)]))
        return pts[::-1] if up else pts

    # joins between pieces; each returns (P, n, 2) for pairs of fractions (vectorised)
    def across(self, b: int, f_from, f_to, up: bool) -> np.ndarray:
        """Pass-through at the boundary below piece b: up from piece b+1's line to piece b's, or down. Where the
        clusters' pass counts change, it moves across in the end zone of the piece with fewer lanes and runs
        straight on through the other's: with the deadheads' joins free to cross (survey_joins), laying the
        change over both zones left the Jurua 30 km at 99.27% against L-cover's 99.28% (the lanes fanned
        below the change from 5 to 4 passes at 5.3 km); so laid, 99.28%, and the other reaches keep L-cover's
        coverage too. A move across of more than FEW_ZONE_SLOPE zone lengths is laid over both zones."""
        above, below = self.pieces[b], self.pieces[b + 1]
        s_above, s_below = above.s1 - above.h, below.s0 + below.h
        f_from, f_to = np.asarray(f_from, float), np.asarray(f_to, float)
        on_above, on_below = (f_to, f_from) if up else (f_from, f_to)
        slack_above, slack_below = slack_mask(above, on_above), slack_mask(below, on_below)
        few_above, few_below = min(above.ks), min(below.ks)
        if few_above == few_below and not (slack_above | slack_below).any():
            return self.sf_lines(s_below, f_from, s_above, f_to) if up else self.sf_lines(s_above, f_from, s_below, f_to)
        if few_above == few_below:
            start, end = np.full(len(f_from), s_above), np.full(len(f_from), s_below)
        else:
            start, end = (s_above, above.s1) if few_above < few_below else (above.s1, s_below)
            move = np.abs(f_to - f_from) * float(self.request.channel.at(above.s1, "width"))
            steep = move > FEW_ZONE_SLOPE * (end - start)  # squeezed into one zone it would turn a survey line sharply
            start, end = np.where(steep, s_above, start), np.where(steep, s_below, end)
        # a deadhead on a slack line moves to (or from) a survey lane in its own piece's zone: the lane's zone is
        # driven along the lane (a diagonal there would leave it unswept)
        start = np.where(slack_below & ~slack_above, above.s1, np.where(slack_above & ~slack_below, s_above, start))
        end = np.where(slack_below & ~slack_above, s_below, np.where(slack_above & ~slack_below, above.s1, end))
        if up:
            return self.sf_lines(s_below, f_from, s_above, f_to, (end, start))
        return self.sf_lines(s_above, f_from, s_below, f_to, (start, end))

    def turn_at_bottom(self, piece: Piece, f_down, f_up) -> np.ndarray:
        """From piece's down lane to the section at its lower end, across it, and up the up lane."""
        s, zone = piece.s1, piece.s1 - piece.h
        return np.concatenate([self.sf_lines(zone, f_down, s, f_down), self.sf_lines(s, f_up, zone, f_up)], axis=1)

    def turn_at_top(self, piece: Piece, f_up, f_down) -> np.ndarray:
        """From piece's up lane to the section at its upper end, across it, and down the down lane."""
        s, zone = piece.s0, piece.s0 + piece.h
        return np.concatenate([self.sf_lines(zone, f_up, s, f_up), self.sf_lines(s, f_down, zone, f_down)], axis=1)

    def launch_out(self, f: float) -> list[tuple[str, np.ndarray]]:
        last = self.pieces[-1]
        zone = self.sf_lines(self.length, [f], last.s1 - last.h, [f])[0]
        start = np.asarray(self.request.start, float)
        if self.off_water(zone[None])[0]:  # the zone crosses land: one transit from the launch
            return [(TRANSIT, dedupe(self.router.connect(start, zone[-1])))]
        return [(TRANSIT, dedupe(self.router.connect(start, zone[0]))), ("zone", zone)]

    def launch_in(self, f: float) -> list[tuple[str, np.ndarray]]:
        last = self.pieces[-1]
        zone = self.sf_lines(last.s1 - last.h, [f], self.length, [f])[0]
        start = np.asarray(self.request.start, float)
        if self.off_water(zone[None])[0]:
            return [(TRANSIT, dedupe(self.router.connect(zone[0], start)))]
        return [("zone", zone), (TRANSIT, dedupe(self.router.connect(zone[-1], start)))]

    @cached_property
    def water(self):
        """The river's water about the reach (not only the reach: its end sections are on its edge)."""
        ch = self.request.channel
        x0, y0, x1, y1 = ch.water.bounds
        pad = ch.median_width
        water = shapely.clip_by_rect(ch.river.water, x0 - pad, y0 - pad, x1 + pad, y1 + pad)
        shapely.prepare(water)
        return water

    def off_water_lines(self, lines: list) -> np.ndarray:
        """off_water of polylines of any lengths (each of 2 vertices or more)."""
        if not lines:
            return np.zeros(0, bool)
        return ~shapely.covers(self.water, linestrings_of(lines))

    def off_water(self, polylines: np.ndarray) -> np.ndarray:
        """Which of the (P, n, 2) polylines leave the water anywhere along them (an island or a bank
        corner in the way): their segments, not only their vertices, are tested."""
        polylines = np.asarray(polylines, float)
        if polylines.shape[1] < 2:
            return ~shapely.contains_xy(self.water, polylines[:, 0, 0], polylines[:, 0, 1])
        return ~shapely.covers(self.water, shapely.linestrings(polylines))

    @cached_property
    def survey_water(self):
        """Where a stretch may be labelled a survey line: the clearance kept, within half the maximum
        deviation (the lane middles are cut to the safe water; the zones and crossings are not), and
        no water shallower than --min-depth under a depth layout."""
        ch = self.request.channel
        g = ch.water.buffer(-max(0.0, self.g.clearance - 0.5 * self.g.max_deviation), quad_segs=4)
        layout = self.g.layout
        if layout is not None and layout.deep_water is not None:
            g = shapely.intersection(g, layout.deep_water)
        shapely.prepare(g)
        return g

    def surveyable(self, coords: np.ndarray) -> bool:
        return bool(self.surveyable_many([coords])[0])

    def surveyable_many(self, lines: list) -> np.ndarray:
        """Which polylines may be labelled survey lines: the survey water covers them (and they are not one point)."""
        ragged = Ragged.of(lines)  # consecutive duplicates dropped (simulate.dedupe)
        sizes = np.diff(ragged.start)
        out = sizes >= 2
        if out.any():
            owner = np.repeat(np.arange(len(sizes)), sizes)
            kept = out[owner]
            lines = shapely.linestrings(ragged.points[kept], indices=(np.cumsum(out) - 1)[owner[kept]])
            out[out] = shapely.covers(self.survey_water, lines)
        return out

    def replacement(self, core: np.ndarray, turn: bool, grid: bool = True) -> list[tuple[str, np.ndarray]] | None:
        """What replaces a join that would cross land: for a turn whose end zones stay on the water, the zones
        (surveyed as they were: FROM_ZONE, TO_ZONE) and its crossing of the section routed between them; for a
        turn with one zone on the water, that zone and a transit between it and the join's other end, where
        that transit needs no grid path; else one transit between the join's ends. None without `grid` where
        that needs a grid path. (One transit for a turn whose other zone crossed land left the zone on the
        water unswept: 72,000 m2 of the Colville delta at 0.5-0.9 km.)"""
        if turn:
            half = len(core) // 2
            zones = (core[:half], core[half:])
            wet = [not self.off_water(z[None])[0] for z in zones]
            if all(wet):
                crossing = self.routed(np.vstack([zones[0][-1], zones[1][0]]), grid)
                return None if crossing is None else [(FROM_ZONE, zones[0]), (TRANSIT, crossing), (TO_ZONE, zones[1])]
            if any(wet):
                return self.one_zone_kept(core, zones, wet[0], grid)
        line = self.routed(core, grid)
        return None if line is None else [(TRANSIT, line)]

    def one_zone_kept(self, core: np.ndarray, zones, first: bool, grid: bool) -> list[tuple[str, np.ndarray]] | None:
        """A turn's replacement that keeps its zone on the water (the first or the second): a transit between
        that zone's end at the section and the join's other end, round islands; where that needs a grid path
        (thousands of a delta's turns would), the transit between the join's ends and back along the zone."""
        kept = zones[0] if first else zones[1]
        hop = self.routed(np.vstack([kept[-1], core[-1]] if first else [core[0], kept[0]]), grid=False)
        if hop is None:
            line = self.routed(core, grid)
            if line is None:
                return None
            hop = np.vstack([kept[::-1], line[1:]]) if first else np.vstack([line, kept[::-1][1:]])
        return [(FROM_ZONE, kept), (TRANSIT, hop)] if first else [(TRANSIT, hop), (TO_ZONE, kept)]

    def routed(self, coords: np.ndarray, grid: bool = True) -> np.ndarray | None:
        """A join that would cross land, replaced by a transit on the water between its ends (without
        `grid`: straight or round islands only, else None). Kept: the plan drives the transit it was timed on."""
        key = tuple(np.round(np.r_[coords[0], coords[-1]], 6))
        if key not in self._routes:
            line = self.detour(coords[0], coords[-1], grid)
            if line is None:
                return None
            self._routes[key] = dedupe(line)
        return self._routes[key]

    @cached_property
    def islands(self) -> tuple[np.ndarray, shapely.STRtree]:
        """The reach's islands (its water's holes) and a tree of them."""
        holes = [shapely.polygons(shapely.get_interior_ring(p, j)) for p in shapely.get_parts(self.request.channel.water)
                 for j in range(shapely.get_num_interior_rings(p))]
        holes = np.asarray(holes, dtype=object)
        return holes, shapely.STRtree(holes)

    def detour(self, a: np.ndarray, b: np.ndarray, grid: bool = True) -> np.ndarray | None:
        """A transit from a to b: the router's, but where the straight hop crosses one island only, the
        shorter way round that island (its shore pushed out by 3/4 of the clearance) when that stays on the
        water: one ring per island gap, not a grid path each (a delta's lanes cross hundreds). Without
        `grid`, None where that ring does not do."""
        a, b = np.asarray(a, float), np.asarray(b, float)
        straight = shapely.LineString([a, b]) if np.hypot(*(b - a)) > 1e-6 else None
        if straight is None or self.router.water.covers(straight):
            return self.router.connect(a, b) if grid or straight is None else np.array([a, b])
        holes, tree = self.islands
        hit = tree.query(straight, predicate="intersects")
        rings = shapely.get_exterior_ring(shapely.buffer(holes[hit], 0.75 * self.g.clearance, quad_segs=4))
        if len(hit) == 1:
            ways = [np.vstack([a, arc, b]) for arc in ring_arcs(rings[0], a, b)]
        else:  # each island in turn, the shorter way round it from where the hop meets its ring to where it leaves
            ways = [np.vstack([a, *islands_in_turn(straight, rings), b])]
        ways = [w for w in ways if self.router.water.covers(shapely.LineString(w))]
        if ways:
            return min(ways, key=lambda w: float(np.hypot(*np.diff(w, axis=0).T).sum()))
        return self.router.connect(a, b) if grid else None
