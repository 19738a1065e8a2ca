"""GeoJSON (WGS84): the saved-plan document of plan.py (legs with their attributes, loadable by
read_plan) plus one Point feature per mission waypoint, properties {"kind": "waypoint", ...}."""
from __future__ import annotations

import json

import numpy as np

from ..coverage.plan import Plan, plan_to_geojson
from .thin import Route

WAYPOINT = "waypoint"


def geojson_document(plan: Plan, route: Route) -> dict:
    doc = plan_to_geojson(plan)
    doc["features"].extend(waypoint_features(plan, route))
    return doc


def waypoint_features(plan: Plan, route: Route) -> list[dict]:
    lonlat = np.round(plan.to_lonlat(route.xy), 9).tolist()
    features = []
    for seq, (position, leg_index) in enumerate(zip(lonlat, route.leg.tolist())):
        leg = plan.legs[leg_index]
        features.append({
            "type": "Feature",
            "properties": {"kind": WAYPOINT, "seq": seq, "leg": leg_index, "leg_kind": leg.kind,
                           "pass_id": leg.pass_id, "direction": leg.direction},
            "geometry": {"type": "Point", "coordinates": position},
        })
    return features


def format_geojson(plan: Plan, route: Route) -> str:
    return json.dumps(geojson_document(plan, route), indent=1) + "\n"
