"""rivercover:resume: after an interrupted run, what it did not survey as a mission from where its log ends.

Its parameters are the core's `resume` options (rivercover_core.options.RESUME) and the log options."""
from __future__ import annotations

import numpy as np
from qgis.core import QgsProcessing, QgsProcessingOutputString, QgsWkbTypes

from ..parameters import values_of
from ..qgis_io import DOUBLE, INT, STRING, feature, fields, polyline, utm_crs
from .base import RiverCoverAlgorithm
from .logoptions import add_log_parameters, log_options


class ResumeAlgorithm(RiverCoverAlgorithm):
    NAME = "resume"
    DISPLAY = "Resume an interrupted survey"
    OPTIONS = "RESUME"
    GROUP_ID = "survey"
    INTRO = (
        "<p>As <code>rivercover resume</code>: compares the run's <b>LOG</b> with the saved <b>PLAN</b> (as "
        "<i>Report</i> does) and re-plans every survey pass seen less than <b>MIN_SEEN</b> (share of its planned "
        "swath) where the run did not fly it, as a mission that starts where the log ends (or at <b>START</b>) "
        "and ends at the plan's launch point or the <b>LANDING</b> points ('lon,lat; lon,lat', WGS84) quickest "
        "to reach, with transits on the water, its own geofence and rally points.</p>"
        "<p><b>MISSION</b>: the rest mission (its extension picks the format). <b>REST</b>: its legs. "
        "UNION_COVERAGE: the share of the reach's water inside the flown swath or the rest's.</p>"
    )

    def define(self):
        add_log_parameters(self, with_depth=False)
        self.add_layer_output("REST", "Rest of the survey", QgsProcessing.TypeVectorLine)
        self.add_number_outputs(("PASSES_LEFT", "Passes surveyed again"), ("TIME_S", "Time of the rest (s)"),
                                ("LENGTH_M", "Length of the rest (m)"), ("FLOWN_COVERAGE", "Share of the water flown"),
                                ("UNION_COVERAGE", "Share of the water flown or in the rest"))
        self.addOutput(QgsProcessingOutputString("MISSION_FILES", "Files written (';'-separated)"))

    def check(self, parameters, context):
        return self.check_ends_and_mission(parameters, context)

    def perform(self, parameters, context, feedback):
        from rivercover_core import pipeline
        from rivercover_core.model.plan import read_plan
        from rivercover_core.objectives.simulate import simulate
        from rivercover_core.survey.logs import read_log
        from rivercover_core.survey.resume import resume_start

        values = values_of(self, self.help_options(), parameters, context)
        plan = read_plan(values.plan)
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            river = self.river(parameters, context, feedback, progress.part(0.0, 0.1), epsg=plan.epsg)
            channel = pipeline.reach_channel(river, values, progress=progress.part(0.1, 0.4))
            landings = pipeline.landings_of(channel, values, launch=plan.start)
            start = None if values.start is None else resume_start(
                river.water, river.from_lonlat(np.asarray(values.start)), given=True)
            progress(0.4, "matching the log with the plan")
            log = read_log(self.parameterAsFile(parameters, "LOG", context), **log_options(self, parameters, context))
            progress(0.6, "planning the rest")
            rest, current, vehicle = pipeline.rest_of(plan, channel, values, log.track, landings, start=start)
            seconds = simulate(rest.plan, current, vehicle).total_time
        values.output = self.outputs.stage(values.output)  # the files land only when the run succeeds
        written = [self.outputs.final(p) for p in pipeline.write_plan_files(
            rest.plan, values, log=lambda line: feedback.pushInfo(self.in_dialog_terms(self.outputs.finals(line))),
            water=river.water, rally_xy=list(landings)).paths]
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
