"""M-cover: meander-based coverage (Karapetyan, Moulton, Rekleitis).

Meanders come from the banks' tangent intersections (segments.bank_vertices): inside the water an
inner bend, on land an outer bend. The reach is split into meander segments where the inner bank
changes side; each gets an even number of passes, the half nearest the inner bank driven upstream
(slow water) and the half nearest the outer bank downstream (fast water). Consecutive segments are
joined by crossing passes, diagonals from the inner side of one bend to the inner side of the next
(the outer side of this one), spanning a fifth of a width along the channel (short, so the bank
corners of the crossing stay inside the swath). With an even count the
boat ends each round trip at the downstream end, and the last one at the launch point.
"""
from __future__ import annotations

import numpy as np

from ..plan import DOWN, UP
from ..passes import strip_fraction
from ...model.segments import LEFT_INNER, STRAIGHT, Span, meander_segments, passes_needed


def even(k: int) -> int:
    return max(2, k + (k % 2))


def lanes(span: Span) -> tuple[list[int], list[int]]:
    """(up, down) pass indices from the right bank: up nearest the inner bank first, down nearest the outer."""
    k, m = span.k, span.k // 2
    right_side = list(range(m))  # nearest the right bank first
    left_side = list(range(k - 1, k - 1 - m, -1))  # nearest the left bank first
    return (left_side, right_side) if span.side == LEFT_INNER else (right_side, left_side)


def segment_spans(request) -> list[Span]:
    ch = request.channel
    spans = meander_segments(ch, min_length=request.options.get("min_segment_length"))
    out = []
    for sp in spans:
        sel = (ch.s >= sp.s0) & (ch.s <= sp.s1)
        lane_width = request.geometry.lane_width
        k = 1 if request.spacing >= float(lane_width.max()) else passes_needed(lane_width[sel], request.spacing)
        out.append(Span(sp.s0, sp.s1, even(k), sp.index, sp.side, sp.width))
    return out


def meander_tour(request, spans: list[Span], method: str, clusters=None):
    ch, g = request.channel, request.geometry
    half = float(request.options.get("crossing_length", 0.2 * ch.median_width)) / 2.0
    centre_only = request.spacing >= float(g.lane_width.max())
    b = request.builder()
    pid = 0

    def cut(i):
        """Where the passes of span i stop short of its ends to leave room for the crossings."""
        sp = spans[i]
        h = min(half, 0.3 * sp.length)
        top = sp.s0 + (h if i > 0 and crossing(i - 1, i) else 0.0)
        bottom = sp.s1 - (h if i < len(spans) - 1 and crossing(i, i + 1) else 0.0)
        return top, bottom

    def crossing(i, j):
        return spans[i].side != spans[j].side and STRAIGHT not in (spans[i].side, spans[j].side)

    def fraction(sp, lane):
        return 0.5 if centre_only else strip_fraction(lane, sp.k)

    def run(i, r, up):
        nonlocal pid
        sp = spans[i]
        lanes_up, lanes_down = lanes(sp)
        lane_list = lanes_up if up else lanes_down
        lane = lane_list[min(r, len(lane_list) - 1)]
        top, bottom = cut(i)
        s0, s1 = (bottom, top) if up else (top, bottom)
        pieces = g.survey_line(s0, s1, fraction(sp, lane))
        for piece in pieces:
            b.survey(piece, pass_id=pid, cluster=sp.index, direction=UP if up else DOWN,
                     bend="inner" if up and sp.side != STRAIGHT else ("outer" if sp.side != STRAIGHT else None))
        pid += 1
        return lane

    def cross(i, j, r, up):
        """Diagonal from span i's lane to span j's lane across their shared end."""
        nonlocal pid
        a, c = spans[i], spans[j]
        la = lanes(a)[0 if up else 1]
        lc = lanes(c)[0 if up else 1]
        fa = fraction(a, la[min(r, len(la) - 1)])
        fc = fraction(c, lc[min(r, len(lc) - 1)])
        s_join = a.s0 if up else a.s1
        h_a = min(half, 0.3 * a.length)
        h_c = min(half, 0.3 * c.length)
        s_from = s_join + h_a if up else s_join - h_a
        s_to = s_join - h_c if up else s_join + h_c
        ss = g.stations_between(s_from, s_to)
        frac = fa + (fc - fa) * (ss - s_from) / (s_to - s_from)
        for piece in g.clip(g.at_lane(ss, frac)):
            b.survey(piece, pass_id=pid, cluster=c.index, direction=UP if up else DOWN, bend="crossing")
        pid += 1

    def loop(lo, hi, r):
        """Round r over spans lo..hi-1 (upstream to downstream), from the downstream end and back.

        Spans that need more rounds get them as nested loops, started as the boat reaches them
        on the way up, so no span is driven more often than its passes need.
        """
        deeper = groups(lo, hi, r + 1)
        for i in range(hi - 1, lo - 1, -1):
            for a, z in deeper:
                if z - 1 == i:
                    loop(a, z, r + 1)
            run(i, r, up=True)
            if i > lo and crossing(i, i - 1):
                cross(i, i - 1, r, up=True)
        for i in range(lo, hi):
            run(i, r, up=False)
            if i < hi - 1 and crossing(i, i + 1):
                cross(i, i + 1, r, up=False)

    def groups(lo, hi, r):
        """Maximal runs [a, z) of spans in lo..hi-1 that need a round r."""
        out, a = [], None
        for i in range(lo, hi + 1):
            needs = i < hi and spans[i].k // 2 > r
            if needs and a is None:
                a = i
            elif not needs and a is not None:
                out.append((a, i))
                a = None
        return out

    for a, z in groups(0, len(spans), 0):
        loop(a, z, 0)
    b.home()
    info = {"segments": [{"s0": sp.s0, "s1": sp.s1, "k": sp.k, "inner": sp.inner, "width": sp.width} for sp in spans]}
    if clusters is not None:
        info["clusters"] = [{"s0": c.s0, "s1": c.s1, "k": c.k, "width": c.width} for c in clusters]
    return request.plan(method, b, closed=True, **info)


def plan(request):
    return meander_tour(request, segment_spans(request), "mcover")
