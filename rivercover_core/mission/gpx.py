"""GPX 1.1: one <rte> per survey pass or tie line (its thinned waypoints) and the whole route as one <trk>."""
from __future__ import annotations

import xml.etree.ElementTree as ET

from ..coverage.plan import Plan
from .names import leg_names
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
    names = leg_names(plan.legs)
    for number, (index, xy) in enumerate(line_legs(plan, route), start=1):
        _add_route(root, plan, index, xy, number, names[index])
    _add_track(root, plan, route)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _add_route(root: ET.Element, plan: Plan, index: int, xy, number: int, name: str) -> None:
    leg = plan.legs[index]
    rte = ET.SubElement(root, _tag("rte"))
    ET.SubElement(rte, _tag("name")).text = name
    labels = ", ".join(f"{k} {v}" for k, v in (("pass", leg.pass_id), ("cluster", leg.cluster),
                                                ("direction", leg.direction), ("bend", leg.bend)) if v is not None)
    if labels:
        ET.SubElement(rte, _tag("desc")).text = labels
    ET.SubElement(rte, _tag("number")).text = str(number)
    ET.SubElement(rte, _tag("type")).text = "tie" if leg.kind == "tie" else (leg.direction or "survey")
    for lon, lat in plan.to_lonlat(xy):
        ET.SubElement(rte, _tag("rtept"), {"lat": f"{lat:.9f}", "lon": f"{lon:.9f}"})


def _add_track(root: ET.Element, plan: Plan, route: Route) -> None:
    trk = ET.SubElement(root, _tag("trk"))
    ET.SubElement(trk, _tag("name")).text = f"RiverCover {plan.method} route"
    seg = ET.SubElement(trk, _tag("trkseg"))
    for lon, lat in plan.to_lonlat(route.xy):
        ET.SubElement(seg, _tag("trkpt"), {"lat": f"{lat:.9f}", "lon": f"{lon:.9f}"})
