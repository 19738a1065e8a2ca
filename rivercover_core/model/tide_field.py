"""A current field over time from a hydrodynamic model: u, v (m/s, east and north) on a regular grid at K times.

Two sources (`--current-field PATH`):

- a NetCDF file (read through GDAL's netCDF driver in rasterio) with depth-averaged u and v (CF standard names
  eastward_sea_water_velocity / northward_sea_water_velocity, or variables named u / v), a time coordinate with
  CF units "seconds (minutes, hours, days) since ..." and x/y (with a grid_mapping) or lon/lat coordinates;
- a folder or a glob of 2-band GeoTIFFs (u, v; or speed, direction as --current-raster), one per time step,
  the time in the file's name in ISO 8601 (basic current_20270301T0600Z.tif or extended) or else in its
  TIFFTAG_DATETIME (UTC); or one of them (what QGIS's file picker gives): the files beside it named alike.

In time the field is linear between steps; in space bilinear between cell centres. Its vectors are turned into
the reach's CRS by the local angle between the two CRSs' norths (the grid convergence), as --current-raster's
are. Cells without data (land in the model) take the nearest wet cell's value, as --current-raster's do. The
reach must lie inside the grid: a reach whose centreline or banks leave the grid is refused rather than given
a zero or an edge value there, because a model that does not reach a stretch of the river says nothing about
its current and a survey timed there would be timed on a guess. (The route's few points beyond the banks, if
any, take the nearest edge cell's value.)

The steady face (`velocity`, what the tide-blind planner and the steady simulator see) is the field's time mean;
the simulator in time (objectives/timed.py) asks `at_points` for every sub-segment's along and across
components at every step, (S, K) tables it interpolates in time.

Times are seconds since 1970-01-01T00:00Z (floats), as in model/tide.py.
"""
from __future__ import annotations

import glob
import os
import re
import warnings as pywarnings
from dataclasses import dataclass, field
from datetime import datetime, timedelta, timezone
from functools import cached_property

import numpy as np

from ..errors import RiverCoverError
from ..geo.river import RasterFrame
from .currents import (CurrentModel, _band_layout, fill_nearest, north_in, share_on_data,
                       speed_direction_to_east_north)
from .tide import hours, iso, parse_time, start_and_window

NETCDF_EXTENSIONS = (".nc", ".nc4", ".cdf", ".netcdf")
TIFF_EXTENSIONS = (".tif", ".tiff")
EAST_NAMES = ("eastward_sea_water_velocity", "eastward_water_velocity", "sea_water_x_velocity",
              "barotropic_eastward_sea_water_velocity", "surface_eastward_sea_water_velocity")
NORTH_NAMES = tuple(n.replace("eastward", "northward").replace("_x_", "_y_") for n in EAST_NAMES)
U_VARIABLES, V_VARIABLES = ("u", "uo", "ubar", "water_u", "ucur"), ("v", "vo", "vbar", "water_v", "vcur")
CALENDARS = ("standard", "gregorian", "proleptic_gregorian", "")
TIME_UNITS = {"second": 1.0, "sec": 1.0, "s": 1.0, "minute": 60.0, "min": 60.0, "hour": 3600.0, "hr": 3600.0,
              "h": 3600.0, "day": 86400.0, "d": 86400.0}
MEAN_SAMPLES_PER_STEP = 10  # the time mean integrates the linear-in-time field this finely


# ---------------------------------------------------------------- bilinear in space


@dataclass(frozen=True)
class Bilinear:
    """Where points fall among the cell centres: the cell below-left of each (clamped to the grid) and the
    fractions towards the next column and row."""

    row: np.ndarray
    col: np.ndarray
    frow: np.ndarray
    fcol: np.ndarray

    @classmethod
    def of(cls, shape, col, row) -> "Bilinear":
        rows, cols = shape
        col, row = np.clip(col, 0.0, cols - 1.0), np.clip(row, 0.0, rows - 1.0)
        c0 = np.minimum(np.floor(col).astype(np.int64), cols - 2)
        r0 = np.minimum(np.floor(row).astype(np.int64), rows - 2)
        return cls(row=r0, col=c0, frow=row - r0, fcol=col - c0)

    def sample(self, grids: np.ndarray) -> np.ndarray:
        """grids (..., rows, cols) at the points: (..., N)."""
        r, c, fr, fc = self.row, self.col, self.frow, self.fcol
        top = grids[..., r, c] * (1.0 - fc) + grids[..., r, c + 1] * fc
        bottom = grids[..., r + 1, c] * (1.0 - fc) + grids[..., r + 1, c + 1] * fc
        return top * (1.0 - fr) + bottom * fr


def mean_weights(time: np.ndarray, first: float, last: float) -> np.ndarray:
    """Weights (K,) of the steps in the mean over [first, last] of a series linear between the steps."""
    k = len(time)
    n = max(2, MEAN_SAMPLES_PER_STEP * k + 1)
    t = np.linspace(first, last, n) if last > first else np.full(2, first)
    j = np.clip(np.searchsorted(time, t, side="right") - 1, 0, k - 2)
    w = np.clip((t - time[j]) / (time[j + 1] - time[j]), 0.0, 1.0)
    quad = np.full(n, 1.0)
    quad[[0, -1]] = 0.5  # the trapezoid rule over the samples
    out = np.zeros(k)
    np.add.at(out, j, quad * (1.0 - w))
    np.add.at(out, j + 1, quad * w)
    return out / out.sum()


# ---------------------------------------------------------------- the field


@dataclass(frozen=True, eq=False)
class FieldAtPoints:
    """The field at fixed points (a route's sub-segments) at every step: velocity (S, K) in the river's CRS and
    its components along and across each point's tangent."""

    time: np.ndarray  # (K,)
    vx: np.ndarray  # (S, K)
    vy: np.ndarray
    along: np.ndarray
    across: np.ndarray

    def along_across(self, i: int, t) -> tuple[np.ndarray, np.ndarray]:
        """The components on sub-segment i at times t, linear between the steps."""
        return np.interp(t, self.time, self.along[i]), np.interp(t, self.time, self.across[i])

    def velocity(self, t) -> np.ndarray:
        """(S, 2): each point's velocity at its own time t (S,)."""
        t = np.asarray(t, float)
        k = len(self.time)
        j = np.clip(np.searchsorted(self.time, t, side="right") - 1, 0, k - 2)
        w = np.clip((t - self.time[j]) / (self.time[j + 1] - self.time[j]), 0.0, 1.0)
        at = np.arange(len(t))
        return np.column_stack([self.vx[at, j] * (1.0 - w) + self.vx[at, j + 1] * w,
                                self.vy[at, j] * (1.0 - w) + self.vy[at, j + 1] * w])


@dataclass(frozen=True, eq=False)
class SteadyField(RasterFrame, CurrentModel):
    """A field's mean over a span of its times: a steady current (the tide-blind planner's)."""

    u: np.ndarray  # (rows, cols)
    v: np.ndarray
    transform: object
    crs_wkt: str
    river_epsg: int
    first: float
    last: float
    source: str = ""
    warnings: tuple[str, ...] = ()

    def velocity(self, xy) -> np.ndarray:
        p = np.asarray(xy, float).reshape(-1, 2)
        if len(p) == 0:
            return np.empty((0, 2))
        q, where = self._where(p)
        vx, vy = _rotated(where.sample(self.u), where.sample(self.v), self._north(q))
        return np.column_stack([vx, vy])

    def raster_points(self, xy) -> np.ndarray:
        from ..geo.crs import transform_points

        return transform_points(self._to_raster, np.asarray(xy, float).reshape(-1, 2))

    def _where(self, p):
        q = self.raster_points(p)
        col, row = self.fractional_cells(q)
        return q, Bilinear.of(self.u.shape[-2:], col, row)

    def _north(self, q):
        delta = 1e-3 * min(abs(self.transform.a), abs(self.transform.e))
        return north_in(q, self._to_river, delta)

    def describe(self) -> dict:
        return {"model": "current field mean", "source": self.source, "from": iso(self.first), "to": iso(self.last)}


def _rotated(east, north, north_dir) -> tuple[np.ndarray, np.ndarray]:
    """(east, north) components (..., N) to the river CRS's x and y, north_dir (N, 2) the image of north."""
    return east * north_dir[:, 1] + north * north_dir[:, 0], -east * north_dir[:, 0] + north * north_dir[:, 1]


@dataclass(frozen=True, eq=False)
class CurrentField(SteadyField):
    """u, v (K, rows, cols) at K increasing times; its steady face is the mean over all of them."""

    time: np.ndarray = None  # (K,) seconds since the epoch
    start: float | None = None  # --start-time
    window: tuple[float, float] | None = None  # --start-window
    steps: tuple = field(default=())  # what each step was read from (file names), for describe()
    first_time: float = field(init=False)  # the field's first and last step
    last_time: float = field(init=False)

    def __post_init__(self):
        object.__setattr__(self, "first_time", float(self.time[0]))
        object.__setattr__(self, "last_time", float(self.time[-1]))
        if self.start is None and self.window is None:  # without --start-time: from the field's first time
            object.__setattr__(self, "start", self.first_time)

    @cached_property
    def river(self) -> SteadyField:
        """The time mean over the whole field: what the tide-blind planner plans under."""
        return self.averaged(self.first_time, self.last_time)

    def averaged(self, first: float, last: float) -> SteadyField:
        w = mean_weights(self.time, first, last)
        return SteadyField(u=np.tensordot(w, self.u, 1), v=np.tensordot(w, self.v, 1), transform=self.transform,
                           crs_wkt=self.crs_wkt, river_epsg=self.river_epsg, first=first, last=last,
                           source=self.source)

    def velocity(self, xy) -> np.ndarray:
        return self.river.velocity(xy)

    def at_points(self, xy, tangent) -> FieldAtPoints:
        """The field at points (S, 2) at every step, with its components along and across `tangent` (S, 2)."""
        p = np.asarray(xy, float).reshape(-1, 2)
        q, where = self._where(p)
        vx, vy = _rotated(where.sample(self.u), where.sample(self.v), self._north(q))  # (K, S)
        vx, vy = np.ascontiguousarray(vx.T), np.ascontiguousarray(vy.T)
        tx, ty = tangent[:, 0:1], tangent[:, 1:2]
        return FieldAtPoints(time=self.time, vx=vx, vy=vy, along=vx * tx + vy * ty, across=vx * ty - vy * tx)

    def velocity_at(self, xy, t) -> np.ndarray:
        """(N, 2) at points and times t (a scalar or (N,))."""
        p = np.asarray(xy, float).reshape(-1, 2)
        return self.at_points(p, np.zeros_like(p)).velocity(np.broadcast_to(np.asarray(t, float), (len(p),)))

    def check_start(self, start: float, what: str = "--start-time") -> None:
        if not (self.first_time <= start <= self.last_time):
            raise RiverCoverError(f"{what} {iso(start)} is outside the current field ({iso(self.first_time)} to "
                                  f"{iso(self.last_time)}); give a start within it")

    def check_covers(self, start: float, end: float) -> None:
        if start < self.first_time - 1e-6 or end > self.last_time + 1e-6:
            raise RiverCoverError(
                f"the current field {os.path.basename(self.source.rstrip(os.sep))} runs {iso(self.first_time)} to "
                f"{iso(self.last_time)} but the survey from {iso(start)} takes about {hours(end - start)}, until "
                f"{iso(end)}; give a field that runs until then or an earlier start")

    def describe(self) -> dict:
        speed = np.hypot(self.u, self.v)
        return {"model": "current field", "source": self.source, "first": iso(self.first_time),
                "last": iso(self.last_time), "steps": int(len(self.time)),
                "step_s": round(float(np.median(np.diff(self.time))), 1), "shape": list(self.u.shape[1:]),
                "max_speed_m_s": round(float(speed.max()), 3)}


# ---------------------------------------------------------------- reading


@dataclass(frozen=True)
class FieldGrids:
    """What a reader hands on: the steps' times, u and v (K, rows, cols) with NaN where there is no data, and
    the grid's transform and CRS."""

    time: np.ndarray
    u: np.ndarray
    v: np.ndarray
    transform: object
    crs_wkt: str
    source: str
    steps: tuple = ()


def read_current_field(path: str, channel) -> CurrentField:
    """A CurrentField over the reach from a NetCDF file or from GeoTIFFs per step (a folder or a glob);
    RiverCoverError (one line) for a field that cannot be read, has no or no increasing times, or does not
    cover the reach."""
    path = os.path.expanduser(str(path))
    if os.path.isfile(path) and path.lower().endswith(NETCDF_EXTENSIONS):
        grids = read_netcdf(path)
    else:
        grids = read_tiffs(path)
    return field_over_reach(grids, channel)


def field_over_reach(g: FieldGrids, channel) -> CurrentField:
    name = os.path.basename(g.source.rstrip(os.sep))
    if len(g.time) < 2:
        raise RiverCoverError(f"the current field {name} has {len(g.time)} time step(s); it needs at least two "
                              "(for a steady current give --current-raster)")
    if not np.isfinite(g.time).all():
        raise RiverCoverError(f"the current field {name} has a missing time")
    back = np.flatnonzero(np.diff(g.time) <= 0)
    if len(back):
        i = int(back[0])
        raise RiverCoverError(f"the current field {name}: the times do not increase at step {i + 2} "
                              f"({iso(g.time[i + 1])} after {iso(g.time[i])}); give its steps in time order, once each")
    if min(g.u.shape[1:]) < 2:
        raise RiverCoverError(f"the current field {name} is {g.u.shape[1]} x {g.u.shape[2]} cells; it needs at "
                              "least 2 x 2 to interpolate")
    valid = np.isfinite(g.u) & np.isfinite(g.v)
    dry = np.flatnonzero(~valid.any(axis=(1, 2)))
    if len(dry):
        raise RiverCoverError(f"the current field {name} holds no data at {iso(g.time[dry[0]])} (every cell is nodata)")
    u, v = _filled(g.u, valid), _filled(g.v, valid)
    model = CurrentField(u=u, v=v, transform=g.transform, crs_wkt=g.crs_wkt, river_epsg=channel.river.epsg,
                         first=float(g.time[0]), last=float(g.time[-1]), source=g.source, time=g.time, steps=g.steps)
    outside = _outside_grid(model, channel)
    if outside is not None:
        share, lonlat = outside
        raise RiverCoverError(
            f"the current field {name} does not cover the reach: {100 * share:.0f}% of its centreline and banks lie "
            f"outside the grid (e.g. near lon {lonlat[0]:.5f}, lat {lonlat[1]:.5f}); give a field over the whole reach")
    share = share_on_data(model, valid.all(axis=0), channel)
    notes = ()
    if share < 0.999:
        notes = (f"the current field {name} has data at {100 * share:.0f}% of the reach's centreline at every step; "
                 f"elsewhere the nearest wet cell's value is used",)
    return CurrentField(u=u, v=v, transform=g.transform, crs_wkt=g.crs_wkt, river_epsg=channel.river.epsg,
                        first=float(g.time[0]), last=float(g.time[-1]), source=g.source, time=g.time, steps=g.steps,
                        warnings=notes)


def _filled(grids: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Each step's cells without data take the nearest wet cell's value (one look-up when the wet cells do not
    change from step to step)."""
    if valid.all():
        return grids
    if (valid == valid[:1]).all():
        from scipy import ndimage

        idx = ndimage.distance_transform_edt(~valid[0], return_distances=False, return_indices=True)
        return grids[:, idx[0], idx[1]]
    return np.stack([fill_nearest(grids[k], valid[k]) for k in range(len(grids))])


def _outside_grid(model: CurrentField, channel):
    """(share, lon/lat of one) of the reach's centreline and bank points outside the grid's extent, or None."""
    ch = channel
    s = ch.s
    pts = np.vstack([ch.xy, ch.to_xy(s, ch.at(s, "left")), ch.to_xy(s, -ch.at(s, "right"))])
    col, row = model.fractional_cells(model.raster_points(pts))
    rows, cols = model.u.shape[1:]
    out = ~((col >= -0.5) & (col <= cols - 0.5) & (row >= -0.5) & (row <= rows - 0.5))
    if not out.any():
        return None
    return float(out.mean()), ch.river.to_lonlat(pts[int(np.argmax(out))])


# ------------------------------------------------ NetCDF


def read_netcdf(path: str) -> FieldGrids:
    import rasterio

    name = os.path.basename(path)
    try:
        with pywarnings.catch_warnings():
            pywarnings.simplefilter("ignore", rasterio.errors.NotGeoreferencedWarning)
            with rasterio.open(path) as ds:
                subdatasets = list(ds.subdatasets)
            variables = {sub.rsplit(":", 1)[-1]: sub for sub in subdatasets}
            if not variables:  # a file of one variable opens as that variable
                raise RiverCoverError(f"the current field {name} holds one variable; it needs two, u and v "
                                      "(eastward_sea_water_velocity, northward_sea_water_velocity)")
            u_name, v_name = _velocity_variables(path, variables)
            u, time, transform, crs = _read_variable(path, variables[u_name], u_name)
            v, v_time, v_transform, _ = _read_variable(path, variables[v_name], v_name)
    except rasterio.errors.RasterioIOError as exc:
        raise RiverCoverError(f"cannot read the current field {path!r}: {exc}") from None
    if u.shape != v.shape or not np.array_equal(time, v_time) or transform != v_transform:
        raise RiverCoverError(f"the current field {name}: {u_name} and {v_name} are not on the same grid and times")
    return FieldGrids(time=time, u=u, v=v, transform=transform, crs_wkt=crs, source=path)


def _velocity_variables(path: str, variables: dict) -> tuple[str, str]:
    import rasterio

    standard = {}
    for var, sub in variables.items():
        with rasterio.open(sub) as ds:
            standard[var] = str(ds.tags().get("standard_name", ds.tags(1).get("standard_name", "") if ds.count
                                              else "")).strip().lower()

    def find(names, fallback):
        for var, std in standard.items():
            if std in names:
                return var
        for var in variables:
            if var.lower() in fallback:
                return var
        return None

    u, v = find(EAST_NAMES, U_VARIABLES), find(NORTH_NAMES, V_VARIABLES)
    if u is None or v is None:
        raise RiverCoverError(
            f"the current field {os.path.basename(path)} has no {'u' if u is None else 'v'} variable (it has "
            f"{', '.join(variables)}); name them u and v or give them the standard names eastward_sea_water_velocity "
            "and northward_sea_water_velocity")
    return u, v


def _read_variable(path: str, sub: str, var: str):
    """(grids (K, rows, cols) with NaN off the data, times (K,), transform, CRS WKT) of one variable."""
    import rasterio
    from affine import Affine

    name = os.path.basename(path)
    with rasterio.open(sub) as ds:
        tags = ds.tags()
        extra = [d for d in tags.get("NETCDF_DIM_EXTRA", "").strip("{}").split(",") if d.strip()]
        if not extra:
            raise RiverCoverError(f"the current field {name}: {var} has no time coordinate (it is one grid); give "
                                  "u and v over a time dimension with CF units, e.g. 'seconds since 2027-03-01'")
        if len(extra) > 1:
            raise RiverCoverError(f"the current field {name}: {var} has the dimensions {', '.join(extra)} besides "
                                  "its grid; give depth-averaged u and v over time alone (e.g. cdo vertmean)")
        dim = extra[0].strip()
        units = tags.get(f"{dim}#units", "")
        calendar = tags.get(f"{dim}#calendar", "").strip().lower()
        if calendar not in CALENDARS:
            raise RiverCoverError(f"the current field {name}: its time is in the {calendar!r} calendar; give it in the "
                                  "standard (Gregorian) calendar")
        scale, origin = _time_units(units, name, dim)
        values = np.array([float(ds.tags(b).get(f"NETCDF_DIM_{dim}", "nan")) for b in range(1, ds.count + 1)])
        transform = ds.transform
        if transform == Affine.identity():
            raise RiverCoverError(f"the current field {name} is not on a regular x/y or lon/lat grid (a curvilinear "
                                  "model grid?); regrid it to a regular one first (e.g. cdo remapbil)")
        crs = ds.crs.to_wkt() if ds.crs else _geographic_if_lonlat(tags, name)
        data = ds.read(masked=True).astype(float)
        scales, offsets = np.asarray(ds.scales, float), np.asarray(ds.offsets, float)
    grids = np.ma.filled(data, np.nan) * scales[:, None, None] + offsets[:, None, None]
    return grids, origin + scale * values, transform, crs


def _geographic_if_lonlat(tags: dict, name: str) -> str:
    units = {v.strip().lower() for k, v in tags.items() if k.endswith("#units")}
    if units & {"degrees_east", "degree_east", "degrees_e", "degree_e"}:
        from rasterio.crs import CRS

        return CRS.from_epsg(4326).to_wkt()
    raise RiverCoverError(f"the current field {name} has x/y coordinates but no CRS; add a grid_mapping variable "
                          "(crs_wkt) or give lon/lat coordinates")


_UNITS = re.compile(r"^\s*([a-z]+?)s?\s+since\s+(.+?)\s*$", re.IGNORECASE)


def _time_units(units: str, name: str, dim: str) -> tuple[float, float]:
    """(seconds per unit, the epoch in seconds since 1970) of CF units 'hours since 2027-03-01 00:00:00'."""
    m = _UNITS.match(units or "")
    if not m or m.group(1).lower() not in TIME_UNITS:
        raise RiverCoverError(f"the current field {name}: the time coordinate {dim} has units {units!r}; give CF "
                              "units such as 'seconds since 2027-03-01 00:00:00' or 'hours since 2027-03-01'")
    return TIME_UNITS[m.group(1).lower()], _cf_epoch(m.group(2), name)


_CF_DATE = re.compile(r"^(\d{1,4})-(\d{1,2})-(\d{1,2})(?:[ T](\d{1,2}):(\d{1,2})(?::(\d{1,2}(?:\.\d*)?))?)?"
                      r"\s*(Z|[+-]\d{1,2}(?::?\d{2})?)?$")


def _cf_epoch(text: str, name: str) -> float:
    raw = re.sub(r"\s*(utc|gmt)$", "", text.strip(), flags=re.IGNORECASE)
    m = _CF_DATE.match(raw)
    if not m:
        raise RiverCoverError(f"the current field {name}: the time units' reference {text!r} is not a date; write it "
                              "as 2027-03-01 00:00:00")
    y, mo, d, h, mi = (int(g or 0) for g in m.groups()[:5])
    sec = float(m.group(6) or 0.0)
    when = datetime(y, mo, d, h, mi, tzinfo=timezone.utc) + timedelta(seconds=sec)
    zone = m.group(7)
    if zone and zone != "Z":
        sign = -1 if zone[0] == "-" else 1
        digits = zone[1:].replace(":", "")
        offset = int(digits[:2]) * 3600 + (int(digits[2:4]) * 60 if len(digits) > 2 else 0)
        when -= timedelta(seconds=sign * offset)
    return when.timestamp()


# ------------------------------------------------ GeoTIFFs per step

_NAME_TIME = re.compile(r"(\d{4})-?(\d{2})-?(\d{2})T(\d{2}):?(\d{2})(?::?(\d{2}))?(Z|[+-]\d{2}:?\d{2})?")


def time_in_name(filename: str) -> float | None:
    """Seconds since the epoch of the ISO 8601 time in a file's name (current_20270301T0600Z.tif), UTC unless it
    names its offset; None without one."""
    m = _NAME_TIME.search(os.path.basename(filename))
    if not m:
        return None
    y, mo, d, h, mi = m.groups()[:5]
    text = f"{y}-{mo}-{d}T{h}:{mi}:{m.group(6) or '00'}{m.group(7) or 'Z'}"
    return parse_time(text, f"the time in {os.path.basename(filename)!r}")


def _time_in_tags(tags: dict) -> float | None:
    for key in ("time", "TIME", "datetime", "DATETIME"):
        if tags.get(key):
            return parse_time(tags[key], f"the time tag {key}")
    stamp = tags.get("TIFFTAG_DATETIME")  # TIFF 6.0: "YYYY:MM:DD HH:MM:SS", taken as UTC
    if stamp:
        try:
            return datetime.strptime(stamp.strip(), "%Y:%m:%d %H:%M:%S").replace(tzinfo=timezone.utc).timestamp()
        except ValueError:
            return None
    return None


def tiff_files(path: str) -> list[str]:
    if os.path.isdir(path):
        files = [f for f in glob.glob(os.path.join(path, "*")) if f.lower().endswith(TIFF_EXTENSIONS)]
    elif glob.has_magic(path):
        files = glob.glob(path)
    elif os.path.isfile(path):  # one step's file (what a file picker gives): the steps beside it named alike
        name = os.path.basename(path)
        stamp = _NAME_TIME.search(name)
        if not path.lower().endswith(TIFF_EXTENSIONS) or stamp is None:
            raise RiverCoverError(f"the current field {path!r} is one file without a time in its name; give a NetCDF "
                                  "file (.nc), or a folder, a glob or one of GeoTIFFs named by their times "
                                  "(current_20270301T0600Z.tif)")
        alike = glob.escape(name[:stamp.start()]) + "*" + glob.escape(name[stamp.end():])
        files = [f for f in glob.glob(os.path.join(glob.escape(os.path.dirname(path)), alike))
                 if time_in_name(f) is not None]
    else:
        raise RiverCoverError(f"current field not found: {path!r}")
    if len(files) < 2:
        raise RiverCoverError(f"the current field {path!r} holds {len(files)} GeoTIFF(s); it needs one per time step, "
                              "at least two")
    return sorted(files)


def read_tiffs(path: str) -> FieldGrids:
    """GeoTIFFs of u, v (or speed, direction) per step, in time order (by the time in each file's name or tag)."""
    import rasterio

    steps = []
    for f in tiff_files(path):
        name = os.path.basename(f)
        try:
            with rasterio.open(f) as ds:
                if ds.count < 2:
                    raise RiverCoverError(f"the current field's {name} has {ds.count} band(s); it needs two: u and v "
                                          "(m/s east, north), or speed and direction")
                if ds.crs is None:
                    raise RiverCoverError(f"the current field's {name} has no CRS; assign one "
                                          "(gdal_edit.py -a_srs ...)")
                when = time_in_name(f)
                if when is None:
                    when = _time_in_tags(ds.tags())
                if when is None:
                    raise RiverCoverError(f"the current field's {name} has no time: put it in the file name "
                                          "(current_20270301T0600Z.tif) or in the TIFFTAG_DATETIME tag")
                kind, (ba, bb) = _band_layout(ds.descriptions, "auto")
                a, b = (np.ma.filled(ds.read(i, masked=True).astype(float), np.nan) for i in (ba, bb))
                steps.append((when, name, a, b, ds.transform, ds.crs.to_wkt()))
        except rasterio.errors.RasterioIOError as exc:
            raise RiverCoverError(f"cannot read the current field's {name}: {exc}") from None
        if kind == "speed_direction":
            steps[-1] = (*steps[-1][:2], *speed_direction_to_east_north(a, b), *steps[-1][4:])
    steps.sort(key=lambda s: s[0])
    first = steps[0]
    for s in steps[1:]:
        if s[2].shape != first[2].shape or s[4] != first[4] or s[5] != first[5]:
            raise RiverCoverError(f"the current field's {s[1]} is not on the grid of {first[1]} (size, cells and CRS "
                                  "must be the same in every step)")
    return FieldGrids(time=np.array([s[0] for s in steps]), u=np.stack([s[2] for s in steps]),
                      v=np.stack([s[3] for s in steps]), transform=first[4], crs_wkt=first[5], source=path,
                      steps=tuple(s[1] for s in steps))


# ---------------------------------------------------------------- from the options


def field_current(channel, values) -> CurrentField:
    """The CurrentField of --current-field with --start-time or --start-window (default start: the field's first
    time); one line for a combination that cannot be."""
    if getattr(values, "tide", None) or getattr(values, "tide_constituents", None):
        raise RiverCoverError("give either --current-field (the model's current over time) or --tide, not both")
    if getattr(values, "current_raster", None) or getattr(values, "current_points", None):
        raise RiverCoverError("--current-field is the whole current; leave out --current-raster and --current-points")
    model = read_current_field(values.current_field, channel)
    start, window = start_and_window(model, values)
    object.__setattr__(model, "start", model.first_time if start is None and window is None else start)
    object.__setattr__(model, "window", window)
    return model
