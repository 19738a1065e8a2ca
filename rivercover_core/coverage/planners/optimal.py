"""Optimal: the L-/M-cover passes, ordered for the least survey time under a current model.

The search space (a family of tours that holds the structure of L-cover, M-cover and LM-cover):

* Pieces. The reach is cut at the width-cluster ends (L-cover), at the meander-segment ends (M-cover)
  and every `piece_length` (default 1.5 median widths, at least 8 turn radii) between them. A piece takes k lanes at the
  centres of k equal strips, with k from its width cluster (as L-cover), that k rounded up to even
  (as LM-cover) or its bend's even count (as M-cover); so the passes and coverage are theirs, and each count
  keeps the lanes at most a spacing apart at every station of the piece (the spacing is a maximum).
* Traversals. A closed tour drives every piece as often up as down, so a piece with k lanes is driven
  2R times, R = ceil(k / 2): R times up and R times down, in slots r = 0..R-1. With k odd one slot-0
  traversal is a deadhead, as L-cover's return along the centre: downstream on one of the lane lines,
  upstream on a slack line near either bank where the current is weakest (halfway from the outermost
  lane to the bank, at least 1.5 clearances off it; lane lines where there is no room or on wide water).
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
The plan is then built from the same geometry, so its simulated time is the optimum found. The whole
search is exact over this family (tests enumerate every assignment of small instances); the planner
narrows it in three places and says so (plan.details.search): a beam (each piece passes on its BEAM
states of least time so far plus a bound of their joins below; the same optimum as the whole search on
the real reaches), the lane splits of wide pieces (more than MAX_STATES states: blocks, bank blocks,
alternations; pass-throughs there move at most MAX_JUMP_SPACINGS across, so the zones stay surveyed),
and joins that would cross land (left out unless a line would have no join at all). The plan's search also
rules out pass-throughs that cross at a boundary (they leave water unswept; not on wide water) and joins
that leave two neighbouring survey lines more than a spacing apart there (spread_apart: the spacing is a
maximum; worked out once for every pair of states of two kinds of piece), and is never slower than the
family's best L-cover-like tour (lcover_solution) where one keeps to those rules. lower_bound()
is a time no tour of the family beats (a relaxation: each piece's best lanes and its own turns, the
joins between pieces at their cheapest lines), so bound_gap says how far the plan can be from the best.

A lane that the current makes impossible one way (V^2 < (c x t)^2 or ground speed <= 0) has an
infinite time that way: the optimum runs it the other way where it can, and the request gets a
warning naming the pass. A reach no tour can cover raises RiverCoverError.

Options (request.options): current (a currents model) or current_speed, depth, friction, gamma,
current_raster, current_points (default: the geometric model, Congaree defaults); vehicle (a
vehicle.Vehicle) or vehicle_speed, turn_rate; piece_length (m), cuts (explicit piece ends, m),
passes (force the pass counts), lane_deadheads (upstream deadheads on lane lines, not the slack lines),
max_states (per piece, default 3000), step (integration, m), beam
(default 64), max_jump (spacings a pass-through may move across on wide water, default 1; None: any).
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property, lru_cache
from itertools import combinations, count
from math import comb

import numpy as np
import shapely

from ...model.currents import current_from_options
from ...threads import Task, quick_handoffs
from ...errors import RiverCoverError
from ..lines import MIN_HOP, linestrings_of
from ..passes import strip_fraction
from ..plan import DOWN, SURVEY, TRANSIT, UP, Leg, Search
from ...progress import report
from ...model.segments import (ISLAND_MARGIN_WIDTHS, LEFT_INNER, RIGHT_INNER, Span, island_spans, meander_segments,
                               lanes_needed, off_islands, width_clusters)
from ...objectives.simulate import DUPLICATE, STEP, Ragged, dedupe, steps, travel, travel_both_ways, turn_times
from ...model.vehicle import vehicle_from_options
from ...options import OPTIMAL_BEAM as BEAM, OPTIMAL_MAX_JUMP as MAX_JUMP_SPACINGS, OPTIMAL_MAX_STATES as MAX_STATES
from .mcover import even, round_tour

PIECE_WIDTHS = 1.5  # default piece length, in median widths
PIECE_TURN_RADII = 8.0  # and at least this many turn radii: a piece boundary where lanes change costs turning
# at both ends of its joins, which on a narrow river (25 m at 8 m spacing, 37 m pieces) outweighed all the
# pieces saved (18 h 46 m against L-cover's 16 h 25 m)
ZONE_WIDTHS = 0.25  # end-zone length, in median widths (M-cover's crossing half-length)
ZONE_SHARE = 0.3  # and at most this share of its piece's length
# per piece, the lane subsets above MAX_STATES are narrowed (reported in the plan); the search passes on
# BEAM states a piece (the cheapest so far, joins below bounded); on wide water a pass-through moves at
# most MAX_JUMP_SPACINGS across (None: any). Declared with the plan options (options.py).
WIDE_LANES = 8  # pieces with more lanes than this are wide water
SLACK_SHARE = 0.5  # a slack line lies this share of the outermost lane's offset from its bank
SLACK_CLEARANCES = 1.5  # and at least this many clearances off it (the survey lanes keep one)
NOT_LANE = -1
SAFE_BLOCK = 32  # pieces whose survey water is clipped from one block's


# ---------------------------------------------------------------- pieces


@dataclass(frozen=True)
class Piece:
    index: int
    s0: float
    s1: float
    h: float  # end-zone length at each end
    cluster: int
    ks: tuple[int, ...]  # pass-count options
    lines: tuple[float, ...]  # lane fractions from the right bank over all options (and slack lines), ascending
    side: int  # inner bank of its bend (segments.LEFT_INNER / RIGHT_INNER / STRAIGHT), for labels
    slack: tuple[int, ...] = ()  # line indices of the slack-water lines near each bank (upstream deadheads)

    def lanes(self, k: int) -> list[int]:
        """Line indices of the k lanes, from the right bank."""
        return [self.lines.index(strip_fraction(j, k)) for j in range(k)]


def piece_cuts(channel, clusters, bends, options: dict, min_step: float = 0.0) -> np.ndarray:
    """Chainages cutting the reach into pieces: the cluster and bend ends, then every piece_length
    (default the longer of PIECE_WIDTHS median widths and `min_step`) between them (or the `cuts`
    option's chainages)."""
    if options.get("cuts") is not None:
        cuts = np.unique(np.r_[0.0, np.asarray(options["cuts"], float), channel.length])
        return cuts[(cuts >= 0) & (cuts <= channel.length)]
    keys = np.unique(np.r_[[c.s0 for c in clusters], [b.s0 for b in bends], channel.length])
    width_step = PIECE_WIDTHS * channel.median_width
    margin = ISLAND_MARGIN_WIDTHS * channel.median_width
    islands = island_spans(channel, margin)
    cuts = [keys[0]]
    for a, b in zip(keys[:-1], keys[1:]):
        # the turn radii make a piece no longer than half its stretch: a short bend of a small river laid
        # as one piece lost coverage (a 10 m river at 1.9 m spacing: 95.9% against 96.2% in two pieces)
        step = float(options.get("piece_length") or max(width_step, min(min_step, 0.5 * (b - a))))
        n = max(1, int(np.ceil((b - a) / step - 1e-9)))
        between = off_islands(a + (b - a) * np.arange(1, n) / n, islands, a + margin, b - margin)
        cuts.extend([*between, b])
    cuts = np.asarray(cuts)
    cuts[-1] = channel.length
    return cuts[np.r_[True, np.diff(cuts) > 1e-6]]


def pass_counts(channel, spacing: float, cluster, bend, forced=None, widths=None) -> tuple[int, ...]:
    """A piece's pass-count options: its cluster's (L-cover), that rounded up to even (LM-cover) and its bend's
    even count (M-cover) where that is no fewer than its cluster's; or the `passes` option's. Each holds the
    spacing at every station of the piece: the cluster's count holds it over the whole cluster (segments.
    width_clusters), and the bend's, over the bend (lanes_needed). On wide water (more than WIDE_LANES) the
    cluster's count only: one lane more changes little there, and every option's lanes are laid, clipped and
    routed round islands (a piece's own count above its cluster's, wide_pass_count, is no longer needed: the
    cluster's holds the spacing over the piece). `widths`: what the counts read (default the water's; a depth
    layout's lane widths)."""
    if forced:
        return tuple(sorted({int(k) for k in np.atleast_1d(forced)}))
    widths = channel.width if widths is None else widths
    if spacing >= float(widths.max()):
        return (1,)
    if cluster.k > WIDE_LANES:
        return (cluster.k,)
    sel = (channel.s >= bend.s0) & (channel.s <= bend.s1)
    k_bend = even(lanes_needed(widths[sel], spacing)) if sel.any() else even(cluster.k)
    return tuple(sorted(k for k in {cluster.k, even(cluster.k), k_bend} if k >= cluster.k))


def slack_fractions(channel, s0: float, s1: float, k: int, clearance: float) -> tuple[float, ...]:
    """The lines an upstream deadhead of a k-lane option drives near each bank, out of the current: halfway
    from the outermost lane to the bank, at least SLACK_CLEARANCES clearances off it (the bank's own water is
    the slowest: u ~ h^(2/3)); none where that is not nearer the bank than the lane by a fifth of its offset."""
    sel = (channel.s >= s0) & (channel.s <= s1)
    width = float(np.median(channel.width[sel])) if sel.any() else float(channel.at(0.5 * (s0 + s1), "width"))
    outer = 0.5 / k
    f = max(SLACK_SHARE * outer, SLACK_CLEARANCES * clearance / max(width, 1e-9))
    return () if f > 0.8 * outer else (f, 1.0 - f)


def make_pieces(channel, spacing: float, options: dict, widths=None, turn_radius: float = 0.0,
                clearance: float | None = None) -> list[Piece]:
    clusters = width_clusters(channel, spacing, min_length=options.get("min_cluster_length"), widths=widths)
    bends = meander_segments(channel, min_length=options.get("min_segment_length"))
    cuts = piece_cuts(channel, clusters, bends, options, PIECE_TURN_RADII * turn_radius)
    zone = ZONE_WIDTHS * channel.median_width
    pieces = []
    for i, (a, b) in enumerate(zip(cuts[:-1], cuts[1:])):
        mid = 0.5 * (a + b)
        cluster = next((c for c in clusters if c.s0 <= mid <= c.s1), clusters[-1])
        bend = next((c for c in bends if c.s0 <= mid <= c.s1), bends[-1])
        ks = pass_counts(channel, spacing, cluster, bend, options.get("passes"), widths)
        # only odd pass counts have a deadhead; on wide water pass-throughs move at most max_jump across, which
        # would tie a deadhead on the bank to the lanes beside it (the wide analogue: 14 min slower)
        odd = [k for k in ks if k % 2] if max(ks) <= WIDE_LANES else []
        slack = (slack_fractions(channel, float(a), float(b), max(odd), clearance)
                 if clearance is not None and odd else ())
        lines = tuple(sorted({strip_fraction(j, k) for k in ks for j in range(k)} | set(slack)))
        pieces.append(Piece(index=i, s0=float(a), s1=float(b), h=float(min(zone, ZONE_SHARE * (b - a))),
                            cluster=cluster.index, ks=ks, lines=lines, side=bend.side,
                            slack=tuple(lines.index(f) for f in slack)))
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

    def take(self, rows: np.ndarray) -> "States":
        if len(rows) == self.count:
            return self
        return States(k=self.k[rows], rounds=self.rounds[rows], up=self.up[rows], down=self.down[rows],
                      dead=self.dead[rows], narrowed=self.narrowed)


def lateral_orders(lanes: tuple[int, ...]) -> list[tuple[int, ...]]:
    """Slot orders of a side: from the right bank and from the left (one if they are the same)."""
    asc = tuple(sorted(lanes))
    return [asc] if len(asc) < 2 else [asc, asc[::-1]]


def lane_subsets(lanes: list[int], size: int, limit: int) -> list[tuple[int, ...]]:
    """All `size`-subsets of the lanes, or (past `limit`) the contiguous blocks, the blocks along both banks
    (the slow water) and the alternations."""
    if comb(len(lanes), size) <= limit:
        return list(combinations(lanes, size))
    n = len(lanes)
    blocks = [tuple(lanes[a:a + size]) for a in range(n - size + 1)]
    banks = [tuple(lanes[:a] + lanes[n - (size - a):]) for a in range(1, size)]
    alternate = [tuple(lanes[o::2][:size]) for o in (0, 1) if len(lanes[o::2]) >= size]
    return sorted(set(blocks + banks + alternate))


def subset_budget(k: int, max_states: int) -> int:
    """How many lane subsets a k-lane option may take: each comes in 4 slot orders, and with k odd in
    2 deadhead directions x k deadhead lines."""
    return max(1, max_states // (4 * (2 * k if k % 2 else 1)))


def slack_mask(piece: Piece, fractions: np.ndarray) -> np.ndarray:
    """Which of these line fractions of the piece are its slack lines."""
    return np.isin(fractions, [piece.lines[x] for x in piece.slack])


def deadhead_lines(piece: Piece, k: int, up: bool) -> list[int]:
    """The lines a deadhead of a k-lane option may drive: upstream the slack lines near the banks where the
    piece has them (the slow water: on the Jurua 30 km its deadheads' 20 km upstream took 5.5 h on lane
    lines), downstream any lane (the fast water is mid-river)."""
    return list(piece.slack) if up and piece.slack else piece.lanes(k)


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
                for line in deadhead_lines(piece, k, up=dead_dir > 0):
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
    turn_floor: list | None = None  # [i] = (bottom, top): no turn at piece i's lower / upper end is faster
    fractions: list | None = None  # [i]: piece i's line fractions (from the right bank); None on wide water, where
    # pass-throughs move at most max_jump across and the search does not look for crossings (its states are many)
    spreads: list | None = None  # [b]: the SpreadRule of boundary b (below piece b), for spread_apart



class Timer:
    """Times polylines under the request's current and vehicle, many at once."""

    def __init__(self, current, vehicle, step: float = STEP):
        self.current, self.vehicle, self.step = current, vehicle, step

    def travel(self, polylines) -> np.ndarray:
        return travel(Ragged.of(polylines), self.current, self.vehicle.speed, self.step).time

    def turning(self, polylines) -> np.ndarray:
        return turn_times(Ragged.of(polylines), self.vehicle)

    def travel_both_ways(self, polylines) -> tuple[np.ndarray, np.ndarray]:
        return travel_both_ways(Ragged.of(polylines), self.current, self.vehicle.speed, self.step)

    def travel_halves(self, polylines: np.ndarray, half: int, halves=None) -> np.ndarray:
        """travel() of (P, n, 2) polylines whose first `half` vertices repeat from row to row and whose
        others do too (a turn's two end zones, the same for every lane it turns to): each distinct half
        sampled once, every row's seconds summed in travel()'s order (the same numbers bit for bit).
        Rows where travel() would drop a near-duplicate vertex are timed by travel() itself. `halves`:
        (P,) keys of each row's first half and (P,) of its second where known (turn_halves), else by value."""
        if half < 2 or polylines.shape[1] - half < 2:
            return self.travel(polylines)
        heads, head_of = unique_rows(polylines[:, :half]) if halves is None else keyed_rows(polylines[:, :half], halves[0])
        tails, tail_of = unique_rows(polylines[:, half:]) if halves is None else keyed_rows(polylines[:, half:], halves[1])
        gap = np.hypot(*(polylines[:, half] - polylines[:, half - 1]).T)
        split = distinct_vertices(heads)[head_of] & distinct_vertices(tails)[tail_of] & ((gap == 0) | (gap >= DUPLICATE))
        out = np.empty(len(polylines))
        if (~split).any():
            out[~split] = self.travel(polylines[~split])
        if not split.any():
            return out
        rows, bridged = np.flatnonzero(split), np.flatnonzero(split & (gap > 0))  # bridged: zones that do not meet
        parts = [(heads, rows, head_of[rows]), (tails, rows, tail_of[rows])]
        if len(bridged):  # the crossing between them, after the first zone (a section's crossings repeat: the
            crossings, crossing_of = unique_rows(polylines[bridged][:, half - 1:half + 1])  # pieces on both sides)
            parts.insert(1, (crossings, bridged, crossing_of))
        seconds, blocked = np.zeros(len(polylines)), np.zeros(len(polylines), bool)
        for lines, at, of in parts:
            table, stuck = self.step_seconds(lines)
            for column in table.T:  # one sub-segment after another, as travel()'s bincount adds them
                seconds[at] += column[of]
            blocked[at] |= stuck[of]
        out[rows] = np.where(blocked[rows], np.inf, seconds[rows])
        return out

    def step_seconds(self, polylines: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(L, K) seconds of each polyline's sub-segments in order (0 past its last) and (L,) whether the
        current beats the vehicle on any of them."""
        sub, _, _ = steps(Ragged.of(polylines), self.current, self.vehicle.speed, self.step)
        start = np.searchsorted(sub.leg, np.arange(len(polylines)))
        position = np.arange(len(sub.leg)) - start[sub.leg]
        table = np.zeros((len(polylines), int(position.max()) + 1 if len(position) else 0))
        table[sub.leg, position] = np.where(np.isinf(sub.dt), 0.0, sub.dt)
        return table, np.bincount(sub.leg, weights=(~sub.ok).astype(float), minlength=len(polylines)) > 0


def unique_rows(polylines: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct (n, 2) rows of (P, n, 2) polylines and, for each row, the index of its distinct one."""
    flat = polylines.reshape(len(polylines), -1)
    rows, inverse = np.unique(flat, axis=0, return_inverse=True)
    return rows.reshape(-1, *polylines.shape[1:]), inverse.ravel()


def keyed_rows(polylines: np.ndarray, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """unique_rows of (P, n, 2) polylines whose rows are equal where their keys are (by construction)."""
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    return polylines[first], inverse.ravel()


def distinct_vertices(polylines: np.ndarray) -> np.ndarray:
    """Which (P, n, 2) polylines have no two consecutive vertices closer than the simulator's DUPLICATE."""
    return (np.hypot(*np.diff(polylines, axis=1).transpose(2, 0, 1)) >= DUPLICATE).all(axis=1)


JOIN_BATCH_POINTS = 400_000  # vertices of joins timed in one simulator call (bounds the memory)
PREFETCH_PIECES = 64  # pieces whose join polylines are laid in one go


@dataclass(frozen=True)
class JoinBlock:
    """Joins of one table of one piece (or boundary) to time: entries (x, y) of a table of `shape`."""

    table: str  # "up" | "down" | "bottom" | "top"
    shape: tuple[int, int]
    x: np.ndarray
    y: np.ndarray
    core: np.ndarray  # (P, n, 2) the joins' polylines
    before: np.ndarray  # (P, 2) the previous part's last but one point (for the turning at the join's start)
    after: np.ndarray  # (P, 2) the next part's second point
    mirror: "JoinBlock | None" = None  # a down block's up block: its joins are those rows of it reversed
    mirror_rows: np.ndarray | None = None


TRAVEL_TASK_POINTS = 100_000  # vertices of joins timed by one task (start_joins: a worker thread's share)


@dataclass(frozen=True)
class JoinGroup:
    """The joins of one vertex count of a batch of blocks, their travel on the water being timed."""

    members: list[int]  # the blocks, in order
    core: np.ndarray  # (P, n, 2)
    ext: np.ndarray  # (P, n + 2, 2): with the points before and after each
    bad: np.ndarray  # (P,) those that would cross land
    turns: np.ndarray  # (P,) those that are turns
    tasks: list  # (rows, threads.Task of their seconds)
    both: list  # (rows, Task of their seconds and of their reverses' travel): the up pass-throughs
    reversed_rows: np.ndarray  # rows of down pass-throughs that are up ones reversed (JoinBlock.mirror)
    reversed_of: np.ndarray  # the up rows they reverse
    reversed_turning: object  # Task of their turning


def start_joins(timer: Timer, geo: Geometry, blocks: list[JoinBlock]) -> list[JoinGroup]:
    """The seconds of every block's joins, first half (finish_joins the second): travel plus turning at their
    vertices and at both ends, a join that would cross land timed as the transit that replaces it. On this
    thread the shapely tests of which joins cross land; the travel of those on the water handed to the worker
    threads (numpy alone) in tasks of about TRAVEL_TASK_POINTS. A down pass-through that is an up one reversed takes its travel from the up one's current look-ups."""
    by_size: dict[int, list[int]] = {}
    for n, b in enumerate(blocks):
        by_size.setdefault(b.core.shape[1], []).append(n)
    groups = []
    for members in by_size.values():
        core = np.concatenate([blocks[n].core for n in members])
        ext = np.concatenate([np.concatenate([blocks[n].before for n in members])[:, None, :], core,
                              np.concatenate([blocks[n].after for n in members])[:, None, :]], axis=1)
        turns = np.concatenate([np.full(len(blocks[n].x), blocks[n].table in TURNS) for n in members])
        down, of = reversed_rows(blocks, members)
        again = np.zeros(len(core), bool)
        again[down] = True
        halves = turn_halves(blocks, members)
        bad = np.zeros(len(core), bool)
        plain, turned = ~again & ~turns, ~again & turns
        bad[plain] = geo.off_water(core[plain])
        bad[turned] = turns_off_water(geo, core[turned], halves[:, turned])
        bad[down] = bad[of]
        size, tasks, both = max(1, TRAVEL_TASK_POINTS // core.shape[1]), [], []
        for turn, out in ((True, tasks), (False, both)):
            rows = np.flatnonzero(~bad & (turns == turn) & ~again)
            for a in range(0, len(rows), size):
                at = rows[a:a + size]
                out.append((at, Task(turns_on_water, timer, core[at], ext[at], halves[:, at]) if turn else
                            Task(passes_on_water, timer, core[at], ext[at])))
        groups.append(JoinGroup(members, core, ext, bad, turns, tasks, both, down, of,
                                Task(timer.turning, ext[down]) if len(down) else None))
    return groups


def reversed_rows(blocks: list[JoinBlock], members: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """The rows of a group (its member blocks end to end) that reverse an up pass-through of the same group,
    and the rows of those up ones."""
    start = dict(zip((id(blocks[n]) for n in members), np.cumsum([0] + [len(blocks[n].x) for n in members[:-1]])))
    down, of = [], []
    for n in members:
        b = blocks[n]
        if b.mirror is not None and id(b.mirror) in start:
            down.append(start[id(b)] + np.arange(len(b.x)))
            of.append(start[id(b.mirror)] + b.mirror_rows)
    if not down:
        return np.empty(0, np.int64), np.empty(0, np.int64)
    return np.concatenate(down), np.concatenate(of)


def turns_on_water(timer: Timer, core: np.ndarray, ext: np.ndarray, halves: np.ndarray) -> np.ndarray:
    """Seconds of turns that stay on the water: travel plus turning (each row on its own; a turn's two end
    zones, the same for every lane it turns to, sampled once: `halves`, turn_halves)."""
    return timer.travel_halves(core, core.shape[1] // 2, halves) + timer.turning(ext)


def turn_halves(blocks: list[JoinBlock], members: list[int]) -> np.ndarray:
    """(2, P) keys of the end zones of a group's turns (-1 for other rows): a turn block's rows with the
    same x drive the same first zone, those with the same y the same second (Geometry.turn_at_bottom /
    turn_at_top lay each zone once a line)."""
    lines = 1 + max((int(max(blocks[n].x.max(initial=0), blocks[n].y.max(initial=0))) for n in members), default=0)
    keys = [np.full((2, len(blocks[n].x)), -1, np.int64) if blocks[n].table not in TURNS else
            np.stack([blocks[n].x, blocks[n].y]).astype(np.int64) + at * lines for at, n in enumerate(members)]
    return np.concatenate(keys, axis=1)


def turns_off_water(geo: Geometry, core: np.ndarray, halves: np.ndarray) -> np.ndarray:
    """Geometry.off_water of turns, zone by zone: each distinct end zone (halves: turn_halves) and each
    crossing of the section tested once (a polyline is on the water where all its segments are)."""
    if not len(core):
        return np.zeros(0, bool)
    half = core.shape[1] // 2
    heads, head_of = keyed_rows(core[:, :half], halves[0])
    tails, tail_of = keyed_rows(core[:, half:], halves[1])
    return geo.off_water(heads)[head_of] | geo.off_water(core[:, half - 1:half + 1]) | geo.off_water(tails)[tail_of]


def passes_on_water(timer: Timer, core: np.ndarray, ext: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Seconds of pass-throughs that stay on the water (travel plus turning), and the travel of each driven
    the other way."""
    forward, backward = timer.travel_both_ways(core)
    return forward + timer.turning(ext), backward


def finish_joins(timer: Timer, geo: Geometry, blocks: list[JoinBlock], groups: list[JoinGroup]) -> list[np.ndarray]:
    """start_joins' second half: the seconds of its tasks (those not yet started run here, the last
    first), joins across land left out or routed round it (shapely: on this thread)."""
    for _, task in reversed([t for g in groups for t in g.tasks + g.both]):
        task.result()
    seconds = [np.empty(len(b.x)) for b in blocks]
    for g in groups:
        out, back = np.empty(len(g.core)), np.full(len(g.core), np.inf)
        for rows, task in g.tasks:
            out[rows] = task.result()
        for rows, task in g.both:
            out[rows], back[rows] = task.result()
        if len(g.reversed_rows):
            out[g.reversed_rows] = back[g.reversed_of] + g.reversed_turning.result()
        if g.bad.any() and not geo.route_joins:  # left out of the search (prepare() retries with them)
            out[g.bad] = np.inf
        elif g.bad.any():
            out[g.bad] = routed_seconds(timer, geo, g.core[g.bad], g.ext[g.bad], g.turns[g.bad], grid=geo.route_joins is True)
        for n, part in zip(g.members, np.split(out, np.cumsum([len(blocks[n].x) for n in g.members])[:-1])):
            seconds[n] = part
    for n, b in enumerate(blocks):
        rows = np.empty(0, np.int64) if geo.route_joins is True else stranded(b, seconds[n], b.table in ("top", "bottom"))
        rows = rows[geo.off_water(b.core[rows])] if len(rows) else rows  # not those the current blocks
        if len(rows):
            seconds[n] = route_joins(timer, geo, b, rows, seconds[n])
    return seconds


def routed_seconds(timer: Timer, geo: Geometry, core, ext, turns, grid: bool) -> np.ndarray:
    """Seconds of joins across land driven as what replaces them (Geometry.replacement; without `grid`,
    those that need a grid path are infinite). ext: each join with the points before and after it."""
    parts = [geo.replacement(c, turn, grid) for c, turn in zip(core, turns)]
    ok = np.array([p is not None for p in parts], bool)
    out = np.full(len(core), np.inf)
    if ok.any():
        kept = [joined(p) for p in parts if p is not None]
        out[ok] = timer.travel(kept) + timer.turning([np.vstack([e[0], c, e[-1]]) for c, e in zip(kept, ext[ok])])
    return out


ISLANDS_ONLY = "islands"  # Geometry.route_joins: time joins across land round islands only (no grid paths)
LAND_JOINS = {False: "left out", ISLANDS_ONLY: "as transits round the islands (grid paths only for lines with no "
              "other join)", True: "as transits on the water (grid paths)"}
STRANDED_ROUTES = 2  # joins across land routed for a line that has no other: its shortest ones
ROUTED_TURNS = 2000  # a narrowed piece's turns across land are all routed when it makes no more turns


def stranded(block: JoinBlock, seconds: np.ndarray, turns: bool = False) -> np.ndarray:
    """Joins to route round land: for each line of the block that can join no line on the other side
    without crossing land, its STRANDED_ROUTES shortest joins (end to end); of narrowed turns (only
    those the states make), all."""
    finite = np.isfinite(seconds)
    if finite.all():  # no join crosses land (most blocks)
        return np.empty(0, np.int64)
    if turns and len(block.x) < block.shape[0] * block.shape[1] and len(block.x) <= ROUTED_TURNS:
        return np.flatnonzero(~finite)
    span = np.hypot(*(block.core[:, -1] - block.core[:, 0]).T)
    picked = []
    for ends in (block.x, block.y):
        for v in np.unique(ends):
            rows = np.flatnonzero(ends == v)
            if not finite[rows].any():
                picked.extend(rows[np.argsort(span[rows])[:STRANDED_ROUTES]])
    return np.unique(np.asarray(picked, np.int64))


def route_joins(timer: Timer, geo: Geometry, block: JoinBlock, rows: np.ndarray, seconds: np.ndarray) -> np.ndarray:
    """These joins of the block timed as the transits round the land they cross (the others as they were)."""
    ext = np.concatenate([block.before[rows][:, None], block.core[rows], block.after[rows][:, None]], axis=1)
    out = seconds.copy()
    out[rows] = routed_seconds(timer, geo, block.core[rows], ext, [block.table in TURNS] * len(rows), grid=True)
    return out


TURNS = ("top", "bottom")


def turn_pairs(piece: Piece) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) line pairs a turn within the piece can join: lanes of one pass count (a state has one), and
    for odd counts their upstream deadhead's lines."""
    return _turn_pairs(piece.ks, piece.lines, piece.slack)


@lru_cache(maxsize=256)
def _turn_pairs(ks: tuple, lines: tuple, slack: tuple) -> tuple[np.ndarray, np.ndarray]:
    """turn_pairs of every piece with these pass counts, lines and slack lines (a reach has a few kinds;
    the arrays are shared, never written)."""
    piece = Piece(index=0, s0=0.0, s1=0.0, h=0.0, cluster=0, ks=ks, lines=lines, side=0, slack=slack)
    pairs = set()
    for k in ks:
        lanes = set(piece.lanes(k)) | (set(deadhead_lines(piece, k, up=True)) if k % 2 else set())
        pairs |= {(x, y) for x in lanes for y in lanes}
    pairs = sorted(pairs)
    return _frozen(np.array([x for x, _ in pairs])), _frozen(np.array([y for _, y in pairs]))


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


@lru_cache(maxsize=256)
def _all_pairs(a: int, b: int) -> tuple[np.ndarray, np.ndarray]:
    X, Y = np.meshgrid(np.arange(a), np.arange(b), indexing="ij")
    return _frozen(X.ravel()), _frozen(Y.ravel())


def crossing_pairs(f_from: np.ndarray, f_to: np.ndarray, width: float, max_jump: float | None):
    """(x, y) lines a pass-through can join: those at most max_jump metres apart across the river (a
    longer diagonal through the end zones leaves their corners unsurveyed), or all of them."""
    x, y = _all_pairs(len(f_from), len(f_to))
    if max_jump is None:
        return x, y
    near = np.abs(f_from[x] - f_to[y]) * width <= max_jump + 1e-9
    return x[near], y[near]


def off_slack(x: np.ndarray, y: np.ndarray, slack_x, slack_y) -> tuple[np.ndarray, np.ndarray]:
    """The pairs (x, y) with neither end on a slack line."""
    if not len(slack_x) and not len(slack_y):
        return x, y
    on_x, on_y = np.zeros(int(x.max(initial=0)) + 1, bool), np.zeros(int(y.max(initial=0)) + 1, bool)
    on_x[[s for s in slack_x if s < len(on_x)]] = True
    on_y[[s for s in slack_y if s < len(on_y)]] = True
    keep = ~on_x[x] & ~on_y[y]
    return x[keep], y[keep]


def used_turns(st: States, at_top: bool) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) line pairs the states turn between: up[r] to down[r] at a piece's upper end, down[r] to
    up[r - 1] at its lower end."""
    if at_top:
        x, y = st.up, st.down
    else:
        x, y = st.down[:, 1:], st.up[:, :-1]
    x, y = x.ravel(), y.ravel()
    both = (x >= 0) & (y >= 0)
    x, y = x[both].astype(np.int64), y[both].astype(np.int64)
    if not len(x):
        return x, y
    lines = int(max(x.max(), y.max())) + 1
    used = np.zeros(lines * lines, dtype=bool)  # a flag per pair: unique(axis=0)'s sort took minutes of rows
    used[x * lines + y] = True
    pairs = np.flatnonzero(used)  # ascending: (x, y) in the lexicographic order unique(axis=0) gives
    return pairs // lines, pairs % lines


def join_blocks(geo: Geometry, ends: "LaneEnds", i: int, st: States | None = None) -> list[JoinBlock]:
    """The joins at piece i (turns at both its ends: those its states `st` make, or between any two lanes
    of one pass count) and at the boundary below it (pass-throughs)."""
    p = geo.pieces[i]
    f = np.asarray(p.lines)
    n = len(f)
    x, y = turn_pairs(p) if st is None or not st.narrowed else used_turns(st, at_top=False)
    blocks = [JoinBlock("bottom", (n, n), x, y, geo.turn_at_bottom(p, f[x], f[y]), ends.last(i, x, False),
                        ends.second(i, y, True))]
    x, y = turn_pairs(p) if st is None or not st.narrowed else used_turns(st, at_top=True)
    blocks.append(JoinBlock("top", (n, n), x, y, geo.turn_at_top(p, f[x], f[y]), ends.last(i, x, True),
                            ends.second(i, y, False)))
    if i + 1 < len(geo.pieces):
        fq = np.asarray(geo.pieces[i + 1].lines)
        width = float(geo.request.channel.at(p.s1, "width"))
        wide = max(*p.ks, *geo.pieces[i + 1].ks) > WIDE_LANES
        jump = geo.max_jump if wide else None
        x, y = crossing_pairs(fq, f, width, jump)  # up: from the piece below's lane x to this one's lane y
        up = JoinBlock("up", (len(fq), n), x, y, geo.across(i, fq[x], f[y], up=True), ends.last(i + 1, x, True),
                       ends.second(i, y, True))
        x, y = crossing_pairs(f, fq, width, jump)  # down: from this piece's lane x to the one below's lane y
        x, y = off_slack(x, y, p.slack, geo.pieces[i + 1].slack)  # no deadhead drives a slack line down
        row = np.full((len(fq), n), -1, np.int64)
        row[up.x, up.y] = np.arange(len(up.x))
        rows = row[y, x]  # the up join from y to x is the down one from x to y, reversed: laid and sampled once
        blocks += [up, JoinBlock("down", (n, len(fq)), x, y, up.core[rows][:, ::-1], ends.last(i, x, False),
                                 ends.second(i + 1, y, False), mirror=up, mirror_rows=rows)]
    return blocks


@dataclass(frozen=True)
class LaneEnds:
    """The points next to the ends of every lane middle, for the turning where a join meets it."""

    paths: dict  # (piece, line, up?) -> the middle's polyline in driving order
    _points: dict = field(default_factory=dict, repr=False, compare=False)  # (piece, up?, vertex) -> (lines, 2)

    def second(self, i: int, lines, up: bool) -> np.ndarray:
        return self.points(i, up, 1)[np.asarray(lines, np.int64)]

    def last(self, i: int, lines, up: bool) -> np.ndarray:
        return self.points(i, up, -2)[np.asarray(lines, np.int64)]

    def points(self, i: int, up: bool, vertex: int) -> np.ndarray:
        """That vertex of every lane middle of piece i, by line (gathered once: every join of the piece asks)."""
        key = (i, up, vertex)
        if key not in self._points:
            lines = next(x for x in count() if (i, x, up) not in self.paths)
            self._points[key] = np.array([self.paths[(i, x, up)][vertex] for x in range(lines)])
        return self._points[key]


def middle_tables(geo: Geometry, timer: Timer) -> tuple[list[np.ndarray], LaneEnds]:
    """middle[i][line, up?]: seconds of every lane middle both ways (its legs' travel and its turning)."""
    keys, tasks, ends = start_middles(geo, timer)
    return finish_middles(geo.pieces, keys, tasks), ends


def start_middles(geo: Geometry, timer: Timer) -> tuple[list[tuple], list, LaneEnds]:
    """The lane middles laid (on this thread) and their timing handed to the worker threads, in tasks of
    about TRAVEL_TASK_POINTS vertices: (piece, line, up?) keys, the tasks of their seconds, the lane ends."""
    pieces = geo.pieces
    geo.lay_middles([p for p in pieces if (p.index, 0) not in geo._middles])  # laid once, if timed again
    lanes = [(i, line) for i, p in enumerate(pieces) for line in range(len(p.lines))]
    keys = [(i, line, up) for i, line in lanes for up in (False, True)]
    paths = {}
    for i, line in lanes:  # up is down reversed
        paths[(i, line, False)] = geo.middle_path(pieces[i], line, False)
        paths[(i, line, True)] = paths[(i, line, False)][::-1]
    legs = [[c for _, c in geo.middle(pieces[i], line)] for i, line in lanes]  # driven down the river
    points = np.cumsum([len(paths[(i, line, False)]) for i, line in lanes], dtype=np.int64)
    cuts = np.searchsorted(points, np.arange(TRAVEL_TASK_POINTS, points[-1] if len(lanes) else 0, TRAVEL_TASK_POINTS))
    bounds = np.unique(np.r_[0, cuts, len(lanes)].astype(np.int64))
    tasks = [Task(middle_seconds, timer, legs[a:b], [paths[key] for key in keys[2 * a:2 * b]])
             for a, b in zip(bounds[:-1], bounds[1:])]
    return keys, tasks, LaneEnds(paths)


def middle_seconds(timer: Timer, legs: list[list[np.ndarray]], paths: list[np.ndarray]) -> np.ndarray:
    """Seconds of lane middles driven as these legs (travel, down the river) along these paths (turning), and
    driven up the same legs reversed: down and up of each middle in turn (the travel both ways from one
    look-up of the current, travel_both_ways)."""
    owner = np.repeat(np.arange(len(legs)), [len(cs) for cs in legs])
    down, up = timer.travel_both_ways([c for cs in legs for c in cs])
    turning = timer.turning(paths)
    out = np.empty(2 * len(legs))
    out[0::2] = np.bincount(owner, weights=down, minlength=len(legs)) + turning[0::2]
    out[1::2] = np.bincount(owner[::-1], weights=up[::-1], minlength=len(legs)) + turning[1::2]  # up: the last leg first
    return out


def finish_middles(pieces: list[Piece], keys: list[tuple], tasks: list) -> list[np.ndarray]:
    """middle_tables from start_middles' tasks (those not yet started run here, the last first)."""
    cost = np.concatenate([t.result() for t in reversed(tasks)][::-1]) if tasks else np.zeros(0)
    middle = [np.zeros((len(p.lines), 2)) for p in pieces]
    for (i, line, up), c in zip(keys, cost):
        middle[i][line, int(up)] = c
    return middle


def launch_tables(geo: Geometry, timer: Timer, ends: LaneEnds) -> tuple[np.ndarray, np.ndarray]:
    """Seconds from the launch to each up lane of the last piece, and from each of its down lanes back."""
    m, last = len(geo.pieces), geo.pieces[-1]
    lines = range(len(last.lines))
    out = [geo.launch_out(last.lines[y]) for y in lines]
    back = [geo.launch_in(last.lines[x]) for x in lines]
    launch_out = np.array([timer.travel([c for _, c in legs]).sum()
                           + timer.turning([np.vstack([joined(legs), ends.second(m - 1, [y], True)])])[0]
                           for y, legs in zip(lines, out)])
    launch_in = np.array([timer.travel([c for _, c in legs]).sum()
                          + timer.turning([np.vstack([ends.last(m - 1, [x], False), joined(legs)])])[0]
                          for x, legs in zip(lines, back)])
    return launch_out, launch_in


def build_tables(geo: Geometry, timer: Timer, progress=None, states: list[States] | None = None) -> Tables:
    """Every part's seconds; the joins in batches of about JOIN_BATCH_POINTS vertices (timed on the worker
    threads while this one lays the next: quick_handoffs)."""
    with quick_handoffs():
        return _build_tables(geo, timer, progress, states)


def _build_tables(geo: Geometry, timer: Timer, progress=None, states: list[States] | None = None) -> Tables:
    m = len(geo.pieces)
    keys, middle_tasks, ends = start_middles(geo, timer)  # timed on the worker threads while the joins are laid
    report(progress, 0.35, "timing the lanes")
    tables = {"up": [None] * (m - 1), "down": [None] * (m - 1), "bottom": [None] * m, "top": [None] * m}
    batch: list[tuple[int, JoinBlock]] = []
    timing: list = []  # the batch before, timed on the worker threads while this one is laid
    vertices = 0  # of the batch's joins

    def flush():
        if timing:
            done, groups = timing.pop()
            for (i, b), seconds in zip(done, finish_joins(timer, geo, [b for _, b in done], groups)):
                table = np.full(b.shape, np.inf)
                table[b.x, b.y] = seconds
                tables[b.table][i] = table
                geo.joins[(b.table, i)] = (b.x, b.y, b.core)  # the plan's joins: the polylines timed
        if batch:
            timing.append((list(batch), start_joins(timer, geo, [b for _, b in batch])))
        batch.clear()

    for i in range(m):
        if i % PREFETCH_PIECES == 0:
            ahead = range(i, min(m, i + PREFETCH_PIECES))
            geo.prefetch_joins(lambda: [join_blocks(geo, ends, j, None if states is None else states[j]) for j in ahead])
        blocks = join_blocks(geo, ends, i, None if states is None else states[i])
        batch += [(i, b) for b in blocks]
        vertices += sum(b.core.shape[0] * b.core.shape[1] for b in blocks)
        if vertices >= JOIN_BATCH_POINTS:
            flush()
            vertices = 0
        report(progress, 0.35 + 0.4 * (i + 1) / m, "timing the joins")
    flush()
    flush()
    middle = finish_middles(geo.pieces, keys, middle_tasks)
    launch_out, launch_in = launch_tables(geo, timer, ends)
    return Tables(middle=middle, launch_out=launch_out, launch_in=launch_in, turn_floor=turn_floors(geo, timer, states),
                  fractions=[None if max(p.ks) > WIDE_LANES else np.asarray(p.lines) for p in geo.pieces],
                  spreads=spread_rules(geo),
                  **tables)


def spread_rules(geo: Geometry) -> list:
    """The SpreadRule of every boundary of the pieces."""
    ch, pieces = geo.request.channel, geo.pieces
    lane_width = np.interp([p.s1 for p in pieces[:-1]], ch.s, geo.g.lane_width)
    return [spread_rule(ch, geo.request.spacing, float(w), a, b) for w, a, b in zip(lane_width, pieces[:-1], pieces[1:])]


ZONE_FLOOR_SHARE = 0.999  # a turn's zones timed apart: a hair below their share of the whole turn's time


def turn_floors(geo: Geometry, timer: Timer, states: list[States] | None) -> list[tuple[float, float]]:
    """Per piece, the least time of any turn at its lower and its upper end (for the bound of pieces whose
    turns are not all timed): a turn drives one lane's end zone to the section and another's back, so it
    takes at least the fastest zone each way (0 where a zone crosses land: its turn is a transit then)."""
    floors = []
    for i, p in enumerate(geo.pieces):
        if states is None or not states[i].narrowed:
            floors.append((0.0, 0.0))
            continue
        f = np.asarray(p.lines)
        zones = [geo.sf_lines(p.s1 - p.h, f, p.s1, f), geo.sf_lines(p.s1, f, p.s1 - p.h, f),  # bottom: down, up
                 geo.sf_lines(p.s0 + p.h, f, p.s0, f), geo.sf_lines(p.s0, f, p.s0 + p.h, f)]  # top: up, down
        least = [float(np.where(geo.off_water(z), 0.0, timer.travel(z)).min()) for z in zones]
        floors.append((ZONE_FLOOR_SHARE * (least[0] + least[1]), ZONE_FLOOR_SHARE * (least[2] + least[3])))
    return floors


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


def edge_costs(A: States, B: States, up: np.ndarray, down: np.ndarray, bottom_a: np.ndarray, top_b: np.ndarray,
               all_through: bool = False, fractions=None, crossings: "CrossingMasks | None" = None,
               rows: np.ndarray | None = None):
    """(S_A, S_B) least join seconds between the states of piece A and of piece B below it, and the
    best p. With p rounds passing the boundary:
      rounds r < p - 1:   B.up[r] -> A.up[r]  and  A.down[r] -> B.down[r]
      round p - 1:        B.up[p-1] -> A.up[R_A - 1] (into A's deepest loop), A.down[p-1] -> B.down[p-1]
      A's loops ending here (r = p .. R_A - 1):   A.down[r] -> A.up[r - 1], a turn at A's lower end
      B's loops starting here (r = p .. R_B - 1): B.up[r] -> B.down[r], a turn at B's upper end
    With `all_through`, only p = min(R_A, R_B) (every round that can passes the boundary). With
    `fractions` (A's and B's line fractions), no two pass-throughs may cross (crossed): looked up in
    `crossings` (of the states A was taken from, at their `rows`) where given.
    """
    if fractions is not None and crossings is None:
        crossings, rows = CrossingMasks(A, B, fractions), np.arange(A.count)
    apart = None if crossings is None or crossings.spread is None else crossings.apart
    best = np.full((A.count, B.count), np.inf)
    best_p = np.zeros((A.count, B.count), np.int64)
    up_t = np.ascontiguousarray(up.T)  # up_t[A's line, B's line]: the gathers below take rows, then columns
    for ra in np.unique(A.rounds):
        ia = np.flatnonzero(A.rounds == ra)
        ua, da = A.up[ia], A.down[ia]
        # A's turns at its lower end for rounds r..R_A-1, as suffix sums over r
        turn_a = np.zeros((ra + 1, len(ia)))
        for r in range(ra - 1, 0, -1):
            turn_a[r] = turn_a[r + 1] + bottom_a[da[:, r], ua[:, r - 1]]
        for rb in np.unique(B.rounds):
            ib = np.flatnonzero(B.rounds == rb)
            crossing = None if crossings is None else (lambda p: crossings.mask(ra, rb, p, rows[ia], ib, apart))
            block, block_p = round_block(ua, da, B.up[ib], B.down[ib], up_t, down, turn_a, top_b, ra, rb,
                                         all_through, crossing)
            at = tuple(slice(i[0], i[-1] + 1) if i[-1] - i[0] + 1 == len(i) else i for i in (ia, ib))  # runs of states
            at = at if all(isinstance(a, slice) for a in at) else np.ix_(ia, ib)
            best[at], best_p[at] = block, block_p
    return best, best_p


def round_block(ua, da, ub, db, up_t, down, turn_a, top_b, ra: int, rb: int, all_through: bool, crossing):
    """edge_costs of A's states of ra rounds (lanes ua, da) against B's of rb rounds (ub, db): the least
    join seconds over p and the p, summed in the same order for every p (the same numbers bit for bit).
    crossing(p): where two of the pass-throughs of p rounds cross (CrossingMasks.mask), or None."""
    turn_b = np.zeros((rb + 1, len(ub)))
    for r in range(rb - 1, -1, -1):
        turn_b[r] = turn_b[r + 1] + top_b[ub[:, r], db[:, r]]
    passed = np.zeros((len(ua), len(ub)))  # rounds 0 .. p-2 passing straight through
    block = np.full((len(ua), len(ub)), np.inf)
    block_p = np.zeros((len(ua), len(ub)), np.int64)
    deepest = up_t[ua[:, ra - 1]]  # (A's states, B's lines): B's lane up into A's deepest loop
    last_p = min(ra, rb)
    for p in range(1, last_p + 1):
        through_down = down[da[:, p - 1]][:, db[:, p - 1]]
        if not all_through or p == last_p:
            c = np.take(deepest, ub[:, p - 1], axis=1)
            c += through_down
            np.add(passed, c, out=c)  # passed + (up + down), as one sum would
            c += turn_a[p][:, None]
            c += turn_b[p][None, :]
            if crossing is not None:
                np.copyto(c, np.inf, where=crossing(p))
            better = c < block
            np.copyto(block, c, where=better)
            np.copyto(block_p, p, where=better)
        if p < last_p:
            step = up_t[ua[:, p - 1]][:, ub[:, p - 1]]
            step += through_down
            passed += step
    return block, block_p


class CrossingMasks:
    """crossed() of the pass-throughs of every pair of states of two kinds of piece (their States and line
    fractions), for each p: the same at every boundary between pieces of these kinds (most of a long reach's),
    so each of A's states is worked out once, against all of B's, when the search first keeps it. With
    `spread` (a SpreadRule: the boundaries' steep moves), also how far apart each pair's survey lines lie at
    the boundary (spread_apart), which a boundary's mask compares with its own SpreadRule.apart."""

    def __init__(self, A: States, B: States, fractions, spread: "SpreadRule | None" = None, canon: dict | None = None):
        self.A, self.B, self.fractions, self.spread = A, B, fractions, spread
        self.apart = None if spread is None else spread.apart  # the boundary the search is at (solve sets it)
        self._entries: dict = {}
        self._canon = {} if canon is None else canon  # canonical()'s sides, shared by the masks of these States
        self._shares: dict = {}

    def mask(self, ra: int, rb: int, p: int, a_rows: np.ndarray, b_rows: np.ndarray,
             apart: float | None = None) -> np.ndarray:
        """(len(a_rows), len(b_rows)) where two pass-throughs cross, p rounds through: A's states a_rows (of ra
        rounds), B's b_rows (of rb); with `apart` (a share of the width, with `spread`), or where two survey
        lines lie more than that apart."""
        key = (ra, rb, p)
        if key not in self._entries:
            a_all, b_all = np.flatnonzero(self.A.rounds == ra), np.flatnonzero(self.B.rounds == rb)
            a_at, b_at = np.full(self.A.count, -1), np.full(self.B.count, -1)
            a_at[a_all], b_at[b_all] = np.arange(len(a_all)), np.arange(len(b_all))
            self._entries[key] = (a_all, a_at, b_all, b_at, np.zeros((len(a_all), len(b_all)), bool),
                                  np.zeros((len(a_all), len(b_all))), np.zeros(len(a_all), bool))
        a_all, a_at, b_all, b_at, crossing, spread, done = self._entries[key]
        at = a_at[a_rows]
        todo = ~done[at]
        if todo.any():
            new = np.unique(at[todo])
            crossing[new], spread[new] = self.worked_out(a_all[new], b_all, ra, p)
            done[new] = True
        whole = len(b_rows) == len(b_all)  # all of B's states of rb rounds, in order (edge_costs)
        rows = at if whole else np.ix_(at, b_at[b_rows])
        if apart is None or self.spread is None:
            return crossing[rows]
        return crossing[rows] | (spread[rows] > apart + 1e-9)

    def worked_out(self, a_rows: np.ndarray, b_rows: np.ndarray, ra: int, p: int) -> tuple[np.ndarray, np.ndarray]:
        """crossed() of the joins (rounds r < p - 1 up, round p - 1 up into A's deepest loop, r < p down) and, with
        `spread`, the share of the width that the pair's survey lines leave at most between two neighbours at
        the boundary beyond a lane of the fewer-lane state (spread_apart; 0 where they do not, and where the
        joins cross)."""
        A, B = self.A, self.B
        ua, da, ub, db = A.up[a_rows], A.down[a_rows], B.up[b_rows], B.down[b_rows]
        above = np.column_stack([ua[:, :p - 1], ua[:, ra - 1], da[:, :p]])
        below = np.column_stack([ub[:, :p - 1], ub[:, p - 1], db[:, :p]])
        out = crossed(*self.fractions, *survey_joins(above, below, A.dead[a_rows], B.dead[b_rows], p, ra))
        spread = np.zeros(out.shape)
        if self.spread is None:
            return out, spread
        rb = int(B.rounds[b_rows[0]]) if len(b_rows) else p
        r, c = np.nonzero(~out)  # only the pairs whose joins do not cross (most of those that move across do)
        kinds = A.dead[a_rows][r] * 3 + B.dead[b_rows][c]
        for kind in np.unique(kinds):  # by the kinds of deadhead either side, which fix the joins they may end
            here = kinds == kind
            rr, cc = r[here], c[here]
            sides, table = self.canonical(ra, rb, p, *divmod(int(kind) + 4, 3))
            x, y = sides[0][-1][a_rows[rr]], sides[1][-1][b_rows[cc]]
            todo = np.isnan(table[x, y])
            if todo.any():
                pair = np.unique(x[todo] * table.shape[1] + y[todo])
                pa, pb = pair // table.shape[1], pair % table.shape[1]
                (ea, dha, ta, ka, _), (eb, dhb, tb, kb, _) = sides
                for lo in range(0, len(pair), SPREAD_PAIRS):
                    s, t = pa[lo:lo + SPREAD_PAIRS], pb[lo:lo + SPREAD_PAIRS]
                    table[s, t] = spread_apart(self.fractions, self.spread.steep, ea[s], eb[t],
                                               dha[s], dhb[t], ta[s], tb[t], ka[s], kb[t], int(A.k.min()), int(B.k.min()))
            spread[rr, cc] = table[x, y]
        return out, spread

    def canonical(self, ra: int, rb: int, p: int, kind_a: int, kind_b: int):
        """For the pairs of states whose deadheads are of kinds kind_a, kind_b (States.dead + 1: 0 down, 1 none,
        2 up), p rounds through: each side's states with their join ends in order but for the joins a deadhead may
        end (the others do not cross, so their ends meet in order), their deadhead ends, turning lanes (in order)
        and pass count, each distinct one once, and which one each state is (-1: none); and the shares of every
        two of them worked out so far (NaN: not yet). The many states that differ only in the order of their
        slots are worked out once, for every boundary between pieces of these kinds."""
        key = (ra, rb, p, kind_a, kind_b)
        if key in self._shares:
            return self._shares[key]
        sides = self._canon.get((id(self.A), id(self.B)) + key)
        if sides is None:
            sides = self._canon[(id(self.A), id(self.B)) + key] = self.sides(ra, rb, p, kind_a, kind_b)
        self._shares[key] = (sides, np.full((len(sides[0][0]), len(sides[1][0])), np.nan))
        return self._shares[key]

    def sides(self, ra: int, rb: int, p: int, kind_a: int, kind_b: int) -> list[tuple]:
        """canonical()'s sides: (join ends, their deadhead flags, turning lanes, pass count, each state's one)."""
        dead_a, dead_b = kind_a - 1, kind_b - 1
        kept = np.ones(2 * p, bool)  # the joins a deadhead may end: A's or B's up slot 0, their down slot 0
        if (dead_a > 0 and (p >= 2 or ra == 1)) or dead_b > 0:
            kept[0] = False
        if dead_a < 0 or dead_b < 0:
            kept[p] = False
        sides = []
        for S, rounds, own in ((self.A, ra, True), (self.B, rb, False)):
            rows = np.flatnonzero(S.rounds == rounds)
            up, down = S.up[rows], S.down[rows]
            if own:  # A: up slots 0 .. p-2 and the deepest, down slots 0 .. p-1; its others turn
                ends = np.column_stack([up[:, :p - 1], up[:, ra - 1], down[:, :p]])
                turning = np.column_stack([up[:, p - 1:ra - 1], down[:, p:ra]])
                if p == 1 and ra >= 2:
                    turning[S.dead[rows] > 0, 0] = NOT_LANE
                surveyed = survey_joins(ends, np.zeros((0, 2 * p), np.int64), S.dead[rows], np.zeros(0), p, ra)[0]
            else:
                ends = np.column_stack([up[:, :p - 1], up[:, p - 1], down[:, :p]])
                turning = np.column_stack([up[:, p:rounds], down[:, p:rounds]])
                surveyed = survey_joins(np.zeros((0, 2 * p), np.int64), ends, np.zeros(0), S.dead[rows], p, ra)[1]
            dead = (surveyed == NOT_LANE) & (ends != NOT_LANE)
            dead = dead.astype(np.int64) + (dead & np.isin(ends, self.spread.slack[0 if own else 1]))  # 2: on a slack line
            turning = np.sort(turning, axis=1)
            placed = np.column_stack([np.sort(ends[:, kept], axis=1), ends[:, ~kept]])
            flags = np.column_stack([dead[:, kept], dead[:, ~kept]])
            _, first, which = np.unique(row_keys(np.column_stack([placed, flags, turning, S.k[rows]])),
                                        return_index=True, return_inverse=True)
            at = np.full(S.count, -1)
            at[rows] = which
            sides.append((placed[first], flags[first], turning[first], S.k[rows][first], at))
        return sides


def row_keys(rows: np.ndarray) -> np.ndarray:
    """(N,) one integer per row of small integers (N, m), the same for equal rows only: each row's values read
    as the digits of a number in the base of their range (np.unique of rows, axis=0, sorts records: slow)."""
    rows = np.asarray(rows, np.int64)
    lo = rows.min() if rows.size else 0
    base = int(rows.max() - lo + 1) if rows.size else 1
    if rows.shape[1] * np.log2(max(base, 2)) > 62:  # too many digits for one word: the records after all
        return np.unique(rows, axis=0, return_inverse=True)[1].ravel()
    return (rows - lo) @ (base ** np.arange(rows.shape[1], dtype=np.int64))


def survey_joins(above: np.ndarray, below: np.ndarray, dead_a: np.ndarray, dead_b: np.ndarray, p: int, ra: int):
    """edge_costs' pass-through ends (above per row, below per column; p rounds through, A's rows of ra rounds)
    with those of the deadheads (States.dead: up or down slot 0 of an odd pass count) made NOT_LANE, so that
    crossed leaves their joins out. A deadhead surveys nothing (it doubles a survey lane's line, or runs a
    slack line by a bank): the survey lanes' joins, which crossed keeps apart, sweep the end zones without
    it, and its diagonal across them (an L-cover-like return to the far bank) leaves nothing unswept. Measured: 706 s of the 774 s the
    crossing rule cost on the Jurua 30 km (51 of 55 s on the Congaree, 174 of 233 s on the Tarauaca)."""
    above, below = above.copy(), below.copy()
    up0 = 0 if p >= 2 else (0 if ra == 1 else None)  # A's up slot 0 is a join only if it passes or is the deepest
    if up0 is not None:
        above[dead_a > 0, up0] = NOT_LANE
    above[dead_a < 0, p] = NOT_LANE  # the down joins follow the p up joins
    below[dead_b > 0, 0] = NOT_LANE
    below[dead_b < 0, p] = NOT_LANE
    return above, below


def crossed(fa: np.ndarray, fb: np.ndarray, above: np.ndarray, below: np.ndarray) -> np.ndarray:
    """(rows, cols) whether two of the joins cross, for every pair of states: join j runs from A's line
    above[:, j] (per row) to B's line below[:, j] (per column), fractions fa and fb; a NOT_LANE end leaves
    its join out. Two joins that swap sides between their ends cross in an X in the end zones, and the
    triangles between the X and the lanes beside it go unswept (Congaree: 170 m2 each; on the Jurua even
    X's of neighbouring lanes cost 0.03% of its water). Counted for all pairs of joins at once: each row's
    and each column's signs as the bits of a word (a pair of joins a bit), crossed where they oppose in any
    bit. Not a matrix product: OpenBLAS's threads, spinning on a busy machine, made the search 2.3x slower."""
    j, k = np.triu_indices(above.shape[1], 1)
    out = np.zeros((len(above), len(below)), bool)
    fa, fb = np.r_[fa, np.nan], np.r_[fb, np.nan]  # NOT_LANE (-1) reads the NaN: no sign, no crossing
    da, db = fa[above[:, j]] - fa[above[:, k]], fb[below[:, j]] - fb[below[:, k]]
    for lo in range(0, len(j), 32):  # a row's word: its rising pairs, then its falling ones; a column's the other way
        a, b = da[:, lo:lo + 32], db[:, lo:lo + 32]
        rows, columns = sign_words(np.hstack([a > 1e-12, a < -1e-12])), sign_words(np.hstack([b < -1e-12, b > 1e-12]))
        if a.shape[1] <= 16:  # 32 bits hold them: half the memory traffic of the (rows, columns) words
            rows, columns = rows.astype(np.uint32), columns.astype(np.uint32)
        out |= (rows[:, None] & columns[None, :]) != 0
    return out


SPREAD_PAIRS = 65_536  # spread_apart works out this many pairs of states at a time


@dataclass(frozen=True)
class SpreadRule:
    """What spread_apart needs of a boundary besides the states: the move across (a share of the width) above
    which Geometry.across lays a pass-through over both end zones where the pass counts change (None where
    they do not), and the most two neighbouring lines may be apart."""

    steep: float | None
    slack: tuple[tuple[int, ...], tuple[int, ...]]  # the slack lines of the piece above and of the one below
    apart: float  # the most two neighbouring lines may be apart there, as a share of the width: spacing / width


def spread_rule(channel, spacing: float, lane_width: float, above: Piece, below: Piece) -> SpreadRule:
    """The SpreadRule of the boundary between two pieces: Geometry.across's FEW_ZONE_SLOPE of the fewer's zone
    (a share of the channel's width there; None where the least counts are equal), and spacing / lane_width
    (the width the pass counts read there)."""
    few_above, few_below = min(above.ks), min(below.ks)
    zone = above.h if few_above < few_below else below.h
    steep = None
    if few_above != few_below:  # moves between lanes lie on the grid of quarters of the pieces' strips: the
        # middle of its step is the same rule, which the boundaries of the same kinds of piece then share
        grid = 4 * int(np.lcm.reduce(np.array(above.ks + below.ks, np.int64)))
        steep = float((np.floor(FEW_ZONE_SLOPE * zone / float(channel.at(above.s1, "width")) * grid) + 0.5) / grid)
    return SpreadRule(steep=steep, slack=(above.slack, below.slack), apart=float(spacing / lane_width))


def spread_apart(fractions, steep: float | None, above: np.ndarray, below: np.ndarray, dead_above: np.ndarray,
                 dead_below: np.ndarray, turn_a: np.ndarray, turn_b: np.ndarray, k_a: np.ndarray, k_b: np.ndarray,
                 few_a: int, few_b: int) -> np.ndarray:
    """(pairs,) how far apart the survey lines at a boundary lie, as a share of the width: the widest gap between
    two neighbours, or between a bank and the nearest over 1.5; 0 where that is no more than a lane of the
    fewer-lane state (each piece's pass count holds the spacing there). The spacing is a maximum: a boundary
    whose share (SpreadRule.apart, spacing / width) is less rules the pair out. Per pair of states (row i of
    each argument): in the end zone either side of the boundary run that piece's turning lanes (turn_a, turn_b:
    to the section on their own lines) and the pass-throughs (join j from A's line above[i, j] to B's below[i, j],
    fractions `fractions`). Geometry.across moves a pass-through across in the zone of the piece with fewer lanes
    (few_a, few_b: the least counts of each), so at the section it lies at the other piece's fraction, or halfway
    where it moves more than `steep` (over both zones) or the counts are equal. A join with a deadhead end
    (dead_above, dead_below: 1, or 2 on one of its piece's slack lines) on a slack line surveys only the other
    piece's zone, along its lane; one from a lane line counts only where it runs straight on (the crossing rule
    lets it cross the others: survey_joins). The other lines of each zone do not cross (crossed) and move
    linearly from its piece's own lanes (at most a spacing apart) to their places at the section, so a gap is
    widest there. Where two pieces' lanes met fanned out of their order (on the Jurua 30 km two middle lanes of
    6 turning above 4 that passed through), 0.03% of the water went unswept in triangles up to 9 m wide."""
    fa, fb = fractions
    nan_a, nan_b = np.r_[fa, np.nan], np.r_[fb, np.nan]  # NOT_LANE (-1) reads the NaN: no line
    xa, xb = nan_a[above], nan_b[below]
    mid = 0.5 * (xa + xb)
    if few_a == few_b:
        at_section = mid
    else:
        at_section = np.where(np.abs(xa - xb) > steep, mid, xb if few_a < few_b else xa)
    # a join with a deadhead end: from a slack line, across in the slack line's zone, and surveyed along the
    # lane in the other's; from a lane line, it may cross the others (survey_joins), so only a straight one counts
    slack_a, slack_b = dead_above == 2, dead_below == 2
    dead_above, dead_below = dead_above > 0, dead_below > 0
    dead = dead_above | dead_below
    straight = dead & ~slack_a & ~slack_b & ~(dead_above & dead_below) & (np.abs(xa - xb) < 1e-12)
    zone_a = np.where(dead, np.where(straight | (slack_b & ~dead_above), xa, np.nan), at_section)
    zone_b = np.where(dead, np.where(straight | (slack_a & ~dead_below), xb, np.nan), at_section)
    share = np.maximum(lanes_apart(np.concatenate([zone_a, nan_a[turn_a]], axis=1)),
                       lanes_apart(np.concatenate([zone_b, nan_b[turn_b]], axis=1)))
    return np.where(share <= 1.0 / np.minimum(k_a, k_b) + 1e-9, 0.0, share)


def lanes_apart(lines: np.ndarray) -> np.ndarray:
    """(P,) of (P, n) line fractions across a section (NaN: none): the widest gap between two neighbours, or
    between a bank and the nearest over 1.5 (0 without lines)."""
    placed = np.sort(lines, axis=1)  # NaN last
    count = np.isfinite(placed).sum(axis=1)
    gaps = np.diff(placed, axis=1)
    widest = np.max(np.where(np.isfinite(gaps), gaps, 0.0), axis=1) if gaps.shape[1] else np.zeros(len(lines))
    last = placed[np.arange(len(lines)), np.maximum(count - 1, 0)]
    banks = np.maximum(placed[:, 0], 1.0 - last) / 1.5
    return np.where(count > 0, np.maximum(widest, banks), 0.0)


def sign_words(signs: np.ndarray) -> np.ndarray:
    """(N,) words with the bit of each column where `signs` (N, <= 64) holds (an integer product: no BLAS)."""
    return signs.astype(np.uint64) @ np.left_shift(np.uint64(1), np.arange(signs.shape[1], dtype=np.uint64))


@dataclass(frozen=True)
class Solution:
    states: tuple[int, ...]  # chosen state per piece
    through: tuple[int, ...]  # p per boundary
    cost: float  # seconds
    pairs: int = 0  # state pairs whose joins the search timed
    narrowed: bool = False  # some states were left out of the search (the beam)


def best_rows(acc: np.ndarray, beam: int | None) -> np.ndarray:
    """The states the search carries on: all of them, or (past `beam`) the `beam` cheapest so far."""
    if beam is None or len(acc) <= beam:
        return np.arange(len(acc))
    return np.sort(np.argpartition(acc, beam - 1)[:beam])


def solve(states: list[States], tables: Tables, progress=None, beam: int | None = None, ahead=None,
          all_through=None, uncrossed: bool = False, spread=frozenset()) -> Solution:
    """Viterbi over the chain of pieces: the least-time states and pass-through counts. With `beam`, each
    piece passes on only its `beam` states of least time so far, plus `ahead[i]` (a lower bound of each
    state's share of the joins below it), when it has more, and all it has where none of those has a join
    to the next piece. `all_through[i]`: every round that can passes boundary i (edge_costs). `uncrossed`:
    no two pass-throughs of a boundary cross (crossed); nor, at the boundaries in `spread`, do its survey lines
    lie more than a lane apart there (spread_apart)."""
    m = len(states)
    acc = top_costs(states[0], tables.top[0]) + node_costs(states[0], tables.middle[0])
    back, back_p, pairs, narrowed = [], [], 0, False
    masks: dict = {}  # CrossingMasks by the kinds of piece about a boundary (their States live as long as this)
    canon: dict = {}  # their canonical states, by the kinds of piece (CrossingMasks.canonical)
    for i in range(m - 1):
        rows = best_rows(acc if ahead is None else acc + ahead[i], beam)
        narrowed |= len(rows) < len(acc)
        fractions = uncrossing(tables, i) if uncrossed else None
        crossings = None
        if fractions is not None:
            rule = tables.spreads[i] if i in spread and tables.spreads else None
            steep = None if rule is None else (rule.steep, rule.slack)
            key = (id(states[i]), id(states[i + 1]), fractions[0].tobytes(), fractions[1].tobytes(), steep)
            if key not in masks:
                masks[key] = CrossingMasks(states[i], states[i + 1], fractions, rule, canon)
            crossings = masks[key]
            crossings.apart = None if rule is None else rule.apart  # this boundary's
        for _ in range(2):
            cost, best_p = edge_costs(states[i].take(rows), states[i + 1], tables.up[i], tables.down[i],
                                      tables.bottom[i], tables.top[i + 1], bool(all_through and all_through[i]),
                                      fractions, crossings, rows)
            pairs += cost.size
            total = acc[rows, None] + cost
            wider = np.flatnonzero(np.isfinite(acc))
            if np.isfinite(total).any() or len(wider) <= len(rows):
                break
            rows, narrowed = wider, narrowed or len(wider) < len(acc)  # none of the beam's states joins on
        j = np.argmin(total, axis=0)
        cols = np.arange(states[i + 1].count)
        acc = total[j, cols] + node_costs(states[i + 1], tables.middle[i + 1])
        back.append(rows[j])
        back_p.append(best_p[j, cols])
        report(progress, 0.75 + 0.2 * (i + 1) / max(1, m - 1), "optimising")
    acc = acc + bottom_costs(states[-1], tables)
    last = int(np.argmin(acc))
    if not np.isfinite(acc[last]):
        return Solution(states=(), through=(), cost=float("inf"), pairs=pairs, narrowed=narrowed)
    chosen, through = [last], []
    for j, jp in zip(reversed(back), reversed(back_p)):
        through.append(int(jp[chosen[-1]]))
        chosen.append(int(j[chosen[-1]]))
    return Solution(states=tuple(chosen[::-1]), through=tuple(through[::-1]), cost=float(acc[last]), pairs=pairs,
                    narrowed=narrowed)


def uncrossing(tables: Tables, i: int):
    """The line fractions of the pieces about boundary i, for edge_costs to rule out crossings; None on wide water."""
    pair = tables.fractions[i:i + 2]
    return None if any(f is None for f in pair) else pair


def uncrossed_solution(states: list[States], tables: Tables, progress, beam: int | None, ahead,
                       spread=frozenset()) -> Solution:
    """The best tour whose pass-throughs never cross at a boundary (they leave water unswept between them), nor
    spread its survey lines more than a lane apart at the boundaries in `spread`; or, if there is none, the best
    of all."""
    found = solve(states, tables, progress, beam=beam, ahead=ahead, uncrossed=True, spread=spread)
    return found if np.isfinite(found.cost) else solve(states, tables, progress, beam=beam, ahead=ahead)


def spread_boundaries(states: list[States], tables: Tables, solution: Solution) -> set[int]:
    """The boundaries at which the solution's survey lines lie more than a lane apart (spread_apart; not on wide
    water, where the search does not look at the lines' order)."""
    out = set()
    for i, p in enumerate(solution.through):
        fractions = uncrossing(tables, i)
        if fractions is None:
            continue
        A, B = states[i], states[i + 1]
        a, b = np.array([solution.states[i]]), np.array([solution.states[i + 1]])
        crossing, share = CrossingMasks(A, B, fractions, tables.spreads[i]).worked_out(a, b, int(A.rounds[a[0]]), int(p))
        if crossing[0, 0] or share[0, 0] > tables.spreads[i].apart + 1e-9:
            out.add(i)
    return out


def lcover_solution(pieces: list[Piece], states: list[States], tables: Tables, beam: int | None, ahead,
                    uncrossed: bool = True, spread=frozenset()) -> Solution:
    """The best L-cover-like tour of the family: every piece on its cluster's pass count (its least option)
    and, inside a cluster, every round passing every boundary (each lane runs the cluster's length, no
    turning at its piece ends); free at the cluster ends. The plan is never slower than it (plan())."""
    of_kind: dict = {}  # pieces that share their States share what is kept of them (CrossingMasks)
    for p, st in zip(pieces, states):
        if (id(st), min(p.ks)) not in of_kind:
            r = np.flatnonzero(st.k == min(p.ks))
            of_kind[(id(st), min(p.ks))] = (r, st.take(r))
    rows, kept = zip(*(of_kind[(id(st), min(p.ks))] for p, st in zip(pieces, states)))
    inside = [a.cluster == b.cluster for a, b in zip(pieces[:-1], pieces[1:])]
    found = solve(kept, tables, beam=beam, ahead=None if ahead is None else [a[r] for a, r in zip(ahead, rows)],
                  all_through=inside, uncrossed=uncrossed, spread=spread)
    if not np.isfinite(found.cost):
        return found
    return replace(found, states=tuple(int(r[c]) for r, c in zip(rows, found.states)))


# ---------------------------------------------------------------- a lower bound


def slot_sums(lines: np.ndarray, rounds: np.ndarray, per_line: np.ndarray) -> np.ndarray:
    """(S, Rmax + 1): column u the sum over slots r < u (and r < R) of per_line[line in slot r], added slot
    after slot (as a sum along each row of so few adds them)."""
    valid = (np.arange(lines.shape[1])[None, :] < rounds[:, None]) & (lines >= 0)
    out = np.zeros((len(lines), lines.shape[1] + 1))
    np.cumsum(np.where(valid, per_line[np.maximum(lines, 0)], 0.0), axis=1, out=out[:, 1:])
    return out


def bottom_turns(st: States, bottom: np.ndarray, p: int) -> np.ndarray:
    """Each state's turns at its piece's lower end for rounds p..R-1 (down[r] to up[r - 1])."""
    out = np.zeros(st.count)
    for r in range(max(p, 1), st.up.shape[1]):
        has = r < st.rounds
        out += np.where(has, bottom[np.maximum(st.down[:, r], 0), np.maximum(st.up[:, r - 1], 0)], 0.0)
    return out


def top_turns(st: States, top: np.ndarray, p: int) -> np.ndarray:
    """Each state's turns at its piece's upper end for rounds p..R-1 (up[r] to down[r])."""
    valid = (np.arange(st.up.shape[1])[None, :] >= p) & (st.up >= 0)
    return np.where(valid, top[np.maximum(st.up, 0), np.maximum(st.down, 0)], 0.0).sum(axis=1)


def join_below(st: States, up: np.ndarray, down: np.ndarray, bottom: np.ndarray) -> np.ndarray:
    """A lower bound on each state's share of the joins at the boundary below its piece: half of every
    pass-through it takes part in, at the cheapest line on the other side, its own turns exact, the
    best number of rounds passing through. Half the joins are charged to each side, so the two
    shares sum to at most the join's time."""
    col_up, row_down = 0.5 * up.min(axis=0), 0.5 * down.min(axis=1)
    deepest = st.up[np.arange(st.count), st.rounds - 1]
    best = np.full(st.count, np.inf)
    ups, downs = slot_sums(st.up, st.rounds, col_up), slot_sums(st.down, st.rounds, row_down)
    for p in range(1, st.up.shape[1] + 1):
        share = ups[:, p - 1] + col_up[deepest] + downs[:, p] + bottom_turns(st, bottom, p)
        best = np.where(p <= st.rounds, np.minimum(best, share), best)
    return best


def join_above(st: States, up: np.ndarray, down: np.ndarray, top: np.ndarray) -> np.ndarray:
    """join_below's counterpart for the boundary above a piece."""
    row_up, col_down = 0.5 * up.min(axis=1), 0.5 * down.min(axis=0)
    best = np.full(st.count, np.inf)
    ups, downs = slot_sums(st.up, st.rounds, row_up), slot_sums(st.down, st.rounds, col_down)
    for p in range(1, st.up.shape[1] + 1):
        share = ups[:, p] + downs[:, p] + top_turns(st, top, p)
        best = np.where(p <= st.rounds, np.minimum(best, share), best)
    return best


def split_bound(piece: Piece, middle: np.ndarray, k: int) -> float:
    """The least time of a piece's k lane middles over every split of its lanes into upstream and
    downstream ones (and every deadhead line): the slowest-to-go-up lanes upstream."""
    lanes = piece.lanes(k)
    down, up = middle[lanes, 0], middle[lanes, 1]
    extra = np.sort(up - down)
    R = (k + 1) // 2
    if k % 2 == 0:
        return float(down.sum() + extra[:R].sum())
    dead_up = middle[deadhead_lines(piece, k, up=True), 1].min()
    return float(min(down.sum() + extra[:R].sum() + down.min(), down.sum() + extra[:R - 1].sum() + dead_up))


def least_joins(i: int, tables: Tables, lanes: list[int], rounds: int) -> float:
    """A lower bound of the joins at both ends of piece i for any state of `rounds` rounds on these lanes:
    p rounds passing each boundary at its cheapest lines (half of each join), the others turning."""
    m = len(tables.middle)
    bottom, top = tables.turn_floor[i] if tables.turn_floor else (0.0, 0.0)  # not every turn is timed: their floor
    if i == 0:
        above = rounds * top
    else:
        up, down = tables.up[i - 1][lanes, :], tables.down[i - 1][:, lanes]  # this piece is below that boundary
        above = min(p * 0.5 * (up.min() + down.min()) + (rounds - p) * top for p in range(1, rounds + 1))
    if i == m - 1:
        below = tables.launch_out[lanes].min() + tables.launch_in[lanes].min() + (rounds - 1) * bottom
    else:
        up, down = tables.up[i][:, lanes], tables.down[i][lanes, :]
        below = min(p * 0.5 * (up.min() + down.min()) + (rounds - p) * bottom for p in range(1, rounds + 1))
    return float(above + below)


def narrowed_bound(piece: Piece, i: int, tables: Tables) -> float:
    """lower_bound's share of a piece whose lane splits were narrowed: for every pass-count option the
    best split's lanes and least_joins."""
    return min(split_bound(piece, tables.middle[i], k)
               + least_joins(i, tables, sorted(set(piece.lanes(k)) | set(piece.slack)), (k + 1) // 2) for k in piece.ks)


def joins_below(states: list[States], tables: Tables) -> list[np.ndarray]:
    """join_below of every piece but the last: the search's look-ahead and half of the bound's joins."""
    return [join_below(st, tables.up[i], tables.down[i], tables.bottom[i]) for i, st in enumerate(states[:-1])]


def lower_bound(pieces: list[Piece], full: list[States], tables: Tables, below: list[np.ndarray]) -> float:
    """Seconds no tour of the family (every lane split, every order, every pass-through count) can beat:
    each piece's least time of its lanes and its own turns, with every join between pieces relaxed to
    the cheapest lines on its far side (so no crossing costs more than going straight on). A piece whose
    lane splits were narrowed counts narrowed_bound."""
    m, total = len(full), 0.0
    for i, st in enumerate(full):
        if st.narrowed:
            total += narrowed_bound(pieces[i], i, tables)
            continue
        cost = node_costs(st, tables.middle[i])
        cost = cost + (top_costs(st, tables.top[0]) if i == 0 else
                       join_above(st, tables.up[i - 1], tables.down[i - 1], tables.top[i]))
        cost = cost + (bottom_costs(st, tables) if i == m - 1 else below[i])
        total += float(cost.min())
    return total


# ---------------------------------------------------------------- the tour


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
    seq = round_tour(rounds, list(through))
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


def join_polyline(geo: Geometry, kind: str, a, b, f_a: float, f_b: float, lines=None) -> np.ndarray:
    """The join of one kind from traversal a (on fraction f_a) to traversal b (on f_b): the one the tables
    timed between these `lines` (x, y) where they kept it, else laid again."""
    if lines is not None and (kind, (b if kind == "up" else a)[0]) in geo.joins:
        x, y, cores = geo.joins[(kind, (b if kind == "up" else a)[0])]
        row = np.flatnonzero((x == lines[0]) & (y == lines[1]))
        if len(row):
            return cores[row[0]]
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
    check: bool = False  # a survey stretch only where the survey water covers it (looked up for the whole
    # tour at once: checked_parts), else a transit


@dataclass(frozen=True)
class TourParts:
    """The parts of one solution's tour, from the same geometry the tables timed."""

    geo: Geometry
    states: list[States]
    choice: tuple[int, ...]

    def is_dead(self, t) -> bool:
        i, r, up = t
        d = int(self.states[i].dead[self.choice[i]])
        return r == 0 and ((d > 0 and up) or (d < 0 and not up))

    def on_slack(self, t) -> bool:
        """Whether traversal t is a deadhead on one of its piece's slack lines."""
        line = line_of(self.states, self.choice, t)
        return self.is_dead(t) and line in self.geo.pieces[t[0]].slack

    def frac(self, t) -> float:
        return self.geo.pieces[t[0]].lines[line_of(self.states, self.choice, t)]

    def kind_of(self, t) -> str:
        return TRANSIT if self.is_dead(t) else SURVEY

    def along(self, t, coords) -> Part:
        """A stretch along traversal t's lane (a transit where it comes near a bank)."""
        kind = self.kind_of(t)
        return Part(kind, coords, (kind, t[2], self.frac(t)), t, check=kind == SURVEY)

    def launch(self, kind: str, t) -> list[Part]:
        legs = self.geo.launch_out(self.frac(t)) if kind == "out" else self.geo.launch_in(self.frac(t))
        return [self.along(t, c) if what == "zone" else hop(c) for what, c in legs]

    def join_core(self, kind: str, a, b) -> np.ndarray:
        """The polyline of the join of this kind from traversal a to b."""
        lines = (line_of(self.states, self.choice, a), line_of(self.states, self.choice, b))
        return join_polyline(self.geo, kind, a, b, self.frac(a), self.frac(b), lines)

    def join(self, kind: str, a, b, core: np.ndarray, off_water: bool) -> list[Part]:
        """The parts of that join (its join_core; off_water: whether it crosses land)."""
        geo, fa, fb = self.geo, self.frac(a), self.frac(b)
        if off_water:
            parts = geo.replacement(core, kind in TURNS)
            return [self.along({FROM_ZONE: a, TO_ZONE: b}[what], c) if what in (FROM_ZONE, TO_ZONE) else hop(c)
                    for what, c in parts]
        if kind in TURNS:  # zone, across the section, zone
            half = len(core) // 2
            return [self.along(a, core[:half]), hop(core[half - 1:half + 1]), self.along(b, core[half:])]
        if fa == fb and self.kind_of(a) == self.kind_of(b):  # straight on along one lane
            return [self.along(a, core)]
        if self.on_slack(a) != self.on_slack(b):  # a slack deadhead moved across in its own zone (Geometry.across):
            # the survey lane's part begins past the section by the smoothing that rounds the bend there
            s, _ = geo.request.channel.to_sn(core)
            lane = b if self.on_slack(a) else a
            past = geo.g.smoothing_radius * (1.0 if lane[0] > min(a[0], b[0]) else -1.0)
            at = int(np.argmin(np.abs(s - (geo.pieces[min(a[0], b[0])].s1 + past))))
            return [self.along(a, core[:at + 1]), self.along(b, core[at:])]
        survey = SURVEY in (self.kind_of(a), self.kind_of(b))
        return [Part(SURVEY if survey else TRANSIT, core, None, b if survey else None,
                     "crossing" if fa != fb else None, check=survey)]

    def middle(self, t) -> list[Part]:
        """Traversal t's lane middle, which runs the other way when up."""
        middle = self.geo.middle(self.geo.pieces[t[0]], line_of(self.states, self.choice, t))
        up = t[2]
        return [self.along(t, c[::-1] if up else c) if what == SURVEY or self.is_dead(t) else hop(c[::-1] if up else c)
                for what, c in (middle[::-1] if up else middle)]


def hop(coords) -> Part:
    return Part(TRANSIT, coords, None, None)


def build_legs(geo: Geometry, states: list[States], solution: Solution) -> list[Leg]:
    """The plan's legs for a solution, from the same geometry the tables timed."""
    rounds = [int(states[i].rounds[c]) for i, c in enumerate(solution.states)]
    tour = TourParts(geo, states, solution.states)
    sequence = joins_of(round_tour(rounds, list(solution.through)))
    cores = [None if kind in ("out", "in") else tour.join_core(kind, a, b) for kind, a, b in sequence]
    off = iter(geo.off_water_lines([c for c in cores if c is not None]))  # one look-up for the tour's joins
    parts: list[Part] = []
    for (kind, a, b), core in zip(sequence, cores):
        parts += tour.launch(kind, b if kind == "out" else a) if core is None else tour.join(kind, a, b, core, next(off))
        if b is not None:
            parts += tour.middle(b)
    return legs_of(checked_parts(geo, parts), geo.pieces, tour.frac)


def checked_parts(geo: Geometry, parts: list[Part]) -> list[Part]:
    """The parts, those to check (Part.check) cut into survey stretches where the survey water covers them and
    transits where it does not (survey_runs)."""
    ask = [n for n, part in enumerate(parts) if part.check]
    out: list = [[part] for part in parts]
    for n, ok in zip(ask, geo.surveyable_many([parts[n].coords for n in ask])):
        part = parts[n]
        out[n] = [replace(part, check=False)] if ok else survey_runs(geo, part)
    return [p for pieces in out for p in pieces]


MIN_SURVEY_RUN = 10.0  # m: a shorter stretch inside the survey water stays a transit (no survey line under 10 m)


def survey_runs(geo: Geometry, part: Part) -> list[Part]:
    """A part the survey water does not cover, cut at its own vertices where it leaves and enters it: the runs of
    segments with both ends inside stay survey on their lane, the others (and runs shorter than MIN_SURVEY_RUN)
    are transits; the same vertices, so the plan is timed as the part was. Whole, a turn's end zone that ran into
    the clearance at the reach's end section was a transit, and a stripe a zone long went unswept between the
    lanes' ends and the end (38 m of a 190 m river at 28 m spacing)."""
    xy = np.asarray(part.coords, float)
    if len(xy) < 2:
        return [Part(TRANSIT, part.coords, None, None, part.bend)]
    inside = shapely.contains_xy(geo.survey_water, xy[:, 0], xy[:, 1])
    segment = inside[:-1] & inside[1:]
    cuts = np.flatnonzero(np.diff(segment.astype(np.int8))) + 1
    runs = [xy[a:b + 1] for a, b in zip(np.r_[0, cuts], np.r_[cuts, len(segment)])]  # segments a .. b-1
    inner = [bool(segment[a]) and float(np.hypot(*np.diff(run, axis=0).T).sum()) >= MIN_SURVEY_RUN
             for a, run in zip(np.r_[0, cuts], runs)]
    covered = iter(geo.surveyable_many([run for run, ok in zip(runs, inner) if ok]))  # between its vertices too
    out = [replace(part, coords=run, check=False) if ok and next(covered) else Part(TRANSIT, run, None, None, part.bend)
           for run, ok in zip(runs, inner)]
    return out or [Part(TRANSIT, part.coords, None, None, part.bend)]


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
        if part.kind != SURVEY and legs and legs[-1].kind == TRANSIT:  # one transit leg from survey line to survey line
            legs[-1] = Leg(kind=TRANSIT, coords=dedupe(np.vstack([legs[-1].coords, part.coords])))
            continue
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


def prepare(request, route_joins: bool = False) -> Problem:
    """Pieces, their states and the time of every part of every tour, under the request's current; joins
    that would cross land (an island or a bank corner in the way) left out, or with `route_joins` timed
    as the transit that replaces them (a grid path each: slow among many islands)."""
    ch, options = request.channel, request.options
    current = current_from_options(ch, options)
    vehicle = vehicle_from_options(options)
    report(request.progress, 0.0, "cutting the reach into pieces")
    radius = max(request.turn_radius, vehicle.speed / vehicle.rate)  # the lanes' smoothing, the boat's own turn
    slack = not options.get("lane_deadheads")
    pieces = make_pieces(ch, request.spacing, options, widths=request.geometry.lane_width, turn_radius=radius,
                         clearance=request.geometry.clearance if slack else None)
    if options.get("passes"):
        request.note_short_passes(max(c.k for c in width_clusters(ch, request.spacing, options.get("min_cluster_length"),
                                                                  widths=request.geometry.lane_width)))
    by_counts: dict = {}  # a piece's states depend only on its pass-count options and slack lines: shared
    for p in pieces:
        if (p.ks, p.slack) not in by_counts:
            by_counts[(p.ks, p.slack)] = piece_states(p, options_max_states(request))
    states = [by_counts[(p.ks, p.slack)] for p in pieces]
    geo = Geometry(request, pieces, route_joins)
    timer = Timer(current, vehicle, float(options.get("step") or STEP))
    report(request.progress, 0.05, "timing the lanes")
    tables = build_tables(geo, timer, request.progress, states)
    return Problem(pieces=pieces, states=states, geometry=geo, tables=tables, current=current, vehicle=vehicle)


def joins_routed(problem: Problem, request, route_joins) -> Problem:
    """The problem with its joins across land timed as `route_joins` says (the lanes as they were laid)."""
    problem.geometry.route_joins = route_joins
    timer = Timer(problem.current, problem.vehicle, float(request.options.get("step") or STEP))
    return replace(problem, tables=build_tables(problem.geometry, timer, request.progress, problem.states))


def search_facts(problem: Problem, solution: Solution, beam: int | None, bound: float) -> dict:
    """How the search went: its size, whether it was narrowed, and how far the plan can be from the best
    tour of the whole family (the gap to the lower_bound, 0 or more)."""
    states = problem.states
    return {"pieces": len(states), "states": int(sum(s.count for s in states)),
            "states_max": int(max(s.count for s in states)), "beam": beam, "pairs": solution.pairs,
            "narrowed": solution.narrowed or any(s.narrowed for s in states),
            "lower_bound_s": round(bound, 3) if np.isfinite(bound) else None,
            "bound_gap": round(max(0.0, solution.cost / bound - 1.0), 5) if 0 < bound < np.inf else None}


def narrowed_warning(pieces: list[Piece], search: dict, max_states: int) -> str:
    return (f"some pieces have so many passes across the river (up to {max(max(p.ks) for p in pieces)}) that the "
            f"search keeps, of the ways to split their lanes into upstream and downstream ones, only some "
            f"(at most {max_states} states a piece): the plan is at most {100 * search['bound_gap']:.1f}% slower "
            f"than the best of all")


def plan(request):
    problem = prepare(request)
    pieces, states, vehicle = problem.pieces, problem.states, problem.vehicle
    blocked = blocked_lanes(pieces, problem.tables)
    beam = int(request.options.get("beam") or BEAM)
    below = joins_below(states, problem.tables)
    # the searches, the guard and the bound one after another: their numpy work is small arrays between lines
    # of Python, so side by side on two threads each waited for the GIL (the 517 km Jurua: 3.2 s of search
    # and 1.0 s of legs side by side against 2.3 + 0.9 s and 0.6 + 0.4 s one after another)
    # the spacing is a maximum: at no boundary may the tour's survey lines lie more than a spacing apart
    every = frozenset(range(len(pieces) - 1))
    solution = uncrossed_solution(states, problem.tables, request.progress, beam, below, every)
    for route_joins in (ISLANDS_ONLY, True):  # no tour without joins across land: time those round islands, then all
        if np.isfinite(solution.cost):
            break
        problem = joins_routed(problem, request, route_joins)
        below = joins_below(states, problem.tables)
        solution = uncrossed_solution(states, problem.tables, request.progress, beam, below, every)
    guard = lcover_solution(pieces, states, problem.tables, beam, below, spread=every)
    if guard.cost < solution.cost:  # the beam (or a narrowed split) lost it: never slower than L-cover's order
        solution = replace(guard, pairs=solution.pairs + guard.pairs, narrowed=solution.narrowed)
    if not np.isfinite(solution.cost):
        where = sorted({pieces[i].s0 for i, _, up in blocked if up}) or [pieces[0].s0]
        raise RiverCoverError(
            f"no tour can cover the reach: the current beats the vehicle ({vehicle.speed:g} m/s) going "
            f"upstream across the whole river near {where[0] / 1000:.2f} km from the upstream end; "
            f"give a faster vehicle (--vehicle-speed) or a reach without it")
    legs = problem.legs(solution)
    search = search_facts(problem, solution, beam, lower_bound(pieces, states, problem.tables, below))
    search["land_joins"] = LAND_JOINS[problem.geometry.route_joins]
    if problem.geometry.route_joins:
        request.warnings.append(f"no tour of optimal's family avoids every join across land here (islands or bank "
                                f"corners in the way): the search timed those joins {search['land_joins']}")
    request.warnings.extend(list(getattr(problem.current, "warnings", ())))
    request.warnings.extend(blocked_warnings(pieces, blocked, legs, problem.geometry, vehicle))
    if any(s.narrowed for s in states):
        request.warnings.append(narrowed_warning(pieces, search, options_max_states(request)))
    ks = [int(states[i].k[c]) for i, c in enumerate(solution.states)]
    through = list(solution.through) + [None]
    return request.plan("optimal", legs, closed=True, details=Search(
        optimum_s=round(solution.cost, 3),
        pieces=tuple(Span(p.s0, p.s1, k, p.index, p.side) for p, k in zip(pieces, ks)), through_below=tuple(through),
        search=search, current=problem.current.describe(), vehicle=problem.vehicle.describe()))
