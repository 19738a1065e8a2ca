"""QGC WPL 110 (`.waypoints`): the plain-text mission format of Mission Planner, MAVProxy and QGC.

One tab-separated line per item: seq, current, frame, command, param1..4, lat, lon, alt, autocontinue.
Positions are written with 9 decimals (pymavlink's own writer keeps only 6, about 10 cm).
"""
from __future__ import annotations

from ..errors import RiverCoverError
from .items import MissionItem

HEADER = "QGC WPL 110"
_COLUMNS = 12


def format_waypoints(items: list[MissionItem]) -> str:
    lines = [HEADER]
    for seq, item in enumerate(items):
        p1, p2, p3, p4 = item.params
        lines.append("\t".join([
            str(seq), "1" if seq == 0 else "0", str(item.frame), str(item.command),
            f"{p1:.8f}", f"{p2:.8f}", f"{p3:.8f}", f"{p4:.8f}",
            f"{item.lat:.9f}", f"{item.lon:.9f}", f"{item.alt:.6f}", "1" if item.autocontinue else "0",
        ]))
    return "\n".join(lines) + "\n"


def read_waypoints(path: str) -> list[MissionItem]:
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except FileNotFoundError:
        raise RiverCoverError(f"mission file not found: {path!r}") from None
    return parse_waypoints(text, source=repr(path))


def parse_waypoints(text: str, source: str = "mission") -> list[MissionItem]:
    lines = text.splitlines()
    if not lines or lines[0].strip() != HEADER:
        raise RiverCoverError(f"{source} is not a '{HEADER}' mission file (first line must be '{HEADER}')")
    items = []
    for number, line in enumerate(lines[1:], start=2):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        items.append(_parse_line(line, number, expected_seq=len(items), source=source))
    if not items:
        raise RiverCoverError(f"{source} holds no mission items")
    return items


def _parse_line(line: str, number: int, expected_seq: int, source: str) -> MissionItem:
    fields = line.split()
    if len(fields) != _COLUMNS:
        raise RiverCoverError(f"{source} line {number}: expected {_COLUMNS} tab-separated values, got {len(fields)}")
    try:
        seq, _current, frame, command = (int(v) for v in fields[:4])
        p1, p2, p3, p4, lat, lon, alt = (float(v) for v in fields[4:11])
        autocontinue = int(fields[11])
    except ValueError as exc:
        raise RiverCoverError(f"{source} line {number}: {exc}") from None
    if seq != expected_seq:
        raise RiverCoverError(f"{source} line {number}: item number {seq} where {expected_seq} was expected")
    return MissionItem(command=command, frame=frame, params=(p1, p2, p3, p4),
                       lat=lat, lon=lon, alt=alt, autocontinue=bool(autocontinue))
