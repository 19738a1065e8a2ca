"""rivercover:plan: water + ends + spacing -> survey passes, mission waypoints and a mission file.

Its parameters are the core's `plan` options (rivercover_core.options.PLAN), the same names, defaults and
ranges as `rivercover plan`; it runs the same pipeline (rivercover_core.pipeline)."""
from __future__ import annotations

import json
import os

import numpy as np
from qgis.core import QgsProcessing, QgsProcessingOutputBoolean, QgsProcessingOutputString, QgsWkbTypes

from ..parameters import add_parameters, values_of
from ..qgis_io import DOUBLE, INT, STRING, feature, fields, point, polyline, qgs_geometry, utm_crs
from .base import RiverCoverAlgorithm


def plan_options():
    from rivercover_core.options import PLAN, with_changes

    # without MISSION the plan is written beside the water file (default_mission_path): never a temporary file
    return with_changes(PLAN, output={"required": False})


def default_mission_path(water_source: str, method: str) -> str:
    """`<water folder>/<water name>_<method>.waypoints` (home folder/RiverCover when that is not writable),
    numbered so that no earlier mission is overwritten."""
    folder = os.path.dirname(os.path.abspath(water_source)) if water_source and os.path.exists(water_source) else ""
    if not folder or not os.access(folder, os.W_OK):
        folder = os.path.join(os.path.expanduser("~"), "RiverCover")
        os.makedirs(folder, exist_ok=True)
    stem = os.path.splitext(os.path.basename(water_source or "river"))[0] or "river"
    path, k = os.path.join(folder, f"{stem}_{method}.waypoints"), 1
    while os.path.exists(path) or os.path.exists(path.replace(".waypoints", "_01.waypoints")):
        k += 1
        path = os.path.join(folder, f"{stem}_{method}_{k}.waypoints")
    return path


class PlanAlgorithm(RiverCoverAlgorithm):
    NAME = "plan"
    DISPLAY = "Plan a coverage survey"
    INTRO = (
        "<p>Plans a complete-coverage survey of the river reach between <b>UPSTREAM</b> and <b>DOWNSTREAM</b> "
        "for an autonomous surface vehicle and writes the mission: the same as <code>rivercover plan</code>, "
        "every option under the same name in capitals.</p>"
        "<p><b>MISSION</b>: the format follows the extension (.waypoints ArduPilot QGC WPL 110, .plan "
        "QGroundControl, .gpx, .kml, .geojson saved plan, .csv, .lnw HYPACK). Not given: "
        "<i>water name</i>_<i>method</i>.waypoints beside the water file. A mission longer than MAX_ITEMS is "
        "split into MISSION_01, MISSION_02, ...; with ENDURANCE (minutes) the tour is cut into sorties from the launch and the LANDINGS points ('lon,lat; lon,lat'), MISSION_s01, MISSION_s02, ... with their fences. <b>PASSES</b>: the route's legs. "
        "<b>TIES</b>: the tie (cross) lines of TIE_SPACING or TIE_RATIO, named TIE_001, ... as in the line files. "
        "<b>WAYPOINTS</b>: the "
        "mission's waypoints, numbered as the mission's items (<i>mission</i> is the part of a split "
        "mission). SURVEY_TIME_S is the simulator's: the vehicle at SPEED through the water in the current "
        "model, turns included.</p>"
    )

    def define(self):
        add_parameters(self, plan_options())
        self.add_layer_output("PASSES", "Survey passes", QgsProcessing.TypeVectorLine)
        self.add_layer_output("WAYPOINTS", "Mission waypoints", QgsProcessing.TypeVectorPoint)
        self.add_layer_output("TIES", "Tie lines (TIE_SPACING or TIE_RATIO)", QgsProcessing.TypeVectorLine,
                              by_default=False)
        self.add_layer_output("SHALLOW", "Water too shallow to plan (with DEPTH_RASTER and MIN_DEPTH)",
                              QgsProcessing.TypeVectorPolygon)
        self.add_layer_output("REACH_WATER", "Water of the reach", QgsProcessing.TypeVectorPolygon, by_default=False)
        self.add_layer_output("CENTRELINE", "Centreline of the reach", QgsProcessing.TypeVectorLine, by_default=False)
        self.add_layer_output("REACH_ENDS", "Reach ends and launch point", QgsProcessing.TypeVectorPoint,
                              by_default=False)
        self.add_number_outputs(("PATH_LENGTH_M", "Path length (m)"), ("SURVEY_LENGTH_M", "Survey length (m)"),
                                ("SURVEY_TIME_S", "Survey time (s)"))
        self.addOutput(QgsProcessingOutputBoolean("FEASIBLE", "Every leg can be driven against the current"))
        self.add_number_outputs(("COVERAGE", "Coverage of the reach's water (0..1)"),
                                ("PASS_COUNT", "Survey legs"), ("WAYPOINT_COUNT", "Mission waypoints"))
        self.addOutput(QgsProcessingOutputString("MISSION_FILES", "Files written (';'-separated: each mission, "
                                                                    "then its .fence and .rally)"))
        self.addOutput(QgsProcessingOutputString("METHOD_NAME", "Method"))
        self.addOutput(QgsProcessingOutputString("SORTIES", "Sorties with ENDURANCE (JSON, as the CLI's summary)"))
        self.add_number_outputs(("SORTIE_COUNT", "Sorties"), ("SORTIES_TIME_S", "Time of all sorties (s)"))

    def help_options(self):
        return plan_options()

    def check(self, parameters, context):
        from rivercover_core.errors import RiverCoverError
        from rivercover_core.pipeline import check_extension

        message = self.check_ends(parameters, context)
        if message:
            return message
        try:
            values = values_of(self, plan_options(), parameters, context)
            if values.output:
                check_extension(values.output, self.parameterOption("output"))
        except RiverCoverError as exc:
            return str(exc).replace("-o ", "MISSION ", 1)
        return None

    def parameterOption(self, name):  # noqa: N802
        from rivercover_core.options import by_name

        return by_name(plan_options())[name]

    # ------------------------------------------------------------ running

    def perform(self, parameters, context, feedback):
        from rivercover_core import pipeline
        from rivercover_core.mission import route_from_plan

        values = values_of(self, plan_options(), parameters, context)
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            river = self.river(parameters, context, feedback, progress.part(0.0, 0.1))
            channel = pipeline.reach_channel(river, values, progress=progress.part(0.1, 0.4))
            feedback.pushInfo(f"channel: {channel.length:,.0f} m long, median width {channel.median_width:.1f} m")
            plan, current, vehicle = pipeline.plan_survey(channel, values, progress=progress.part(0.4, 0.8))
            progress(0.8, "simulated time, coverage and waypoints")
            summary = pipeline.plan_summary(plan, channel, current, vehicle, pipeline.swath_model(channel, values))
            route = route_from_plan(plan, plan.design.max_deviation)
            split = None
            if values.endurance is not None:
                progress(0.85, "cutting the tour into sorties")
                split = pipeline.split_sorties(plan, channel, current, vehicle, values,
                                               pipeline.landings_of(channel, values))
        for note in list(plan.warnings) + list(summary.get("warnings", [])):
            feedback.reportError(f"warning: {note}", False)

        # Nothing is written before here: a cancel above leaves no file and no layer behind.
        progress(0.9, "writing the mission")
        values.output = values.output or default_mission_path(self.water_layer(parameters, context).source(),
                                                              values.method)
        sorties = {"SORTIES": "", "SORTIE_COUNT": 0, "SORTIES_TIME_S": None}
        parts = None
        if split is None:
            files = pipeline.write_plan_files(plan, values, log=feedback.pushInfo, water=channel.river.water)
            written, parts = files.paths, files.parts or None
        else:
            outputs = pipeline.write_sorties_of(split, plan, values, water=river.water, log=feedback.pushInfo)
            written = [p for out in outputs for p in out.paths]
            for line in pipeline.carry_lines(split, channel):
                feedback.pushInfo(line)
            sorties = {"SORTIES": json.dumps(pipeline.sortie_summary(split, outputs, channel)),
                       "SORTIE_COUNT": len(split.sorties), "SORTIES_TIME_S": split.total_time_s}
        for path in written:
            feedback.pushInfo(f"wrote {path}")
        results = {"MISSION": written[0], "MISSION_FILES": ";".join(written), "METHOD_NAME": plan.method,
                   **sorties}
        crs = utm_crs(plan.epsg)
        results["PASSES"] = self.write_passes(parameters, context, plan, crs)
        results["WAYPOINTS"] = self.write_waypoints(parameters, context, plan, route, values, crs, parts)
        results["TIES"] = self.write_ties(parameters, context, plan, route, channel, crs)
        results.update(self.write_reach(parameters, context, channel, plan, crs))
        results["SHALLOW"] = self.write_shallow(parameters, context, plan, crs)
        seconds = summary.get("time_s")
        self.finished_message = (f"RiverCover {plan.method}: survey time {pipeline.duration_text(seconds)}, "
                                 f"path {plan.length / 1000:.2f} km, coverage {summary['coverage']:.1%}; "
                                 f"mission {written[0]}")
        feedback.pushInfo(self.finished_message)
        results.update({
            "PATH_LENGTH_M": float(plan.length), "SURVEY_LENGTH_M": float(plan.survey_length),
            "SURVEY_TIME_S": None if seconds is None else float(seconds), "FEASIBLE": bool(summary["feasible"]),
            "COVERAGE": float(summary["coverage"]), "PASS_COUNT": len(plan.passes), "WAYPOINT_COUNT": len(route.xy),
        })
        feedback.setProgress(100)
        return results

    def write_passes(self, parameters, context, plan, crs):
        from rivercover_core.mission.names import leg_names

        spec = fields(("seq", INT), ("name", STRING), ("kind", STRING), ("pass_id", INT), ("tie", INT),
                      ("cluster", INT), ("direction", STRING), ("bend", STRING), ("length_m", DOUBLE))
        sink, dest = self.sink(parameters, "PASSES", context, spec, QgsWkbTypes.LineString, crs, "passes",
                               f"Passes ({plan.method})")
        self.add_features(sink, [
            feature(spec, polyline(leg.coords), [i, name, leg.kind, leg.pass_id, leg.tie, leg.cluster, leg.direction,
                                                 leg.bend, round(leg.length, 3)])
            for i, (leg, name) in enumerate(zip(plan.legs, leg_names(plan.legs))) if len(leg.coords) >= 2])
        return dest

    def write_ties(self, parameters, context, plan, route, channel, crs):
        """The tie lines as the vehicle gets them, named as in the line files (TIE_001, ...)."""
        from rivercover_core.mission.names import leg_names

        spec = fields(("name", STRING), ("tie", INT), ("s_m", DOUBLE), ("length_m", DOUBLE))
        sink, dest = self.sink(parameters, "TIES", context, spec, QgsWkbTypes.LineString, crs, "ties", "Tie lines")
        names = leg_names(plan.legs)
        ties = sorted((i for i, leg in enumerate(plan.legs) if leg.kind == "tie"), key=lambda i: names[i])
        self.add_features(sink, [
            feature(spec, polyline(route.legs_xy[i]), [names[i], plan.legs[i].tie, round(float(np.mean(
                channel.to_sn(np.asarray(plan.legs[i].coords))[0])), 1), round(plan.legs[i].length, 3)])
            for i in ties])
        return dest

    def write_waypoints(self, parameters, context, plan, route, values, crs, parts=None):
        from rivercover_core.mission.output import ExportSettings, waypoint_items

        spec = fields(("mission", INT), ("item", INT), ("leg", INT), ("kind", STRING), ("pass_id", INT),
                      ("direction", STRING), ("lon", DOUBLE), ("lat", DOUBLE))
        sink, dest = self.sink(parameters, "WAYPOINTS", context, spec, QgsWkbTypes.Point, crs, "waypoints",
                               f"Waypoints ({plan.method})")
        settings = ExportSettings(speed=values.speed, max_items=values.max_items, rtl=values.rtl,
                                  transit_speed=values.transit_speed, max_deviation=plan.design.max_deviation)
        part, item = waypoint_items(plan, route, settings, parts)  # numbered as the missions written
        lonlat = plan.to_lonlat(route.xy) if len(route.xy) else np.empty((0, 2))
        legs = plan.legs
        self.add_features(sink, [
            feature(spec, point(xy), [int(m), int(n), int(k), legs[k].kind, legs[k].pass_id, legs[k].direction,
                                      round(float(ll[0]), 9), round(float(ll[1]), 9)])
            for xy, k, ll, m, n in zip(route.xy, route.leg, lonlat, part, item)])
        return dest

    def write_reach(self, parameters, context, channel, plan, crs) -> dict:
        import shapely

        from rivercover_core.geo.river import polygons_of

        out = {}
        spec = fields(("area_m2", DOUBLE), ("islands", INT))
        sink, out["REACH_WATER"] = self.sink(parameters, "REACH_WATER", context, spec, QgsWkbTypes.MultiPolygon,
                                             crs, "water", "Water of the reach")
        parts = polygons_of(channel.water)
        self.add_features(sink, [feature(spec, qgs_geometry(shapely.MultiPolygon(parts)),
                                         [round(channel.water.area, 1), sum(len(p.interiors) for p in parts)])])
        spec = fields(("length_m", DOUBLE), ("median_width_m", DOUBLE))
        sink, out["CENTRELINE"] = self.sink(parameters, "CENTRELINE", context, spec, QgsWkbTypes.LineString, crs,
                                            "centreline", "Centreline")
        self.add_features(sink, [feature(spec, polyline(channel.xy),
                                         [round(channel.length, 1), round(channel.median_width, 1)])])
        spec = fields(("role", STRING),)
        sink, out["REACH_ENDS"] = self.sink(parameters, "REACH_ENDS", context, spec, QgsWkbTypes.Point, crs,
                                            "ends", "Reach ends")
        ends = (("upstream", channel.upstream), ("downstream", channel.downstream), ("launch", plan.start))
        self.add_features(sink, [feature(spec, point(xy), [role]) for role, xy in ends])
        return out

    def write_shallow(self, parameters, context, plan, crs):
        """The water the depth raster says is shallower than MIN_DEPTH (none without a depth layout)."""
        import shapely

        from rivercover_core.geo.river import polygons_of

        spec = fields(("area_m2", DOUBLE), ("min_depth_m", DOUBLE))
        sink, dest = self.sink(parameters, "SHALLOW", context, spec, QgsWkbTypes.MultiPolygon, crs, "shallow",
                               "Too shallow to plan")
        parts = polygons_of(plan.shallow) if plan.shallow is not None else []
        self.add_features(sink, [feature(spec, qgs_geometry(shapely.MultiPolygon(parts)),
                                         [round(plan.shallow.area, 1), plan.design.min_depth_m])] if parts else [])
        return dest

    def postProcessAlgorithm(self, context, feedback):  # noqa: N802
        """In the desktop, the survey's numbers and the mission file in the message bar (main thread)."""
        message = getattr(self, "finished_message", None)
        try:
            from qgis.utils import iface
        except ImportError:
            iface = None
        if message and iface is not None:
            from qgis.core import Qgis

            iface.messageBar().pushMessage("RiverCover", message.replace("RiverCover ", "", 1), Qgis.Success, 15)
        return {}
