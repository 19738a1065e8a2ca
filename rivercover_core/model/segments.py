"""Segments of the reach: width clusters (L-cover) and meander segments (M-cover).

Stage 3. Each segment is a span [s0, s1] of chainage with its pass count and labels. A span's lanes lie at
the centres of k equal strips of the local width, so its pass count k holds the spacing at every station
of it (lanes_needed): a hydrographer's line spacing is the most the lines may be apart.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from ..errors import RiverCoverError
from ..geo.river import polygons_of

LEFT_INNER, RIGHT_INNER, STRAIGHT = 1, -1, 0
# The line spacing is a maximum (IHO S-44's "recommended maximum line spacing"): a span's lanes, at the centres
# of k equal strips of the width, are at most a spacing apart at every station of it, so k holds the widest
# section's width; a span of clusters costs its lanes' length and, at each of its ends, a turn a lane
# (CLUSTER_TURN_WIDTHS mean widths a lane, in metres of lane), which decides where the width's steps cut it.
CLUSTER_TURN_WIDTHS = 1.0
# turns and crossings stay this far (in median widths) off mid-channel islands (optimal's end zone)
ISLAND_MARGIN_WIDTHS = 0.25


@dataclass(frozen=True)
class Span:
    s0: float
    s1: float
    k: int  # passes
    index: int  # cluster / segment number, from the upstream end
    side: int = STRAIGHT  # LEFT_INNER: the left bank is the inner bank (a left turn), RIGHT_INNER, or STRAIGHT
    width: float = 0.0  # mean width

    @property
    def length(self) -> float:
        return self.s1 - self.s0

    @property
    def inner(self) -> str | None:
        return {LEFT_INNER: "left", RIGHT_INNER: "right"}.get(self.side)


def lanes_needed(widths: np.ndarray, spacing: float) -> int:
    """Fewest lanes k whose strips (the width / k each) are no wider than the spacing at every one of these
    stations: neighbouring lanes at most a spacing apart, the outer ones at most half a spacing off the banks."""
    widest = float(np.max(widths)) if np.size(widths) else 0.0
    return max(1, int(np.ceil(widest / spacing - 1e-9)))


def check_spacing(spacing: float) -> None:
    if not np.isfinite(spacing) or spacing <= 0:
        raise RiverCoverError(f"--spacing must be a positive line spacing in metres (the sensor footprint), not {spacing}")


def station_runs(labels: np.ndarray) -> list[list[int]]:
    """Runs [start, stop, label] of consecutive stations with the same label (stop exclusive)."""
    cuts = np.flatnonzero(np.diff(labels)) + 1
    return [[int(a), int(b), int(labels[a])] for a, b in zip(np.r_[0, cuts], np.r_[cuts, len(labels)])]


def merge_short_runs(s: np.ndarray, runs: list[list[int]], min_length: float, neighbour, join_equal: bool):
    """The runs with every run shorter than min_length (metres along s) merged into a neighbour, shortest
    first: the only one at either end, else the one `neighbour(runs, lengths, i)` picks. The merged run
    keeps the neighbour's label; with join_equal, neighbours left with the same label join too."""
    runs = [list(r) for r in runs]
    while len(runs) > 1:
        lengths = [s[min(r[1], len(s) - 1)] - s[r[0]] for r in runs]
        i = int(np.argmin(lengths))
        if lengths[i] >= min_length:
            break
        j = 1 if i == 0 else i - 1 if i == len(runs) - 1 else neighbour(runs, lengths, i)
        a, b = sorted((i, j))
        runs[a:b + 1] = [[runs[a][0], runs[b][1], runs[j][2]]]
        if join_equal:
            joined = [runs[0]]
            for r in runs[1:]:
                if r[2] == joined[-1][2]:
                    joined[-1][1] = r[1]
                else:
                    joined.append(r)
            runs = joined
    return runs


def width_clusters(channel, spacing: float, min_length: float | None = None,
                   widths: np.ndarray | None = None) -> list[Span]:
    """Spans of the reach, each with one pass count k that holds the spacing at every station of it.

    Each station needs ceil(width / spacing) lanes; the reach is cut where that need steps, into spans
    at least min_length long (default 5 mean widths, so k does not flicker), each with the lanes its widest
    station needs (lanes_needed). Of all such cuttings the one whose spans cost least is taken: a span
    costs k x (its length + CLUSTER_TURN_WIDTHS mean widths), its lanes and their turns (cutting_cost), so
    a short widening gets a span of its own where raising its neighbour's count for the widening's sake
    would cost more lanes than the turns of one more span. `widths` (default the water's) are what the
    counts read: a depth layout's lanes needed x spacing."""
    check_spacing(spacing)
    s, w = channel.s, channel.width
    lw = w if widths is None else np.asarray(widths, float)
    min_length = float(min_length if min_length is not None else 5.0 * float(np.mean(w)))
    need = np.maximum(1, np.ceil(lw / spacing - 1e-9)).astype(int)
    ends = cheapest_cutting(s, need, min_length, CLUSTER_TURN_WIDTHS * float(np.mean(w)))
    out = []
    for n, (a, b) in enumerate(zip(ends[:-1], ends[1:])):
        out.append(Span(s0=float(s[a]), s1=float(s[b]), k=int(need[a:b + 1].max()), index=n,
                        width=float(np.mean(w[a:b + 1]))))
    return out


def cheapest_cutting(s: np.ndarray, need: np.ndarray, min_length: float, turn_length: float) -> np.ndarray:
    """Station indices 0 = e_0 < ... < e_m = N - 1 cutting the stations into spans [e_i, e_i+1], each at least
    min_length long but for the first and the last (a reach's end sections flare where they are oblique to the
    flow: on a 300 m river at 25 m spacing the last 220 m flared to 700 m, 29 lanes, which would otherwise have
    raised 1.9 km from 13), of least total cost: per span, the most lanes any of its stations needs x (its
    length + turn_length). Cuts are tried where the need steps (a cut inside a run of one need moves to its
    end at no cost) and one or two least lengths off each step (where a span that must be at least that long
    round a short widening ends). A dynamic program over those candidates, each span's lanes a running
    maximum (numpy over the candidates below each)."""
    last = len(s) - 1
    steps = np.unique(np.r_[np.flatnonzero(np.diff(need)) + 1, np.flatnonzero(np.diff(need))])
    # and a least length or two off each step, where a span that must be that long round a step ends
    off = s[steps][:, None] + min_length * np.array([-2.0, -1.0, 1.0, 2.0])[None, :]
    near = np.searchsorted(s, off.ravel())
    cand = np.unique(np.r_[0, steps, np.clip(near, 0, last), np.clip(near - 1, 0, last), last])
    at = s[cand]
    # the most lanes of the stations from candidate r to r + 1, both included
    block = np.maximum.reduceat(need, cand[:-1]) if len(cand) > 1 else need[:1]
    block = np.maximum(block, need[cand[1:]]) if len(cand) > 1 else block
    best = np.full(len(cand), np.inf)
    came = np.zeros(len(cand), np.int64)
    best[0] = 0.0
    for j in range(1, len(cand)):
        lanes = np.maximum.accumulate(block[:j][::-1])[::-1]  # lanes[i]: the most from candidate i to j
        length = at[j] - at[:j]
        cost = best[:j] + lanes * (length + turn_length)
        allowed = (length >= min_length - 1e-9) | (np.arange(j) == 0) | (j == len(cand) - 1)
        cost = np.where(allowed, cost, np.inf)
        i = int(np.argmin(cost))
        best[j], came[j] = cost[i], i
    if not np.isfinite(best[-1]):
        return np.array([0, last])
    cuts = [len(cand) - 1]
    while cuts[-1] > 0:
        cuts.append(int(came[cuts[-1]]))
    return cand[cuts[::-1]]


# ---------------------------------------------------------------- meanders


@dataclass(frozen=True)
class BankVertices:
    """Vertices of one bank at the meander scale, their chainage and label (inner / outer / straight)."""

    side: str  # "left" | "right"
    xy: np.ndarray
    s: np.ndarray
    label: np.ndarray  # array of "inner" | "outer" | "straight"
    apex: np.ndarray  # (M, 2) intersection of the tangents at this vertex and the next


def bank_vertices(channel, scale: float | None = None, min_turn_deg: float = 4.0) -> list[BankVertices]:
    """The paper's meander test on both banks.

    Each bank (the directional contour) is smoothed at the meander scale, half the median width by
    default, so that bank noise makes no meanders, and sampled at that spacing. The tangents at
    consecutive vertices intersect on the water side of the bank at an inner bend and on the land
    side at an outer bend. The side is judged against the smoothed bank itself (the chord between
    the two vertices), so the smoothing, which pulls a bank towards its centre of curvature, cannot
    flip it. Turns under min_turn_deg are straight.
    """
    scale = float(scale or channel.median_width / 2.0)
    out = []
    for side, pts in (("left", channel.left_points), ("right", channel.right_points)):
        smooth = ndimage.gaussian_filter1d(pts, max(1.0, scale / channel.ds), axis=0, mode="nearest")
        arc = np.r_[0.0, np.cumsum(np.hypot(*np.diff(smooth, axis=0).T))]
        at = np.linspace(0, arc[-1], max(3, int(arc[-1] / scale) + 1))
        v = np.column_stack([np.interp(at, arc, smooth[:, 0]), np.interp(at, arc, smooth[:, 1])])
        station = np.interp(at, arc, channel.s)
        t = np.gradient(v, axis=0)
        t /= np.maximum(np.hypot(*t.T), 1e-12)[:, None]
        p, q, tp, tq = v[:-1], v[1:], t[:-1], t[1:]
        cross = tp[:, 0] * tq[:, 1] - tp[:, 1] * tq[:, 0]
        w = q - p
        with np.errstate(divide="ignore", invalid="ignore"):
            lam = (w[:, 0] * tq[:, 1] - w[:, 1] * tq[:, 0]) / cross
        apex = p + tp * lam[:, None]
        turn = np.degrees(np.abs(np.arcsin(np.clip(cross, -1, 1))))
        straight = (turn < min_turn_deg) | ~np.isfinite(lam)
        # which side of the chord p -> q the apex lies: left of it (> 0) or right (< 0)
        chord_side = np.sign(w[:, 0] * (apex - p)[:, 1] - w[:, 1] * (apex - p)[:, 0])
        water_side = -1.0 if side == "left" else 1.0  # looking downstream, the water is right of the left bank
        inner = chord_side == water_side
        label = np.where(straight, "straight", np.where(inner, "inner", "outer"))
        out.append(BankVertices(side=side, xy=0.5 * (p + q), s=0.5 * (station[:-1] + station[1:]), label=label,
                                apex=apex))
    return out


def meander_segments(channel, min_length: float | None = None, vertices: list[BankVertices] | None = None) -> list[Span]:
    """Spans of one bend each, split where the inner bank changes side (the crossings).

    Votes per station from both banks' vertex labels (left inner or right outer: a left bend),
    smoothed over a width; runs shorter than min_length (default 2 median widths) join a neighbour.
    """
    vertices = vertices or bank_vertices(channel)
    s = channel.s
    vote = np.zeros(len(s))
    weight = np.zeros(len(s))
    for bank in vertices:
        sign = np.where(bank.label == "inner", 1.0, np.where(bank.label == "outer", -1.0, 0.0))
        if bank.side == "right":
            sign = -sign
        idx = np.clip(np.searchsorted(s, bank.s), 0, len(s) - 1)
        np.add.at(vote, idx, sign)
        np.add.at(weight, idx, 1.0)
    sigma = max(1.0, channel.median_width / channel.ds)
    vote = ndimage.gaussian_filter1d(vote, sigma, mode="nearest")
    side = np.sign(vote).astype(int)
    # a straight stretch belongs to the bend before it
    for i in range(1, len(side)):
        if side[i] == 0:
            side[i] = side[i - 1]
    if side[0] == 0:
        nz = side[side != 0]
        side[:] = np.where(side == 0, nz[0] if len(nz) else LEFT_INNER, side)
    min_length = float(min_length if min_length is not None else 2.0 * channel.median_width)

    def shorter(runs, lengths, i):
        return i - 1 if lengths[i - 1] <= lengths[i + 1] else i + 1

    runs = merge_short_runs(s, station_runs(side), min_length, shorter, join_equal=True)
    runs = bends_off_islands(channel, runs)
    w = channel.width
    return [Span(s0=float(s[a]), s1=float(s[b]) if b < len(s) else float(s[-1]), k=0, index=n, side=sd,
                 width=float(np.mean(w[a:b]))) for n, (a, b, sd) in enumerate(runs)]


def bends_off_islands(channel, runs: list[list[int]]) -> list[list[int]]:
    """Runs [start, stop, side] of stations whose shared ends are moved off mid-channel islands: a
    crossing or a turn at an island would lose the lanes the island breaks there."""
    margin = ISLAND_MARGIN_WIDTHS * channel.median_width
    islands = island_spans(channel, margin)
    if len(runs) < 2 or not len(islands):
        return runs
    s = channel.s
    runs = [list(r) for r in runs]
    for n in range(1, len(runs)):
        lo = s[runs[n - 1][0]] + margin
        hi = s[min(runs[n][1], len(s) - 1)] - margin
        moved = off_islands([s[runs[n][0]]], islands, lo, hi)
        if moved:
            k = int(np.clip(np.searchsorted(s, moved[0]), runs[n - 1][0] + 1, runs[n][1] - 1))
            runs[n - 1][1] = runs[n][0] = k
    return runs


def island_spans(channel, margin: float) -> np.ndarray:
    """(I, 2) chainage spans of the islands inside the reach's water, widened by margin each way."""
    rings = [np.asarray(ring.coords) for poly in polygons_of(channel.water) for ring in poly.interiors]
    if not rings:
        return np.empty((0, 2))
    spans = np.array([[s.min(), s.max()] for s in (channel.to_sn(r)[0] for r in rings)])
    return spans + [-margin, margin]


def off_islands(cuts: np.ndarray, islands: np.ndarray, lo: float, hi: float) -> list[float]:
    """The cuts, those on an island's span moved to its nearer end (a turn or a crossing at an island
    would lose the lanes it breaks) and dropped when that leaves [lo, hi]; duplicates merged."""
    out = set()
    for c in np.asarray(cuts, float):
        moved = c
        for a, b in islands:
            if a < moved < b:
                moved = a if moved - a < b - moved else b
        if moved == c or lo <= moved <= hi:
            out.add(float(moved))
    return sorted(out)
