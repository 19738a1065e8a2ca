"""rivercover:qa: the IHO S-44 (2020) QA of what was logged: grid, density, TVU, holidays, verdict per order.

Its parameters are the core's `qa` options (rivercover_core.options.QA)."""
from __future__ import annotations

import json

from qgis.core import QgsProcessing, QgsProcessingOutputString, QgsWkbTypes

from ..parameters import values_of
from ..qgis_io import DOUBLE, INT, STRING, feature, fields, qgs_geometry, utm_crs
from ..styles import style_on_load
from .base import RiverCoverAlgorithm


class QAAlgorithm(RiverCoverAlgorithm):
    NAME = "qa"
    DISPLAY = "QA against IHO S-44 (2020)"
    GROUP_ID = "survey"
    OPTIONS = "QA"
    INTRO = (
        "<p>As <code>rivercover qa</code>: grids the <b>SOUNDINGS</b> (sounding tables lon, lat, depth or x, y, "
        "depth with <b>CSV_EPSG</b>; LAS/LAZ; ArduPilot logs; or with <b>SWATH_FROM_TRACK</b> each ping's footprint "
        "from the logs' track, the <b>DEPTH_RASTER</b> and the <b>SWATH_ANGLE</b>) over the reach's water at the "
        "node size the order needs (half its feature size: Special 0.5 m, 1a 1 m), and gives per node the sounding "
        "count, mean depth, standard deviation and TVU ratio (1.96 sd over the order's allowance) as a 4-band "
        "GeoTIFF (<b>OUTPUT</b>), the holidays (gaps that could hide the order's smallest feature) as the "
        "<b>HOLIDAYS</b> layer, and the verdict of every order (SUMMARY, and an HTML <b>REPORT</b>).</p>"
    )

    def define(self):
        self.add_layer_output("HOLIDAYS", "Holidays", QgsProcessing.TypeVectorPolygon)
        self.add_number_outputs(("PASSED", "The order is met (1) or not (0)"),
                                ("DENSE_SHARE", "Share of nodes with 5 soundings or more"),
                                ("TVU_SHARE", "Share of nodes within TVU"), ("COVERAGE_PCT", "Coverage (%)"),
                                ("HOLIDAY_COUNT", "Holidays"), ("HOLIDAY_AREA_M2", "Holiday area (m²)"))
        self.addOutput(QgsProcessingOutputString("SUMMARY", "QA summary (JSON)"))

    def check(self, parameters, context):
        return self.check_ends(parameters, context, names=("UPSTREAM", "DOWNSTREAM"))

    def perform(self, parameters, context, feedback):
        from rivercover_core import pipeline

        values = values_of(self, self.help_options(), parameters, context)
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            river = self.river(parameters, context, feedback, progress.part(0.0, 0.1))
            channel = self.channel(parameters, context, feedback, river, progress.part(0.1, 0.3))
            qa, raster, stream = pipeline.qa_of(values, river, channel, progress=progress.part(0.3, 0.9))
        # the holidays layer is filled before the report is drawn: a GeoPackage layer written in a qgis_process
        # run after matplotlib drew the report's map was left without its table
        polys, features = pipeline.qa_holidays(qa, raster)
        spec = fields(("name", STRING), ("area_m2", DOUBLE), ("nodes", INT), ("depth_m", DOUBLE), ("order", STRING))
        sink, holidays_id = self.sink(parameters, "HOLIDAYS", context, spec, QgsWkbTypes.MultiPolygon,
                                      utm_crs(qa.stats.frame.epsg), "holidays", "Holidays")
        rows = []
        for poly, f in zip(polys, features):
            geom = qgs_geometry(poly)
            geom.convertToMultiType()
            p = f["properties"]
            rows.append(feature(spec, geom, [p["name"], p["area_m2"], p["nodes"], p["depth_m"], p["order"]]))
        self.add_features(sink, rows)
        if sink is not None:
            self._sinks.remove(sink)  # the base keeps every sink till the end; this one must close now (above)
        del sink
        written, _ = pipeline.write_qa_outputs(qa, raster, values, holidays=(polys, features))
        for note in qa.notes:
            feedback.pushInfo(note)
        summary = qa.summary()
        style_on_load(context, values.output, "qa_grid", f"QA grid ({qa.order.title})")
        verdict = "PASS" if summary["pass"] else "FAIL: " + "; ".join(summary["fails"])
        feedback.pushInfo(f"{qa.order.title} {verdict} ({summary['resolution_m']:g} m nodes, {summary['soundings']:,} "
                          f"soundings, {summary['holidays']['count']} holidays); wrote {', '.join(written)}")
        feedback.setProgress(100)
        return {"OUTPUT": values.output, "HOLIDAYS": holidays_id, "HOLIDAYS_FILE": values.holidays,
                "REPORT": values.report, "PASSED": int(summary["pass"]), "DENSE_SHARE": summary["dense_share"],
                "TVU_SHARE": summary["tvu_share"], "COVERAGE_PCT": summary["coverage_pct"],
                "HOLIDAY_COUNT": summary["holidays"]["count"], "HOLIDAY_AREA_M2": summary["holidays"]["area_m2"],
                "SUMMARY": json.dumps(summary)}
