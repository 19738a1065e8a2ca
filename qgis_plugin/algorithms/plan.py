"""rivercover:plan: water + ends + spacing -> survey passes, mission waypoints and a mission file.

Its parameters are the core's `plan` options (rivercover_core.options.PLAN), the same names, defaults and
ranges as `rivercover plan`; it runs the same pipeline (rivercover_core.pipeline). The mission's files land
beside the water file (or where MISSION says) only when the whole run succeeds (outputs.Outputs); the
layers tell the mission parts apart, and the run ends with a summary of every mission file and an HTML
report of the plan (plan_results.py)."""
from __future__ import annotations

import json
import os

import numpy as np
from qgis.core import (
    QgsProcessing,
    QgsProcessingOutputBoolean,
    QgsProcessingOutputHtml,
    QgsProcessingOutputString,
    QgsProcessingParameterFileDestination,
    QgsWkbTypes,
)

from ..parameters import add_parameters, values_of
from ..qgis_io import DOUBLE, INT, STRING, feature, fields, layer_path, point, polyline, qgs_geometry, utm_crs
from .base import RiverCoverAlgorithm

REPORT_SUFFIX = ".report.html"


TIMING_FACTS = ("start_time", "end_time", "time_s", "start_saving", "start_saving_s", "start_choice")


def plan_options():
    from rivercover_core.options import PLAN, with_changes

    # without MISSION the plan is written beside the water file (default_mission_path): never a temporary file
    return with_changes(PLAN, output={"required": False})


def default_mission_path(water_source: str, method: str) -> str:
    """`<water folder>/<water name>_<method>.waypoints`, numbered so that no earlier mission is overwritten.
    `water_source` is the water layer's file (a GeoPackage's too, without its |layername=); when there is
    none, or its folder is not writable or belongs to RiverCover itself (the plugin, the samples in the
    project's resources/), the folder is RiverCover in the home folder."""
    from .. import bootstrap

    path = water_source.split("|")[0] if water_source else ""
    folder = os.path.dirname(os.path.abspath(path)) if path and os.path.isfile(path) else ""
    ours = [os.path.realpath(d) for d in (bootstrap.PLUGIN_DIR, bootstrap.RESOURCES)]
    inside_ours = folder and any(os.path.commonpath([os.path.realpath(folder), d]) == d for d in ours)
    if not folder or inside_ours or not os.access(folder, os.W_OK):
        folder = os.path.join(os.path.expanduser("~"), "RiverCover")
        os.makedirs(folder, exist_ok=True)
    stem = os.path.splitext(os.path.basename(path or "river"))[0] or "river"
    candidate, k = os.path.join(folder, f"{stem}_{method}.waypoints"), 1
    while any(os.path.exists(candidate.replace(".waypoints", end)) for end in
              (".waypoints", "_01.waypoints", "_s01.waypoints", "_s01_01.waypoints")):
        k += 1
        candidate = os.path.join(folder, f"{stem}_{method}_{k}.waypoints")
    return candidate


class PlanAlgorithm(RiverCoverAlgorithm):
    NAME = "plan"
    DISPLAY = "Plan a coverage survey"
    INTRO = (
        "<p>Plans a complete-coverage survey of the river reach between the <b>upstream</b> and "
        "<b>downstream ends</b> for an autonomous surface vehicle and writes its mission.</p>"
        "<p><b>The reach</b>: the water (a water-mask raster, or the river's polygons; of a GeoPackage of "
        "several layers its polygon layer), its two ends and the launch point (default: the downstream end), "
        "picked on the map in any CRS. <b>The survey</b>: a sensor (single beam with an IHO S-44 order, or "
        "multibeam with its swath angle) sets the line spacing from the depth; or give the line spacing (the "
        "sensor's footprint). <b>The method</b>: M-cover (meander-based) is the default; Optimal is "
        "current-aware.</p>"
        "<p><b>Mission file</b>: its extension picks the format (.waypoints ArduPilot QGC WPL 110, .plan "
        "QGroundControl, .gpx, .kml, .geojson saved plan, .csv, .lnw HYPACK). Left empty: "
        "<i>water name</i>_<i>method</i>.waypoints beside the water file (in RiverCover in the home folder "
        "for a layer without a file, or the bundled samples). A mission longer than the vehicle holds is "
        "split into parts, MISSION_01, MISSION_02, ..., each with its own geofence (.fence) and rally points "
        "(.rally); with an endurance the tour is cut into sorties from the launch and the landing points, "
        "MISSION_s01, MISSION_s02, ... Nothing is written when the run fails or is cancelled.</p>"
        "<p>Layers: the survey passes by direction, the waypoints of each mission part (labelled part:item "
        "from 1:10,000 in), each part's fence, the launch point and the reach ends, and, with a depth raster, "
        "the water too shallow to plan. The <b>plan report</b> (HTML, beside the mission) keeps the plan's "
        "picture, its design rule, times and files. The survey time is the simulator's: the vehicle at the "
        "survey speed through the water in the current model, turns included.</p>"
    )

    def define(self):
        add_parameters(self, plan_options())
        self.add_layer_output("PASSES", "Survey passes", QgsProcessing.TypeVectorLine)
        self.add_layer_output("WAYPOINTS", "Mission waypoints", QgsProcessing.TypeVectorPoint)
        self.add_layer_output("FENCES", "Geofence of each mission part", QgsProcessing.TypeVectorPolygon)
        self.add_layer_output("REACH_ENDS", "Launch point and reach ends", QgsProcessing.TypeVectorPoint)
        self.add_layer_output("TIES", "Tie lines", QgsProcessing.TypeVectorLine, by_default=False)
        self.add_layer_output("SHALLOW", "Water too shallow to plan (with a depth raster)",
                              QgsProcessing.TypeVectorPolygon, by_default=False)
        self.add_layer_output("REACH_WATER", "Water of the reach", QgsProcessing.TypeVectorPolygon, by_default=False)
        self.add_layer_output("CENTRELINE", "Centreline of the reach", QgsProcessing.TypeVectorLine, by_default=False)
        self.addParameter(QgsProcessingParameterFileDestination(
            "REPORT", "Plan report", "HTML (*.html)", None, optional=True, createByDefault=True))
        self.add_number_outputs(("PATH_LENGTH_M", "Path length (m)"), ("SURVEY_LENGTH_M", "Survey length (m)"),
                                ("SURVEY_TIME_S", "Survey time (s)"))
        self.addOutput(QgsProcessingOutputBoolean("FEASIBLE", "Every leg can be driven against the current"))
        self.add_number_outputs(("COVERAGE", "Coverage of the reach's water (0..1)"),
                                ("PASS_COUNT", "Survey legs"), ("WAYPOINT_COUNT", "Mission waypoints"),
                                ("MISSION_COUNT", "Mission files (parts and sorties)"))
        self.addOutput(QgsProcessingOutputString("MISSION_FILES", "Files written (';'-separated: each mission, "
                                                                    "then its .fence and .rally)"))
        self.addOutput(QgsProcessingOutputString("MISSIONS", "Each mission file with its time, length and "
                                                             "coverage (JSON)"))
        self.addOutput(QgsProcessingOutputString("METHOD_NAME", "Method"))
        self.addOutput(QgsProcessingOutputString("SORTIES", "Sorties with an endurance (JSON, as the CLI's summary)"))
        self.add_number_outputs(("SORTIE_COUNT", "Sorties"), ("SORTIES_TIME_S", "Time of all sorties (s)"))
        self.addOutput(QgsProcessingOutputHtml("REPORT_HTML", "Plan report"))
        self.addOutput(QgsProcessingOutputString("TIMING", "Under a tide or a current over time: when the survey "
                                                           "starts and ends, its time and what the start saves (JSON)"))

    def help_options(self):
        return plan_options()

    def check(self, parameters, context):
        """Before any work: the ends on the water layer, a line spacing or a sensor (the survey cannot be
        laid out without one), a sensor's options only with a sensor, a known mission format."""
        from rivercover_core.errors import RiverCoverError
        from rivercover_core.pipeline import check_extension, sensor_of

        message = self.check_ends(parameters, context)
        if message:
            return message
        try:
            values = values_of(self, plan_options(), parameters, context)
            if values.spacing is None and values.sensor is None:
                return (f"give the survey's line spacing: {self.term('SPACING')} in metres (the sensor's "
                        f"footprint), or choose the {self.term('SENSOR')} that sets it from the depth")
            sensor_of(values)
            if values.output:
                check_extension(values.output, self.parameterOption("output"))
        except RiverCoverError as exc:
            return str(exc)
        return None

    def parameterOption(self, name):  # noqa: N802
        from rivercover_core.options import by_name

        return by_name(plan_options())[name]

    # ------------------------------------------------------------ running

    def perform(self, parameters, context, feedback):
        from rivercover_core import pipeline
        from rivercover_core.mission import route_from_plan

        from ..plan_results import mission_rows, report_html, summary_lines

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
                timing = pipeline.sortie_timing(split, current, vehicle, summary)
        for note in list(plan.warnings) + list(summary.get("warnings", [])):
            self.warn(feedback, note)

        # The files go to a staging folder beside their destination; they land only when the run succeeds.
        destination = values.output or default_mission_path(layer_path(self.water_layer(parameters, context)),
                                                             values.method)
        values.output = self.outputs.stage(destination)

        def log(line):
            feedback.pushInfo(self.in_dialog_terms(self.outputs.finals(line)))

        progress(0.9, "writing the mission")
        with self.cancellable(feedback):  # a cancel here discards the staging folder: nothing is written
            if split is None:
                written = [pipeline.write_plan_files(plan, values, log=log, water=channel.river.water)]
            else:
                written = pipeline.write_sorties_of(split, plan, values, water=channel.river.water, log=log)
            progress(0.93, "the time, length and coverage of each mission file")
            starts = [t["start_time"] for t in timing] if split is not None else [summary.get("start_time")]
            rows = mission_rows(plan, split, written, values, channel, current, vehicle, self.outputs.final,
                                starts=starts if starts and all(starts) else None)
        paths = [p for w in written for p in w.paths]
        for line in pipeline.carry_lines(split, channel) if split is not None else ():
            feedback.pushInfo(line)
        for path in paths:
            feedback.pushInfo(f"writes {self.outputs.final(path)}")

        progress(0.95, "writing the layers")
        crs = utm_crs(plan.epsg)
        results = {"MISSION": self.outputs.final(paths[0]), "MISSION_FILES": ";".join(map(self.outputs.final, paths)),
                   "METHOD_NAME": plan.method, "MISSIONS": json.dumps(rows), "MISSION_COUNT": len(rows),
                   "SORTIES": "", "SORTIE_COUNT": 0, "SORTIES_TIME_S": None}
        if split is not None:
            results.update(SORTIES=self.outputs.finals(json.dumps(pipeline.sortie_summary(split, written, channel,
                                                                                          timing))),
                           SORTIE_COUNT=len(split.sorties), SORTIES_TIME_S=split.total_time_s)
        results["PASSES"] = self.write_passes(parameters, context, plan, crs)
        results["WAYPOINTS"] = self.write_waypoints(parameters, context, plan, route, split, written, values, crs)
        results["FENCES"] = self.write_fences(parameters, context, written, crs)
        results["TIES"] = self.write_ties(parameters, context, plan, route, channel, crs)
        results.update(self.write_reach(parameters, context, channel, plan, crs))
        results["SHALLOW"] = self.write_shallow(parameters, context, plan, crs)
        seconds = summary.get("time_s")
        timed = summary.get("start_time") is not None  # a tide or a current field: timed from the survey's start
        results["TIMING"] = json.dumps({k: summary[k] for k in TIMING_FACTS if k in summary}) if timed else ""
        results.update({
            "PATH_LENGTH_M": float(plan.length), "SURVEY_LENGTH_M": float(plan.survey_length),
            "SURVEY_TIME_S": None if seconds is None else float(seconds), "FEASIBLE": bool(summary["feasible"]),
            "COVERAGE": float(summary["coverage"]) if summary.get("coverage") is not None else None,
            "PASS_COUNT": len(plan.passes), "WAYPOINT_COUNT": len(route.xy),
        })

        report = self.report_path(parameters, context, destination)
        if report:
            progress(0.97, "writing the plan report")
            from rivercover_core.fileio import atomic_write

            with atomic_write(self.outputs.stage(report)) as fh:
                fh.write(report_html(plan, channel, summary, rows, split, values, destination, written))
            results["REPORT"] = results["REPORT_HTML"] = report
        self.summary = {"water": self.water_layer(parameters, context).source(),
                        "method": plan.method, "time_s": seconds, "length_m": float(plan.length),
                        "coverage": results["COVERAGE"], "rows": rows, "report": report,
                        "folder": os.path.dirname(os.path.abspath(destination)), "sorties": results["SORTIE_COUNT"],
                        "start_time": summary.get("start_time"), "start_saving": summary.get("start_saving")}
        for line in summary_lines(self.summary):
            feedback.pushInfo(line)
        feedback.setProgress(100)
        return results

    def report_path(self, parameters, context, destination: str) -> str | None:
        """REPORT as given; left at its default (a temporary file), beside the mission: MISSION.report.html."""
        from qgis.core import QgsProcessingOutputLayerDefinition

        value = parameters.get("REPORT")
        if isinstance(value, QgsProcessingOutputLayerDefinition):
            value = value.sink.staticValue()
        if value is None or (isinstance(value, str) and not value.strip()):
            return None
        if value == "TEMPORARY_OUTPUT":
            return os.path.splitext(destination)[0] + REPORT_SUFFIX
        return self.parameterAsFileOutput(parameters, "REPORT", context)

    # ------------------------------------------------------------ layers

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

        if not plan.ties:
            return None
        spec = fields(("name", STRING), ("tie", INT), ("s_m", DOUBLE), ("length_m", DOUBLE))
        sink, dest = self.sink(parameters, "TIES", context, spec, QgsWkbTypes.LineString, crs, "ties", "Tie lines")
        names = leg_names(plan.legs)
        ties = sorted((i for i, leg in enumerate(plan.legs) if leg.kind == "tie"), key=lambda i: names[i])
        self.add_features(sink, [
            feature(spec, polyline(route.legs_xy[i]), [names[i], plan.legs[i].tie, round(float(np.mean(
                channel.to_sn(np.asarray(plan.legs[i].coords))[0])), 1), round(plan.legs[i].length, 3)])
            for i in ties])
        return dest

    def write_waypoints(self, parameters, context, plan, route, split, written, values, crs):
        """Every mission part's waypoints, numbered as the items of the part that drives them: `mission` is
        the part's number over the whole plan (and its sorties), `file` its mission file, `label` part:item."""
        from rivercover_core.mission import route_from_plan
        from rivercover_core.mission.output import ExportSettings, mission_paths, waypoint_items

        spec = fields(("mission", INT), ("item", INT), ("label", STRING), ("file", STRING), ("sortie", INT),
                      ("leg", INT), ("kind", STRING), ("pass_id", INT), ("direction", STRING), ("lon", DOUBLE),
                      ("lat", DOUBLE))
        sink, dest = self.sink(parameters, "WAYPOINTS", context, spec, QgsWkbTypes.Point, crs, "waypoints",
                               f"Waypoints ({plan.method})")
        if sink is None:
            return dest
        settings = ExportSettings(speed=values.speed, max_items=values.max_items, rtl=values.rtl,
                                  transit_speed=values.transit_speed, max_deviation=plan.design.max_deviation)
        tours = [(plan, route, written[0], 0)] if split is None else [
            (s.plan, route_from_plan(s.plan, plan.design.max_deviation), w, k + 1)
            for k, (s, w) in enumerate(zip(split.sorties, written))]
        features, first_part = [], 0
        for tour_plan, tour_route, files, sortie in tours:
            parts = list(files.parts) or None
            part, item = waypoint_items(tour_plan, tour_route, settings, parts)  # numbered as the missions written
            missions = mission_paths(files.paths, values.output)
            lonlat = tour_plan.to_lonlat(tour_route.xy) if len(tour_route.xy) else np.empty((0, 2))
            legs = tour_plan.legs
            for xy, k, ll, m, n in zip(tour_route.xy, tour_route.leg, lonlat, part, item):
                number = first_part + int(m)
                name = os.path.basename(self.outputs.final(missions[int(m) - 1])) if int(m) <= len(missions) else ""
                features.append(feature(spec, point(xy), [
                    number, int(n), f"{number}:{int(n)}", name, sortie or None, int(k), legs[k].kind,
                    legs[k].pass_id, legs[k].direction, round(float(ll[0]), 9), round(float(ll[1]), 9)]))
            first_part += int(max(part)) if len(part) else 0
        self.add_features(sink, features)
        return dest

    def write_fences(self, parameters, context, written, crs):
        """Each mission part's geofence: its inclusion polygon and island exclusions (circles as polygons),
        numbered as the parts (`mission`), with its .fence file, vertices, bytes and the land inside it."""
        import shapely

        from rivercover_core.mission.output import FENCE_SUFFIX, mission_paths

        if not any(p.fence is not None for w in written for p in w.parts):
            return None
        spec = fields(("mission", INT), ("file", STRING), ("kind", STRING), ("vertices", INT), ("bytes", INT),
                      ("land_share", DOUBLE))
        sink, dest = self.sink(parameters, "FENCES", context, spec, QgsWkbTypes.Polygon, crs, "fences", "Fences")
        features, number = [], 0
        for w in written:
            for part, mission in zip(w.parts, mission_paths(w.paths, w.paths[0])):
                number += 1
                fence = part.fence
                if fence is None:
                    continue
                name = os.path.basename(os.path.splitext(mission)[0] + FENCE_SUFFIX)
                features.append(feature(spec, qgs_geometry(fence.inclusion), [
                    number, name, "inclusion", fence.vertex_count, fence.store_bytes, round(fence.land_share, 4)]))
                features += [feature(spec, qgs_geometry(shapely.Polygon(p.exterior)), [number, name, "exclusion",
                                                                                      None, None, None])
                             for p in fence.keep_out]
        self.add_features(sink, features)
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
        spec = fields(("role", STRING), ("lon", DOUBLE), ("lat", DOUBLE))
        sink, out["REACH_ENDS"] = self.sink(parameters, "REACH_ENDS", context, spec, QgsWkbTypes.Point, crs,
                                            "ends", "Launch and reach ends")
        ends = (("upstream end", channel.upstream), ("downstream end", channel.downstream), ("launch", plan.start))
        lonlat = plan.to_lonlat(np.array([xy for _, xy in ends], float))
        self.add_features(sink, [feature(spec, point(xy), [role, round(float(ll[0]), 7), round(float(ll[1]), 7)])
                                 for (role, xy), ll in zip(ends, lonlat)])
        return out

    def write_shallow(self, parameters, context, plan, crs):
        """The water the depth raster says is shallower than the minimum depth; no layer without a depth
        layout (it would be empty)."""
        import shapely

        from rivercover_core.geo.river import polygons_of

        parts = polygons_of(plan.shallow) if plan.shallow is not None else []
        if not parts:
            return None
        spec = fields(("area_m2", DOUBLE), ("min_depth_m", DOUBLE))
        sink, dest = self.sink(parameters, "SHALLOW", context, spec, QgsWkbTypes.MultiPolygon, crs, "shallow",
                               "Too shallow to plan")
        self.add_features(sink, [feature(spec, qgs_geometry(shapely.MultiPolygon(parts)),
                                         [round(plan.shallow.area, 1), plan.design.min_depth_m])])
        return dest

    def postProcessAlgorithm(self, context, feedback):  # noqa: N802
        """In the desktop, the plan's summary in the message bar (with the folder and the report a click away)
        and every mission file in the RiverCover results panel, until the next plan (main thread)."""
        summary = getattr(self, "summary", None)
        try:
            from qgis.utils import iface
        except ImportError:
            iface = None
        if summary and iface is not None:
            from ..dialog import remember_water
            from ..results_panel import show_results

            show_results(iface, summary)
            remember_water(summary["water"])
        return {}
