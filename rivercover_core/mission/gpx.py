"""GPX 1.1: one <rte> per survey pass or tie line (its thinned waypoints) and the whole route as one <trk>.

A route's <name> is the line's name in every format (names.leg_names: P024, P024_a, TIE_001); its
<desc> says "pass 24, cluster 2, direction up" for a survey line and "tie 1" for a tie (ties have a
series of their own, 1 the most upstream)."""
from __future__ import annotations

import xml.etree.ElementTree as ET

from ..model.plan import TIE, Plan
from .names import leg_labels
from .thin import Route, line_legs

GPX_NS = "http://www.topografix.com/GPX/1/1"
_XSI = "http://www.w3.org/2001/XMLSchema-instance"
_SCHEMA = f"{GPX_NS} http://www.topografix.com/GPX/1/1/gpx.xsd"


def _tag(name: str) -> str:
    return f"{{{GPX_NS}}}{name}"


def format_gpx(plan: Plan, route: Route) -> str:
    ET.register_namespace("", GPX_NS)
    root = ET.Element(_tag("gpx"), {"version": "1.1", "creator": "RiverCover", f"{{{_XSI}}}schemaLocation": _SCHEMA})
    metadata = ET.SubElement(root, _tag("metadata"))
    ET.SubElement(metadata, _tag("name")).text = f"RiverCover {plan.method} plan"
    ET.SubElement(metadata, _tag("desc")).text = (
        f"{plan.pass_count} survey passes in {len(plan.passes)} survey legs, spacing {plan.spacing:g} m, "
        f"{plan.length / 1000:.3f} km")
    labels = leg_labels(plan.legs)
    for number, (index, xy) in enumerate(line_legs(plan, route), start=1):
        _add_route(root, plan, xy, number, labels[index])
    _add_track(root, plan, route)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _add_route(root: ET.Element, plan: Plan, xy, number: int, labels: dict) -> None:
    rte = ET.SubElement(root, _tag("rte"))
    ET.SubElement(rte, _tag("name")).text = labels["name"]
    desc = ", ".join(f"{word} {labels[key]}" for word, key in (("pass", "pass_id"), ("tie", "tie"), ("cluster", "cluster"),
                                                               ("direction", "direction"), ("bend", "bend"))
                     if labels[key] is not None)
    if desc:
        ET.SubElement(rte, _tag("desc")).text = desc
    ET.SubElement(rte, _tag("number")).text = str(number)
    ET.SubElement(rte, _tag("type")).text = TIE if labels["kind"] == TIE else (labels["direction"] or "survey")
    for lon, lat in plan.to_lonlat(xy):
        ET.SubElement(rte, _tag("rtept"), {"lat": f"{lat:.9f}", "lon": f"{lon:.9f}"})


def _add_track(root: ET.Element, plan: Plan, route: Route) -> None:
    trk = ET.SubElement(root, _tag("trk"))
    ET.SubElement(trk, _tag("name")).text = f"RiverCover {plan.method} route"
    seg = ET.SubElement(trk, _tag("trkseg"))
    for lon, lat in plan.to_lonlat(route.xy):
        ET.SubElement(seg, _tag("trkpt"), {"lat": f"{lat:.9f}", "lon": f"{lon:.9f}"})
