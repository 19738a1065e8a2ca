"""Interior holidays: water away from every shore that no survey line's swath reaches.

A hydrographer's line spacing is the most neighbouring lines may be apart (IHO S-44 5th edition's
"recommended maximum line spacing"; USACE's practice): a QA grid flags any stripe between two lines
whose swaths do not meet. This measure is that check on a plan:

    interior  = the reach's water shrunk by one spacing from every shore of it: both banks, every island,
                and both end sections (the reach's water ends at the sections through its two ends, so
                they are shores of it: the interior starts one spacing inside each end section);
    holidays  = interior minus the swath of every survey line (ties and transits left out): the line
                buffered by spacing / 2, or with a depth layout by half the design's swath at the local
                depth (SwathModel).

The bank strips (within one spacing of a shore) are the clearance's business and reported apart
(Design.bank_strips_m2); a lane laid half a strip off the bank sweeps to the interior's edge. Pieces
under MIN_STRIPE_M2 are counted in the area but not as stripes: what the waypoint thinning leaves
between two swaths that meet on the plan (a sliver under the deviation wide).

It reads plain data (lines, polygons, a spacing): no stage above objectives/ is imported.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from .swath import SwathModel, swath_of_track  # noqa: F401 (SwathModel: what a caller hands interior_holidays)

MIN_STRIPE_M2 = 1.0  # a piece of a holiday smaller than this is a sliver, not a stripe
QUAD_SEGS = 4  # buffer quarter-circle segments: the swaths' round ends, as coverage's reach_coverage
TILE_SPACINGS = 40.0  # the interior is cut into tiles this many spacings on a side (the swaths looked up per tile)
WIDTH_STEPS = 14  # bisection steps of a stripe's width (relative error 2^-14 of its bound)


@dataclass(frozen=True)
class InteriorHolidays:
    area_m2: float  # unswept interior
    interior_m2: float  # the water one spacing off every shore
    stripes: int  # connected pieces of the unswept interior of at least MIN_STRIPE_M2
    widest_m: float  # the widest stripe: twice the radius of the largest circle inside it
    swath: str  # what a line was taken to sweep

    @property
    def share(self) -> float:
        return self.area_m2 / self.interior_m2 if self.interior_m2 > 0 else 0.0

    def as_dict(self) -> dict:
        return {"interior_holidays_m2": round(self.area_m2, 1), "interior_holidays_share": round(self.share, 5),
                "interior_holidays": self.stripes, "interior_holiday_widest_m": round(self.widest_m, 2)}


def interior(water, spacing: float):
    """The water shrunk by one spacing from every shore (its boundary: banks, islands, end sections)."""
    return shapely.buffer(water, -float(spacing), quad_segs=QUAD_SEGS)


def swaths(lines: list[np.ndarray], spacing: float, model: SwathModel | None = None):
    """(S,) polygons the lines sweep: each buffered by spacing / 2, or (model) by the local swath
    (swath.swath_of_track, the one swath of a line at its own place)."""
    lines = [np.asarray(xy, float) for xy in lines if len(xy) >= 2]
    if not lines:
        return np.empty(0, dtype=object)
    geoms = shapely.linestrings(np.concatenate(lines), indices=np.repeat(np.arange(len(lines)), [len(c) for c in lines]))
    if model is None:
        return shapely.buffer(geoms, spacing / 2.0, quad_segs=QUAD_SEGS)
    out = np.empty(len(lines), dtype=object)
    out[:] = [swath_of_track(xy, model) for xy in lines]
    return out


def unswept(inside, swept: np.ndarray, spacing: float):
    """inside minus the union of the swept polygons, worked tile by tile (a tile TILE_SPACINGS spacings on
    a side, with only the swaths that touch it): a 500 km reach's interior is one polygon of 10^5 vertices."""
    if shapely.is_empty(inside):
        return inside
    x0, y0, x1, y1 = shapely.bounds(inside)
    size = TILE_SPACINGS * spacing
    gx, gy = np.meshgrid(np.arange(x0, x1, size), np.arange(y0, y1, size))
    tiles = shapely.box(gx.ravel(), gy.ravel(), gx.ravel() + size, gy.ravel() + size)
    tree = shapely.STRtree(tiles)
    parts = shapely.get_parts(inside)
    part_i, tile_i = tree.query(parts, predicate="intersects")
    pieces = shapely.intersection(parts[part_i], tiles[tile_i])
    pieces = pieces[~shapely.is_empty(pieces)]
    if not len(swept):
        return shapely.union_all(pieces)
    swath_tree = shapely.STRtree(swept)
    piece_i, swath_i = swath_tree.query(pieces, predicate="intersects")
    order = np.argsort(piece_i, kind="stable")
    piece_i, swath_i = piece_i[order], swath_i[order]
    cuts = np.flatnonzero(np.diff(piece_i)) + 1
    groups = np.split(swath_i, cuts)
    owners = piece_i[np.r_[0, cuts]] if len(piece_i) else np.empty(0, np.int64)
    cover = np.empty(len(pieces), dtype=object)
    cover[:] = None
    cover[owners] = [shapely.union_all(swept[g]) for g in groups]
    left = pieces.copy()
    hit = np.flatnonzero(cover != None)  # noqa: E711 (an object array's None test)
    left[hit] = shapely.difference(pieces[hit], np.asarray(list(cover[hit]), dtype=object))
    return shapely.union_all(left[~shapely.is_empty(left)])


def widths(polygons: np.ndarray) -> np.ndarray:
    """Twice the radius of the largest circle inside each polygon, by a bisection on inward buffers of all
    of them at once (the radius is at most sqrt(area / pi))."""
    polygons = np.asarray(polygons, dtype=object)
    if not len(polygons):
        return np.zeros(0)
    lo = np.zeros(len(polygons))
    hi = np.sqrt(shapely.area(polygons) / np.pi) + 1e-9
    for _ in range(WIDTH_STEPS):
        mid = 0.5 * (lo + hi)
        room = ~shapely.is_empty(shapely.buffer(polygons, -mid, quad_segs=QUAD_SEGS))
        lo, hi = np.where(room, mid, lo), np.where(room, hi, mid)
    return 2.0 * lo


def interior_holidays(lines: list[np.ndarray], water, spacing: float, model: SwathModel | None = None,
                      min_stripe_m2: float = MIN_STRIPE_M2) -> InteriorHolidays:
    """The interior holidays of survey lines (metric coordinates) over `water` (the reach's, islands as
    holes; with a depth layout the water deep enough to plan) at the line spacing `spacing`."""
    inside = interior(water, spacing)
    left = unswept(inside, swaths(lines, spacing, model), spacing)
    parts = shapely.get_parts(left)
    parts = parts[shapely.area(parts) > 0] if len(parts) else parts
    stripes = parts[shapely.area(parts) >= min_stripe_m2] if len(parts) else parts
    # pieces cut at the tiles' edges are one stripe again once merged (union_all above dissolves them)
    widest = float(widths(stripes).max()) if len(stripes) else 0.0
    return InteriorHolidays(area_m2=float(shapely.area(left)) if not shapely.is_empty(left) else 0.0,
                            interior_m2=float(shapely.area(inside)), stripes=int(len(stripes)), widest_m=widest,
                            swath="the lines buffered by half the spacing" if model is None else model.name)


def plan_holidays(plan, water, model: SwathModel | None = None) -> InteriorHolidays:
    """interior_holidays of a plan's survey legs (kind "survey"; ties and transits left out) at its spacing;
    with a plan's shallow water (a depth layout), over the water deep enough to plan."""
    lines = [leg.coords for leg in plan.legs if leg.kind == "survey"]
    if getattr(plan, "shallow", None) is not None and not plan.shallow.is_empty:
        water = shapely.difference(water, plan.shallow)
    return interior_holidays(lines, water, plan.spacing, model)


def neighbour_gaps(lines: list[np.ndarray], channel, spacing: float, across: bool = True, water=None,
                   fractions: int = 17) -> np.ndarray:
    """How far apart neighbouring survey lines are, met along probes: across the river the cross-section halfway
    between every two stations (longitudinal lanes), or along it (across=False) lines at `fractions` equal
    shares of the width from the right bank (T-cover's transverse lines, Z-cover's legs). Between two lines
    met one after the other on a probe, the gap is twice the distance from the middle of the two meetings to
    the nearest line: the two lines' distance where they run side by side, and no more than the swath must
    bridge where they meet the probe obliquely (a crossing's diagonal, a zig-zag's legs). Only the gaps whose
    middle lies in the interior (one spacing off every shore of `water`, default the channel's): (G,) metres."""
    lines = [np.asarray(xy, float) for xy in lines if len(xy) >= 2]
    if not lines:
        return np.zeros(0)
    geoms = shapely.linestrings(np.concatenate(lines), indices=np.repeat(np.arange(len(lines)), [len(c) for c in lines]))
    # halfway between stations: a span's lanes start and end on a station's section
    right, left = (0.5 * (bank[1:] + bank[:-1]) for bank in (channel.right_points, channel.left_points))
    if across:
        probes = shapely.linestrings(np.stack([right, left], axis=1))
    else:
        f = (np.arange(fractions) + 0.5) / fractions
        probes = shapely.linestrings(right[None, :, :] + f[:, None, None] * (left - right)[None, :, :])
    inside = interior(channel.water if water is None else water, spacing)
    shapely.prepare(inside)
    tree = shapely.STRtree(geoms)
    probe_i, line_i = tree.query(probes, predicate="intersects")
    if not len(probe_i):
        return np.zeros(0)
    hits = shapely.intersection(probes[probe_i], geoms[line_i])
    points, owner = shapely.get_parts(hits, return_index=True)
    keep = shapely.get_type_id(points) == 0  # points; a line running along a probe (rare) meets it nowhere single
    points, probe_of = points[keep], probe_i[owner[keep]]
    at = shapely.line_locate_point(probes[probe_of], points)
    order = np.lexsort((at, probe_of))
    at, probe_of = at[order], probe_of[order]
    same = (probe_of[1:] == probe_of[:-1]) & (np.diff(at) > 1e-6)
    middle = shapely.line_interpolate_point(probes[probe_of[1:][same]], 0.5 * (at[1:] + at[:-1])[same])
    xy = shapely.get_coordinates(middle)
    middle = middle[shapely.contains_xy(inside, xy[:, 0], xy[:, 1])]
    if not len(middle):
        return np.zeros(0)
    _, distance = tree.query_nearest(middle, return_distance=True, all_matches=False)
    return 2.0 * distance
