"""The Gaussian process of the depth map (survey/bathymetry.py tells the model): the anisotropic
Matern 3/2 kernel in the channel's (s, n) frame, its fit by restricted likelihood (REML) and the bank
variance, the trend across the section, universal-kriging prediction, exact and in local blocks along
the reach with super-observations. Takes soundings in (s, n) with their depths; gives the mean depth
and its standard deviation at query points."""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.linalg import lapack, solve_triangular
from scipy.optimize import minimize, minimize_scalar
from scipy.spatial.distance import cdist

from ..errors import RiverCoverError
from ..progress import ProgressFn, report, scaled

SQRT3 = np.sqrt(3.0)
TREND_DEGREE = 2  # the trend across the section: a parabola
TREND_LEVERAGE = 100.0  # trend_design: the most a trend may be uncertain across the section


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
