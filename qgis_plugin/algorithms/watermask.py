"""rivercover:watermask: a water-mask raster to the river as polygons (islands as holes)."""
from __future__ import annotations

from qgis.core import QgsProcessing, QgsProcessingParameterFeatureSink, QgsWkbTypes

from ..qgis_io import DOUBLE, INT, STRING, feature, fields, qgs_geometry, utm_crs
from .base import RiverCoverAlgorithm


class WaterMaskAlgorithm(RiverCoverAlgorithm):
    NAME = "watermask"
    DISPLAY = "Water mask to river polygons"
    GROUP_ID = "river"
    HELP = (
        "<p>Traces a water-mask raster (or reads a polygon layer) into the river's water: one multipolygon "
        "in the UTM zone of the reach, its edges on the pixel edges, islands as holes. Water specks and "
        "land holes smaller than <i>MIN_AREA</i> (default 9 pixels) are dropped.</p>"
        "<p><b>WATER</b>: a raster where non-zero values are water (or the <i>WATER_VALUES</i> you list), "
        "or a polygon layer. <b>OUTPUT</b>: the water polygon with its area (m²) and island count.</p>"
    )

    def define(self):
        self.add_water_parameters(with_ends=False)
        self.addParameter(QgsProcessingParameterFeatureSink("OUTPUT", "River water", QgsProcessing.TypeVectorPolygon))
        self.add_number_outputs(("AREA_M2", "Water area (m²)"),
                                ("ISLANDS", "Islands"),
                                ("EPSG", "EPSG code of the UTM zone"))

    def check(self, parameters, context):
        self.water_values(parameters, context)
        return None

    def perform(self, parameters, context, feedback):
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            river = self.river(parameters, context, feedback, progress.part(0.0, 0.9))
        spec = fields(("area_m2", DOUBLE), ("islands", INT), ("epsg", INT), ("source", STRING))
        sink, dest = self.sink(parameters, "OUTPUT", context, spec, QgsWkbTypes.MultiPolygon, utm_crs(river.epsg),
                               "water", "River water")
        geom = qgs_geometry(river.water)
        geom.convertToMultiType()
        self.add_features(sink, [feature(spec, geom, [round(river.water.area, 1), river.islands, river.epsg,
                                                      river.source])])
        feedback.setProgress(100)
        return {"OUTPUT": dest, "AREA_M2": float(river.water.area), "ISLANDS": int(river.islands), "EPSG": river.epsg}
