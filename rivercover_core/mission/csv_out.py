"""CSV: one row per mission waypoint (WGS84 degrees), as GDAL's CSV driver and QGIS open it: points.

    seq,lat,lon,pass,kind,direction,tie,line

`pass` is the survey pass number (empty off survey lines), `tie` the tie number (ties only, 1 the most
upstream), `line` the name of the line the waypoint is on (names.leg_names: P024, TIE_001, TRANSIT_003).
Two companions beside OUT.csv, written with it (GeoCSV, as GDAL reads it): OUT.csvt types the columns
(lon and lat as CoordX and CoordY, so the layer is a Point layer and the numbers stay numbers) and OUT.prj
holds the CRS, EPSG:4326 (in WKT with its EPSG code, which GDAL and QGIS identify as EPSG:4326; the
ESRI form of the same CRS reads as OGC:CRS84).
"""
from __future__ import annotations

import csv
import io
import os

from pyproj import CRS

from ..model.plan import Plan
from .names import leg_labels
from .thin import Route

# (column, GDAL .csvt type)
COLUMNS = (("seq", "Integer"), ("lat", "CoordY"), ("lon", "CoordX"), ("pass", "Integer"), ("kind", "String"),
           ("direction", "String"), ("tie", "Integer"), ("line", "String"))
HEADER = tuple(name for name, _ in COLUMNS)
WGS84 = 4326


def format_csv(plan: Plan, route: Route) -> str:
    labels = leg_labels(plan.legs)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(HEADER)
    for seq, ((lon, lat), leg_index) in enumerate(zip(plan.to_lonlat(route.xy), route.leg.tolist())):
        leg = labels[leg_index]
        writer.writerow([seq, f"{lat:.9f}", f"{lon:.9f}", _blank(leg["pass_id"]), leg["kind"],
                         leg["direction"] or "", _blank(leg["tie"]), leg["name"]])
    return out.getvalue()


def _blank(value) -> str:
    return "" if value is None else str(value)


def format_csvt() -> str:
    return ",".join(f'"{kind}"' for _, kind in COLUMNS) + "\n"


def format_prj() -> str:
    return CRS.from_epsg(WGS84).to_wkt("WKT1_GDAL") + "\n"


def companion_documents(path: str) -> list[tuple[str, str]]:
    """(path, text) of OUT.csvt and OUT.prj beside OUT.csv."""
    stem = os.path.splitext(str(path))[0]
    return [(stem + ".csvt", format_csvt()), (stem + ".prj", format_prj())]
