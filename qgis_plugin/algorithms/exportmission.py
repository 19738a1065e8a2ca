"""rivercover:exportmission: a saved plan (GeoJSON) to a mission or survey-line file of any format."""
from __future__ import annotations

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
)

from .base import RiverCoverAlgorithm
from .plan import MISSION_FILTERS, mission_extension_problem


class ExportMissionAlgorithm(RiverCoverAlgorithm):
    NAME = "exportmission"
    DISPLAY = "Export a saved plan as a mission"
    GROUP = "Mission"
    GROUP_ID = "mission"
    HELP = (
        "<p>Writes a saved RiverCover plan (the .geojson that <i>Plan a coverage survey</i> or "
        "<code>rivercover plan -o plan.geojson</code> writes) as a mission or survey-line file; the "
        "format follows the extension of <b>OUTPUT</b>: .waypoints (ArduPilot, QGC WPL 110), .plan "
        "(QGroundControl), .gpx, .kml, .geojson, .csv, .lnw (HYPACK).</p>"
        "<p>Waypoints are thinned to <b>MAX_DEVIATION</b> metres of cross-track error; a mission of more "
        "than <b>MAX_ITEMS</b> items is split into OUTPUT_01, OUTPUT_02, ... (listed in FILES).</p>"
    )

    def define(self):
        self.addParameter(QgsProcessingParameterFile(
            "INPUT", "Saved plan (GeoJSON)", QgsProcessingParameterFile.File,
            fileFilter="RiverCover plan (*.geojson *.json)"))
        self.add_speed_parameters()
        self.addParameter(QgsProcessingParameterNumber(
            "MAX_DEVIATION", "Waypoint thinning: largest cross-track deviation (m; 0 keeps every vertex)",
            QgsProcessingParameterNumber.Double, 1.0, minValue=0.0))
        from rivercover_core.mission.output import DEFAULT_MAX_ITEMS, MIN_MAX_ITEMS

        self.addParameter(QgsProcessingParameterNumber(
            "MAX_ITEMS", "Vehicle mission item limit, home included (a 16 KB board such as a Pixhawk 1 takes 655); "
            "longer missions are split", QgsProcessingParameterNumber.Integer, DEFAULT_MAX_ITEMS,
            minValue=MIN_MAX_ITEMS))
        self.addParameter(QgsProcessingParameterBoolean("RTL", "End the mission with RETURN_TO_LAUNCH", False))
        self.addParameter(QgsProcessingParameterFileDestination("OUTPUT", "Mission file", ";;".join(MISSION_FILTERS)))
        self.addOutput(QgsProcessingOutputString("FILES", "Files written (';'-separated)"))
        self.addOutput(QgsProcessingOutputNumber("FILE_COUNT", "Files written"))

    def check(self, parameters, context):
        return mission_extension_problem(self.parameterAsFileOutput(parameters, "OUTPUT", context))

    def perform(self, parameters, context, feedback):
        from rivercover_core.mission import write_output
        from rivercover_core.coverage.plan import read_plan

        path = self.parameterAsFile(parameters, "INPUT", context)
        out = self.parameterAsFileOutput(parameters, "OUTPUT", context)
        transit = self.transit_speed(parameters, context)
        plan = read_plan(path)
        feedback.pushInfo(f"{plan.method} plan: {len(plan.legs)} legs, {plan.length:,.0f} m")
        self.progress(feedback)(0.3, "writing")
        written = write_output(plan, out, speed=self.parameterAsDouble(parameters, "SPEED", context),
                               max_items=self.parameterAsInt(parameters, "MAX_ITEMS", context),
                               max_deviation=self.parameterAsDouble(parameters, "MAX_DEVIATION", context),
                               rtl=self.parameterAsBool(parameters, "RTL", context), transit_speed=transit,
                               log=feedback.pushInfo)
        for p in written:
            feedback.pushInfo(f"wrote {p}")
        feedback.setProgress(100)
        return {"OUTPUT": out, "FILES": ";".join(written), "FILE_COUNT": len(written)}
