"""rivercover:resume: after an interrupted run, what it did not survey as a mission from where its log ends."""
from __future__ import annotations

import numpy as np
from qgis.core import (
    QgsProcessing,
    QgsProcessingOutputString,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPoint,
    QgsProcessingParameterString,
    QgsWkbTypes,
)

from ..qgis_io import DOUBLE, INT, STRING, feature, fields, polyline, utm_crs
from .base import RiverCoverAlgorithm
from .logoptions import add_log_parameters, log_options
from .plan import MISSION_FILTERS, mission_extension_problem, models

def lonlat_list(text: str, name: str = "LANDINGS") -> list[tuple[float, float]]:
    """'lon,lat; lon,lat; ...' (WGS84) as points, parsed as the CLI's --landing; a malformed one is a
    RiverCoverError naming it."""
    from rivercover_core.errors import RiverCoverError
    from rivercover_core.options import LANDINGS

    try:
        return LANDINGS.parse(text or "")
    except ValueError as exc:
        raise RiverCoverError(f"{name}: {exc}; give points as 'lon,lat; lon,lat'") from None


class ResumeAlgorithm(RiverCoverAlgorithm):
    NAME = "resume"
    DISPLAY = "Resume an interrupted survey"
    GROUP = "Survey results"
    GROUP_ID = "survey"
    HELP = (
        "<p>Compares the run's log with the saved plan (as <i>Report</i> does) and re-plans every survey pass "
        "seen less than <b>MIN_SEEN</b> (share of its planned swath) where the run did not fly it, as a mission "
        "that starts where the log ends (or at <b>START</b>) and ends at the plan's launch point or the "
        "<b>LANDINGS</b> point ('lon,lat; lon,lat', WGS84) quickest to reach, with transits on the water.</p>"
        "<p><b>MISSION</b>: the rest mission (its extension picks the format). <b>REST</b>: its legs. "
        "UNION_COVERAGE: the share of the reach's water inside the flown swath or the rest's.</p>"
    )

    def define(self):
        self.add_plan_parameter()
        add_log_parameters(self, with_depth=False)
        self.add_water_parameters(with_ends=True)
        self.addParameter(QgsProcessingParameterNumber(
            "MIN_SEEN", "A pass with less of its swath seen is surveyed again (share)",
            QgsProcessingParameterNumber.Double, 0.9, minValue=0.01, maxValue=1.0))
        self.addParameter(QgsProcessingParameterPoint("START", "Where the rest begins (default: where the log ends)",
                                                      optional=True))
        self.addParameter(QgsProcessingParameterString(
            "LANDINGS", "Landing points where the rest may end ('lon,lat; lon,lat', WGS84; the launch always is one)",
            optional=True))
        self.add_speed_parameters()
        self.addParameter(self.advanced(QgsProcessingParameterNumber(
            "MAX_ITEMS", "Vehicle mission item limit (longer missions are split)", QgsProcessingParameterNumber.Integer,
            700, minValue=6)))
        self.addParameter(QgsProcessingParameterFileDestination(
            "MISSION", "Rest mission file", ";;".join(MISSION_FILTERS), createByDefault=True))
        self.add_layer_output("REST", "Rest of the survey", QgsProcessing.TypeVectorLine)
        self.add_number_outputs(("PASSES_LEFT", "Passes surveyed again"), ("TIME_S", "Time of the rest (s)"),
                                ("LENGTH_M", "Length of the rest (m)"), ("FLOWN_COVERAGE", "Share of the water flown"),
                                ("UNION_COVERAGE", "Share of the water flown or in the rest"))
        self.addOutput(QgsProcessingOutputString("MISSION_FILES", "Files written (';'-separated)"))

    def check(self, parameters, context):
        message = self.check_ends(parameters, context)
        if message:
            return message
        return mission_extension_problem(self.parameterAsFileOutput(parameters, "MISSION", context))

    def perform(self, parameters, context, feedback):
        from rivercover_core.coverage.passes import PassGeometry
        from rivercover_core.coverage.plan import read_plan
        from rivercover_core.coverage.route import Router
        from rivercover_core.coverage.sorties import landing_points
        from rivercover_core.mission.output import ExportSettings, export_plan
        from rivercover_core.objectives.simulate import simulate
        from rivercover_core.survey.logs import read_log
        from rivercover_core.survey.report import report_track
        from rivercover_core.survey.resume import check_min_seen, plan_rest, resume_start

        plan = read_plan(self.parameterAsFile(parameters, "PLAN", context))
        min_seen = self.parameterAsDouble(parameters, "MIN_SEEN", context)
        check_min_seen(min_seen)
        speed = self.parameterAsDouble(parameters, "SPEED", context)
        mission = self.parameterAsFileOutput(parameters, "MISSION", context)
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            river = self.river(parameters, context, feedback, progress.part(0.0, 0.1), epsg=plan.epsg)
            channel = self.channel(parameters, context, feedback, river, progress.part(0.1, 0.4))
            landings = landing_points(channel, plan.start, lonlat_list(self.parameterAsString(parameters, "LANDINGS",
                                                                                              context)))
            given = self.lonlat(parameters, "START", context)
            start = None if given is None else resume_start(river.water, river.from_lonlat(np.asarray(given)), True)
            progress(0.4, "matching the log with the plan")
            log = read_log(self.parameterAsFile(parameters, "LOG", context), **log_options(self, parameters, context))
            report = report_track(plan, log.track, channel.water)
            progress(0.7, "planning the rest")
            router = Router(PassGeometry(channel, plan.info.get("clearance_m", 5.0), plan.info.get("max_deviation_m", 1.0)))
            current, vehicle = models(channel, speed)
            rest = plan_rest(plan, report, router, current, vehicle, landings, start=start, min_seen=min_seen)
            seconds = simulate(rest.plan, current, vehicle).total_time
        settings = ExportSettings(speed, self.parameterAsInt(parameters, "MAX_ITEMS", context),
                                  rest.plan.info.get("max_deviation_m", 1.0), False, self.transit_speed(parameters, context))
        written = export_plan(rest.plan, mission, settings, log=feedback.pushInfo, water=river.water,
                              rally_xy=list(landings)).paths
        summary = rest.summary(channel.water)
        spec = fields(("seq", INT), ("kind", STRING), ("pass_id", INT), ("direction", STRING), ("length_m", DOUBLE))
        sink, rest_id = self.sink(parameters, "REST", context, spec, QgsWkbTypes.LineString, utm_crs(plan.epsg),
                                  "passes", "Rest of the survey")
        self.add_features(sink, [feature(spec, polyline(leg.coords), [i, leg.kind, leg.pass_id, leg.direction,
                                                                      round(leg.length, 3)])
                                 for i, leg in enumerate(rest.plan.legs) if len(leg.coords) >= 2])
        feedback.pushInfo(f"{summary['passes_left']} passes left, {rest.plan.survey_length:,.0f} m of survey line; "
                          f"flown {summary['flown_coverage']:.1%} of the water, with the rest {summary['union_coverage']:.1%}")
        feedback.setProgress(100)
        return {"MISSION": written[0], "MISSION_FILES": ";".join(written), "REST": rest_id,
                "PASSES_LEFT": summary["passes_left"], "TIME_S": float(seconds), "LENGTH_M": float(rest.plan.length),
                "FLOWN_COVERAGE": summary["flown_coverage"], "UNION_COVERAGE": summary["union_coverage"]}
