"""HYPACK planned line file (`.lnw`): one line per survey pass or tie (TIE_001, ...), in projected metres.

    LNS <number of lines>
    LIN <number of points>        one block per line
    PTS <easting> <northing>      one per point
    LNN <line name>
    EOL

The file has no place for the coordinate system, so it goes beside it: `OUT.lnw.prj` holds the
plan's UTM CRS as ESRI WKT. Not `OUT.prj`: GDAL's CSV and other drivers claim a same-named `.prj`
for a same-named `OUT.csv` beside it (which would then get UTM). Line names are unique
(names.leg_names: P024, P024_a, ...): HYPACK names its raw files after them. The reader skips
records it does not know (HYPACK writes more kinds than these) and takes the EPSG code from the
companion (`OUT.lnw.prj`, or `OUT.prj` of files written before, unless that one is in degrees: then it
is the CRS of an `OUT.csv` beside it, EPSG:4326, and not the line file's).
"""
from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
from pyproj import CRS

from ..errors import RiverCoverError
from ..model.plan import Plan
from .names import leg_names
from .thin import Route, line_legs


@dataclass(frozen=True)
class PlannedLine:
    name: str
    xy: np.ndarray  # (N, 2) easting, northing in metres


@dataclass(frozen=True)
class LineFile:
    lines: list[PlannedLine]
    epsg: int | None  # from the .prj companion, None if there is none


def companion_path(path: str) -> str:
    """OUT.lnw -> OUT.lnw.prj (a name no GIS reader takes for another file)."""
    return str(path) + ".prj"


def _old_companion_path(path: str) -> str:
    return os.path.splitext(path)[0] + ".prj"


def planned_lines(plan: Plan, route: Route) -> list[PlannedLine]:
    names = leg_names(plan.legs)
    return [PlannedLine(names[index], xy) for index, xy in line_legs(plan, route)]


def format_lnw(lines: list[PlannedLine]) -> str:
    out = [f"LNS {len(lines)}"]
    for line in lines:
        out.append(f"LIN {len(line.xy)}")
        out.extend(f"PTS {e:.3f} {n:.3f}" for e, n in line.xy)
        out.append(f"LNN {line.name}")
        out.append("EOL")
    return "\n".join(out) + "\n"


def format_prj(epsg: int) -> str:
    return CRS.from_epsg(epsg).to_wkt("WKT1_ESRI") + "\n"


def read_lnw(path: str) -> LineFile:
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            text = fh.read()
    except FileNotFoundError:
        raise RiverCoverError(f"line file not found: {path!r}") from None
    companion = next((p for p in (companion_path(path), _old_companion_path(path)) if os.path.exists(p)),
                     companion_path(path))
    crs = _read_companion_crs(companion)
    if crs is not None and crs.is_geographic and companion == _old_companion_path(path):
        crs = None  # a CSV's OUT.prj beside OUT.lnw: the line file is in metres
    return LineFile(parse_lnw(text, source=repr(path)), None if crs is None else crs.to_epsg())


def parse_lnw(text: str, source: str = "line file") -> list[PlannedLine]:
    records = [ln.split(None, 1) for ln in text.splitlines() if ln.strip()]
    if not records or records[0][0].upper() != "LNS":
        raise RiverCoverError(f"{source} is not a HYPACK line file (it must start with 'LNS <count>')")
    declared = _count(records[0], source)
    lines, i = [], 1
    while i < len(records):
        if records[i][0].upper() == "LIN":
            line, i = _parse_block(records, i, source)
            lines.append(line)
        else:
            i += 1
    if len(lines) != declared:
        raise RiverCoverError(f"{source}: LNS says {declared} lines but the file holds {len(lines)}")
    return lines


def _parse_block(records: list[list[str]], i: int, source: str) -> tuple[PlannedLine, int]:
    expected = _count(records[i], source)
    points, name, i = [], None, i + 1
    while i < len(records) and records[i][0].upper() != "EOL":
        key = records[i][0].upper()
        if key == "PTS":
            points.append(_point(records[i], source))
        elif key == "LNN":
            name = records[i][1].strip() if len(records[i]) > 1 else ""
        elif key == "LIN":
            break
        i += 1
    if i >= len(records) or records[i][0].upper() != "EOL":
        raise RiverCoverError(f"{source}: line {name or len(points)} has no EOL")
    if len(points) != expected:
        raise RiverCoverError(f"{source}: line {name!r} declares {expected} points but has {len(points)}")
    return PlannedLine(name or "", np.array(points, dtype=float).reshape(-1, 2)), i + 1


def _count(record: list[str], source: str) -> int:
    try:
        return int(record[1].split()[0])
    except (IndexError, ValueError):
        raise RiverCoverError(f"{source}: '{' '.join(record)}' needs a count") from None


def _point(record: list[str], source: str) -> tuple[float, float]:
    try:
        easting, northing = (float(v) for v in record[1].split()[:2])
    except (IndexError, ValueError):
        raise RiverCoverError(f"{source}: '{' '.join(record)}' is not 'PTS easting northing'") from None
    return easting, northing


def _read_companion_crs(path: str) -> CRS | None:
    try:
        with open(path, encoding="utf-8") as fh:
            return CRS.from_wkt(fh.read())
    except FileNotFoundError:
        return None
    except Exception as exc:  # pyproj.exceptions.CRSError and friends
        raise RiverCoverError(f"{path!r} is not a readable projection file ({exc})") from None
