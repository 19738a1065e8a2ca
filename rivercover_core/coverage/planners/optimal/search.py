"""Optimal, stage 6: the search.

Takes the `Tables`, the pieces' `States` and the boundary rules; gives the `Solution` of least time: a dynamic
program (Viterbi) over the chain of pieces, states x states per boundary minimised over the pass-through
count p, with a beam of the cheapest states (joins below bounded), and the family's best L-cover-like and
uncrossed tours it is never slower than.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ....progress import report
from .pieces import Piece
from .states import States
from .timing import Tables
from .rules import CrossingMasks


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
