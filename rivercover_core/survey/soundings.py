"""Soundings from what sensors produce, streamed in chunks of metric (x, y, depth) for the QA grid.

Sources, told apart by their first bytes and extension:
- ArduPilot logs (.tlog, .bin): the positioned ranges (survey/logs), or in swath mode the track alone;
- sounding tables (.csv, .tsv, .txt, .xyz): a header naming lon/lat (or x/y, easting/northing with
  --csv-epsg) and depth (or z), or no header and three numbers a row (x y z); comma, semicolon, tab or
  space separated. Read CHUNK rows at a time with numpy's C parser (a row with a blank cell falls back to
  the careful reader, which names a bad row);
- LAS / LAZ point clouds (laspy; LAZ through lazrs): x, y and z in the file's CRS (its header's, else
  --csv-epsg); z is a depth where the points are mostly positive, else an elevation (depth = -z).

Swath mode (the sonar's data stays in its own software): every ping's footprint from the logged track,
the depth raster and the swath angle. A ping every 1 / ping_rate s along the track, `beams` beams at
equal angles across the swath, each landing where a flat bed at the raster's depth under the boat
puts it (d tan(angle)), with the raster's depth there.
"""
from __future__ import annotations

import itertools
import os
from dataclasses import dataclass, field
from typing import Iterator

import numpy as np

from ..errors import RiverCoverError
from ..fileio import first_bytes

CHUNK = 1_000_000  # soundings per chunk: about 24 MB of float64 (x, y, depth)
TABLE_EXTENSIONS = (".csv", ".tsv", ".txt", ".xyz")
LAS_EXTENSIONS = (".las", ".laz")
LOG_EXTENSIONS = (".tlog", ".bin", ".log")
SWATH_BEAMS = 64  # beams a ping in swath mode
PING_RATE = 5.0  # Hz, pings in swath mode


@dataclass(frozen=True)
class SwathMode:
    """Footprints of a multibeam from the track: total swath angle (deg), the depth raster
    (model.sensors.DepthRaster in the grid's CRS), beams a ping and pings a second."""

    angle: float
    raster: object
    beams: int = SWATH_BEAMS
    ping_rate: float = PING_RATE


@dataclass
class SoundingStream:
    """The sources, how to read them, and what was read (filled while streaming)."""

    paths: tuple[str, ...]
    epsg: int  # the grid's metric CRS
    csv_epsg: int | None = None
    log_options: dict = field(default_factory=dict)
    swath: SwathMode | None = None
    chunk: int = CHUNK
    read: int = 0  # soundings streamed so far
    notes: list[str] = field(default_factory=list)
    last_xy: np.ndarray | None = None  # the last logged position of a log source (metres)

    def __iter__(self) -> Iterator[np.ndarray]:
        for path in self.paths:
            for block in self._chunks_of(path):
                block = block[np.all(np.isfinite(block), axis=1)]
                if len(block):
                    self.read += len(block)
                    yield block

    def _chunks_of(self, path: str) -> Iterator[np.ndarray]:
        kind = source_kind(path)
        if self.swath is not None and kind != "log":
            raise RiverCoverError(f"swath mode computes footprints from a log's track; {path!r} is not a .tlog or "
                                  f".bin log (leave --swath-from-track out to read its soundings)")
        if kind == "las":
            return las_chunks(path, self.epsg, self.csv_epsg, self.chunk, self.notes)
        if kind == "table":
            return table_chunks(path, self.epsg, self.csv_epsg, self.chunk)
        return self._log_chunks(path)

    def _log_chunks(self, path: str) -> Iterator[np.ndarray]:
        from .logs import read_log, track_xy

        log = read_log(path, **self.log_options)
        self.notes.extend(log.notes)
        track = track_xy(log.track, self.epsg) if len(log.track) else np.empty((0, 2))
        if len(track):
            self.last_xy = track[-1]
        if self.swath is not None:
            yield from swath_footprints(log.track.time, track, self.swath, self.chunk)
            return
        if not len(log.soundings):
            raise RiverCoverError(f"log {path!r} has no soundings; give the sonar's soundings (a table or LAS file), "
                                  f"or compute footprints from its track with --swath-from-track")
        xy = track_xy(log.soundings, self.epsg)
        block = np.column_stack([xy, log.soundings.depth])
        for i in range(0, len(block), self.chunk):
            yield block[i:i + self.chunk]


def source_kind(path: str) -> str:
    """'log', 'table' or 'las'; one line for a file that is none of them."""
    head = first_bytes(path, "soundings file", "sounding files (.csv, .xyz, .las, .laz, .tlog, .bin)")
    ext = os.path.splitext(path)[1].lower()
    if head == b"LASF":
        return "las"
    if head[:2] == b"\xa3\x95" or ext in (".tlog", ".bin"):
        return "log"
    if ext in TABLE_EXTENSIONS:
        return "table"
    if ext in LAS_EXTENSIONS:
        raise RiverCoverError(f"{path!r} is not a LAS/LAZ file (no LASF signature)")
    raise RiverCoverError(f"{path!r}: unknown soundings format {ext or '(none)'!r}; give .csv/.tsv/.txt/.xyz, "
                          f".las/.laz or an ArduPilot .tlog/.bin")


# ---------------------------------------------------------------- tables


def _header_and_delimiter(path: str) -> tuple[list[str] | None, str | None, int]:
    """(header names or None, delimiter (None: runs of spaces), lines before the data)."""
    from ..geo.table import normal_header

    with open(path, encoding="utf-8-sig", errors="replace") as fh:
        lines = [line for line in itertools.islice(fh, 50)]
    first = next((i for i, line in enumerate(lines) if line.strip() and not line.lstrip().startswith("#")), None)
    if first is None:
        raise RiverCoverError(f"sounding table {path!r} has no rows; give lon, lat, depth (or x y z) rows")
    line = lines[first]
    delimiter = next((d for d in (",", ";", "\t") if d in line), None)
    cells = [c.strip() for c in (line.split(delimiter) if delimiter else line.split())]
    try:
        [float(c) for c in cells if c]
        return None, delimiter, first
    except ValueError:
        return [normal_header(c) for c in cells], delimiter, first + 1


def _columns(path: str, header: list[str] | None, csv_epsg: int | None) -> tuple[tuple[int, int, int], bool]:
    """Column indexes of (x or lon, y or lat, depth) and whether x/y are projected metres."""
    from .logs.soundings_csv import COLUMNS

    if header is None:
        return (0, 1, 2), csv_epsg is not None
    found = {}
    for key in ("lon", "lat", "depth"):
        hits = [i for i, name in enumerate(header) if name in COLUMNS[key] + (("elevation",) if key == "depth" else ())]
        if not hits:
            raise RiverCoverError(f"sounding table {path!r}: no {key} column in its header {header}; name the "
                                  f"columns lon, lat, depth (or x, y, z with --csv-epsg)")
        found[key] = hits[0]
    projected = header[found["lon"]] in ("x", "easting") or header[found["lat"]] in ("y", "northing")
    return (found["lon"], found["lat"], found["depth"]), projected


def table_chunks(path: str, epsg: int, csv_epsg: int | None, chunk: int = CHUNK) -> Iterator[np.ndarray]:
    """(x, y, depth) in EPSG `epsg`, `chunk` rows at a time, of a sounding table."""
    header, delimiter, skip = _header_and_delimiter(path)
    columns, projected = _columns(path, header, csv_epsg)
    elevation = header is not None and header[columns[2]] == "elevation"
    to_grid = None
    with open(path, encoding="utf-8-sig", errors="replace") as fh:
        for _ in range(skip):
            next(fh)
        row = skip
        while True:
            lines = list(itertools.islice(fh, chunk))
            if not lines:
                return
            block = _parse(lines, delimiter, columns, path, row)
            row += len(lines)
            if not len(block):
                continue
            if to_grid is None:
                to_grid = _table_transform(path, block, projected, csv_epsg, epsg)
            x, y = to_grid.transform(block[:, 0], block[:, 1])
            depth = -block[:, 2] if elevation else block[:, 2]
            yield np.column_stack([x, y, depth])


def _parse(lines: list[str], delimiter, columns, path: str, first_row: int) -> np.ndarray:
    try:
        return np.loadtxt(lines, delimiter=delimiter, usecols=columns, comments="#", ndmin=2, dtype=float)
    except ValueError:
        pass
    out = np.full((len(lines), 3), np.nan)
    for k, line in enumerate(lines):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        cells = [c.strip() for c in (line.split(delimiter) if delimiter else line.split())]
        for j, col in enumerate(columns):
            cell = cells[col] if col < len(cells) else ""
            if cell.lower() in ("", "nan", "na", "null"):
                continue
            try:
                out[k, j] = float(cell)
            except ValueError:
                raise RiverCoverError(f"sounding table {path!r}, row {first_row + k + 1}: {cell!r} is not a "
                                      f"number") from None
    return out[np.all(np.isfinite(out), axis=1)]


def _table_transform(path, block, projected: bool, csv_epsg, epsg: int):
    from pyproj import Transformer

    in_degrees = bool(np.all(np.abs(block[:, 0]) <= 180) and np.all(np.abs(block[:, 1]) <= 90))
    if csv_epsg is not None and (projected or not in_degrees):
        return Transformer.from_crs(int(csv_epsg), epsg, always_xy=True)
    if not in_degrees:
        raise RiverCoverError(f"sounding table {path!r}: the coordinates are not WGS84 degrees (lon -180..180, "
                              f"lat -90..90); if they are projected metres give their EPSG code (--csv-epsg)")
    return Transformer.from_crs(4326, epsg, always_xy=True)


# ---------------------------------------------------------------- LAS / LAZ


def las_chunks(path: str, epsg: int, csv_epsg: int | None, chunk: int, notes: list) -> Iterator[np.ndarray]:
    """(x, y, depth) in EPSG `epsg` of a LAS or LAZ point cloud, `chunk` points at a time."""
    try:
        import laspy
    except ImportError:
        raise RiverCoverError("reading LAS/LAZ needs laspy and lazrs: pip install laspy==2.7.0 lazrs==0.8.2") from None
    from pyproj import CRS, Transformer

    try:
        reader = laspy.open(path)
    except Exception as exc:  # laspy's own errors: a truncated or foreign file
        raise RiverCoverError(f"cannot read LAS/LAZ {path!r}: {exc}") from None
    with reader:
        crs = None
        try:
            crs = reader.header.parse_crs()
        except Exception:
            crs = None
        if crs is None and csv_epsg is None:
            raise RiverCoverError(f"LAS/LAZ {path!r} has no CRS in its header; give its EPSG code with --csv-epsg")
        source = CRS.from_epsg(int(csv_epsg)) if crs is None else crs
        to_grid = Transformer.from_crs(source, epsg, always_xy=True)
        sign = None
        try:
            for points in reader.chunk_iterator(chunk):
                x, y, z = (np.asarray(points.x, float), np.asarray(points.y, float), np.asarray(points.z, float))
                if sign is None:
                    sign = 1.0 if np.median(z) >= 0 else -1.0
                    notes.append(f"{os.path.basename(path)}: z read as {'depth' if sign > 0 else 'elevation'} "
                                 f"(depth = {'z' if sign > 0 else '-z'})")
                gx, gy = to_grid.transform(x, y)
                yield np.column_stack([gx, gy, sign * z])
        except laspy.errors.LaspyException as exc:
            raise RiverCoverError(f"cannot read LAS/LAZ {path!r}: {exc}") from None


# ---------------------------------------------------------------- swath mode


def ping_poses(time: np.ndarray, track_xy: np.ndarray, ping_rate: float, max_gap_s: float = 2.0):
    """(positions (P, 2), headings (P,) radians) of pings every 1 / ping_rate s along the track; none in gaps
    between fixes longer than max_gap_s."""
    if len(time) < 2:
        return np.empty((0, 2)), np.empty(0)
    t = np.arange(time[0], time[-1], 1.0 / ping_rate)
    after = np.clip(np.searchsorted(time, t, side="right"), 1, len(time) - 1)
    ok = time[after] - time[after - 1] <= max_gap_s
    x = np.interp(t, time, track_xy[:, 0])
    y = np.interp(t, time, track_xy[:, 1])
    # heading from the track a few fixes either side (GPS noise), per ping
    d = np.gradient(track_xy, axis=0)
    k = 5
    kernel = np.ones(k) / k
    dx = np.convolve(d[:, 0], kernel, mode="same")
    dy = np.convolve(d[:, 1], kernel, mode="same")
    heading = np.arctan2(np.interp(t, time, dy), np.interp(t, time, dx))
    return np.column_stack([x, y])[ok], heading[ok]


def swath_footprints(time, track_xy, mode: SwathMode, chunk: int = CHUNK) -> Iterator[np.ndarray]:
    """Beam footprints (x, y, depth) of pings along the track, chunk by chunk."""
    xy, heading = ping_poses(np.asarray(time, float), np.asarray(track_xy, float), mode.ping_rate)
    if not len(xy):
        return
    angles = np.radians(np.linspace(-mode.angle / 2.0, mode.angle / 2.0, mode.beams))
    per = max(1, chunk // mode.beams)
    for i in range(0, len(xy), per):
        p, h = xy[i:i + per], heading[i:i + per]
        under = mode.raster.at(p)
        across = np.column_stack([-np.sin(h), np.cos(h)])  # left of the heading
        offset = under[:, None] * np.tan(angles)[None, :]  # (pings, beams) metres across
        feet = p[:, None, :] + offset[..., None] * across[:, None, :]
        feet = feet.reshape(-1, 2)
        yield np.column_stack([feet, mode.raster.at(feet)])
