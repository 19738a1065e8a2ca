"""A Plan is data: ordered legs (survey or transit) in the reach's metric CRS, with their labels.

Every planner returns one; the simulator, the mission writers and the QGIS layers read it. Saved
plans are GeoJSON (WGS84) and load back to the same Plan.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, replace

import numpy as np
import shapely
import shapely.geometry

from ..errors import RiverCoverError
from ..fileio import read_json
from ..geo import crs
from ..geo.window import ReachPoints
from ..model.segments import Span

SURVEY, TRANSIT, TIE = "survey", "transit", "tie"  # a tie is a survey line across the channel (ties.py)
SHALLOW = "shallow"  # a polygon feature of a saved plan: water too shallow to plan
UP, DOWN = "up", "down"


@dataclass(frozen=True)
class Leg:
    """One piece of the route: a polyline (N, 2) in metres, driven from first to last vertex."""

    kind: str  # "survey" | "transit" | "tie"
    coords: np.ndarray
    pass_id: int | None = None  # survey pass number, unique within the plan
    cluster: int | None = None  # width cluster (or segment) it belongs to
    direction: str | None = None  # "up" (against the flow) | "down" | None (across)
    bend: str | None = None  # "inner" | "outer" | "crossing" | None
    tie: int | None = None  # tie line number, 1 the most upstream (ties.py); its own series, not a pass_id

    @property
    def length(self) -> float:
        d = np.diff(np.asarray(self.coords, dtype=float), axis=0)
        return float(np.hypot(d[:, 0], d[:, 1]).sum())

    @property
    def line(self) -> shapely.LineString:
        return shapely.LineString(self.coords)

    def attributes(self) -> dict:
        return {"kind": self.kind, "pass_id": self.pass_id, "tie": self.tie, "cluster": self.cluster,
                "direction": self.direction, "bend": self.bend}


@dataclass(frozen=True)
class Design:
    """How the survey was laid out: what every plan of a planner has."""

    clearance: float = 5.0  # metres from the banks to the lanes
    max_deviation: float = 1.0  # metres a thinned waypoint line may leave the planned one
    spacing_rule: str | None = None  # what set the line spacing: "given: --spacing 28 m", an IHO rule, a sensor
    bank_strips_m2: float = 0.0  # water along the banks left unsurveyed by the clearance
    bank_strips_share: float = 0.0
    shallow_m2: float = 0.0  # water shallower than min_depth_m, not planned
    shallow_share: float = 0.0
    min_depth_m: float | None = None
    swath_angle_deg: float | None = None  # with a depth layout: its swath model (objectives.swath.plan_coverage)
    depth_raster: str | None = None  # and the depth raster it reads the local depth from
    tie_interval_m: float | None = None  # tie (cross) lines every this many metres along the centreline
    tie_stations_m: tuple[float, ...] = ()

    def facts(self) -> dict:
        """The design as the summary and the saved plan state it: zero areas and unset options left out."""
        out = {"clearance_m": self.clearance, "max_deviation_m": self.max_deviation, "spacing_rule": self.spacing_rule}
        if self.bank_strips_m2 > 0:
            out.update(bank_strips_m2=self.bank_strips_m2, bank_strips_share=self.bank_strips_share)
        if self.min_depth_m is not None:
            out.update(shallow_m2=self.shallow_m2, shallow_share=self.shallow_share, min_depth_m=self.min_depth_m)
        if self.depth_raster is not None:
            out.update(swath_angle_deg=self.swath_angle_deg, depth_raster=self.depth_raster)
        if self.tie_interval_m is not None:
            out.update(tie_interval_m=self.tie_interval_m, tie_stations_m=list(self.tie_stations_m))
        return out


@dataclass(frozen=True)
class Spans:
    """L-, LM- and M-cover's record: the width clusters and the meander segments they planned."""

    clusters: tuple[Span, ...] = ()
    segments: tuple[Span, ...] = ()


@dataclass(frozen=True)
class Sweep:
    """Z- and T-cover's record: lines across the river."""

    lines: int  # lines across the water
    angle_deg: float | None = None  # Z-cover: the zig-zag's angle to the banks
    return_direction: str | None = None  # Z-cover: how it comes home


@dataclass(frozen=True)
class Search:
    """The optimal planner's record: its pieces, the optimum it found and how its search went."""

    optimum_s: float  # the tour's survey time under the planning current, seconds
    pieces: tuple[Span, ...] = ()  # the reach's pieces with the passes the tour gave them
    through_below: tuple[int | None, ...] = ()  # per piece: the passes that run on into the piece below
    search: dict = field(default_factory=dict)  # states, beam, narrowed, lower_bound_s, bound_gap
    current: dict = field(default_factory=dict)  # the current model it planned against (describe())
    vehicle: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Origin:
    """Where a plan that no planner laid came from: a mission file, a resumed run, a sortie of a split."""

    source: str | None = None  # the mission file read back as a plan
    waypoints: int | None = None
    resumed: bool = False  # the rest of an interrupted run
    min_seen: float | None = None
    sortie: int | None = None  # a sortie of a split plan, from landing to landing
    start_landing: int | None = None
    end_landing: int | None = None
    part: int | None = None  # a mission part (OUT_02, ...) of a plan split to fit the vehicle


Details = Spans | Sweep | Search | None
DETAIL_TYPES = {"spans": Spans, "sweep": Sweep, "search": Search}


@dataclass(frozen=True)
class Plan:
    """An ordered route from the launch point, in the metric CRS `epsg`."""

    method: str
    legs: tuple[Leg, ...]
    epsg: int
    spacing: float
    start: tuple[float, float]  # launch point, metres
    closed: bool = False  # the method promises to end at the launch point
    design: Design = Design()
    warnings: tuple[str, ...] = ()  # what the user is told about this plan
    details: Details = None  # the method's own record
    origin: Origin | None = None
    shallow: object = None  # water too shallow to plan (shapely polygons, metres), or None
    # the options it was planned and written with (water, ends, landings, fence, mission, current, vehicle):
    # what resume, report and simulate reuse when given the saved plan or the mission that flew
    settings: dict = field(default_factory=dict, compare=False)

    @property
    def length(self) -> float:
        return float(sum(leg.length for leg in self.legs))

    @property
    def survey_length(self) -> float:
        return float(sum(leg.length for leg in self.legs if leg.kind == SURVEY))

    @property
    def passes(self) -> list[Leg]:
        """The survey legs (lines), in driving order; a pass driven in pieces is several of them."""
        return [leg for leg in self.legs if leg.kind == SURVEY]

    @property
    def pass_count(self) -> int:
        """Survey passes: distinct pass numbers (a survey leg without one counts alone).

        What the JSON summaries and the messages both count; len(plan.passes) counts the survey legs."""
        numbered = {leg.pass_id for leg in self.passes if leg.pass_id is not None}
        return len(numbered) + sum(1 for leg in self.passes if leg.pass_id is None)

    @property
    def ties(self) -> list[Leg]:
        return [leg for leg in self.legs if leg.kind == TIE]

    @property
    def path(self) -> np.ndarray:
        """The whole route as one polyline (M, 2), repeated joints removed."""
        pts = np.concatenate([np.asarray(leg.coords, float) for leg in self.legs]) if self.legs else np.empty((0, 2))
        if len(pts) < 2:
            return pts
        keep = np.r_[True, np.any(np.diff(pts, axis=0) != 0, axis=1)]
        return pts[keep]

    @property
    def end(self) -> tuple[float, float]:
        return tuple(np.asarray(self.legs[-1].coords, float)[-1]) if self.legs else self.start

    def to_lonlat(self, xy) -> np.ndarray:
        return crs.to_lonlat(xy, self.epsg)

    def reach_points(self) -> ReachPoints:
        """Where the plan lies, so that only that part of a large water raster is read for it: the ends
        of its first and last survey lines (on the water) and the corners of its path's bounding box."""
        lines = self.passes or list(self.legs)
        path = self.path
        (x0, y0), (x1, y1) = path.min(axis=0), path.max(axis=0)
        ends = self.to_lonlat(np.array([lines[0].coords[0], lines[-1].coords[-1]], float))
        corners = self.to_lonlat(np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]))
        return ReachPoints(ends=tuple(map(tuple, ends)), others=tuple(map(tuple, corners)))


# ---------------------------------------------------------------- saved plans (GeoJSON, WGS84)

PLAN_FORMAT = "rivercover-plan"


def plan_to_geojson(plan: Plan) -> dict:
    features = []
    for i, leg in enumerate(plan.legs):
        ll = plan.to_lonlat(leg.coords)
        features.append({
            "type": "Feature",
            "properties": {"seq": i, **leg.attributes(), "length_m": round(leg.length, 3)},
            "geometry": {"type": "LineString", "coordinates": np.round(ll, 9).tolist()},
        })
    if plan.shallow is not None and not plan.shallow.is_empty:
        features.append(shallow_feature(plan))
    start_ll = plan.to_lonlat(np.asarray(plan.start))
    return {
        "type": "FeatureCollection",
        "name": f"rivercover {plan.method} plan",
        "rivercover": {
            "format": PLAN_FORMAT, "version": 1, "method": plan.method, "epsg": plan.epsg,
            "spacing_m": plan.spacing, "spacing_rule": plan.design.spacing_rule, "closed": plan.closed,
            "start": [round(float(v), 9) for v in start_ll],
            "length_m": round(plan.length, 3), **records_to_json(plan),
            **({"settings": _jsonable(plan.settings)} if plan.settings else {}),
        },
        "features": features,
    }


def plan_from_geojson(doc: dict, source: str = "plan") -> Plan:
    meta = doc.get("rivercover") if isinstance(doc, dict) else None
    if not meta or meta.get("format") != PLAN_FORMAT:
        raise RiverCoverError(f"{source} is not a RiverCover plan; make one with 'rivercover plan ... -o plan.geojson'")
    epsg = int(meta["epsg"])

    def xy(coords):
        return crs.to_metric(coords, epsg)

    legs = []
    leg_features = [f for f in doc["features"] if f.get("properties", {}).get("kind") in (SURVEY, TRANSIT, TIE)]
    for f in sorted(leg_features, key=lambda f: f["properties"]["seq"]):
        p = f["properties"]
        numbers = {"pass_id": p.get("pass_id"), "tie": p.get("tie")}
        if p["kind"] == TIE and "tie" not in p:  # plans saved before ties had numbers of their own
            numbers = {"pass_id": None, "tie": p.get("pass_id")}
        legs.append(Leg(kind=p["kind"], coords=xy(f["geometry"]["coordinates"]), cluster=p.get("cluster"),
                        direction=p.get("direction"), bend=p.get("bend"), **numbers))
    shallow = [shapely.transform(shapely.geometry.shape(f["geometry"]), xy) for f in doc["features"]
               if f.get("properties", {}).get("kind") == SHALLOW]
    return Plan(method=meta["method"], legs=tuple(legs), epsg=epsg, spacing=float(meta["spacing_m"]),
                start=tuple(xy(meta["start"])), closed=bool(meta.get("closed")),
                shallow=shapely.union_all(shallow) if shallow else None, settings=dict(meta.get("settings") or {}),
                **records_from_json(meta))


def shallow_feature(plan: Plan) -> dict:
    """The water too shallow to plan, as a (Multi)Polygon feature of kind "shallow" (WGS84)."""
    geom = shapely.transform(plan.shallow, plan.to_lonlat)
    return {"type": "Feature", "properties": {"kind": SHALLOW, "area_m2": round(float(plan.shallow.area), 1)},
            "geometry": json.loads(shapely.to_geojson(shapely.set_precision(geom, 1e-9)))}


def plan_in_crs(plan: Plan, epsg: int) -> Plan:
    """The plan with its coordinates in another metric CRS (a river loaded in a different UTM zone)."""
    if plan.epsg == epsg:
        return plan
    legs = tuple(replace(leg, coords=crs.points(plan.epsg, epsg, leg.coords)) for leg in plan.legs)
    shallow = None if plan.shallow is None else shapely.transform(plan.shallow, lambda xy: crs.points(plan.epsg, epsg, xy))
    return replace(plan, legs=legs, epsg=epsg, start=tuple(crs.points(plan.epsg, epsg, plan.start)),
                   shallow=shallow)


def records_to_json(plan: Plan) -> dict:
    """The plan's typed records as the saved plan's JSON members (read back by records_from_json)."""
    out = {"design": _jsonable(plan.design.facts()), "warnings": list(plan.warnings)}
    if plan.details is not None:
        kind = next(k for k, t in DETAIL_TYPES.items() if isinstance(plan.details, t))
        out["details"] = {"kind": kind, **_jsonable(plan.details)}
    if plan.origin is not None:
        out["origin"] = _jsonable(plan.origin)
    return out


FACT_FIELDS = {"clearance_m": "clearance", "max_deviation_m": "max_deviation"}  # Design.facts() names them with units


def records_from_json(meta: dict) -> dict:
    """Plan fields from a saved plan's members; plans saved before the typed records kept them in "info"."""
    info = meta.get("info") or {}
    facts = meta.get("design") or info
    design = {FACT_FIELDS.get(k, k): v for k, v in facts.items() if FACT_FIELDS.get(k, k) in Design.__dataclass_fields__}
    design["tie_stations_m"] = tuple(design.get("tie_stations_m", ()))
    details = meta.get("details")
    return {"design": Design(**design), "warnings": tuple(meta.get("warnings", info.get("warnings", ()))),
            "details": details_from_json(details) if details else None,
            "origin": Origin(**meta["origin"]) if meta.get("origin") else None}


def details_from_json(doc: dict) -> Details:
    fields = {k: v for k, v in doc.items() if k != "kind"}
    for name in ("clusters", "segments", "pieces"):
        if name in fields:
            fields[name] = tuple(Span(**span) for span in fields[name])
    return DETAIL_TYPES[doc["kind"]](**fields)


def read_plan(path: str) -> Plan:
    doc = read_json(path, "plan", "give a plan written by rivercover")
    return plan_from_geojson(doc, source=repr(path))


def _jsonable(obj):
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist())
    if isinstance(obj, (np.floating,)):
        return float(obj)
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if hasattr(obj, "__dataclass_fields__"):
        return _jsonable(asdict(obj))
    return obj
