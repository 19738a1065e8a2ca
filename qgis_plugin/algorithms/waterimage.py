"""rivercover:waterimage: a multispectral scene to the river's water (NDWI or MNDWI, Otsu or a value)."""
from __future__ import annotations

from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterBand,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterRasterLayer,
    QgsWkbTypes,
)

from ..qgis_io import DOUBLE, INT, STRING, QgisRasterBand, feature, fields, qgs_geometry, utm_crs
from .base import RiverCoverAlgorithm

INDEX_NAMES = ("ndwi", "mndwi")


class WaterImageAlgorithm(RiverCoverAlgorithm):
    NAME = "waterimage"
    DISPLAY = "Water from a satellite scene"
    GROUP_ID = "river"
    HELP = (
        "<p>Traces the river's water in a multispectral scene (Sentinel-2, Landsat): McFeeters' NDWI "
        "(GREEN - NIR) / (GREEN + NIR) or MNDWI with a SWIR band, thresholded by Otsu's method (the threshold "
        "is then the index of a pixel half water, half land) or at the <i>THRESHOLD</i> you give. Nodata pixels "
        "(clouds, shadows) whose rim is mostly water are taken as water; specks and holes smaller than "
        "<i>MIN_AREA</i> (default 9 pixels) go.</p>"
        "<p><b>OUTPUT</b>: the water polygon (islands as holes) in the UTM zone of the scene, usable as WATER "
        "by the plan algorithm; <b>MASK</b> (optional): a GeoTIFF, 1 water, 0 land, 255 nodata.</p>"
    )

    def define(self):
        self.addParameter(QgsProcessingParameterRasterLayer("IMAGE", "Multispectral scene"))
        self.addParameter(QgsProcessingParameterEnum("INDEX", "Water index", options=["NDWI (green, NIR)",
                                                                                      "MNDWI (green, SWIR)"],
                                                     defaultValue=0))
        self.addParameter(QgsProcessingParameterBand("GREEN_BAND", "Green band", 2, "IMAGE"))
        self.addParameter(QgsProcessingParameterBand("OTHER_BAND", "NIR band (NDWI) or SWIR band (MNDWI)", 4,
                                                     "IMAGE"))
        self.addParameter(self.decimals(QgsProcessingParameterNumber(
            "THRESHOLD", "Index value above which a pixel is water (empty: Otsu)", QgsProcessingParameterNumber.Double,
            optional=True, minValue=-1.0, maxValue=1.0), 3))
        self.addParameter(self.advanced(self.decimals(QgsProcessingParameterNumber(
            "MIN_AREA", "Smallest water body or land hole kept (m²; default 9 pixels)",
            QgsProcessingParameterNumber.Double, optional=True, minValue=0.0), 1)))
        self.addParameter(QgsProcessingParameterFeatureSink("OUTPUT", "River water", QgsProcessing.TypeVectorPolygon))
        self.addParameter(QgsProcessingParameterRasterDestination("MASK", "Water mask", optional=True,
                                                                  createByDefault=False))
        self.add_number_outputs(("THRESHOLD_USED", "Index threshold used"), ("WATER_PIXELS", "Water pixels"),
                                ("AREA_M2", "Water area (m²)"))

    def perform(self, parameters, context, feedback):
        from rivercover_core.geo.imagery import image_water, river_of_scene, write_water_mask
        from rivercover_core.geo.river import check_georeferencing, min_pixels
        from rivercover_core.geo.window import Window, check_whole_size

        layer = self.parameterAsRasterLayer(parameters, "IMAGE", context)
        green = QgisRasterBand(layer, self.parameterAsInt(parameters, "GREEN_BAND", context))
        other = QgisRasterBand(layer, self.parameterAsInt(parameters, "OTHER_BAND", context))
        check_georeferencing(green.crs, green.transform, green.name,
                             green.width, green.height)
        check_whole_size(green.name, green.width, green.height, fix="")
        whole = Window(0, 0, green.width, green.height)
        index = INDEX_NAMES[self.parameterAsEnum(parameters, "INDEX", context)]
        threshold = parameters.get("THRESHOLD")
        threshold = None if threshold in (None, "") else self.parameterAsDouble(parameters, "THRESHOLD", context)
        area = self.min_area(parameters, context)
        found = image_water(green.read(whole), other.read(whole), index, threshold,
                            min_pixels(green.transform, green.crs, (green.height, green.width), area))
        feedback.pushInfo(f"{index.upper()} threshold {found.threshold:.4f} ({found.threshold_method}), "
                          f"{int(found.water.sum()):,} water pixels, {found.filled_nodata_px:,} nodata taken as water")
        river = river_of_scene(found, green.transform, green.crs, source=layer.source(), name=green.name)
        spec = fields(("area_m2", DOUBLE), ("islands", INT), ("epsg", INT), ("index", STRING), ("threshold", DOUBLE))
        sink, dest = self.sink(parameters, "OUTPUT", context, spec, QgsWkbTypes.MultiPolygon, utm_crs(river.epsg),
                               "water", "River water")
        shape = qgs_geometry(river.water)
        shape.convertToMultiType()
        self.add_features(sink, [feature(spec, shape, [round(river.water.area, 1), river.islands, river.epsg, index,
                                                       round(found.threshold, 4)])])
        result = {"OUTPUT": dest, "THRESHOLD_USED": found.threshold, "WATER_PIXELS": int(found.water.sum()),
                  "AREA_M2": float(river.water.area)}
        mask_path = self.parameterAsOutputLayer(parameters, "MASK", context) if parameters.get("MASK") else None
        if mask_path:
            write_water_mask(mask_path, found, green.transform, green.crs)
            result["MASK"] = mask_path
        feedback.setProgress(100)
        return result
