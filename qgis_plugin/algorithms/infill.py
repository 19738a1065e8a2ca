"""rivercover:infill: a mission over the holidays a QA found, from where the boat is back to the launch.

Its parameters are the core's `infill` options (rivercover_core.options.INFILL)."""
from __future__ import annotations

from qgis.core import QgsProcessing, QgsProcessingOutputString, QgsWkbTypes

from ..parameters import values_of
from ..qgis_io import DOUBLE, INT, STRING, feature, fields, polyline, utm_crs
from .base import RiverCoverAlgorithm


class InfillAlgorithm(RiverCoverAlgorithm):
    NAME = "infill"
    DISPLAY = "Infill the holidays"
    GROUP_ID = "survey"
    OPTIONS = "INFILL"
    INTRO = (
        "<p>As <code>rivercover infill</code>: each holiday of <b>HOLIDAYS</b> (the GeoJSON <i>QA</i> wrote) gets "
        "lines its swath covers (the <b>SWATH_ANGLE</b> at the holiday's shallow depth, from the "
        "<b>DEPTH_RASTER</b>), along the river or along the holiday, whichever the simulator drives quicker under "
        "the current; they are joined into one tour from <b>START</b> (or where the <b>LOG</b> ends, or the "
        "launch) back to the launch or a <b>LANDINGS</b> point, written as <b>MISSION</b> with its geofence and "
        "rally points. Holidays too small or too shallow are listed, not planned.</p>"
        "<p><b>INFILL</b>: the mission's legs.</p>"
    )

    def define(self):
        self.add_layer_output("INFILL", "Infill lines", QgsProcessing.TypeVectorLine)
        self.add_number_outputs(("HOLIDAYS_PLANNED", "Holidays planned"), ("HOLIDAYS_SKIPPED", "Holidays listed"),
                                ("TIME_S", "Time of the infill (s)"), ("LENGTH_M", "Length of the infill (m)"),
                                ("ON_LAND_M", "Length on land (m)"))
        self.addOutput(QgsProcessingOutputString("MISSION_FILES", "Files written (';'-separated)"))
        self.addOutput(QgsProcessingOutputString("SKIPPED", "Holidays listed, not planned (name: why)"))

    def check(self, parameters, context):
        return self.check_ends_and_mission(parameters, context)

    def perform(self, parameters, context, feedback):
        from rivercover_core import pipeline

        values = values_of(self, self.help_options(), parameters, context)
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            river = self.river(parameters, context, feedback, progress.part(0.0, 0.1))
            channel = self.channel(parameters, context, feedback, river, progress.part(0.1, 0.4))
            progress(0.4, "laying lines over the holidays")
            infill, current, vehicle, landings = pipeline.infill_of(values, channel)
        written = pipeline.write_plan_files(infill.plan, values, log=feedback.pushInfo, water=river.water,
                                            rally_xy=list(landings)).paths
        summary = infill.summary(channel, current, vehicle)
        spec = fields(("seq", INT), ("kind", STRING), ("pass_id", INT), ("direction", STRING), ("length_m", DOUBLE))
        sink, infill_id = self.sink(parameters, "INFILL", context, spec, QgsWkbTypes.LineString,
                                    utm_crs(infill.plan.epsg), "passes", "Infill")
        self.add_features(sink, [feature(spec, polyline(leg.coords), [i, leg.kind, leg.pass_id, leg.direction,
                                                                      round(leg.length, 3)])
                                 for i, leg in enumerate(infill.plan.legs) if len(leg.coords) >= 2])
        skipped = "; ".join(f"{s['name']}: {s['why']}" for s in summary["skipped"])
        feedback.pushInfo(f"{summary['holidays_planned']} holidays planned ({summary['planned_area_m2']:,.0f} m²), "
                          f"{summary['holidays_skipped']} listed; {summary.get('time', '')}")
        feedback.setProgress(100)
        return {"MISSION": written[0], "MISSION_FILES": ";".join(written), "INFILL": infill_id, "SKIPPED": skipped,
                "HOLIDAYS_PLANNED": summary["holidays_planned"], "HOLIDAYS_SKIPPED": summary["holidays_skipped"],
                "TIME_S": float(summary.get("time_s") or 0.0), "LENGTH_M": float(infill.plan.length),
                "ON_LAND_M": float(summary.get("on_land_m") or 0.0)}
