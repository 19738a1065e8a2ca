"""Geofences for a mission part: an inclusion polygon round its own stretch of water and exclusion
polygons over the islands in it, within the vehicle's fence store, and rally points.

    fence = fence_for(route_xy, water, max_vertices=84, margin=2.0)   # metric CRS of the plan

The stretch is the water within a river's width of the part's route (the pieces it drives). Its
outline is pushed out by an offset d onto the land and Douglas-Peucker simplified with a tolerance
t until it has few enough vertices; d is chosen (from a short geometric series) to leave the least
land inside. The route, every leg between waypoints and not just the waypoints, stays at least
`margin` metres inside the inclusion polygon and `margin` metres off every exclusion; both are
checked exactly (shapely distances), never assumed from the simplification.

Islands become exclusion polygons, largest first, while they leave at least half of the budget to
the inclusion polygon; an island left out stays as land inside the fence and is counted in
`land_area_m2`. ArduPilot stores one item per vertex (the 16 KB boards hold 84 fence items).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPolygon, Point, Polygon

from ..errors import RiverCoverError
from ..options import DEFAULT_FENCE_MARGIN_M, FENCE_STORE_ITEMS, MIN_POLYGON_VERTICES  # noqa: F401

RALLY_STORE_ITEMS = 50
ISLAND_VERTICES = 6  # most vertices one island's exclusion takes
MIN_ISLAND_AREA_M2 = 100.0  # smaller islands are not worth three fence items
_BISECTION_STEPS = 30
_OFFSET_STEPS = 9  # offsets 0 and 2^k metres up to the stretch distance


@dataclass(frozen=True)
class Fence:
    """A polygon fence in the plan's metric CRS: stay inside `inclusion`, outside every exclusion."""

    inclusion: Polygon
    exclusions: tuple[Polygon, ...]
    land_area_m2: float  # land inside the inclusion polygon and outside the exclusions
    vertex_count: int  # fence items: vertices of all polygons, the closing vertex not repeated

    @property
    def polygons(self) -> list[tuple[bool, np.ndarray]]:
        """(inclusion?, (N, 2) vertices without the closing repeat) of each polygon, inclusion first."""
        return [(True, ring_vertices(self.inclusion))] + [(False, ring_vertices(p)) for p in self.exclusions]


def ring_vertices(polygon: Polygon) -> np.ndarray:
    return np.asarray(polygon.exterior.coords, dtype=float)[:-1]


def fence_for(route_xy, water, max_vertices: int = FENCE_STORE_ITEMS,
              margin: float = DEFAULT_FENCE_MARGIN_M) -> Fence:
    """The fence of one mission part whose route is `route_xy` (N, 2) through `water` (metres).

    Raises RiverCoverError when `max_vertices` cannot hold a fence within the stretch distance of
    the water (the budget or the margin is wrong, or the part is too long for one fence).
    """
    route = _route_geometry(route_xy)
    _check_budget(max_vertices, margin)
    reach = stretch_distance(route, water, margin)
    outline, islands = _stretch(route, water, reach, margin)
    exclusions = _island_exclusions(islands, route, margin, max_vertices)
    budget = max_vertices - sum(len(ring_vertices(e)) for e in exclusions)
    inclusion = _inclusion(outline, route, water, margin, budget, reach)
    if inclusion is None:
        needed = _fewest_vertices(outline, route, margin, reach)
        raise RiverCoverError(
            f"--fence-vertices {max_vertices} cannot hold the fence of this part: its water needs "
            f"{needed} inclusion vertices{_island_note(exclusions)} within {reach:.0f} m of the banks; raise "
            f"--fence-vertices (the 16 KB boards store {FENCE_STORE_ITEMS}) or lower --max-items for shorter parts")
    return Fence(inclusion, tuple(exclusions), land_inside(inclusion, exclusions, water),
                 len(ring_vertices(inclusion)) + budget_used(exclusions))


def budget_used(exclusions) -> int:
    return sum(len(ring_vertices(e)) for e in exclusions)


def land_inside(inclusion: Polygon, exclusions, water) -> float:
    """Square metres of the inclusion polygon that are neither water nor excluded."""
    land = inclusion.difference(water)
    if exclusions:
        land = land.difference(shapely.union_all(list(exclusions)))
    return float(land.area)


def fence_holds(fence: Fence, route_xy, margin: float) -> bool:
    """Every leg of the route at least `margin` inside the inclusion and off every exclusion."""
    route = _route_geometry(route_xy)
    return _inside_with_margin(fence.inclusion, route, margin) and all(
        route.distance(e) >= margin for e in fence.exclusions)


# ---------------------------------------------------------------- the stretch of water

def _route_geometry(route_xy):
    pts = np.asarray(route_xy, dtype=float).reshape(-1, 2)
    if len(pts) == 0 or not np.isfinite(pts).all():
        raise RiverCoverError("the mission part has no finite waypoints to fence; re-plan it")
    pts = pts[np.r_[True, np.any(np.diff(pts, axis=0) != 0, axis=1)]]  # a repeated point breaks GEOS distances
    return Point(pts[0]) if len(pts) == 1 or np.all(pts == pts[0]) else LineString(pts)


def _check_budget(max_vertices, margin) -> None:
    if isinstance(max_vertices, bool) or not isinstance(max_vertices, (int, np.integer)) \
            or max_vertices < MIN_POLYGON_VERTICES:
        raise RiverCoverError(f"--fence-vertices must be a whole number >= {MIN_POLYGON_VERTICES} "
                              f"(got {max_vertices!r}); the 16 KB boards store {FENCE_STORE_ITEMS} fence items")
    if not np.isfinite(margin) or margin < 0:
        raise RiverCoverError(f"--fence-margin must be a number of metres >= 0 (got {margin!r})")


def stretch_distance(route, water, margin: float) -> float:
    """How far from the route its stretch of water reaches: twice the distance from the route's
    vertices to the nearest bank (95th percentile), so that both banks of the river are in it."""
    points = shapely.points(shapely.get_coordinates(route))
    to_bank = shapely.distance(points, water.boundary)
    return float(max(2.0 * np.quantile(to_bank, 0.95), 10.0 * max(margin, 1.0)))


def _stretch(route, water, reach: float, margin: float) -> tuple[Polygon, list[Polygon]]:
    """The outline (no holes) of the water near the route that the route touches, the route itself
    (margin included) added so a launch point on the shore is inside; and the islands in it."""
    near = shapely.intersection(water, route.buffer(reach))
    pieces = [p for p in _polygons(near) if p.intersects(route)]
    stretch = shapely.union_all(pieces + [route.buffer(margin * 1.5 + 0.5)])
    if isinstance(stretch, MultiPolygon):  # pieces joined only through land the route crosses
        stretch = stretch.convex_hull if stretch.convex_hull.geom_type == "Polygon" else max(stretch.geoms,
                                                                                              key=lambda g: g.area)
    islands = [Polygon(r) for r in stretch.interiors]
    return Polygon(stretch.exterior), islands


def _polygons(geom) -> list[Polygon]:
    if isinstance(geom, Polygon):
        return [] if geom.is_empty else [geom]
    return [g for g in getattr(geom, "geoms", []) if isinstance(g, Polygon) and not g.is_empty]


def _island_note(exclusions) -> str:
    return f" besides {budget_used(exclusions)} for island exclusions" if exclusions else ""


# ---------------------------------------------------------------- inclusion polygon

def _inclusion(outline: Polygon, route, water, margin: float, budget: int, reach: float) -> Polygon | None:
    """The fitting polygon with the least land over the offsets tried, or None when none fits."""
    best, best_land = None, np.inf
    for offset in _offsets(reach):
        candidate = _fit(_pushed_out(outline, offset), route, margin, budget)
        if candidate is None:
            continue
        land = candidate.difference(water).area
        if land < best_land:
            best, best_land = candidate, land
    return best


def _offsets(reach: float) -> list[float]:
    series = [0.0] + [2.0 ** k for k in range(_OFFSET_STEPS)]
    return [d for d in series if d <= reach] + ([reach] if reach > series[-1] else [])


def _pushed_out(outline: Polygon, offset: float) -> Polygon:
    if offset <= 0:
        return outline
    grown = outline.buffer(offset, join_style="mitre", mitre_limit=2.0)
    return Polygon(max(_polygons(grown), key=lambda g: g.area).exterior)


def _fit(shape: Polygon, route, margin: float, budget: int) -> Polygon | None:
    """The least simplified version of `shape` with at most `budget` vertices that still holds the
    route with the margin; None when the version that meets the budget does not hold it."""
    if budget < MIN_POLYGON_VERTICES:
        return None
    tolerance = _tolerance_for(shape, budget)
    if tolerance is None:
        return None
    candidate = _simplified(shape, tolerance)
    return candidate if _inside_with_margin(candidate, route, margin) else None


def _tolerance_for(shape: Polygon, budget: int) -> float | None:
    """The smallest Douglas-Peucker tolerance (bisection) that leaves at most `budget` vertices."""
    if len(ring_vertices(shape)) <= budget:
        return 0.0
    minx, miny, maxx, maxy = shape.bounds
    lo, hi = 0.0, float(np.hypot(maxx - minx, maxy - miny))
    if len(ring_vertices(_simplified(shape, hi))) > budget:
        return None
    for _ in range(_BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        if len(ring_vertices(_simplified(shape, mid))) <= budget:
            hi = mid
        else:
            lo = mid
    return hi


def _simplified(shape: Polygon, tolerance: float) -> Polygon:
    if tolerance <= 0:
        return shape
    out = shapely.simplify(shape, tolerance, preserve_topology=True)
    return Polygon(max(_polygons(out), key=lambda g: g.area).exterior) if _polygons(out) else shape


def _inside_with_margin(polygon: Polygon, route, margin: float) -> bool:
    return polygon.is_valid and polygon.contains(route) and route.distance(polygon.exterior) >= margin


def _fewest_vertices(outline: Polygon, route, margin: float, reach: float) -> int:
    """The smallest inclusion budget that fits at the largest offset (for the error message)."""
    shape = _pushed_out(outline, _offsets(reach)[-1])
    lo, hi = MIN_POLYGON_VERTICES, max(len(ring_vertices(shape)), MIN_POLYGON_VERTICES)
    while lo < hi:
        mid = (lo + hi) // 2
        if _fit(shape, route, margin, mid) is not None:
            hi = mid
        else:
            lo = mid + 1
    return lo


# ---------------------------------------------------------------- islands

def _island_exclusions(islands: list[Polygon], route, margin: float, max_vertices: int) -> list[Polygon]:
    """Exclusion polygons inside the largest islands, at most ISLAND_VERTICES each, while at least
    half of `max_vertices` stays for the inclusion polygon."""
    spare = max_vertices - max(max_vertices // 2, MIN_POLYGON_VERTICES)
    keep_out = route.buffer(margin * 1.01 + 0.01) if islands else None
    out = []
    for island in sorted(islands, key=lambda p: p.area, reverse=True):
        if island.area < MIN_ISLAND_AREA_M2 or spare < MIN_POLYGON_VERTICES:
            break
        exclusion = _island_exclusion(island, route, keep_out, margin, min(ISLAND_VERTICES, spare))
        if exclusion is not None:
            out.append(exclusion)
            spare -= len(ring_vertices(exclusion))
    return out


def _island_exclusion(island: Polygon, route, keep_out, margin: float, budget: int) -> Polygon | None:
    """A polygon of at most `budget` vertices inside the island, `margin` off the route, or None."""
    clear = island.difference(keep_out) if island.intersects(keep_out) else island
    pieces = _polygons(clear)
    if not pieces:
        return None
    base = Polygon(max(pieces, key=lambda g: g.area).exterior)
    for shrink in (0.5, 1.0, 2.0):  # pull in by the tolerance so the chords stay on the island
        tolerance = _tolerance_for(base, budget)
        if tolerance is None:
            return None
        inner = _polygons(base.buffer(-shrink * tolerance, join_style="mitre", mitre_limit=2.0))
        if not inner:
            return None
        candidate = _simplified(Polygon(max(inner, key=lambda g: g.area).exterior), tolerance)
        if (candidate.is_valid and len(ring_vertices(candidate)) <= budget and candidate.area > 0
                and route.distance(candidate) >= margin):
            return candidate
    return None


# ---------------------------------------------------------------- rally points

def rally_points(points_xy, limit: int = RALLY_STORE_ITEMS) -> np.ndarray:
    """The distinct rally points (launch, landing points) in order, at most `limit`."""
    pts = np.asarray(points_xy, dtype=float).reshape(-1, 2)
    _, first = np.unique(np.round(pts, 3), axis=0, return_index=True)
    distinct = pts[np.sort(first)]
    if len(distinct) > limit:
        raise RiverCoverError(f"{len(distinct)} rally points do not fit the vehicle's {limit}-point rally store; "
                              "give fewer landing points")
    return distinct
