"""GeoJSON (WGS84): the saved-plan document of plan.py (legs with their attributes, loadable by
read_plan) plus one Point feature per mission waypoint, properties {"kind": "waypoint", ...}.

Every leg feature carries its `name` (names.leg_names: P024, P024_a, TIE_001, TRANSIT_003), the name
of the same line in the LNW, GPX and KML files, so GIS layers join to the sonar's lines; ties have
their own `tie` number and no `pass_id`. read_plan ignores the names (plans saved before had none)."""
from __future__ import annotations

import json

import numpy as np

from ..model.plan import Plan, plan_to_geojson
from .names import leg_labels
from .thin import Route

WAYPOINT = "waypoint"


def geojson_document(plan: Plan, route: Route) -> dict:
    doc = plan_to_geojson(plan)
    labels = leg_labels(plan.legs)
    for feature in doc["features"]:
        properties = feature["properties"]
        if "seq" in properties:  # a leg (the shallow-water polygon has no seq)
            feature["properties"] = {"seq": properties["seq"], "name": labels[properties["seq"]]["name"],
                                     **properties}
    doc["features"].extend(waypoint_features(plan, route, labels))
    return doc


def waypoint_features(plan: Plan, route: Route, labels: list[dict]) -> list[dict]:
    lonlat = np.round(plan.to_lonlat(route.xy), 9).tolist()
    features = []
    for seq, (position, leg_index) in enumerate(zip(lonlat, route.leg.tolist())):
        leg = labels[leg_index]
        features.append({
            "type": "Feature",
            "properties": {"kind": WAYPOINT, "seq": seq, "leg": leg_index, "line": leg["name"], "leg_kind": leg["kind"],
                           "pass_id": leg["pass_id"], "tie": leg["tie"], "direction": leg["direction"]},
            "geometry": {"type": "Point", "coordinates": position},
        })
    return features


def format_geojson(plan: Plan, route: Route) -> str:
    return json.dumps(geojson_document(plan, route), indent=1) + "\n"
