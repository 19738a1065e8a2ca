"""A current that turns with the tide: a tidal stream at the reach's downstream end, carried up the reach.

The stream is a series `time,speed_m_s[,level_m]` (ISO 8601 UTC times, increasing; positive = flood,
flowing upstream) or a sum of harmonic constituents. Up the reach it travels at a celerity c (m/s) and
loses a share `decay` of its amplitude by the upstream end, linearly in the distance d from the downstream
end: tide(s, t) = (1 - decay d / L) speed(t - d / c), with d = L - s (s is the chainage from the upstream
end). Across the channel it is shaped like the river's own current: continuity (faster where the river is
narrow) and the Manning lateral profile of `GeometricCurrent`, without the bend term (the IPS bank excess
is lagged upstream of the bend for a downstream flow and does not hold for the flood). The velocity at a
point is the river's steady current plus that profile times tide(s, t), against the channel's downstream
tangent for a flood.

Times are seconds since 1970-01-01T00:00Z (floats) throughout.
"""
from __future__ import annotations

import csv
import math
import os
from dataclasses import dataclass, field
from datetime import datetime, timezone

import numpy as np

from ..errors import RiverCoverError

FLOOD_UP = -1.0  # a positive (flood) stream flows against the channel's downstream tangent


# ---------------------------------------------------------------- times


def parse_time(text: str, what: str = "time") -> float:
    """Seconds since the epoch of an ISO 8601 time; UTC unless it names its offset."""
    raw = str(text).strip()
    try:
        when = datetime.fromisoformat(raw.replace("z", "Z"))
    except ValueError:
        raise RiverCoverError(f"{what} {raw!r} is not an ISO 8601 time; write it as 2027-03-01T06:00Z") from None
    if when.tzinfo is None:
        when = when.replace(tzinfo=timezone.utc)
    return when.timestamp()


def iso(seconds: float) -> str:
    """ISO 8601 UTC to the second, e.g. 2027-03-01T06:00:00Z."""
    return datetime.fromtimestamp(round(float(seconds)), tz=timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def parse_window(text: str) -> tuple[float, float]:
    """A window `ISO/ISO` as (first, last) seconds; the last must not be before the first."""
    parts = str(text).split("/")
    if len(parts) != 2 or not all(p.strip() for p in parts):
        raise RiverCoverError(f"--start-window {text!r} must be two ISO 8601 times joined by '/', "
                              "e.g. 2027-03-01T00:00Z/2027-03-01T12:25Z")
    first, last = parse_time(parts[0], "--start-window start"), parse_time(parts[1], "--start-window end")
    if last < first:
        raise RiverCoverError(f"--start-window ends ({iso(last)}) before it starts ({iso(first)}); give the earlier "
                              "time first")
    return first, last


def hours(seconds: float) -> str:
    return f"{seconds / 3600.0:.2f} h"


# ---------------------------------------------------------------- the stream at the downstream end


@dataclass(frozen=True, eq=False)
class TideSeries:
    """A tidal stream (m/s, + flood) sampled at increasing times, linear between samples."""

    time: np.ndarray  # (K,) seconds since the epoch
    speed: np.ndarray  # (K,) m/s
    level: np.ndarray | None = None  # (K,) m, the water level if given
    source: str = ""

    @property
    def first(self) -> float:
        return float(self.time[0])

    @property
    def last(self) -> float:
        return float(self.time[-1])

    def speed_at(self, t) -> np.ndarray:
        return np.interp(np.asarray(t, float), self.time, self.speed)

    def level_at(self, t) -> np.ndarray | None:
        return None if self.level is None else np.interp(np.asarray(t, float), self.time, self.level)

    def describe(self) -> dict:
        out = {"source": self.source, "first": iso(self.first), "last": iso(self.last), "samples": int(len(self.time)),
               "max_flood_m_s": round(float(self.speed.max()), 3), "max_ebb_m_s": round(float(-self.speed.min()), 3)}
        if self.level is not None:
            out["level_range_m"] = [round(float(self.level.min()), 3), round(float(self.level.max()), 3)]
        return out


@dataclass(frozen=True)
class Constituent:
    """A harmonic constituent: speed amplitude (m/s), period (h) and phase lag (degrees) at the epoch."""

    name: str
    period_h: float
    amplitude: float
    phase_deg: float = 0.0


PERIODS_H = {"M2": 12.4206012, "S2": 12.0, "N2": 12.65834751, "K2": 11.96723606, "K1": 23.93447213,
             "O1": 25.81933871, "P1": 24.06588766, "Q1": 26.868350, "M4": 6.210300601, "MS4": 6.103339275}


def parse_constituents(text: str) -> tuple[float, tuple[Constituent, ...]]:
    """`EPOCH;NAME:AMP:PHASE;...` (NAME one of M2, S2, N2, K2, K1, O1, P1, Q1, M4, MS4 or a period in hours;
    AMP m/s, + flood; PHASE degrees): speed(t) = sum AMP cos(2 pi (t - EPOCH) / PERIOD - PHASE)."""
    parts = [p.strip() for p in str(text).split(";") if p.strip()]
    fix = "write it as EPOCH;NAME:AMP:PHASE;..., e.g. 2027-03-01T00:00Z;M2:0.8:0;S2:0.25:0"
    if len(parts) < 2:
        raise RiverCoverError(f"--tide-constituents {text!r} needs an epoch and at least one constituent; {fix}")
    epoch = parse_time(parts[0], "--tide-constituents epoch")
    out = []
    for part in parts[1:]:
        bits = part.split(":")
        if len(bits) not in (2, 3):
            raise RiverCoverError(f"--tide-constituents: {part!r} is not NAME:AMP:PHASE; {fix}")
        name = bits[0].strip().upper()
        try:
            period = PERIODS_H[name] if name in PERIODS_H else float(bits[0])
            amp, phase = float(bits[1]), float(bits[2]) if len(bits) == 3 else 0.0
        except ValueError:
            raise RiverCoverError(f"--tide-constituents: {part!r}: the name must be one of {', '.join(PERIODS_H)} "
                                  f"or a period in hours, the amplitude and phase numbers; {fix}") from None
        if not (period > 0 and math.isfinite(amp) and math.isfinite(phase)):
            raise RiverCoverError(f"--tide-constituents: {part!r} needs a positive period and finite numbers; {fix}")
        out.append(Constituent(name, period, amp, phase))
    return epoch, tuple(out)


@dataclass(frozen=True, eq=False)
class TideHarmonics:
    """A stream from harmonic constituents: defined at every time."""

    epoch: float
    constituents: tuple[Constituent, ...]
    level: None = None
    source: str = "harmonics"
    first: float = -math.inf
    last: float = math.inf

    def speed_at(self, t) -> np.ndarray:
        t = np.asarray(t, float) - self.epoch
        out = np.zeros_like(t)
        for c in self.constituents:
            out = out + c.amplitude * np.cos(2.0 * np.pi * t / (c.period_h * 3600.0) - np.radians(c.phase_deg))
        return out

    def level_at(self, t) -> None:
        return None

    def describe(self) -> dict:
        return {"source": "harmonics", "epoch": iso(self.epoch),
                "constituents": [{"name": c.name, "period_h": c.period_h, "amplitude_m_s": c.amplitude,
                                  "phase_deg": c.phase_deg} for c in self.constituents]}


TIME_NAMES, SPEED_NAMES, LEVEL_NAMES = ("time", "datetime", "timestamp", "utc"), ("speed_m_s", "speed"), ("level_m", "level")


def read_tide(path: str) -> TideSeries:
    """A TideSeries from a CSV with a header: time (ISO 8601 UTC), speed_m_s (+ flood) and optionally level_m."""
    fix = "give a CSV with columns time (ISO 8601 UTC), speed_m_s (+ flood) and optionally level_m"
    if not os.path.exists(path):
        raise RiverCoverError(f"tide series not found: {path!r}")
    with open(path, newline="", encoding="utf-8-sig") as f:
        rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    if len(rows) < 3:
        raise RiverCoverError(f"tide series {path!r} has {max(len(rows) - 1, 0)} row(s); it needs at least two; {fix}")
    header = [h.strip().lower() for h in rows[0]]

    def column(names, required=True):
        for name in names:
            if name in header:
                return header.index(name)
        if required:
            raise RiverCoverError(f"tide series {path!r} has no {names[0]} column (it has {', '.join(header)}); {fix}")
        return None

    it, isp, il = column(TIME_NAMES), column(SPEED_NAMES), column(LEVEL_NAMES, required=False)
    times, speeds, levels = [], [], []
    for line, row in enumerate(rows[1:], start=2):
        try:
            times.append(parse_time(row[it], f"{path!r} line {line}: time"))
            speeds.append(float(row[isp]))
            if il is not None:
                levels.append(float(row[il]))
        except (IndexError, ValueError):
            raise RiverCoverError(f"tide series {path!r} line {line}: {','.join(row)!r} is not a time and numbers; "
                                  f"{fix}") from None
    t, v = np.array(times), np.array(speeds)
    if not np.isfinite(v).all() or (il is not None and not np.isfinite(levels).all()):
        raise RiverCoverError(f"tide series {path!r} holds a missing or infinite value; {fix}")
    back = np.flatnonzero(np.diff(t) <= 0)
    if len(back):
        i = int(back[0])
        raise RiverCoverError(f"tide series {path!r}: the times do not increase at line {i + 3} ({iso(t[i + 1])} after "
                              f"{iso(t[i])}); sort the rows by time and drop repeated times")
    return TideSeries(time=t, speed=v, level=np.array(levels) if il is not None else None, source=path)


# ---------------------------------------------------------------- the stream up the reach


def tide_shape(channel, depth: float | None = None):
    """The tide's velocity per m/s of stream at the downstream end's section mean: continuity and the lateral
    profile of the river's current, along the downstream tangent."""
    from .currents import DEPTH, GeometricCurrent

    return GeometricCurrent(channel, mean_speed=1.0, depth=depth or DEPTH, gamma=0.0, omega=0.0)


@dataclass(frozen=True, eq=False)
class TidalCurrent:
    """The river's steady current plus the tidal stream carried up the reach (see the module's text)."""

    channel: object
    river: object  # a steady CurrentModel
    stream: object  # TideSeries | TideHarmonics
    celerity: float = 8.0  # m/s up the reach
    decay: float = 0.0  # share of the amplitude lost by the upstream end
    shape: object = None  # a GeometricCurrent at 1 m/s (default tide_shape(channel))
    start: float | None = None  # when the survey starts (--start-time)
    window: tuple[float, float] | None = None  # or the window the best start is chosen in (--start-window)
    warnings: tuple[str, ...] = field(default=())

    def __post_init__(self):
        if not (math.isfinite(self.celerity) and self.celerity > 0):
            raise RiverCoverError(f"--tide-celerity must be > 0 m/s, not {self.celerity}")
        if not (0.0 <= self.decay < 1.0):
            raise RiverCoverError(f"--tide-decay must be in [0, 1) (the share lost by the upstream end), not {self.decay}")
        if self.shape is None:
            object.__setattr__(self, "shape", tide_shape(self.channel))
        object.__setattr__(self, "warnings", tuple(getattr(self.river, "warnings", ())) + tuple(self.warnings))

    # what the steady simulator asks of a current: the field at the series' start is not meaningful, so the
    # steady face is the river's alone
    def velocity(self, xy) -> np.ndarray:
        return self.river.velocity(xy)

    def lag_and_gain(self, xy) -> tuple[np.ndarray, np.ndarray]:
        """Seconds the stream takes from the downstream end to each point, and its share of the amplitude there."""
        s, _ = self.channel.to_sn(np.asarray(xy, float).reshape(-1, 2))
        length = float(self.channel.length)
        d = np.clip(float(self.channel.s[-1]) - s, 0.0, length)
        return d / self.celerity, 1.0 - self.decay * d / max(length, 1e-9)

    def prepared(self, xy) -> "PreparedTide":
        """Everything about fixed points that does not change in time (one look-up of each model)."""
        p = np.asarray(xy, float).reshape(-1, 2)
        lag, gain = self.lag_and_gain(p)
        return PreparedTide(river=self.river.velocity(p), shape=FLOOD_UP * self.shape.velocity(p), lag=lag,
                            gain=gain, stream=self.stream)

    def velocity_at(self, xy, t) -> np.ndarray:
        return self.prepared(xy).velocity(np.broadcast_to(np.asarray(t, float), (len(np.asarray(xy).reshape(-1, 2)),)))

    def check_covers(self, start: float, end: float) -> None:
        """The series must run from the survey's start to its end. (Up the reach the stream is read up to
        L / celerity earlier; before the series' first sample it holds its first value.)"""
        s = self.stream
        if start < s.first - 1e-6 or end > s.last + 1e-6:
            raise RiverCoverError(
                f"the tide series {os.path.basename(s.source)} runs {iso(s.first)} to {iso(s.last)} but the survey "
                f"from {iso(start)} takes about {hours(end - start)}, until {iso(end)}; give a series that runs until then "
                f"or an earlier start")

    def check_start(self, start: float, what: str = "--start-time") -> None:
        s = self.stream
        if not (s.first <= start <= s.last):
            raise RiverCoverError(f"{what} {iso(start)} is outside the tide series ({iso(s.first)} to {iso(s.last)}); "
                                  "give a start within it")

    def describe(self) -> dict:
        return {**self.river.describe(), "tide": {**self.stream.describe(), "celerity_m_s": self.celerity,
                                                  "decay": self.decay}}


@dataclass(frozen=True, eq=False)
class PreparedTide:
    """The tidal current at fixed points: river (N, 2) + shape (N, 2) x gain x stream(t - lag)."""

    river: np.ndarray
    shape: np.ndarray
    lag: np.ndarray
    gain: np.ndarray
    stream: object

    def tide_speed(self, t) -> np.ndarray:
        return self.gain * self.stream.speed_at(np.asarray(t, float) - self.lag)

    def velocity(self, t) -> np.ndarray:
        return self.river + self.shape * self.tide_speed(t)[:, None]


GRAVITY = 9.81


def default_celerity(depth: float) -> float:
    """A shallow-water wave's speed sqrt(g H), m/s."""
    return math.sqrt(GRAVITY * depth)


def start_and_window(model, values) -> tuple[float | None, tuple[float, float] | None]:
    """--start-time and --start-window of `values` as seconds, each within what times `model` (a tide or a
    current field: its check_start); at most one of them."""
    start_text, window_text = getattr(values, "start_time", None), getattr(values, "start_window", None)
    if start_text and window_text:
        raise RiverCoverError("give either --start-time or --start-window, not both")
    window = parse_window(window_text) if window_text else None
    if window:
        model.check_start(window[0], "--start-window start")
        model.check_start(window[1], "--start-window end")
    start = parse_time(start_text, "--start-time") if start_text else None
    if start is not None:
        model.check_start(start)
    return start, window


def tidal_current(channel, river, values):
    """The TidalCurrent the options ask for (--tide or --tide-constituents, --tide-celerity, --tide-decay,
    --start-time or --start-window); the steady `river` itself without a tide."""
    from .currents import DEPTH

    tide, constituents = getattr(values, "tide", None), getattr(values, "tide_constituents", None)
    start_text, window_text = getattr(values, "start_time", None), getattr(values, "start_window", None)
    if not (tide or constituents):
        if start_text or window_text:
            raise RiverCoverError("--start-time and --start-window time the survey in a tide; give --tide too")
        return river
    if tide and constituents:
        raise RiverCoverError("give either --tide (a series) or --tide-constituents, not both")
    stream = read_tide(tide) if tide else TideHarmonics(*parse_constituents(constituents))
    depth = getattr(values, "depth", None) or DEPTH
    celerity = getattr(values, "tide_celerity", None) or default_celerity(depth)
    model = TidalCurrent(channel=channel, river=river, stream=stream, celerity=float(celerity),
                         decay=float(getattr(values, "tide_decay", None) or 0.0), shape=tide_shape(channel, depth))
    start, window = start_and_window(model, values)
    if start is None and window is None:
        if not math.isfinite(stream.first):
            raise RiverCoverError("--tide-constituents needs --start-time or --start-window (when the survey starts)")
        start = math.ceil((stream.first + channel.length / celerity) / 60.0) * 60.0
    object.__setattr__(model, "start", start)
    object.__setattr__(model, "window", window)
    return model

