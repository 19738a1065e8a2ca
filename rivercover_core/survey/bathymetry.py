"""Depth map from soundings: Gaussian-process regression in the channel's (s, n) frame.

Model. depth(s, n) = m + f(s, n) + noise, f a zero-mean GP with an anisotropic Matern 5/2 kernel
whose length scales run along the channel (chainage s) and across it (offset n), so a bed that
changes slowly downstream and quickly bank to bank is modelled as such on a meandering reach. The
constant m is estimated with the data (ordinary kriging: generalised least squares), and its
uncertainty is part of the predicted variance. The two length scales, the signal variance and the
noise variance are fitted by maximising the marginal likelihood (analytic gradient, L-BFGS-B) on a
subsample drawn at several scales along the reach (fitting_subsample), so short length scales are
seen as well as long ones.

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

from dataclasses import asdict, dataclass
from typing import Callable

import numpy as np
import shapely
from scipy.linalg import lapack, solve_triangular
from scipy.optimize import minimize
from scipy.spatial.distance import cdist

from ..errors import RiverCoverError
from ..fileio import atomic_path
from ..progress import ProgressFn, report, scaled

SQRT5 = np.sqrt(5.0)
NODATA = -9999.0
MIN_SOUNDINGS = 20
ToSN = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class Kernel:
    """Matern 5/2 covariance with length scales along (s) and across (n) the channel, in metres."""

    length_along: float
    length_across: float
    variance: float  # of the bed about its mean, m^2
    noise: float  # variance of one sounding about the bed, m^2

    @property
    def scales(self) -> np.ndarray:
        return np.array([self.length_along, self.length_across])


def matern52(r: np.ndarray) -> np.ndarray:
    """Matern 5/2 correlation at scaled distance r."""
    return (1.0 + SQRT5 * r + (5.0 / 3.0) * r * r) * np.exp(-SQRT5 * r)


def covariance(a_sn: np.ndarray, b_sn: np.ndarray, kernel: Kernel) -> np.ndarray:
    """Signal covariance between (s, n) points a (P, 2) and b (Q, 2)."""
    return kernel.variance * matern52(cdist(a_sn / kernel.scales, b_sn / kernel.scales))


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


# ---------------------------------------------------------------- fitting


def negative_log_likelihood(log_params: np.ndarray, ds2: np.ndarray, dn2: np.ndarray, y: np.ndarray):
    """-log p(y | params) of a zero-mean GP and its gradient in log(l_s, l_n, variance, noise)."""
    ls, ln, var, noise = np.exp(log_params)
    a, b = ds2 / ls**2, dn2 / ln**2
    r = np.sqrt(a + b)
    e = np.exp(-SQRT5 * r)
    corr = (1.0 + SQRT5 * r + (5.0 / 3.0) * r * r) * e
    k = var * corr
    k[np.diag_indices_from(k)] += noise + 1e-10 * var
    chol, info = lapack.dpotrf(k, lower=1, clean=1, overwrite_a=1)
    if info != 0:
        return 1e25, np.zeros(4)
    alpha = lapack.dpotrs(chol, y, lower=1)[0]
    kinv = lapack.dpotri(chol, lower=1)[0]
    kinv = np.tril(kinv) + np.tril(kinv, -1).T
    nll = 0.5 * y @ alpha + np.log(np.diag(chol)).sum() + 0.5 * len(y) * np.log(2 * np.pi)
    w = kinv - np.outer(alpha, alpha)  # d nll / dK = w / 2
    radial = var * (5.0 / 3.0) * (1.0 + SQRT5 * r) * e  # d k / d log l = radial * (scaled d^2)
    grad = 0.5 * np.array([
        np.sum(w * radial * a),
        np.sum(w * radial * b),
        var * np.sum(w * corr),
        noise * np.trace(w),
    ])
    return float(nll), grad


def fitting_subsample(s: np.ndarray, size: int, rng: np.random.Generator, levels: int = 4) -> np.ndarray:
    """Indices of `size` soundings drawn at several scales: a share from the whole reach, and shares
    from random windows along s a quarter, a sixteenth, ... as long. A uniform subsample of a long
    dense survey has no close pairs, so it cannot see short length scales; this one has pairs at
    every scale from the sounding spacing to the reach length."""
    if len(s) <= size:
        return np.arange(len(s))
    order = np.argsort(s, kind="stable")
    s_sorted = s[order]
    lo, span = s_sorted[0], max(float(s_sorted[-1] - s_sorted[0]), 1e-9)
    chosen: set[int] = set()
    for level in range(levels):
        want = size * (level + 1) // levels - len(chosen)
        length = span / 4.0**level
        start = lo + rng.uniform(0.0, span - length) if level else lo
        a, b = np.searchsorted(s_sorted, [start, start + length])
        pool = np.setdiff1d(order[a:b], np.fromiter(chosen, dtype=np.int64, count=len(chosen)))
        if len(pool):
            chosen.update(rng.choice(pool, size=min(want, len(pool)), replace=False).tolist())
    rest = np.setdiff1d(np.arange(len(s)), np.fromiter(chosen, dtype=np.int64, count=len(chosen)))
    extra = size - len(chosen)
    if extra > 0:
        chosen.update(rng.choice(rest, size=extra, replace=False).tolist())
    return np.sort(np.fromiter(chosen, dtype=np.int64, count=len(chosen)))


def fit_kernel(sn: np.ndarray, depth: np.ndarray, *, n_fit: int = 800, seed: int = 0,
               progress: ProgressFn = None) -> Kernel:
    """Kernel parameters maximising the marginal likelihood of n_fit soundings (fitting_subsample).

    progress is called after every optimiser iteration (where a cancel is noticed)."""
    sn = np.asarray(sn, float)
    depth = np.asarray(depth, float)
    rng = np.random.default_rng(seed)
    pick = fitting_subsample(sn[:, 0], n_fit, rng)
    p, y = sn[pick], depth[pick] - depth[pick].mean()
    ds2 = (p[:, None, 0] - p[None, :, 0]) ** 2
    dn2 = (p[:, None, 1] - p[None, :, 1]) ** 2
    var = max(float(y.var()), 1e-6)
    extent = np.maximum(np.ptp(sn, axis=0), 1.0)
    bounds = np.log([
        (0.5, 10.0 * extent[0]),
        (0.25, 10.0 * extent[1]),
        (1e-4 * var, 20.0 * var),
        (max(1e-6 * var, 1e-8), 2.0 * var),
    ])
    best = None
    for attempt, along_share in enumerate((0.02, 0.1)):
        iteration = [0]

        def step(_x, attempt=attempt, iteration=iteration):
            iteration[0] += 1
            report(progress, (attempt + min(iteration[0] / 60.0, 1.0)) / 2.0, "fitting the depth model")

        start = np.log([max(along_share * extent[0], 1.0), max(0.2 * extent[1], 0.5), var, 0.1 * var])
        start = np.clip(start, bounds[:, 0], bounds[:, 1])
        res = minimize(negative_log_likelihood, start, args=(ds2, dn2, y), jac=True, method="L-BFGS-B",
                       bounds=bounds, options={"maxiter": 200}, callback=step)
        if best is None or res.fun < best.fun:
            best = res
    ls, ln, v, noise = np.exp(best.x)
    return Kernel(length_along=float(ls), length_across=float(ln), variance=float(v), noise=float(noise))


# ---------------------------------------------------------------- prediction


@dataclass(frozen=True)
class _Solved:
    """A GP conditioned on its training points (in scaled units): what prediction needs."""

    points: np.ndarray  # (m, 2) scaled (s / l_s, n / l_n)
    chol: np.ndarray  # (m, m) lower Cholesky factor L of the covariance K
    weights: np.ndarray  # K^-1 (y - mean)
    whitened_ones: np.ndarray  # L^-1 1
    mean: float  # GLS estimate of the constant mean
    mean_precision: float  # 1' K^-1 1


def _condition(points: np.ndarray, y: np.ndarray, noise: np.ndarray, variance: float) -> _Solved:
    k = variance * matern52(cdist(points, points))
    k[np.diag_indices_from(k)] += noise + 1e-10 * variance
    chol, info = lapack.dpotrf(k, lower=1, clean=1, overwrite_a=1)
    if info != 0:
        raise RiverCoverError("the depth model's covariance is not positive definite; the soundings may be degenerate")
    u = solve_triangular(chol, np.ones(len(y)), lower=True, check_finite=False)
    precision = float(u @ u)
    z = solve_triangular(chol, y, lower=True, check_finite=False)
    mean = float(u @ z / precision)
    weights = solve_triangular(chol, z - mean * u, lower=True, trans="T", check_finite=False)
    return _Solved(points=points, chol=chol, weights=weights, whitened_ones=u, mean=mean, mean_precision=precision)


def _predict(solved: _Solved, query: np.ndarray, variance: float, chunk: int = 4096):
    """Ordinary-kriging mean and variance at scaled query points (vectorised, in chunks of queries)."""
    mean = np.empty(len(query))
    var = np.empty(len(query))
    for lo in range(0, len(query), chunk):
        ks = variance * matern52(cdist(solved.points, query[lo: lo + chunk]))  # (m, q)
        mean[lo: lo + chunk] = solved.mean + solved.weights @ ks
        v = solve_triangular(solved.chol, ks, lower=True, check_finite=False, overwrite_b=True)
        residual = 1.0 - solved.whitened_ones @ v  # 1 - 1' K^-1 k*
        var[lo: lo + chunk] = variance - np.einsum("ij,ij->j", v, v) + residual**2 / solved.mean_precision
    return mean, np.maximum(var, 0.0)


def exact_gp(sn: np.ndarray, depth: np.ndarray, query_sn: np.ndarray, kernel: Kernel):
    """Mean and standard deviation of the bed at query points, conditioned on every sounding."""
    scales = kernel.scales
    y = np.asarray(depth, float)
    solved = _condition(np.asarray(sn, float) / scales, y, np.full(len(y), kernel.noise), kernel.variance)
    mean, var = _predict(solved, np.asarray(query_sn, float) / scales, kernel.variance)
    return mean, np.sqrt(var)


def superobservations(points: np.ndarray, y: np.ndarray, noise: float, max_points: int, cell: float = 0.1):
    """Soundings averaged over square cells of `cell` (scaled units, grown until at most max_points
    remain): the members' mean position and depth, noise variance / count."""
    if len(y) <= max_points:
        return points, y, np.full(len(y), noise)
    origin = points.min(axis=0)
    while True:
        key = np.floor((points - origin) / cell).astype(np.int64)
        _, inverse, counts = np.unique(key[:, 0] * (key[:, 1].max() + 1) + key[:, 1],
                                       return_inverse=True, return_counts=True)
        if len(counts) <= max_points:
            break
        cell *= 1.25
    inverse = inverse.ravel()
    centre = np.column_stack([np.bincount(inverse, points[:, 0]), np.bincount(inverse, points[:, 1])]) / counts[:, None]
    return centre, np.bincount(inverse, y) / counts, noise / counts


def local_gp(
    sn: np.ndarray,
    depth: np.ndarray,
    query_sn: np.ndarray,
    kernel: Kernel,
    *,
    block: float = 2.0,
    blend: float = 0.5,
    halo: float = 3.0,
    max_points: int = 1000,
    min_points: int = 50,
    progress: ProgressFn = None,
):
    """Mean and standard deviation at query points from overlapping blocks along s.

    block: spacing of block centres, in along-channel length scales. Each block owns the queries
      within block / 2 of its centre; over a zone `blend` x block wide about each boundary the two
      neighbours' predictions are blended with linear weights summing to 1 (blend = 1: everywhere).
    halo: how far (length scales) beyond its queries a block's soundings reach.
    max_points: soundings per block above which they are merged into super-observations.
    min_points: a block with fewer soundings in reach takes the nearest this many along s.
    """
    scales = kernel.scales
    pts = np.asarray(sn, float) / scales
    y = np.asarray(depth, float)
    q = np.asarray(query_sn, float) / scales
    order = np.argsort(pts[:, 0], kind="stable")
    pts, y = pts[order], y[order]
    mean = np.zeros(len(q))
    var = np.zeros(len(q))
    if len(q) == 0:
        return mean, var
    lo_u, hi_u = float(q[:, 0].min()), float(q[:, 0].max())
    centres = lo_u + block * np.arange(max(1, int(np.ceil((hi_u - lo_u) / block)) + 1))
    taper = max(float(blend), 1e-6) * block
    last = len(centres) - 1
    for j, c in enumerate(centres):
        report(progress, j / len(centres), f"depth block {j + 1}/{len(centres)}")
        offset = q[:, 0] - c
        w = np.clip((block / 2 + taper / 2 - np.abs(offset)) / taper, 0.0, 1.0)
        if j == 0:
            w = np.where(offset <= 0, 1.0, w)
        if j == last:
            w = np.where(offset >= 0, 1.0, w)
        idx = np.flatnonzero(w > 0)
        if len(idx) == 0:
            continue
        w = w[idx]
        reach = q[idx, 0].min() - halo, q[idx, 0].max() + halo
        a, b = np.searchsorted(pts[:, 0], reach)
        if b - a < min_points:
            nearest = np.argsort(np.abs(pts[:, 0] - c), kind="stable")[:min_points]
            a, b = int(nearest.min()), int(nearest.max()) + 1
        p_local, y_local, noise_local = superobservations(pts[a:b], y[a:b], kernel.noise, max_points)
        solved = _condition(p_local, y_local, noise_local, kernel.variance)
        m_j, v_j = _predict(solved, q[idx], kernel.variance)
        mean[idx] += w * m_j
        var[idx] += w * v_j
    report(progress, 1.0, "depth blocks done")
    return mean, np.sqrt(np.maximum(var, 0.0))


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

    def summary(self) -> dict:
        cells = int(np.isfinite(self.mean).sum())
        return {
            "epsg": self.epsg, "resolution_m": self.resolution, "rows": int(self.mean.shape[0]),
            "cols": int(self.mean.shape[1]), "water_cells": cells, "frame": self.frame,
            "soundings_used": self.soundings_used, "soundings_outside_water": self.soundings_outside,
            "kernel": {k: round(v, 6) for k, v in asdict(self.kernel).items()},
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
    max_cells: int = 50_000_000,
    local_options: dict | None = None,
    progress: ProgressFn = None,
) -> DepthMap:
    """Depth map of soundings at xy (N, 2, metres in `epsg`) over the water polygon.

    The grid covers the water within margin_m of the soundings' convex hull. Soundings more than
    outside_tolerance_m outside the water are dropped. A random `holdout` share of the soundings is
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

    report(progress, 0.0, "fitting the depth model")
    rng = np.random.default_rng(seed)
    n_hold = int(round(holdout * len(depth))) if holdout > 0 else 0
    held = np.zeros(len(depth), dtype=bool)
    held[rng.permutation(len(depth))[:n_hold]] = True
    kernel = fit_kernel(sn[~held], depth[~held], n_fit=n_fit, seed=seed, progress=scaled(progress, 0.0, 0.15))
    opts = dict(local_options or {})
    rmse = z_rms = float("nan")
    if n_hold:
        report(progress, 0.15, "predicting the held-out soundings")
        m_hold, s_hold = local_gp(sn[~held], depth[~held], sn[held], kernel, **opts)
        err = depth[held] - m_hold
        rmse = float(np.sqrt(np.mean(err**2)))
        z_rms = float(np.sqrt(np.mean(err**2 / (s_hold**2 + kernel.noise))))

    domain = shapely.intersection(water, shapely.convex_hull(shapely.multipoints(xy)).buffer(margin_m))
    report(progress, 0.2, "laying the grid")
    transform, mean, std = _predict_grid(domain, resolution, max_cells, to_sn, sn, depth, kernel, opts,
                                         scaled(progress, 0.25, 1.0))
    return DepthMap(mean=mean, std=std, transform=transform, epsg=int(epsg),
                    resolution=float(resolution), kernel=kernel, frame=frame, soundings_used=len(depth),
                    soundings_outside=outside, holdout_count=n_hold, holdout_rmse=rmse, holdout_z_rms=z_rms)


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


def _predict_grid(domain, resolution, max_cells, to_sn, sn, depth, kernel, opts, progress):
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
    mean_cells, std_cells = local_gp(sn, depth, cells_sn[good], kernel, progress=progress, **opts)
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
                **{f"KERNEL_{k.upper()}": f"{v:.6g}" for k, v in asdict(dmap.kernel).items()},
            )
