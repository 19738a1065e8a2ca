"""Optimal: the L-/M-cover passes, ordered for the least survey time under a current model.

The search space (a family of tours that holds the structure of L-cover, M-cover and LM-cover):

* Pieces. The reach is cut at the width-cluster ends (L-cover), at the meander-segment ends (M-cover)
  and every `piece_length` (default 1.5 median widths) between them. A piece takes k lanes at the
  centres of k equal strips, with k from its width cluster (as L-cover), that k rounded up to even
  (as LM-cover) or its bend's even count (as M-cover); so the passes and coverage are theirs.
* Traversals. A closed tour drives every piece as often up as down, so a piece with k lanes is driven
  2R times, R = ceil(k / 2): R times up and R times down, in slots r = 0..R-1. With k odd one slot-0
  traversal is a deadhead (a transit on one of the lane lines), as L-cover's return along the centre.
  A piece's state says which lanes go up and which down, in which slots (each side in lateral order,
  from the left or from the right bank) and, for odd k, which line and direction the deadhead takes.
* Rounds. Round r is a loop: up through a run of pieces on their up-slot r lanes, back down on their
  down-slot r lanes; round r + 1 loops are nested in round r ones and entered where the round-r
  sweep reaches their downstream end (M-cover's nesting). At the boundary between two pieces the
  first p rounds pass through and the others turn (1 <= p <= min(R_above, R_below)): p = 1
  everywhere is L-cover's cluster-by-cluster order, p as large as it can be is M-cover's.
* Joins. Every lane runs between end zones of length h (a quarter width) at both ends of its piece;
  the zones belong to the joins: a pass-through is a line from one lane to the next across the
  boundary (straight on when they are the same line, a diagonal crossing when not), a turn runs the
  zones to the boundary and crosses the section there.

Where segments begin and end and where the boat crosses are therefore the boundaries at which the
up/down assignment changes, chosen by the optimiser at the resolution of a piece.

The time of a tour is a sum of parts each of which depends on one piece's state (its lanes' middles)
or on the states of two neighbouring pieces and the p between them (the joins, with the turning at
their ends): each part is timed once by the simulator on its exact geometry, and a dynamic program over
the chain of pieces (Viterbi, states x states per boundary, minimised over p) finds the least total.
The plan is then built from the same geometry, so its simulated time is the optimum found. Within
this family the result is exact; tests enumerate every assignment of small instances to check.

A lane that the current makes impossible one way (V^2 < (c x t)^2 or ground speed <= 0) has an
infinite time that way: the optimum runs it the other way where it can, and the request gets a
warning naming the pass. A reach no tour can cover raises RiverCoverError.

Options (request.options): current (a currents model) or current_speed, depth, friction, gamma,
current_raster, current_points (default: the geometric model, Congaree defaults); vehicle (a
vehicle.Vehicle) or vehicle_speed, turn_rate; piece_length (m), cuts (explicit piece ends, m),
passes (force the pass counts), max_states (per piece, default 3000), step (integration, m).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from itertools import combinations
from math import comb
from types import SimpleNamespace

import numpy as np
import shapely

from ...model.currents import current_from_options
from ...errors import RiverCoverError
from ..passes import strip_fraction
from ..plan import DOWN, SURVEY, TRANSIT, UP, Leg
from ...progress import report
from ...model.segments import (ISLAND_MARGIN_WIDTHS, LEFT_INNER, RIGHT_INNER, island_spans, meander_segments, off_islands,
                        passes_needed, width_clusters)
from ...objectives.simulate import STEP, Ragged, dedupe, travel, turn_times
from ...model.vehicle import vehicle_from_options
from .mcover import even

PIECE_WIDTHS = 1.5  # default piece length, in median widths
ZONE_WIDTHS = 0.25  # end-zone length, in median widths (M-cover's crossing half-length)
MAX_STATES = 3000  # per piece; above it the lane subsets are narrowed (reported in the plan)
NOT_LANE = -1


# ---------------------------------------------------------------- pieces


@dataclass(frozen=True)
class Piece:
    index: int
    s0: float
    s1: float
    h: float  # end-zone length at each end
    cluster: int
    ks: tuple[int, ...]  # pass-count options
    lines: tuple[float, ...]  # lane fractions from the right bank over all options, ascending
    side: int  # inner bank of its bend (segments.LEFT_INNER / RIGHT_INNER / STRAIGHT), for labels

    def lanes(self, k: int) -> list[int]:
        """Line indices of the k lanes, from the right bank."""
        return [self.lines.index(strip_fraction(j, k)) for j in range(k)]


def piece_cuts(channel, clusters, bends, options: dict) -> np.ndarray:
    """Chainages cutting the reach into pieces: the cluster and bend ends, then every piece_length
    between them (or the `cuts` option's chainages)."""
    if options.get("cuts") is not None:
        cuts = np.unique(np.r_[0.0, np.asarray(options["cuts"], float), channel.length])
        return cuts[(cuts >= 0) & (cuts <= channel.length)]
    keys = np.unique(np.r_[[c.s0 for c in clusters], [b.s0 for b in bends], channel.length])
    step = float(options.get("piece_length") or PIECE_WIDTHS * channel.median_width)
    margin = ISLAND_MARGIN_WIDTHS * channel.median_width
    islands = island_spans(channel, margin)
    cuts = [keys[0]]
    for a, b in zip(keys[:-1], keys[1:]):
        n = max(1, int(np.ceil((b - a) / step - 1e-9)))
        between = off_islands(a + (b - a) * np.arange(1, n) / n, islands, a + margin, b - margin)
        cuts.extend([*between, b])
    cuts = np.asarray(cuts)
    cuts[-1] = channel.length
    return cuts[np.r_[True, np.diff(cuts) > 1e-6]]


def pass_counts(channel, spacing: float, cluster, bend, forced=None, widths=None) -> tuple[int, ...]:
    """A piece's pass-count options: its cluster's (L-cover), that rounded up to even (LM-cover) and
    its bend's even count (M-cover) where that is no fewer than its cluster's (a bend that spans a
    widening counts passes over water the piece may not have: fewer lanes would leave gaps); or the
    `passes` option's. `widths`: what the counts read (default the water's; a depth layout's lane widths)."""
    if forced:
        return tuple(sorted({int(k) for k in np.atleast_1d(forced)}))
    widths = channel.width if widths is None else widths
    if spacing >= float(widths.max()):
        return (1,)
    sel = (channel.s >= bend.s0) & (channel.s <= bend.s1)
    k_bend = even(passes_needed(widths[sel], spacing)) if sel.any() else even(cluster.k)
    return tuple(sorted(k for k in {cluster.k, even(cluster.k), k_bend} if k >= cluster.k))


def make_pieces(channel, spacing: float, options: dict, widths=None) -> list[Piece]:
    clusters = width_clusters(channel, spacing, min_length=options.get("min_cluster_length"), widths=widths)
    bends = meander_segments(channel, min_length=options.get("min_segment_length"))
    cuts = piece_cuts(channel, clusters, bends, options)
    zone = ZONE_WIDTHS * channel.median_width
    pieces = []
    for i, (a, b) in enumerate(zip(cuts[:-1], cuts[1:])):
        mid = 0.5 * (a + b)
        cluster = next((c for c in clusters if c.s0 <= mid <= c.s1), clusters[-1])
        bend = next((c for c in bends if c.s0 <= mid <= c.s1), bends[-1])
        ks = pass_counts(channel, spacing, cluster, bend, options.get("passes"), widths)
        lines = tuple(sorted({strip_fraction(j, k) for k in ks for j in range(k)}))
        pieces.append(Piece(index=i, s0=float(a), s1=float(b), h=float(min(zone, 0.3 * (b - a))),
                            cluster=cluster.index, ks=ks, lines=lines, side=bend.side))
    return pieces


# ---------------------------------------------------------------- states


@dataclass(frozen=True)
class States:
    """Every state of one piece: up[i, r] / down[i, r] the line driven in slot r (NOT_LANE past R)."""

    k: np.ndarray  # (S,)
    rounds: np.ndarray  # (S,) R
    up: np.ndarray  # (S, Rmax)
    down: np.ndarray  # (S, Rmax)
    dead: np.ndarray  # (S,) +1: up slot 0 is a deadhead, -1: down slot 0 is, 0: none
    narrowed: bool = False

    @property
    def count(self) -> int:
        return len(self.k)


def lateral_orders(lanes: tuple[int, ...]) -> list[tuple[int, ...]]:
    """Slot orders of a side: from the right bank and from the left (one if they are the same)."""
    asc = tuple(sorted(lanes))
    return [asc] if len(asc) < 2 else [asc, asc[::-1]]


def lane_subsets(lanes: list[int], size: int, limit: int) -> list[tuple[int, ...]]:
    """All `size`-subsets of the lanes, or (past `limit`) the contiguous blocks and the alternations."""
    if comb(len(lanes), size) <= limit:
        return list(combinations(lanes, size))
    blocks = [tuple(lanes[a:a + size]) for a in range(len(lanes) - size + 1)]
    alternate = [tuple(lanes[o::2][:size]) for o in (0, 1) if len(lanes[o::2]) >= size]
    return sorted(set(blocks + alternate))


def subset_budget(k: int, max_states: int) -> int:
    """How many lane subsets a k-lane option may take: each comes in 4 slot orders, and with k odd in
    2 deadhead directions x k deadhead lines."""
    return max(1, max_states // (4 * (2 * k if k % 2 else 1)))


def piece_states(piece: Piece, max_states: int = MAX_STATES) -> States:
    rows = []  # (k, R, up slots, down slots, dead)
    narrowed = False
    for k in piece.ks:
        lanes = piece.lanes(k)
        R = (k + 1) // 2
        budget = subset_budget(k, max_states)
        if k % 2 == 0:
            narrowed |= comb(k, R) > budget
            for ups in lane_subsets(lanes, R, budget):
                downs = tuple(x for x in lanes if x not in ups)
                for uo in lateral_orders(ups):
                    for do in lateral_orders(downs):
                        rows.append((k, R, uo, do, 0))
            continue
        narrowed |= comb(k, R) > budget
        for dead_dir, size in ((-1, R), (+1, R - 1)):
            for ups in lane_subsets(lanes, size, budget):
                downs = tuple(x for x in lanes if x not in ups)
                for line in lanes:
                    for uo in lateral_orders(ups):
                        for do in lateral_orders(downs):
                            if dead_dir < 0:
                                rows.append((k, R, uo, (line,) + do, -1))
                            else:
                                rows.append((k, R, (line,) + uo, do, +1))
    r_max = max(r[1] for r in rows)
    up = np.full((len(rows), r_max), NOT_LANE, np.int64)
    down = np.full((len(rows), r_max), NOT_LANE, np.int64)
    for i, (_, R, uo, do, _) in enumerate(rows):
        up[i, :R] = uo
        down[i, :R] = do
    return States(k=np.array([r[0] for r in rows]), rounds=np.array([r[1] for r in rows]), up=up, down=down,
                  dead=np.array([r[4] for r in rows]), narrowed=narrowed)


# ---------------------------------------------------------------- geometry of the parts


class Geometry:
    """The exact polylines of every part of a tour (shared by the cost tables and the plan)."""

    def __init__(self, request, pieces: list[Piece]):
        self.request = request
        self.g = request.geometry
        self.router = request.router
        self.pieces = pieces
        self.length = float(request.channel.length)
        self._middles: dict = {}
        self._safe: dict = {}

    def point(self, s: float, f) -> np.ndarray:
        f = np.atleast_1d(np.asarray(f, float))
        return self.node(self.g.at_lane(np.full(len(f), float(s)), f))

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

    def sf_lines(self, s_from: float, f_from, s_to: float, f_to) -> np.ndarray:
        """(P, n, 2): lines in the (s, fraction) frame from (s_from, f_from[i]) to (s_to, f_to[i])."""
        f_from, f_to = np.asarray(f_from, float), np.asarray(f_to, float)
        ss = self.g.stations_between(s_from, s_to)
        t = (ss - s_from) / (s_to - s_from)
        ff = f_from[:, None] + (f_to - f_from)[:, None] * t[None, :]
        xy = self.g.at_lane(np.broadcast_to(ss, ff.shape).ravel(), ff.ravel()).reshape(len(f_from), len(ss), 2)
        xy[:, 0] = self.node(xy[:, 0])  # the ends are shared with the neighbouring parts
        xy[:, -1] = self.node(xy[:, -1])
        return xy

    # middles: a lane between its end zones, down the river; up is the same reversed
    def middle(self, piece: Piece, line: int) -> list[tuple[str, np.ndarray]]:
        """Legs (kind, coords) of a lane between its end zones, driven down the river."""
        if (piece.index, line) not in self._middles:
            a, b = piece.s0 + piece.h, piece.s1 - piece.h
            f = np.asarray(piece.lines)
            for x, start, end in zip(range(len(f)), self.point(a, f), self.point(b, f)):
                self._middles[(piece.index, x)] = self._middle(piece, f[x], start, end)
        return self._middles[(piece.index, line)]

    def safe_near(self, piece: Piece):
        """The survey water (clearance kept) about one piece: clipping a lane against it costs what the
        piece's water costs, not the whole river's."""
        if piece.index not in self._safe:
            ch = self.request.channel
            sel = (ch.s >= piece.s0 - ch.ds) & (ch.s <= piece.s1 + ch.ds)
            banks = np.vstack([ch.left_points[sel], ch.right_points[sel]])
            (x0, y0), (x1, y1) = banks.min(axis=0) - 10.0, banks.max(axis=0) + 10.0
            near = shapely.clip_by_rect(self.g.safe, x0, y0, x1, y1)
            if not near.is_valid:
                near = shapely.make_valid(near)
            shapely.prepare(near)
            self._safe[piece.index] = near
        return self._safe[piece.index]

    def survey_line(self, piece: Piece, s0: float, s1: float, f: float) -> list[np.ndarray]:
        """PassGeometry.survey_line against the water about the piece: thinned by the maximum deviation,
        cut to the safe water, pieces shorter than two deviations dropped, in driving order."""
        dense = self.g.line(s0, s1, f)
        if len(dense) < 2:
            return []
        line = shapely.simplify(shapely.LineString(dense), self.g.max_deviation, preserve_topology=False)
        parts = [p for p in shapely.get_parts(shapely.intersection(line, self.safe_near(piece)))
                 if p.geom_type == "LineString" and not p.is_empty and p.length >= 2 * self.g.max_deviation]
        if len(parts) > 1:
            at = shapely.line_locate_point(line, shapely.points([np.asarray(p.coords)[0] for p in parts]))
            parts = [parts[i] for i in np.argsort(at)]
        return [np.asarray(p.coords) for p in parts]

    def _middle(self, piece: Piece, f: float, start: np.ndarray, end: np.ndarray) -> list[tuple[str, np.ndarray]]:
        a, b = piece.s0 + piece.h, piece.s1 - piece.h
        legs: list[tuple[str, np.ndarray]] = []
        position = start
        for part in self.survey_line(piece, a, b, f):
            part = np.asarray(part, float).copy()
            if np.hypot(*(part[0] - position)) >= 0.01:
                legs.append((TRANSIT, self.router.connect(position, part[0])))
            else:
                part[0] = position
            legs.append((SURVEY, part))
            position = part[-1]
        if np.hypot(*(end - position)) >= 0.01 or not legs:
            legs.append((TRANSIT, self.router.connect(position, end)))
        else:
            kind, coords = legs[-1]
            coords[-1] = end
        return [(kind, dedupe(coords)) for kind, coords in legs]

    def middle_path(self, piece: Piece, line: int, up: bool) -> np.ndarray:
        pts = dedupe(np.concatenate([c if i == 0 else c[1:] for i, (_, c) in enumerate(self.middle(piece, line))]))
        return pts[::-1] if up else pts

    # joins between pieces; each returns (P, n, 2) for pairs of fractions (vectorised)
    def across(self, b: int, f_from, f_to, up: bool) -> np.ndarray:
        """Pass-through at the boundary below piece b: up from piece b+1's line to piece b's, or down."""
        above, below = self.pieces[b], self.pieces[b + 1]
        s_above, s_below = above.s1 - above.h, below.s0 + below.h
        return self.sf_lines(s_below, f_from, s_above, f_to) if up else self.sf_lines(s_above, f_from, s_below, f_to)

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
        deviation (the lane middles are cut to the safe water; the zones and crossings are not)."""
        ch = self.request.channel
        g = ch.water.buffer(-(self.g.clearance - 0.5 * self.g.max_deviation), quad_segs=4)
        shapely.prepare(g)
        return g

    def surveyable(self, coords: np.ndarray) -> bool:
        coords = dedupe(np.asarray(coords, float))
        return len(coords) >= 2 and bool(self.survey_water.covers(shapely.LineString(coords)))

    def routed(self, coords: np.ndarray) -> np.ndarray:
        """A join that would cross land, replaced by a transit on the water between its ends."""
        return dedupe(self.router.connect(coords[0], coords[-1]))


# ---------------------------------------------------------------- cost tables


@dataclass
class Tables:
    """Seconds of every part. Lines are indices into each piece's `lines`.

    middle[i][line, 0 | 1]: piece i's lane between its end zones, down (0) or up (1).
    up[b][x, y]: pass-through from piece b+1's up lane x to piece b's up lane y; down[b][x, y]: from
    piece b's down lane x to piece b+1's down lane y. bottom[i][x, y]: turn at the lower end of piece i
    from down lane x to up lane y; top[i][x, y]: at its upper end from up lane x to down lane y.
    launch_out[y]: launch to the last piece's up lane y; launch_in[x]: its down lane x to the launch.
    Each join includes the turning at its two ends.
    """

    middle: list
    up: list
    down: list
    bottom: list
    top: list
    launch_out: np.ndarray
    launch_in: np.ndarray


class Timer:
    """Times polylines under the request's current and vehicle, many at once."""

    def __init__(self, current, vehicle, step: float = STEP):
        self.current, self.vehicle, self.step = current, vehicle, step

    def travel(self, polylines) -> np.ndarray:
        return travel(Ragged.of(polylines), self.current, self.vehicle.speed, self.step).time

    def turning(self, polylines) -> np.ndarray:
        return turn_times(Ragged.of(polylines), self.vehicle)


def join_costs(timer: Timer, geo: Geometry, core: np.ndarray, before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """Seconds of joins (P, n, 2): travel plus turning at their vertices and at both ends, given the
    point before each join (the previous part's last but one) and after it (the next part's second)."""
    bad = geo.off_water(core)
    if not bad.any():
        ext = np.concatenate([before[:, None, :], core, after[:, None, :]], axis=1)
        return timer.travel(core) + timer.turning(ext)
    lines = [geo.routed(c) if off else c for c, off in zip(core, bad)]
    ext = [np.vstack([p, c, q]) for p, c, q in zip(before, lines, after)]
    return timer.travel(lines) + timer.turning(ext)


def build_tables(geo: Geometry, timer: Timer, progress=None) -> Tables:
    pieces = geo.pieces
    m = len(pieces)
    # middles, and the points next to their ends (for the turning at the joins)
    paths = {(i, line, up): geo.middle_path(p, line, up) for i, p in enumerate(pieces)
             for line in range(len(p.lines)) for up in (False, True)}
    keys = list(paths)
    legs = [[c for _, c in geo.middle(pieces[i], line)] for i, line, up in keys]
    flat = [c[::-1] if up else c for (i, line, up), cs in zip(keys, legs) for c in (cs[::-1] if up else cs)]
    owner = np.repeat(np.arange(len(keys)), [len(cs) for cs in legs])
    t_legs = timer.travel(flat)
    t_turn = timer.turning([paths[k] for k in keys])
    cost = np.bincount(owner, weights=t_legs, minlength=len(keys)) + t_turn
    middle = [np.zeros((len(p.lines), 2)) for p in pieces]
    for (i, line, up), c in zip(keys, cost):
        middle[i][line, int(up)] = c
    report(progress, 0.35, "timing the lanes")

    def second(i, lines, up):  # second point of each middle (the part after a join)
        return np.array([paths[(i, x, up)][1] for x in lines])

    def last_but_one(i, lines, up):  # the point before a middle's end (the part before a join)
        return np.array([paths[(i, x, up)][-2] for x in lines])

    up_t, down_t, bottom_t, top_t = [], [], [], []
    for i, p in enumerate(pieces):
        n = len(p.lines)
        X, Y = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
        x, y = X.ravel(), Y.ravel()
        f = np.asarray(p.lines)
        core = geo.turn_at_bottom(p, f[x], f[y])
        bottom_t.append(join_costs(timer, geo, core, last_but_one(i, x, False), second(i, y, True)).reshape(n, n))
        core = geo.turn_at_top(p, f[x], f[y])
        top_t.append(join_costs(timer, geo, core, last_but_one(i, x, True), second(i, y, False)).reshape(n, n))
        if i + 1 < m:
            q = pieces[i + 1]
            nq = len(q.lines)
            fq = np.asarray(q.lines)
            X, Y = np.meshgrid(np.arange(nq), np.arange(n), indexing="ij")  # from below x to above y
            x, y = X.ravel(), Y.ravel()
            core = geo.across(i, fq[x], f[y], up=True)
            up_t.append(join_costs(timer, geo, core, last_but_one(i + 1, x, True), second(i, y, True)).reshape(nq, n))
            X, Y = np.meshgrid(np.arange(n), np.arange(nq), indexing="ij")  # from above x to below y
            x, y = X.ravel(), Y.ravel()
            core = geo.across(i, f[x], fq[y], up=False)
            down_t.append(join_costs(timer, geo, core, last_but_one(i, x, False), second(i + 1, y, False)).reshape(n, nq))
        report(progress, 0.35 + 0.4 * (i + 1) / m, "timing the joins")
    last = pieces[-1]
    lines = range(len(last.lines))
    out = [geo.launch_out(last.lines[y]) for y in lines]
    inn = [geo.launch_in(last.lines[x]) for x in lines]
    launch_out = np.array([timer.travel([c for _, c in legs_]).sum()
                           + timer.turning([np.vstack([joined(legs_), paths[(m - 1, y, True)][1]])])[0]
                           for y, legs_ in zip(lines, out)])
    launch_in = np.array([timer.travel([c for _, c in legs_]).sum()
                          + timer.turning([np.vstack([paths[(m - 1, x, False)][-2], joined(legs_)])])[0]
                          for x, legs_ in zip(lines, inn)])
    return Tables(middle=middle, up=up_t, down=down_t, bottom=bottom_t, top=top_t,
                  launch_out=launch_out, launch_in=launch_in)


def joined(legs) -> np.ndarray:
    return dedupe(np.concatenate([c if i == 0 else c[1:] for i, (_, c) in enumerate(legs)]))


# ---------------------------------------------------------------- the dynamic program


def node_costs(states: States, middle: np.ndarray) -> np.ndarray:
    """Seconds of each state's lane middles (every slot, up and down)."""
    valid = states.up >= 0
    up = np.where(valid, middle[np.maximum(states.up, 0), 1], 0.0).sum(axis=1)
    down = np.where(valid, middle[np.maximum(states.down, 0), 0], 0.0).sum(axis=1)
    return up + down


def top_costs(states: States, top: np.ndarray) -> np.ndarray:
    """Seconds of the turns at the reach's upstream end: every round turns there, up[r] to down[r]."""
    valid = states.up >= 0
    return np.where(valid, top[np.maximum(states.up, 0), np.maximum(states.down, 0)], 0.0).sum(axis=1)


def bottom_costs(states: States, tables: Tables) -> np.ndarray:
    """Seconds at the downstream end: launch to the deepest round's up lane, each round's down lane
    to the next round's up lane (down[r] to up[r - 1]), and round 0's down lane back to the launch."""
    R = states.rounds
    rows = np.arange(states.count)
    out = tables.launch_out[states.up[rows, R - 1]] + tables.launch_in[states.down[:, 0]]
    for r in range(1, states.up.shape[1]):
        has = r < R
        turn = tables.bottom[-1][np.maximum(states.down[:, r], 0), np.maximum(states.up[:, r - 1], 0)]
        out = out + np.where(has, turn, 0.0)
    return out


def edge_costs(A: States, B: States, up: np.ndarray, down: np.ndarray, bottom_a: np.ndarray, top_b: np.ndarray):
    """(S_A, S_B) least join seconds between the states of piece A and of piece B below it, and the
    best p. With p rounds passing the boundary:
      rounds r < p - 1:   B.up[r] -> A.up[r]  and  A.down[r] -> B.down[r]
      round p - 1:        B.up[p-1] -> A.up[R_A - 1] (into A's deepest loop), A.down[p-1] -> B.down[p-1]
      A's loops ending here (r = p .. R_A - 1):   A.down[r] -> A.up[r - 1], a turn at A's lower end
      B's loops starting here (r = p .. R_B - 1): B.up[r] -> B.down[r], a turn at B's upper end
    """
    best = np.full((A.count, B.count), np.inf)
    best_p = np.zeros((A.count, B.count), np.int64)
    for ra in np.unique(A.rounds):
        ia = np.flatnonzero(A.rounds == ra)
        ua, da = A.up[ia], A.down[ia]
        # A's turns at its lower end for rounds r..R_A-1, as suffix sums over r
        turn_a = np.zeros((ra + 1, len(ia)))
        for r in range(ra - 1, 0, -1):
            turn_a[r] = turn_a[r + 1] + bottom_a[da[:, r], ua[:, r - 1]]
        for rb in np.unique(B.rounds):
            ib = np.flatnonzero(B.rounds == rb)
            ub, db = B.up[ib], B.down[ib]
            turn_b = np.zeros((rb + 1, len(ib)))
            for r in range(rb - 1, -1, -1):
                turn_b[r] = turn_b[r + 1] + top_b[ub[:, r], db[:, r]]
            passed = np.zeros((len(ia), len(ib)))  # rounds 0 .. p-2 passing straight through
            block = np.full((len(ia), len(ib)), np.inf)
            block_p = np.zeros((len(ia), len(ib)), np.int64)
            for p in range(1, min(ra, rb) + 1):
                last = up[ub[None, :, p - 1], ua[:, None, ra - 1]] + down[da[:, None, p - 1], db[None, :, p - 1]]
                c = passed + last + turn_a[p][:, None] + turn_b[p][None, :]
                better = c < block
                block = np.where(better, c, block)
                block_p = np.where(better, p, block_p)
                passed += up[ub[None, :, p - 1], ua[:, None, p - 1]] + down[da[:, None, p - 1], db[None, :, p - 1]]
            best[np.ix_(ia, ib)] = block
            best_p[np.ix_(ia, ib)] = block_p
    return best, best_p


@dataclass(frozen=True)
class Solution:
    states: tuple[int, ...]  # chosen state per piece
    through: tuple[int, ...]  # p per boundary
    cost: float  # seconds


def solve(states: list[States], tables: Tables, progress=None) -> Solution:
    """Viterbi over the chain of pieces: the least-time states and pass-through counts."""
    m = len(states)
    acc = top_costs(states[0], tables.top[0]) + node_costs(states[0], tables.middle[0])
    back, back_p = [], []
    for i in range(m - 1):
        cost, best_p = edge_costs(states[i], states[i + 1], tables.up[i], tables.down[i], tables.bottom[i],
                                  tables.top[i + 1])
        total = acc[:, None] + cost
        j = np.argmin(total, axis=0)
        cols = np.arange(states[i + 1].count)
        acc = total[j, cols] + node_costs(states[i + 1], tables.middle[i + 1])
        back.append(j)
        back_p.append(best_p[j, cols])
        report(progress, 0.75 + 0.2 * (i + 1) / max(1, m - 1), "optimising")
    acc = acc + bottom_costs(states[-1], tables)
    last = int(np.argmin(acc))
    if not np.isfinite(acc[last]):
        return Solution(states=(), through=(), cost=float("inf"))
    chosen, through = [last], []
    for j, jp in zip(reversed(back), reversed(back_p)):
        through.append(int(jp[chosen[-1]]))
        chosen.append(int(j[chosen[-1]]))
    return Solution(states=tuple(chosen[::-1]), through=tuple(through[::-1]), cost=float(acc[last]))


# ---------------------------------------------------------------- the tour


def tour(rounds: list[int], through: list[int]) -> list[tuple[int, int, bool]]:
    """Traversals (piece, slot, up?) in driving order for pieces with `rounds` R_i, where the first
    through[b] rounds pass the boundary below piece b and the others turn there."""
    m = len(rounds)

    def loops(lo: int, hi: int, r: int) -> list[tuple[int, int]]:
        """Maximal runs [a, z) in lo..hi-1 of pieces with more than r rounds, not split by a turn of round r."""
        runs, a = [], None
        for i in range(lo, hi):
            if rounds[i] > r:
                if a is not None and through[i - 1] <= r:
                    runs.append((a, i))
                    a = None
                a = i if a is None else a
            elif a is not None:
                runs.append((a, i))
                a = None
        if a is not None:
            runs.append((a, hi))
        return runs

    def loop(lo: int, hi: int, r: int) -> list[tuple[int, int, bool]]:
        inner = {z - 1: (a, z) for a, z in loops(lo, hi, r + 1)}
        out = []
        for i in range(hi - 1, lo - 1, -1):
            if i in inner:
                out += loop(*inner[i], r + 1)
            out.append((i, r, True))
        out += [(i, r, False) for i in range(lo, hi)]
        return out

    return loop(0, m, 0)


def joins_of(sequence) -> list[tuple[str, tuple, tuple]]:
    """The join between each pair of consecutive traversals: ('up' | 'down' | 'bottom' | 'top', a, b),
    with ('out', None, first) and ('in', last, None) at the launch."""
    out = [("out", None, sequence[0])]
    for a, b in zip(sequence[:-1], sequence[1:]):
        (i, _, a_up), (j, _, b_up) = a, b
        if a_up and b_up and j == i - 1:
            out.append(("up", a, b))
        elif not a_up and not b_up and j == i + 1:
            out.append(("down", a, b))
        elif a_up and not b_up and i == j:
            out.append(("top", a, b))
        elif not a_up and b_up and i == j:
            out.append(("bottom", a, b))
        else:  # pragma: no cover - tour() makes none
            raise AssertionError(f"no join from {a} to {b}")
    out.append(("in", sequence[-1], None))
    return out


def line_of(states: list[States], choice, traversal) -> int:
    i, r, up = traversal
    st = states[i]
    return int((st.up if up else st.down)[choice[i], r])


def tour_cost(states: list[States], tables: Tables, choice, through) -> float:
    """Seconds of the tour of these states and pass-throughs, part by part (independent of solve())."""
    rounds = [int(states[i].rounds[c]) for i, c in enumerate(choice)]
    seq = tour(rounds, list(through))
    total = sum(tables.middle[i][line_of(states, choice, t), int(t[2])] for t in seq for i in [t[0]])
    for kind, a, b in joins_of(seq):
        la = line_of(states, choice, a) if a else None
        lb = line_of(states, choice, b) if b else None
        if kind == "out":
            total += tables.launch_out[lb]
        elif kind == "in":
            total += tables.launch_in[la]
        elif kind == "up":
            total += tables.up[b[0]][la, lb]
        elif kind == "down":
            total += tables.down[a[0]][la, lb]
        elif kind == "bottom":
            total += tables.bottom[a[0]][la, lb]
        else:
            total += tables.top[a[0]][la, lb]
    return float(total)


# ---------------------------------------------------------------- the plan


def bend_label(piece: Piece, f: float) -> str | None:
    if piece.side not in (LEFT_INNER, RIGHT_INNER) or f == 0.5:
        return None
    on_left = f > 0.5
    return "inner" if on_left == (piece.side == LEFT_INNER) else "outer"


def join_polyline(geo: Geometry, kind: str, a, b, f_a: float, f_b: float) -> np.ndarray:
    """The join of one kind from traversal a (on fraction f_a) to traversal b (on f_b)."""
    if kind == "up":
        return geo.across(b[0], [f_a], [f_b], up=True)[0]
    if kind == "down":
        return geo.across(a[0], [f_a], [f_b], up=False)[0]
    if kind == "bottom":
        return geo.turn_at_bottom(geo.pieces[a[0]], [f_a], [f_b])[0]
    return geo.turn_at_top(geo.pieces[a[0]], [f_a], [f_b])[0]


@dataclass(frozen=True)
class Part:
    """A stretch of the tour as it is built: consecutive parts with the same key are one pass."""

    kind: str
    coords: np.ndarray
    key: tuple | None  # (kind, up?, fraction) of the lane it runs along; None for crossings and hops
    traversal: tuple | None  # (piece, slot, up?) it belongs to, for the labels
    bend: str | None = None


def build_legs(geo: Geometry, states: list[States], solution: Solution) -> list[Leg]:
    """The plan's legs for a solution, from the same geometry the tables timed."""
    pieces, choice = geo.pieces, solution.states
    rounds = [int(states[i].rounds[c]) for i, c in enumerate(choice)]
    seq = tour(rounds, list(solution.through))

    def is_dead(t):
        i, r, up = t
        d = int(states[i].dead[choice[i]])
        return r == 0 and ((d > 0 and up) or (d < 0 and not up))

    def frac(t):
        return pieces[t[0]].lines[line_of(states, choice, t)]

    def kind_of(t):
        return TRANSIT if is_dead(t) else SURVEY

    def along(t, coords):  # a stretch along traversal t's lane (a transit where it comes near a bank)
        if kind_of(t) == SURVEY and not geo.surveyable(coords):
            return hop(coords)
        return Part(kind_of(t), coords, (kind_of(t), t[2], frac(t)), t)

    def hop(coords):
        return Part(TRANSIT, coords, None, None)

    parts: list[Part] = []
    for kind, a, b in joins_of(seq):
        if kind in ("out", "in"):
            t = b if kind == "out" else a
            pieces_of = geo.launch_out(frac(t)) if kind == "out" else geo.launch_in(frac(t))
            parts += [along(t, c) if what == "zone" else hop(c) for what, c in pieces_of]
        else:
            core = join_polyline(geo, kind, a, b, frac(a), frac(b))
            if geo.off_water(core[None])[0]:
                parts.append(hop(geo.routed(core)))
            elif kind in ("top", "bottom"):  # zone, across the section, zone
                half = len(core) // 2
                parts += [along(a, core[:half]), hop(core[half - 1:half + 1]), along(b, core[half:])]
            elif frac(a) == frac(b) and kind_of(a) == kind_of(b):  # straight on along one lane
                parts.append(along(a, core))
            else:
                surveyed = SURVEY in (kind_of(a), kind_of(b)) and geo.surveyable(core)
                parts.append(Part(SURVEY if surveyed else TRANSIT, core, None, b if surveyed else None,
                                  "crossing" if frac(a) != frac(b) else None))
        if b is not None:  # the middle of the next traversal, which runs the other way when up
            middle = geo.middle(pieces[b[0]], line_of(states, choice, b))
            for what, c in (middle[::-1] if b[2] else middle):
                c = c[::-1] if b[2] else c
                parts.append(along(b, c) if what == SURVEY or is_dead(b) else hop(c))
    return legs_of(parts, pieces, frac)


def legs_of(parts: list[Part], pieces: list[Piece], frac) -> list[Leg]:
    """Legs from the parts: zero-length ones dropped, consecutive ones of one pass joined, passes numbered."""
    merged: list[Part] = []
    for part in parts:
        coords = dedupe(part.coords)
        if len(coords) < 2:
            continue
        if merged and part.key is not None and merged[-1].key == part.key:
            prev = merged[-1]
            merged[-1] = Part(prev.kind, np.vstack([prev.coords, coords[1:]]), prev.key, prev.traversal, prev.bend)
        else:
            merged.append(Part(part.kind, coords, part.key, part.traversal, part.bend))
    legs, pid = [], 0
    for part in merged:
        if part.kind != SURVEY:
            legs.append(Leg(kind=TRANSIT, coords=part.coords))
            continue
        t = part.traversal
        piece = pieces[t[0]]
        legs.append(Leg(kind=SURVEY, coords=part.coords, pass_id=pid, cluster=piece.cluster,
                        direction=UP if t[2] else DOWN, bend=part.bend or bend_label(piece, frac(t))))
        pid += 1
    return legs


def blocked_lanes(pieces: list[Piece], tables: Tables) -> list[tuple[int, int, bool]]:
    """(piece, line, up?) lanes the current makes impossible that way."""
    out = []
    for p, mid in zip(pieces, tables.middle):
        lanes = sorted({x for k in p.ks for x in p.lanes(k)})
        for x in lanes:
            for way in (0, 1):
                if not np.isfinite(mid[x, way]):
                    out.append((p.index, x, bool(way)))
    return out


def blocked_warnings(pieces, blocked, legs: list[Leg], geo: Geometry, vehicle) -> list[str]:
    """One warning per run of blocked water: where, which way, and the plan's passes there."""
    if not blocked:
        return []
    ch = geo.request.channel
    notes = []
    by_way = {}
    for i, x, up in blocked:
        by_way.setdefault(up, {}).setdefault(i, []).append(pieces[i].lines[x])
    for up, where in by_way.items():
        idx = sorted(where)
        runs, start = [], idx[0]
        for a, b in zip(idx[:-1], idx[1:]):
            if b != a + 1:
                runs.append((start, a))
                start = b
        runs.append((start, idx[-1]))
        for a, b in runs:
            s0, s1 = pieces[a].s0, pieces[b].s1
            fr = [f for i in range(a, b + 1) for f in where.get(i, [])]
            ids = sorted({leg.pass_id for leg in legs
                          if leg.kind == SURVEY and _overlaps(ch, leg, s0, s1, min(fr), max(fr))})
            way = "upstream" if up else "downstream"
            other = "downstream" if up else "upstream"
            notes.append(
                f"the current beats the vehicle ({vehicle.speed:g} m/s through the water) going {way} "
                f"{s0 / 1000:.2f}-{s1 / 1000:.2f} km from the upstream end, {100 * min(fr):.0f}-{100 * max(fr):.0f}% "
                f"of the width from the right bank: pass{'es' if len(ids) != 1 else ''} "
                f"{', '.join(map(str, ids)) or '(none)'} there run{'s' if len(ids) == 1 else ''} {other} only")
    return notes


def _overlaps(channel, leg: Leg, s0: float, s1: float, f0: float, f1: float) -> bool:
    s, n = channel.to_sn(leg.coords)
    f = (n + channel.at(s, "right")) / np.maximum(channel.at(s, "width"), 1e-9)
    inside = (s >= s0) & (s <= s1) & (f >= f0 - 0.02) & (f <= f1 + 0.02)
    return bool(inside.any())


@dataclass
class Problem:
    """Everything the optimiser needs, for one request."""

    pieces: list[Piece]
    states: list[States]
    geometry: Geometry
    tables: Tables
    current: object
    vehicle: object

    def legs(self, solution: Solution) -> list[Leg]:
        return build_legs(self.geometry, self.states, solution)

    def cost(self, choice, through) -> float:
        return tour_cost(self.states, self.tables, choice, through)


def options_max_states(request) -> int:
    return int(request.options.get("max_states") or MAX_STATES)


def prepare(request) -> Problem:
    """Pieces, their states and the time of every part of every tour, under the request's current."""
    ch, options = request.channel, request.options
    current = current_from_options(ch, options)
    vehicle = vehicle_from_options(options)
    report(request.progress, 0.0, "cutting the reach into pieces")
    pieces = make_pieces(ch, request.spacing, options, widths=request.geometry.lane_width)
    states = [piece_states(p, options_max_states(request)) for p in pieces]
    geo = Geometry(request, pieces)
    timer = Timer(current, vehicle, float(options.get("step") or STEP))
    report(request.progress, 0.05, "timing the lanes")
    tables = build_tables(geo, timer, request.progress)
    return Problem(pieces=pieces, states=states, geometry=geo, tables=tables, current=current, vehicle=vehicle)


def plan(request):
    problem = prepare(request)
    pieces, states, vehicle = problem.pieces, problem.states, problem.vehicle
    blocked = blocked_lanes(pieces, problem.tables)
    solution = solve(states, problem.tables, request.progress)
    if not np.isfinite(solution.cost):
        where = sorted({pieces[i].s0 for i, _, up in blocked if up}) or [pieces[0].s0]
        raise RiverCoverError(
            f"no tour can cover the reach: the current beats the vehicle ({vehicle.speed:g} m/s) going "
            f"upstream across the whole river near {where[0] / 1000:.2f} km from the upstream end; "
            f"give a faster vehicle (--vehicle-speed) or a reach without it")
    legs = problem.legs(solution)
    request.warnings.extend(list(getattr(problem.current, "warnings", ())))
    request.warnings.extend(blocked_warnings(pieces, blocked, legs, problem.geometry, vehicle))
    if any(s.narrowed for s in states):
        request.warnings.append(
            f"some pieces have so many passes across the river (up to {max(max(p.ks) for p in pieces)}) that the "
            f"search keeps, of the ways to split their lanes into upstream and downstream ones, only the "
            f"contiguous and alternating ones (at most {options_max_states(request)} states a piece): the plan "
            f"is the best of those")
    ks = [int(states[i].k[c]) for i, c in enumerate(solution.states)]
    through = list(solution.through) + [None]
    return request.plan(
        "optimal", SimpleNamespace(legs=legs), closed=True,
        optimum_s=round(solution.cost, 3),
        pieces=[{"s0": p.s0, "s1": p.s1, "k": k, "through_below": p_below}
                for p, k, p_below in zip(pieces, ks, through)],
        search={"pieces": len(pieces), "states_max": int(max(s.count for s in states)),
                "narrowed": any(s.narrowed for s in states)},
        current=problem.current.describe(), vehicle=problem.vehicle.describe())
