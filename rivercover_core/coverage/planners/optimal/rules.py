"""Optimal, stage 5a: the rules a tour keeps at a boundary between pieces.

Takes the states and line fractions of two neighbouring pieces; gives which pairs of their states make
pass-throughs that cross (`CrossingMasks`, `crossed`) and how far apart their survey lines lie there
(`SpreadRule`, `spread_apart`: the spacing is a maximum), worked out once per pair of kinds of piece.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .pieces import NOT_LANE, Piece
from .states import States
from .polylines import FEW_ZONE_SLOPE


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
