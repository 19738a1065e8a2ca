"""Depth map from soundings: Gaussian-process regression in the channel's (s, n) frame.

Model. depth(s, n) = h(u)' beta + f(s, n) + noise. f is a zero-mean GP with an anisotropic Matern
3/2 kernel whose length scales run along the channel (chainage s) and across it (offset n), so a
bed that changes slowly downstream and quickly bank to bank is modelled as such on a meandering
reach. Matern 3/2, not 5/2: survey lines sample the bed densely along and only every spacing
across, so the likelihood cannot tell how smooth the bed is between lines (5/2 and 3/2 within 1.5
of -log likelihood on 800 soundings); 5/2 claims a bed whose slope across is known from lines a
spacing apart, and its sd between lines was about 0.7 of its error there (river beds break slope at
the thalweg, the bars and the bank toes); 3/2 assumes one derivative.
h(u) = (1, u, u^2) is a trend across the section, u the offset scaled between the banks (-1 right,
+1 left, from the water's outline: Banks): a channel is deep in its middle and shallow at its
banks, which a constant mean cannot say, so without the trend the map reverted to the mean depth
beyond the outer survey lines and called that certain. beta is estimated with the data (universal
kriging: generalised least squares, blockwise), and its uncertainty is part of the predicted
variance; a survey whose lines cannot determine a slope or a curvature across the section gets a
lower degree (trend_design). The two length scales, the signal variance and the noise variance are
fitted by maximising the restricted likelihood (REML: of the residuals no trend can explain,
analytic gradient, L-BFGS-B) on a subsample drawn at several scales along the reach
(fitting_subsample), so short length scales are seen as well as long ones.

The water's edge. Beyond the outermost survey line nothing was sounded, and a stationary GP
extrapolates there with the confidence it has between lines. The outline of the water is a contour
of the bed (0 m at the stage it was drawn at): its points (outline_along) enter as observations of
0 m with a trend column of their own, the contour's unknown depth, so they say the bank is level
along the edge without saying how deep. The bed beyond the soundings' span (SurveyedSpan) carries a
second GP of the same correlation whose variance rises from 0 at the outer line to
kernel.bank_variance at the edge (weight w, linear in u), fitted so that the edge is as likely as
possible as the soundings predict it (fit_bank_variance): how far the soundings extrapolate from
what the bank is. Between the outer line and the bank the map then neither reverts to the mean
depth nor pretends to know the bank. Where the bank is a wall whose depth at the edge changes along
it, the contour is wrong there and the cells next to it are off (depth_map(waterline=False) leaves
the outline out).

Frame. `to_sn(xy (N, 2)) -> (s, n)` maps plane points to chainage and signed offset, e.g.
`Channel.to_sn`; without one the principal axis of the soundings stands in for the channel (fine
for a straight reach, poor for a meandering one).

Scale. An exact GP costs O(N^3). `local_gp` splits the reach into blocks along s: each block is
fitted to the soundings within a halo of a few along-channel length scales (beyond which their
weight is nil), thinned where they are denser than needed into super-observations (the mean of
the soundings in a cell a fraction of a length scale wide, with noise variance / count); where
adjacent blocks meet, their predictions are blended with linear weights so the map has no seams.
Cost grows linearly with the reach length. The tests show it matches the exact GP on small data.

Output. Mean depth and its standard deviation (of the bed, not of one sounding) on a grid over
the water, a float32 GeoTIFF in the river's CRS with nodata outside the water; the error of
predicting a random 10% of soundings held out of the fit (RMSE) goes with it.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import Callable

import numpy as np
import shapely

from ..errors import RiverCoverError
from ..fileio import atomic_path
from ..geo.vectors import polygons_of
from ..progress import ProgressFn, report, scaled
from .depth_gp import (  # noqa: F401 (the GP's names, as the tests and bench reach them)
    Kernel,
    covariance,
    exact_gp,
    fit_bank_variance,
    fit_kernel,
    local_gp,
    negative_log_likelihood,
    offsets_across,
    superobservations,
    trend_design,
)

NODATA = -9999.0
MIN_SOUNDINGS = 20
WATERLINE_STEP = 0.1  # waterline points this many along-channel length scales apart (at least a cell)
SPAN_BIN = 0.05  # SurveyedSpan bins, in along-channel length scales (at least two cells)
ToSN = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]


# ---------------------------------------------------------------- frames


def principal_axis_frame(xy: np.ndarray) -> ToSN:
    """A straight stand-in for the channel: s along the soundings' principal axis, n across (left +)."""
    xy = np.asarray(xy, float)
    centre = xy.mean(axis=0)
    _, _, vt = np.linalg.svd(xy - centre, full_matrices=False)
    along = vt[0] / np.hypot(*vt[0])
    across = np.array([-along[1], along[0]])

    def to_sn(points):
        d = np.atleast_2d(np.asarray(points, float)) - centre
        return d @ along, d @ across

    return to_sn


def sn_array(to_sn: ToSN, xy: np.ndarray) -> np.ndarray:
    s, n = to_sn(np.asarray(xy, float))
    return np.column_stack([np.asarray(s, float), np.asarray(n, float)])


@dataclass(frozen=True)
class Banks:
    """Offsets of the left (n > 0) and right (n < 0) banks along s, from the water's outline."""

    s: np.ndarray
    left: np.ndarray
    right: np.ndarray

    def across(self, sn: np.ndarray) -> np.ndarray:
        """The section coordinate u of (s, n) points: -1 at the right bank, 0 midway, +1 at the left
        (held within -1.25..1.25: beyond the ends a frame's offsets are no section's)."""
        sn = np.asarray(sn, float)
        left, right = np.interp(sn[:, 0], self.s, self.left), np.interp(sn[:, 0], self.s, self.right)
        return np.clip((2.0 * sn[:, 1] - left - right) / np.maximum(left - right, 1e-6), -1.25, 1.25)


def outline_along(water, to_sn: ToSN, zone, step: float, islands: bool = True):
    """Points every `step` metres on the water's outline within `zone` where it runs along the channel
    (|ds| >= |dn| to each neighbour on it; where it runs across, it is a cut through the water, a
    polygon clipped at the reach's end, not a bank): their xy (E, 2) and (s, n) (E, 2)."""
    polygons = polygons_of(water)
    rings = [ring for p in polygons for ring in ([p.exterior, *p.interiors] if islands else [p.exterior])]
    outline = shapely.intersection(shapely.multilinestrings([shapely.LineString(r.coords) for r in rings]), zone)
    xy_kept, sn_kept = [], []
    for line in getattr(outline, "geoms", [outline]):
        if line.is_empty or line.length <= 0:
            continue
        d = np.arange(0.0, line.length, step) + (line.length % step) / 2
        xy = shapely.get_coordinates(shapely.line_interpolate_point(line, d))
        if len(xy) < 2:
            continue
        sn = sn_array(to_sn, xy)
        change = np.abs(np.diff(sn, axis=0))
        along = change[:, 0] >= change[:, 1]
        keep = np.isfinite(sn).all(axis=1) & np.r_[along, True] & np.r_[True, along]
        xy_kept.append(xy[keep])
        sn_kept.append(sn[keep])
    if not xy_kept:
        return np.empty((0, 2)), np.empty((0, 2))
    return np.vstack(xy_kept), np.vstack(sn_kept)


def channel_banks(water, to_sn: ToSN, zone, step: float) -> Banks | None:
    """The banks nearest the frame's line on either side, in bins of 2 x step along s, from the outline
    of the water within `zone` where it runs along the channel (outline_along, islands left out:
    they are no bank of the section). None when fewer than two bins see both banks."""
    _, sn = outline_along(water, to_sn, zone, step, islands=False)
    if len(sn) < 4:
        return None
    width = 2.0 * step
    key = np.floor((sn[:, 0] - sn[:, 0].min()) / width).astype(np.int64)
    bins = int(key.max()) + 1
    left, right = np.full(bins, np.inf), np.full(bins, -np.inf)
    on_left = sn[:, 1] > 0
    np.minimum.at(left, key[on_left], sn[on_left, 1])
    np.maximum.at(right, key[~on_left], sn[~on_left, 1])
    seen = np.isfinite(left) & np.isfinite(right)
    if seen.sum() < 2:
        return None
    centres = sn[:, 0].min() + width * (np.flatnonzero(seen) + 0.5)
    return Banks(s=centres, left=left[seen], right=right[seen])


@dataclass(frozen=True)
class Waterline:
    """Points of the water's edge (observed depth 0 m at the outline's stage) in the (s, n) frame,
    with their section coordinate."""

    sn: np.ndarray  # (E, 2)
    across: np.ndarray  # (E,)

    def __len__(self) -> int:
        return len(self.across)

    def subset(self, index) -> "Waterline":
        return Waterline(sn=self.sn[index], across=self.across[index])


@dataclass(frozen=True)
class SurveyedSpan:
    """How far across the section the soundings reach, along s: the lowest and highest section
    coordinate u of the soundings in bins of s (interpolated over bins without any)."""

    s: np.ndarray
    low: np.ndarray
    high: np.ndarray

    def bank_weight(self, sn: np.ndarray, across: np.ndarray) -> np.ndarray:
        """0 within the soundings' span, rising linearly to 1 at the water's edge (u = +-1) beyond it."""
        s = np.asarray(sn, float)[:, 0]
        u = np.asarray(across, float)
        low, high = np.interp(s, self.s, self.low), np.interp(s, self.s, self.high)
        left = (u - high) / np.maximum(1.0 - high, 1e-6)
        right = (low - u) / np.maximum(1.0 + low, 1e-6)
        return np.clip(np.maximum(left, right), 0.0, 1.0)


def surveyed_span(sn: np.ndarray, across: np.ndarray, bin_length: float) -> SurveyedSpan:
    """The soundings' lowest and highest u in bins of bin_length metres along s."""
    key = np.floor((sn[:, 0] - sn[:, 0].min()) / bin_length).astype(np.int64)
    bins = int(key.max()) + 1
    low, high = np.full(bins, np.inf), np.full(bins, -np.inf)
    np.minimum.at(low, key, across)
    np.maximum.at(high, key, across)
    seen = np.isfinite(low)
    centres = sn[:, 0].min() + bin_length * (np.flatnonzero(seen) + 0.5)
    return SurveyedSpan(s=centres, low=low[seen], high=high[seen])


# ---------------------------------------------------------------- the map


@dataclass(frozen=True)
class DepthMap:
    """Mean depth and its standard deviation on a north-up grid (NaN outside the water)."""

    mean: np.ndarray  # (rows, cols) float32
    std: np.ndarray  # (rows, cols) float32
    transform: object  # affine.Affine of the grid's top-left corner
    epsg: int
    resolution: float
    kernel: Kernel
    frame: str  # "channel" | "principal axis"
    soundings_used: int
    soundings_outside: int
    holdout_count: int
    holdout_rmse: float  # of the held-out soundings against the map fitted without them
    holdout_z_rms: float  # RMS of their errors over the predicted sounding std (about 1 when calibrated)
    waterline_points: int = 0  # points of the water's edge in the fit (observed 0 m)

    def summary(self) -> dict:
        cells = int(np.isfinite(self.mean).sum())
        return {
            "epsg": self.epsg, "resolution_m": self.resolution, "rows": int(self.mean.shape[0]),
            "cols": int(self.mean.shape[1]), "water_cells": cells, "frame": self.frame,
            "soundings_used": self.soundings_used, "soundings_outside_water": self.soundings_outside,
            "waterline_points": self.waterline_points,
            "kernel": {k: round(v, 6) for k, v in asdict(self.kernel).items() if v is not None},
            "holdout_count": self.holdout_count,
            "holdout_rmse_m": None if not np.isfinite(self.holdout_rmse) else round(self.holdout_rmse, 4),
            "holdout_z_rms": None if not np.isfinite(self.holdout_z_rms) else round(self.holdout_z_rms, 3),
            "depth_min_m": _finite_round(np.nanmin(self.mean)) if cells else None,
            "depth_max_m": _finite_round(np.nanmax(self.mean)) if cells else None,
            "std_median_m": _finite_round(np.nanmedian(self.std)) if cells else None,
        }


def _finite_round(v, digits=3):
    return round(float(v), digits) if np.isfinite(v) else None


def soundings_in_water(xy: np.ndarray, water, tolerance_m: float) -> np.ndarray:
    """True for soundings inside the water or within tolerance_m of it (GPS error at the banks)."""
    zone = water.buffer(tolerance_m) if tolerance_m > 0 else shapely.from_wkb(shapely.to_wkb(water))
    shapely.prepare(zone)
    return shapely.contains_xy(zone, xy[:, 0], xy[:, 1])


def water_grid(domain, resolution: float):
    """A north-up grid over the domain's bounds aligned on multiples of the resolution: its affine
    transform, shape, and the centres (K, 2) and flat indices of the cells inside the domain."""
    from rasterio.features import geometry_mask
    from rasterio.transform import from_origin

    x0, y0, x1, y1 = domain.bounds
    x0, y1 = np.floor(x0 / resolution) * resolution, np.ceil(y1 / resolution) * resolution
    cols = max(1, int(np.ceil((x1 - x0) / resolution)))
    rows = max(1, int(np.ceil((y1 - y0) / resolution)))
    transform = from_origin(x0, y1, resolution, resolution)
    inside = geometry_mask([domain], out_shape=(rows, cols), transform=transform, invert=True)
    r, c = np.nonzero(inside)
    centres = np.column_stack([x0 + (c + 0.5) * resolution, y1 - (r + 0.5) * resolution])
    return transform, (rows, cols), centres, np.ravel_multi_index((r, c), (rows, cols))


def depth_map(
    xy,
    depth,
    water,
    epsg: int,
    *,
    to_sn: ToSN | None = None,
    resolution: float = 2.0,
    holdout: float = 0.1,
    seed: int = 0,
    n_fit: int = 800,
    margin_m: float = 20.0,
    outside_tolerance_m: float = 5.0,
    waterline: bool = True,
    max_cells: int = 50_000_000,
    local_options: dict | None = None,
    progress: ProgressFn = None,
) -> DepthMap:
    """Depth map of soundings at xy (N, 2, metres in `epsg`) over the water polygon.

    The grid covers the water within margin_m of the soundings' convex hull. Soundings more than
    outside_tolerance_m outside the water are dropped. waterline: the water's outline there enters
    as observations of 0 m (see the module's doc). A random `holdout` share of the soundings is
    kept out of the fit and predicted to measure the error; the map then uses all of them.
    local_options go to local_gp (block, halo, max_points, min_points).
    """
    if resolution <= 0:
        raise RiverCoverError(f"the resolution must be positive (got {resolution}); give metres, e.g. 2")
    report(progress, 0.0, "checking the soundings")
    xy, depth, outside = _soundings_in(xy, depth, water, outside_tolerance_m)
    frame = "channel" if to_sn is not None else "principal axis"
    to_sn = to_sn or principal_axis_frame(xy)
    sn = sn_array(to_sn, xy)
    ok = np.isfinite(sn).all(axis=1)
    xy, depth, sn = xy[ok], depth[ok], sn[ok]
    domain = shapely.intersection(water, shapely.convex_hull(shapely.multipoints(xy)).buffer(margin_m))
    zone = domain.buffer(resolution)
    banks = channel_banks(water, to_sn, zone, resolution)

    def section(points_sn):
        return banks.across(points_sn) if banks is not None else offsets_across(points_sn[:, 1], sn[:, 1])

    across = section(sn)

    report(progress, 0.0, "fitting the depth model")
    rng = np.random.default_rng(seed)
    n_hold = int(round(holdout * len(depth))) if holdout > 0 else 0
    held = np.zeros(len(depth), dtype=bool)
    held[rng.permutation(len(depth))[:n_hold]] = True
    kernel = fit_kernel(sn[~held], depth[~held], n_fit=n_fit, seed=seed, across=across[~held],
                        progress=scaled(progress, 0.0, 0.15))
    opts = dict(local_options or {})
    edges, span = None, surveyed_span(sn, across, max(2.0 * resolution, SPAN_BIN * kernel.length_along))
    if waterline:
        report(progress, 0.15, "weighing the water's edge")
        _, edge_sn = outline_along(water, to_sn, zone, max(resolution, WATERLINE_STEP * kernel.length_along))
        if len(edge_sn) >= MIN_SOUNDINGS:
            edges = Waterline(sn=edge_sn, across=section(edge_sn))
            kernel = replace(kernel, bank_variance=fit_bank_variance(
                sn[~held], depth[~held], across[~held], edges, kernel, seed=seed, **opts))
    rmse = z_rms = float("nan")
    if n_hold:
        report(progress, 0.17, "predicting the held-out soundings")
        m_hold, s_hold = local_gp(sn[~held], depth[~held], sn[held], kernel, across=across[~held],
                                  query_across=across[held], waterline=edges,
                                  query_bank_weight=span.bank_weight(sn[held], across[held]), **opts)
        err = depth[held] - m_hold
        rmse = float(np.sqrt(np.mean(err**2)))
        z_rms = float(np.sqrt(np.mean(err**2 / (s_hold**2 + kernel.noise))))

    report(progress, 0.2, "laying the grid")
    transform, mean, std = _predict_grid(domain, resolution, max_cells, to_sn, section, span, sn, depth, across,
                                         edges, kernel, opts, scaled(progress, 0.25, 1.0))
    return DepthMap(mean=mean, std=std, transform=transform, epsg=int(epsg),
                    resolution=float(resolution), kernel=kernel, frame=frame, soundings_used=len(depth),
                    soundings_outside=outside, holdout_count=n_hold, holdout_rmse=rmse, holdout_z_rms=z_rms,
                    waterline_points=0 if edges is None else len(edges))


def _soundings_in(xy, depth, water, tolerance_m: float):
    """The finite soundings in the water (within tolerance_m of it), and how many lay outside."""
    xy = np.asarray(xy, float).reshape(-1, 2)
    depth = np.asarray(depth, float)
    finite = np.isfinite(xy).all(axis=1) & np.isfinite(depth)
    xy, depth = xy[finite], depth[finite]
    inside = soundings_in_water(xy, water, tolerance_m)
    if inside.sum() < MIN_SOUNDINGS:
        raise RiverCoverError(
            f"only {int(inside.sum())} of {len(depth)} soundings lie in the water (at least {MIN_SOUNDINGS} "
            f"needed); check that the log and the water file are of the same reach"
        )
    return xy[inside], depth[inside], int((~inside).sum())


def _predict_grid(domain, resolution, max_cells, to_sn, section, span, sn, depth, across, edges, kernel, opts,
                  progress):
    """(transform, mean, std) of the GP over the cells of the domain (float32, NaN off the water)."""
    x0, y0, x1, y1 = domain.bounds
    if (x1 - x0) * (y1 - y0) / resolution**2 > max_cells:
        raise RiverCoverError(
            f"a {resolution:g} m grid over {x1 - x0:,.0f} x {y1 - y0:,.0f} m is more than {max_cells:,} cells; "
            f"use a coarser --resolution"
        )
    transform, shape, centres, flat = water_grid(domain, resolution)
    cells_sn = sn_array(to_sn, centres)
    good = np.isfinite(cells_sn).all(axis=1)
    query = cells_sn[good]
    query_across = section(query)
    mean_cells, std_cells = local_gp(sn, depth, query, kernel, across=across, query_across=query_across,
                                     waterline=edges, query_bank_weight=span.bank_weight(query, query_across),
                                     progress=progress, **opts)
    mean = np.full(shape[0] * shape[1], np.nan, dtype=np.float32)
    std = np.full(shape[0] * shape[1], np.nan, dtype=np.float32)
    mean[flat[good]] = mean_cells
    std[flat[good]] = std_cells
    return transform, mean.reshape(shape), std.reshape(shape)


def depth_map_from_soundings(soundings, river, *, to_sn: ToSN | None = None, **options) -> DepthMap:
    """depth_map for logs.Soundings (WGS84) over a River's water, in the river's CRS."""
    if len(soundings) == 0:
        raise RiverCoverError("there are no soundings to map; the log has no rangefinder readings with a position")
    xy = river.from_lonlat(soundings.lonlat)
    return depth_map(xy, soundings.depth, river.water, river.epsg, to_sn=to_sn, **options)


def write_depth_geotiff(dmap: DepthMap, path: str) -> None:
    """Band 1 mean depth (m, positive down), band 2 its standard deviation; float32, nodata outside
    the water, written atomically."""
    import rasterio

    rows, cols = dmap.mean.shape
    profile = {
        "driver": "GTiff", "width": cols, "height": rows, "count": 2, "dtype": "float32",
        "crs": f"EPSG:{dmap.epsg}", "transform": dmap.transform, "nodata": NODATA,
        "compress": "deflate", "predictor": 3,
    }
    if rows >= 256 and cols >= 256:
        profile.update(tiled=True, blockxsize=256, blockysize=256)
    bands = [np.where(np.isfinite(b), b, NODATA).astype(np.float32) for b in (dmap.mean, dmap.std)]
    summary = dmap.summary()
    with atomic_path(path) as tmp:
        with rasterio.open(tmp, "w", **profile) as ds:
            for i, band in enumerate(bands, start=1):
                ds.write(band, i)
            ds.set_band_description(1, "depth_mean_m")
            ds.set_band_description(2, "depth_std_m")
            ds.update_tags(
                SOFTWARE="rivercover", FRAME=dmap.frame,
                HOLDOUT_RMSE_M=str(summary["holdout_rmse_m"]), HOLDOUT_COUNT=str(dmap.holdout_count),
                **{f"KERNEL_{k.upper()}": f"{v:.6g}" for k, v in asdict(dmap.kernel).items() if v is not None},
            )
