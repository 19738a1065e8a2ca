"""What an option is: its kind, range, flags and QGIS name, how its text is parsed and its value checked
(options.py declares every option with it). Standard library only, as options.py."""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace
from typing import Any

from .errors import RiverCoverError

FLOAT, INT, BOOL, CHOICE, POINT, FLOATS, FILE, OUTPUT, TEXT, POINTS, FILES = (
    "float", "int", "bool", "choice", "point", "floats", "file", "output", "text", "points", "files")

_LONLAT = re.compile(r"^\s*(-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)\s*,\s*(-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)\s*$")


@dataclass(frozen=True)
class Option:
    """One option. `minimum` is inclusive unless `above` (then the value must exceed it)."""

    name: str  # the Python name; the flag is --name-with-dashes, the QGIS parameter NAME_IN_CAPITALS
    kind: str
    help: str
    default: Any = None
    unit: str = ""
    minimum: float | None = None
    above: bool = False
    maximum: float | None = None
    choices: tuple = ()
    required: bool = False
    advanced: bool = False  # QGIS: under "Advanced parameters"
    metavar: str | None = None
    flag: str | None = None  # another command-line flag than --name
    short: str | None = None  # e.g. "-o"
    qgis_name: str | None = None  # another QGIS name than NAME
    positional: bool = False
    extensions: tuple = ()  # FILE / OUTPUT: the extensions a file may have
    group: str = ""
    must: str | None = None  # what the value must be, in words, when the range alone says too little
    cli_only: bool = False  # how a terminal run reports, with a QGIS output of its own instead
    none_words: tuple = ()  # command-line words that mean "no value" (None), e.g. --orientation any
    # QGIS dialog: a short label in the survey's words (the unit is added), the decimal places of a FLOAT
    # (enough that no default or useful value is rounded), and the names the choices are shown by
    label: str = ""
    decimals: int | None = None
    choice_labels: tuple = ()
    aliases: tuple = ()  # other command-line flags that also set it (an older name)

    @property
    def cli_flag(self) -> str:
        return self.flag or "--" + self.name.replace("_", "-")

    @property
    def qgis(self) -> str:
        return self.qgis_name or self.name.upper()

    @property
    def caption(self) -> str:
        """The label (or else the help) with its unit: what a QGIS dialog shows."""
        text = self.label or self.help
        return f"{text} ({self.unit})" if self.unit and self.unit != "1" else text

    @property
    def flags(self) -> tuple[str, ...]:
        """Every command-line flag of the option (-o too)."""
        return tuple(f for f in (self.short, self.cli_flag, *self.aliases) if f)

    def describe_default(self) -> str:
        if self.default is None or self.kind == BOOL:
            return ""
        value = f"{self.default:g}" if isinstance(self.default, float) else str(self.default)
        return f" (default {value}{' ' + self.unit if self.unit and self.unit != '1' else ''})"

    # ------------------------------------------------------------ values

    def parse(self, text: str):
        """A value from its text, as typed on a command line; ValueError with the reason."""
        if self.kind == POINT:
            return parse_lonlat(text)
        if self.kind == POINTS:  # 'lon,lat; lon,lat' (a repeated flag adds more)
            return [parse_lonlat(part) for part in str(text).split(";") if part.strip()]
        if self.kind == FLOATS:
            one = replace(self, kind=FLOAT)
            return [one.parse(part) for part in re.split(r"[,;\s]+", str(text).strip()) if part]
        if self.none_words and str(text).strip().lower() in self.none_words:
            return None
        if self.kind in (FLOAT, INT):
            try:
                value = int(text) if self.kind == INT else float(text)
            except ValueError:
                raise ValueError(f"{text!r} is not a {'whole ' if self.kind == INT else ''}number") from None
            return self.check(value, ValueError, quote=repr(text))
        if self.kind == CHOICE:  # in any case; the choice as declared (ArduPilot's message names are capitals)
            value = {c.lower(): c for c in self.choices}.get(str(text).strip().lower())
            if value is None:
                raise ValueError(f"{text!r} is not one of {', '.join(self.choices)}")
            return value
        return text

    def check(self, value, error=RiverCoverError, quote: str | None = None):
        """The value if it is within range, else `error` naming the option and the range."""
        if value is None or self.kind not in (FLOAT, INT, FLOATS):
            return value
        low_ok = self.minimum is None or (value > self.minimum if self.above else value >= self.minimum)
        high_ok = self.maximum is None or value <= self.maximum
        if math.isfinite(value) and low_ok and high_ok:
            return value
        bounds = []
        if self.minimum is not None:
            bounds.append(f"{'>' if self.above else '>='} {self.minimum:g}")
        if self.maximum is not None:
            bounds.append(f"<= {self.maximum:g}")
        unit = f" {self.unit}" if self.unit and bounds else ""
        what = self.must or f"a finite {'whole number' if self.kind == INT else 'number'} {' and '.join(bounds)}{unit}"
        if error is ValueError:
            raise ValueError(f"{quote or repr(value)} must be {what}")
        raise error(f"{self.cli_flag} must be {what}, not {value!r}")


def parse_lonlat(text: str) -> tuple[float, float]:
    """'LON,LAT' in WGS84 degrees."""
    m = _LONLAT.match(str(text))
    if not m:
        raise ValueError(f"{text!r} is not LON,LAT (e.g. -80.66,33.77)")
    lon, lat = float(m.group(1)), float(m.group(2))
    if not (-180 <= lon <= 180 and -90 <= lat <= 90):
        raise ValueError(f"{text!r} is outside WGS84 (lon -180..180, lat -90..90); give LON,LAT")
    return lon, lat


def with_changes(options: tuple[Option, ...], **changes: dict) -> tuple[Option, ...]:
    """The same options with some fields changed, e.g. with_changes(REACH, upstream={"required": False})."""
    return tuple(replace(o, **changes[o.name]) if o.name in changes else o for o in options)


def by_name(options: tuple[Option, ...]) -> dict[str, Option]:
    return {o.name: o for o in options}
