"""Optimal, stage 7: a lower bound.

Takes the `Tables` and the pieces' `States`; gives a time no tour of the family beats (lower_bound, a
relaxation: each piece's best lanes and its own turns, the joins between pieces at their cheapest lines), and
joins_below, the search's look-ahead. The plan's bound_gap is measured against it.
"""
from __future__ import annotations

import numpy as np

from .pieces import Piece
from .states import States, deadhead_lines
from .timing import Tables
from .search import node_costs, top_costs, bottom_costs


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
