"""Survey lines a vehicle and a sonar operator can use: whole, smooth, without hops.

Stage 4b, after the passes are placed (passes.py) and before the route joins them (route.py):
- whole: the pieces a lane is cut into where it grazes the clearance are joined back up wherever the
  lane stays on the water that transits may use, so a pass is one line, not a string of slivers;
- no hops: waypoints closer than MIN_HOP (1 m; ArduPilot Rover's WP_RADIUS is 3 m) are dropped;
- smooth: no heading change above MAX_TURN_DEG between consecutive segments and no radius through
  three consecutive waypoints below the turn radius, unless the river bends tighter there.
The metrics the tests and the benchmark report are here too.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
import shapely.ops
from scipy import ndimage

from ..options import MIN_TURN_RADIUS  # the boat's one turn radius: lines are smoothed to it

MIN_HOP = 1.0  # m: closer waypoints are one waypoint to an autopilot
WP_RADIUS = 3.0  # m: ArduPilot Rover's default WP_RADIUS, within which a waypoint counts as reached
MIN_LINE = 10.0  # m: the shortest survey line a plan lays where a lane is cut (by the clearance, an island,
# shallow water); a shorter piece is no line a helm can hold or a sonar operator can log (WP_RADIUS is 3 m)
MAX_TURN_DEG = 30.0  # largest heading change between consecutive segments inside a survey line


def segment_lengths(xy: np.ndarray) -> np.ndarray:
    return np.hypot(*np.diff(np.asarray(xy, float), axis=0).T)


def heading_changes(xy: np.ndarray) -> np.ndarray:
    """Absolute heading change (degrees) at every interior vertex of a polyline."""
    d = np.diff(np.asarray(xy, float), axis=0)
    if len(d) < 2:
        return np.empty(0)
    h = np.arctan2(d[:, 1], d[:, 0])
    turn = np.angle(np.exp(1j * np.diff(h)))
    return np.degrees(np.abs(turn))


def turn_radii(xy: np.ndarray) -> np.ndarray:
    """Radius of the circle through each three consecutive vertices (inf where they are collinear)."""
    xy = np.asarray(xy, float)
    if len(xy) < 3:
        return np.empty(0)
    a, b, c = xy[:-2], xy[1:-1], xy[2:]
    ab, bc, ca = (np.hypot(*(q - p).T) for p, q in ((a, b), (b, c), (c, a)))
    cross = np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        r = ab * bc * ca / (2.0 * cross)
    return np.where(cross > 1e-12, r, np.inf)


@dataclass(frozen=True)
class LineQuality:
    """What a helmsman would notice in a plan's survey lines."""

    lines: int
    shortest_m: float
    short_lines: int  # shorter than MIN_LINE (10 m)
    sharp_turns: int  # heading changes above MAX_TURN_DEG inside lines
    radius_p5_m: float  # 5th percentile of the radius through three consecutive waypoints
    shortest_hop_m: float  # closest consecutive waypoints inside a line

    def as_dict(self) -> dict:
        return {"survey_lines": self.lines, "shortest_survey_line_m": round(self.shortest_m, 1),
                "survey_lines_under_10_m": self.short_lines, "turns_over_30_deg": self.sharp_turns,
                "turn_radius_p5_m": round(self.radius_p5_m, 1), "shortest_hop_m": round(self.shortest_hop_m, 2)}


def line_quality(lines: list[np.ndarray]) -> LineQuality:
    lines = [np.asarray(c, float) for c in lines if len(c) >= 2]
    if not lines:
        return LineQuality(0, 0.0, 0, 0, float("inf"), float("inf"))
    lengths = np.array([segment_lengths(c).sum() for c in lines])
    turns = np.concatenate([heading_changes(c) for c in lines])
    radii = np.concatenate([turn_radii(c) for c in lines])
    hops = np.concatenate([segment_lengths(c) for c in lines])
    return LineQuality(
        lines=len(lines), shortest_m=float(lengths.min()), short_lines=int((lengths < MIN_LINE).sum()),
        sharp_turns=int((turns > MAX_TURN_DEG).sum()),
        radius_p5_m=float(np.percentile(radii, 5)) if len(radii) else float("inf"),
        shortest_hop_m=float(hops.min()))


# ---------------------------------------------------------------- making lines whole and smooth

def smooth_line(xy: np.ndarray, radius: float) -> np.ndarray:
    """The line resampled densely and Gaussian-smoothed over half the turn radius along its length.

    Pixel steps, notches and the station-to-station jitter of ragged banks go; a river bend of radius
    R moves inward by about (radius / 2)^2 / (2 R), 0.3 m for R = 100 m at the default radius. The
    ends stay where they were (odd reflection about them keeps the line's direction there).
    """
    xy = np.asarray(xy, float)
    if radius <= 0 or len(xy) < 3:
        return xy
    line = shapely.LineString(xy)
    step = float(np.clip(radius / 6.0, 0.5, 5.0))
    n = max(3, int(np.ceil(line.length / step)) + 1)
    dense = shapely.get_coordinates(shapely.line_interpolate_point(line, np.linspace(0.0, line.length, n)))
    sigma = 0.5 * radius / step
    pad = min(n - 1, int(np.ceil(4 * sigma)))
    padded = np.pad(dense, ((pad, pad), (0, 0)), mode="reflect", reflect_type="odd")
    smooth = ndimage.gaussian_filter1d(padded, sigma, axis=0, mode="nearest")[pad:pad + n]
    smooth[0], smooth[-1] = xy[0], xy[-1]
    return smooth


def smooth_many_in_frame(xys: list, channel, radius: float, sns: list) -> list[np.ndarray]:
    """Lines along the channel with the wiggle of their offsets across the channel smoothed away (as
    smooth_line, over half the turn radius), the channel's own bends kept: pixel steps and bank jitter
    go, and a lane is not pulled inside a bend. Lines that do not run along the channel (ties, T-cover
    lines, crossings that turn back) are smoothed in the plane. sns: the lines' channel.to_sn (or None
    each). The offsets of many lines are filtered in one call and mapped back in one (the same numbers
    as one by one)."""
    xys = [np.asarray(xy, float) for xy in xys]
    out: list = [xy if radius <= 0 or len(xy) < 3 else None for xy in xys]
    busy = [i for i, line in enumerate(out) if line is None]
    runs = []  # (index, line, its (s, n) resampled along the channel)
    if busy:
        sns = [channel.to_sn(xys[i]) if sns[i] is None else sns[i] for i in busy]
        for i, samples in zip(busy, _frame_samples_many([xys[i] for i in busy], sns, radius)):
            if samples is None:
                out[i] = smooth_line(xys[i], radius)
            else:
                runs.append((i, xys[i], samples))
    step = float(np.clip(radius / 6.0, 0.5, 5.0))
    sigma = 0.5 * radius / step
    full = int(np.ceil(4 * sigma))
    whole = [r for r in runs if len(r[2][1]) - 1 >= full]  # padded by the filter's reach: filtered together
    for group in [whole] + [[r] for r in runs if len(r[2][1]) - 1 < full]:
        if group:
            for (i, xy, _), line in zip(group, _filtered_offsets(group, channel, sigma, full)):
                line[0], line[-1] = xy[0], xy[-1]
                out[i] = line
    return out


def _frame_samples_many(xys: list, sns: list, radius: float) -> list:
    """Per line (of 3 points or more): (s, n, plane points) resampled evenly along the channel, or None where
    it does not run along it (it turns back, or runs more across than along). All of them end to end in a
    few numpy calls: np.linspace's and np.interp's arithmetic done per sample (their numbers, bit for bit)."""
    sizes = np.array([len(xy) for xy in xys], np.int64)
    start, count = run_starts(sizes), len(xys)
    xy = np.concatenate(xys)
    s = np.concatenate([np.asarray(sn[0], float) for sn in sns])
    n = np.concatenate([np.asarray(sn[1], float) for sn in sns])
    owner = np.repeat(np.arange(count), sizes)
    within = owner[1:] == owner[:-1]
    ds, seg_owner = np.diff(s)[within], owner[:-1][within]
    ascending = np.bincount(seg_owner, weights=~(ds > 0), minlength=count) == 0
    descending = np.bincount(seg_owner, weights=~(ds < 0), minlength=count) == 0
    first, last = s[start[:-1]], s[start[1:] - 1]
    run = np.abs(last - first)
    length = np.bincount(seg_owner, weights=np.hypot(*np.diff(xy, axis=0)[within].T), minlength=count)
    ok = np.flatnonzero((ascending | descending) & ~(run < 0.5 * length))
    out: list = [None] * count
    if not len(ok):
        return out
    step = float(np.clip(radius / 6.0, 0.5, 5.0))
    m = np.maximum(3, np.ceil(run[ok] / step).astype(np.int64) + 1)
    q_start = run_starts(m)
    q_line = np.repeat(np.arange(len(ok)), m)
    k = (np.arange(q_start[-1]) - q_start[q_line]).astype(float)
    line = ok[q_line]
    q = k * ((last[ok] - first[ok]) / (m - 1))[q_line] + first[line]  # np.linspace: k * step + start, then the end
    q[q_start[1:] - 1] = last[ok]
    local = np.arange(len(s)) - start[owner]
    order = np.where(ascending[owner], np.arange(len(s)), start[owner] + sizes[owner] - 1 - local)
    xp = s[order]
    right = np.empty(len(q), np.int64)  # searchsorted(xp, q, "right") within each line
    for t, i in enumerate(ok):
        right[q_start[t]:q_start[t + 1]] = np.searchsorted(xp[start[i]:start[i + 1]], q[q_start[t]:q_start[t + 1]], "right")
    below, beyond = right == 0, right >= sizes[line]
    j = start[line] + np.clip(right - 1, 0, sizes[line] - 2)  # the segment's first point (np.interp's j)
    on_point = xp[j] == q
    dense = []
    for values in (n[order], xy[order, 0], xy[order, 1]):
        with np.errstate(invalid="ignore", divide="ignore"):
            slope = (values[j + 1] - values[j]) / (xp[j + 1] - xp[j])
            v = slope * (q - xp[j]) + values[j]
        v = np.where(on_point, values[j], v)
        v = np.where(below, values[start[line]], np.where(beyond, values[start[line] + sizes[line] - 1], v))
        dense.append(v)
    cuts = q_start[1:-1]
    for i, ds_, dn, ax, ay in zip(ok, np.split(q, cuts), *(np.split(v, cuts) for v in dense)):
        out[i] = (ds_, dn, np.column_stack([ax, ay]))
    return out


def _filtered_offsets(group, channel, sigma: float, full: int) -> list[np.ndarray]:
    """The lines of a group with their offsets Gaussian-filtered: each padded by odd reflection (by the
    filter's reach, or its length less one), the padded runs side by side in one filter call."""
    sizes = np.array([len(g[2][1]) for g in group], np.int64)
    pads = np.minimum(sizes - 1, full)
    dense_s = np.concatenate([g[2][0] for g in group])
    dense_n = np.concatenate([g[2][1] for g in group])
    smooth = ndimage.gaussian_filter1d(odd_padded(dense_n, sizes, pads), sigma, mode="nearest")
    starts = run_starts(sizes + 2 * pads)
    owner = np.repeat(np.arange(len(group)), sizes)
    smooth_n = smooth[starts[owner] + pads[owner] + np.arange(len(dense_n)) - run_starts(sizes)[owner]]
    moved = np.concatenate([g[2][2] for g in group]) + channel.to_xy(dense_s, smooth_n) - channel.to_xy(dense_s, dense_n)
    return np.split(moved, np.cumsum([len(g[2][0]) for g in group])[:-1])


def run_starts(sizes) -> np.ndarray:
    """Where each of runs of these sizes laid end to end starts, and (last) where the last one ends."""
    return np.concatenate(([0], np.cumsum(sizes))).astype(np.int64)


def odd_padded(values: np.ndarray, sizes: np.ndarray, pads: np.ndarray) -> np.ndarray:
    """Runs of `values` laid end to end, each padded by odd reflection about its ends by its pad (at most
    its size less one): np.pad(run, pad, mode="reflect", reflect_type="odd") of each, end to end."""
    out_sizes = sizes + 2 * pads
    owner = np.repeat(np.arange(len(sizes)), out_sizes)
    pos = np.arange(int(out_sizes.sum())) - run_starts(out_sizes)[owner]
    p, m, first = pads[owner], sizes[owner], run_starts(sizes)[owner]
    left, right = pos < p, pos >= p + m
    source = first + np.where(left, p - pos, np.where(right, 2 * m + p - 2 - pos, pos - p))
    edge = values[np.where(left, first, first + m - 1)]
    return np.where(left | right, 2 * edge - values[source], values[source])


def whole_pieces(line: shapely.LineString, pieces: list[np.ndarray], joinable) -> list[np.ndarray]:
    """Join consecutive pieces of one lane where the lane between them stays in `joinable` water.

    A lane grazing the clearance of a ragged bank is cut into slivers; where the boat may drive the
    lane between them anyway (the water transits use), the lane is one survey line again (and
    `off_banks` then moves it out of the clearance).
    """
    if len(pieces) < 2:
        return pieces
    ends = shapely.line_locate_point(line, shapely.points([p[-1] for p in pieces[:-1]]))
    starts = shapely.line_locate_point(line, shapely.points([p[0] for p in pieces[1:]]))
    gaps = [shapely.ops.substring(line, a, b) for a, b in zip(ends, starts)]
    join = shapely.covers(joinable, gaps) & (starts >= ends)
    out = [pieces[0]]
    for gap, joined, piece in zip(gaps, join, pieces[1:]):
        if joined:
            out[-1] = dedupe(np.vstack([out[-1], shapely.get_coordinates(gap), piece]))
        else:
            out.append(piece)
    return out


def off_banks(xy: np.ndarray, channel, safe, banks, clearance: float, radius: float) -> np.ndarray:
    """A dense line moved across the channel, towards its middle, where it leaves the `safe` water
    nearer one of the `banks` (the river's outer shores, not islands) than `clearance`; the shift grows
    and fades smoothly over half the turn radius. Near an island it stays (and is cut there)."""
    xy = np.asarray(xy, float)
    for _ in range(3):  # moving across a section gains less than the shift where the bank is oblique
        outside = ~shapely.contains_xy(safe, xy[:, 0], xy[:, 1])
        if len(xy) < 3 or not outside.any():
            break
        xy = _shifted_off(xy, outside, channel, banks, clearance, radius)
    return xy


def _shifted_off(xy, outside, channel, banks, clearance: float, radius: float) -> np.ndarray:
    x0, y0 = xy[outside].min(axis=0) - 2 * clearance
    x1, y1 = xy[outside].max(axis=0) + 2 * clearance
    banks = shapely.clip_by_rect(banks, x0, y0, x1, y1)
    deficit = np.zeros(len(xy))
    deficit[outside] = np.clip(np.nan_to_num(clearance - shapely.distance(banks, shapely.points(xy[outside]))), 0.0, None)
    step = max(float(np.median(segment_lengths(xy))), 1e-3)
    sigma = max(1.0, 0.5 * max(radius, step) / step)
    shift = ndimage.maximum_filter1d(deficit, int(2 * np.ceil(2 * sigma) + 1), mode="nearest")
    shift = ndimage.gaussian_filter1d(shift, sigma, mode="nearest")
    s, n = channel.to_sn(xy)
    moved = channel.to_xy(s, n - np.sign(n) * np.minimum(shift, np.abs(n))) - channel.to_xy(s, n)
    return xy + np.nan_to_num(moved)


def keeps_clearance(line: shapely.LineString, safe, shores, clearance: float, step: float = 0.5) -> bool:
    """Whether the line keeps `clearance` (>= 0) from the `shores`, looked up only about where it leaves
    `safe` (sampled every `step` m; a whole river's shores are large)."""
    if clearance <= 0 or shapely.contains_properly(safe, line):  # every sample inside: no look-up (most lanes)
        return True
    points = shapely.segmentize(line, step).coords
    xy = np.asarray(points, float)
    outside = xy[~shapely.contains_xy(safe, xy[:, 0], xy[:, 1])]
    if not len(outside):
        return True
    pad = 2 * clearance + step  # a single point outside is a rectangle still
    (x0, y0), (x1, y1) = outside.min(axis=0) - pad, outside.max(axis=0) + pad
    near = shapely.clip_by_rect(shores, x0, y0, x1, y1)
    return bool(np.nan_to_num(shapely.distance(near, line), nan=np.inf) >= clearance - 1e-6)


def thin_line(xy: np.ndarray, tolerance: float, max_turn: float = MAX_TURN_DEG) -> np.ndarray:
    """Douglas-Peucker within `tolerance`, then vertices put back where a kept vertex turns more than
    `max_turn` degrees (a bend thinned to a few long chords), as long as the dense line has them."""
    return thin_lines([xy], tolerance, max_turn)[0]


def thin_lines(lines: list, tolerance: float, max_turn: float = MAX_TURN_DEG) -> list[np.ndarray]:
    """thin_line of many lines, all of them end to end: their Douglas-Peucker in one shapely call (GEOS
    simplifies each alone: the same vertices as one call a line; each vertex carries its index as z, which
    GEOS keeps with it and does not read), the turns put back on all at once."""
    xys = dedupe_many([np.asarray(xy, float) for xy in lines])
    busy = [i for i, xy in enumerate(xys) if len(xy) >= 3] if tolerance > 0 else []
    if not busy:
        return xys
    sizes = np.array([len(xys[i]) for i in busy], np.int64)
    start = run_starts(sizes)
    xy = np.concatenate([xys[i] for i in busy])
    owner = np.repeat(np.arange(len(busy)), sizes)
    numbered = np.column_stack([xy, np.arange(len(xy)) - start[owner]])
    thinned = shapely.simplify(shapely.linestrings(numbered, indices=owner), tolerance, preserve_topology=False)
    kept, kept_owner = shapely.get_coordinates(thinned, include_z=True, return_index=True)
    chosen = np.zeros(len(xy), bool)
    chosen[start[kept_owner] + kept[:, 2].astype(np.int64)] = True
    chosen[start[:-1]] = chosen[start[1:] - 1] = True
    _put_back_turns(xy, owner, chosen, max_turn)
    for i, line in zip(busy, np.split(xy[chosen], np.cumsum(np.bincount(owner[chosen], minlength=len(busy)))[:-1])):
        xys[i] = line
    return xys


def linestrings_of(xys: list) -> np.ndarray:
    """Shapely line strings of many (n_i >= 2, 2) arrays, made in one call."""
    return shapely.linestrings(np.concatenate(xys), indices=np.repeat(np.arange(len(xys)), [len(xy) for xy in xys]))


def _put_back_turns(xy: np.ndarray, owner: np.ndarray, chosen: np.ndarray, max_turn: float) -> None:
    """Lines end to end (owner: each vertex's line) thinned to the `chosen` vertices: where a chosen vertex
    turns more than max_turn, the dense vertices halfway to its chosen neighbours are chosen too, again
    until none is left to choose (updates `chosen`)."""
    while True:
        index = np.flatnonzero(chosen)
        line = owner[index]
        one_line = (line[:-2] == line[1:-1]) & (line[1:-1] == line[2:])
        sharp = np.flatnonzero(one_line & (heading_changes(xy[index]) > max_turn)) + 1
        if not len(sharp):
            return
        halves = np.concatenate([(index[sharp - 1] + index[sharp]) // 2, (index[sharp] + index[sharp + 1]) // 2])
        new = halves[~chosen[halves]]
        if not len(new):
            return
        chosen[new] = True


def drop_hops(xy: np.ndarray, min_hop: float = MIN_HOP) -> np.ndarray:
    """Drop waypoints closer than `min_hop` to the one before (the end points stay)."""
    return drop_hops_many([xy], min_hop)[0]


def tidy_pieces(pieces: list[np.ndarray], tolerance: float, min_length: float) -> list[np.ndarray]:
    """Each piece thinned (turn-aware), without hops, and only those at least `min_length` long."""
    return tidy_many([pieces], tolerance, min_length)[0]


def tidy_many(groups: list[list[np.ndarray]], tolerance: float, min_length) -> list[list[np.ndarray]]:
    """tidy_pieces of many lists of pieces, all of them end to end; min_length: one for all, or one per group."""
    tidied = drop_hops_many(thin_lines([p for pieces in groups for p in pieces], tolerance))
    min_length = np.repeat(np.broadcast_to(np.asarray(min_length, float), (len(groups),)), [len(g) for g in groups])
    sizes = np.array([len(p) for p in tidied], np.int64)
    long = np.zeros(len(tidied), bool)
    if (sizes >= 2).any():
        lines = [p for p in tidied if len(p) >= 2]
        owner = np.repeat(np.arange(len(lines)), [len(p) for p in lines])
        xy = np.concatenate(lines)
        within = owner[1:] == owner[:-1]
        length = np.bincount(owner[:-1][within], weights=np.hypot(*np.diff(xy, axis=0)[within].T), minlength=len(lines))
        long[sizes >= 2] = length >= min_length[sizes >= 2]
    return _regrouped(groups, tidied, long)


def _regrouped(groups: list[list], flat: list, keep: np.ndarray) -> list[list]:
    """The flat list cut back into the groups' sizes, only those kept."""
    out, at = [], 0
    for pieces in groups:
        out.append([p for p, ok in zip(flat[at:at + len(pieces)], keep[at:at + len(pieces)]) if ok])
        at += len(pieces)
    return out


def dedupe_many(xys: list) -> list[np.ndarray]:
    """dedupe of many lines, all of them end to end (a line of fewer than 2 points as it is)."""
    busy = [i for i, xy in enumerate(xys) if len(xy) >= 2]
    if not busy:
        return list(xys)
    xy = np.concatenate([xys[i] for i in busy])
    owner = np.repeat(np.arange(len(busy)), [len(xys[i]) for i in busy])
    keep = np.ones(len(xy), bool)
    keep[1:] = (owner[1:] != owner[:-1]) | (np.hypot(*np.diff(xy, axis=0).T) > 1e-9)
    out = list(xys)
    for i, line in zip(busy, np.split(xy[keep], np.cumsum(np.bincount(owner[keep], minlength=len(busy)))[:-1])):
        out[i] = line
    return out


def drop_hops_many(xys: list, min_hop: float = MIN_HOP) -> list[np.ndarray]:
    """drop_hops of many lines, all of them end to end: rounds of dropping every other waypoint of a run closer
    than min_hop (never two neighbours at once, never a line's ends) until none is left, each line's rounds its own."""
    xys = [np.asarray(xy, float) for xy in xys]
    busy = [i for i, xy in enumerate(xys) if len(xy) > 2]
    if not busy:
        return xys
    xy = np.concatenate([xys[i] for i in busy])
    owner = np.repeat(np.arange(len(busy)), [len(xys[i]) for i in busy])
    alive = np.ones(len(xy), bool)
    while True:
        index = np.flatnonzero(alive)
        line = owner[index]
        same = line[:-1] == line[1:]
        many = np.bincount(line, minlength=len(busy))[line] > 2  # a line of two points keeps both
        short = np.flatnonzero(same & many[:-1] & (np.hypot(*np.diff(xy[index], axis=0).T) < min_hop))
        next_is_end = np.r_[line[2:] != line[1:-1], True][short]  # the point after the short segment ends its line
        drop = np.where(next_is_end, short, short + 1)
        drop = drop[np.r_[True, line[1:] != line[:-1]][drop] == False]  # never the first point of a line
        if not len(drop):
            break
        drop = drop[np.concatenate(([True], np.diff(drop) > 1))]  # never two neighbours at once
        alive[index[drop]] = False
    for i, line in zip(busy, np.split(xy[alive], np.cumsum(np.bincount(owner[alive], minlength=len(busy)))[:-1])):
        xys[i] = line
    return xys


def dedupe(xy: np.ndarray) -> np.ndarray:
    """The line without consecutive points closer than a nanometre."""
    return dedupe_many([xy])[0]


def short_lines_as_transits(legs: list, max_deviation: float) -> list:
    """The legs with every survey line shorter than MIN_LINE as the vehicle gets it (thinned as
    mission.thin.route_from_plan thins it) driven as a transit instead, joined to the transits beside it.
    The boat still drives it (the coverage stays); it is no line in the LNW, GPX or KML: what is left of
    a lane where the route moved its start onto the boat, an M-cover crossing of a narrow river (3.9-7.3 m
    on 10-23 m synthetic rivers), an optimal ramp or zone between transits (8.7 m on the Congaree at
    --min-depth 1)."""
    from ..mission.thin import POSITION_GRID_M
    from .plan import SURVEY, TRANSIT, Leg

    survey = [n for n, leg in enumerate(legs) if leg.kind == SURVEY]
    if not survey:
        return list(legs)
    thinned = thin_lines([legs[n].coords for n in survey], max(max_deviation - POSITION_GRID_M, 0.0))
    short = {n for n, xy in zip(survey, thinned) if segment_lengths(xy).sum() < MIN_LINE}
    if not short:
        return list(legs)
    out, joining = [], False
    for n, leg in enumerate(legs):
        if n in short or (joining and leg.kind == TRANSIT):
            if out and out[-1].kind == TRANSIT:
                out[-1] = Leg(kind=TRANSIT, coords=dedupe(np.vstack([out[-1].coords, leg.coords])))
            else:
                out.append(Leg(kind=TRANSIT, coords=np.asarray(leg.coords, float)))
            joining = n in short
        else:
            out.append(leg)
            joining = False
    return out


def plan_line_quality(plan) -> LineQuality:
    """line_quality of a plan's survey lines (and ties) as the vehicle gets them (thinned waypoints)."""
    from ..mission.thin import route_from_plan

    route = route_from_plan(plan, plan.design.max_deviation)
    return line_quality([xy for xy, leg in zip(route.legs_xy, plan.legs) if leg.kind != "transit"])


def tight_turns(plan, channel, radius: float) -> list[str]:
    """Warnings naming where a survey line turns tighter than `radius` (where the river itself bends so)."""
    if radius <= 0:
        return []
    where = []
    for leg in plan.legs:
        xy = np.asarray(leg.coords, float)
        if leg.kind == "transit" or len(xy) < 3:
            continue
        steps = segment_lengths(xy)
        # a vertex within ArduPilot's WP_RADIUS of its neighbour is passed, not steered round
        steered = np.minimum(steps[:-1], steps[1:]) >= WP_RADIUS
        tight = np.flatnonzero((turn_radii(xy) < radius) & steered) + 1
        if len(tight):
            s = channel.to_sn(xy[tight])[0]
            bend = 1.0 / np.maximum(np.abs(channel.at(s, "curvature")), 1e-9)
            where += [f"{a:.0f} m (river bend radius {b:.0f} m)" for a, b in zip(s, bend)]
    if not where:
        return []
    return [f"survey lines turn tighter than --min-turn-radius {radius:g} m where they follow the river at "
            f"{len(where)} waypoints, chainage {', '.join(where[:5])}{' ...' if len(where) > 5 else ''}"]
