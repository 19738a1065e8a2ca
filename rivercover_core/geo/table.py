"""Point tables (CSV with a header) whose columns are found by name: sounding files, ADCP/drifter
measurements. One reader, one message shape for a missing column or an unreadable cell."""
from __future__ import annotations

import csv
import io
import os
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import RiverCoverError

BLANK = ("", "nan", "na", "null")


def normal_header(name: str) -> str:
    """'Depth (m)' -> 'depth', 'Time-Stamp' -> 'time_stamp': a header cell without case, unit or spaces."""
    name = name.strip().lower().lstrip("\ufeff")
    for opener in "([":
        if opener in name:
            name = name[: name.index(opener)]
    return name.strip().replace(" ", "_").replace("-", "_")


@dataclass(frozen=True)
class ColumnTable:
    """The rows of a table and, for each wanted key, the index and header of the column that holds it."""

    path: str
    what: str  # "sounding CSV", "current measurements"
    header: list[str]
    rows: list[list[str]]
    columns: dict[str, int]

    def __contains__(self, key: str) -> bool:
        return key in self.columns

    def name(self, key: str) -> str:
        """The column's header, normalised (tells 'x' from 'lon')."""
        return normal_header(self.header[self.columns[key]])

    def numbers(self, key: str, parse: Callable[[str], float] = float) -> np.ndarray:
        """The column as floats, NaN where a cell is blank; an unreadable cell is an error naming its row."""
        i = self.columns[key]
        out = np.full(len(self.rows), np.nan)
        for k, row in enumerate(self.rows):
            cell = row[i].strip() if i < len(row) else ""
            if cell.lower() in BLANK:
                continue
            try:
                out[k] = parse(cell)
            except ValueError:
                raise RiverCoverError(f"{self.what} {self.path!r}, row {k + 2}: {self.header[i]} is {cell!r}, "
                                      f"not a number") from None
        return out


def read_column_table(path: str, aliases: dict[str, tuple[str, ...]], required: tuple[str, ...], what: str,
                      fix: str) -> ColumnTable:
    """A CSV (comma, semicolon, tab or space separated) whose header names the `aliases` keys; the
    `required` ones must be there. `fix` says what a good file holds, for the messages."""
    if not os.path.exists(path):
        raise RiverCoverError(f"{what} file not found: {path!r}")
    try:
        with open(path, encoding="utf-8-sig", newline="") as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise RiverCoverError(f"cannot read {what} {path!r}: {exc}") from None
    try:
        dialect = csv.Sniffer().sniff(text[:4096], delimiters=",;\t ")
    except csv.Error:
        dialect = csv.excel
    rows = [r for r in csv.reader(io.StringIO(text), dialect) if any(c.strip() for c in r)]
    if len(rows) < 2:
        raise RiverCoverError(f"{what} {path!r} has no data rows; {fix}")
    names = [normal_header(h) for h in rows[0]]
    columns = {}
    for key, accepted in aliases.items():
        hits = [i for i, name in enumerate(names) if name in accepted]
        if hits:
            columns[key] = hits[0]
    missing = [k for k in required if k not in columns]
    if missing:
        raise RiverCoverError(f"{what} {path!r}: no {', '.join(missing)} column in header {rows[0]}; {fix}")
    return ColumnTable(path=path, what=what, header=rows[0], rows=rows[1:], columns=columns)
