"""A fake survey run for the log, report and depth-map tests and the depth benchmark.

A synthetic meandering reach with a known bathymetry and its own (s, n) frame; a plan of passes
along it; the vehicle driving that plan with GPS noise; a sonar with noise and dropouts; and
writers of what a real run leaves behind: a MAVLink telemetry log (.tlog, written with pymavlink),
a DataFlash log (.bin, written record by record in the DataFlash format) and a sounding CSV.
"""
from __future__ import annotations

import struct
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import shapely
from scipy.spatial import cKDTree

from rivercover_core.model.channel import project_on_centreline
from rivercover_core.model.plan import DOWN, SURVEY, TRANSIT, UP, Leg, Plan
from rivercover_core.geo.river import River

EPSG = 32617  # UTM 17N (the Congaree's zone)
ORIGIN = (500_000.0, 3_740_000.0)
UNIX_START = 1_700_000_000.0  # receive time of the first message, UNIX seconds
BOOT_AT_START = 73.25  # autopilot uptime when the run starts, seconds
SIGMA = 0.8  # GPS noise of the noisy survey, metres (per axis)
SPEED = 1.5  # its vehicle speed, m/s


# ---------------------------------------------------------------- the reach


@dataclass(frozen=True)
class SyntheticReach:
    """A channel of constant width around a centreline sampled every ~1 m (downstream order)."""

    xy: np.ndarray
    width: float
    epsg: int = EPSG

    @cached_property
    def s(self) -> np.ndarray:
        return np.r_[0.0, np.cumsum(np.hypot(*np.diff(self.xy, axis=0).T))]

    @property
    def length(self) -> float:
        return float(self.s[-1])

    @cached_property
    def normal(self) -> np.ndarray:
        d = np.gradient(self.xy, self.s, axis=0)
        t = d / np.hypot(*d.T)[:, None]
        return np.column_stack([-t[:, 1], t[:, 0]])

    @cached_property
    def _tree(self) -> cKDTree:
        return cKDTree(self.xy)

    def to_sn(self, xy) -> tuple[np.ndarray, np.ndarray]:
        """Chainage and signed offset (left of downstream positive); beyond the ends, on their extensions."""
        return project_on_centreline(xy, self.xy, self.s, self.normal, self._tree, extend_ends=True)

    def to_xy(self, s, n) -> np.ndarray:
        s, n = np.asarray(s, float), np.asarray(n, float)
        x = np.interp(s, self.s, self.xy[:, 0]) + n * np.interp(s, self.s, self.normal[:, 0])
        y = np.interp(s, self.s, self.xy[:, 1]) + n * np.interp(s, self.s, self.normal[:, 1])
        return np.stack([x, y], axis=-1)

    @cached_property
    def water(self) -> shapely.Polygon:
        return shapely.LineString(self.xy).buffer(self.width / 2, cap_style="flat", quad_segs=16)

    @cached_property
    def river(self) -> River:
        return River(water=self.water, epsg=self.epsg, source="synthetic reach")

    def depth_sn(self, s, n) -> np.ndarray:
        """The true bed: deepest mid-channel, pools every 250 m, a thalweg swinging bank to bank."""
        s, n = np.asarray(s, float), np.asarray(n, float)
        u = np.clip(2.0 * n / self.width, -1.0, 1.0)
        return 1.0 + 3.0 * (1 - u**2) * (0.8 + 0.2 * np.sin(2 * np.pi * s / 250.0)) \
            + 0.5 * u * np.sin(2 * np.pi * s / 400.0)

    def depth_at(self, xy) -> np.ndarray:
        return self.depth_sn(*self.to_sn(xy))


def make_reach(length: float = 600.0, width: float = 60.0, amplitude: float = 40.0,
               wavelength: float = 600.0, epsg: int = EPSG, origin=ORIGIN) -> SyntheticReach:
    """A sinusoidal reach about `length` m long down the x axis (amplitude 0: straight)."""
    x = np.linspace(0.0, length, int(np.ceil(length)) + 1)
    y = amplitude * np.sin(2 * np.pi * x / wavelength)
    return SyntheticReach(xy=np.column_stack([x + origin[0], y + origin[1]]), width=width, epsg=epsg)


def boustrophedon_plan(reach: SyntheticReach, spacing: float = 15.0, end_margin: float = 10.0,
                       step: float = 5.0) -> Plan:
    """Passes along the channel every `spacing` across it, driven alternately down and up, joined by
    short transits at the ends; from a launch point at the upstream end and back."""
    count = int(np.floor(reach.width / spacing))
    offsets = -reach.width / 2 + spacing / 2 + spacing * np.arange(count)
    s_line = np.linspace(end_margin, reach.length - end_margin,
                         int(np.ceil((reach.length - 2 * end_margin) / step)) + 1)
    start = reach.to_xy(0.0, offsets[0])
    legs, here = [], start
    for i, n in enumerate(offsets):
        s_seq = s_line if i % 2 == 0 else s_line[::-1]
        coords = reach.to_xy(s_seq, np.full_like(s_seq, n))
        legs.append(Leg(TRANSIT, np.vstack([here, coords[0]])))
        legs.append(Leg(SURVEY, coords, pass_id=i, cluster=0, direction=DOWN if i % 2 == 0 else UP))
        here = coords[-1]
    legs.append(Leg(TRANSIT, np.vstack([here, reach.to_xy(0.0, offsets[-1]), start])))
    return Plan(method="synthetic-boustrophedon", legs=tuple(legs), epsg=reach.epsg, spacing=spacing,
                start=tuple(start), closed=True)


# ---------------------------------------------------------------- the run


@dataclass(frozen=True)
class SimulatedRun:
    """Everything the vehicle did and logged; times in seconds from the start of the run."""

    gps_time: np.ndarray
    gps_true_xy: np.ndarray
    gps_lat_e7: np.ndarray  # what was logged (noisy), degrees x 1e7
    gps_lon_e7: np.ndarray
    sonar_time: np.ndarray  # every reading written to the log
    sonar_true_xy: np.ndarray
    sonar_true_depth: np.ndarray
    range_cm: np.ndarray  # what was logged, cm
    dropout: np.ndarray  # readings that are no return (0) or at the maximum range
    draft: float
    min_range_cm: int
    max_range_cm: int
    gps_sigma: float
    depth_sigma: float

    @property
    def gps_lonlat(self) -> np.ndarray:
        return np.column_stack([self.gps_lon_e7, self.gps_lat_e7]) * 1e-7


def drive(plan: Plan, speed: float, times: np.ndarray) -> np.ndarray:
    """Where a vehicle following plan.path at constant speed is at each time."""
    path = plan.path
    along = np.r_[0.0, np.cumsum(np.hypot(*np.diff(path, axis=0).T))]
    d = np.clip(speed * times, 0.0, along[-1])
    return np.column_stack([np.interp(d, along, path[:, 0]), np.interp(d, along, path[:, 1])])


def simulate_run(plan: Plan, reach: SyntheticReach, *, speed: float = 1.5, gps_hz: float = 5.0,
                 sonar_hz: float = 4.0, gps_sigma: float = 0.8, depth_sigma: float = 0.1,
                 dropout_rate: float = 0.05, draft: float = 0.3, gps_outage=(400.0, 406.0),
                 sonar_outage=(900.0, 930.0), seed: int = 1) -> SimulatedRun:
    """Drive the plan: GPS fixes with white Gaussian noise (sigma per axis) and an outage; sonar
    ranges with Gaussian noise, random dropouts (no return or max range) and a silent spell."""
    from pyproj import Transformer

    rng = np.random.default_rng(seed)
    duration = plan.length / speed
    gps_time = np.arange(0.0, duration, 1.0 / gps_hz)
    gps_time = gps_time[(gps_time < gps_outage[0]) | (gps_time >= gps_outage[1])]
    true_xy = drive(plan, speed, gps_time)
    noisy = true_xy + rng.normal(0.0, gps_sigma, true_xy.shape)
    lon, lat = Transformer.from_crs(plan.epsg, 4326, always_xy=True).transform(noisy[:, 0], noisy[:, 1])
    sonar_time = np.arange(0.07, duration, 1.0 / sonar_hz)
    sonar_time = sonar_time[(sonar_time < sonar_outage[0]) | (sonar_time >= sonar_outage[1])]
    sonar_xy = drive(plan, speed, sonar_time)
    depth = reach.depth_at(sonar_xy)
    range_cm = np.round((depth - draft + rng.normal(0.0, depth_sigma, depth.shape)) * 100).astype(int)
    min_cm, max_cm = 20, 5000
    dropout = rng.random(len(sonar_time)) < dropout_rate
    range_cm = np.where(dropout, np.where(rng.random(len(sonar_time)) < 0.5, 0, max_cm), range_cm)
    return SimulatedRun(gps_time=gps_time, gps_true_xy=true_xy,
                        gps_lat_e7=np.round(np.asarray(lat) * 1e7).astype(np.int64),
                        gps_lon_e7=np.round(np.asarray(lon) * 1e7).astype(np.int64),
                        sonar_time=sonar_time, sonar_true_xy=sonar_xy, sonar_true_depth=depth,
                        range_cm=range_cm, dropout=dropout, draft=draft, min_range_cm=min_cm,
                        max_range_cm=max_cm, gps_sigma=gps_sigma, depth_sigma=depth_sigma)


def noisy_survey(folder):
    """(reach, plan, run, tlog path): a boustrophedon plan of the synthetic reach driven at SPEED with
    SIGMA of GPS noise, logged to `folder`/run.tlog."""
    reach = make_reach()
    plan = boustrophedon_plan(reach)
    run = simulate_run(plan, reach, gps_sigma=SIGMA, speed=SPEED)
    tlog = str(folder / "run.tlog")
    write_tlog(run, tlog)
    return reach, plan, run, tlog


def stopped_after(run: SimulatedRun, seconds: float) -> SimulatedRun:
    """The same run interrupted after `seconds`: every fix and reading from then on left out."""
    from dataclasses import replace

    g, s = run.gps_time < seconds, run.sonar_time < seconds
    return replace(run, gps_time=run.gps_time[g], gps_true_xy=run.gps_true_xy[g], gps_lat_e7=run.gps_lat_e7[g],
                   gps_lon_e7=run.gps_lon_e7[g], sonar_time=run.sonar_time[s], sonar_true_xy=run.sonar_true_xy[s],
                   sonar_true_depth=run.sonar_true_depth[s], range_cm=run.range_cm[s], dropout=run.dropout[s])


class FlatBed:
    """A bed 3 m deep everywhere: for runs over real reaches, where only the track matters."""

    def depth_at(self, xy) -> np.ndarray:
        return np.full(len(np.atleast_2d(xy)), 3.0)


# ---------------------------------------------------------------- writing what the vehicle logs


def boot_ms(t) -> np.ndarray:
    return np.round((np.asarray(t) + BOOT_AT_START) * 1000).astype(np.int64)


class TlogWriter:
    """Writes a .tlog as a ground station does: each MAVLink frame after its receive time (us,
    big-endian, low two bits the link). Frames are packed by pymavlink's dialect module."""

    def __init__(self, path: str, mavlink2: bool = True):
        if mavlink2:
            from pymavlink.dialects.v20 import ardupilotmega as dialect
        else:
            from pymavlink.dialects.v10 import ardupilotmega as dialect
        self.dialect = dialect
        self._fh = open(path, "wb")

    def sender(self, system: int, component: int = 1):
        return self.dialect.MAVLink(self._fh, srcSystem=system, srcComponent=component)

    def write(self, unix_time: float, sender, msg) -> None:
        self._fh.write(struct.pack(">Q", int(unix_time * 1e6) & ~3))
        sender.send(msg)

    def close(self) -> None:
        self._fh.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def write_tlog(run: SimulatedRun, path: str, *, mavlink2: bool = True, seed: int = 2) -> None:
    """A telemetry log of the run: vehicle (sysid 1) GLOBAL_POSITION_INT, DISTANCE_SENSOR (the sonar,
    looking down, and a forward-looking sensor at 1 Hz) and HEARTBEAT, and the ground station's own
    HEARTBEAT (sysid 255), each received 10-60 ms after it was sent."""
    rng = np.random.default_rng(seed)
    with TlogWriter(path, mavlink2) as log:
        mav = log.dialect
        vehicle, gcs = log.sender(1, 1), log.sender(255, 190)
        records = []  # (time s, order, sender, message)
        for t in np.arange(0.0, float(run.gps_time[-1]), 1.0):
            records.append((t, 0, vehicle, vehicle.heartbeat_encode(
                mav.MAV_TYPE_SURFACE_BOAT, mav.MAV_AUTOPILOT_ARDUPILOTMEGA, 0, 10, 4)))
            records.append((t + 0.5, 0, gcs, gcs.heartbeat_encode(mav.MAV_TYPE_GCS, mav.MAV_AUTOPILOT_INVALID, 0, 0, 0)))
            records.append((t + 0.3, 2, vehicle, vehicle.distance_sensor_encode(
                int(boot_ms(t + 0.3)), 20, 1000, 700, 1, 1, 0, 0)))  # forward-looking, id 1
        for t, ms, la, lo in zip(run.gps_time, boot_ms(run.gps_time), run.gps_lat_e7, run.gps_lon_e7):
            records.append((t, 1, vehicle, vehicle.global_position_int_encode(int(ms), int(la), int(lo), 0, 0, 0, 0, 0, 0)))
        for t, ms, r in zip(run.sonar_time, boot_ms(run.sonar_time), run.range_cm):
            records.append((t, 2, vehicle, vehicle.distance_sensor_encode(
                int(ms), run.min_range_cm, run.max_range_cm, int(r), 2, 0, 25, 0)))
        records.sort(key=lambda rec: (rec[0], rec[1]))
        latency = rng.uniform(0.01, 0.06, len(records))
        for (t, _, sender, msg), lag in zip(records, latency):
            log.write(UNIX_START + t + lag, sender, msg)


def write_short_tlog(path: str, positions: bool = True, ranges: str = "RANGEFINDER",
                     other_system: bool = False) -> None:
    """Ten seconds of a small log: HEARTBEAT and GPS_RAW_INT at 5 Hz (positions optional), ranges at 2 Hz
    as RANGEFINDER (no boot clock) or DISTANCE_SENSOR, and optionally another system's positions."""
    with TlogWriter(path) as w:
        v = w.sender(1)
        other = w.sender(7)
        for k in range(50):
            t = k * 0.2
            w.write(UNIX_START + t, v, v.heartbeat_encode(11, 3, 0, 0, 4))
            if positions:
                w.write(UNIX_START + t + 0.01, v, v.gps_raw_int_encode(
                    int(t * 1e6), 3, 337000000 + 10 * k, -806000000, 0, 100, 100, 150, 9000, 12))
            if other_system and k % 5 == 0:  # another vehicle, heard less often
                w.write(UNIX_START + t + 0.02, other, other.global_position_int_encode(
                    int(t * 1000), 100000000, 100000000, 0, 0, 0, 0, 0, 0))
            if k % 2 == 1 and ranges == "RANGEFINDER":
                w.write(UNIX_START + t + 0.1, v, v.rangefinder_encode(2.0 + 0.01 * k, 1.1))
            if k % 2 == 1 and ranges == "DISTANCE_SENSOR":
                w.write(UNIX_START + t + 0.1, v, v.distance_sensor_encode(int(t * 1000), 20, 5000, 250, 2, 0, 25, 0))


# DataFlash: each record is 0xA3 0x95, a type byte, then the fields packed little-endian as its FMT says.
_DF_STRUCT = {"B": "B", "b": "b", "H": "H", "h": "h", "I": "I", "i": "i", "Q": "Q", "q": "q", "f": "f",
              "c": "h", "C": "H", "e": "i", "E": "I", "L": "i", "n": "4s", "N": "16s", "Z": "64s"}
_DF_FORMATS = {  # type id: (name, format, columns), as ArduPilot 4.x logs them
    128: ("FMT", "BBnNZ", "Type,Length,Name,Format,Columns"),
    130: ("GPS", "QBBIHBcLLeffffB", "TimeUS,I,Status,GMS,GWk,NSats,HDop,Lat,Lng,Alt,Spd,GCrs,VZ,Yaw,U"),
    131: ("RFND", "QBCBBb", "TimeUS,Instance,Dist,Stat,Orient,Quality"),
}


def _df_struct(fmt: str) -> struct.Struct:
    return struct.Struct("<" + "".join(_DF_STRUCT[c] for c in fmt))


def _df_record(type_id: int, *values) -> bytes:
    return bytes([0xA3, 0x95, type_id]) + _df_struct(_DF_FORMATS[type_id][1]).pack(*values)


def write_dataflash(run: SimulatedRun, path: str) -> None:
    """A DataFlash log with FMT records, then GPS (instance 0 and a second receiver, instance 1, 30 m
    off) and RFND (Stat 4 good, 1 no data, 3 out of range high) in time order."""
    out = bytearray()
    for type_id, (name, fmt, cols) in _DF_FORMATS.items():
        length = 3 + _df_struct(fmt).size
        out += _df_record(128, type_id, length, name.encode(), fmt.encode(), cols.encode())
    records = []
    for t, la, lo in zip(run.gps_time, run.gps_lat_e7, run.gps_lon_e7):
        us = int(round((t + BOOT_AT_START) * 1e6))
        records.append((us, _df_record(130, us, 0, 3, 0, 2300, 14, 80, int(la), int(lo), 1500, 1.5, 90.0, 0.0, 0.0, 1)))
        records.append((us + 7, _df_record(130, us + 7, 1, 3, 0, 2300, 11, 120, int(la) + 2700, int(lo), 1500,
                                           1.5, 90.0, 0.0, 0.0, 1)))
    for t, r in zip(run.sonar_time, run.range_cm):
        us = int(round((t + BOOT_AT_START) * 1e6))
        stat = 4 if run.min_range_cm < r < run.max_range_cm else (1 if r <= run.min_range_cm else 3)
        records.append((us, _df_record(131, us, 0, int(r), stat, 25, -1)))
    records.sort(key=lambda rec: rec[0])
    for _, rec in records:
        out += rec
    with open(path, "wb") as fh:
        fh.write(bytes(out))


def expected_soundings(run: SimulatedRun, max_gap_s: float = 2.0):
    """What a correct reader recovers: (keep mask over the written readings, lon, lat, depth) with
    positions interpolated between the logged fixes, dropouts and readings in GPS gaps removed."""
    t = run.sonar_time
    lon = np.interp(t, run.gps_time, run.gps_lon_e7 * 1e-7)
    lat = np.interp(t, run.gps_time, run.gps_lat_e7 * 1e-7)
    after = np.clip(np.searchsorted(run.gps_time, t, side="right"), 1, len(run.gps_time) - 1)
    gap = run.gps_time[after] - run.gps_time[after - 1]
    inside = (t >= run.gps_time[0]) & (t <= run.gps_time[-1])
    keep = ~run.dropout & inside & (gap <= max_gap_s)
    return keep, lon[keep], lat[keep], run.range_cm[keep] * 0.01 + run.draft
