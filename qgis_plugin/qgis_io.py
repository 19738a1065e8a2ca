"""QGIS layers to the core's objects (numpy arrays, shapely geometries) and back to features.

Layers are read through QGIS itself: a raster's band as a numpy array with its geotransform, a
polygon layer's features as shapely geometries via WKB. The core then works in the reach's UTM zone.
"""
from __future__ import annotations

import os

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


def layer_path(layer) -> str:
    """The file a layer is read from ('' for a memory layer, a database or a web service)."""
    if layer is None:
        return ""
    from qgis.core import QgsProviderRegistry

    path = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source()).get("path") or ""
    return path if path and os.path.isfile(path) else ""


GEOMETRY_WORDS = {QgsWkbTypes.PointGeometry: "points", QgsWkbTypes.LineGeometry: "lines",
                  QgsWkbTypes.PolygonGeometry: "polygons", QgsWkbTypes.NullGeometry: "no geometry",
                  QgsWkbTypes.UnknownGeometry: "mixed geometries"}


def _sublayers(path: str) -> list:
    from qgis.core import QgsProviderRegistry

    try:
        return [d for d in QgsProviderRegistry.instance().querySublayers(path) if d.type() == QgsMapLayerType.VectorLayer]
    except Exception:  # a provider that cannot list the file: no sublayers to choose from
        return []


def _geometry_counts(layer) -> dict:
    """Features of each geometry type in a vector layer (a mixed layer holds several)."""
    counts: dict = {}
    for f in layer.getFeatures(QgsFeatureRequest().setNoAttributes()):
        g = f.geometry()
        if g is not None and not g.isEmpty():
            kind = QgsWkbTypes.geometryType(g.wkbType())
            counts[kind] = counts.get(kind, 0) + 1
    return counts


def water_layer_of(layer, given, name: str = "WATER"):
    """(the raster or polygon layer to read the water from, a note on what was chosen or None) for the
    WATER parameter's `layer` (`given`: what the user gave; `name`: how messages name the parameter).

    A file of several layers opened without a layer name (QGIS takes its first: `survey.gpkg` holding
    lines before the river's polygons) gives its one polygon layer, with a note; with several polygon
    layers, or none, a RiverCoverError lists the layers with the `|layername=` to give. A layer mixing
    geometry types, or one of lines or points, is refused with what it holds and the fix."""
    from rivercover_core.errors import RiverCoverError

    if layer is None or not layer.isValid():
        raise RiverCoverError(f"{name}: cannot open {given!r} as a raster or polygon layer; give a water-mask "
                              f"GeoTIFF or the river's polygons (.geojson, .gpkg, .shp)")
    if is_raster(layer):
        return layer, None
    path = layer_path(layer)
    from qgis.core import QgsProviderRegistry

    sublayer = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source()).get("layerName")
    shown = f"{sublayer!r} of {os.path.basename(path)}" if sublayer and path else repr(layer.name())
    named = "layername=" in layer.source() or "layerid=" in layer.source()
    sublayers = _sublayers(path) if path and not named else []
    if len(sublayers) > 1:
        listed = ", ".join(f"{d.name()} ({GEOMETRY_WORDS.get(QgsWkbTypes.geometryType(d.wkbType()), 'mixed')})"
                           for d in sublayers)
        polygons = [d for d in sublayers if QgsWkbTypes.geometryType(d.wkbType()) == QgsWkbTypes.PolygonGeometry]
        if len(polygons) == 1:
            from qgis.core import QgsVectorLayer

            chosen = QgsVectorLayer(polygons[0].uri(), polygons[0].name(), polygons[0].providerKey())
            if chosen.isValid():
                return chosen, (f"{os.path.basename(path)} holds the layers {listed}: the water is read from its "
                                f"polygon layer {polygons[0].name()!r} (give {os.path.basename(path)}|layername="
                                f"{polygons[0].name()} to name it)")
        example = f"{os.path.basename(path)}|layername={(polygons or sublayers)[0].name()}"
        raise RiverCoverError(f"{name}: {os.path.basename(path)} holds the layers {listed} and no layer was named; "
                              f"give the river's polygon layer by its name, e.g. {example!r}")
    if is_polygon_layer(layer):
        return layer, None
    if layer.type() != QgsMapLayerType.VectorLayer:
        raise RiverCoverError(f"{name}: layer {layer.name()!r} is neither a raster nor a polygon layer; give a "
                              f"water-mask GeoTIFF or the river's polygons")
    counts = _geometry_counts(layer)
    held = ", ".join(f"{n} {GEOMETRY_WORDS.get(k, 'other')}" for k, n in sorted(counts.items()))
    if counts.get(QgsWkbTypes.PolygonGeometry) and len(counts) > 1:
        source = layer.source().split("|geometrytype=")[0]
        raise RiverCoverError(f"{name}: layer {shown} mixes geometry types ({held}) and QGIS reads it as "
                              f"{GEOMETRY_WORDS.get(QgsWkbTypes.geometryType(layer.wkbType()), 'mixed geometries')};"
                              f" give its polygons alone, as '{source}|geometrytype=Polygon', or save them as a "
                              f"polygon layer")
    raise RiverCoverError(f"{name}: layer {shown} holds {held or 'no geometry'}, not the river's polygons; "
                          f"give a water-mask GeoTIFF or a polygon layer of the river")


class QgisRasterBand:
    """A raster layer's band as the core's RasterSource: read by pixel window through QGIS's provider,
    nodata masked."""

    def __init__(self, layer, band: int = 1):
        from affine import Affine
        from pyproj import CRS

        self.layer, self.band, self.name = layer, band, repr(layer.name())
        self.provider = layer.dataProvider()
        self.width, self.height = layer.width(), layer.height()
        if self.width <= 0 or self.height <= 0:
            raise QgsProcessingException(f"raster {layer.name()!r} is empty")
        self.dtype = _DTYPES.get(self.provider.dataType(band))
        if self.dtype is None:
            raise QgsProcessingException(
                f"raster {layer.name()!r}: band {band} has data type {self.provider.dataType(band)}, which RiverCover "
                f"cannot read; give a mask of integers or floats (e.g. Byte, 1 = water)")
        extent = layer.extent()
        px, py = extent.width() / self.width, extent.height() / self.height
        self.transform = Affine(px, 0.0, extent.xMinimum(), 0.0, -py, extent.yMaximum())
        self.crs = CRS.from_user_input(crs_wkt(layer.crs())) if layer.crs().isValid() else None

    def read(self, window) -> np.ma.MaskedArray:
        t = self.transform
        x0, y1 = t * (window.col, window.row)
        x1, y0 = t * (window.col + window.width, window.row + window.height)
        block = self.provider.block(self.band, QgsRectangle(x0, y0, x1, y1), window.width, window.height)
        if not block.isValid():
            raise QgsProcessingException(f"cannot read raster {self.layer.name()!r} (band {self.band})")
        data = np.frombuffer(bytes(block.data()), dtype=self.dtype).reshape(window.height, window.width)
        nodata = np.zeros(data.shape, bool)
        if block.hasNoDataValue():
            nodata = data == block.noDataValue()
        elif self.provider.sourceHasNoDataValue(self.band) and self.provider.useSourceNoDataValue(self.band):
            nodata = data == self.provider.sourceNoDataValue(self.band)
        return np.ma.masked_array(data, mask=nodata)


def raster_band(layer, band: int = 1, feedback=None):
    """(values as float with NaN for nodata, affine transform) of a raster layer's whole band, read through QGIS."""
    from rivercover_core.geo.window import Window

    source = QgisRasterBand(layer, band)
    values = source.read(Window(0, 0, source.width, source.height))
    return np.ma.filled(values.astype(float), np.nan), source.transform


def river_from_raster(layer, water_values=None, min_area_m2=None, feedback=None, epsg=None, around=None,
                      water_min=None):
    """The core's River of a water-mask raster layer (any non-zero value is water unless water_values or
    water_min); with `around` (the core's ReachPoints) only the window round the reach is read."""
    from dataclasses import replace

    from rivercover_core.errors import RiverCoverError
    from rivercover_core.geo.river import WaterRule, project_to_utm, water_polygons
    from rivercover_core.geo.window import reach_window, whole_raster

    if not layer.crs().isValid():
        raise RiverCoverError(f"raster {layer.name()!r} has no CRS; assign one (Layer Properties > Source) first")
    rule = WaterRule(tuple(water_values) if water_values else None, water_min)
    source = QgisRasterBand(layer, 1)
    read = reach_window(source, around, rule.water) if around else whole_raster(source, rule.water)
    geom = water_polygons(read.water, source.transform, source.crs, rule, min_area_m2, name=source.name,
                          offset=(read.window.col, read.window.row))
    river = project_to_utm(geom, crs_wkt(layer.crs()), source=layer.source(), epsg=epsg, notes=read.notes)
    return replace(river, water_rule=rule.describe(), window=read.window)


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


def river_from_polygons(layer, feedback=None, epsg=None, around=None):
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
    river = project_to_utm(shapely.union_all(polys), crs_wkt(layer.crs()), source=layer.source(), epsg=epsg,
                           notes=notes)
    return bodies_of_the_reach(river, around) if around else river


def bodies_of_the_reach(river, around):
    """The river with only the water bodies a reach point (an end, the launch) lies on or, within the snap
    tolerance, is nearest to; the others left out with a note. The core keeps every body within the snap
    tolerance of a point (geo.river.bodies_at), so a pond 144 m off the Tarauaca beside its downstream end
    counted in its water and shaped its first fence; for a raster it keeps the water nearest each end
    (geo.window.end_components), as here."""
    from dataclasses import replace

    import shapely

    from rivercover_core.geo.river import polygons_of

    bodies = polygons_of(river.water)
    if len(bodies) < 2:
        return river
    points = shapely.points(river.from_lonlat(around.all))
    distance = shapely.distance(np.asarray(bodies, dtype=object)[:, None], points[None, :])
    near = distance.min(axis=0) <= around.snap_tolerance_m
    keep = sorted(set(distance.argmin(axis=0)[near].tolist()))
    if not keep or len(keep) == len(bodies):  # nothing to leave out, or let the channel say which end is on land
        return river
    kept = shapely.union_all([bodies[k] for k in keep])
    dropped = [b for k, b in enumerate(bodies) if k not in keep]
    note = (f"kept the water the reach's ends and launch point are on ({kept.area / 1e6:.3f} km²); left out "
            f"{len(dropped)} water bod{'y' if len(dropped) == 1 else 'ies'} not connected to it "
            f"({sum(b.area for b in dropped) / 1e6:.3f} km²)")
    return replace(river, water=kept, warnings=river.warnings + (note,))


def river_from_layer(layer, water_values=None, min_area_m2=None, feedback=None, epsg=None, around=None,
                     water_min=None):
    """The core's River of a water layer, in the UTM zone of its centre (or in `epsg`); `around` (the
    reach's ReachPoints) reads a raster only round the reach and keeps the polygons at its ends."""
    if is_raster(layer):
        return river_from_raster(layer, water_values, min_area_m2, feedback, epsg, around, water_min)
    if is_polygon_layer(layer):
        return river_from_polygons(layer, feedback, epsg, around)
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
