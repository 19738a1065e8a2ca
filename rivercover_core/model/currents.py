"""Current models: a depth-averaged velocity (m/s) at any point of the water, vectorised.

Every model has `velocity(xy) -> (N, 2)` for points (N, 2) in the river's metric CRS, `describe()`
(plain facts for JSON output) and `warnings` (notes for the user, e.g. a raster that covers only part
of the reach). Three sources:

- `GeometricCurrent`: from the channel model alone (continuity, a Manning cross-section profile and
  the Ikeda-Parker-Sawai (1981) linear bend flow).
- `RasterCurrent`: a GeoTIFF with u/v bands (or speed and direction bands), in any CRS, sampled
  bilinearly.
- `PointCurrent`: ADCP or drifter measurements (CSV), interpolated over the water by inverse distance
  in the channel's (s, n) frame.

Directions in files follow the oceanographic convention: the direction the water flows TOWARD, in
degrees clockwise from north (90 = flowing east).
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy import ndimage
from scipy.signal import lfilter
from scipy.spatial import cKDTree

from ..errors import RiverCoverError
from ..geo.crs import WGS84, transform_points, transform_xy, transformer
from ..geo.river import RasterFrame
from ..options import CURRENT_SPEED, FLOW_DEPTH, FRICTION, GAMMA
from ..threads import chunk_size, parallel_map
from .channel import Channel

# Congaree field-trial defaults (PAPER.md; the bench's reference scenario)
MEAN_SPEED, DEPTH = CURRENT_SPEED, FLOW_DEPTH  # the options' defaults, as FRICTION and GAMMA
OMEGA = -1.0  # IPS coefficient of the local (potential-flow) curvature term
MAX_EXCESS = 0.9  # |e| is clipped here so the speed stays positive across the section
BANK_DEPTH = 0.1  # depth at the banks as a share of the deepest point (keeps f > 0 at the banks)


class CurrentModel:
    """Interface: velocity at points of the water."""

    warnings: tuple[str, ...] = ()

    def velocity(self, xy) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def describe(self) -> dict:  # pragma: no cover - interface
        raise NotImplementedError

    def speed(self, xy) -> np.ndarray:
        return np.hypot(*self.velocity(xy).T)


def _points(xy) -> np.ndarray:
    p = np.asarray(xy, dtype=float)
    return p.reshape(-1, 2)


# ---------------------------------------------------------------- uniform


@dataclass(frozen=True)
class UniformCurrent(CurrentModel):
    """The same velocity (vx east-ish, vy north-ish in the river's CRS) everywhere; zero by default."""

    vx: float = 0.0
    vy: float = 0.0

    def velocity(self, xy) -> np.ndarray:
        p = _points(xy)
        return np.tile(np.array([self.vx, self.vy], float), (len(p), 1))

    def describe(self) -> dict:
        return {"model": "uniform", "velocity_m_s": [self.vx, self.vy]}


# ---------------------------------------------------------------- geometric (IPS bend flow)

VELOCITY_CHUNK = 32_768  # points looked up at a time: a simulation samples millions, whose temporaries (tens a
# point) as whole arrays cost more in memory traffic than in arithmetic (the 517 km Jurua's joins: about 30% more);
# the chunks are shared out to the worker threads (threads.py)


def lateral_profile(eta, bank_depth: float = BANK_DEPTH, exponent: float = 2.0) -> np.ndarray:
    """f(eta): depth-averaged speed across the section relative to the section mean (mean 1 over [-1, 1]).

    The section is h(eta) = h_bank + (1 - h_bank)(1 - |eta|^p) (a parabola for p = 2); with one energy
    slope across it, Manning gives u proportional to h^(2/3).
    """
    def raw(e):
        e = np.clip(np.abs(np.asarray(e, float)), 0.0, 1.0)
        return (bank_depth + (1.0 - bank_depth) * (1.0 - e**exponent)) ** (2.0 / 3.0)

    grid = np.linspace(-1.0, 1.0, 4001)
    mean = np.trapz(raw(grid), grid) / 2.0
    return raw(eta) / mean


def relaxed_curvature(curvature: np.ndarray, ds: float, relaxation_length: float) -> np.ndarray:
    """int_0^inf G(x) C(s - x) dx / int_0^inf G(x) dx with G(x) = exp(-x / relaxation_length).

    A causal first-order filter on stations `ds` apart (the discrete kernel's weights sum to 1);
    upstream of the first station the curvature is taken equal to the first station's.
    """
    c = np.asarray(curvature, float)
    if len(c) == 0:
        return c
    a = float(np.exp(-ds / relaxation_length))
    out, _ = lfilter([1.0 - a], [1.0, -a], c, zi=[a * c[0]])
    return out


def bank_excess(curvature, half_width, ds: float, depth: float, friction: float, gamma: float,
                omega: float = OMEGA, limit: float = MAX_EXCESS) -> np.ndarray:
    """e(s) = u_b / U = b [Omega C(s) + Gamma <C>(s)] of the IPS linear bend model, clipped to +-limit.

    <C> is the curvature relaxed over H / (2 Cf) upstream. With u = U f (1 - e eta), e > 0 is faster
    water at eta = -1 (the right bank, the outer bank of a left turn, C > 0).
    """
    lagged = relaxed_curvature(curvature, ds, depth / (2.0 * friction))
    e = np.asarray(half_width, float) * (omega * np.asarray(curvature, float) + gamma * lagged)
    return np.clip(e, -limit, limit)


def uniform_resample(s: np.ndarray, values: np.ndarray, ds: float) -> tuple[np.ndarray, np.ndarray]:
    n = max(2, int(np.ceil((s[-1] - s[0]) / ds)) + 1)
    grid = np.linspace(s[0], s[-1], n)
    return grid, np.interp(grid, s, values)


@dataclass(frozen=True, eq=False)
class GeometricCurrent(CurrentModel):
    """u(s, n) = U(s) f(eta) (1 - e(s) eta) along the centreline tangent.

    U(s) = Q / (W(s) H) with Q = mean_speed * mean(W) * H (continuity, W from `continuity_width`),
    f from `lateral_profile`, e(s) from `bank_excess`. eta = n / left on the left of the centreline and
    n / right on its right, so eta = +1 at the left bank and -1 at the right; points off the water take
    the value at the nearest bank.
    """

    channel: Channel
    mean_speed: float = MEAN_SPEED
    depth: float = DEPTH
    friction: float = FRICTION
    gamma: float = GAMMA
    omega: float = OMEGA
    bank_depth: float = BANK_DEPTH
    max_excess: float = MAX_EXCESS
    warnings: tuple[str, ...] = ()

    def __post_init__(self):
        check_positive("mean current speed", self.mean_speed, allow_zero=True)
        check_positive("depth", self.depth)
        check_positive("friction coefficient", self.friction)
        if not 0.0 < self.bank_depth <= 1.0:
            raise RiverCoverError(f"the bank depth share must be in (0, 1], not {self.bank_depth}")
        if not np.isfinite(self.gamma):
            raise RiverCoverError(f"--gamma must be a number, not {self.gamma}")
        if not 0.002 <= self.friction <= 0.01:
            note = (f"the friction coefficient {self.friction:g} is outside the usual 0.002-0.01 of rivers; "
                    f"the bend flow relaxes over H / (2 Cf) = {self.relaxation_length:.0f} m")
            object.__setattr__(self, "warnings", tuple(self.warnings) + (note,))

    @cached_property
    def _along(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """U at the channel's stations; a uniform chainage grid and e(s) on it."""
        ch = self.channel
        width = continuity_width(ch)
        U = self.mean_speed * float(np.mean(ch.width)) / np.maximum(width, 1e-6)
        grid, curv = uniform_resample(ch.s, ch.curvature, ch.ds)
        half = np.interp(grid, ch.s, width) / 2.0
        e = bank_excess(curv, half, float(grid[1] - grid[0]), self.depth, self.friction, self.gamma,
                        self.omega, self.max_excess)
        return U, grid, e

    @property
    def relaxation_length(self) -> float:
        return self.depth / (2.0 * self.friction)

    def section_speed(self, s) -> np.ndarray:
        """U(s), the section's mean speed by continuity."""
        return np.interp(np.asarray(s, float), self.channel.s, self._along[0])

    def excess(self, s) -> np.ndarray:
        """e(s), the bank excess (> 0: faster at the right bank, eta = -1)."""
        _, grid, e = self._along
        return np.interp(np.asarray(s, float), grid, e)

    def speed_sn(self, s, eta) -> np.ndarray:
        """Downstream speed at chainage s and relative offset eta (+1 left bank, -1 right bank)."""
        s = np.asarray(s, float)
        eta = np.clip(np.asarray(eta, float), -1.0, 1.0)
        return self.section_speed(s) * lateral_profile(eta, self.bank_depth) * (1.0 - self.excess(s) * eta)

    def velocity(self, xy) -> np.ndarray:
        ch = self.channel
        p = _points(xy)
        if len(p) == 0:
            return np.empty((0, 2))
        chunk = chunk_size(VELOCITY_CHUNK)
        if len(p) > chunk:  # pointwise: the same numbers, its temporaries kept small, chunks on the threads
            return np.concatenate(parallel_map(self.velocity, [p[i:i + chunk] for i in range(0, len(p), chunk)]))
        s, n = ch.to_sn(p)
        left, right = ch.at(s, "left"), ch.at(s, "right")
        eta = np.where(n >= 0, n / np.maximum(left, 1e-9), n / np.maximum(right, 1e-9))
        tangent, _ = _frame_at(ch, s)
        return tangent * self.speed_sn(s, eta)[:, None]

    def describe(self) -> dict:
        return {"model": "geometric", "mean_speed_m_s": self.mean_speed, "depth_m": self.depth,
                "friction": self.friction, "gamma": self.gamma, "omega": self.omega,
                "relaxation_length_m": round(self.relaxation_length, 1),
                "max_bank_excess": round(float(np.max(np.abs(self._along[2]))), 3)}


def continuity_width(channel, low: float = 0.5, high: float = 2.0) -> np.ndarray:
    """The width the mean flow sees: smoothed over one median width (the flow does not follow the banks
    below that scale) and kept within [low, high] x the median width. A narrower section is deeper, which
    a constant H ignores; and the end sections of a reach cut from a longer river are often short."""
    w = ndimage.gaussian_filter1d(channel.width, max(1.0, channel.median_width / channel.ds), mode="nearest")
    return np.clip(w, low * channel.median_width, high * channel.median_width)


def check_positive(name: str, value, allow_zero: bool = False) -> None:
    ok = np.isfinite(value) and (value >= 0 if allow_zero else value > 0)
    if not ok:
        raise RiverCoverError(f"the {name} must be {'>= 0' if allow_zero else '> 0'}, not {value}")


# ---------------------------------------------------------------- vectors between CRSs


def north_in(points_src: np.ndarray, to_dst, delta: float) -> np.ndarray:
    """Unit vectors in the destination CRS along the source CRS's +y (north) at each source point."""
    x, y = points_src[:, 0], points_src[:, 1]
    x0, y0 = transform_xy(to_dst, x, y)
    x1, y1 = transform_xy(to_dst, x, y + delta)
    d = np.column_stack([x1 - x0, y1 - y0])
    return d / np.maximum(np.hypot(*d.T), 1e-300)[:, None]


def rotate_east_north(east: np.ndarray, north: np.ndarray, north_dir: np.ndarray) -> np.ndarray:
    """(east, north) components to a vector in a CRS whose image of north is `north_dir` (conformal)."""
    east_dir = np.column_stack([north_dir[:, 1], -north_dir[:, 0]])
    return east[:, None] * east_dir + north[:, None] * north_dir


def speed_direction_to_east_north(speed, direction_deg) -> tuple[np.ndarray, np.ndarray]:
    """Speed and direction TOWARD (degrees clockwise from north) to east and north components."""
    a = np.radians(np.asarray(direction_deg, float))
    sp = np.asarray(speed, float)
    return sp * np.sin(a), sp * np.cos(a)


# ---------------------------------------------------------------- raster


@dataclass(frozen=True, eq=False)
class RasterCurrent(RasterFrame, CurrentModel):
    """A gridded current: east/north components (u, v, m/s) on the raster's grid, sampled bilinearly.

    u is along the raster's +x (east for a geographic CRS) and v along its +y (north); the vectors are
    turned into the river's CRS by the local angle between the two CRSs' norths. Cells without data
    take the nearest cell's value; points outside the raster take the nearest edge cell's.
    """

    u: np.ndarray  # (rows, cols)
    v: np.ndarray
    transform: object  # affine.Affine of the raster
    crs_wkt: str
    river_epsg: int
    source: str = ""
    warnings: tuple[str, ...] = ()

    def raster_points(self, xy) -> np.ndarray:
        p = _points(xy)
        return transform_points(self._to_raster, p) if len(p) else np.empty((0, 2))

    def sample_grid(self, raster_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        col, row = self.fractional_cells(raster_xy)
        rows, cols = self.u.shape
        col = np.clip(col, 0.0, cols - 1.0)
        row = np.clip(row, 0.0, rows - 1.0)
        return (ndimage.map_coordinates(self.u, [row, col], order=1, mode="nearest"),
                ndimage.map_coordinates(self.v, [row, col], order=1, mode="nearest"))

    def velocity(self, xy) -> np.ndarray:
        q = self.raster_points(xy)
        if len(q) == 0:
            return np.empty((0, 2))
        u, v = self.sample_grid(q)
        delta = 1e-3 * min(abs(self.transform.a), abs(self.transform.e))
        return rotate_east_north(u, v, north_in(q, self._to_river, delta))

    def describe(self) -> dict:
        return {"model": "raster", "source": self.source, "shape": list(self.u.shape),
                "max_speed_m_s": round(float(np.nanmax(np.hypot(self.u, self.v))), 3)}


def _band_layout(descriptions, layout: str) -> tuple[str, tuple[int, int]]:
    """('uv' | 'speed_direction', (band a, band b)) 1-based, from the band descriptions or `layout`."""
    names = [str(d or "").strip().lower() for d in descriptions]

    def find(*keys):
        for i, name in enumerate(names):
            if name in keys:
                return i + 1
        return None

    if layout in ("auto", "speed_direction"):
        sp, dr = find("speed", "magnitude", "spd"), find("direction", "dir", "heading")
        if sp and dr:
            return "speed_direction", (sp, dr)
        if layout == "speed_direction":
            return "speed_direction", (1, 2)
    ub, vb = find("u", "east", "eastward", "vx"), find("v", "north", "northward", "vy")
    if ub and vb:
        return "uv", (ub, vb)
    return "uv", (1, 2)


def read_current_raster(path: str, channel, layout: str = "auto") -> RasterCurrent:
    """A RasterCurrent from a GeoTIFF: bands u and v (m/s; east, north), or speed (m/s) and direction
    (degrees the water flows toward, clockwise from north), told apart by the band descriptions or by
    `layout` ('uv' | 'speed_direction'; without descriptions: bands 1 and 2 as u and v).

    Raises RiverCoverError if the raster cannot be read or holds no data over the reach.
    """
    import rasterio

    if not os.path.exists(path):
        raise RiverCoverError(f"current raster not found: {path!r}")
    if layout not in ("auto", "uv", "speed_direction"):
        raise RiverCoverError(f"unknown current raster layout {layout!r}; use uv or speed_direction")
    try:
        with rasterio.open(path) as ds:
            if ds.count < 2:
                raise RiverCoverError(
                    f"current raster {path!r} has {ds.count} band(s); it needs two: u and v (m/s), or speed "
                    f"(m/s) and direction (degrees toward, clockwise from north)")
            if ds.crs is None:
                raise RiverCoverError(f"current raster {path!r} has no CRS; assign one (gdal_edit.py -a_srs ...)")
            kind, (ba, bb) = _band_layout(ds.descriptions, layout)
            a = ds.read(ba, masked=True).astype(float)
            b = ds.read(bb, masked=True).astype(float)
            transform, crs_wkt = ds.transform, ds.crs.to_wkt()
    except rasterio.errors.RasterioIOError as exc:
        raise RiverCoverError(f"cannot read current raster {path!r}: {exc}") from None
    valid = ~(np.ma.getmaskarray(a) | np.ma.getmaskarray(b))
    a, b = np.ma.filled(a, np.nan), np.ma.filled(b, np.nan)
    valid &= np.isfinite(a) & np.isfinite(b)
    if kind == "speed_direction":
        u, v = speed_direction_to_east_north(a, b)
    else:
        u, v = a, b
    if not valid.any():
        raise RiverCoverError(f"current raster {path!r} holds no data (every cell is nodata)")
    u, v = fill_nearest(u, valid), fill_nearest(v, valid)
    model = RasterCurrent(u=u, v=v, transform=transform, crs_wkt=crs_wkt, river_epsg=channel.river.epsg,
                          source=path)
    share = share_on_data(model, valid, channel)
    if share == 0.0:
        lon, lat = channel.river.to_lonlat(np.asarray(channel.xy[len(channel.xy) // 2]))
        raise RiverCoverError(
            f"current raster {path!r} does not overlap the reach (the reach is near lon {lon:.5f}, "
            f"lat {lat:.5f}); give a current raster over the river")
    notes = ()
    if share < 0.999:
        notes = (f"the current raster {os.path.basename(path)} covers {100 * share:.0f}% of the reach's "
                 f"centreline; elsewhere the nearest raster value is used",)
    return RasterCurrent(u=u, v=v, transform=transform, crs_wkt=crs_wkt, river_epsg=channel.river.epsg,
                         source=path, warnings=notes)


def fill_nearest(grid: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Cells without data take the value of the nearest cell with data."""
    if valid.all():
        return grid
    idx = ndimage.distance_transform_edt(~valid, return_distances=False, return_indices=True)
    return grid[tuple(idx)]


def share_on_data(model: RasterCurrent, valid: np.ndarray, channel) -> float:
    """Share of the centreline stations that fall on raster cells with data."""
    col, row = model.fractional_cells(model.raster_points(channel.xy))
    c, r = np.rint(col).astype(int), np.rint(row).astype(int)
    rows, cols = valid.shape
    inside = (c >= 0) & (c < cols) & (r >= 0) & (r < rows)
    on_data = np.zeros(len(c), bool)
    on_data[inside] = valid[r[inside], c[inside]]
    return float(on_data.mean())


# ---------------------------------------------------------------- point measurements


@dataclass(frozen=True, eq=False)
class PointCurrent(CurrentModel):
    """Measured velocities interpolated by inverse distance in the channel's (s, n) frame.

    Each measurement is split into its along-channel and across-channel parts at its own station; a
    query point takes the inverse-distance (power `power`) mean of its `neighbours` nearest
    measurements in (s, n) and puts them back on its own tangent and normal, so the flow follows the
    bends. A query on a measurement returns it exactly.
    """

    channel: Channel
    xy: np.ndarray  # (M, 2) measurement points, river CRS
    vectors: np.ndarray  # (M, 2) measured velocities, river CRS
    neighbours: int = 8
    power: float = 2.0
    source: str = ""
    warnings: tuple[str, ...] = ()

    @cached_property
    def _frame(self):
        ch = self.channel
        s, n = ch.to_sn(self.xy)
        t, nrm = _frame_at(ch, s)
        along = np.einsum("ij,ij->i", self.vectors, t)
        across = np.einsum("ij,ij->i", self.vectors, nrm)
        return cKDTree(np.column_stack([s, n])), along, across

    def velocity(self, xy) -> np.ndarray:
        p = _points(xy)
        if len(p) == 0:
            return np.empty((0, 2))
        tree, along, across = self._frame
        s, n = self.channel.to_sn(p)
        k = min(self.neighbours, len(along))
        d, i = tree.query(np.column_stack([s, n]), k=k)
        d, i = d.reshape(len(p), k), i.reshape(len(p), k)
        exact = d[:, 0] < 1e-9
        w = 1.0 / np.maximum(d, 1e-9) ** self.power
        w[exact] = 0.0
        w[exact, 0] = 1.0
        w /= w.sum(axis=1, keepdims=True)
        a = np.einsum("ij,ij->i", w, along[i])
        c = np.einsum("ij,ij->i", w, across[i])
        t, nrm = _frame_at(self.channel, s)
        return t * a[:, None] + nrm * c[:, None]

    def describe(self) -> dict:
        return {"model": "points", "source": self.source, "measurements": int(len(self.xy)),
                "max_speed_m_s": round(float(np.max(np.hypot(*self.vectors.T))), 3),
                "neighbours": self.neighbours, "power": self.power}


def _frame_at(channel, s) -> tuple[np.ndarray, np.ndarray]:
    """Unit tangent (downstream) and normal (to the left bank) at chainages s."""
    t = np.column_stack([np.interp(s, channel.s, channel.tangent[:, 0]), np.interp(s, channel.s, channel.tangent[:, 1])])
    t /= np.maximum(np.hypot(*t.T), 1e-12)[:, None]
    return t, np.column_stack([-t[:, 1], t[:, 0]])


POINT_COLUMNS = {"lon": ("lon", "longitude", "x"), "lat": ("lat", "latitude", "y"),
                 "speed": ("speed", "speed_m_s", "spd", "magnitude"),
                 "direction": ("direction", "direction_deg", "dir", "heading")}


def read_point_table(path: str) -> np.ndarray:
    """(M, 4) lon, lat, speed (m/s), direction (degrees the water flows TOWARD, clockwise from north)
    from a CSV with a header naming those columns."""
    from ..geo.table import read_column_table

    table = read_column_table(path, POINT_COLUMNS, tuple(POINT_COLUMNS), "current measurements",
                              "give a CSV with columns lon, lat, speed (m/s), direction (degrees the water "
                              "flows toward, clockwise from north)")
    table = np.column_stack([table.numbers(k) for k in POINT_COLUMNS])
    bad = ~np.isfinite(table).all(axis=1) | (table[:, 2] < 0)
    if bad.any():
        raise RiverCoverError(f"{path!r}: {int(bad.sum())} measurement(s) have a negative or missing speed or position")
    if (np.abs(table[:, 0]) > 180).any() or (np.abs(table[:, 1]) > 90).any():
        raise RiverCoverError(f"{path!r}: lon/lat outside WGS84; give positions as decimal degrees")
    return table


def read_current_points(path: str, channel, neighbours: int = 8, power: float = 2.0) -> PointCurrent:
    """A PointCurrent from a CSV of lon, lat (WGS84), speed (m/s) and direction (degrees the water flows
    TOWARD, clockwise from true north)."""
    table = read_point_table(path)
    lonlat = table[:, :2]
    east, north = speed_direction_to_east_north(table[:, 2], table[:, 3])
    to_river = transformer(WGS84, channel.river.epsg)
    xy = transform_points(to_river, lonlat)
    vectors = rotate_east_north(east, north, north_in(lonlat, to_river, 1e-6))
    s, n = channel.to_sn(xy)
    near = np.abs(n) <= channel.at(s, "width") + 1.0
    notes = []
    if not near.any():
        raise RiverCoverError(
            f"none of the {len(xy)} measurements in {path!r} lies on the reach (within a width of the "
            f"channel); give measurements from this river")
    if not near.all():
        notes.append(f"{int((~near).sum())} of {len(xy)} current measurements lie off the reach and are ignored")
    return PointCurrent(channel=channel, xy=xy[near], vectors=vectors[near], neighbours=neighbours,
                        power=power, source=path, warnings=tuple(notes))


# ---------------------------------------------------------------- choosing a model from options


@dataclass(frozen=True)
class CurrentOptions:
    """What a user may say about the current (CLI flags, planner options)."""

    mean_speed: float = MEAN_SPEED
    depth: float = DEPTH
    friction: float = FRICTION
    gamma: float = GAMMA
    raster: str | None = None
    points: str | None = None


def current_model(channel, options: CurrentOptions | None = None) -> CurrentModel:
    """The model the options ask for: a raster, measurements, or (default) the geometric model."""
    o = options or CurrentOptions()
    if o.raster and o.points:
        raise RiverCoverError("give either a current raster or current measurements, not both")
    if o.raster:
        return read_current_raster(o.raster, channel)
    if o.points:
        return read_current_points(o.points, channel)
    return GeometricCurrent(channel, mean_speed=o.mean_speed, depth=o.depth, friction=o.friction, gamma=o.gamma)


def current_from_options(channel, options: dict) -> CurrentModel:
    """A planner's options dict: a model under "current", or the numbers (current_speed/mean_speed,
    depth, friction, gamma, current_raster, current_points); the geometric model with the Congaree
    defaults otherwise."""
    given = options.get("current")
    if isinstance(given, CurrentModel):
        return given
    if given is not None and hasattr(given, "velocity"):
        return given
    speed = options.get("current_speed", options.get("mean_speed"))
    return current_model(channel, CurrentOptions(
        mean_speed=MEAN_SPEED if speed is None else float(speed),
        depth=float(options.get("depth") or DEPTH),
        friction=float(options.get("friction") or FRICTION),
        gamma=GAMMA if options.get("gamma") is None else float(options["gamma"]),
        raster=options.get("current_raster"), points=options.get("current_points")))
