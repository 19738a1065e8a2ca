"""S-44 (2020) QA of what was logged: a sounding grid, its density, uncertainty and holidays, per order.

The grid. Node size from the order and depth (model/orders.Order.node_size): half the order's feature
size, so that the smallest feature it must detect fills at least one whole node (Exclusive 0.25 m,
Special 0.5 m, 1a 1 m, 1a beyond 40 m depth 5% of the depth); where the order names no feature (1b, 2)
NOAA's complete-coverage bands (1 m nodes to 20 m depth, 2 m to 40 m, 4 m to 80 m, ...), taken at the
survey's shallow depth (5th percentile: the finest any part needs). The grid covers the survey area:
the reach's water, less water shallower than --min-depth (by the nodes' own soundings, and for empty
nodes by the depth raster where one is given).

Per node, from every sounding in it (streamed in chunks, binned with numpy; only the area's nodes are
kept, as a sorted index): count, mean depth, standard deviation, and a TVU estimate, 1.96 sd (the
soundings' spread at 95%, standing for their total vertical uncertainty), against the order's
allowance TVU(d) = sqrt(a^2 + (b d)^2) at the node's depth: the TVU ratio.

Holidays. Orders asking full coverage (Exclusive, Special, 1a): connected (8-neighbour) nodes with
fewer than `holiday_soundings` soundings (1: empty) that hold a square of the order's feature size,
i.e. could hide the smallest feature it must detect; smaller gaps are not. At the area's edge the
square may lie partly in the nodes the edge runs through (centre outside the area): up to a quarter of
its nodes (a gap between the swath's edge and the --min-depth contour is as wide as it is, not as the
nodes whose centres happen to fall inside). Orders 1b and 2 (5%
coverage, a single beam allowed): water farther than half the order's line spacing (5th edition:
1b max(3 d, 25 m), 2 max(4 d, 200 m)) from any sounding, i.e. gaps wider than the lines may be apart.

Verdict per order (each on its own node size, coarser nodes summed from the grid's; an order finer
than the grid is not assessed): at least 95% of the nodes with 5 soundings or more (Exclusive, Special,
1a; for 1b and 2, single-beam orders judged by their line spacing, the share of the sounded nodes is
reported only), at least 95% of the nodes with 5 or more within TVU, coverage (share of the area's
nodes sounded) of at least 5% for 1b and 2, and no holiday.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from scipy import ndimage

from ..errors import RiverCoverError
from ..model.orders import DENSITY_SHARE, MIN_SOUNDINGS, ORDER_TABLE, TVU_SHARE, Order
from ..model.sensors import IHO_STANDARDS, iho_spacing

Z95 = 1.96
SHALLOW_QUANTILE = 5.0  # percent: the depth the node size is taken at
EMPTY_SHARE = 0.75  # of a feature square's nodes at least this share empty; the rest may be the area's edge nodes


@dataclass(frozen=True)
class GridFrame:
    """A north-up grid: top-left corner (x0, y1), node size, rows and columns, in EPSG `epsg` metres."""

    x0: float
    y1: float
    res: float
    rows: int
    cols: int
    epsg: int

    @property
    def transform(self):
        from affine import Affine

        return Affine(self.res, 0.0, self.x0, 0.0, -self.res, self.y1)

    def flat_index(self, xy: np.ndarray) -> np.ndarray:
        """Flat node index of points; -1 outside the grid."""
        col = np.floor((xy[:, 0] - self.x0) / self.res)
        row = np.floor((self.y1 - xy[:, 1]) / self.res)
        inside = (col >= 0) & (col < self.cols) & (row >= 0) & (row < self.rows)
        return np.where(inside, row * self.cols + col, -1).astype(np.int64)

    def centres(self, flat: np.ndarray) -> np.ndarray:
        row, col = np.divmod(flat, self.cols)
        return np.column_stack([self.x0 + (col + 0.5) * self.res, self.y1 - (row + 0.5) * self.res])


@dataclass
class NodeStats:
    """Sums per node of the area (in the order of `nodes`, the sorted flat indexes)."""

    frame: GridFrame
    nodes: np.ndarray  # int64 flat indexes of the area's nodes, sorted
    count: np.ndarray  # int64
    total: np.ndarray  # sum of (depth - reference)
    squares: np.ndarray  # sum of (depth - reference)^2
    reference: float  # depth subtracted before summing (keeps the squares' sums exact enough)
    outside: int = 0  # soundings that fell off the area

    def add(self, block: np.ndarray) -> None:
        flat = self.frame.flat_index(block[:, :2])
        pos = np.searchsorted(self.nodes, flat)
        pos = np.minimum(pos, len(self.nodes) - 1)
        hit = (flat >= 0) & (self.nodes[pos] == flat)
        self.outside += int((~hit).sum())
        pos, z = pos[hit], block[hit, 2] - self.reference
        n = len(self.nodes)
        self.count += np.bincount(pos, minlength=n)
        self.total += np.bincount(pos, weights=z, minlength=n)
        self.squares += np.bincount(pos, weights=z * z, minlength=n)

    @property
    def mean(self) -> np.ndarray:
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(self.count > 0, self.total / self.count + self.reference, np.nan)

    @property
    def sd(self) -> np.ndarray:
        c = self.count.astype(float)
        with np.errstate(invalid="ignore", divide="ignore"):
            var = (self.squares - self.total ** 2 / c) / (c - 1.0)
        return np.where(self.count >= 2, np.sqrt(np.maximum(var, 0.0)), np.nan)

    def coarser(self, factor: int) -> "NodeStats":
        """The same soundings on nodes `factor` times larger (each the sum of its factor x factor nodes)."""
        if factor == 1:
            return self
        f = self.frame
        rows, cols = -(-f.rows // factor), -(-f.cols // factor)
        row, col = np.divmod(self.nodes, f.cols)
        coarse = (row // factor) * cols + col // factor
        nodes, inverse = np.unique(coarse, return_inverse=True)
        n = len(nodes)
        sums = [np.bincount(inverse, weights=a, minlength=n) for a in (self.count, self.total, self.squares)]
        frame = GridFrame(f.x0, f.y1, f.res * factor, rows, cols, f.epsg)
        return NodeStats(frame, nodes, sums[0].astype(np.int64), sums[1], sums[2], self.reference, self.outside)


@dataclass(frozen=True)
class OrderResult:
    """One order's verdict on the grid."""

    order: Order
    resolution: float
    nodes: int
    dense_share: float  # share of the nodes (1b, 2: sounded nodes) with at least MIN_SOUNDINGS
    tvu_share: float | None  # share of the nodes with MIN_SOUNDINGS or more within TVU (None: not measured)
    coverage: float  # share of the area's nodes with a sounding
    holiday_labels: np.ndarray  # (rows, cols) int32 over the order's frame: 0 none, k the k-th holiday
    holiday_nodes: np.ndarray  # nodes of each holiday, by label - 1
    frame: GridFrame
    rule: str  # what a holiday is, for this order
    area_mask: np.ndarray  # (rows, cols) bool: the survey area's nodes

    @property
    def holiday_area(self) -> float:
        return float(self.holiday_nodes.sum() * self.resolution ** 2)

    @property
    def failures(self) -> list[str]:
        out = []
        if self.order.full_coverage and self.dense_share < DENSITY_SHARE:  # 1b, 2: judged by line spacing
            out.append(f"{self.dense_share:.1%} of nodes hold {MIN_SOUNDINGS} soundings or more (needs "
                       f"{DENSITY_SHARE:.0%})")
        if self.tvu_share is not None and self.tvu_share < TVU_SHARE:
            out.append(f"{self.tvu_share:.1%} of the nodes within TVU (needs {TVU_SHARE:.0%})")
        if not self.order.full_coverage and self.coverage < self.order.coverage / 100.0:
            out.append(f"coverage {self.coverage:.1%} (needs {self.order.coverage:g}%)")
        if len(self.holiday_nodes):
            out.append(f"{len(self.holiday_nodes)} holidays, {self.holiday_area:.1f} m2")
        return out

    def as_dict(self) -> dict:
        return {"pass": not self.failures, "resolution_m": self.resolution, "nodes": self.nodes,
                "dense_share": round(self.dense_share, 4),
                "tvu_share": None if self.tvu_share is None else round(self.tvu_share, 4),
                "coverage_pct": round(100.0 * self.coverage, 2), "holidays": len(self.holiday_nodes),
                "holiday_area_m2": round(self.holiday_area, 1), "holiday_rule": self.rule, "fails": self.failures}


@dataclass
class QAResult:
    """The grid at the asked order's node size, every order's verdict, and what was read."""

    order: Order
    stats: NodeStats
    results: dict  # order name -> OrderResult, or a reason it was not assessed
    resolution_rule: str
    soundings: int
    tvu_measured: bool
    water: object  # the survey area's water (reach, metres)
    notes: list = field(default_factory=list)

    @property
    def asked(self) -> OrderResult:
        return self.results[self.order.name]

    def summary(self) -> dict:
        s, r = self.stats, self.asked
        frame = s.frame
        return {
            "standard": self.order.name, "order": self.order.title, "pass": not r.failures, "fails": r.failures,
            "resolution_m": frame.res, "resolution_rule": self.resolution_rule,
            "grid": {"rows": frame.rows, "cols": frame.cols, "epsg": frame.epsg},
            "area_m2": round(len(s.nodes) * frame.res ** 2, 1), "nodes": int(len(s.nodes)),
            "soundings": self.soundings, "soundings_in_area": int(s.count.sum()), "soundings_outside": s.outside,
            "dense_share": round(r.dense_share, 4), "tvu_share": None if r.tvu_share is None else round(r.tvu_share, 4),
            "coverage_pct": round(100.0 * r.coverage, 2),
            "holidays": {"count": len(r.holiday_nodes), "area_m2": round(r.holiday_area, 1),
                         "largest_m2": round(float(r.holiday_nodes.max() * frame.res ** 2), 1)
                         if len(r.holiday_nodes) else 0.0, "rule": r.rule},
            "orders": {name: (res.as_dict() if isinstance(res, OrderResult) else {"pass": None, "why": res})
                       for name, res in self.results.items()},
            "notes": list(self.notes),
        }


# ---------------------------------------------------------------- building the grid


def node_size_rule(order: Order, shallow_depth: float) -> tuple[float, str]:
    size = order.node_size(shallow_depth)
    feature = order.feature_size(shallow_depth)
    why = (f"half the {float(feature):g} m feature {order.title} must detect" if feature is not None
           else "NOAA's complete-coverage band (1 m to 20 m depth, 2 m to 40 m, 4 m to 80 m)")
    return size, f"{size:g} m nodes: {why}, at the survey's shallow depth {shallow_depth:.2f} m (5th percentile)"


def area_nodes(water, res: float, epsg: int) -> tuple[GridFrame, np.ndarray]:
    """The grid over the water's bounds and the sorted flat indexes of the nodes whose centres are in it."""
    from rasterio import features

    x0, y0, x1, y1 = water.bounds
    x0, y1 = math.floor(x0 / res) * res, math.ceil(y1 / res) * res
    frame = GridFrame(x0, y1, res, int(math.ceil((y1 - y0) / res)) + 1, int(math.ceil((x1 - x0) / res)) + 1, epsg)
    if frame.rows * frame.cols > 2_000_000_000:
        raise RiverCoverError(f"a {res:g} m grid over the reach has {frame.rows * frame.cols:,} nodes; give a shorter "
                              f"reach or a coarser --resolution")
    mask = features.rasterize([(water, 1)], out_shape=(frame.rows, frame.cols), transform=frame.transform,
                              fill=0, dtype="uint8")
    return frame, np.flatnonzero(mask.ravel()).astype(np.int64)


def grid_soundings(stream, water, order: Order, resolution: float | None = None, raster=None,
                   min_depth: float = 0.0, progress=None) -> tuple[NodeStats, str, np.ndarray]:
    """Stream the soundings onto the grid; (stats over the area, the resolution rule, the first chunk)."""
    chunks = iter(stream)
    first = next(chunks, None)
    if first is None:
        raise RiverCoverError("no soundings were read; give files with soundings (lon, lat, depth rows, LAS points "
                              "or a log with ranges)")
    shapely.prepare(water)
    probe = first[:: max(1, len(first) // 100_000)]
    inside = probe[shapely.contains_xy(water, probe[:, 0], probe[:, 1])]
    sample = inside[:, 2] if len(inside) else probe[:, 2]
    shallow = float(np.percentile(sample, SHALLOW_QUANTILE))
    if resolution is None:
        resolution, rule = node_size_rule(order, max(shallow, 0.0))
    else:
        rule = f"{resolution:g} m nodes: given (--resolution)"
    frame, nodes = area_nodes(water, resolution, stream.epsg)
    zeros = np.zeros(len(nodes))
    stats = NodeStats(frame, nodes, np.zeros(len(nodes), np.int64), zeros, zeros.copy(), float(np.median(sample)))
    stats.add(first)
    for block in chunks:
        stats.add(block)
        if progress is not None:
            progress(min(0.9, stream.read / 1e8), f"gridding soundings: {stream.read:,} read")
    return _without_shallow(stats, raster, min_depth), rule, first


def _without_shallow(stats: NodeStats, raster, min_depth: float) -> NodeStats:
    """The area less sounded nodes shallower than min_depth (empty ones were judged by the raster's cells,
    as `plan` judges them, when the area was drawn; without a raster they stay: they may be holidays)."""
    if min_depth <= 0:
        return stats
    keep = ~(stats.mean < min_depth)
    return NodeStats(stats.frame, stats.nodes[keep], stats.count[keep], stats.total[keep], stats.squares[keep],
                     stats.reference, stats.outside)


# ---------------------------------------------------------------- holidays and verdicts


def _full(frame: GridFrame, nodes: np.ndarray, values, fill=0, dtype=bool) -> np.ndarray:
    out = np.full(frame.rows * frame.cols, fill, dtype=dtype)
    out[nodes] = values
    return out.reshape(frame.rows, frame.cols)


def full_coverage_holidays(stats: NodeStats, order: Order, shallow: float, holiday_soundings: int):
    """(labels, nodes per holiday, rule): gaps that can hide a square of the order's feature size."""
    f = stats.frame
    feature = float(order.feature_size(shallow))
    k = max(1, int(math.ceil(feature / f.res - 1e-9)))
    hole = _full(f, stats.nodes, stats.count < holiday_soundings)
    labels, count = ndimage.label(hole, structure=np.ones((3, 3), bool))
    if not count:
        return labels, np.empty(0, np.int64), _rule_text(order, feature, k, holiday_soundings, f.res)
    fits = hole
    if k > 1:
        # the area's edge runs through the nodes next to it (centre outside, part of the node inside): a square
        # against the edge lies partly in them, so they may stand in the square for up to a quarter of its nodes
        area = _full(f, stats.nodes, True)
        edge = ndimage.binary_dilation(area, structure=np.ones((3, 3), bool)) & ~area
        clear = ndimage.minimum_filter((hole | edge).astype(np.uint8), size=k, mode="constant", cval=0).astype(bool)
        empty = ndimage.uniform_filter(hole.astype(np.float64), size=k, mode="constant") * (k * k)
        fits = clear & (empty >= EMPTY_SHARE * k * k - 1e-6) & hole
    keep = np.unique(labels[fits])
    keep = keep[keep > 0]
    return _relabelled(labels, keep) + (_rule_text(order, feature, k, holiday_soundings, f.res),)


def _rule_text(order, feature, k, holiday_soundings, res) -> str:
    fewer = "no sounding" if holiday_soundings <= 1 else f"fewer than {holiday_soundings} soundings"
    return (f"connected nodes with {fewer} holding a {feature:g} m square ({k} x {k} nodes of {res:g} m; at the "
            f"area's edge up to a quarter of them the edge's nodes): where the smallest feature {order.title} must "
            f"detect could hide")


def _relabelled(labels: np.ndarray, keep: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    lookup = np.zeros(int(labels.max()) + 1, np.int32)
    lookup[keep] = np.arange(1, len(keep) + 1, dtype=np.int32)
    out = lookup[labels]
    sizes = np.bincount(out.ravel(), minlength=len(keep) + 1)[1:]
    return out, sizes.astype(np.int64)


def spacing_holidays(stats: NodeStats, order: Order, mean_depth: float):
    """(labels, nodes per holiday, rule): for 1b and 2, water farther than half the line spacing from any sounding."""
    f = stats.frame
    spacing = iho_spacing(order.name, mean_depth)
    area = _full(f, stats.nodes, True)
    sounded = _full(f, stats.nodes, stats.count > 0)
    times, at_least = IHO_STANDARDS[order.name]
    rule = (f"water more than half the line spacing, max({times:g} x {mean_depth:.2f} m, {at_least:g} m) / 2 = "
            f"{spacing / 2:.1f} m, from any sounding")
    if not sounded.any():
        labels, n = ndimage.label(area, structure=np.ones((3, 3), bool))
        return _relabelled(labels, np.arange(1, n + 1)) + (rule,)
    far = ndimage.distance_transform_edt(~sounded, sampling=f.res) > spacing / 2.0
    labels, n = ndimage.label(area & far, structure=np.ones((3, 3), bool))
    return _relabelled(labels, np.arange(1, n + 1)) + (rule,)


def assess(stats: NodeStats, order: Order, shallow: float, holiday_soundings: int, tvu_measured: bool) -> OrderResult:
    """One order's verdict on `stats` (already at the order's node size)."""
    count = stats.count
    enough = count >= MIN_SOUNDINGS
    sounded = count > 0
    base = sounded if not order.full_coverage else np.ones(len(count), bool)
    dense = float(enough[base].mean()) if base.any() else 0.0
    tvu_share = None
    if tvu_measured and enough.any():
        ratio = Z95 * stats.sd[enough] / order.tvu(stats.mean[enough])
        tvu_share = float((ratio <= 1.0).mean())
    if order.full_coverage:
        labels, sizes, rule = full_coverage_holidays(stats, order, shallow, holiday_soundings)
    else:
        depth = stats.mean[sounded]
        labels, sizes, rule = spacing_holidays(stats, order, float(np.mean(depth)) if len(depth) else 0.0)
    return OrderResult(order, stats.frame.res, int(len(count)), dense, tvu_share,
                       float(sounded.mean()) if len(count) else 0.0, labels, sizes, stats.frame, rule,
                       _full(stats.frame, stats.nodes, True))


def run_qa(stream, water, order: Order, *, resolution: float | None = None, raster=None, min_depth: float = 0.0,
           holiday_soundings: int = 1, tvu_measured: bool = True, progress=None) -> QAResult:
    """The QA of the soundings of `stream` over `water` (the reach's, metres) for `order`, and every other order."""
    if raster is not None:  # the water `plan` surveys: the raster's cells at least min_depth deep
        water = shapely.intersection(water, raster.deep_water(min_depth))
        if water.is_empty:
            raise RiverCoverError(f"no water of the reach is {min_depth:g} m deep or more in the depth raster; lower "
                                  f"--min-depth or check the raster's units (metres)")
    stats, rule, first = grid_soundings(stream, water, order, resolution, raster, min_depth, progress)
    if not len(stats.nodes):
        raise RiverCoverError("the survey area is empty: no water of the reach is deeper than --min-depth")
    if stats.count.sum() == 0:
        raise RiverCoverError("no sounding falls on the reach's water; are the soundings of this river (and, for x/y "
                              "tables or LAS without a CRS, is --csv-epsg right)?")
    sounded = stats.count > 0
    shallow = float(np.nanpercentile(stats.mean[sounded], SHALLOW_QUANTILE))
    results = {}
    for name, other in ORDER_TABLE.items():
        size = other.node_size(max(shallow, 0.0))
        factor = size / stats.frame.res
        if other is order:
            factor = 1.0
        if factor < 1.0 - 1e-9 or abs(factor - round(factor)) > 1e-6:
            results[name] = (f"its {size:g} m nodes are not a whole multiple of this grid's {stats.frame.res:g} m; "
                             f"run qa with --standard {name}")
            continue
        results[name] = assess(stats.coarser(int(round(factor))), other, shallow, holiday_soundings, tvu_measured)
    notes = list(getattr(stream, "notes", []))
    if not tvu_measured:
        notes.append("TVU not assessed: swath-mode depths come from the depth raster, not from soundings")
    return QAResult(order, stats, results, rule, int(getattr(stream, "read", stats.count.sum())), tvu_measured,
                    water, notes)


# ---------------------------------------------------------------- outputs


def holiday_polygons(result: OrderResult):
    """(polygons in the grid's CRS, nodes of each), one per holiday."""
    from affine import Affine
    from rasterio import features

    labels = result.holiday_labels
    if not len(result.holiday_nodes):
        return [], result.holiday_nodes
    polys = []
    for k, window in enumerate(ndimage.find_objects(labels), start=1):  # each holiday traced in its own box
        own = (labels[window] == k).astype(np.uint8)
        transform = result.frame.transform * Affine.translation(window[1].start, window[0].start)
        polys.append(shapely.union_all([shapely.geometry.shape(g) for g, _ in
                                        features.shapes(own, mask=own > 0, transform=transform, connectivity=8)]))
    half = result.resolution / 2.0  # the gap's edge lies, on average, half a node into its sounded neighbours
    grown = shapely.buffer(polys, half, join_style="mitre")
    return [_polygonal(g) for g in _clipped_to_area(grown, result)], result.holiday_nodes


AREA_TILE = 64  # nodes: the survey area is cut into tiles this wide, so that each holiday is clipped by a few


def _clipped_to_area(geoms, result: "OrderResult"):
    """Each geometry clipped to the survey area (its nodes as polygons), by the area's tiles it meets: a
    reach's area is one polygon of tens of thousands of vertices, too many to intersect each holiday with."""
    from affine import Affine
    from rasterio import features

    f = result.frame
    tiles = []
    for r0 in range(0, f.rows, AREA_TILE):
        for c0 in range(0, f.cols, AREA_TILE):
            block = result.area_mask[r0:r0 + AREA_TILE, c0:c0 + AREA_TILE]
            if not block.any():
                continue
            transform = f.transform * Affine.translation(c0, r0)
            mask = block.astype(np.uint8)
            tiles += [shapely.geometry.shape(g) for g, _ in features.shapes(mask, mask=mask > 0, transform=transform)]
    tree = shapely.STRtree(tiles)
    out = []
    for g in geoms:
        near = tree.query(g, predicate="intersects")
        out.append(shapely.intersection(g, shapely.union_all([tiles[i] for i in near])) if len(near) else shapely.Polygon())
    return out


def _polygonal(geom):
    """The polygons of a geometry (an intersection may add lines and points where edges touch), as a
    Polygon or a MultiPolygon."""
    parts = [g for g in shapely.get_parts(geom) if g.geom_type == "Polygon" and not g.is_empty]
    if len(parts) == 1:
        return parts[0]
    return shapely.MultiPolygon(parts) if parts else shapely.Polygon()


def holiday_features(qa: QAResult, polys, raster=None) -> list[dict]:
    """GeoJSON features (WGS84) of the asked order's holidays (`polys`, holiday_polygons): id, name, area, nodes,
    depth (the raster's at a point inside, else the nearest sounded node's), a point inside."""
    from ..geo.crs import to_lonlat

    result = qa.asked
    nodes = result.holiday_nodes
    out = []
    for k, (poly, n) in enumerate(zip(polys, nodes), start=1):
        centre = np.asarray(poly.representative_point().coords[0])
        depth = None
        if raster is not None:
            d = raster.at(centre[None])[0]
            depth = None if not np.isfinite(d) else round(float(d), 2)
        if depth is None:
            depth = _nearest_depth(qa.stats, centre)
        geom = shapely.transform(poly, lambda p: to_lonlat(p, qa.stats.frame.epsg))
        lon, lat = to_lonlat(centre[None], qa.stats.frame.epsg)[0]
        out.append({"type": "Feature", "geometry": shapely.geometry.mapping(shapely.set_precision(geom, 1e-8)),
                    "properties": {"id": k, "name": f"H{k:03d}", "area_m2": round(float(poly.area), 2),
                                   "node_area_m2": round(float(n) * result.resolution ** 2, 2), "nodes": int(n), "depth_m": depth, "lon": round(float(lon), 7),
                                   "lat": round(float(lat), 7), "order": qa.order.name}})
    return out


def _nearest_depth(stats: NodeStats, xy) -> float | None:
    sounded = stats.count > 0
    if not sounded.any():
        return None
    centres = stats.frame.centres(stats.nodes[sounded])
    k = int(np.argmin(np.hypot(*(centres - xy).T)))
    return round(float(stats.mean[sounded][k]), 2)


def write_holidays(qa: QAResult, features: list[dict], path: str) -> None:
    import json

    from ..fileio import atomic_write

    doc = {"type": "FeatureCollection", "name": "rivercover holidays", "features": features,
           "rivercover": {"kind": "holidays", "order": qa.order.name, "epsg": qa.stats.frame.epsg,
                          "resolution_m": qa.stats.frame.res}}
    with atomic_write(path) as fh:
        json.dump(doc, fh)


BANDS = ("count", "depth", "sd", "tvu_ratio")


def grid_bands(qa: QAResult, rows: slice | None = None) -> np.ndarray:
    """(4, rows, cols) float32 of the grid (or of a range of its rows); NaN off the area."""
    s, f = qa.stats, qa.stats.frame
    r0, r1 = (0, f.rows) if rows is None else (rows.start, min(rows.stop, f.rows))
    lo, hi = np.searchsorted(s.nodes, [r0 * f.cols, r1 * f.cols])  # nodes are sorted row by row
    out = np.full((4, (r1 - r0) * f.cols), np.nan, np.float32)
    out[:, s.nodes[lo:hi] - r0 * f.cols] = node_bands_of(qa, lo, hi)
    return out.reshape(4, r1 - r0, f.cols)


def node_bands_of(qa: QAResult, lo: int, hi: int) -> np.ndarray:
    s = qa.stats
    count, total, squares = s.count[lo:hi], s.total[lo:hi], s.squares[lo:hi]
    part = NodeStats(s.frame, s.nodes[lo:hi], count, total, squares, s.reference)
    ratio = Z95 * part.sd / qa.order.tvu(part.mean)
    return np.vstack([count, part.mean, part.sd, ratio]).astype(np.float32)


NODATA = -9999.0
WINDOW_ROWS = 512  # the GeoTIFF is written this many rows at a time (a 0.25 m grid of a reach is 70 M nodes)


def write_qa_geotiff(qa: QAResult, path: str) -> None:
    """The grid's four bands (BANDS), float32, nodata off the survey area, written atomically."""
    import rasterio

    from rasterio.windows import Window

    from ..fileio import atomic_path

    f = qa.stats.frame
    profile = {"driver": "GTiff", "width": f.cols, "height": f.rows, "count": len(BANDS), "dtype": "float32",
               "crs": f"EPSG:{f.epsg}", "transform": f.transform, "nodata": NODATA, "compress": "deflate",
               "predictor": 3}
    if f.rows >= 256 and f.cols >= 256:
        profile.update(tiled=True, blockxsize=256, blockysize=256)
    with atomic_path(path) as tmp:
        with rasterio.open(tmp, "w", **profile) as ds:
            for r0 in range(0, f.rows, WINDOW_ROWS):
                bands = grid_bands(qa, slice(r0, r0 + WINDOW_ROWS))
                bands[~np.isfinite(bands)] = NODATA
                ds.write(bands, window=Window(0, r0, f.cols, bands.shape[1]))
            for k, name in enumerate(BANDS, start=1):
                ds.set_band_description(k, name)
            ds.update_tags(SOFTWARE="rivercover", ORDER=qa.order.name, RESOLUTION_RULE=qa.resolution_rule,
                           PASS=str(not qa.asked.failures))
