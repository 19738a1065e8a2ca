"""Optimal, stage 5b: the cost tables.

Takes the geometry, a `Timer` and the pieces' states; gives `Tables` (build_tables): the seconds of every
lane middle both ways, every join (joins stage) and the launch transits, with each boundary's SpreadRule,
and the least turn at each end of a piece (turn_floors, for the bound).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from itertools import count

import numpy as np

from ....threads import Task, quick_handoffs
from ....progress import report
from .pieces import WIDE_LANES, Piece
from .states import States
from .geometry import Geometry
from .timing import Tables, Timer, joined
from .joins import (JOIN_BATCH_POINTS, PREFETCH_PIECES, JoinBlock, TRAVEL_TASK_POINTS, start_joins, finish_joins,
                    join_blocks)
from .rules import spread_rule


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
