"""rivercover:plan: water + ends + spacing -> survey passes, mission waypoints and a mission file."""
from __future__ import annotations

import os

import numpy as np
from qgis.core import (
    QgsProcessing,
    QgsProcessingOutputBoolean,
    QgsProcessingOutputString,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPoint,
    QgsWkbTypes,
)

from ..qgis_io import DOUBLE, INT, STRING, feature, fields, point, polyline, utm_crs
from .base import RiverCoverAlgorithm

# The core's public order (rivercover_core.coverage.planners.METHODS); the enum's index is this position.
METHOD_NAMES = ("zcover", "tcover", "lcover", "mcover", "lmcover", "optimal")
METHOD_LABELS = {
    "zcover": "zcover: one zig-zag bank to bank (quick, not complete)",
    "tcover": "tcover: transversal lines across the channel",
    "lcover": "lcover: longitudinal passes per width cluster",
    "mcover": "mcover: meander-aware passes",
    "lmcover": "lmcover: M-cover inside width clusters",
    "optimal": "optimal: current-aware planner",
}
DEFAULT_METHOD = METHOD_NAMES.index("mcover")

MISSION_FILTERS = (
    "ArduPilot mission QGC WPL 110 (*.waypoints)",
    "QGroundControl plan (*.plan)",
    "GPX (*.gpx)",
    "KML (*.kml)",
    "RiverCover plan GeoJSON (*.geojson)",
    "Waypoint table CSV (*.csv)",
    "HYPACK planned lines (*.lnw)",
)
MISSION_EXTENSIONS = (".waypoints", ".plan", ".gpx", ".kml", ".geojson", ".csv", ".lnw")


def mission_extension_problem(path: str) -> str | None:
    ext = os.path.splitext(path or "")[1].lower()
    if ext in MISSION_EXTENSIONS:
        return None
    return (f"MISSION {path!r}: unknown format {ext or '(no extension)'!r}; give a file ending in "
            f"{', '.join(MISSION_EXTENSIONS)}")


def method_unavailable(name: str) -> str | None:
    from rivercover_core.coverage.planners import METHODS

    if name not in METHODS:
        return f"METHOD {name!r} is not a RiverCover method; choose one of {', '.join(METHODS)}"
    return None


def models(channel, speed: float, current_speed=None, turn_rate=None):
    """(current, vehicle) models for the simulator (and the current-aware planner). The current
    defaults to the core's geometric bend-flow model with its default mean speed."""
    from rivercover_core.model.currents import current_from_options
    from rivercover_core.model.vehicle import vehicle_from_options

    current_opts = {} if current_speed is None else {"current_speed": float(current_speed)}
    vehicle_opts = {"vehicle_speed": float(speed)}
    if turn_rate is not None:
        vehicle_opts["turn_rate"] = float(turn_rate)
    return current_from_options(channel, current_opts), vehicle_from_options(vehicle_opts)


def survey_time(plan, channel, speed: float, current=None, vehicle=None):
    """(seconds or None when the current makes a leg impossible, simulator summary or None, how it was found)."""
    if current is None or vehicle is None:
        return plan.length / speed, None, "estimated as path length / SPEED (no simulator in this build of the core)"
    from rivercover_core.objectives.simulate import summary

    sim = summary(plan, channel, current, vehicle)
    seconds = sim.get("time_s")
    model = (current.describe() or {}).get("model", type(current).__name__)
    return (None if seconds is None else float(seconds)), sim, f"simulated ({model} current, turns included)"


class PlanAlgorithm(RiverCoverAlgorithm):
    NAME = "plan"
    DISPLAY = "Plan a coverage survey"
    HELP = (
        "<p>Plans a complete-coverage survey of the river reach between <b>UPSTREAM</b> and <b>DOWNSTREAM</b> "
        "for an autonomous surface vehicle and writes the mission.</p>"
        "<p><b>WATER</b>: a water-mask raster (non-zero = water) or river polygons, any CRS. "
        "<b>UPSTREAM</b>, <b>DOWNSTREAM</b>, <b>START</b>: points in any CRS (on the command line "
        "'x,y [EPSG:4326]'); START is the launch point, by default the downstream end. "
        "<b>SPACING</b>: distance between passes, the sensor's footprint (m). <b>CLEARANCE</b>: passes "
        "keep this far off the banks (m). <b>METHOD</b>: 0 zcover, 1 tcover, 2 lcover, 3 mcover, 4 lmcover, "
        "5 optimal (when installed). <b>SPEED</b>: vehicle survey speed (m/s).</p>"
        "<p><b>MISSION</b>: the format follows the extension: .waypoints (ArduPilot, QGC WPL 110), .plan "
        "(QGroundControl), .gpx, .kml, .geojson (a saved plan that rivercover:exportmission reads), .csv, "
        ".lnw (HYPACK). A mission longer than <i>MAX_ITEMS</i> is split into MISSION_01, MISSION_02, ...</p>"
        "<p><b>PASSES</b>: the route's legs (survey or transit, direction up/down). <b>WAYPOINTS</b>: the "
        "mission's waypoints in order, thinned to <i>MAX_DEVIATION</i>. Results: PATH_LENGTH_M, "
        "SURVEY_TIME_S (the simulator's: the vehicle at SPEED through the water holding its track in the "
        "core's current model, <i>CURRENT_SPEED</i> its mean, plus the turns; path length / SPEED when the "
        "core has no simulator), FEASIBLE, COVERAGE (share of the reach's water inside the swath).</p>"
    )

    def define(self):
        self.add_water_parameters(with_ends=True)
        self.addParameter(QgsProcessingParameterPoint("START", "Launch point (default: the downstream end)",
                                                      optional=True))
        self.addParameter(QgsProcessingParameterNumber(
            "SPACING", "Line spacing, the sensor footprint (m)", QgsProcessingParameterNumber.Double, 20.0,
            minValue=0.01))
        self.addParameter(QgsProcessingParameterNumber(
            "CLEARANCE", "Clearance from the banks (m)", QgsProcessingParameterNumber.Double, 5.0, minValue=0.0))
        self.addParameter(QgsProcessingParameterEnum(
            "METHOD", "Coverage method", [METHOD_LABELS[m] for m in METHOD_NAMES], False, DEFAULT_METHOD))
        self.add_speed_parameters()
        self.addParameter(self.advanced(QgsProcessingParameterNumber(
            "CURRENT_SPEED", "Mean current speed for the simulator (m/s; default: the core's model)",
            QgsProcessingParameterNumber.Double, optional=True, minValue=0.0, maxValue=20.0)))
        self.addParameter(self.advanced(QgsProcessingParameterNumber(
            "TURN_RATE", "Vehicle turn rate for the simulator (deg/s; default: the core's)",
            QgsProcessingParameterNumber.Double, optional=True, minValue=0.1, maxValue=360.0)))
        self.addParameter(self.advanced(QgsProcessingParameterNumber(
            "MAX_DEVIATION", "Waypoint thinning: largest cross-track deviation (m)",
            QgsProcessingParameterNumber.Double, 1.0, minValue=0.01)))
        self.addParameter(self.advanced(QgsProcessingParameterNumber(
            "MAX_ITEMS", "Vehicle mission item limit (longer missions are split)", QgsProcessingParameterNumber.Integer,
            700, minValue=6)))
        self.addParameter(self.advanced(QgsProcessingParameterBoolean(
            "RTL", "End the mission with RETURN_TO_LAUNCH", False)))
        self.addParameter(QgsProcessingParameterFileDestination(
            "MISSION", "Mission file", ";;".join(MISSION_FILTERS), optional=True, createByDefault=True))
        self.add_layer_output("PASSES", "Survey passes", QgsProcessing.TypeVectorLine)
        self.add_layer_output("WAYPOINTS", "Mission waypoints", QgsProcessing.TypeVectorPoint)
        self.add_number_outputs(("PATH_LENGTH_M", "Path length (m)"),
                                ("SURVEY_LENGTH_M", "Survey length (m)"),
                                ("SURVEY_TIME_S", "Survey time (s)"))
        self.addOutput(QgsProcessingOutputBoolean("FEASIBLE", "Every leg can be driven against the current"))
        self.add_number_outputs(("COVERAGE", "Coverage of the reach's water (0..1)"),
                                ("PASS_COUNT", "Survey passes"),
                                ("WAYPOINT_COUNT", "Mission waypoints"))
        self.addOutput(QgsProcessingOutputString("MISSION_FILES", "Files written (';'-separated)"))
        self.addOutput(QgsProcessingOutputString("METHOD_NAME", "Method"))

    # ------------------------------------------------------------ checks

    def method_name(self, parameters, context) -> str:
        return METHOD_NAMES[self.parameterAsEnum(parameters, "METHOD", context)]

    def check(self, parameters, context):
        message = self.check_ends(parameters, context)
        if message:
            return message
        self.water_values(parameters, context)
        message = method_unavailable(self.method_name(parameters, context))
        if message:
            return message
        if parameters.get("MISSION") not in (None, ""):
            mission = self.parameterAsFileOutput(parameters, "MISSION", context)
            if mission:
                return mission_extension_problem(mission)
        return None

    # ------------------------------------------------------------ running

    def perform(self, parameters, context, feedback):
        from rivercover_core.mission import route_from_plan, write_output
        from rivercover_core.coverage.passes import reach_coverage
        from rivercover_core.coverage.planners import make_plan

        method = self.method_name(parameters, context)
        spacing = self.parameterAsDouble(parameters, "SPACING", context)
        clearance = self.parameterAsDouble(parameters, "CLEARANCE", context)
        speed = self.parameterAsDouble(parameters, "SPEED", context)
        transit = self.transit_speed(parameters, context)
        max_dev = self.parameterAsDouble(parameters, "MAX_DEVIATION", context)
        max_items = self.parameterAsInt(parameters, "MAX_ITEMS", context)
        rtl = self.parameterAsBool(parameters, "RTL", context)
        mission = self.parameterAsFileOutput(parameters, "MISSION", context) if parameters.get("MISSION") else ""
        if mission and mission_extension_problem(mission):
            from rivercover_core.errors import RiverCoverError

            raise RiverCoverError(mission_extension_problem(mission))
        start = self.lonlat(parameters, "START", context)
        optional = {key: (self.parameterAsDouble(parameters, key, context)
                          if parameters.get(key) not in (None, "") else None) for key in ("CURRENT_SPEED", "TURN_RATE")}

        progress = self.progress(feedback)
        with self.cancellable(feedback):
            river = self.river(parameters, context, feedback, progress.part(0.0, 0.1))
            channel = self.channel(parameters, context, feedback, river, progress.part(0.1, 0.4))
            current, vehicle = models(channel, speed, optional["CURRENT_SPEED"], optional["TURN_RATE"])
            extra = {} if current is None else {"current": current, "vehicle": vehicle}
            plan = make_plan(channel, method, spacing, start_lonlat=start, clearance=clearance,
                             max_deviation=max_dev, progress=progress.part(0.4, 0.8), **extra)
            progress(0.8, "coverage, simulated time and waypoints")
            coverage = reach_coverage(plan.path, channel.water, spacing)
            max_dev = plan.info["max_deviation_m"]  # the planner caps it at a tenth of the spacing
            route = route_from_plan(plan, max_dev)
            seconds, sim, how = survey_time(plan, channel, speed, current, vehicle)
        for note in list(plan.info.get("warnings", [])) + list((sim or {}).get("warnings", [])):
            feedback.reportError(f"warning: {note}", False)

        # Nothing is written before here: a cancel above leaves no file and no layer behind.
        progress(0.9, "writing the mission")
        written = []
        if mission:
            written = write_output(plan, mission, speed=speed, max_items=max_items, max_deviation=max_dev, rtl=rtl,
                                   transit_speed=transit, log=feedback.pushInfo)
            for path in written:
                feedback.pushInfo(f"wrote {path}")

        crs = utm_crs(plan.epsg)
        # a mission split to fit the vehicle is MISSION_01, MISSION_02, ...: MISSION names the first
        results = {"MISSION": (written[0] if written else mission) or None, "MISSION_FILES": ";".join(written),
                   "METHOD_NAME": method}
        spec = fields(("seq", INT), ("kind", STRING), ("pass_id", INT), ("cluster", INT), ("direction", STRING),
                      ("bend", STRING), ("length_m", DOUBLE))
        sink, results["PASSES"] = self.sink(parameters, "PASSES", context, spec, QgsWkbTypes.LineString, crs,
                                            "passes", f"Passes ({method})")
        self.add_features(sink, [
            feature(spec, polyline(leg.coords), [i, leg.kind, leg.pass_id, leg.cluster, leg.direction, leg.bend,
                                                 round(leg.length, 3)])
            for i, leg in enumerate(plan.legs) if len(leg.coords) >= 2])

        spec = fields(("seq", INT), ("leg", INT), ("kind", STRING), ("pass_id", INT), ("direction", STRING),
                      ("lon", DOUBLE), ("lat", DOUBLE))
        sink, results["WAYPOINTS"] = self.sink(parameters, "WAYPOINTS", context, spec, QgsWkbTypes.Point, crs,
                                               "waypoints", f"Waypoints ({method})")
        lonlat = plan.to_lonlat(route.xy) if len(route.xy) else np.empty((0, 2))
        legs = plan.legs
        self.add_features(sink, [
            feature(spec, point(xy), [j + 1, int(k), legs[k].kind, legs[k].pass_id, legs[k].direction,
                                      round(float(ll[0]), 9), round(float(ll[1]), 9)])
            for j, (xy, k, ll) in enumerate(zip(route.xy, route.leg, lonlat))])

        when = ("infeasible: the current beats the vehicle on some legs" if seconds is None
                else f"{seconds / 60:.1f} min")
        feedback.pushInfo(f"{method}: path {plan.length:,.0f} m ({plan.survey_length:,.0f} m surveying), "
                          f"{plan.pass_count} passes in {len(plan.passes)} survey legs, {len(route.xy)} waypoints, "
                          f"coverage {coverage:.1%}; "
                          f"survey time {when}, {how}")
        results.update({
            "PATH_LENGTH_M": float(plan.length), "SURVEY_LENGTH_M": float(plan.survey_length),
            "SURVEY_TIME_S": seconds, "FEASIBLE": bool(sim["feasible"]) if sim else True,
            "COVERAGE": float(coverage), "PASS_COUNT": plan.pass_count, "WAYPOINT_COUNT": len(route.xy),
        })
        feedback.setProgress(100)
        return results
