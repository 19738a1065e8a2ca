"""Geofences for a mission part: an inclusion polygon round its own stretch of water and exclusions
over the islands in it (polygons or circles), within the vehicle's fence store, and rally points.

    fence = fence_for(route_xy, water, FenceBudget(), margin=2.0)   # metric CRS of the plan

The stretch is the water within a river's width of the part's route (the pieces it drives). Its
outline is pulled in towards the route or pushed out onto the land by an offset d and
Douglas-Peucker simplified with the smallest tolerance that meets the vertex budget; d is chosen
(from a short geometric series either way) to leave the least land inside. The route, every leg between
waypoints and not just the waypoints, stays at least `margin` metres inside the inclusion polygon and
`margin` metres off every exclusion; both are checked exactly (shapely distances), never assumed from the
simplification.

The budget is the store's bytes as well as its item count (ArduPilot's AC_PolyFence_loader, measured on
a 16 KB board: items.fence_store_bytes, 672 bytes; 84 items in the count handshake): a polygon costs 2
bytes and 8 a vertex, a circle 13 bytes and one item. Islands (and land a part's stretch closes round,
such as a meander's neck) are excluded, largest first, while they leave at least half of the budget to
the inclusion polygon: each by the circles inscribed in it (up to MAX_CIRCLES_PER_ISLAND, 13 bytes each)
or by a polygon of at most ISLAND_VERTICES vertices, whichever excludes more land per byte; an island
left out stays as land inside the fence and is counted in `land_area_m2`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPolygon, Point, Polygon

from ..errors import RiverCoverError
from ..options import DEFAULT_FENCE_MARGIN_M, FENCE_STORE_BYTES, FENCE_STORE_ITEMS, MIN_POLYGON_VERTICES  # noqa: F401
from .items import FENCE_CIRCLE_BYTES, FENCE_POLYGON_BYTES, FENCE_VERTEX_BYTES, fence_store_bytes

RALLY_STORE_ITEMS = 50
ISLAND_VERTICES = 6  # most vertices one island's exclusion polygon takes
MAX_CIRCLES_PER_ISLAND = 4
MIN_CIRCLE_RADIUS_M = 5.0  # smaller circles exclude too little to be worth 13 bytes
MIN_ISLAND_AREA_M2 = 100.0  # smaller islands are not worth three fence items
# Fences are planned this far below the store: ArduPilot's own size check leaves out the end marker, and a
# fence it passes at exactly the store's size corrupts it; one vertex of room keeps clear of that edge.
SPARE_BYTES = FENCE_VERTEX_BYTES
_BISECTION_STEPS = 10
OUTLINE_DETAIL = 0.25  # of the margin: the outline's vertices are thinned to it before fitting
_DISTANCE_SAMPLES = 400  # route vertices whose distance to the bank sets the stretch's reach
_CIRCLE_GRID = 24  # inscribed circles: candidate centres per side of a grid, refined twice
# offsets: pulled in by 2 m, 0, and pushed out by 4^k metres up to four stretch distances (every second
# power of two of before: the Tarauaca M-cover with ties in 10 parts as before, 6 s of fencing instead of 18)
_OFFSET_STEPS = 5
_FURTHEST_OFFSET_REACHES = 4.0  # the outline is pushed out onto the land by at most 4 stretch distances


@dataclass(frozen=True)
class FenceBudget:
    """What the vehicle's fence store takes: `items` in the count handshake, `store_bytes` in the store."""

    items: int = FENCE_STORE_ITEMS
    store_bytes: int = FENCE_STORE_BYTES

    @property
    def usable_bytes(self) -> int:
        return self.store_bytes - SPARE_BYTES

    def inclusion_vertices(self, exclusions=(), circles=()) -> int:
        """The most vertices the inclusion polygon may have beside these exclusions and circles."""
        by_items = self.items - budget_used(exclusions) - len(circles)
        rest = self.usable_bytes - fence_store_bytes([len(ring_vertices(e)) for e in exclusions], len(circles))
        return int(min(by_items, (rest - FENCE_POLYGON_BYTES) // FENCE_VERTEX_BYTES))

    def describe(self) -> str:
        return f"{self.items} items and {self.store_bytes} bytes"


@dataclass(frozen=True)
class Circle:
    """A circle exclusion in the plan's metric CRS."""

    x: float
    y: float
    radius: float

    @property
    def polygon(self) -> Polygon:
        return Point(self.x, self.y).buffer(self.radius, quad_segs=16)


@dataclass(frozen=True)
class Fence:
    """A fence in the plan's metric CRS: stay inside `inclusion`, outside every exclusion and circle."""

    inclusion: Polygon
    exclusions: tuple[Polygon, ...]
    land_area_m2: float  # land inside the inclusion polygon and outside the exclusions
    circles: tuple[Circle, ...] = ()

    @property
    def polygons(self) -> list[tuple[bool, np.ndarray]]:
        """(inclusion?, (N, 2) vertices without the closing repeat) of each polygon, inclusion first."""
        return [(True, ring_vertices(self.inclusion))] + [(False, ring_vertices(p)) for p in self.exclusions]

    @property
    def vertex_count(self) -> int:
        """Fence items: the vertices of all polygons (the closing vertex not repeated) and one a circle."""
        return sum(len(v) for _, v in self.polygons) + len(self.circles)

    @property
    def store_bytes(self) -> int:
        return fence_store_bytes([len(v) for _, v in self.polygons], len(self.circles))

    @property
    def land_share(self) -> float:
        """Land inside the fence as a share of what the inclusion polygon encloses."""
        return float(self.land_area_m2 / self.inclusion.area) if self.inclusion.area > 0 else 0.0

    @property
    def keep_out(self) -> list:
        """Every exclusion as a polygon (circles as 64-gons inside them)."""
        return list(self.exclusions) + [c.polygon for c in self.circles]

    def holds_point(self, xy, margin: float) -> bool:
        """Whether a point is `margin` inside the inclusion polygon and off every exclusion."""
        point = Point(np.asarray(xy, float))
        return (self.inclusion.contains(point) and point.distance(self.inclusion.exterior) >= margin
                and all(point.distance(e) >= margin for e in self.exclusions)
                and all(point.distance(Point(c.x, c.y)) >= c.radius + margin for c in self.circles))


def ring_vertices(polygon: Polygon) -> np.ndarray:
    return np.asarray(polygon.exterior.coords, dtype=float)[:-1]


def fence_for(route_xy, water, budget: FenceBudget | int = FenceBudget(),
              margin: float = DEFAULT_FENCE_MARGIN_M) -> Fence:
    """The fence of one mission part whose route is `route_xy` (N, 2) through `water` (metres).

    Raises RiverCoverError when the budget cannot hold a fence within the stretch distance of the
    water (the budget or the margin is wrong, or the part is too long for one fence).
    """
    fence = fence_or_none(route_xy, water, budget, margin)
    if fence is None:
        raise RiverCoverError(why_no_fence(route_xy, water, budget, margin))
    return fence


def fence_or_none(route_xy, water, budget: FenceBudget | int = FenceBudget(),
                  margin: float = DEFAULT_FENCE_MARGIN_M) -> Fence | None:
    """fence_for, or None when the budget cannot hold it (why_no_fence says why)."""
    budget = _as_budget(budget)
    route = _route_geometry(route_xy)
    _check_budget(budget, margin)
    reach = stretch_distance(route, water, margin)
    outline, islands = _stretch(route, water, reach, margin)
    exclusions, circles = _island_exclusions(islands, route, margin, budget)
    inclusion = _inclusion(outline, route, water, margin, budget.inclusion_vertices(exclusions, circles), reach)
    if inclusion is None:
        return None
    return Fence(inclusion, tuple(exclusions), land_inside(inclusion, exclusions + [c.polygon for c in circles], water),
                 tuple(circles))


def why_no_fence(route_xy, water, budget: FenceBudget | int = FenceBudget(),
                 margin: float = DEFAULT_FENCE_MARGIN_M) -> str:
    """One line naming the budget option that cannot hold the part's fence, what its water needs, and
    the value that would (the fence store of a 16 KB board is the most a user should ask)."""
    budget = _as_budget(budget)
    route = _route_geometry(route_xy)
    reach = stretch_distance(route, water, margin)
    outline, _ = _stretch(route, water, reach, margin)
    needed = _fewest_vertices(outline, route, margin, reach)
    items_short = needed > budget.items
    if items_short:
        return (f"--fence-vertices {budget.items} cannot hold the fence of this part: its water needs {needed} "
                f"inclusion vertices within {_FURTHEST_OFFSET_REACHES * reach:.0f} m of the banks; give "
                f"--fence-vertices {needed} or more (a 16 KB board takes {FENCE_STORE_ITEMS}), or --no-fence")
    want = fence_store_bytes([needed]) + SPARE_BYTES
    return (f"--fence-bytes {budget.store_bytes} cannot hold the fence of this part: its water needs {needed} "
            f"inclusion vertices within {_FURTHEST_OFFSET_REACHES * reach:.0f} m of the banks, {want} bytes; give "
            f"--fence-bytes {want} or more (a 16 KB board stores {FENCE_STORE_BYTES}), or --no-fence")


def _as_budget(budget) -> FenceBudget:
    return budget if isinstance(budget, FenceBudget) else FenceBudget(items=budget)


def budget_used(exclusions) -> int:
    return sum(len(ring_vertices(e)) for e in exclusions)


def land_inside(inclusion: Polygon, exclusions, water) -> float:
    """Square metres of the inclusion polygon that are neither water nor excluded."""
    land = inclusion.difference(water)
    if exclusions:
        land = land.difference(shapely.union_all(list(exclusions)))
    return float(land.area)


def fence_holds(fence: Fence, route_xy, margin: float) -> bool:
    """Every leg of the route at least `margin` inside the inclusion and off every exclusion and circle."""
    route = _route_geometry(route_xy)
    return _inside_with_margin(fence.inclusion, route, margin) and all(
        route.distance(e) >= margin for e in fence.exclusions) and all(
        route.distance(Point(c.x, c.y)) >= c.radius + margin for c in fence.circles)


# ---------------------------------------------------------------- the stretch of water

def _route_geometry(route_xy):
    pts = np.asarray(route_xy, dtype=float).reshape(-1, 2)
    if len(pts) == 0 or not np.isfinite(pts).all():
        raise RiverCoverError("the mission part has no finite waypoints to fence; re-plan it")
    pts = pts[np.r_[True, np.any(np.diff(pts, axis=0) != 0, axis=1)]]  # a repeated point breaks GEOS distances
    return Point(pts[0]) if len(pts) == 1 or np.all(pts == pts[0]) else LineString(pts)


def _check_budget(budget: FenceBudget, margin) -> None:
    items = budget.items
    if isinstance(items, bool) or not isinstance(items, (int, np.integer)) or items < MIN_POLYGON_VERTICES:
        raise RiverCoverError(f"--fence-vertices must be a whole number >= {MIN_POLYGON_VERTICES} "
                              f"(got {items!r}); the 16 KB boards take {FENCE_STORE_ITEMS} fence items")
    smallest = fence_store_bytes([MIN_POLYGON_VERTICES]) + SPARE_BYTES
    if isinstance(budget.store_bytes, bool) or not isinstance(budget.store_bytes, (int, np.integer)) \
            or budget.store_bytes < smallest:
        raise RiverCoverError(f"--fence-bytes must be a whole number >= {smallest} (got {budget.store_bytes!r}); "
                              f"the 16 KB boards store {FENCE_STORE_BYTES} bytes of fence")
    if not np.isfinite(margin) or margin < 0:
        raise RiverCoverError(f"--fence-margin must be a number of metres >= 0 (got {margin!r})")


def stretch_distance(route, water, margin: float) -> float:
    """How far from the route its stretch of water reaches: twice the distance from the route's
    vertices to the nearest bank (95th percentile), so that both banks of the river are in it."""
    xy = shapely.get_coordinates(route)
    if len(xy) > _DISTANCE_SAMPLES:  # the percentile of a few hundred vertices is the same
        xy = xy[np.linspace(0, len(xy) - 1, _DISTANCE_SAMPLES).astype(int)]
    to_bank = _shores_of(water).query_nearest(shapely.points(xy), return_distance=True, all_matches=False)[1]
    return float(max(2.0 * np.quantile(to_bank, 0.95), 10.0 * max(margin, 1.0)))


_SHORES: dict = {}  # id(water) -> (water, STRtree of its shore segments): every part of a plan asks the same water


def _shores_of(water) -> shapely.STRtree:
    """The shores of the water as a tree of their segments (a river's whole ring is one geometry, which a
    tree of rings cannot narrow down; distances to it were most of a long plan's fencing)."""
    known = _SHORES.get(id(water))
    if known is not None and known[0] is water:
        return known[1]
    rings = shapely.get_rings(shapely.get_parts(water))
    segments = []
    for ring in rings:
        xy = shapely.get_coordinates(ring)
        segments.append(np.stack([xy[:-1], xy[1:]], axis=1))
    tree = shapely.STRtree(shapely.linestrings(np.concatenate(segments)))
    _SHORES.clear()
    _SHORES[id(water)] = (water, tree)
    return tree


def _stretch(route, water, reach: float, margin: float) -> tuple[Polygon, list[Polygon]]:
    """The outline (no holes) of the water near the route that the route touches, the route itself
    (margin included) added so a launch point on the shore is inside; and the islands in it."""
    near = shapely.intersection(water, route.buffer(reach, quad_segs=4))
    pieces = [p for p in _polygons(near) if p.intersects(route)]
    stretch = shapely.union_all(pieces + [route.buffer(margin * 1.5 + 0.5, quad_segs=4)])
    if isinstance(stretch, MultiPolygon):  # pieces joined only through land the route crosses
        stretch = stretch.convex_hull if stretch.convex_hull.geom_type == "Polygon" else max(stretch.geoms,
                                                                                              key=lambda g: g.area)
    islands = [Polygon(r) for r in stretch.interiors]
    # Vertices closer than a quarter of the margin tell the fitting nothing: dropped once here, they no
    # longer slow every simplification of the bisections (the fit is checked exactly after).
    outline = _simplified(Polygon(stretch.exterior), OUTLINE_DETAIL * max(margin, 0.5))
    return outline, islands


def _polygons(geom) -> list[Polygon]:
    if isinstance(geom, Polygon):
        return [] if geom.is_empty else [geom]
    return [g for g in getattr(geom, "geoms", []) if isinstance(g, Polygon) and not g.is_empty]


def _island_note(exclusions, circles=()) -> str:
    parts = ([f"{budget_used(exclusions)} vertices of island polygons"] if exclusions else []) + \
        ([f"{len(circles)} island circles"] if circles else [])
    return f" besides {' and '.join(parts)}" if parts else ""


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
    """Offsets of the outline to try: pulled in towards the route (negative: the chords may then cut
    off water the route does not need), kept, and pushed out onto the land up to `reach`."""
    series = [4.0 ** k for k in range(_OFFSET_STEPS)]
    furthest = _FURTHEST_OFFSET_REACHES * reach
    outward = [d for d in series if d <= furthest] + ([furthest] if furthest > series[-1] else [])
    return [-2.0] + [0.0] + outward


def _pushed_out(outline: Polygon, offset: float) -> Polygon:
    if offset == 0:
        return outline
    grown = _polygons(outline.buffer(offset, join_style="mitre", mitre_limit=2.0))
    return Polygon(max(grown, key=lambda g: g.area).exterior) if grown else outline


def _fit(shape: Polygon, route, margin: float, budget: int) -> Polygon | None:
    """The least simplified version of `shape` with at most `budget` vertices that still holds the
    route with the margin; None when the version that meets the budget does not hold it."""
    if budget < MIN_POLYGON_VERTICES:
        return None
    # plain Douglas-Peucker first (ten times faster); the topology-preserving kind where that self-intersects
    for topology in (False, True):
        tolerance = _tolerance_for(shape, budget, topology)
        if tolerance is None:
            continue
        candidate = _simplified(shape, tolerance, topology)
        if candidate.is_valid:
            return candidate if _inside_with_margin(candidate, route, margin) else None
    return None


def _tolerance_for(shape: Polygon, budget: int, topology: bool = True) -> float | None:
    """The smallest Douglas-Peucker tolerance (bisection) that leaves at most `budget` vertices."""
    if len(ring_vertices(shape)) <= budget:
        return 0.0
    minx, miny, maxx, maxy = shape.bounds
    hi = float(np.hypot(maxx - minx, maxy - miny))
    lo = hi * 1e-5
    if len(ring_vertices(_simplified(shape, hi, topology))) > budget:
        return None
    if len(ring_vertices(_simplified(shape, lo, topology))) <= budget:
        return lo
    for _ in range(_BISECTION_STEPS):  # in log space: the tolerance to within 1.1%
        mid = float(np.sqrt(lo * hi))
        if len(ring_vertices(_simplified(shape, mid, topology))) <= budget:
            hi = mid
        else:
            lo = mid
    return hi


def _simplified(shape: Polygon, tolerance: float, topology: bool = True) -> Polygon:
    if tolerance <= 0:
        return shape
    out = shapely.simplify(shape, tolerance, preserve_topology=topology)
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

@dataclass(frozen=True)
class _IslandOption:
    polygon: Polygon | None
    circles: tuple[Circle, ...]
    area: float  # land it excludes
    items: int
    bytes: int


def _island_exclusions(islands: list[Polygon], route, margin: float,
                       budget: FenceBudget) -> tuple[list[Polygon], list[Circle]]:
    """Exclusions of the islands, the most land excluded per byte first, while at least half of the
    budget (items and bytes) stays for the inclusion polygon: per island its inscribed circles or a
    polygon inside it of at most ISLAND_VERTICES vertices, whichever excludes more land per byte."""
    spare_items = budget.items - max(budget.items // 2, MIN_POLYGON_VERTICES)
    spare_bytes = budget.usable_bytes - fence_store_bytes([max(budget.items // 2, MIN_POLYGON_VERTICES)])
    spare_bytes = min(spare_bytes, budget.usable_bytes // 2)
    islands = [p for p in islands if p.area >= MIN_ISLAND_AREA_M2]
    if not islands or spare_items < 1:
        return [], []
    keep_out = route.buffer(margin * 1.01 + 0.01)
    options = [o for o in (_island_option(i, route, keep_out, margin) for i in islands) if o is not None]
    polygons, circles = [], []
    for option in sorted(options, key=lambda o: o.area / o.bytes, reverse=True):
        if option.items > spare_items or option.bytes > spare_bytes:
            continue
        spare_items -= option.items
        spare_bytes -= option.bytes
        if option.polygon is not None:
            polygons.append(option.polygon)
        circles.extend(option.circles)
    return polygons, circles


def _island_option(island: Polygon, route, keep_out, margin: float) -> _IslandOption | None:
    """The better way to exclude one island: its circles, or its polygon (land excluded per byte)."""
    clear = island.difference(keep_out) if island.intersects(keep_out) else island
    pieces = _polygons(clear)
    if not pieces:
        return None
    base = Polygon(max(pieces, key=lambda g: g.area).exterior)
    found = []
    circles = _island_circles(base, route, margin)
    if circles:
        area = float(shapely.union_all([c.polygon for c in circles]).area)
        found.append(_IslandOption(None, tuple(circles), area, len(circles), FENCE_CIRCLE_BYTES * len(circles)))
    polygon = _island_polygon(base, route, margin, ISLAND_VERTICES)
    if polygon is not None:
        v = len(ring_vertices(polygon))
        found.append(_IslandOption(polygon, (), float(polygon.area), v, FENCE_POLYGON_BYTES + FENCE_VERTEX_BYTES * v))
    return max(found, key=lambda o: o.area / o.bytes) if found else None


def _island_circles(island: Polygon, route, margin: float) -> list[Circle]:
    """Up to MAX_CIRCLES_PER_ISLAND circles inside the island, each `margin` off the route: the largest
    inscribed circle (pole of inaccessibility), then the largest in what it leaves, while they stay at
    least MIN_CIRCLE_RADIUS_M and a third of the first."""
    circles: list[Circle] = []
    rest = island
    for _ in range(MAX_CIRCLES_PER_ISLAND):
        pieces = _polygons(rest)
        if not pieces:
            break
        piece = max(pieces, key=lambda g: g.area)
        centre, radius = inscribed_circle(piece)
        radius = min(radius, float(route.distance(Point(centre))) - margin) * 0.98
        if radius < MIN_CIRCLE_RADIUS_M or (circles and radius < circles[0].radius / 3.0):
            break
        circles.append(Circle(float(centre[0]), float(centre[1]), radius))
        rest = rest.difference(Point(centre).buffer(radius / 0.98, quad_segs=16))
    return circles


def inscribed_circle(polygon: Polygon) -> tuple[np.ndarray, float]:
    """(centre, radius) of a near-largest circle inside the polygon: the grid point farthest from its
    boundary, on a grid refined twice round the best point (one vectorised distance call a grid)."""
    boundary = polygon.boundary
    minx, miny, maxx, maxy = polygon.bounds
    centre, step = np.array([(minx + maxx) / 2, (miny + maxy) / 2]), max(maxx - minx, maxy - miny) / _CIRCLE_GRID
    best, best_radius = None, -1.0
    half = _CIRCLE_GRID / 2
    for _ in range(3):
        ticks = (np.arange(_CIRCLE_GRID + 1) - half) * step
        gx, gy = np.meshgrid(centre[0] + ticks, centre[1] + ticks)
        gx, gy = gx.ravel(), gy.ravel()
        inside = shapely.contains_xy(polygon, gx, gy)
        if inside.any():
            points = shapely.points(gx[inside], gy[inside])
            distance = shapely.distance(points, boundary)
            k = int(np.argmax(distance))
            if distance[k] > best_radius:
                best, best_radius = np.array([gx[inside][k], gy[inside][k]]), float(distance[k])
        if best is None:
            return np.asarray(polygon.representative_point().coords[0]), 0.0
        centre, step, half = best, 2.0 * step / _CIRCLE_GRID, _CIRCLE_GRID / 2
    return best, best_radius


def _island_polygon(base: Polygon, route, margin: float, budget: int) -> Polygon | None:
    """A polygon of at most `budget` vertices inside the island, `margin` off the route, or None."""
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
