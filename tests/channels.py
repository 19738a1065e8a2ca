"""Synthetic channels with closed-form geometry (straight, arc, sine) and a constant current raster,
for the simulator, current and optimal-planner tests."""
from __future__ import annotations

import numpy as np
import shapely

from rivercover_core.geo.river import River
from rivercover_core.model.channel import Channel

EPSG = 32617  # UTM 17N (the Congaree's zone)
X0, Y0 = 500_000.0, 3_740_000.0


def centreline_channel(xy: np.ndarray, width, epsg: int = EPSG, lead: float | None = None) -> Channel:
    """A Channel of width `width` (scalar or per station) about a downstream-ordered centreline.

    The river's water runs `lead` (default one width) straight on past both ends, as a reach cut from a
    longer river does."""
    xy = np.asarray(xy, float)
    s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(xy, axis=0).T))]
    d = np.gradient(xy, s, axis=0)
    tangent = d / np.hypot(*d.T)[:, None]
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    half = np.broadcast_to(np.asarray(width, float), s.shape) / 2.0
    theta = np.unwrap(np.arctan2(tangent[:, 1], tangent[:, 0]))
    curvature = np.gradient(theta, s)

    def strip(points, t, h):
        nrm = np.column_stack([-t[:, 1], t[:, 0]])
        left, right = points + nrm * h[:, None], points - nrm * h[:, None]
        quads = np.stack([right[:-1], right[1:], left[1:], left[:-1]], axis=1)
        return shapely.union_all(shapely.convex_hull(shapely.multipoints(quads)))

    reach = strip(xy, tangent, half)
    lead = float(2 * half.max() if lead is None else lead)
    before = xy[0] - tangent[0] * np.linspace(lead, 0, 5)[:, None]
    after = xy[-1] + tangent[-1] * np.linspace(0, lead, 5)[:, None]
    ends = shapely.union_all([strip(before, np.repeat(tangent[:1], 5, 0), np.full(5, half[0])),
                              strip(after, np.repeat(tangent[-1:], 5, 0), np.full(5, half[-1]))])
    river = River(water=shapely.union_all([reach, ends]), epsg=epsg, source="synthetic")
    return Channel(river=river, water=reach, s=s, xy=xy, tangent=tangent, normal=normal, left=half.copy(),
                   right=half.copy(), curvature=curvature, upstream=tuple(xy[0]), downstream=tuple(xy[-1]))


def straight_channel(length=1000.0, width=100.0, heading_deg=0.0, origin=(X0, Y0), ds=5.0, epsg=EPSG) -> Channel:
    """Flowing toward `heading_deg` (counter-clockwise from the CRS's +x)."""
    s = np.linspace(0.0, length, int(round(length / ds)) + 1)
    t = np.array([np.cos(np.radians(heading_deg)), np.sin(np.radians(heading_deg))])
    return centreline_channel(np.asarray(origin, float) + s[:, None] * t, width, epsg)


def arc_channel(radius=400.0, angle_deg=90.0, lead=600.0, width=100.0, ds=2.0, left=True) -> tuple[Channel, float, float]:
    """Straight `lead`, an arc turning left (or right) through angle_deg, straight `lead` again, flowing
    toward +x at first. Returns the channel and the chainages where the arc starts and ends."""
    arc = np.radians(angle_deg) * radius
    s = np.arange(0.0, 2 * lead + arc + ds / 2, ds)
    sign = 1.0 if left else -1.0
    theta = sign * np.clip(s - lead, 0.0, arc) / radius
    step = np.diff(s)
    mid = 0.5 * (theta[1:] + theta[:-1])
    xy = np.vstack([[0.0, 0.0], np.cumsum(np.column_stack([np.cos(mid), np.sin(mid)]) * step[:, None], axis=0)])
    return centreline_channel(xy + (X0, Y0), width), lead, lead + arc


def sine_channel(length=1200.0, wavelength=800.0, amplitude=120.0, width=60.0, ds=3.0) -> Channel:
    x = np.arange(0.0, length + ds / 2, ds)
    return centreline_channel(np.column_stack([x + X0, Y0 + amplitude * np.sin(2 * np.pi * x / wavelength)]), width)


def write_uv_raster(path, west, north, east, south, u, v, crs="EPSG:4326", shape=(20, 20), descriptions=("u", "v"),
                    nodata=None, mask=None):
    """A two-band GeoTIFF of constant bands over a box (mask: cells set to nodata)."""
    import rasterio
    from rasterio.transform import from_bounds

    rows, cols = shape
    a = np.full(shape, u, np.float32)
    b = np.full(shape, v, np.float32)
    if mask is not None:
        a[mask], b[mask] = nodata, nodata
    with rasterio.open(path, "w", driver="GTiff", width=cols, height=rows, count=2, dtype="float32", crs=crs,
                       transform=from_bounds(west, south, east, north, cols, rows), nodata=nodata) as ds:
        ds.write(a, 1)
        ds.write(b, 2)
        for i, d in enumerate(descriptions, start=1):
            ds.set_band_description(i, d)
