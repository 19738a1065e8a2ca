"""KML 2.2: the launch point, a "Survey" folder with one styled LineString per pass (coloured by
direction), a "Ties" folder (TIE_001, ...) and a "Transit" folder with the transit legs, each with its labels as ExtendedData.

The labels are typed SchemaData of one <Schema> (seq, pass_id, tie, cluster int; length_m double), so that
GDAL and QGIS read numbers as numbers, not text. Placemark names are unique (names.leg_names).
The Document's children follow the order of the OGC KML 2.2 schema (ogckml22.xsd, DocumentType):
name, description, the Styles (AbstractStyleSelectorGroup of AbstractFeatureType), then the Schema,
then the features; strict readers (fastkml) refuse a Style after the Schema."""
from __future__ import annotations

import xml.etree.ElementTree as ET

from ..model.plan import SURVEY, TIE, TRANSIT, Plan
from .names import leg_labels
from .thin import Route

KML_NS = "http://www.opengis.net/kml/2.2"

SCHEMA_ID = "rivercover_leg"
# (field, KML SimpleField type) of every leg's ExtendedData
FIELDS = (("seq", "int"), ("kind", "string"), ("pass_id", "int"), ("tie", "int"), ("cluster", "int"),
          ("direction", "string"), ("bend", "string"), ("length_m", "double"))

# KML colours are aabbggrr.
STYLES = {
    "survey-up": ("ffd77800", 3.0),  # blue: against the flow
    "survey-down": ("ff3caa28", 3.0),  # green: with the flow
    "survey-across": ("ff0080ff", 3.0),  # orange: across the channel
    "tie": ("ff00d7ff", 3.0),  # gold: tie lines across the channel
    "transit": ("b4a0a0a0", 1.5),  # translucent grey
}


def _tag(name: str) -> str:
    return f"{{{KML_NS}}}{name}"


def _text(parent: ET.Element, name: str, value) -> ET.Element:
    element = ET.SubElement(parent, _tag(name))
    element.text = str(value)
    return element


def format_kml(plan: Plan, route: Route) -> str:
    ET.register_namespace("", KML_NS)
    root = ET.Element(_tag("kml"))
    doc = ET.SubElement(root, _tag("Document"))
    _text(doc, "name", f"RiverCover {plan.method} plan")
    _text(doc, "description", f"{plan.pass_count} survey passes in {len(plan.passes)} survey legs, spacing "
                              f"{plan.spacing:g} m, {plan.length / 1000:.3f} km, EPSG:{plan.epsg}")
    for style_id, (colour, width) in STYLES.items():  # the KML 2.2 schema: Styles before the Schema
        _add_line_style(doc, style_id, colour, width)
    _add_schema(doc)
    _add_launch_point(doc, plan)
    folders = {SURVEY: _folder(doc, "Survey"), **({TIE: _folder(doc, "Ties")} if plan.ties else {}),
               TRANSIT: _folder(doc, "Transit")}
    for index, labels in enumerate(leg_labels(plan.legs)):
        _add_leg(folders.get(plan.legs[index].kind, folders[TRANSIT]), plan, index, route.legs_xy[index], labels)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _add_schema(doc: ET.Element) -> None:
    schema = ET.SubElement(doc, _tag("Schema"), {"name": SCHEMA_ID, "id": SCHEMA_ID})
    for name, kind in FIELDS:
        ET.SubElement(schema, _tag("SimpleField"), {"name": name, "type": kind})


def _add_line_style(doc: ET.Element, style_id: str, colour: str, width: float) -> None:
    style = ET.SubElement(doc, _tag("Style"), {"id": style_id})
    line = ET.SubElement(style, _tag("LineStyle"))
    _text(line, "color", colour)
    _text(line, "width", f"{width:g}")


def _folder(doc: ET.Element, name: str) -> ET.Element:
    folder = ET.SubElement(doc, _tag("Folder"))
    _text(folder, "name", name)
    return folder


def _add_launch_point(doc: ET.Element, plan: Plan) -> None:
    lon, lat = plan.to_lonlat(plan.start)
    placemark = ET.SubElement(doc, _tag("Placemark"))
    _text(placemark, "name", "launch")
    point = ET.SubElement(placemark, _tag("Point"))
    _text(point, "coordinates", f"{lon:.9f},{lat:.9f},0")


def _style_of(leg) -> str:
    if leg.kind in (TRANSIT, TIE):
        return leg.kind
    return {"up": "survey-up", "down": "survey-down"}.get(leg.direction, "survey-across")


def _add_leg(folder: ET.Element, plan: Plan, index: int, xy, labels: dict) -> None:
    leg = plan.legs[index]
    placemark = ET.SubElement(folder, _tag("Placemark"))
    _text(placemark, "name", labels["name"])
    _text(placemark, "styleUrl", f"#{_style_of(leg)}")
    data = ET.SubElement(ET.SubElement(placemark, _tag("ExtendedData")), _tag("SchemaData"),
                         {"schemaUrl": f"#{SCHEMA_ID}"})
    values = {"seq": index, **labels, "length_m": round(leg.length, 3)}
    for key, _ in FIELDS:
        value = values[key]
        if value is not None:
            _text(data, "SimpleData", value).set("name", key)
    line = ET.SubElement(placemark, _tag("LineString"))
    _text(line, "tessellate", 1)
    _text(line, "coordinates", " ".join(f"{lon:.9f},{lat:.9f},0" for lon, lat in plan.to_lonlat(xy)))
