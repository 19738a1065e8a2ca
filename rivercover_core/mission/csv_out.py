"""CSV: one row per mission waypoint, header seq,lat,lon,pass,kind,direction (WGS84 degrees)."""
from __future__ import annotations

import csv
import io

from ..coverage.plan import Plan
from .thin import Route

HEADER = ("seq", "lat", "lon", "pass", "kind", "direction")


def format_csv(plan: Plan, route: Route) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(HEADER)
    for seq, ((lon, lat), leg_index) in enumerate(zip(plan.to_lonlat(route.xy), route.leg.tolist())):
        leg = plan.legs[leg_index]
        writer.writerow([seq, f"{lat:.9f}", f"{lon:.9f}", "" if leg.pass_id is None else leg.pass_id,
                         leg.kind, leg.direction or ""])
    return out.getvalue()
