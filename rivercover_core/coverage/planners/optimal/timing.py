"""Optimal, stage 4a: how parts are timed.

Takes polylines; gives their seconds under the request's current and vehicle (`Timer`, many at once by the
simulator) and the `Tables` record the search reads: seconds of every lane middle, join, turn and launch
transit. Also the row helpers the tables share (unique_rows, keyed_rows, joined).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ....objectives.simulate import DUPLICATE, STEP, Ragged, dedupe, steps, travel, travel_both_ways, turn_times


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


def joined(legs) -> np.ndarray:
    return dedupe(np.concatenate([c if i == 0 else c[1:] for i, (_, c) in enumerate(legs)]))
