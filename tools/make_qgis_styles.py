"""Write the QML styles of the QGIS plugin's output layers (resources/styles/*.qml).

Run with a Python that imports QGIS: QT_QPA_PLATFORM=offscreen .venv/bin/python tools/make_qgis_styles.py
The QML files are committed; this script is how they were made (and how to change them); a rerun without a
change writes the same bytes.
"""
from __future__ import annotations

import os
import sys

os.environ.setdefault("QT_HASH_SEED", "0")  # Qt writes XML attributes in hash order: fixed, so a rerun changes nothing
from qgis.core import (  # noqa: E402
    QgsCategorizedSymbolRenderer,
    QgsFillSymbol,
    QgsLineSymbol,
    QgsMarkerLineSymbolLayer,
    QgsMarkerSymbol,
    QgsPalLayerSettings,
    QgsProperty,
    QgsRendererCategory,
    QgsRuleBasedRenderer,
    QgsSingleSymbolRenderer,
    QgsSymbolLayer,
    QgsTextBufferSettings,
    QgsTextFormat,
    QgsVectorLayer,
    QgsVectorLayerSimpleLabeling,
)
from qgis.PyQt.QtGui import QColor, QFont

OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "resources", "styles")

UP_COLOUR, DOWN_COLOUR, ACROSS_COLOUR, TRANSIT_COLOUR = "#1d4ed8", "#dc2626", "#7c3aed", "#6b7280"
TIE_COLOUR = "#d4a017"  # tie (cross) lines: gold, as in the plan pictures (views/render.py)
# the mission parts (waypoints, fences): twelve colours told apart, cycled for more parts; the plugin
# rebuilds the categories for the parts a layer holds when it loads it (qgis_plugin/styles.py)
PART_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf",
                "#bcbd22", "#7f7f7f", "#393b79", "#ad494a")
WAYPOINTS_FROM_SCALE = 25000.0  # waypoints drawn only from 1:25,000 in: at a reach's full extent they hide the passes
LABELS_FROM_SCALE = 10000.0  # their part:item labels from 1:10,000 in


def arrow_line(colour: str, width: float, dashed: bool = False) -> QgsLineSymbol:
    """A line with an arrowhead at its middle pointing the way the boat drives it."""
    line = QgsLineSymbol.createSimple({"color": colour, "width": str(width), "width_unit": "MM",
                                       "capstyle": "round", "joinstyle": "round",
                                       "line_style": "dash" if dashed else "solid"})
    head = QgsMarkerSymbol.createSimple({"name": "filled_arrowhead", "color": colour, "size": str(2.8 + width),
                                         "outline_style": "no"})
    arrows = QgsMarkerLineSymbolLayer(True, 25.0)
    arrows.setPlacement(QgsMarkerLineSymbolLayer.Interval)
    arrows.setIntervalUnit(0)  # millimetres
    arrows.setInterval(25.0)
    arrows.setOffsetAlongLine(12.0)
    arrows.setSubSymbol(head)
    line.appendSymbolLayer(arrows)
    return line


def passes_renderer():
    root = QgsRuleBasedRenderer.Rule(None)
    rules = [
        ("survey, upstream", "\"kind\" = 'survey' AND \"direction\" = 'up'", arrow_line(UP_COLOUR, 0.7)),
        ("survey, downstream", "\"kind\" = 'survey' AND \"direction\" = 'down'", arrow_line(DOWN_COLOUR, 0.7)),
        ("survey, across", "\"kind\" = 'survey' AND (\"direction\" IS NULL OR \"direction\" NOT IN ('up', 'down'))",
         arrow_line(ACROSS_COLOUR, 0.6)),
        ("tie line", "\"kind\" = 'tie'", arrow_line(TIE_COLOUR, 0.7)),
        ("transit", "\"kind\" = 'transit'", arrow_line(TRANSIT_COLOUR, 0.4, dashed=True)),
    ]
    for label, expression, symbol in rules:
        root.appendChild(QgsRuleBasedRenderer.Rule(symbol, 0, 0, expression, label))
    return QgsRuleBasedRenderer(root)


def text_format(size: float, colour: str = "#111111") -> QgsTextFormat:
    fmt = QgsTextFormat()
    fmt.setFont(QFont("Sans Serif"))
    fmt.setSize(size)
    fmt.setColor(QColor(colour))
    buffer = QgsTextBufferSettings()
    buffer.setEnabled(True)
    buffer.setSize(0.8)
    buffer.setColor(QColor("white"))
    fmt.setBuffer(buffer)
    return fmt


def labels(expression: str, size: float, is_expression: bool = False, placement=None, distance: float = 1.2,
           zoomed_in_from: float = 0.0):
    """Labels of a field or expression; with zoomed_in_from (a scale denominator), only from that scale in."""
    s = QgsPalLayerSettings()
    if zoomed_in_from:
        s.scaleVisibility = True
        s.minimumScale = zoomed_in_from
    s.fieldName = expression
    s.isExpression = is_expression
    s.setFormat(text_format(size))
    s.placement = QgsPalLayerSettings.OrderedPositionsAroundPoint if placement is None else placement
    s.dist = distance
    s.enabled = True
    return QgsVectorLayerSimpleLabeling(s)


def categorized(field: str, cats) -> QgsCategorizedSymbolRenderer:
    return QgsCategorizedSymbolRenderer(field, [QgsRendererCategory(v, sym, label) for v, sym, label in cats])


def layer(geometry: str, fields: str) -> QgsVectorLayer:
    lyr = QgsVectorLayer(f"{geometry}?crs=EPSG:32617&{fields}", "style", "memory")
    assert lyr.isValid()
    return lyr


def save(lyr: QgsVectorLayer, name: str) -> None:
    path = os.path.join(OUT, f"{name}.qml")
    message, ok = lyr.saveNamedStyle(path)
    if not ok:
        raise SystemExit(f"cannot write {path}: {message}")
    print(path)


def main() -> int:
    from qgis.testing import start_app

    start_app()
    os.makedirs(OUT, exist_ok=True)

    lyr = layer("LineString", "field=seq:integer&field=kind:string&field=direction:string&field=pass_id:integer")
    lyr.setRenderer(passes_renderer())
    save(lyr, "passes")

    lyr = layer("LineString", "field=name:string&field=s_m:double&field=length_m:double")
    lyr.setRenderer(QgsSingleSymbolRenderer(arrow_line(TIE_COLOUR, 0.8)))
    lyr.setLabeling(labels("name", 7.0, placement=QgsPalLayerSettings.Line))
    lyr.setLabelsEnabled(True)
    save(lyr, "ties")

    # waypoints coloured by their mission part, labelled part:item (the item number in that part's mission),
    # drawn from 1:25,000 in and labelled from 1:10,000 in (thousands of them otherwise)
    lyr = layer("Point", "field=mission:integer&field=item:integer&field=label:string&field=file:string"
                         "&field=kind:string")
    lyr.setRenderer(categorized("mission", [
        (k + 1, QgsMarkerSymbol.createSimple({"name": "circle", "color": colour, "outline_color": "#1f2937",
                                              "size": "1.8", "outline_width": "0.25"}), f"part {k + 1}")
        for k, colour in enumerate(PART_COLOURS)]))
    lyr.setScaleBasedVisibility(True)
    lyr.setMinimumScale(WAYPOINTS_FROM_SCALE)
    lyr.setMaximumScale(0.0)
    lyr.setLabeling(labels("label", 7.0, zoomed_in_from=LABELS_FROM_SCALE))
    lyr.setLabelsEnabled(True)
    save(lyr, "waypoints")

    # each mission part's fence in its part's colour: the inclusion polygon tinted, island exclusions hatched
    lyr = layer("Polygon", "field=mission:integer&field=file:string&field=kind:string")
    cats = []
    for k, colour in enumerate(PART_COLOURS):
        fill = QgsFillSymbol.createSimple({"color": colour, "outline_color": colour, "outline_width": "0.8",
                                           "style": "solid"})
        fill.symbolLayer(0).setDataDefinedProperty(QgsSymbolLayer.PropertyFillStyle, QgsProperty.fromExpression(
            "CASE WHEN \"kind\" = 'exclusion' THEN 'b_diagonal' ELSE 'solid' END"))
        fill.symbolLayer(0).setDataDefinedProperty(QgsSymbolLayer.PropertyFillColor, QgsProperty.fromExpression(
            f"CASE WHEN \"kind\" = 'exclusion' THEN '{colour}' ELSE '{colour}26' END"))  # 15% for the inclusion
        cats.append((k + 1, fill, f"part {k + 1} fence"))
    lyr.setRenderer(categorized("mission", cats))
    save(lyr, "fences")

    # the launch point and the reach's ends, each its own marker, labelled
    lyr = layer("Point", "field=role:string")
    lyr.setRenderer(categorized("role", [
        ("launch", QgsMarkerSymbol.createSimple({"name": "triangle", "color": "#111827", "outline_color": "#ffffff",
                                                 "size": "4.5", "outline_width": "0.4"}), "launch point"),
        ("upstream end", QgsMarkerSymbol.createSimple({"name": "circle", "color": "#15803d",
                                                       "outline_color": "#ffffff", "size": "4.0",
                                                       "outline_width": "0.4"}), "upstream end"),
        ("downstream end", QgsMarkerSymbol.createSimple({"name": "circle", "color": "#b91c1c",
                                                         "outline_color": "#ffffff", "size": "4.0",
                                                         "outline_width": "0.4"}), "downstream end"),
    ]))
    lyr.setLabeling(labels("role", 8.0))
    lyr.setLabelsEnabled(True)
    save(lyr, "ends")

    # centreline: colour and width from the river's width, scaled to this layer's own range
    lyr = layer("LineString", "field=s:double&field=width:double&field=curvature:double")
    line = QgsLineSymbol.createSimple({"color": "#2563eb", "width": "0.8", "capstyle": "round"})
    sl = line.symbolLayer(0)
    sl.setDataDefinedProperty(QgsSymbolLayer.PropertyStrokeColor, QgsProperty.fromExpression(
        "ramp_color('Spectral', scale_linear(\"width\", minimum(\"width\"), maximum(\"width\"), 0, 1))"))
    sl.setDataDefinedProperty(QgsSymbolLayer.PropertyStrokeWidth, QgsProperty.fromExpression(
        "scale_linear(\"width\", minimum(\"width\"), maximum(\"width\"), 0.4, 2.0)"))
    lyr.setRenderer(QgsSingleSymbolRenderer(line))
    save(lyr, "centreline")

    lyr = layer("LineString", "field=side:string")
    lyr.setRenderer(categorized("side", [
        ("left", QgsLineSymbol.createSimple({"color": "#15803d", "width": "0.6"}), "left bank"),
        ("right", QgsLineSymbol.createSimple({"color": "#92400e", "width": "0.6"}), "right bank"),
    ]))
    save(lyr, "banks")

    lyr = layer("MultiPolygon", "field=cluster:integer&field=passes:integer&field=width_m:double")
    fill = QgsFillSymbol.createSimple({"color": "#93c5fd", "outline_color": "#1e3a8a", "outline_width": "0.3"})
    fill.setOpacity(0.55)
    fill.symbolLayer(0).setDataDefinedProperty(QgsSymbolLayer.PropertyFillColor, QgsProperty.fromExpression(
        "ramp_color('Blues', scale_linear(\"passes\", minimum(\"passes\"), maximum(\"passes\") + 1, 0.2, 0.9))"))
    lyr.setRenderer(QgsSingleSymbolRenderer(fill))
    lyr.setLabeling(labels("'cluster ' || \"cluster\" || ': ' || \"passes\" || ' passes'", 8.0, True,
                           QgsPalLayerSettings.OverPoint, 0.0))
    lyr.setLabelsEnabled(True)
    save(lyr, "clusters")

    lyr = layer("Point", "field=side:string&field=s:double&field=label:string")
    lyr.setRenderer(categorized("label", [
        ("inner", QgsMarkerSymbol.createSimple({"name": "triangle", "color": "#f97316", "size": "2.6"}), "inner bend"),
        ("outer", QgsMarkerSymbol.createSimple({"name": "square", "color": "#7c3aed", "size": "2.2"}), "outer bend"),
        ("straight", QgsMarkerSymbol.createSimple({"name": "circle", "color": "#9ca3af", "size": "1.4"}), "straight"),
    ]))
    save(lyr, "vertices")

    lyr = layer("MultiPolygon", "field=area_m2:double&field=islands:integer")
    lyr.setRenderer(QgsSingleSymbolRenderer(QgsFillSymbol.createSimple(
        {"color": "#a5d8ff", "outline_color": "#1c7ed6", "outline_width": "0.4"})))
    save(lyr, "water")

    lyr = layer("MultiPolygon", "field=area_m2:double&field=min_depth_m:double")  # water too shallow to plan
    lyr.setRenderer(QgsSingleSymbolRenderer(QgsFillSymbol.createSimple(
        {"color": "#e8d9a8", "outline_color": "#b08d3c", "outline_width": "0.3"})))
    save(lyr, "shallow")

    # survey results: the track, the soundings by depth, the passes by cross-track error, swath and gaps
    lyr = layer("LineString", "field=piece:integer")
    lyr.setRenderer(QgsSingleSymbolRenderer(QgsLineSymbol.createSimple({"color": "#111827", "width": "0.35"})))
    save(lyr, "track")

    lyr = layer("Point", "field=depth_m:double&field=time:double")
    dot = QgsMarkerSymbol.createSimple({"name": "circle", "color": "#2563eb", "size": "1.2", "outline_style": "no"})
    dot.symbolLayer(0).setDataDefinedProperty(QgsSymbolLayer.PropertyFillColor, QgsProperty.fromExpression(
        "ramp_color('Viridis', scale_linear(\"depth_m\", minimum(\"depth_m\"), maximum(\"depth_m\"), 1, 0))"))
    lyr.setRenderer(QgsSingleSymbolRenderer(dot))
    save(lyr, "soundings")

    lyr = layer("LineString", "field=pass_id:integer&field=cross_track_p95_m:double&field=completion:double")
    line = QgsLineSymbol.createSimple({"color": "#16a34a", "width": "1.0", "capstyle": "round"})
    line.symbolLayer(0).setDataDefinedProperty(QgsSymbolLayer.PropertyStrokeColor, QgsProperty.fromExpression(
        "ramp_color('RdYlGn', 1 - scale_linear(coalesce(\"cross_track_p95_m\", 1e9), 0, 5, 0, 1))"))
    lyr.setRenderer(QgsSingleSymbolRenderer(line))
    lyr.setLabeling(labels("'pass ' || \"pass_id\" || ': ' || format_number(100 * coalesce(\"completion\", 0), 0) "
                           "|| '%'", 7.0, True, QgsPalLayerSettings.Line, 1.0))
    lyr.setLabelsEnabled(True)
    save(lyr, "report_passes")

    lyr = layer("MultiPolygon", "field=area_m2:double")
    fill = QgsFillSymbol.createSimple({"color": "#86efac", "outline_style": "no"})
    fill.setOpacity(0.45)
    lyr.setRenderer(QgsSingleSymbolRenderer(fill))
    save(lyr, "swath")

    lyr = layer("MultiPolygon", "field=rank:integer&field=area_m2:double")
    lyr.setRenderer(QgsSingleSymbolRenderer(QgsFillSymbol.createSimple(
        {"color": "#ef4444", "outline_color": "#7f1d1d", "outline_width": "0.3"})))
    save(lyr, "gaps")

    # QA: holidays red, labelled with their name and area; the grid by sounding count (band 1)
    lyr = layer("MultiPolygon", "field=name:string&field=area_m2:double&field=nodes:integer&field=depth_m:double")
    fill = QgsFillSymbol.createSimple({"color": "#dc2626", "outline_color": "#7f1d1d", "outline_width": "0.4"})
    fill.setOpacity(0.7)
    lyr.setRenderer(QgsSingleSymbolRenderer(fill))
    lyr.setLabeling(labels("\"name\" || ' ' || format_number(\"area_m2\", 0) || ' m²'", 7.0, True,
                           QgsPalLayerSettings.OverPoint, 0.0))
    lyr.setLabelsEnabled(True)
    save(lyr, "holidays")
    save_qa_grid_style()
    return 0


def save_qa_grid_style() -> None:
    """The QA GeoTIFF: band 1 (soundings per node) in classes, grey empty, orange under 5, greens from 5 up."""
    import tempfile

    import numpy as np
    import rasterio
    from qgis.core import QgsColorRampShader, QgsRasterLayer, QgsRasterShader, QgsSingleBandPseudoColorRenderer

    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "qa.tif")
        with rasterio.open(path, "w", driver="GTiff", width=4, height=4, count=4, dtype="float32", crs="EPSG:32617",
                           transform=rasterio.transform.from_origin(500000, 3700000, 1, 1), nodata=-9999) as ds:
            ds.write(np.arange(64, dtype="float32").reshape(4, 4, 4))
        lyr = QgsRasterLayer(path, "qa")
        assert lyr.isValid()
        ramp = QgsColorRampShader(0.0, 50.0, None, QgsColorRampShader.Discrete)
        classes = [(0.5, "#9ca3af", "no sounding"), (4.5, "#f59e0b", "1-4 soundings"), (9.5, "#86efac", "5-9"),
                   (19.5, "#22c55e", "10-19"), (float("inf"), "#15803d", "20 or more")]
        ramp.setColorRampItemList([QgsColorRampShader.ColorRampItem(v, QColor(c), label) for v, c, label in classes])
        shader = QgsRasterShader()
        shader.setRasterShaderFunction(ramp)
        lyr.setRenderer(QgsSingleBandPseudoColorRenderer(lyr.dataProvider(), 1, shader))
        target = os.path.join(OUT, "qa_grid.qml")
        message, ok = lyr.saveNamedStyle(target)
        if not ok:
            raise SystemExit(f"cannot write {target}: {message}")
        print(target)


if __name__ == "__main__":
    sys.exit(main())
