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
from scipy.linalg import lapack, solve_triangular
from scipy.optimize import minimize, minimize_scalar
from scipy.spatial.distance import cdist

from ..errors import RiverCoverError
from ..fileio import atomic_path
from ..geo.river import polygons_of
from ..progress import ProgressFn, report, scaled

SQRT3 = np.sqrt(3.0)
NODATA = -9999.0
MIN_SOUNDINGS = 20
TREND_DEGREE = 2  # the trend across the section: a parabola
TREND_LEVERAGE = 100.0  # trend_design: the most a trend may be uncertain across the section
WATERLINE_STEP = 0.1  # waterline points this many along-channel length scales apart (at least a cell)
SPAN_BIN = 0.05  # SurveyedSpan bins, in along-channel length scales (at least two cells)
ToSN = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class Kernel:
    """Matern 3/2 covariance with length scales along (s) and across (n) the channel, in metres."""

    length_along: float
    length_across: float
    variance: float  # of the bed about its trend, m^2
    noise: float  # variance of one sounding about the bed, m^2
    bank_variance: float | None = None  # of the bed's departure in the unsurveyed bank zone, at the edge, m^2

    @property
    def scales(self) -> np.ndarray:
        return np.array([self.length_along, self.length_across])


def matern32(r: np.ndarray) -> np.ndarray:
    """Matern 3/2 correlation at scaled distance r."""
    return (1.0 + SQRT3 * r) * np.exp(-SQRT3 * r)


def covariance(a_sn: np.ndarray, b_sn: np.ndarray, kernel: Kernel) -> np.ndarray:
    """Signal covariance between (s, n) points a (P, 2) and b (Q, 2)."""
    return kernel.variance * matern32(cdist(a_sn / kernel.scales, b_sn / kernel.scales))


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


# ---------------------------------------------------------------- fitting


def negative_log_likelihood(log_params: np.ndarray, ds2: np.ndarray, dn2: np.ndarray, y: np.ndarray,
                            basis: np.ndarray | None = None):
    """-log p(y | params) and its gradient in log(l_s, l_n, variance, noise).

    Without a basis, of a zero-mean GP; with one (H, m x p), the restricted likelihood (REML) of
    y = H beta + f + noise with beta unknown: the likelihood of the residuals no trend can explain,
    so the variances are not biased low by the trend having been fitted to the same data."""
    ls, ln, var, noise = np.exp(log_params)
    a, b = ds2 / ls**2, dn2 / ln**2
    r = np.sqrt(a + b)
    e = np.exp(-SQRT3 * r)
    corr = (1.0 + SQRT3 * r) * e
    k = var * corr
    k[np.diag_indices_from(k)] += noise + 1e-10 * var
    chol, info = lapack.dpotrf(k, lower=1, clean=1, overwrite_a=1)
    if info != 0:
        return 1e25, np.zeros(4)
    kinv = lapack.dpotri(chol, lower=1)[0]
    kinv = np.tril(kinv) + np.tril(kinv, -1).T
    nll = np.log(np.diag(chol)).sum()
    dof = len(y)
    if basis is not None:
        kinv_h = kinv @ basis
        a_chol, info = lapack.dpotrf(basis.T @ kinv_h, lower=1, clean=1)
        if info != 0:
            return 1e25, np.zeros(4)
        g = solve_triangular(a_chol, kinv_h.T, lower=True, check_finite=False)
        kinv = kinv - g.T @ g  # P = K^-1 - K^-1 H (H' K^-1 H)^-1 H' K^-1
        nll += np.log(np.diag(a_chol)).sum()
        dof -= basis.shape[1]
    alpha = kinv @ y
    nll += 0.5 * y @ alpha + 0.5 * dof * np.log(2 * np.pi)
    w = kinv - np.outer(alpha, alpha)  # d nll / dK = w / 2
    radial = var * 3.0 * e  # d k / d log l = radial * (scaled d^2)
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
               across: np.ndarray | None = None, progress: ProgressFn = None) -> Kernel:
    """Kernel parameters maximising the restricted likelihood (REML) of n_fit soundings
    (fitting_subsample) about the trend across the section (trend_design of `across`, the section
    coordinate; without it n scaled over the soundings' span).

    progress is called after every optimiser iteration (where a cancel is noticed)."""
    sn = np.asarray(sn, float)
    depth = np.asarray(depth, float)
    across = offsets_across(sn[:, 1], sn[:, 1]) if across is None else np.asarray(across, float)
    rng = np.random.default_rng(seed)
    pick = fitting_subsample(sn[:, 0], n_fit, rng)
    p, y = sn[pick], depth[pick] - depth[pick].mean()
    basis = trend_design(across[pick], across[:0])[0]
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
        res = minimize(negative_log_likelihood, start, args=(ds2, dn2, y, basis),
                       jac=True, method="L-BFGS-B", bounds=bounds, options={"maxiter": 200}, callback=step)
        if best is None or res.fun < best.fun:
            best = res
    ls, ln, v, noise = np.exp(best.x)
    return Kernel(length_along=float(ls), length_across=float(ln), variance=float(v), noise=float(noise))


def fit_bank_variance(sn, depth, across, edges: Waterline, kernel: Kernel, *, max_points: int = 300,
                      seed: int = 0, **local_options) -> float:
    """The variance of the bed's departure at the water's edge from what the soundings predict there
    (kernel.bank_variance): the one under which the edge points are most likely as the soundings
    predict them, each N(mean + c, sd^2 + variance + noise) with c, the depth of the edge's contour
    (the outline's stage), profiled out; up to max_points of them (a composite likelihood,
    consistent for the variance though the points are correlated)."""
    rng = np.random.default_rng(seed)
    pick = np.sort(rng.choice(len(edges), size=min(max_points, len(edges)), replace=False))
    mean, sd = local_gp(sn, depth, edges.sn[pick], kernel, across=across, query_across=edges.across[pick],
                        **local_options)

    def nll(log_variance):
        total = sd**2 + kernel.noise + np.exp(log_variance)
        level = np.sum(mean / total) / np.sum(1.0 / total)
        return float(np.sum(np.log(total) + (mean - level) ** 2 / total))

    found = minimize_scalar(nll, bounds=(np.log(1e-6 * kernel.variance), np.log(100.0 * kernel.variance)),
                            method="bounded")
    return float(np.exp(found.x))


# ---------------------------------------------------------------- prediction


def trend_design(across: np.ndarray, query_across: np.ndarray, max_degree: int = TREND_DEGREE):
    """The trend's basis 1, u, u^2 at the training and query points (u: the section coordinate), to
    the highest degree the training points determine over the whole section: one whose least-squares
    trend, anywhere in -1 <= u <= 1, has a variance at most TREND_LEVERAGE / m times that of one
    point (m points; d + 1 for the best spread design). One survey line cannot tell a slope across
    the channel, two cannot tell its curvature."""
    u, uq = np.asarray(across, float), np.asarray(query_across, float)
    grid = np.vander(np.linspace(-1.0, 1.0, 21), max_degree + 1, increasing=True)
    degree = 0
    for d in range(max_degree, 0, -1):
        h = np.vander(u, d + 1, increasing=True)
        g = grid[:, : d + 1]
        try:
            leverage = len(u) * np.max(np.einsum("ij,ji->i", g, np.linalg.solve(h.T @ h, g.T)))
        except np.linalg.LinAlgError:
            continue
        if np.isfinite(leverage) and leverage <= TREND_LEVERAGE:
            degree = d
            break
    return np.vander(u, degree + 1, increasing=True), np.vander(uq, degree + 1, increasing=True)


def offsets_across(n: np.ndarray, reference_n: np.ndarray) -> np.ndarray:
    """n scaled to -1..1 over the span of reference_n: the section coordinate when the banks are unknown."""
    lo, hi = float(np.min(reference_n)), float(np.max(reference_n))
    return (np.asarray(n, float) - (lo + hi) / 2) / max((hi - lo) / 2, 1e-9)


@dataclass(frozen=True)
class _Solved:
    """A GP conditioned on its training points (in scaled units): what prediction needs."""

    points: np.ndarray  # (m, 2) scaled (s / l_s, n / l_n)
    chol: np.ndarray  # (m, m) lower Cholesky factor L of the covariance K
    weights: np.ndarray  # K^-1 (y - H beta)
    whitened_basis: np.ndarray  # L^-1 H (m, p)
    beta: np.ndarray  # GLS estimate of the trend coefficients (p,)
    beta_chol: np.ndarray  # (p, p) lower Cholesky factor of H' K^-1 H
    bank_weight: np.ndarray  # (m,) of each point's bank-zone departure (0: none)


def _condition(points: np.ndarray, y: np.ndarray, noise: np.ndarray, variance: float, basis: np.ndarray,
               bank_weight: np.ndarray | None = None, bank_variance: float = 0.0) -> _Solved:
    """Condition on the points: covariance M (variance + bank_variance w w') + noise, M the Matern."""
    w = np.zeros(len(y)) if bank_weight is None else np.asarray(bank_weight, float)
    k = matern32(cdist(points, points))
    k *= variance + bank_variance * np.outer(w, w)
    k[np.diag_indices_from(k)] += noise + 1e-10 * variance
    chol, info = lapack.dpotrf(k, lower=1, clean=1, overwrite_a=1)
    if info != 0:
        raise RiverCoverError("the depth model's covariance is not positive definite; the soundings may be degenerate")
    u = solve_triangular(chol, basis, lower=True, check_finite=False)
    z = solve_triangular(chol, y, lower=True, check_finite=False)
    beta_chol = np.linalg.cholesky(u.T @ u)
    beta = np.linalg.solve(beta_chol.T, np.linalg.solve(beta_chol, u.T @ z))
    weights = solve_triangular(chol, z - u @ beta, lower=True, trans="T", check_finite=False)
    return _Solved(points=points, chol=chol, weights=weights, whitened_basis=u, beta=beta, beta_chol=beta_chol,
                   bank_weight=w)


def _predict(solved: _Solved, query: np.ndarray, basis: np.ndarray, variance: float,
             bank_weight: np.ndarray | None = None, bank_variance: float = 0.0, chunk: int = 4096):
    """Universal-kriging mean and variance at scaled query points with their trend basis (p columns)
    and bank weights: the GP's variance plus that of the estimated trend,
    (h - H' K^-1 k)' (H' K^-1 H)^-1 (h - H' K^-1 k)."""
    mean = np.empty(len(query))
    var = np.empty(len(query))
    wq = np.zeros(len(query)) if bank_weight is None else np.asarray(bank_weight, float)
    for lo in range(0, len(query), chunk):
        sl = slice(lo, lo + chunk)
        ks = matern32(cdist(solved.points, query[sl]))  # (m, q)
        ks *= variance + bank_variance * np.outer(solved.bank_weight, wq[sl])
        mean[sl] = basis[sl] @ solved.beta + solved.weights @ ks
        v = solve_triangular(solved.chol, ks, lower=True, check_finite=False, overwrite_b=True)
        residual = basis[sl].T - solved.whitened_basis.T @ v  # (p, q)
        r = solve_triangular(solved.beta_chol, residual, lower=True, check_finite=False)
        prior = variance + bank_variance * wq[sl] ** 2
        var[sl] = prior - np.einsum("ij,ij->j", v, v) + np.einsum("ij,ij->j", r, r)
    return mean, np.maximum(var, 0.0)


def _section_coordinates(sn, query_sn, across, query_across):
    if across is None:
        return offsets_across(sn[:, 1], sn[:, 1]), offsets_across(query_sn[:, 1], sn[:, 1])
    return np.asarray(across, float), np.asarray(query_across, float)


def _with_waterline(points, y, noise, u, edges: Waterline | None, kernel: Kernel, query_u):
    """The training points with the edge points (scaled) appended, their bank weights (1 at the
    edge, 0 at the soundings), and the trend bases: the edge points' own column is their contour's
    unknown depth (the outline's stage, estimated with the trend)."""
    if edges is None or not len(edges) or kernel.bank_variance is None:
        basis, query_basis = trend_design(u, query_u)
        return points, y, noise, np.zeros(len(y)), basis, query_basis
    e = edges.sn / kernel.scales
    all_u = np.r_[u, edges.across]
    basis, query_basis = trend_design(all_u, query_u)
    on_edge = np.r_[np.zeros(len(y)), np.ones(len(e))]
    return (np.vstack([points, e]), np.r_[y, np.zeros(len(e))], np.r_[noise, np.full(len(e), kernel.noise)],
            on_edge, np.column_stack([basis, on_edge]), np.column_stack([query_basis, np.zeros(len(query_u))]))


def exact_gp(sn: np.ndarray, depth: np.ndarray, query_sn: np.ndarray, kernel: Kernel, *,
             across: np.ndarray | None = None, query_across: np.ndarray | None = None,
             waterline: Waterline | None = None, query_bank_weight: np.ndarray | None = None):
    """Mean and standard deviation of the bed at query points, conditioned on every sounding (and
    the water's edge, with kernel.bank_variance).

    across, query_across: the section coordinate u of the trend (Banks.across); without them n scaled
    over the soundings' span. query_bank_weight: SurveyedSpan.bank_weight of the queries."""
    sn, query_sn = np.asarray(sn, float), np.asarray(query_sn, float)
    u, uq = _section_coordinates(sn, query_sn, across, query_across)
    y = np.asarray(depth, float)
    points, y, noise, w, basis, query_basis = _with_waterline(sn / kernel.scales, y, np.full(len(y), kernel.noise),
                                                              u, waterline, kernel, uq)
    tau2 = kernel.bank_variance or 0.0
    solved = _condition(points, y, noise, kernel.variance, basis, w, tau2)
    mean, var = _predict(solved, query_sn / kernel.scales, query_basis, kernel.variance, query_bank_weight, tau2)
    return mean, np.sqrt(var)


def superobservations(points: np.ndarray, y: np.ndarray, noise: float, max_points: int, across=None,
                      cell: float = 0.1):
    """Soundings averaged over square cells of `cell` (scaled units, grown until at most max_points
    remain): the members' mean position, depth and `across`, and noise variance / count."""
    across = np.zeros(len(y)) if across is None else np.asarray(across, float)
    if len(y) <= max_points:
        return points, y, np.full(len(y), noise), across
    origin = points.min(axis=0)
    while True:
        key = np.floor((points - origin) / cell).astype(np.int64)
        _, inverse, counts = np.unique(key[:, 0] * (key[:, 1].max() + 1) + key[:, 1],
                                       return_inverse=True, return_counts=True)
        if len(counts) <= max_points:
            break
        cell *= 1.25
    inverse = inverse.ravel()

    def mean_of(values):
        return np.bincount(inverse, values) / counts

    centre = np.column_stack([mean_of(points[:, 0]), mean_of(points[:, 1])])
    return centre, mean_of(y), noise / counts, mean_of(across)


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
    across: np.ndarray | None = None,
    query_across: np.ndarray | None = None,
    waterline: Waterline | None = None,
    query_bank_weight: np.ndarray | None = None,
    progress: ProgressFn = None,
):
    """Mean and standard deviation at query points from overlapping blocks along s.

    block: spacing of block centres, in along-channel length scales. Each block owns the queries
      within block / 2 of its centre; over a zone `blend` x block wide about each boundary the two
      neighbours' predictions are blended with linear weights summing to 1 (blend = 1: everywhere).
    halo: how far (length scales) beyond its queries a block's soundings reach.
    max_points: points per block (soundings and waterline) above which the soundings are merged into
      super-observations.
    min_points: a block with fewer soundings in reach takes the nearest this many along s.
    across, query_across: the section coordinate u of the trend (Banks.across); without them n scaled
      over the soundings' span. Each block fits its own trend (universal kriging).
    waterline: the water's edge (with kernel.bank_variance); each block takes its points in reach.
    query_bank_weight: SurveyedSpan.bank_weight of the queries (default 0: within the survey).
    """
    scales = kernel.scales
    sn, query_sn = np.asarray(sn, float), np.asarray(query_sn, float)
    u, uq = _section_coordinates(sn, query_sn, across, query_across)
    pts = sn / scales
    y = np.asarray(depth, float)
    q = query_sn / scales
    order = np.argsort(pts[:, 0], kind="stable")
    pts, y, u = pts[order], y[order], u[order]
    edges, edge_s = None, np.empty(0)
    wq = np.zeros(len(q)) if query_bank_weight is None else np.asarray(query_bank_weight, float)
    tau2 = kernel.bank_variance or 0.0
    if waterline is not None and len(waterline) and kernel.bank_variance is not None:
        edges = waterline.subset(np.argsort(waterline.sn[:, 0], kind="stable"))
        edge_s = edges.sn[:, 0] / scales[0]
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
        local_edges = None
        if edges is not None:
            ea, eb = np.searchsorted(edge_s, (pts[a, 0], pts[b - 1, 0]))
            local_edges = edges.subset(slice(ea, eb))
        room = max_points - (0 if local_edges is None else min(len(local_edges), max_points // 2))
        local = superobservations(pts[a:b], y[a:b], kernel.noise, room, u[a:b])
        p_local, y_local, noise_local, w_local, basis, query_basis = _with_waterline(*local, local_edges, kernel,
                                                                                      uq[idx])
        solved = _condition(p_local, y_local, noise_local, kernel.variance, basis, w_local, tau2)
        m_j, v_j = _predict(solved, q[idx], query_basis, kernel.variance, wq[idx], tau2)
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
