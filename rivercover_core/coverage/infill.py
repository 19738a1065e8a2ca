"""Infill: a mission over the holidays a QA found (survey/qa.py), before the boat leaves the river.

Each holiday gets straight or river-following lines whose swaths cover it: the swath at the holiday's
shallow depth (10th percentile of the depth raster over it, else the depth QA wrote, else one depth),
2 d tan(angle / 2), the lines that swath less the overlap apart, centred on the holiday's extent
across them and run RUN_IN past its ends. Two layouts are tried, along the river (at constant offsets
in the channel frame) and along the holiday (parallel to its minimum rotated rectangle's long side);
the one the simulator (objectives/simulate.py, under the current model) drives quicker wins. Lines
keep the clearance off the banks.

The holidays are visited in one tour: from the start along the river on one side, then on the other,
out by the holidays right of the centreline and back by those left of it, each holiday's lines entered at the end nearer the boat and driven boustrophedon, joined
by the Router's transits on the water, and the tour ends at the launch or the landing point quickest
to reach. Holidays too small (under min_area) or too shallow (under min_depth: a swath too narrow to
be worth it) are listed, not planned.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import shapely

from ..errors import RiverCoverError
from ..model.sensors import swath_width
from ..model.plan import SURVEY, TRANSIT, Design, Leg, Origin, Plan

RUN_IN = 3.0  # m: lines run this far past a holiday's ends
SAMPLE = 2.0  # m between the vertices of a river-following line
MIN_PIECE = 1.0  # m: shorter pieces of a line left inside the clearance are dropped
INNER_MARGIN = 0.5  # m: lines that would run inside the clearance are moved this much beyond it
ALONG_RIVER, ALONG_HOLIDAY = "along the river", "along the holiday"


@dataclass(frozen=True)
class Holiday:
    name: str
    polygon: object  # metres, the reach's CRS
    depth: float | None  # m, its typical (median) depth: too shallow to fill when under min_depth
    shallow: float | None = None  # m, its shallow (10th-percentile) depth: the swath is reckoned at it

    @property
    def swath_depth(self) -> float:
        return self.depth if self.shallow is None else self.shallow

    @property
    def area(self) -> float:
        return float(self.polygon.area)


@dataclass(frozen=True)
class HolidayLines:
    holiday: Holiday
    lines: tuple  # (N, 2) arrays, in the order and direction driven
    layout: str  # ALONG_RIVER | ALONG_HOLIDAY
    spacing: float
    swath: float
    time_s: float  # the simulator's time to drive them (and the hops between), as first laid

    def as_dict(self) -> dict:
        return {"name": self.holiday.name, "area_m2": round(self.holiday.area, 1), "depth_m": round(self.holiday.depth, 2),
                "layout": self.layout, "lines": len(self.lines), "spacing_m": round(self.spacing, 2),
                "swath_m": round(self.swath, 2), "time_s": round(self.time_s, 1)}


@dataclass(frozen=True)
class Infill:
    plan: Plan
    planned: tuple  # HolidayLines, in the tour's order
    skipped: tuple  # (Holiday, reason)
    end_landing: int

    def holiday_points(self) -> np.ndarray:
        pts = [np.asarray(h.holiday.polygon.representative_point().coords[0]) for h in self.planned]
        return np.asarray(pts).reshape(-1, 2)

    def summary(self, channel, current, vehicle) -> dict:
        from ..objectives.summary import summary as simulate_summary

        sim = simulate_summary(self.plan, channel, current, vehicle)
        return {"holidays_planned": len(self.planned), "holidays_skipped": len(self.skipped),
                "planned_area_m2": round(sum(h.holiday.area for h in self.planned), 1),
                "skipped_area_m2": round(sum(h.area for h, _ in self.skipped), 1),
                "infill_lines": sum(len(h.lines) for h in self.planned),
                "survey_length_m": round(self.plan.survey_length, 1),
                **{k: sim[k] for k in ("time_s", "time", "length_m", "on_land_m") if k in sim},
                "planned": [h.as_dict() for h in self.planned],
                "skipped": [{"name": h.name, "area_m2": round(h.area, 2),
                             "depth_m": None if h.depth is None else round(h.depth, 2), "why": why}
                            for h, why in self.skipped],
                "end": self.end_landing}


# ---------------------------------------------------------------- reading holidays


def read_holidays(path: str, epsg: int, raster=None, depth: float | None = None) -> list[Holiday]:
    """The holidays of a GeoJSON (rivercover qa --holidays, or any polygons in WGS84) in EPSG `epsg`, each
    with its shallow depth."""
    from ..fileio import read_json
    from ..geo.crs import to_metric

    doc = read_json(path, "holidays", "give the GeoJSON rivercover qa --holidays wrote")
    features = doc.get("features") if isinstance(doc, dict) else None
    if features is None:
        raise RiverCoverError(f"holidays {path!r} is not a GeoJSON FeatureCollection; give what rivercover qa "
                              f"--holidays wrote")
    out = []
    for k, feature in enumerate(features, start=1):
        try:
            geom = shapely.geometry.shape(feature["geometry"])
        except (KeyError, TypeError, ValueError, AttributeError):
            raise RiverCoverError(f"holidays {path!r}: feature {k} has no readable geometry") from None
        if geom.geom_type not in ("Polygon", "MultiPolygon"):
            raise RiverCoverError(f"holidays {path!r}: feature {k} is a {geom.geom_type}, not a polygon")
        polygon = shapely.make_valid(shapely.transform(geom, lambda p: to_metric(p, epsg)))
        props = feature.get("properties") or {}
        name = str(props.get("name") or f"H{k:03d}")
        out.append(Holiday(name, polygon, *holiday_depth(polygon, raster, props.get("depth_m"), depth)))
    if not out:
        raise RiverCoverError(f"holidays {path!r} has no holidays: nothing to fill")
    return out


def holiday_depth(polygon, raster, given, depth) -> tuple[float | None, float | None]:
    """(median, 10th-percentile) raster depth over the holiday (points a metre apart inside it and on its
    boundary), else `given` (QA's depth_m) twice, else `depth` twice."""
    if raster is not None:
        ring = shapely.get_coordinates(shapely.segmentize(shapely.boundary(polygon), 1.0))
        x0, y0, x1, y1 = polygon.bounds
        xx, yy = np.meshgrid(np.arange(x0, x1, 1.0), np.arange(y0, y1, 1.0))
        grid = np.column_stack([xx.ravel(), yy.ravel()])
        grid = grid[shapely.contains_xy(polygon, grid[:, 0], grid[:, 1])]
        pts = np.vstack([ring, grid])
        cells, smooth = raster.cell_depth(pts), raster.at(pts)
        cells, smooth = cells[np.isfinite(cells)], smooth[np.isfinite(smooth)]
        if len(cells) and len(smooth):
            return float(np.median(cells)), float(np.percentile(smooth, 10))
    value = float(given) if given is not None and np.isfinite(float(given)) else depth
    return value, value



# ---------------------------------------------------------------- lines over one holiday


def _centred_offsets(low: float, high: float, spacing: float) -> np.ndarray:
    count = max(1, int(np.ceil((high - low) / spacing - 1e-9)))
    step = (high - low) / count
    return low + step * (np.arange(count) + 0.5)


def lines_along_river(holiday: Holiday, channel, spacing: float) -> list[np.ndarray]:
    """Lines at constant offsets across the channel, following it past the holiday's ends."""
    ring = shapely.get_coordinates(shapely.segmentize(shapely.boundary(holiday.polygon), 0.5))
    s, n = channel.to_sn(ring)
    s0, s1 = float(s.min()) - RUN_IN, float(s.max()) + RUN_IN
    stations = np.linspace(s0, s1, max(2, int(np.ceil((s1 - s0) / SAMPLE)) + 1))
    return [channel.to_xy(stations, np.full_like(stations, offset)) for offset in
            _centred_offsets(float(n.min()), float(n.max()), spacing)]


def lines_along_holiday(holiday: Holiday, spacing: float) -> list[np.ndarray]:
    """Straight lines parallel to the long side of the holiday's minimum rotated rectangle."""
    box = np.asarray(shapely.minimum_rotated_rectangle(holiday.polygon).exterior.coords)[:4]
    sides = np.diff(np.vstack([box, box[:1]]), axis=0)
    long = sides[int(np.argmax(np.hypot(*sides.T)))]
    u = long / max(np.hypot(*long), 1e-9)
    v = np.array([-u[1], u[0]])
    pts = shapely.get_coordinates(holiday.polygon)
    a, b = pts @ u, pts @ v
    u0, u1 = float(a.min()) - RUN_IN, float(a.max()) + RUN_IN
    return [np.array([u0 * u + off * v, u1 * u + off * v]) for off in _centred_offsets(float(b.min()), float(b.max()),
                                                                                      spacing)]


def onto_safe(lines: list[np.ndarray], inner) -> list[np.ndarray]:
    """Each line sampled every SAMPLE metres with the samples off `inner` (the safe water a little further
    in) moved to its nearest point: a line laid along a holiday by the bank runs at the clearance instead,
    where its swath still reaches the bank, rather than being dropped."""
    boundary = shapely.boundary(inner)
    out = []
    for xy in lines:
        pts = shapely.get_coordinates(shapely.segmentize(shapely.LineString(xy), SAMPLE))
        off = ~shapely.contains_xy(inner, pts[:, 0], pts[:, 1])
        if off.any():
            near = shapely.line_interpolate_point(boundary, shapely.line_locate_point(boundary, shapely.points(pts[off])))
            pts[off] = shapely.get_coordinates(near)
        keep = np.r_[True, np.hypot(*np.diff(pts, axis=0).T) > 0.05]
        if keep.sum() >= 2:
            out.append(pts[keep])
    return out


def kept_on_water(lines: list[np.ndarray], safe) -> list[np.ndarray]:
    """The pieces of each line on the safe water, at least MIN_PIECE long, in order along it."""
    out = []
    for xy in lines:
        line = shapely.LineString(xy)
        inside = shapely.intersection(line, safe)
        pieces = [g for g in shapely.get_parts(shapely.line_merge(inside)) if g.geom_type == "LineString"
                  and g.length >= MIN_PIECE]
        pieces.sort(key=lambda g: shapely.line_locate_point(line, shapely.Point(g.coords[0])))
        for g in pieces:
            c = np.asarray(g.coords)
            ends = shapely.line_locate_point(line, shapely.points(c[[0, -1]]))
            out.append(c if ends[0] <= ends[1] else c[::-1])
    return out


def boustrophedon(lines: list[np.ndarray], here: np.ndarray) -> list[np.ndarray]:
    """The lines driven alternately, starting with the outer line whose end is nearest `here`."""
    if not lines:
        return []
    ends = [lines[0][0], lines[0][-1], lines[-1][0], lines[-1][-1]]
    first = int(np.argmin([np.hypot(*(np.asarray(e) - here)) for e in ends]))
    order = lines if first < 2 else lines[::-1]
    flip = first in (1, 3)
    out = []
    for k, xy in enumerate(order):
        out.append(xy[::-1] if (k % 2 == 0) == flip else xy)
    return out


def _drive_time(lines: list[np.ndarray], current, vehicle, epsg: int) -> float:
    from ..objectives.simulate import simulate

    legs = []
    for k, xy in enumerate(lines):
        if k:
            legs.append(Leg(TRANSIT, np.vstack([lines[k - 1][-1], xy[0]])))
        legs.append(Leg(SURVEY, xy))
    plan = Plan(method="infill", legs=tuple(legs), epsg=epsg, spacing=1.0, start=tuple(lines[0][0]))
    return float(simulate(plan, current, vehicle).total_time)


def holiday_lines(holiday: Holiday, channel, safe, angle: float, overlap_share: float, current, vehicle,
                  here: np.ndarray, inner=None) -> HolidayLines | None:
    """The quicker of the two layouts over the holiday, or None when no line is left on the safe water
    (`inner`: the safe water shrunk a little, where lines off it are moved)."""
    swath = float(swath_width(holiday.swath_depth, angle))
    spacing = swath * (1.0 - overlap_share)
    best = None
    for layout, lines in ((ALONG_RIVER, lines_along_river(holiday, channel, spacing)),
                          (ALONG_HOLIDAY, lines_along_holiday(holiday, spacing))):
        if inner is not None:
            lines = onto_safe(lines, inner)
        driven = boustrophedon(kept_on_water(lines, safe), here)
        if not driven:
            continue
        seconds = _drive_time(driven, current, vehicle, channel.river.epsg)
        if best is None or seconds < best.time_s:
            best = HolidayLines(holiday, tuple(driven), layout, spacing, swath, seconds)
    return best


# ---------------------------------------------------------------- the tour


def tour_order(holidays: list[Holiday], channel, start: np.ndarray) -> list[Holiday]:
    """Along the river from the start on the side that reaches less far, then on the other: on each side
    outward by the holidays right of the centreline and back by those left of it (fewer crossings)."""
    if not holidays:
        return []
    s, n = channel.to_sn(np.array([np.asarray(h.polygon.representative_point().coords[0]) for h in holidays]))
    s_here = float(channel.to_sn(np.atleast_2d(start))[0][0])
    up = sorted((k for k in range(len(holidays)) if s[k] < s_here), key=lambda k: s_here - s[k])
    down = sorted((k for k in range(len(holidays)) if s[k] >= s_here), key=lambda k: s[k] - s_here)
    reach_up = s_here - min((s[k] for k in up), default=s_here)
    reach_down = max((s[k] for k in down), default=s_here) - s_here
    order = []
    for side in ((up, down) if reach_up <= reach_down else (down, up)):
        order += [k for k in side if n[k] < 0] + [k for k in side if n[k] >= 0][::-1]
    return [holidays[k] for k in order]


def plan_infill(holidays: list[Holiday], channel, router, current, vehicle, landings, start, *, angle: float,
                overlap: float, min_depth: float, min_area: float, clearance: float) -> Infill:
    """The infill mission over `holidays` from `start` (metres) to the quickest of `landings`."""
    from .route import RouteBuilder
    from .sorties import quickest_transits

    skipped, usable = [], []
    for h in holidays:
        if h.area < min_area:
            skipped.append((h, f"too small: {h.area:.1f} m2 under --min-holiday-area {min_area:g} m2"))
        elif h.depth is None:
            raise RiverCoverError(f"holiday {h.name} has no depth: give --depth-raster TIF (or --depth D), or the "
                                  f"holidays rivercover qa wrote (they carry depth_m)")
        elif h.depth < min_depth:
            skipped.append((h, f"too shallow: {h.depth:.2f} m under --min-depth {min_depth:g} m"))
        else:
            usable.append(replace(h, shallow=max(h.swath_depth, min_depth)))  # the survey area is that deep
    safe = channel.water.buffer(-clearance, quad_segs=4) if clearance > 0 else channel.water
    inner = channel.water.buffer(-clearance - INNER_MARGIN, quad_segs=4)
    shapely.prepare(safe)
    shapely.prepare(inner)
    builder = RouteBuilder(router, np.asarray(start, float))
    planned = []
    for k, h in enumerate(tour_order(usable, channel, builder.position)):
        laid = holiday_lines(h, channel, safe, angle, overlap / 100.0, current, vehicle, builder.position, inner)
        if laid is None:
            skipped.append((h, f"no line keeps {clearance:g} m off the banks over it"))
            continue
        planned.append(laid)
        for xy in laid.lines:
            s, _ = channel.to_sn(xy[[0, -1]])
            direction = None if laid.layout == ALONG_HOLIDAY else ("down" if s[1] > s[0] else "up")
            builder.survey(xy, pass_id=len(planned) - 1, cluster=k, direction=direction)
    if not planned:
        why = "; ".join(f"{h.name} {reason}" for h, reason in skipped[:5])
        raise RiverCoverError(f"no holiday can be filled ({why}); lower --min-depth or --min-holiday-area")
    _, landing, _ = quickest_transits(builder.position[None], landings, router, current, vehicle, outbound=False)
    builder.goto(landings[int(landing[0])])
    spacing = min(p.spacing for p in planned)
    rule = (f"infill: multibeam {angle:g} deg, {overlap:g}% overlap over each holiday at its shallow depth; "
            f"lines {min(p.spacing for p in planned):.1f}-{max(p.spacing for p in planned):.1f} m apart")
    plan = Plan(method="infill", legs=tuple(builder.legs), epsg=channel.river.epsg, spacing=spacing,
                start=tuple(map(float, start)), closed=False,
                design=Design(clearance=clearance, max_deviation=min(1.0, spacing / 10.0), spacing_rule=rule),
                origin=Origin(resumed=True))
    return Infill(plan, tuple(planned), tuple(skipped), int(landing[0]))
