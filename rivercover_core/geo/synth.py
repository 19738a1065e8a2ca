"""Synthetic meandering rivers with known truth, for property tests and the demo.

The centreline follows the Kinoshita curve (Kinoshita 1961; Parker et al. 1983):
    theta(s) = theta0 sin(k s) + theta0^3 (Js cos(3 k s) - Jf sin(3 k s)),  k = 2 pi / wavelength
with skewness Js and flatness Jf. The width varies along s; islands are optional ellipses in the
channel. Output: the water polygon in a UTM CRS, a GeoTIFF mask, a GeoJSON polygon, and the truth,
with a depth truth raster: a section deepest at the thalweg, which moves toward the outer bank of bends.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field

import numpy as np
import shapely

from ..fileio import atomic_path, atomic_write
from .crs import to_metric, utm_epsg
from .river import River
from .vectors import polygons_of


@dataclass(frozen=True)
class SynthParams:
    seed: int = 0
    length: float = 4000.0  # reach centreline length, m
    width: float = 100.0  # mean width, m
    width_variation: float = 0.25  # relative amplitude of the width change along s
    wavelength_widths: float = 12.0  # meander wavelength in widths
    theta0: float = 1.2  # maximum angle to the mean direction, rad
    skewness: float = 0.02
    flatness: float = 0.02
    islands: int = 0
    heading: float = 0.0  # mean flow direction, rad from east (counter-clockwise)
    lon: float = -80.65  # where it lies
    lat: float = 33.76
    pixel: float | None = None  # mask pixel size, m (default width / 20)
    max_depth: float = 4.0  # the thalweg's depth, m (the depth truth raster)
    bank_depth: float = 0.3  # depth at the banks, m


@dataclass(frozen=True)
class SynthRiver:
    params: SynthParams
    river: River
    s: np.ndarray  # true stations along the reach, from the upstream end
    xy: np.ndarray  # true centreline
    width: np.ndarray  # true width
    curvature: np.ndarray  # true signed curvature (> 0 turning left)
    upstream: tuple[float, float]  # lon, lat
    downstream: tuple[float, float]
    islands: list = field(default_factory=list)

    @property
    def length(self) -> float:
        return float(self.s[-1])


def kinoshita_theta(s, p: SynthParams):
    k = 2 * np.pi / (p.wavelength_widths * p.width)
    t0 = p.theta0
    theta = t0 * np.sin(k * s) + t0**3 * (p.skewness * np.cos(3 * k * s) - p.flatness * np.sin(3 * k * s))
    dtheta = t0 * k * np.cos(k * s) + t0**3 * 3 * k * (-p.skewness * np.sin(3 * k * s) - p.flatness * np.cos(3 * k * s))
    return theta + p.heading, dtheta


def make_synth(p: SynthParams) -> SynthRiver:
    rng = np.random.default_rng(p.seed)
    ds = p.width / 40.0
    lead = 1.5 * p.width  # straight water beyond each end, so the ends sit inside the river
    s_all = np.arange(-lead, p.length + lead + ds, ds)
    theta, curv = kinoshita_theta(np.clip(s_all, 0, p.length), p)
    curv = np.where((s_all < 0) | (s_all > p.length), 0.0, curv)
    xy = np.column_stack([np.cumsum(np.cos(theta)) * ds, np.cumsum(np.sin(theta)) * ds])
    phase = rng.uniform(0, 2 * np.pi)
    width = p.width * (1 + p.width_variation * np.sin(2 * np.pi * s_all / (3.1 * p.wavelength_widths * p.width) + phase))
    origin_epsg = utm_epsg(p.lon, p.lat)
    x0, y0 = to_metric((p.lon, p.lat), origin_epsg)
    xy = xy - xy[np.searchsorted(s_all, 0.0)] + (x0, y0)
    return _finish(p, rng, s_all, xy, width, curv, theta, origin_epsg)


def _finish(p, rng, s_all, xy, width, curv, theta, epsg) -> SynthRiver:
    normal = np.column_stack([-np.sin(theta), np.cos(theta)])
    left = xy + normal * (width / 2)[:, None]
    right = xy - normal * (width / 2)[:, None]
    quads = np.stack([right[:-1], right[1:], left[1:], left[:-1]], axis=1)
    water = shapely.union_all(shapely.convex_hull(shapely.multipoints(quads)))
    islands = []
    if p.islands:
        inner = np.flatnonzero((s_all > 0.1 * p.length) & (s_all < 0.9 * p.length))
        for i in rng.permutation(inner)[: 50 * p.islands]:
            if len(islands) == p.islands:
                break
            w = width[i]
            ell = shapely.affinity.scale(shapely.Point(0, 0).buffer(1.0, quad_segs=16),
                                         rng.uniform(0.4, 0.8) * w, rng.uniform(0.08, 0.15) * w)
            ell = shapely.affinity.rotate(ell, np.degrees(theta[i]), origin=(0, 0), use_radians=False)
            ell = shapely.affinity.translate(ell, *(xy[i] + normal[i] * rng.uniform(-0.1, 0.1) * w))
            apart = all(ell.distance(other) > 2 * w for other in islands)
            if apart and water.buffer(-0.25 * w).contains(ell):
                islands.append(ell)
                water = water.difference(ell)
    water = shapely.union_all(polygons_of(water))
    river = River(water=water, epsg=epsg, source=f"synth seed {p.seed}")
    reach = (s_all >= 0) & (s_all <= p.length)
    s = s_all[reach] - s_all[reach][0]
    up = river.to_lonlat(xy[reach][0])
    dn = river.to_lonlat(xy[reach][-1])
    return SynthRiver(params=p, river=river, s=s, xy=xy[reach], width=width[reach], curvature=curv[reach],
                      upstream=tuple(map(float, up)), downstream=tuple(map(float, dn)), islands=islands)


def mask_raster(river: SynthRiver, geographic: bool = False, pixel: float | None = None, speckle: float = 0.0,
                seed: int = 0):
    """The river as a 0/1 mask: (array, affine transform, CRS string).

    geographic: in EPSG:4326 degrees instead of the river's UTM metres. speckle: the share of
    pixels flipped at random (salt-and-pepper noise of a classified satellite image).
    """
    from rasterio.features import rasterize
    from rasterio.transform import from_origin

    px = pixel or river.params.width / 20.0
    water = river.river.water
    crs = f"EPSG:{river.river.epsg}"
    if geographic:
        water = shapely.transform(water, lambda xy: river.river.to_lonlat(xy))
        lat = water.centroid.y
        px = (px / 111_320.0, px / (111_320.0 * np.cos(np.radians(lat))))  # (dy, dx) degrees
        crs = "EPSG:4326"
    dy, dx = (px, px) if np.isscalar(px) else px
    x0, y0, x1, y1 = water.bounds
    x0, y0, x1, y1 = x0 - 5 * dx, y0 - 5 * dy, x1 + 5 * dx, y1 + 5 * dy
    cols, rows = int(np.ceil((x1 - x0) / dx)), int(np.ceil((y1 - y0) / dy))
    transform = from_origin(x0, y1, dx, dy)
    mask = rasterize([water], out_shape=(rows, cols), transform=transform, fill=0, default_value=1, dtype="uint8")
    if speckle > 0:
        flip = np.random.default_rng(seed).random(mask.shape) < speckle
        mask = np.where(flip, 1 - mask, mask).astype("uint8")
    return mask, transform, crs


def write_mask(river: SynthRiver, path: str, **kwargs) -> str:
    """mask_raster to a GeoTIFF, atomically."""
    import rasterio

    mask, transform, crs = mask_raster(river, **kwargs)
    with atomic_path(path) as tmp:
        with rasterio.open(tmp, "w", driver="GTiff", width=mask.shape[1], height=mask.shape[0], count=1,
                           dtype="uint8", crs=crs, transform=transform, compress="deflate") as ds:
            ds.write(mask, 1)
    return path


def true_depth(river: SynthRiver, xy: np.ndarray) -> np.ndarray:
    """The depth truth at points (metres, the river's CRS): across each section from bank_depth at the
    banks to max_depth at the thalweg, a parabola either side of it; the thalweg sits up to half the half
    width toward the outer bank of bends. Points off the water get nan."""
    from scipy.spatial import cKDTree

    p = river.params
    xy = np.atleast_2d(np.asarray(xy, float))
    theta = np.arctan2(*np.gradient(river.xy, axis=0).T[::-1])
    normal = np.column_stack([-np.sin(theta), np.cos(theta)])
    _, i = cKDTree(river.xy).query(xy)
    eta = np.einsum("ij,ij->i", xy - river.xy[i], normal[i]) / (river.width[i] / 2)
    thalweg = -0.5 * np.tanh(5.0 * river.curvature[i] * river.width[i] / 2)  # left turn: the right bank is outer
    across = np.where(eta > thalweg, (eta - thalweg) / (1 - thalweg), (thalweg - eta) / (1 + thalweg))
    depth = p.bank_depth + (p.max_depth - p.bank_depth) * (1 - np.clip(across, 0, 1) ** 2)
    return np.where(shapely.contains_xy(river.river.water, xy[:, 0], xy[:, 1]), depth, np.nan)


def write_depth(river: SynthRiver, path: str, pixel: float | None = None) -> str:
    """The depth truth as a float32 GeoTIFF in the river's UTM CRS, nodata -9999 off the water."""
    import rasterio
    from rasterio.transform import from_origin

    px = pixel or river.params.width / 20.0
    x0, y0, x1, y1 = river.river.water.bounds
    cols, rows = int(np.ceil((x1 - x0) / px)) + 2, int(np.ceil((y1 - y0) / px)) + 2
    transform = from_origin(x0 - px, y1 + px, px, px)
    c, r = np.meshgrid(np.arange(cols) + 0.5, np.arange(rows) + 0.5)
    x, y = transform * (c.ravel(), r.ravel())
    depth = true_depth(river, np.column_stack([x, y])).reshape(rows, cols)
    with atomic_path(path) as tmp:
        with rasterio.open(tmp, "w", driver="GTiff", width=cols, height=rows, count=1, dtype="float32",
                           crs=f"EPSG:{river.river.epsg}", transform=transform, nodata=-9999.0,
                           compress="deflate") as ds:
            ds.write(np.nan_to_num(depth, nan=-9999.0).astype("float32"), 1)
    return path


def write_synth(river: SynthRiver, folder: str) -> dict:
    """Write river_mask.tif, depth.tif (the depth truth), river.geojson, truth.json, upstream.txt,
    downstream.txt into folder."""
    os.makedirs(folder, exist_ok=True)
    p = river.params
    paths = {k: os.path.join(folder, v) for k, v in
             dict(mask="river_mask.tif", depth="depth.tif", polygon="river.geojson", truth="truth.json",
                  upstream="upstream.txt", downstream="downstream.txt").items()}
    write_mask(river, paths["mask"])
    write_depth(river, paths["depth"])
    to_ll = river.river.to_lonlat
    polys = []
    for poly in polygons_of(river.river.water):
        rings = [to_ll(np.asarray(poly.exterior.coords)).tolist()] + [to_ll(np.asarray(r.coords)).tolist() for r in poly.interiors]
        polys.append(rings)
    doc = {"type": "FeatureCollection", "features": [{
        "type": "Feature", "properties": {"name": f"synthetic river seed {p.seed}"},
        "geometry": {"type": "MultiPolygon", "coordinates": polys}}]}
    with atomic_write(paths["polygon"]) as fh:
        json.dump(doc, fh)
    truth = {"params": p.__dict__, "epsg": river.river.epsg, "length_m": river.length,
             "upstream": river.upstream, "downstream": river.downstream,
             "s": river.s.round(3).tolist(), "centreline_lonlat": to_ll(river.xy).round(8).tolist(),
             "width": river.width.round(3).tolist(), "curvature": river.curvature.round(8).tolist(),
             "islands": len(river.islands)}
    with atomic_write(paths["truth"]) as fh:
        json.dump(truth, fh)
    for key in ("upstream", "downstream"):
        with atomic_write(paths[key]) as fh:
            fh.write("%.8f,%.8f\n" % getattr(river, key))
    return paths
