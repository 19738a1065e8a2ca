"""Segments of the reach: width clusters (L-cover) and meander segments (M-cover).

Stage 3. Each segment is a span [s0, s1] of chainage with its pass count and labels.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from ..errors import RiverCoverError
from ..geo.river import polygons_of

LEFT_INNER, RIGHT_INNER, STRAIGHT = 1, -1, 0
# A cluster or segment gets the fewest passes whose strips span this share of its water; the plan's
# swath (with its turns and crossings) then covers 97% or more of the reach.
COVERAGE_TARGET = 0.96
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


def passes_needed(widths: np.ndarray, spacing: float, target: float = COVERAGE_TARGET) -> int:
    """Fewest passes k whose strips (k x spacing wide) cover `target` of the water across these stations."""
    widths = np.asarray(widths, float)
    total = widths.sum()
    k_max = int(np.ceil(widths.max() / spacing))
    for k in range(1, k_max + 1):
        if np.minimum(widths, k * spacing).sum() >= target * total:
            return k
    return max(k_max, 1)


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


def width_clusters(channel, spacing: float, min_length: float | None = None, target: float | None = None,
                   widths: np.ndarray | None = None) -> list[Span]:
    """Spans of about the same width, each with one pass count k.

    Stations get k = ceil(width / spacing); runs of equal k shorter than min_length (default 5 mean
    widths) are merged into the neighbour whose width is closer, so k does not flicker; each
    cluster's k is then the fewest passes covering `target` of its water. `widths` (default the
    water's) are what the pass counts read: a depth layout's lanes needed x spacing.
    """
    check_spacing(spacing)
    s, w = channel.s, channel.width
    lw = w if widths is None else np.asarray(widths, float)
    ds = channel.ds
    min_length = float(min_length if min_length is not None else 5.0 * float(np.mean(w)))
    smooth = ndimage.gaussian_filter1d(lw, max(1.0, np.mean(w) / ds), mode="nearest")
    k_station = np.maximum(1, np.ceil(smooth / spacing)).astype(int)

    def closer_in_width(runs, lengths, i):
        mean = [float(np.mean(lw[r[0]:r[1]])) for r in runs[i - 1:i + 2]]
        return i - 1 if abs(mean[0] - mean[1]) <= abs(mean[2] - mean[1]) else i + 1

    runs = merge_short_runs(s, station_runs(k_station), min_length, closer_in_width, join_equal=False)
    spans = []
    for r in runs:
        k = passes_needed(lw[r[0]:r[1]], spacing, target or COVERAGE_TARGET)
        if spans and spans[-1][2] == k:
            spans[-1][1] = r[1]
        else:
            spans.append([r[0], r[1], k])
    out = []
    for n, (a, b, k) in enumerate(spans):
        s0 = float(s[a])
        s1 = float(s[b]) if b < len(s) else float(s[-1])
        out.append(Span(s0=s0, s1=s1, k=k, index=n, width=float(np.mean(w[a:b]))))
    return out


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
