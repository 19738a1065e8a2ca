"""Planned vs flown: how closely the vehicle kept to each survey pass, and what its sonar swath covered.

Every track point is matched to the nearest leg of the plan it flies (survey passes, and transits so
that where the plan drives over a pass again the track there is the transit's): within `max_offset` of it
(default: the spacing), with its foot inside the pass (not beyond its ends), heading along it
(within `heading_tolerance_deg`, either way, the heading taken over +-`heading_window_s`), and not
cutting across it (the offset's slope against distance along, fitted over the same window, at most
tan(`crossing_angle_deg`)), so transits over a pass do not count as flying it; where passes
overlap (about as near, within a quarter spacing), the one the track follows longest wins, and a visit
out of the plan's driving order goes to an overlapping pass that fits the order (M-cover's crossings
of different rounds lie almost on top of each other). Runs of matched points on one pass are
visits; a run advancing less than a spacing (or a quarter of the pass) along it is dropped. Per
pass: signed cross-track error (left of the pass
direction positive; mean, mean |e|, 95th percentile of |e|, RMS), time on the pass, distance made
good along it, speed over ground along it, and the share of its planned swath that was seen.

Coverage: the flown track (split at time gaps) buffered by spacing / 2, against the planned swath
of the survey passes (clipped to the water when given); what is left of the target are the gaps.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass

import numpy as np
import shapely

from ..errors import RiverCoverError
from ..fileio import atomic_path, atomic_write
from ..model.plan import SURVEY, Plan
from ..geo.vectors import polygons_of

NO_PASS = -1


@dataclass(frozen=True)
class PassStats:
    pass_id: int
    direction: str | None
    planned_length_m: float
    points: int
    visits: int
    time_s: float
    made_good_m: float  # along-pass length flown (union of the visits' spans)
    completion: float  # made_good_m / planned_length_m
    speed_mps: float  # progress along the pass per second on it
    cross_track_mean_m: float  # signed: > 0 left of the pass direction
    cross_track_mean_abs_m: float
    cross_track_p95_m: float  # 95th percentile of |error|
    cross_track_rms_m: float
    coverage: float  # share of the pass's planned swath inside the flown swath
    start_time: float | None
    end_time: float | None


@dataclass(frozen=True)
class FlownReport:
    """The comparison of a track with its plan, in the plan's metric CRS."""

    plan: Plan
    time: np.ndarray  # (N,) track times, s
    track_xy: np.ndarray  # (N, 2)
    pass_of_point: np.ndarray  # (N,) pass_id of the pass each point flies, NO_PASS elsewhere
    cross_track: np.ndarray  # (N,) signed cross-track error to that pass, NaN elsewhere
    passes: tuple[PassStats, ...]
    flown_swath: shapely.Geometry
    target: shapely.Geometry  # planned swath of the survey passes (inside the water when given)
    gaps: tuple[shapely.Polygon, ...]  # parts of the target left unseen, largest first
    coverage: float  # share of the target seen
    water_coverage: float | None  # share of the water seen (when the water is given)
    max_offset: float
    max_gap_s: float

    def summary(self) -> dict:
        on = self.pass_of_point != NO_PASS
        err = np.abs(self.cross_track[on])
        flown = [p for p in self.passes if p.points]
        return {
            "method": self.plan.method,
            "spacing_m": self.plan.spacing,
            "track_points": int(len(self.time)),
            "track_duration_s": round(float(self.time[-1] - self.time[0]), 3) if len(self.time) else 0.0,
            "points_on_passes": int(on.sum()),
            "passes_planned": len(self.passes),
            "passes_flown": len(flown),
            "survey_time_s": round(sum(p.time_s for p in self.passes), 3),
            "cross_track_mean_abs_m": _r(err.mean()) if len(err) else None,
            "cross_track_p95_m": _r(np.percentile(err, 95)) if len(err) else None,
            "coverage": _r(self.coverage, 4),
            "water_coverage": None if self.water_coverage is None else _r(self.water_coverage, 4),
            "target_area_m2": _r(self.target.area, 1),
            "gaps": len(self.gaps),
            "gap_area_m2": _r(sum(g.area for g in self.gaps), 1),
            "passes": [{k: (_r(v, 4) if isinstance(v, float) else v) for k, v in asdict(p).items()}
                       for p in self.passes],
        }


def _r(v, digits: int = 3):
    return None if v is None or not np.isfinite(v) else round(float(v), digits)


# ---------------------------------------------------------------- the comparison


@dataclass(frozen=True)
class MatchOptions:
    """How a track point is matched to a leg (match_to_passes)."""

    max_offset: float  # m: farther from a leg than this, a point is not on it
    heading_tolerance_deg: float = 45.0  # the track heads along the leg within this, either way
    heading_window_s: float = 5.0  # the heading of a point is taken over +- this
    crossing_angle_deg: float = 15.0  # a track crossing a leg at more than this is not flying it
    max_gap_s: float = 10.0  # a time gap longer than this ends a visit
    tie_band: float = 0.0  # m: legs about as near as the nearest (within this) compete by visit length


def compare_to_plan(
    plan: Plan,
    time,
    track_xy,
    water: shapely.Geometry | None = None,
    *,
    max_offset: float | None = None,
    heading_tolerance_deg: float = 45.0,
    heading_window_s: float = 5.0,
    crossing_angle_deg: float = 15.0,
    max_gap_s: float = 10.0,
    min_gap_area_m2: float | None = None,
) -> FlownReport:
    """Compare a track (times s, positions (N, 2) in the plan's CRS) with the plan's survey passes."""
    time, xy = _checked_track(plan, time, track_xy)
    options = MatchOptions(float(plan.spacing if max_offset is None else max_offset), heading_tolerance_deg,
                           heading_window_s, crossing_angle_deg, max_gap_s, tie_band=plan.spacing / 4.0)
    lines, pass_of_leg = driven_lines(plan)
    index, along, offset = match_to_passes(lines, time, xy, track_heading(time, xy, heading_window_s), options)
    index = drop_short_runs(index, along, time, max_gap_s,
                            min_advance=np.minimum(plan.spacing, 0.25 * shapely.length(lines)))
    index = np.where(index >= 0, pass_of_leg[np.clip(index, 0, None)], NO_PASS)
    if not (index >= 0).any():
        raise RiverCoverError(
            f"no part of the track runs along a survey pass (within {options.max_offset:g} m); "
            f"is this the log of this plan? check that both are of the same reach"
        )
    return _flown_report(plan, time, xy, water, lines[pass_of_leg >= 0], index, along, offset, options,
                         min_gap_area_m2)


def _checked_track(plan: Plan, time, track_xy) -> tuple[np.ndarray, np.ndarray]:
    time = np.asarray(time, dtype=float)
    xy = np.asarray(track_xy, dtype=float).reshape(-1, 2)
    if not plan.passes:
        raise RiverCoverError("the plan has no survey passes to compare the track with")
    if len(time) < 2 or len(time) != len(xy):
        raise RiverCoverError("the track has fewer than two positions; give the log of the survey run")
    if np.any(np.diff(time) <= 0):
        raise RiverCoverError("the track's times must increase from point to point; sort the track by time")
    return time, xy


def driven_lines(plan: Plan) -> tuple[np.ndarray, np.ndarray]:
    """Every leg the plan drives, survey passes and transits, in driving order, as lines; and for each the
    index of the survey pass it is (in plan.passes), NO_PASS for a transit. The track is matched to
    transits too, so that where the plan itself drives over a pass again (L-cover's way back along an
    odd cluster's middle line) the track there is the transit's and not a second visit of the pass."""
    is_survey = np.array([leg.kind == SURVEY for leg in plan.legs])
    pass_index = np.cumsum(is_survey) - 1
    driven = [k for k, leg in enumerate(plan.legs) if is_survey[k] or (len(leg.coords) >= 2 and leg.length > 0)]
    lines = np.array([shapely.LineString(np.asarray(plan.legs[k].coords, float)) for k in driven], dtype=object)
    return lines, np.where(is_survey[driven], pass_index[driven], NO_PASS)


def _flown_report(plan, time, xy, water, lines, index, along, offset, options, min_gap_area_m2) -> FlownReport:
    """Per-pass statistics, the swath flown against the one planned, and the gaps left."""
    passes = plan.passes
    ids = np.array([p.pass_id if p.pass_id is not None else i for i, p in enumerate(passes)])
    flown = flown_swath(time, xy, plan.spacing / 2.0, options.max_gap_s)
    target, pass_swaths = planned_swath(lines, plan.spacing / 2.0, water)
    seen = shapely.intersection(pass_swaths, flown)
    stats = tuple(
        pass_stats(passes[j], ids[j], time, along, offset, index == j, options.max_gap_s,
                   coverage=_share(shapely.area(seen[j]), shapely.area(pass_swaths[j])))
        for j in range(len(passes))
    )
    missing = shapely.difference(target, flown)
    min_gap = (0.05 * plan.spacing**2) if min_gap_area_m2 is None else float(min_gap_area_m2)
    gaps = tuple(sorted((g for g in polygons_of(missing) if g.area >= min_gap), key=lambda g: -g.area))
    coverage = _share(shapely.intersection(target, flown).area, target.area)
    water_cov = None if water is None else _share(shapely.intersection(water, flown).area, water.area)
    pass_of_point = np.where(index >= 0, ids[np.clip(index, 0, None)], NO_PASS)
    cross = np.where(index >= 0, offset, np.nan)
    return FlownReport(plan=plan, time=time, track_xy=xy, pass_of_point=pass_of_point, cross_track=cross,
                       passes=stats, flown_swath=flown, target=target, gaps=gaps, coverage=coverage,
                       water_coverage=water_cov, max_offset=options.max_offset, max_gap_s=options.max_gap_s)


def report_track(plan: Plan, track, water: shapely.Geometry | None = None, **options) -> FlownReport:
    """compare_to_plan for a logs.Track (WGS84), projected to the plan's CRS."""
    from .logs import track_xy

    if len(track) < 2:
        raise RiverCoverError("the log's track has fewer than two positions; give the log of the survey run")
    return compare_to_plan(plan, track.time, track_xy(track, plan.epsg), water, **options)


def _share(part: float, whole: float) -> float:
    return float(part / whole) if whole > 0 else float("nan")


def track_heading(time: np.ndarray, xy: np.ndarray, window_s: float) -> np.ndarray:
    """Unit direction of travel (N, 2) over +-window_s, robust to GPS jitter between fixes."""
    before = np.column_stack([np.interp(time - window_s, time, xy[:, 0]), np.interp(time - window_s, time, xy[:, 1])])
    after = np.column_stack([np.interp(time + window_s, time, xy[:, 0]), np.interp(time + window_s, time, xy[:, 1])])
    d = after - before
    norm = np.hypot(d[:, 0], d[:, 1])
    return np.where(norm[:, None] > 0, d / np.where(norm > 0, norm, 1.0)[:, None], 0.0)


def match_to_passes(lines, time, xy, heading, options: MatchOptions):
    """For each point: index of the pass it flies (-1 if none), the distance along that pass of its
    foot, and its signed offset (left positive).

    A (point, pass) pair is a candidate when the point is within options.max_offset of the pass, its foot
    inside the pass (not beyond an end), the track heads along the pass (within
    heading_tolerance_deg, either way) and does not cut across it (cutting_across). A point goes
    to the nearest pass, unless others are about as near (within tie_band: passes that overlap
    there); then to the one along which its stretch of candidacy is longest, so GPS jitter between
    two coincident lines does not split a visit into crumbs; visits out of the plan's order then
    move to a candidate pass that fits it (in_plan_order).
    Candidate pairs come from an STRtree.
    """
    n = len(xy)
    index = np.full(n, NO_PASS)
    along = np.full(n, np.nan)
    offset = np.full(n, np.nan)
    points = shapely.points(xy)
    max_offset, max_gap_s = options.max_offset, options.max_gap_s
    pi, li = shapely.STRtree(lines).query(points, predicate="dwithin", distance=max_offset)
    if len(pi) == 0:
        return index, along, offset
    cand_lines = lines[li]
    length = shapely.length(cand_lines)
    a = shapely.line_locate_point(cand_lines, points[pi])
    step = np.minimum(0.5, length / 4)
    p0 = shapely.get_coordinates(shapely.line_interpolate_point(cand_lines, np.clip(a - step, 0, length)))
    p1 = shapely.get_coordinates(shapely.line_interpolate_point(cand_lines, np.clip(a + step, 0, length)))
    foot = shapely.get_coordinates(shapely.line_interpolate_point(cand_lines, a))
    tangent = p1 - p0
    tangent /= np.maximum(np.hypot(tangent[:, 0], tangent[:, 1]), 1e-12)[:, None]
    rel = xy[pi] - foot
    e = np.sign(tangent[:, 0] * rel[:, 1] - tangent[:, 1] * rel[:, 0]) * np.hypot(rel[:, 0], rel[:, 1])
    interior = (a > 1e-6) & (a < length - 1e-6)
    aligned = np.abs(np.einsum("ij,ij->i", tangent, heading[pi])) >= np.cos(np.radians(options.heading_tolerance_deg))
    ok = interior & aligned & (np.abs(e) <= max_offset)
    pi, li, a, e = pi[ok], li[ok], a[ok], e[ok]
    keep = ~cutting_across(li, time[pi], a, e, options.heading_window_s, options.crossing_angle_deg)
    pi, li, a, e = pi[keep], li[keep], a[keep], e[keep]
    if len(pi) == 0:
        return index, along, offset
    nearest = np.full(n, np.inf)
    np.minimum.at(nearest, pi, np.abs(e))
    close = np.abs(e) <= nearest[pi] + options.tie_band  # the nearest, and passes about as near (overlapping it)
    pi, li, a, e = pi[close], li[close], a[close], e[close]
    stretch = candidate_stretch(li, time[pi], a, max_gap_s)
    order = np.lexsort((np.abs(e), -stretch, pi))  # per point: the longest stretch, then the nearest
    first = order[np.r_[True, np.diff(pi[order]) != 0]]
    index[pi[first]] = li[first]
    choice = np.full(n, -1)
    choice[pi[first]] = first
    choice = in_plan_order(index, choice, pi, li, stretch, e, time, max_gap_s)
    chosen = choice >= 0
    index[chosen] = li[choice[chosen]]
    along[chosen] = a[choice[chosen]]
    offset[chosen] = e[choice[chosen]]
    return index, along, offset


def in_plan_order(index, choice, pi, li, stretch, e, time, max_gap_s: float) -> np.ndarray:
    """Give visits flown out of the plan's order to another candidate pass that fits the order.

    Passes are indexed in driving order, so the visits of a track that follows its plan come in
    increasing order. The longest such chain of visits (by points) is kept; a visit outside it (a
    crossing taken for another round's crossing lying on top of it, or a pass flown again) has
    each of its points moved to a candidate pass between the chain's visits before and after it,
    when it has one. `choice` is each point's pair (into pi/li/...), -1 where it has none."""
    runs = visit_runs(index, time, max_gap_s)
    if len(runs) < 3:
        return choice
    passes = np.array([index[r[0]] for r in runs])
    kept = longest_chain(passes, np.array([len(r) for r in runs], float))
    if kept.all():
        return choice
    chain = np.flatnonzero(kept)
    low = np.full(len(runs), -1)
    high = np.full(len(runs), np.iinfo(np.int64).max)
    pos = np.searchsorted(chain, np.arange(len(runs)))  # first chain run at or after each run
    has_before = pos > 0
    low[has_before] = passes[chain[pos[has_before] - 1]]
    has_after = pos < len(chain)
    high[has_after] = passes[chain[np.minimum(pos[has_after], len(chain) - 1)]]
    run_of = np.full(len(index), -1)
    run_of[np.concatenate(runs)] = np.repeat(np.arange(len(runs)), [len(r) for r in runs])
    out_run = run_of[pi]
    moved = (out_run >= 0) & ~kept[np.maximum(out_run, 0)]
    fits = moved & (li >= low[np.maximum(out_run, 0)]) & (li <= high[np.maximum(out_run, 0)])
    if not fits.any():
        return choice
    cand = np.flatnonzero(fits)
    order = cand[np.lexsort((np.abs(e[cand]), -stretch[cand], pi[cand]))]
    best = order[np.r_[True, np.diff(pi[order]) != 0]]
    choice = choice.copy()
    choice[pi[best]] = best
    return choice


def longest_chain(values: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Mask of the heaviest subsequence of `values` (integers) that never decreases; O(n log n)."""
    rank = np.unique(values, return_inverse=True)[1]
    size = int(rank.max()) + 1
    tree_w = np.zeros(size + 1)
    tree_i = np.full(size + 1, -1)
    best = np.zeros(len(values))
    back = np.full(len(values), -1)
    for i, (r, w) in enumerate(zip(rank, weights)):
        k, top, arg = r + 1, 0.0, -1  # heaviest chain ending at a rank <= r (a Fenwick prefix maximum)
        while k > 0:
            if tree_w[k] > top:
                top, arg = tree_w[k], tree_i[k]
            k -= k & -k
        best[i], back[i] = top + w, arg
        k = r + 1
        while k <= size:
            if best[i] > tree_w[k]:
                tree_w[k], tree_i[k] = best[i], i
            k += k & -k
    keep = np.zeros(len(values), dtype=bool)
    i = int(np.argmax(best))
    while i >= 0:
        keep[i] = True
        i = back[i]
    return keep


def candidate_stretch(line, time, along, max_gap_s: float) -> np.ndarray:
    """For each (point, pass) pair, the distance along the pass spanned by the unbroken run (no time
    gap over max_gap_s) of that pass's candidate points it belongs to."""
    if len(line) == 0:
        return np.zeros(0)
    order = np.lexsort((time, line))
    l, t, a = line[order], time[order], along[order]
    starts = np.flatnonzero(np.r_[True, (np.diff(l) != 0) | (np.diff(t) > max_gap_s)])
    run = np.cumsum(np.r_[True, (np.diff(l) != 0) | (np.diff(t) > max_gap_s)]) - 1
    span = np.maximum.reduceat(a, starts) - np.minimum.reduceat(a, starts)
    out = np.empty(len(line))
    out[order] = span[run]
    return out


def cutting_across(line, time, along, offset, window_s: float, crossing_angle_deg: float) -> np.ndarray:
    """True for (point, pass) pairs where the track cuts across the pass: the slope of offset against
    distance along, fitted over the pass's candidate points within +-window_s, is steeper than
    tan(crossing_angle_deg). One vectorised pass of sliding sums; a fit over many fixes is immune
    to the jitter of single ones."""
    if len(line) < 3:
        return np.zeros(len(line), dtype=bool)
    t = time - time.min()
    key = line * (t.max() + 2 * window_s + 1.0) + t  # time, with each pass's pairs far from the next's
    order = np.argsort(key, kind="stable")
    key = key[order]
    lo = np.searchsorted(key, key - window_s, side="left")
    hi = np.searchsorted(key, key + window_s, side="right")
    a = along[order] - along.mean()
    e = offset[order]

    def window_sum(v):
        c = np.r_[0.0, np.cumsum(v)]
        return c[hi] - c[lo]

    n, sa, se = window_sum(np.ones_like(a)), window_sum(a), window_sum(e)
    var_a = window_sum(a * a) / n - (sa / n) ** 2
    cov = window_sum(a * e) / n - sa * se / n**2
    slope = np.divide(cov, var_a, out=np.zeros_like(cov), where=var_a > 1e-6)
    steep = np.empty(len(line), dtype=bool)
    steep[order] = np.abs(slope) > np.tan(np.radians(crossing_angle_deg))
    return steep


def visit_runs(index: np.ndarray, time: np.ndarray, max_gap_s: float) -> list[np.ndarray]:
    """Runs of matched points (indices into the track) on one pass with no time gap over max_gap_s;
    unmatched points between two matched ones on the same pass do not break a run."""
    on = np.flatnonzero(index >= 0)
    if len(on) == 0:
        return []
    breaks = np.flatnonzero((np.diff(index[on]) != 0) | (np.diff(time[on]) > max_gap_s)) + 1
    return np.split(on, breaks)


def drop_short_runs(index, along, time, max_gap_s: float, min_advance: np.ndarray) -> np.ndarray:
    """Unmatch runs that advance less than their pass's min_advance along it (brushes, not visits)."""
    index = index.copy()
    for run in visit_runs(index, time, max_gap_s):
        if np.ptp(along[run]) < min_advance[index[run[0]]]:
            index[run] = NO_PASS
    return index


def pass_stats(leg, pass_id, time, along, offset, on_pass, max_gap_s, coverage) -> PassStats:
    runs = visit_runs(np.where(on_pass, 0, NO_PASS), time, max_gap_s)
    e = offset[on_pass]
    spans = sorted((float(along[r].min()), float(along[r].max())) for r in runs)
    t_on = float(sum(time[r[-1]] - time[r[0]] for r in runs))
    progress = float(sum(hi - lo for lo, hi in spans))
    made_good = _union_length(spans)
    planned = leg.length
    nan = float("nan")
    return PassStats(
        pass_id=int(pass_id), direction=leg.direction, planned_length_m=planned, points=int(on_pass.sum()),
        visits=len(runs), time_s=t_on, made_good_m=made_good,
        completion=made_good / planned if planned > 0 else nan,
        speed_mps=progress / t_on if t_on > 0 else nan,
        cross_track_mean_m=float(e.mean()) if len(e) else nan,
        cross_track_mean_abs_m=float(np.abs(e).mean()) if len(e) else nan,
        cross_track_p95_m=float(np.percentile(np.abs(e), 95)) if len(e) else nan,
        cross_track_rms_m=float(np.sqrt(np.mean(e**2))) if len(e) else nan,
        coverage=coverage,
        start_time=float(time[runs[0][0]]) if runs else None,
        end_time=float(time[runs[-1][-1]]) if runs else None,
    )


def _union_length(spans) -> float:
    total, lo_cur, hi_cur = 0.0, None, None
    for lo, hi in spans:  # sorted by start
        if hi_cur is None or lo > hi_cur:
            if hi_cur is not None:
                total += hi_cur - lo_cur
            lo_cur, hi_cur = lo, hi
        else:
            hi_cur = max(hi_cur, hi)
    return total + (hi_cur - lo_cur if hi_cur is not None else 0.0)


def flown_swath(time, xy, half_width: float, max_gap_s: float, chunk: int = 6) -> shapely.Geometry:
    """What the sensor saw: the track, split at time gaps, buffered by half_width.

    A jittery GPS track crosses itself everywhere, which makes one buffer of it very slow; short
    overlapping pieces (chunk segments each) buffer fast and their union is the same area."""
    breaks = np.flatnonzero(np.diff(time) > max_gap_s) + 1
    geoms = []
    for piece in np.split(np.arange(len(xy)), breaks):
        if len(piece) == 1:
            geoms.append(shapely.Point(xy[piece[0]]))
            continue
        starts = np.arange(0, len(piece) - 1, chunk)
        geoms.extend(shapely.LineString(xy[piece[a: a + chunk + 1]]) for a in starts)
    return shapely.union_all(shapely.buffer(geoms, half_width, quad_segs=4))


def planned_swath(lines, half_width: float, water=None):
    """The planned swath of the survey passes (flat ends), as a whole and per pass, inside the water."""
    per_pass = shapely.buffer(lines, half_width, cap_style="flat", quad_segs=4)
    if water is not None:
        per_pass = shapely.intersection(per_pass, water)
    return shapely.union_all(per_pass), per_pass


# ---------------------------------------------------------------- outputs


def report_geojson(report: FlownReport) -> dict:
    """WGS84 GeoJSON: the flown part of each pass (with its statistics), the gaps, the whole track."""
    plan = report.plan
    features = []
    by_id = {p.pass_id: p for p in report.passes}
    for pid, stats in by_id.items():
        runs = visit_runs(np.where(report.pass_of_point == pid, 0, NO_PASS), report.time, report.max_gap_s)
        lines = [np.round(plan.to_lonlat(report.track_xy[r]), 9).tolist() for r in runs if len(r) >= 2]
        props = {"kind": "flown_pass", **{k: (_r(v, 4) if isinstance(v, float) else v) for k, v in asdict(stats).items()}}
        features.append({"type": "Feature", "properties": props,
                         "geometry": {"type": "MultiLineString", "coordinates": lines}})
    for i, gap in enumerate(report.gaps):
        features.append({"type": "Feature", "properties": {"kind": "gap", "gap": i, "area_m2": _r(gap.area, 1)},
                         "geometry": _polygon_lonlat(gap, plan)})
    features.append({"type": "Feature", "properties": {"kind": "track", "points": int(len(report.time))},
                     "geometry": {"type": "LineString",
                                  "coordinates": np.round(plan.to_lonlat(report.track_xy), 9).tolist()}})
    return {"type": "FeatureCollection", "name": "rivercover report",
            "rivercover": {"format": "rivercover-report", "version": 1, "summary": report.summary()},
            "features": features}


def _polygon_lonlat(poly: shapely.Polygon, plan: Plan) -> dict:
    rings = [poly.exterior, *poly.interiors]
    return {"type": "Polygon",
            "coordinates": [np.round(plan.to_lonlat(np.asarray(r.coords)), 9).tolist() for r in rings]}


def write_report_geojson(report: FlownReport, path: str) -> None:
    doc = report_geojson(report)
    with atomic_write(path) as fh:
        json.dump(doc, fh)


def write_report_png(report: FlownReport, path: str, water: shapely.Geometry | None = None) -> None:
    """Plan (dashed), track coloured by pass (grey off the passes) and gaps (red), in plan metres."""
    from matplotlib.collections import LineCollection

    from ..views.render import pyplot

    plt = pyplot()

    plan = report.plan
    x0, y0, x1, y1 = shapely.union_all([report.flown_swath, report.target]).bounds
    aspect = (y1 - y0) / max(x1 - x0, 1.0)
    fig, ax = plt.subplots(figsize=(11, float(np.clip(11 * aspect, 4, 11))), dpi=110)
    for geom, face, edge in ((water, "#d8ecf7", "#7fb2d0"), (report.flown_swath, "#9fd89f80", "none")):
        for poly in polygons_of(geom) if geom is not None else []:
            ax.fill(*poly.exterior.xy, facecolor=face, edgecolor=edge, linewidth=0.6, zorder=1)
            for ring in poly.interiors:
                ax.fill(*ring.xy, facecolor="white", edgecolor=edge, linewidth=0.6, zorder=1)
    for gap in report.gaps:
        ax.fill(*gap.exterior.xy, facecolor="#e03030", edgecolor="#a00000", linewidth=0.5, alpha=0.8, zorder=2)
    for leg in plan.legs:
        c = np.asarray(leg.coords)
        ax.plot(c[:, 0], c[:, 1], color="black" if leg.kind == "survey" else "0.5",
                linestyle="--" if leg.kind == "survey" else ":", linewidth=0.8, zorder=3)
    xy, on = report.track_xy, report.pass_of_point
    segs = np.stack([xy[:-1], xy[1:]], axis=1)
    palette = np.asarray(plt.get_cmap("tab10").colors)[[0, 1, 2, 3, 4, 5, 6, 8, 9]]  # no grey: that is off-pass
    palette = np.column_stack([palette, np.ones(len(palette))])
    colours = np.where((on[:-1] == on[1:])[:, None] & (on[:-1] >= 0)[:, None],
                       palette[np.mod(on[:-1], len(palette))], np.array([0.55, 0.55, 0.55, 1.0]))
    ax.add_collection(LineCollection(segs, colors=colours, linewidths=0.9, zorder=4))
    s = report.summary()
    ax.set_title(f"{plan.method}: planned vs flown — coverage {100 * report.coverage:.1f}% of the planned swath, "
                 f"{s['gaps']} gaps ({s['gap_area_m2']:.0f} m²), mean |cross-track| "
                 f"{s['cross_track_mean_abs_m']} m", fontsize=9)
    ax.set_xlabel(f"easting (m, EPSG:{plan.epsg})")
    ax.set_ylabel("northing (m)")
    ax.ticklabel_format(useOffset=False, style="plain")
    ax.set_aspect("equal")
    ax.autoscale_view()
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
