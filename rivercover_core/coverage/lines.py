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
from scipy.spatial import cKDTree

from ..options import MIN_TURN_RADIUS  # the boat's one turn radius: lines are smoothed to it

MIN_HOP = 1.0  # m: closer waypoints are one waypoint to an autopilot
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
    short_lines: int  # shorter than 10 m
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
        lines=len(lines), shortest_m=float(lengths.min()), short_lines=int((lengths < 10.0).sum()),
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
    out: list = [None] * len(xys)
    runs = []  # (index, line, its (s, n) resampled along the channel)
    for i, (xy, sn) in enumerate(zip(xys, sns)):
        xy = np.asarray(xy, float)
        if radius <= 0 or len(xy) < 3:
            out[i] = xy
            continue
        samples = _frame_samples(xy, channel.to_sn(xy) if sn is None else sn, radius)
        if samples is None:
            out[i] = smooth_line(xy, radius)
        else:
            runs.append((i, xy, samples))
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


def _frame_samples(xy: np.ndarray, sn, radius: float):
    """(s, n, plane points) of a line resampled evenly along the channel, or None where it does not run
    along it (it turns back, or runs more across than along)."""
    s, n = sn
    ds = np.diff(s)
    ascending = bool(np.all(ds > 0))
    if not (ascending or np.all(ds < 0)) or abs(s[-1] - s[0]) < 0.5 * segment_lengths(xy).sum():
        return None
    step = float(np.clip(radius / 6.0, 0.5, 5.0))
    order = slice(None) if ascending else slice(None, None, -1)  # what argsort gives a strictly monotonic s
    dense_s = np.linspace(s[0], s[-1], max(3, int(np.ceil(abs(s[-1] - s[0]) / step)) + 1))
    s_up, x_up, y_up = s[order], xy[order, 0], xy[order, 1]
    dense_n = np.interp(dense_s, s_up, n[order])
    along = np.column_stack([np.interp(dense_s, s_up, x_up), np.interp(dense_s, s_up, y_up)])
    return dense_s, dense_n, along


def _filtered_offsets(group, channel, sigma: float, full: int) -> list[np.ndarray]:
    """The lines of a group with their offsets Gaussian-filtered: each padded by odd reflection (by the
    filter's reach, or its length less one), the padded runs side by side in one filter call."""
    pads = [min(len(g[2][1]) - 1, full) for g in group]
    padded = [np.pad(g[2][1], pad, mode="reflect", reflect_type="odd") for g, pad in zip(group, pads)]
    smooth = ndimage.gaussian_filter1d(np.concatenate(padded), sigma, mode="nearest")
    starts = np.cumsum([0] + [len(p) for p in padded])
    smooth_n = np.concatenate([smooth[a + pad:a + pad + len(g[2][1])] for g, a, pad in zip(group, starts, pads)])
    dense_s = np.concatenate([g[2][0] for g in group])
    dense_n = np.concatenate([g[2][1] for g in group])
    moved = np.concatenate([g[2][2] for g in group]) + channel.to_xy(dense_s, smooth_n) - channel.to_xy(dense_s, dense_n)
    return np.split(moved, np.cumsum([len(g[2][0]) for g in group])[:-1])


def smooth_stations(polylines: np.ndarray, radius_in_stations: float) -> np.ndarray:
    """(P, n, 2) polylines sampled once per station, smoothed over half the turn radius along each; the
    ends stay (the optimal planner's end zones, which meet other parts there)."""
    polylines = np.asarray(polylines, float)
    if polylines.shape[1] < 3 or radius_in_stations <= 0:
        return polylines
    sigma = 0.5 * radius_in_stations
    pad = min(polylines.shape[1] - 1, int(np.ceil(4 * sigma)))
    padded = np.pad(polylines, ((0, 0), (pad, pad), (0, 0)), mode="reflect", reflect_type="odd")
    smooth = ndimage.gaussian_filter1d(padded, sigma, axis=1, mode="nearest")[:, pad:pad + polylines.shape[1]]
    smooth[:, [0, -1]] = polylines[:, [0, -1]]
    return smooth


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
    """Whether the line keeps `clearance` from the `shores`, looked up only about where it leaves `safe`
    (sampled every `step` m; a whole river's shores are large)."""
    if shapely.contains_properly(safe, line):  # every sample inside: no look-up (most lanes)
        return True
    points = shapely.segmentize(line, step).coords
    xy = np.asarray(points, float)
    outside = xy[~shapely.contains_xy(safe, xy[:, 0], xy[:, 1])]
    if not len(outside):
        return True
    (x0, y0), (x1, y1) = outside.min(axis=0) - 2 * clearance, outside.max(axis=0) + 2 * clearance
    near = shapely.clip_by_rect(shores, x0, y0, x1, y1)
    return bool(np.nan_to_num(shapely.distance(near, line), nan=np.inf) >= clearance - 1e-6)


def thin_line(xy: np.ndarray, tolerance: float, max_turn: float = MAX_TURN_DEG) -> np.ndarray:
    """Douglas-Peucker within `tolerance`, then vertices put back where a kept vertex turns more than
    `max_turn` degrees (a bend thinned to a few long chords), as long as the dense line has them."""
    return thin_lines([xy], tolerance, max_turn)[0]


def thin_lines(lines: list, tolerance: float, max_turn: float = MAX_TURN_DEG) -> list[np.ndarray]:
    """thin_line of many lines, their Douglas-Peucker in one shapely call (GEOS simplifies each alone:
    the same vertices as one call a line)."""
    xys = [dedupe(np.asarray(xy, float)) for xy in lines]
    busy = [i for i, xy in enumerate(xys) if len(xy) >= 3] if tolerance > 0 else []
    if not busy:
        return xys
    geoms = linestrings_of([xys[i] for i in busy])
    coords, owner = shapely.get_coordinates(shapely.simplify(geoms, tolerance, preserve_topology=False), return_index=True)
    for i, kept in zip(busy, np.split(coords, np.searchsorted(owner, np.arange(1, len(busy))))):
        xys[i] = _turn_aware(xys[i], kept, max_turn)
    return xys


def linestrings_of(xys: list) -> np.ndarray:
    """Shapely line strings of many (n_i >= 2, 2) arrays, made in one call."""
    return shapely.linestrings(np.concatenate(xys), indices=np.repeat(np.arange(len(xys)), [len(xy) for xy in xys]))


def _turn_aware(xy: np.ndarray, kept: np.ndarray, max_turn: float) -> np.ndarray:
    """The simplified line's vertices `kept`, with dense vertices put back where it turns more than max_turn."""
    chosen = np.zeros(len(xy), bool)  # the kept vertices as a mask: the set operations below are its updates
    chosen[kept_vertices(xy, kept)] = True
    chosen[[0, -1]] = True
    index = np.flatnonzero(chosen)
    while True:
        sharp = np.flatnonzero(heading_changes(xy[index]) > max_turn) + 1
        if not len(sharp):
            return xy[index]
        halves = np.concatenate([(index[sharp - 1] + index[sharp]) // 2, (index[sharp] + index[sharp + 1]) // 2])
        new = halves[~chosen[halves]]
        if not len(new):
            return xy[index]
        chosen[new] = True
        index = np.flatnonzero(chosen)


def kept_vertices(xy: np.ndarray, kept: np.ndarray) -> np.ndarray:
    """Indices of the vertices of xy that a simplification kept (it copies them exactly): matched by value,
    or by the nearest vertex where values repeat."""
    key, wanted = xy[:, 0] + 1j * xy[:, 1], np.sort(kept[:, 0] + 1j * kept[:, 1])
    if len(wanted) and not np.any(wanted[1:] == wanted[:-1]):  # each kept value once: find them by bisection
        index = np.flatnonzero(wanted[np.minimum(np.searchsorted(wanted, key), len(wanted) - 1)] == key)
        if len(index) == len(kept):
            return index
    return np.unique(cKDTree(xy).query(kept)[1])


def drop_hops(xy: np.ndarray, min_hop: float = MIN_HOP) -> np.ndarray:
    """Drop waypoints closer than `min_hop` to the one before (the end points stay)."""
    xy = np.asarray(xy, float)
    while len(xy) > 2:
        short = np.flatnonzero(segment_lengths(xy) < min_hop)
        drop = np.where(short + 1 < len(xy) - 1, short + 1, short)
        drop = drop[drop > 0]
        if not len(drop):
            break
        drop = drop[np.concatenate(([True], np.diff(drop) > 1))]  # never two neighbours at once
        xy = np.delete(xy, drop, axis=0)
    return xy


def tidy_pieces(pieces: list[np.ndarray], tolerance: float, min_length: float) -> list[np.ndarray]:
    """Each piece thinned (turn-aware), without hops, and only those at least `min_length` long."""
    return tidy_many([pieces], tolerance, min_length)[0]


def tidy_many(groups: list[list[np.ndarray]], tolerance: float, min_length: float) -> list[list[np.ndarray]]:
    """tidy_pieces of many lists of pieces, thinned in one thin_lines call."""
    thinned = iter(thin_lines([p for pieces in groups for p in pieces], tolerance))
    out = []
    for pieces in groups:
        tidied = [drop_hops(next(thinned)) for _ in pieces]
        out.append([p for p in tidied if len(p) >= 2 and segment_lengths(p).sum() >= min_length])
    return out


def dedupe(xy: np.ndarray) -> np.ndarray:
    if len(xy) < 2:
        return xy
    return xy[np.concatenate(([True], np.hypot(*np.diff(xy, axis=0).T) > 1e-9))]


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
        tight = np.flatnonzero(turn_radii(xy) < radius) + 1
        if len(tight):
            s = channel.to_sn(xy[tight])[0]
            bend = 1.0 / np.maximum(np.abs(channel.at(s, "curvature")), 1e-9)
            where += [f"{a:.0f} m (river bend radius {b:.0f} m)" for a, b in zip(s, bend)]
    if not where:
        return []
    return [f"survey lines turn tighter than --min-turn-radius {radius:g} m where they follow the river at "
            f"{len(where)} waypoints, chainage {', '.join(where[:5])}{' ...' if len(where) > 5 else ''}"]
