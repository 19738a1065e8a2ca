"""M-cover: meander-based coverage (Karapetyan, Moulton, Rekleitis).

Meanders come from the banks' tangent intersections (segments.bank_vertices): inside the water an
inner bend, on land an outer bend. The reach is split into meander segments where the inner bank
changes side, and each segment where its width steps (as the width clusters are cut: segment_spans); each
span gets an even number of passes, the fewest that keep them at most a spacing apart at every station of
it (the spacing is a maximum), the half nearest the inner bank driven upstream
(slow water) and the half nearest the outer bank downstream (fast water). Consecutive segments are
joined by crossing passes, diagonals from the inner side of one bend to the inner side of the next
(the outer side of this one), spanning a fifth of a width along the channel (short, so the bank
corners of the crossing stay inside the swath). With an even count the
boat ends each round trip at the downstream end, and the last one at the launch point.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..plan import DOWN, UP, Spans
from ..passes import strip_fraction
from ...model.segments import (CLUSTER_TURN_WIDTHS, LEFT_INNER, STRAIGHT, Span, cheapest_cutting, lanes_needed,
                               meander_segments)


def even(k: int) -> int:
    return max(2, k + (k % 2))


def lanes(span: Span) -> tuple[list[int], list[int]]:
    """(up, down) pass indices from the right bank: up nearest the inner bank first, down nearest the outer."""
    k, m = span.k, span.k // 2
    right_side = list(range(m))  # nearest the right bank first
    left_side = list(range(k - 1, k - 1 - m, -1))  # nearest the left bank first
    return (left_side, right_side) if span.side == LEFT_INNER else (right_side, left_side)


def segment_spans(request) -> list[Span]:
    """The meander segments, each cut where its width steps (segments.cheapest_cutting, as width_clusters: an
    even count that holds the spacing at every station of each piece of a bend) into spans of one bend side."""
    ch = request.channel
    spans = meander_segments(ch, min_length=request.options.get("min_segment_length"))
    lane_width = request.geometry.lane_width
    need = np.maximum(2, np.ceil(lane_width / request.spacing - 1e-9)).astype(int)
    need += need % 2
    min_length = float(request.options.get("min_cluster_length") or 5.0 * float(np.mean(ch.width)))
    out = []
    for sp in spans:
        sel = np.flatnonzero((ch.s >= sp.s0) & (ch.s <= sp.s1))
        if request.centre_only or len(sel) < 2:
            out.append(Span(sp.s0, sp.s1, request.passes(1 if request.centre_only else even(
                lanes_needed(lane_width[sel], request.spacing)), even=True), len(out), sp.side, sp.width))
            continue
        ends = sel[cheapest_cutting(ch.s[sel], need[sel], min_length, CLUSTER_TURN_WIDTHS * float(np.mean(ch.width)))]
        for a, b in zip(ends[:-1], ends[1:]):
            s0, s1 = (sp.s0 if a == sel[0] else float(ch.s[a])), (sp.s1 if b == sel[-1] else float(ch.s[b]))
            k = lanes_needed(lane_width[a:b + 1], request.spacing)
            out.append(Span(s0, s1, request.passes(k, even=True), len(out), sp.side, float(np.mean(ch.width[a:b + 1]))))
    return out


# ---------------------------------------------------------------- the round tour (M-cover's and optimal's)


def round_tour(rounds: list[int], through: list[int] | None = None) -> list[tuple[int, int, bool]]:
    """Traversals (piece, round, up?) in driving order, from the downstream end and back, for a chain of
    pieces (upstream first) where piece i is driven in `rounds[i]` rounds, each once up and once down.

    Round r is a loop up through a run of pieces and back down; the round r + 1 loops are nested in it,
    entered where its upward sweep reaches their downstream end, so no piece is driven more often than
    its rounds. `through[b]` is how many rounds pass the boundary below piece b (the others turn
    there); None passes every round that both neighbours have: M-cover, i.e. optimal's
    `round_tour(rounds, through=max)`.
    """
    through = [max(rounds)] * (len(rounds) - 1) if through is None else list(through)
    return _round_loop(rounds, through, 0, len(rounds), 0)


def _round_runs(rounds, through, lo: int, hi: int, r: int) -> list[tuple[int, int]]:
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


def _round_loop(rounds, through, lo: int, hi: int, r: int) -> list[tuple[int, int, bool]]:
    inner = {z - 1: (a, z) for a, z in _round_runs(rounds, through, lo, hi, r + 1)}
    out = []
    for i in range(hi - 1, lo - 1, -1):
        if i in inner:
            out += _round_loop(rounds, through, *inner[i], r + 1)
        out.append((i, r, True))
    out += [(i, r, False) for i in range(lo, hi)]
    return out


# ---------------------------------------------------------------- laying M-cover's tour


@dataclass(frozen=True)
class MeanderLayout:
    """Where M-cover's passes and crossings lie on a chain of spans."""

    request: object
    spans: list[Span]

    @cached_property
    def half(self) -> float:
        ch = self.request.channel
        return float(self.request.options.get("crossing_length", 0.2 * ch.median_width)) / 2.0

    @cached_property
    def centre_only(self) -> bool:
        return self.request.centre_only

    def crossing(self, i: int, j: int) -> bool:
        a, b = self.spans[i].side, self.spans[j].side
        return a != b and STRAIGHT not in (a, b)

    def ends(self, i: int) -> tuple[float, float]:
        """Where the passes of span i stop short of its ends to leave room for the crossings."""
        sp = self.spans[i]
        h = min(self.half, 0.3 * sp.length)
        top = sp.s0 + (h if i > 0 and self.crossing(i - 1, i) else 0.0)
        bottom = sp.s1 - (h if i < len(self.spans) - 1 and self.crossing(i, i + 1) else 0.0)
        return top, bottom

    def fraction(self, i: int, r: int, up: bool) -> float:
        """Fraction from the right bank of span i's lane in round r, up or down."""
        sp = self.spans[i]
        lane_list = lanes(sp)[0 if up else 1]
        return 0.5 if self.centre_only else strip_fraction(lane_list[min(r, len(lane_list) - 1)], sp.k)

    def run(self, builder, pid: int, i: int, r: int, up: bool) -> None:
        sp = self.spans[i]
        top, bottom = self.ends(i)
        s0, s1 = (bottom, top) if up else (top, bottom)
        bend = None if sp.side == STRAIGHT else ("inner" if up else "outer")
        for piece in self.request.geometry.survey_line(s0, s1, self.fraction(i, r, up)):
            builder.survey(piece, pass_id=pid, cluster=sp.index, direction=UP if up else DOWN, bend=bend)

    def cross(self, builder, pid: int, i: int, j: int, r: int, up: bool) -> None:
        """Diagonal from span i's lane to span j's lane across their shared end."""
        g, a, c = self.request.geometry, self.spans[i], self.spans[j]
        fa, fc = self.fraction(i, r, up), self.fraction(j, r, up)
        s_join = a.s0 if up else a.s1
        h_a, h_c = min(self.half, 0.3 * a.length), min(self.half, 0.3 * c.length)
        s_from = s_join + h_a if up else s_join - h_a
        s_to = s_join - h_c if up else s_join + h_c
        ss = g.stations_between(s_from, s_to)
        frac = fa + (fc - fa) * (ss - s_from) / (s_to - s_from)
        for piece in g.clip(g.at_lane(ss, frac)):
            builder.survey(piece, pass_id=pid, cluster=c.index, direction=UP if up else DOWN, bend="crossing")


def meander_tour(request, spans: list[Span], method: str, clusters=None):
    """M-cover's order over spans of even pass counts: the round tour with every round passing through,
    a crossing wherever consecutive lanes change bank side between bends."""
    layout = MeanderLayout(request, spans)
    b = request.builder()
    seq = round_tour([sp.k // 2 for sp in spans])
    pid = 0
    for (i, r, up), nxt in zip(seq, seq[1:] + [None]):
        layout.run(b, pid, i, r, up)
        pid += 1
        j = i - 1 if up else i + 1
        if nxt is not None and nxt[0] == j and nxt[2] == up and layout.crossing(i, j):
            layout.cross(b, pid, i, j, r, up)
            pid += 1
    b.home()
    return request.plan(method, b.legs, closed=True, details=Spans(clusters=tuple(clusters or ()), segments=tuple(spans)))


def plan(request):
    return meander_tour(request, segment_spans(request), "mcover")
