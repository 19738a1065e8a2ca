"""QGIS layers to the core's objects (numpy arrays, shapely geometries) and back to features.

Layers are read through QGIS itself: a raster's band as a numpy array with its geotransform, a
polygon layer's features as shapely geometries via WKB. The core then works in the reach's UTM zone.
"""
from __future__ import annotations

import numpy as np
from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsFeature,
    QgsFeatureRequest,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsMapLayerType,
    QgsPointXY,
    QgsProcessingException,
    QgsRectangle,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QVariant

WGS84 = QgsCoordinateReferenceSystem("EPSG:4326")

_DTYPES = {
    Qgis.Byte: np.uint8,
    Qgis.UInt16: np.uint16,
    Qgis.Int16: np.int16,
    Qgis.UInt32: np.uint32,
    Qgis.Int32: np.int32,
    Qgis.Float32: np.float32,
    Qgis.Float64: np.float64,
}


def crs_wkt(crs: QgsCoordinateReferenceSystem) -> str:
    return crs.toWkt(QgsCoordinateReferenceSystem.WKT_PREFERRED)


def utm_crs(epsg: int) -> QgsCoordinateReferenceSystem:
    return QgsCoordinateReferenceSystem(f"EPSG:{int(epsg)}")


# ---------------------------------------------------------------- water layers -> River


def is_raster(layer) -> bool:
    return layer is not None and layer.type() == QgsMapLayerType.RasterLayer


def is_polygon_layer(layer) -> bool:
    return (layer is not None and layer.type() == QgsMapLayerType.VectorLayer
            and QgsWkbTypes.geometryType(layer.wkbType()) == QgsWkbTypes.PolygonGeometry)


def raster_band(layer, band: int = 1, feedback=None):
    """(values as float with NaN for nodata, affine transform) of a raster layer's band, read through QGIS."""
    from affine import Affine

    provider = layer.dataProvider()
    width, height = layer.width(), layer.height()
    if width <= 0 or height <= 0:
        raise QgsProcessingException(f"raster {layer.name()!r} is empty")
    dtype = _DTYPES.get(provider.dataType(band))
    if dtype is None:
        raise QgsProcessingException(
            f"raster {layer.name()!r}: band {band} has data type {provider.dataType(band)}, which RiverCover "
            f"cannot read; give a mask of integers or floats (e.g. Byte, 1 = water)")
    extent = layer.extent()
    block = provider.block(band, extent, width, height)
    if not block.isValid():
        raise QgsProcessingException(f"cannot read raster {layer.name()!r} (band {band})")
    data = np.frombuffer(bytes(block.data()), dtype=dtype).reshape(height, width).astype(float)
    if block.hasNoDataValue():
        data[data == block.noDataValue()] = np.nan
    elif provider.sourceHasNoDataValue(band) and provider.useSourceNoDataValue(band):
        data[data == provider.sourceNoDataValue(band)] = np.nan
    px, py = extent.width() / width, extent.height() / height
    transform = Affine(px, 0.0, extent.xMinimum(), 0.0, -py, extent.yMaximum())
    return data, transform


def river_from_raster(layer, water_values=None, min_area_m2=None, feedback=None, epsg=None):
    """The core's River of a water-mask raster layer (any non-zero value is water unless water_values)."""
    from rivercover_core.errors import RiverCoverError
    from rivercover_core.geo.river import project_to_utm, water_from_array

    if not layer.crs().isValid():
        raise RiverCoverError(f"raster {layer.name()!r} has no CRS; assign one (Layer Properties > Source) first")
    data, transform = raster_band(layer, 1, feedback)
    geom = water_from_array(data, transform, crs_wkt(layer.crs()), water_values, min_area_m2, name=repr(layer.name()))
    return project_to_utm(geom, crs_wkt(layer.crs()), source=layer.source(), epsg=epsg)


def shapely_geometries(layer, feedback=None):
    import shapely

    out = []
    for feature in layer.getFeatures(QgsFeatureRequest().setNoAttributes()):
        if feedback is not None and feedback.isCanceled():
            break
        g = feature.geometry()
        if g is None or g.isEmpty():
            continue
        out.append(shapely.from_wkb(bytes(g.asWkb())))
    return out


def river_from_polygons(layer, feedback=None, epsg=None):
    """The core's River of a polygon layer (all its features, unioned; invalid ones repaired)."""
    import shapely
    from shapely.validation import make_valid

    from rivercover_core.errors import RiverCoverError
    from rivercover_core.geo.river import polygons_of, project_to_utm

    if not layer.crs().isValid():
        raise RiverCoverError(f"layer {layer.name()!r} has no CRS; assign one first")
    geoms = shapely_geometries(layer, feedback)
    invalid = sum(1 for g in geoms if not g.is_valid)
    polys = [p for g in geoms for p in polygons_of(g if g.is_valid else make_valid(g))]
    if not polys:
        raise RiverCoverError(f"layer {layer.name()!r} holds no polygon; give the river as (Multi)Polygon features")
    notes = ([f"{invalid} invalid polygon(s) in {layer.name()} were repaired (make_valid); check the result"]
             if invalid else [])
    return project_to_utm(shapely.union_all(polys), crs_wkt(layer.crs()), source=layer.source(), epsg=epsg,
                          notes=notes)


def river_from_layer(layer, water_values=None, min_area_m2=None, feedback=None, epsg=None):
    """The core's River of a water layer, in the UTM zone of its centre (or in `epsg`)."""
    if is_raster(layer):
        return river_from_raster(layer, water_values, min_area_m2, feedback, epsg)
    if is_polygon_layer(layer):
        return river_from_polygons(layer, feedback, epsg)
    raise QgsProcessingException(
        f"layer {getattr(layer, 'name', lambda: '?')()!r} is neither a raster nor a polygon layer; give a water-mask "
        f"raster or the river as polygons")


# ---------------------------------------------------------------- points


def layer_extent_wgs84(layer, context) -> QgsRectangle:
    tr = QgsCoordinateTransform(layer.crs(), WGS84, context.transformContext())
    return tr.transformBoundingBox(layer.extent())


def point_outside_layer(point: QgsPointXY, layer, context, tolerance_m: float) -> str | None:
    """None if the WGS84 point lies within the layer's extent grown by tolerance_m; else why not."""
    try:
        ext = layer_extent_wgs84(layer, context)
    except Exception:  # a CRS that cannot reach WGS84: leave the check to the core
        return None
    lat = min(89.0, abs(point.y()))
    dlat = tolerance_m / 111_320.0
    dlon = tolerance_m / (111_320.0 * max(0.01, np.cos(np.radians(lat))))
    grown = QgsRectangle(ext.xMinimum() - dlon, ext.yMinimum() - dlat, ext.xMaximum() + dlon, ext.yMaximum() + dlat)
    if grown.contains(point):
        return None
    return (f"({point.x():.6f}, {point.y():.6f} in EPSG:4326) is outside the water layer {layer.name()!r} "
            f"(lon {ext.xMinimum():.5f}..{ext.xMaximum():.5f}, lat {ext.yMinimum():.5f}..{ext.yMaximum():.5f}); "
            f"pick a point on the river")


# ---------------------------------------------------------------- features


def fields(*spec) -> QgsFields:
    """QgsFields from (name, QVariant type) pairs."""
    out = QgsFields()
    for name, kind in spec:
        out.append(QgsField(name, kind))
    return out


def _clean(value):
    if value is None:
        return None
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.floating,)):
        v = float(value)
        return v if np.isfinite(v) else None
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def feature(field_set: QgsFields, geom, attributes) -> QgsFeature:
    f = QgsFeature(field_set)
    if geom is not None:
        f.setGeometry(geom if isinstance(geom, QgsGeometry) else qgs_geometry(geom))
    f.setAttributes([_clean(a) for a in attributes])
    return f


def qgs_geometry(shapely_geom) -> QgsGeometry:
    g = QgsGeometry()
    g.fromWkb(shapely_geom.wkb)
    return g


def polyline(xy) -> QgsGeometry:
    return QgsGeometry.fromPolylineXY([QgsPointXY(float(x), float(y)) for x, y in np.asarray(xy, float)])


def point(xy) -> QgsGeometry:
    return QgsGeometry.fromPointXY(QgsPointXY(float(xy[0]), float(xy[1])))


INT, DOUBLE, STRING, BOOL = QVariant.Int, QVariant.Double, QVariant.String, QVariant.Bool
