"""Optimal, stage 2: the states of a piece.

Takes a `Piece`; gives its `States`: every assignment of its lanes to up and down slots (each side in
lateral order), and for odd pass counts the line and direction of its deadhead, narrowed past MAX_STATES
(lane_subsets: blocks, bank blocks, alternations).
"""
from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations
from math import comb

import numpy as np

from ....options import OPTIMAL_MAX_STATES as MAX_STATES
from .pieces import NOT_LANE, Piece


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
