"""Channel model: the reach between two ends, its centreline, stations, widths, curvature and (s, n) frame.

Stage 2. From a River and the upstream/downstream ends:
  1. snap the ends onto the water and find the water body holding both;
  2. the main channel's path: a shortest path over a raster of that water with a cost that grows
     near the banks (1 / d^2), so it keeps to the middle and prefers the widest branch;
  3. a smoothed centreline through it, resampled every ds (s = 0 at the upstream end);
  4. a cross-section at each station, cast from the centreline to the first bank crossing on each
     side (so it never leaks over a meander neck); islands small beside the width are spanned,
     large ones (delta islands) bound the channel;
  5. the reach's water: the water inside the corridor swept by the cross-sections, islands kept.
n is positive to the left looking downstream.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import shapely
from scipy import ndimage
from scipy.spatial import cKDTree
from shapely.geometry import LineString, Point, Polygon
from shapely.ops import nearest_points

from ..errors import RiverCoverError
from ..progress import ProgressFn, report
from ..options import SNAP_TOLERANCE
from ..geo.river import River
from ..geo.vectors import polygons_of
from ..threads import chunk_size, parallel_map


MAX_GRID_CELLS = 60_000_000
ISLAND_SPAN_FACTOR = 3.0  # islands smaller than this x width^2 (mid-channel bars) are spanned by the sections
SMOOTHING = 0.15  # Gaussian sigma of the centreline, in widths: removes the grid steps, keeps the bends


def project_on_centreline(points, xy: np.ndarray, s: np.ndarray, normal: np.ndarray, tree: cKDTree,
                          extend_ends: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Chainage and signed offset (left positive) of plane points on the polyline xy (chainages s, unit
    left normals at its vertices, a KD-tree of its vertices); `extend_ends` projects points beyond the
    ends onto the end segments' extensions instead of the end points. Worked on x and y columns apart
    (the velocity of every simulated sub-segment comes through here: millions of points a plan)."""
    p = np.atleast_2d(np.asarray(points, dtype=float))
    i = nearest_station(tree, p, NEAR_SEGMENTS * float(s[-1] - s[0]) / (len(s) - 1) if len(s) > 1 else np.inf)
    px, py = np.ascontiguousarray(p[:, 0]), np.ascontiguousarray(p[:, 1])
    x, y = np.ascontiguousarray(xy[:, 0]), np.ascontiguousarray(xy[:, 1])
    abx_all, aby_all = x[1:] - x[:-1], y[1:] - y[:-1]
    seg2 = abx_all * abx_all + aby_all * aby_all
    divisor, seg_length = np.where(seg2 > 0, seg2, 1), np.sqrt(seg2)  # per segment, not per point
    best_s = best_n = best_d = None
    last_segment = len(s) - 2
    for lo in (i - 1, i):  # the segments either side of the nearest station
        a_idx = np.clip(lo, 0, last_segment)
        ax, ay = x[a_idx], y[a_idx]
        abx, aby = abx_all[a_idx], aby_all[a_idx]
        t = ((px - ax) * abx + (py - ay) * aby) / divisor[a_idx]
        t = clamped(t, extend_ends & (a_idx == 0), extend_ends & (a_idx == last_segment))
        ox, oy = px - (ax + abx * t), py - (ay + aby * t)  # from the foot to the point
        d = np.hypot(ox, oy)
        side = np.sign(abx * oy - aby * ox)  # at the foot on a segment the sign comes from the segment
        at_start, at_end = t <= 0, t >= 1
        if extend_ends:
            at_start, at_end = at_start & (a_idx != 0), at_end & (a_idx != last_segment)
        at_vertex = at_start | at_end
        if at_vertex.any():  # at a vertex, from its normal
            k = np.where(t <= 0, a_idx, a_idx + 1)[at_vertex]
            side[at_vertex] = np.sign(ox[at_vertex] * normal[k, 0] + oy[at_vertex] * normal[k, 1])
        chainage, offset = s[a_idx] + t * seg_length[a_idx], side * d
        if best_d is None:  # the points are finite (the KD search takes no other): every distance is
            best_d, best_s, best_n = d, chainage, offset
            continue
        better = d < best_d
        best_s = np.where(better, chainage, best_s)
        best_n = np.where(better, offset, best_n)
    return best_s, best_n


PROJECTION_CHUNK = 65_536  # points projected at a time by Channel.to_sn
NEAR_SEGMENTS = 20  # the KD search for a point's nearest station is first bounded to this many mean segment lengths


def nearest_station(tree: cKDTree, p: np.ndarray, bound: float) -> np.ndarray:
    """Index of the nearest tree point to each of p: searched within `bound` (a bounded search visits fewer
    cells; the same neighbour), then without for those that have none that near."""
    _, i = tree.query(p, distance_upper_bound=bound)
    far = i >= tree.n
    if far.any():
        _, i[far] = tree.query(p[far])
    return i


def clamped(t: np.ndarray, open_start, open_end) -> np.ndarray:
    """t kept within [0, 1] of its segment, except below 0 where open_start and above 1 where open_end."""
    if not np.any(open_start) and not np.any(open_end):
        return np.minimum(np.maximum(t, 0.0), 1.0)
    t = np.where(open_start, t, np.maximum(t, 0.0))
    return np.where(open_end, t, np.minimum(t, 1.0))


@dataclass(frozen=True)
class Channel:
    """The reach between its ends, sampled at stations s (metres from the upstream end)."""

    river: River
    water: shapely.Geometry  # the reach's water (Polygon / MultiPolygon), islands as holes
    s: np.ndarray  # (N,) chainage of the stations
    xy: np.ndarray  # (N, 2) centreline stations
    tangent: np.ndarray  # (N, 2) unit, downstream
    normal: np.ndarray  # (N, 2) unit, to the left bank
    left: np.ndarray  # (N,) centreline to left bank along the cross-section
    right: np.ndarray  # (N,) centreline to right bank
    curvature: np.ndarray  # (N,) signed, > 0 turning left
    upstream: tuple[float, float]  # snapped ends, metres
    downstream: tuple[float, float]

    @property
    def width(self) -> np.ndarray:
        return self.left + self.right

    @property
    def length(self) -> float:
        return float(self.s[-1])

    @property
    def ds(self) -> float:
        return float(np.median(np.diff(self.s)))

    @cached_property
    def centreline(self) -> LineString:
        return LineString(self.xy)

    @cached_property
    def left_points(self) -> np.ndarray:
        return self.xy + self.normal * self.left[:, None]

    @cached_property
    def right_points(self) -> np.ndarray:
        return self.xy - self.normal * self.right[:, None]

    @cached_property
    def left_bank(self) -> LineString:
        """Left bank, oriented downstream (the paper's directional contour)."""
        return LineString(self.left_points)

    @cached_property
    def right_bank(self) -> LineString:
        return LineString(self.right_points)

    @cached_property
    def median_width(self) -> float:
        return float(np.median(self.width))

    @cached_property
    def _tree(self) -> cKDTree:
        return cKDTree(self.xy)

    def to_sn(self, xy) -> tuple[np.ndarray, np.ndarray]:
        """Chainage and signed offset (left positive) of plane points, by projection on the centreline
        (many points in chunks, shared out to the worker threads: pointwise, so the same numbers)."""
        p, tree, chunk = np.atleast_2d(np.asarray(xy, dtype=float)), self._tree, chunk_size(PROJECTION_CHUNK)
        if len(p) <= chunk:
            return project_on_centreline(p, self.xy, self.s, self.normal, tree)
        parts = parallel_map(lambda q: project_on_centreline(q, self.xy, self.s, self.normal, tree),
                             [p[i:i + chunk] for i in range(0, len(p), chunk)])
        return np.concatenate([s for s, _ in parts]), np.concatenate([n for _, n in parts])

    def to_xy(self, s, n) -> np.ndarray:
        """Plane points at chainage s and signed offset n."""
        s = np.asarray(s, dtype=float)
        n = np.asarray(n, dtype=float)
        x = np.interp(s, self.s, self.xy[:, 0]) + n * np.interp(s, self.s, self.normal[:, 0])
        y = np.interp(s, self.s, self.xy[:, 1]) + n * np.interp(s, self.s, self.normal[:, 1])
        return np.stack([x, y], axis=-1)

    def at(self, s, field: str) -> np.ndarray:
        """A station field (width, left, right, curvature) interpolated at chainage s."""
        return np.interp(np.asarray(s, float), self.s, getattr(self, field))

    def water_between(self, s0: float, s1: float):
        """The reach's water swept by the cross-sections from chainage s0 to s1 (a cluster's, a bend's)."""
        last = len(self.s) - 1
        i0 = min(int(np.searchsorted(self.s, s0, side="left")), last - 1)
        i1 = max(int(np.searchsorted(self.s, s1, side="right")) - 1, i0 + 1)
        sel = slice(i0, i1 + 1)
        return reach_water(self.water, self.xy[sel], self.normal[sel], self.left[sel], self.right[sel])

    def sections(self, idx=None) -> np.ndarray:
        """Cross-sections (M, 2, 2): right bank point, left bank point."""
        idx = slice(None) if idx is None else idx
        return np.stack([self.right_points[idx], self.left_points[idx]], axis=-2)


# ---------------------------------------------------------------- building


def build_channel(
    river: River,
    upstream,
    downstream,
    ds: float | None = None,
    snap_tolerance: float = SNAP_TOLERANCE,
    progress: ProgressFn = None,
) -> Channel:
    """The channel between two ends given as (lon, lat) in WGS84."""
    up = river.from_lonlat(np.asarray(upstream, float))
    dn = river.from_lonlat(np.asarray(downstream, float))
    return build_channel_xy(river, up, dn, ds=ds, snap_tolerance=snap_tolerance, progress=progress)


def build_channel_xy(river: River, up_xy, dn_xy, ds=None, snap_tolerance=SNAP_TOLERANCE, progress: ProgressFn = None) -> Channel:
    report(progress, 0.0, "snapping the ends to the water")
    up = snap_to_water(river.water, up_xy, snap_tolerance, "upstream end")
    dn = snap_to_water(river.water, dn_xy, snap_tolerance, "downstream end")
    if np.hypot(*(up - dn)) < 1.0:
        raise RiverCoverError("the upstream and downstream ends are the same point; give two ends of the reach")
    body = water_body_holding(river.water, up, dn)
    report(progress, 0.1, "tracing the main channel")
    path, half_width = main_channel_path(body, up, dn)
    report(progress, 0.5, "centreline")
    width0 = 2.0 * float(np.median(half_width))
    outline = span_small_islands(body, width0)
    shapely.prepare(outline)  # many point-in-polygon tests follow
    ds = float(ds) if ds else float(np.clip(width0 / 10.0, 1.0, 50.0))
    xy = smooth_centreline(path, width0, ds, outline)
    xy = trim_to_end_sections(xy, up, dn, outline, width0, ds)
    report(progress, 0.7, "cross-sections")
    s, xy, tangent, normal = stations(xy, ds)
    reach = 3.0 * width0 + 50.0
    left, right = cast_sections(xy, normal, outline, reach=reach)
    s, xy, tangent, normal, left, right = drop_outside_ends(s, xy, tangent, normal, left, right, outline, reach)
    curvature = signed_curvature(s, tangent, smooth_m=width0 / 2.0)
    report(progress, 0.9, "reach water")
    water = reach_water(body, xy, normal, left, right)
    report(progress, 1.0, "channel done")
    return Channel(river=river, water=water, s=s, xy=xy, tangent=tangent, normal=normal, left=left,
                   right=right, curvature=curvature, upstream=tuple(up), downstream=tuple(dn))


def snap_to_water(water, xy, tolerance: float, name: str, fix: str | None = None, step: float = 0.5) -> np.ndarray:
    """The point itself when on the water, else the nearest water `step` m in from the bank; an error
    naming the point (`name`) and the `fix` when it is farther than `tolerance` from the water."""
    p = Point(xy)
    if water.covers(p):
        return np.asarray(xy, float)
    d = water.distance(p)
    if d > tolerance:
        fix = fix or "move it onto the river or raise --snap-tolerance"
        raise RiverCoverError(f"the {name} is on land, {d:,.0f} m from the water (tolerance {tolerance:,.0f} m); {fix}")
    return step_inside(water, np.asarray(xy, float), step=step)


def step_inside(water, xy: np.ndarray, step: float = 0.5) -> np.ndarray:
    """The nearest point of the water to xy (outside it), moved `step` further in where possible."""
    q = np.asarray(nearest_points(water, Point(xy))[0].coords[0], float)
    away = q - xy
    inward = q + away / max(float(np.hypot(*away)), 1e-12) * step
    return inward if water.contains(Point(inward)) else q


def water_body_holding(water, up, dn) -> Polygon:
    bodies = polygons_of(water)
    def which(p):
        d = shapely.distance(bodies, Point(p))
        return int(np.argmin(d))
    iu, idn = which(up), which(dn)
    if iu != idn:
        raise RiverCoverError(
            "the upstream and downstream ends lie in water bodies that do not connect; "
            "put both ends on the same river (or fix a break in the mask)"
        )
    return bodies[iu]


def main_channel_path(body: Polygon, up, dn, cells_across: float = 14.0):
    """Cell-centre path from up to dn hugging the channel middle; and the half-width (m) along it."""
    estimate = 2.0 * body.area / max(body.exterior.length, 1.0)
    for _ in range(2):
        res = grid_resolution(body, estimate / cells_across)
        path, half = _least_cost_path(body, up, dn, res)
        measured = 2.0 * float(np.median(half))
        if measured / res >= 0.6 * cells_across or measured >= estimate * 0.9:
            break
        estimate = measured
    return path, half


def grid_resolution(body: Polygon, wanted: float) -> float:
    x0, y0, x1, y1 = body.bounds
    floor = np.sqrt((x1 - x0) * (y1 - y0) / MAX_GRID_CELLS)
    return float(max(wanted, floor, 0.25))


def _least_cost_path(body: Polygon, up, dn, res: float):
    """The path from up to dn over the water's cells that keeps to the middle (a step costs more the nearer
    it is to a bank: 1 / (distance to the bank^2 + 1/4)), and the half width along it."""
    import cv2

    from ..geo.grid import shortest_cell_path, water_cells

    x0, y0, x1, y1 = body.bounds
    x0, y1 = x0 - 2 * res, y1 + 2 * res
    shape = (int(np.ceil((y1 - y0) / res)) + 2, int(np.ceil((x1 - x0) / res)) + 2)
    cells = water_cells(body, x0, y1, shape, res)
    if len(cells) < 2:
        raise RiverCoverError("the water is too small to trace a channel; check the mask and the ends")
    dist = cv2.distanceTransform(cells.mask, cv2.DIST_L2, 5)[cells.rows, cells.cols].astype(float)
    chain = shortest_cell_path(cells, up, dn, cell_cost=1.0 / (dist**2 + 0.25))
    if chain is None:
        raise RiverCoverError(
            "the upstream and downstream ends are not joined by water at the working resolution; "
            "check for a break in the mask between them"
        )
    return np.vstack([up, cells.centres[chain], dn]), dist[chain] * res


def span_small_islands(body: Polygon, width: float) -> Polygon:
    """The body with islands small beside the channel width filled, for the cross-sections."""
    limit = ISLAND_SPAN_FACTOR * width * width
    keep = [r for r in body.interiors if Polygon(r).area >= limit]
    return Polygon(body.exterior, keep)


def resample(line_xy: np.ndarray, step: float) -> np.ndarray:
    seg = np.hypot(*np.diff(line_xy, axis=0).T)
    keep = np.r_[True, seg > 1e-9]
    line_xy = line_xy[keep]
    s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(line_xy, axis=0).T))]
    n = max(2, int(np.ceil(s[-1] / step)) + 1)
    t = np.linspace(0.0, s[-1], n)
    return np.column_stack([np.interp(t, s, line_xy[:, 0]), np.interp(t, s, line_xy[:, 1])])


def smooth_centreline(path: np.ndarray, width: float, ds: float, outline: Polygon) -> np.ndarray:
    """Gaussian smoothing of the cell path over a quarter width, kept inside the water."""
    step = min(ds, width / 20.0)
    xy = resample(path, step)
    sigma = max(1.0, SMOOTHING * width / step)
    for _ in range(4):
        smooth = ndimage.gaussian_filter1d(xy, sigma, axis=0, mode="nearest")
        smooth[0], smooth[-1] = xy[0], xy[-1]
        if shapely.contains_xy(outline, smooth[:, 0], smooth[:, 1]).all():
            return smooth
        sigma /= 2.0
    return xy


def trim_to_end_sections(xy, up, dn, outline, width, ds):
    """Start and end the centreline at the middle of the cross-section through each end.

    The section is cast from half a width inside the end (an end on a bank or on the raster's edge
    would cast from outside the water) and carried back to the end along the flow.
    """
    s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(xy, axis=0).T))]
    if s[-1] < 2 * width:
        return xy

    def end_mid(end, k_in, k_dir):
        t = xy[k_dir[1]] - xy[k_dir[0]]
        t /= max(np.hypot(*t), 1e-9)
        nrm = np.array([-t[1], t[0]])
        p_in = xy[k_in]
        lo, hi = cast_sections(p_in[None], nrm[None], outline, reach=3.0 * width + 50.0)
        m_in = p_in + nrm * (lo[0] - hi[0]) / 2.0
        return m_in - t * float((p_in - end) @ t), t

    k_up = int(np.searchsorted(s, width / 2))
    k_dn = int(np.searchsorted(s, s[-1] - width / 2))
    m_up, t_up = end_mid(np.asarray(up, float), k_up, (max(k_up - 2, 0), k_up + 2))
    m_dn, t_dn = end_mid(np.asarray(dn, float), k_dn, (k_dn + 2 if k_dn + 2 < len(xy) else len(xy) - 1, k_dn - 2))
    # keep the path between the two end sections (only near the ends: the river may come back)
    behind_up = (s < 2 * width) & ((xy - m_up) @ t_up < width / 4)
    behind_dn = (s > s[-1] - 2 * width) & ((xy - m_dn) @ t_dn < width / 4)
    core = xy[~(behind_up | behind_dn)]
    if len(core) < 2:
        return xy
    step = min(ds, width / 20.0)
    out = resample(np.vstack([m_up, core, m_dn]), step)
    smooth = ndimage.gaussian_filter1d(out, max(1.0, SMOOTHING * width / step), axis=0, mode="nearest")
    smooth[0], smooth[-1] = m_up, m_dn
    return smooth


def drop_outside_ends(s, xy, tangent, normal, left, right, outline, reach):
    """Stations at the ends whose section is not closed by banks (outside the water), or that run
    along the edge where the water ends (a polygon's or raster's end, far narrower than the river),
    are dropped."""
    closed = (left < reach) & (right < reach)
    width = left + right
    typical = float(np.median(width[closed])) if closed.any() else 0.0
    good = shapely.contains_xy(outline, xy[:, 0], xy[:, 1]) & closed & (width >= 0.5 * typical)
    if not good.any():
        raise RiverCoverError("no cross-section of the reach closes on both banks; check the ends and the water")
    i0 = int(np.argmax(good))
    i1 = len(good) - int(np.argmax(good[::-1]))
    sl = slice(i0, i1)
    return s[sl] - s[i0], xy[sl], tangent[sl], normal[sl], left[sl], right[sl]


def stations(xy: np.ndarray, ds: float):
    xy = resample(xy, ds)
    s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(xy, axis=0).T))]
    d = np.gradient(xy, s, axis=0)
    tangent = d / np.hypot(*d.T)[:, None]
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    return s, xy, tangent, normal


def cast_sections(origin: np.ndarray, normal: np.ndarray, outline: Polygon, reach: float):
    """Distances from each origin along +normal and -normal to the first crossing of the outline's rings.

    Vectorised: every ring edge goes in an STRtree; each ray pair is one query.
    """
    rings = [outline.exterior, *outline.interiors]
    edges = np.concatenate([np.stack([np.asarray(r.coords)[:-1], np.asarray(r.coords)[1:]], axis=1) for r in rings])
    a = origin - normal * reach
    b = origin + normal * reach
    tree = shapely.STRtree(shapely.linestrings(edges))
    rays = shapely.linestrings(np.stack([a, b], axis=1))
    ray_i, edge_i = tree.query(rays, predicate="intersects")
    p = origin[ray_i]
    r = normal[ray_i]
    q0 = edges[edge_i, 0]
    e = edges[edge_i, 1] - q0
    denom = r[:, 0] * e[:, 1] - r[:, 1] * e[:, 0]
    ok = np.abs(denom) > 1e-12
    w = q0 - p
    t = np.where(ok, (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / np.where(ok, denom, 1), np.nan)
    left = np.full(len(origin), reach)
    right = np.full(len(origin), reach)
    pos = ok & (t >= 0)
    neg = ok & (t < 0)
    np.minimum.at(left, ray_i[pos], t[pos])
    np.minimum.at(right, ray_i[neg], -t[neg])
    return left, right


def signed_curvature(s: np.ndarray, tangent: np.ndarray, smooth_m: float) -> np.ndarray:
    theta = np.unwrap(np.arctan2(tangent[:, 1], tangent[:, 0]))
    ds = float(np.median(np.diff(s)))
    sigma = max(1.0, smooth_m / ds)
    theta = ndimage.gaussian_filter1d(theta, sigma, mode="nearest")
    return np.gradient(theta, s)


def reach_water(body: Polygon, xy, normal, left, right):
    """The body's water inside the corridor swept by consecutive cross-sections (islands kept)."""
    lp = xy + normal * left[:, None]
    rp = xy - normal * right[:, None]
    quads = np.stack([rp[:-1], rp[1:], lp[1:], lp[:-1]], axis=1)
    hulls = shapely.convex_hull(shapely.multipoints(quads))
    corridor = shapely.union_all(hulls)
    # Sections end on the outline; grow a hair so the bank edge is not lost to rounding.
    corridor = corridor.buffer(0.01)
    water = shapely.intersection(body, corridor)
    parts = polygons_of(water)
    if not parts:
        raise RiverCoverError("the reach between the ends holds no water; check the ends")
    return shapely.union_all(parts) if len(parts) > 1 else parts[0]
