"""Routes: joining survey lines with transit legs that stay on the water.

Stage 5. A straight hop when it stays clear of the banks; otherwise a path along the channel
frame (chainage interpolated, the relative position across the section interpolated), each point
moved across its section to the nearest open water where an island or bank is in the way.
"""
from __future__ import annotations

from functools import cached_property

import numpy as np
import shapely

from ..model.plan import SURVEY, TRANSIT, Leg
from ..progress import ProgressFn, report
from .lines import MIN_HOP
from .passes import PassGeometry

CANDIDATE_FRACTIONS = np.linspace(0.02, 0.98, 49)
MAX_GRID_CELLS = 400_000  # a detour grid larger than this is tried smaller first


class Router:
    def __init__(self, geometry: PassGeometry):
        self.geometry = geometry
        self.channel = geometry.channel

    @property
    def zone(self):
        """Where transits prefer to run: half the clearance off the banks."""
        return self.geometry.joinable

    @cached_property
    def water(self):
        g = self.channel.water.buffer(-0.25, quad_segs=4)
        shapely.prepare(g)
        return g

    def fraction(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Chainage and fraction of the width from the right bank of points."""
        s, n = self.channel.to_sn(np.atleast_2d(xy))
        return s, (n + self.channel.at(s, "right")) / np.maximum(self.channel.at(s, "width"), 1e-9)

    def connect(self, a, b) -> np.ndarray:
        a, b = np.asarray(a, float), np.asarray(b, float)
        if np.hypot(*(b - a)) < 1e-6:
            return np.array([a])
        straight = shapely.LineString([a, b])
        if self.zone.covers(straight) or (straight.length < self.channel.median_width and self.water.covers(straight)):
            return np.array([a, b])
        if straight.length < 3 * self.channel.median_width:
            return self.grid_path(a, b)
        return self.along(a, b)

    def along(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        (sa, sb), (fa, fb) = self.fraction(np.array([a, b]))
        s = self.geometry.stations_between(float(sa), float(sb))
        t = (s - sa) / (sb - sa) if sb != sa else np.linspace(0, 1, len(s))
        f = np.clip(fa + (fb - fa) * t, 0.0, 1.0)
        xy = self.geometry.at_fraction(s, f)
        xy = self._into_open_water(s, f, xy)
        path = self.repair(np.vstack([a, xy, b]))
        return self.thin(path)

    def thin(self, path: np.ndarray) -> np.ndarray:
        """Fewer vertices (within max_deviation) as long as the line stays on the water."""
        for tol in (self.geometry.max_deviation, self.geometry.max_deviation / 4):
            thin = np.asarray(shapely.simplify(shapely.LineString(path), tol).coords)
            if self.water.covers(shapely.LineString(thin)):
                return thin
        return path

    def repair(self, path: np.ndarray) -> np.ndarray:
        """Replace every run of segments that leaves the water by a shortest path on a local grid."""
        segs = shapely.linestrings(np.stack([path[:-1], path[1:]], axis=1))
        ok = shapely.covers(self.water, segs)
        if ok.all():
            return path
        out, i = [path[0]], 0
        while i < len(segs):
            if ok[i]:
                out.append(path[i + 1])
                i += 1
                continue
            j = i
            while j < len(segs) and not ok[j]:
                j += 1
            detour = self.grid_path(path[i], path[j])
            out.extend(detour[1:])
            i = j
        return np.asarray(out)

    def grid_path(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Shortest 8-connected path from a to b over a raster of the water around them (two widths
        beyond them each way; on a river so wide that this grid is huge, a closer look first)."""
        w = self.channel.median_width
        res = float(np.clip(min(w / 40.0, max(self.geometry.clearance, 1.0)), 0.5, 10.0))
        hop = float(np.hypot(*(b - a)))
        pad = max(2.0 * w, 0.5 * hop)
        pads = [pad]
        if ((hop + 2 * pad) / res) ** 2 > MAX_GRID_CELLS:
            pads.insert(0, max(0.5 * hop, 50.0 * res))
        for pad in pads:
            path = self._grid_path(a, b, res, pad)
            if path is not None:
                return path
        return np.array([a, b])

    def _grid_path(self, a: np.ndarray, b: np.ndarray, res: float, pad: float) -> np.ndarray | None:
        from ..geo.grid import shortest_cell_path, water_cells

        x0, y0 = np.minimum(a, b) - pad
        x1, y1 = np.maximum(a, b) + pad
        shape = (int(np.ceil((y1 - y0) / res)), int(np.ceil((x1 - x0) / res)))
        for area in (self.zone, self.water):
            # cells whose centres keep most of a cell off the edge: a step between two of them stays on the water
            area = shapely.clip_by_rect(area, x0, y0, x1, y1).buffer(-0.75 * res, quad_segs=2)
            if area.is_empty:
                continue
            cells = water_cells(area, x0, y1, shape, res)
            chain = shortest_cell_path(cells, a, b)
            if chain is not None:
                return self.thin(np.vstack([a, cells.centres[chain], b]))
        return None

    def onto_open_water(self, xy: np.ndarray) -> np.ndarray:
        """Points moved across their sections to the nearest open water where they are not on it."""
        s, f = self.fraction(xy)
        return self._into_open_water(s, f, np.asarray(xy, float))

    def _into_open_water(self, s, f, xy):
        bad = ~shapely.contains_xy(self.zone, xy[:, 0], xy[:, 1])
        if not bad.any():
            return xy
        sb = np.repeat(s[bad], len(CANDIDATE_FRACTIONS))
        fb = np.tile(CANDIDATE_FRACTIONS, bad.sum())
        cand = self.geometry.at_fraction(sb, fb).reshape(bad.sum(), len(CANDIDATE_FRACTIONS), 2)
        ok = shapely.contains_xy(self.zone, cand[..., 0], cand[..., 1])
        cost = np.where(ok, np.abs(CANDIDATE_FRACTIONS[None, :] - f[bad][:, None]), np.inf)
        best = np.argmin(cost, axis=1)
        fixed = xy.copy()
        rows = np.flatnonzero(bad)
        usable = np.isfinite(cost[np.arange(len(best)), best])
        fixed[rows[usable]] = cand[np.arange(len(best))[usable], best[usable]]
        return fixed


class RouteBuilder:
    """Accumulates legs from the launch point; every gap is bridged by a transit on the water."""

    def __init__(self, router: Router, start, progress: ProgressFn = None, expected_survey: float = 0.0):
        self.router = router
        self.start = np.asarray(start, float)
        self.position = self.start
        self.legs: list[Leg] = []
        self.progress = progress
        self.expected_survey = expected_survey  # metres of survey line the plan will need, about
        self.surveyed = 0.0

    def goto(self, xy) -> None:
        xy = np.asarray(xy, float)
        if np.hypot(*(xy - self.position)) < 0.01:
            return
        path = self.router.connect(self.position, xy)
        if len(path) >= 2:
            self.legs.append(Leg(kind=TRANSIT, coords=path))
        self.position = xy

    def survey(self, coords, **labels) -> None:
        coords = np.asarray(coords, float)
        if len(coords) < 2:
            return
        if np.hypot(*(coords[0] - self.position)) < MIN_HOP and self._surveyable(self.position, coords[1]):
            coords = np.vstack([self.position, coords[1:]])  # no sub-metre hop onto a line
        self.goto(coords[0])
        leg = Leg(kind=SURVEY, coords=coords, **labels)
        self.legs.append(leg)
        self.position = coords[-1]
        self.surveyed += leg.length
        if self.expected_survey > 0:  # also where a cancel (QGIS) is noticed
            report(self.progress, min(0.99, self.surveyed / self.expected_survey), "laying survey lines")

    def _surveyable(self, xy, towards) -> bool:
        """Whether a survey line may start at xy instead: on the survey water, its first segment (to
        `towards`) keeping the clearance less the deviation, as the line it replaces does."""
        g = self.router.geometry
        xy = np.asarray(xy, float)
        return bool(shapely.contains_xy(g.safe, *xy)) and g.keeps_clearance(shapely.LineString([xy, towards]))

    def transit(self, coords) -> None:
        """Drive along a given line without surveying, kept on the water."""
        coords = np.asarray(coords, float)
        if len(coords) < 2:
            return
        coords = self.router.onto_open_water(coords)
        self.goto(coords[0])
        self.legs.append(Leg(kind=TRANSIT, coords=self.router.thin(self.router.repair(coords))))
        self.position = coords[-1]

    def home(self) -> None:
        self.goto(self.start)
