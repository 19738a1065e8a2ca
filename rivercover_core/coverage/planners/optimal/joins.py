"""Optimal, stage 4b: the joins between lanes, timed in batches.

Takes the geometry, the pieces' states and a `Timer`; gives the seconds of every turn within a piece and every
pass-through between two (`JoinBlock`s, timed on the worker threads while the next batch is laid), with the
joins that cross land left out, or timed as the transit round an island or round all land (route_joins).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ....threads import Task
from .pieces import WIDE_LANES, Piece
from .states import States, deadhead_lines
from .polylines import _frozen
from .geometry import Geometry
from .timing import Timer, keyed_rows, joined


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
