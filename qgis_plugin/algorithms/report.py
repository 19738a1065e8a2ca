"""rivercover:report: planned versus flown -- cross-track error, time, speed and coverage per pass."""
from __future__ import annotations

from qgis.core import QgsProcessing, QgsWkbTypes

from ..qgis_io import DOUBLE, INT, STRING, feature, fields, polyline, qgs_geometry, utm_crs
from ..parameters import values_of
from .base import RiverCoverAlgorithm
from .logoptions import log_options


class ReportAlgorithm(RiverCoverAlgorithm):
    NAME = "report"
    DISPLAY = "Report: planned versus flown"
    GROUP_ID = "survey"
    OPTIONS = "REPORT"
    HELP = (
        "<p>Matches the track in the vehicle's log with the survey passes of the saved plan and reports, per "
        "pass, the cross-track error (mean, 95th percentile, RMS), the time on it, the speed made good, how "
        "much of it was flown and the share of its planned swath that was seen.</p>"
        "<p><b>PLAN</b>: the saved plan (.geojson), or the mission that flew (.waypoints, .plan) with its line <b>SPACING</b>. <b>LOG</b>: the run's .tlog or .bin. <b>WATER</b> "
        "(optional): coverage is clipped to the water and also given for it. <b>PASSES</b>: the planned passes "
        "with their statistics; <b>SWATH</b>: what the sensor saw (the track buffered by spacing / 2); "
        "<b>GAPS</b>: the parts of the planned swath left unseen, largest first.</p>"
    )

    def define(self):
        self.add_layer_output("PASSES", "Passes with statistics", QgsProcessing.TypeVectorLine)
        self.add_layer_output("SWATH", "Flown swath", QgsProcessing.TypeVectorPolygon)
        self.add_layer_output("GAPS", "Coverage gaps", QgsProcessing.TypeVectorPolygon)
        self.add_number_outputs(("COVERAGE", "Share of the planned swath seen"),
                                ("WATER_COVERAGE", "Share of the water seen"), ("PASSES_FLOWN", "Passes flown"),
                                ("PASSES_PLANNED", "Passes planned"), ("CROSS_TRACK_P95_M", "Cross-track error, 95% (m)"),
                                ("SURVEY_TIME_S", "Time on the passes (s)"), ("GAP_AREA_M2", "Area of the gaps (m²)"))

    def perform(self, parameters, context, feedback):
        from rivercover_core.mission.flown_plan import load_plan
        from rivercover_core.options import REPORT
        from rivercover_core.survey.logs import read_log
        from rivercover_core.survey.report import report_track

        values = values_of(self, REPORT, parameters, context)
        plan = load_plan(values.plan, values.spacing)
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            water = None
            if parameters.get("WATER") not in (None, ""):
                water = self.river(parameters, context, feedback, progress.part(0.0, 0.2), epsg=plan.epsg,
                                   around=plan.reach_points()).water
            progress(0.2, "reading the log")
            log = read_log(values.log, **log_options(self, parameters, context))
            progress(0.4, "matching the track with the passes")
            rep = report_track(plan, log.track, water, max_offset=values.max_offset,
                               heading_tolerance_deg=values.heading_tolerance)
        for note in log.notes:
            feedback.pushInfo(note)
        summary = rep.summary()
        crs = utm_crs(plan.epsg)
        results = {"COVERAGE": summary["coverage"], "WATER_COVERAGE": summary["water_coverage"],
                   "PASSES_FLOWN": summary["passes_flown"], "PASSES_PLANNED": summary["passes_planned"],
                   "CROSS_TRACK_P95_M": summary["cross_track_p95_m"], "SURVEY_TIME_S": summary["survey_time_s"],
                   "GAP_AREA_M2": summary["gap_area_m2"]}
        numeric = ("planned_length_m", "time_s", "made_good_m", "completion", "speed_mps", "cross_track_mean_m",
                   "cross_track_mean_abs_m", "cross_track_p95_m", "cross_track_rms_m", "coverage")
        spec = fields(("pass_id", INT), ("direction", STRING), ("points", INT), ("visits", INT),
                      *((n, DOUBLE) for n in numeric))
        sink, results["PASSES"] = self.sink(parameters, "PASSES", context, spec, QgsWkbTypes.LineString, crs,
                                            "report_passes", "Passes flown")
        legs = {i: leg for i, leg in enumerate(plan.passes)}
        self.add_features(sink, [
            feature(spec, polyline(legs[i].coords), [st.pass_id, st.direction, st.points, st.visits,
                                                     *(getattr(st, n) for n in numeric)])
            for i, st in enumerate(rep.passes)])
        spec = fields(("area_m2", DOUBLE))
        sink, results["SWATH"] = self.sink(parameters, "SWATH", context, spec, QgsWkbTypes.MultiPolygon, crs,
                                           "swath", "Flown swath")
        swath = qgs_geometry(rep.flown_swath)
        swath.convertToMultiType()
        self.add_features(sink, [feature(spec, swath, [round(rep.flown_swath.area, 1)])])
        spec = fields(("rank", INT), ("area_m2", DOUBLE))
        sink, results["GAPS"] = self.sink(parameters, "GAPS", context, spec, QgsWkbTypes.MultiPolygon, crs, "gaps",
                                          "Coverage gaps")
        gaps = []
        for k, g in enumerate(rep.gaps):
            geom = qgs_geometry(g)
            geom.convertToMultiType()
            gaps.append(feature(spec, geom, [k + 1, round(g.area, 1)]))
        self.add_features(sink, gaps)
        feedback.pushInfo(f"{summary['passes_flown']} of {summary['passes_planned']} passes flown, coverage "
                          f"{summary['coverage']:.1%}, {summary['gaps']} gaps ({summary['gap_area_m2']:.0f} m²)")
        feedback.setProgress(100)
        return results
