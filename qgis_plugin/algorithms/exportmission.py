"""rivercover:exportmission: a saved plan (GeoJSON) to a mission or survey-line file of any format."""
from __future__ import annotations

from qgis.core import QgsProcessingOutputNumber, QgsProcessingOutputString

from ..parameters import values_of
from .base import RiverCoverAlgorithm


class ExportMissionAlgorithm(RiverCoverAlgorithm):
    NAME = "exportmission"
    DISPLAY = "Export a saved plan as a mission"
    GROUP_ID = "mission"
    OPTIONS = "EXPORT"
    HELP = (
        "<p>Writes a saved RiverCover plan (the .geojson that <i>Plan a coverage survey</i> writes with a "
        "mission file ending in .geojson) as a mission or survey-line file; the "
        "format follows the extension of <b>OUTPUT</b>: .waypoints (ArduPilot, QGC WPL 110), .plan "
        "(QGroundControl), .gpx, .kml, .geojson, .csv, .lnw (HYPACK).</p>"
        "<p>Waypoints are thinned to <b>MAX_DEVIATION</b> metres of cross-track error (default: the plan's own, "
        "as the plan algorithm thins); a mission of more "
        "than <b>MAX_ITEMS</b> items is split into OUTPUT_01, OUTPUT_02, ... (listed in FILES). With the river's "
        "<b>WATER</b> every .waypoints or .plan mission gets its geofence and a rally point at the launch (in the "
        ".plan, and as OUTPUT.fence and OUTPUT.rally beside a .waypoints) unless <b>NO_FENCE</b>.</p>"
    )

    def define(self):
        self.addOutput(QgsProcessingOutputString("FILES", "Files written (';'-separated)"))
        self.addOutput(QgsProcessingOutputNumber("FILE_COUNT", "Files written"))

    def check(self, parameters, context):
        from rivercover_core.errors import RiverCoverError
        from rivercover_core.options import EXPORT, by_name
        from rivercover_core.pipeline import check_extension

        try:
            check_extension(self.parameterAsFileOutput(parameters, "OUTPUT", context), by_name(EXPORT)["output"])
        except RiverCoverError as exc:
            return str(exc)
        return None

    def perform(self, parameters, context, feedback):
        from rivercover_core.model.plan import read_plan
        from rivercover_core.mission.output import ExportSettings, export_plan
        from rivercover_core.options import EXPORT
        from rivercover_core.pipeline import fence_settings

        values = values_of(self, EXPORT, parameters, context)
        plan = read_plan(values.plan)
        feedback.pushInfo(f"{plan.method} plan: {len(plan.legs)} legs, {plan.length:,.0f} m")
        progress = self.progress(feedback)
        water = None
        if parameters.get("WATER") not in (None, ""):
            with self.cancellable(feedback):
                water = self.river(parameters, context, feedback, progress.part(0.0, 0.3), epsg=plan.epsg,
                                   around=plan.reach_points()).water
        progress(0.3, "writing")
        deviation = plan.design.max_deviation if values.max_deviation is None else values.max_deviation
        settings = ExportSettings(values.speed, values.max_items, deviation, values.rtl, values.transit_speed)
        staged = self.outputs.stage(values.output)  # the files land only when the run succeeds
        written = [self.outputs.final(p) for p in export_plan(
            plan, staged, settings, log=lambda line: feedback.pushInfo(self.in_dialog_terms(self.outputs.finals(line))),
            water=water, fence=fence_settings(values)).paths]
        for p in written:
            feedback.pushInfo(f"wrote {p}")
        feedback.setProgress(100)
        return {"OUTPUT": values.output, "FILES": ";".join(written), "FILE_COUNT": len(written)}
