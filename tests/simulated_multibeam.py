"""A simulated multibeam survey of the Congaree over its synthetic bathymetry, with known holidays.

A Special-order multibeam plan (120 degrees, 10% overlap, depth-adaptive lanes from
congaree_long_depth_synthetic.tif) flown at SPEED: a ping every 1 / PING_HZ s along the plan's
path, BEAMS beams at equal angles across the swath landing where a flat bed at the depth under the
boat puts them, each with the raster's depth there plus Gaussian noise. Known faults: stretches of
survey line with no pings (DROPOUTS, seconds into a pass) and one stretch flown half a swath off its
line (DRIFT). The truth is geometric, not gridded: the area every pair of consecutive pings swept
(the quadrilateral between their outermost beams), so the true holidays are the survey area (the
reach's water at least MIN_DEPTH deep by the raster) less that, opened by the order's feature size
(what a feature square fits in), in the reach's metres.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import shapely

from conftest import MASK_REACH, STANDIN, cases, channel_of, shared_file
from rivercover_core.model.sensors import survey_spacing
from rivercover_core.coverage.planners import make_plan
from rivercover_core.model.sensors import SensorOptions, read_depth_raster
from rivercover_core.objectives.swath import depth_swath

EPSG = {"congaree_long": 32617, STANDIN: 32719}[MASK_REACH]  # the mask reach's UTM zone
DEPTH_FILE = cases()[MASK_REACH]["depth_raster_synthetic"]  # the stand-in's without ../shared
ANGLE, OVERLAP, MIN_DEPTH = 120.0, 10.0, 1.5
SPEED, PING_HZ, BEAMS = 1.5, 5.0, 96
DEPTH_SIGMA = 0.05  # m, sounding noise
HEADING_WINDOW_S = 4.0  # s over which the boat's heading follows the track
# (pass number in the plan's order, start s after the pass begins, seconds without pings)
DROPOUTS = ((1, 400.0, 40.0), (3, 900.0, 60.0))
DRIFT = (2, 1500.0, 90.0)  # pass, start s, seconds flown half a swath to the left of the line


@dataclass(frozen=True)
class MultibeamRun:
    plan: object
    channel: object
    raster: object
    time: np.ndarray  # ping times (s from the start), after the dropouts
    xy: np.ndarray  # ping positions (metres), drift included
    heading: np.ndarray  # radians
    soundings: np.ndarray  # (N, 3) x, y, depth (metres)
    seen: object  # the area the pings swept (shapely, metres)
    area: object  # the survey area: the reach's water at least MIN_DEPTH deep by the raster

    def true_holidays(self, feature: float):
        """The unseen survey area that holds a feature-sized square: the area less the seen, opened by
        half the feature (mitred), as polygons in metres."""
        unseen = shapely.difference(self.area, self.seen)
        opened = shapely.buffer(shapely.buffer(unseen, -feature / 2.0, join_style="mitre"), feature / 2.0,
                                join_style="mitre")
        return shapely.intersection(opened, unseen)


def depth_raster():
    return read_depth_raster(shared_file(DEPTH_FILE), channel_of(MASK_REACH))


@lru_cache(maxsize=None)
def special_plan():
    channel = channel_of(MASK_REACH)
    choice = survey_spacing(channel, None, SensorOptions(sensor="multibeam", swath_angle=ANGLE, overlap=OVERLAP,
                                                         depth_raster=shared_file(DEPTH_FILE), min_depth=MIN_DEPTH,
                                                         standard="special"))
    return make_plan(channel, "lcover", choice, start_lonlat=cases()[MASK_REACH]["start"])


def _pass_times(plan, speed: float) -> list[tuple[float, float]]:
    """(start, end) seconds of each survey leg when the whole path is driven at `speed`."""
    t, out = 0.0, []
    for leg in plan.legs:
        dt = leg.length / speed
        if leg.kind == "survey":
            out.append((t, t + dt))
        t += dt
    return out


def fly_path(path: np.ndarray, speed: float = SPEED, ping_hz: float = PING_HZ):
    """(times, positions, headings) of pings along a polyline driven at constant speed."""
    along = np.r_[0.0, np.cumsum(np.hypot(*np.diff(path, axis=0).T))]
    t = np.arange(0.0, along[-1] / speed, 1.0 / ping_hz)
    d = speed * t
    xy = np.column_stack([np.interp(d, along, path[:, 0]), np.interp(d, along, path[:, 1])])
    # the heading turns smoothly (a boat's does), over HEADING_WINDOW_S: the track's direction a window apart
    ahead = np.column_stack([np.interp(d + speed * HEADING_WINDOW_S / 2, along, path[:, 0]),
                             np.interp(d + speed * HEADING_WINDOW_S / 2, along, path[:, 1])])
    behind = np.column_stack([np.interp(d - speed * HEADING_WINDOW_S / 2, along, path[:, 0]),
                              np.interp(d - speed * HEADING_WINDOW_S / 2, along, path[:, 1])])
    step = ahead - behind
    return t, xy, np.arctan2(step[:, 1], step[:, 0])


def footprints(xy, heading, raster, angle: float = ANGLE, beams: int = BEAMS):
    """(beam feet (P, B, 2), depth under each ping (P,)) on a flat bed at the depth under the boat."""
    under = np.nan_to_num(raster.at(xy), nan=0.0)
    angles = np.radians(np.linspace(-angle / 2, angle / 2, beams))
    across = np.column_stack([-np.sin(heading), np.cos(heading)])
    feet = xy[:, None, :] + (under[:, None] * np.tan(angles)[None, :])[..., None] * across[:, None, :]
    return feet, under


def swept_area(time, feet, ping_hz: float = PING_HZ, water=None):
    """The union of the quadrilaterals between consecutive pings' outermost beams (no quad across a gap)."""
    left, right = feet[:, -1, :], feet[:, 0, :]
    ok = np.diff(time) < 1.5 / ping_hz
    rings = np.stack([left[:-1], right[:-1], right[1:], left[1:], left[:-1]], axis=1)[ok]
    quads = shapely.make_valid(shapely.polygons(rings))
    seen = shapely.union_all(shapely.buffer(quads, 0.01))
    return seen if water is None else shapely.intersection(seen, water)


def survey_area(channel, raster, min_depth: float = MIN_DEPTH):
    deep = raster.deep_water(min_depth)
    return shapely.intersection(channel.water, deep)


def fly(plan, channel, raster, dropouts=DROPOUTS, drift=DRIFT, seed: int = 3) -> MultibeamRun:
    rng = np.random.default_rng(seed)
    time, xy, heading = fly_path(plan.path)
    passes = _pass_times(plan, SPEED)
    keep = np.ones(len(time), bool)
    for k, start, seconds in dropouts:
        t0 = passes[k][0] + start / SPEED
        keep &= ~((time >= t0) & (time < t0 + seconds))
    if drift is not None:
        k, start, seconds = drift
        t0 = passes[k][0] + start / SPEED
        drifted = (time >= t0) & (time < t0 + seconds)
        half = depth_swath(raster, ANGLE).half_width(xy[drifted])  # half a swath at the local depth
        left = np.column_stack([-np.sin(heading[drifted]), np.cos(heading[drifted])])
        xy = xy.copy()
        xy[drifted] += left * half[:, None]
    time, xy, heading = time[keep], xy[keep], heading[keep]
    feet, _ = footprints(xy, heading, raster)
    depth = raster.at(feet.reshape(-1, 2))
    sounding = np.column_stack([feet.reshape(-1, 2), depth + rng.normal(0.0, DEPTH_SIGMA, len(depth))])
    sounding = sounding[np.isfinite(sounding[:, 2])]
    return MultibeamRun(plan=plan, channel=channel, raster=raster, time=time, xy=xy, heading=heading,
                        soundings=sounding, seen=swept_area(time, feet, water=channel.water),
                        area=survey_area(channel, raster))


@lru_cache(maxsize=None)
def congaree_run() -> MultibeamRun:
    return fly(special_plan(), channel_of(MASK_REACH), depth_raster())


def write_xyz(soundings: np.ndarray, path: str) -> str:
    """The soundings as an x y z table (projected metres, space separated, no header)."""
    np.savetxt(path, soundings, fmt="%.3f")
    return path


def write_lonlat_csv(soundings: np.ndarray, path: str, epsg: int) -> str:
    from pyproj import Transformer

    lon, lat = Transformer.from_crs(epsg, 4326, always_xy=True).transform(soundings[:, 0], soundings[:, 1])
    np.savetxt(path, np.column_stack([lon, lat, soundings[:, 2]]), fmt=["%.8f", "%.8f", "%.3f"], delimiter=",",
               header="lon,lat,depth", comments="")
    return path


def write_laz(soundings: np.ndarray, path: str, epsg: int, elevation: bool = True, crs: bool = True) -> str:
    """The soundings as a LAS 1.4 point cloud (LAZ when the path ends .laz), z an elevation (-depth)."""
    import laspy
    from pyproj import CRS

    header = laspy.LasHeader(point_format=3, version="1.4")
    header.scales = [0.001, 0.001, 0.001]
    header.offsets = [float(np.floor(soundings[:, 0].min())), float(np.floor(soundings[:, 1].min())), 0.0]
    if crs:
        header.add_crs(CRS.from_epsg(epsg))
    las = laspy.LasData(header)
    las.x, las.y = soundings[:, 0], soundings[:, 1]
    las.z = -soundings[:, 2] if elevation else soundings[:, 2]
    las.write(path)
    return path


def write_track_tlog(run: MultibeamRun, path: str, hz: float = 2.0) -> str:
    """The boat's track (the pings' positions, drift included, dropouts not: the GPS kept logging) as a
    telemetry log of GLOBAL_POSITION_INT at `hz`, with the vehicle's HEARTBEAT."""
    from pyproj import Transformer

    from simulated_survey import UNIX_START, TlogWriter, boot_ms

    time, xy, _ = fly_path(run.plan.path)
    xy = xy.copy()
    k, start, seconds = DRIFT
    t0 = _pass_times(run.plan, SPEED)[k][0] + start / SPEED
    drifted = (time >= t0) & (time < t0 + seconds)
    drifted_xy = run.xy[(run.time >= t0) & (run.time < t0 + seconds)]
    xy[drifted] = drifted_xy[:drifted.sum()]
    every = max(1, int(round(PING_HZ / hz)))
    time, xy = time[::every], xy[::every]
    lon, lat = Transformer.from_crs(run.plan.epsg, 4326, always_xy=True).transform(xy[:, 0], xy[:, 1])
    with TlogWriter(path) as log:
        mav = log.dialect
        vehicle = log.sender(1, 1)
        for t, ms, la, lo in zip(time, boot_ms(time), np.round(np.asarray(lat) * 1e7), np.round(np.asarray(lon) * 1e7)):
            if int(t * hz) % int(hz) == 0:
                log.write(UNIX_START + t, vehicle, vehicle.heartbeat_encode(
                    mav.MAV_TYPE_SURFACE_BOAT, mav.MAV_AUTOPILOT_ARDUPILOTMEGA, 0, 10, 4))
            log.write(UNIX_START + t + 0.01, vehicle, vehicle.global_position_int_encode(
                int(ms), int(la), int(lo), 0, 0, 0, 0, 0, 0))
    return path


def here() -> str:
    return os.path.dirname(os.path.abspath(__file__))
