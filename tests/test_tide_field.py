"""A current field over time from a hydrodynamic model (issue #28, --current-field): NetCDF or GeoTIFFs per step.

The oracle is the tide model itself by another path: the synthetic tide of ../shared/rivers/tide_synthetic.csv
carried up the Congaree (model/tide.py's TidalCurrent) is sampled here on a grid at 10-min steps and written as
GeoTIFFs in the reach's UTM CRS, or as a NetCDF file on a lon/lat grid with true east/north components (turned
here by pyproj's meridian convergence, not by the module's finite differences), then read back as a field.
The timed survey through the field (bilinear in space, linear in time) must match the tide model's survey for the
same plan and start within 1%; a uniform field must be the steady simulator under that uniform current.
"""
from __future__ import annotations

import math
import os
from datetime import datetime, timezone

import numpy as np
import pytest
import rasterio
from pyproj import Proj, Transformer
from rasterio.transform import from_origin
from scipy.io import netcdf_file

from rivercover_core import cli
from rivercover_core.model.currents import UniformCurrent
from rivercover_core.model.vehicle import Vehicle
from rivercover_core.objectives.simulate import simulate
from rivercover_core.objectives.summary import summary
from conftest import NEEDS_RIVERS, cases, channel_of, plan_of, shared_file
from test_tide import epoch, tidal

STEP_S = 600.0
UTM = 32617  # the Congaree's CRS


# ---------------------------------------------------------------- writing fields (independent of the reader)


def utm_grid(channel, cell: float, margin_cells: int = 3):
    """A north-up grid of `cell` m over the reach's banks: (transform, rows, cols, cell centres (N, 2))."""
    s = channel.s
    banks = np.vstack([channel.to_xy(s, channel.at(s, "left")), channel.to_xy(s, -channel.at(s, "right"))])
    lo, hi = banks.min(0) - margin_cells * cell, banks.max(0) + margin_cells * cell
    cols, rows = int(np.ceil((hi[0] - lo[0]) / cell)), int(np.ceil((hi[1] - lo[1]) / cell))
    transform = from_origin(lo[0], lo[1] + rows * cell, cell, cell)
    cc, rr = np.meshgrid(np.arange(cols) + 0.5, np.arange(rows) + 0.5)
    x, y = transform * (cc.ravel(), rr.ravel())
    return transform, rows, cols, np.column_stack([x, y])


def step_times(first: str, last: str) -> np.ndarray:
    return np.arange(epoch(first), epoch(last) + 1.0, STEP_S)


def write_tiffs(folder, vectors_at, times, transform, rows, cols, crs=f"EPSG:{UTM}", name="current_%Y%m%dT%H%MZ.tif"):
    """One 2-band GeoTIFF (u, v along the grid's x and y) per time, the time in the name."""
    os.makedirs(folder, exist_ok=True)
    for t in times:
        v = vectors_at(t).reshape(rows, cols, 2)
        path = os.path.join(folder, datetime.fromtimestamp(t, tz=timezone.utc).strftime(name))
        with rasterio.open(path, "w", driver="GTiff", width=cols, height=rows, count=2, dtype="float32", crs=crs,
                           transform=transform) as ds:
            ds.write(v[..., 0].astype("float32"), 1)
            ds.write(v[..., 1].astype("float32"), 2)
    return str(folder)


def tide_sampler(tide, points):
    prepared = tide.prepared(points)
    return lambda t: prepared.velocity(np.full(len(points), float(t)))


def write_netcdf(path, channel, sampler_of, times, cell_deg: float = 0.0002, time_values=None, with_time=True):
    """A field (sampler_of(UTM points) -> velocity at t) on a lon/lat grid (latitudes increasing, as models write
    them), u/v true east/north, time in hours since 2027-03-01, written with scipy's NetCDF-3 writer."""
    to_lonlat = Transformer.from_crs(f"EPSG:{UTM}", "EPSG:4326", always_xy=True)
    to_utm = Transformer.from_crs("EPSG:4326", f"EPSG:{UTM}", always_xy=True)
    s = channel.s
    banks = np.vstack([channel.to_xy(s, channel.at(s, "left")), channel.to_xy(s, -channel.at(s, "right"))])
    lon, lat = to_lonlat.transform(banks[:, 0], banks[:, 1])
    lons = np.arange(min(lon) - 3 * cell_deg, max(lon) + 3 * cell_deg, cell_deg)
    lats = np.arange(min(lat) - 3 * cell_deg, max(lat) + 3 * cell_deg, cell_deg)
    LON, LAT = np.meshgrid(lons, lats)
    x, y = to_utm.transform(LON.ravel(), LAT.ravel())
    gamma = np.radians(Proj(f"EPSG:{UTM}").get_factors(LON.ravel(), LAT.ravel()).meridian_convergence)
    sample = sampler_of(np.column_stack([x, y]))
    east, north = [], []
    for t in times:
        v = sample(t)  # true north is gamma anticlockwise of grid north in UTM
        east.append((v[:, 0] * np.cos(gamma) + v[:, 1] * np.sin(gamma)).reshape(LON.shape))
        north.append((-v[:, 0] * np.sin(gamma) + v[:, 1] * np.cos(gamma)).reshape(LON.shape))
    f = netcdf_file(str(path), "w")
    f.createDimension("lat", len(lats))
    f.createDimension("lon", len(lons))
    dims = ("lat", "lon")
    if with_time:
        f.createDimension("time", len(times))
        tv = f.createVariable("time", "f8", ("time",))
        tv[:] = (np.asarray(times) - epoch("2027-03-01T00:00Z")) / 3600.0 if time_values is None else time_values
        tv.units, tv.standard_name, tv.calendar = "hours since 2027-03-01 00:00:00", "time", "gregorian"
        dims = ("time",) + dims
    for name, values, units in (("lat", lats, "degrees_north"), ("lon", lons, "degrees_east")):
        var = f.createVariable(name, "f8", (name,))
        var[:], var.units, var.standard_name = values, units, "latitude" if name == "lat" else "longitude"
    for name, std, data in (("uo", "eastward_sea_water_velocity", east), ("vo", "northward_sea_water_velocity", north)):
        var = f.createVariable(name, "f4", dims)
        var[:] = np.array(data if with_time else data[:1]).reshape(
            (len(times),) * with_time + LON.shape).astype("float32")
        var.standard_name, var.units = std, "m s-1"
    f.close()
    return str(path)


@pytest.fixture(scope="module")
def congaree_tiffs(tmp_path_factory):
    """The synthetic tide on a 20 m UTM grid over the Congaree, 2027-03-01 00:00Z-24:00Z every 10 min."""
    ch = channel_of("congaree_long")
    transform, rows, cols, points = utm_grid(ch, 20.0)
    folder = tmp_path_factory.mktemp("field") / "steps"
    times = step_times("2027-03-01T00:00Z", "2027-03-02T00:00Z")
    return write_tiffs(folder, tide_sampler(tidal(ch), points), times, transform, rows, cols)


# ---------------------------------------------------------------- the oracle: the tide model by another path

# starts at which neither model holds on for the stream (a wait is a threshold: a boat a cm/s short of a
# quarter of its speed waits for the next tide in one model and not the other)
STARTS = ("2027-03-01T09:30Z", "2027-03-01T10:00Z")


@NEEDS_RIVERS
@pytest.mark.parametrize("method", ["lcover", "optimal"])
def test_the_timed_survey_through_a_geotiff_field_is_the_tide_models(method, congaree_tiffs):
    """Measured: 0.28-0.38% shorter through the 20 m field (0.07-0.11% at 10 m: the bilinear grid rounds the
    lateral profile's peak off), 4.87-5.10 h."""
    from rivercover_core.model.tide_field import read_current_field
    from rivercover_core.objectives.timed import timed_simulate

    ch, vehicle = channel_of("congaree_long"), Vehicle(speed=1.5)
    field, tide = read_current_field(congaree_tiffs, ch), tidal(ch)
    assert field.describe()["steps"] == 145 and field.warnings == ()
    plan = plan_of("congaree_long", method)
    for start in STARTS:
        through_tide = timed_simulate(plan, tide, vehicle, start=epoch(start)).total_time
        through_field = timed_simulate(plan, field, vehicle, start=epoch(start)).total_time
        assert 4.8 * 3600 < through_tide < 5.2 * 3600
        assert through_field == pytest.approx(through_tide, rel=0.01), (start, through_field / through_tide)


@NEEDS_RIVERS
def test_the_start_choice_through_the_field_is_the_tide_models(congaree_tiffs):
    """choose_start over 06:00Z-12:25Z: the best survey time through the field within 1% of the tide's."""
    from rivercover_core.model.tide import parse_window
    from rivercover_core.model.tide_field import read_current_field
    from rivercover_core.objectives.timed import Route, choose_start

    ch, vehicle = channel_of("congaree_long"), Vehicle(speed=1.5)
    plan = plan_of("congaree_long", "lcover")
    window = parse_window("2027-03-01T06:00Z/2027-03-01T12:25Z")
    by_tide = choose_start(Route.of(plan, tidal(ch), vehicle), *window)
    by_field = choose_start(Route.of(plan, read_current_field(congaree_tiffs, ch), vehicle), *window)
    assert by_field.best_time == pytest.approx(by_tide.best_time, rel=0.01)
    assert abs(by_field.best - by_tide.best) <= 1800.0, (by_field.facts(), by_tide.facts())
    assert by_field.saving_s == pytest.approx(by_tide.saving_s, rel=0.05)


@NEEDS_RIVERS
def test_a_lonlat_netcdf_field_is_reprojected_and_turned_into_the_reach(tmp_path):
    """A NetCDF on a lon/lat grid with true east/north components: the survey time within 1% of the tide's, and a
    uniform eastward field comes out turned by the meridian convergence (0.19 degrees on the Congaree)."""
    from rivercover_core.model.tide_field import read_current_field
    from rivercover_core.objectives.timed import timed_simulate

    ch, vehicle = channel_of("congaree_long"), Vehicle(speed=1.5)
    tide = tidal(ch)
    times = step_times("2027-03-01T09:00Z", "2027-03-01T16:00Z")
    field = read_current_field(write_netcdf(tmp_path / "model.nc", ch, lambda p: tide_sampler(tide, p), times), ch)
    assert field.describe()["first"] == "2027-03-01T09:00:00Z" and field.describe()["steps"] == 43
    plan = plan_of("congaree_long", "lcover")
    start = epoch("2027-03-01T10:00Z")
    assert timed_simulate(plan, field, vehicle, start=start).total_time == pytest.approx(
        timed_simulate(plan, tide, vehicle, start=start).total_time, rel=0.01)

    def true_east(points):  # 1 m/s true east everywhere, written through the same path
        lon, lat = Transformer.from_crs(f"EPSG:{UTM}", "EPSG:4326", always_xy=True).transform(*points.T)
        g = np.radians(Proj(f"EPSG:{UTM}").get_factors(lon, lat).meridian_convergence)
        return lambda t: np.column_stack([np.cos(g), np.sin(g)])  # true east in UTM

    east = read_current_field(write_netcdf(tmp_path / "east.nc", ch, true_east, times[:3]), ch)
    v = east.velocity_at(ch.xy[::50], times[1])
    lon, lat = Transformer.from_crs(f"EPSG:{UTM}", "EPSG:4326", always_xy=True).transform(*ch.xy[::50].T)
    gamma = Proj(f"EPSG:{UTM}").get_factors(lon, lat).meridian_convergence
    assert np.degrees(np.arctan2(v[:, 1], v[:, 0])) == pytest.approx(gamma, abs=1e-4)
    assert np.hypot(*v.T) == pytest.approx(1.0, abs=1e-5)
    assert 0.18 < gamma.min() and gamma.max() < 0.2


@NEEDS_RIVERS
def test_a_uniform_field_is_the_steady_simulator_under_that_current(tmp_path):
    from rivercover_core.model.tide_field import read_current_field
    from rivercover_core.objectives.timed import timed_simulate

    ch, vehicle = channel_of("congaree_long"), Vehicle(speed=1.5)
    transform, rows, cols, points = utm_grid(ch, 50.0)
    flow = np.array([0.3, -0.2])
    folder = write_tiffs(tmp_path / "uniform", lambda t: np.tile(flow, (len(points), 1)),
                         step_times("2027-03-01T00:00Z", "2027-03-01T12:00Z")[::6], transform, rows, cols)
    field = read_current_field(folder, ch)
    steady_current = UniformCurrent(*(float(np.float32(c)) for c in flow))
    assert field.velocity(ch.xy) == pytest.approx(steady_current.velocity(ch.xy), abs=1e-12)  # the steady face
    plan = plan_of("congaree_long", "lcover")
    steady = simulate(plan, steady_current, vehicle)
    timed = timed_simulate(plan, field, vehicle, start=epoch("2027-03-01T02:00Z")).simulation
    assert timed.total_time == pytest.approx(steady.total_time, rel=1e-9)
    assert [leg.travel_s for leg in timed.legs] == pytest.approx([leg.travel_s for leg in steady.legs], rel=1e-9)
    facts = summary(plan, ch, field, vehicle)
    assert facts["time_s"] == pytest.approx(round(steady.total_time, 1), abs=0.11)
    assert facts["start_time"] == "2027-03-01T00:00:00Z"  # the field's first time without --start-time


# ---------------------------------------------------------------- the command line: one line for bad input


def plan_args(out, *extra):
    c = cases()["congaree_long"]
    ll = lambda p: f"{p[0]},{p[1]}"  # noqa: E731
    return ["plan", shared_file(c["file"]), f"--upstream={ll(c['upstream'])}", f"--downstream={ll(c['downstream'])}",
            f"--start={ll(c['start'])}", "--spacing", str(c["spacing_m"]), "--method", "lcover", "-q", "-o", out, *extra]


@NEEDS_RIVERS
def test_the_cli_plans_through_a_field_and_refuses_bad_fields_in_one_line(tmp_path, capsys, congaree_tiffs):
    import json

    ch = channel_of("congaree_long")
    out = str(tmp_path / "m.waypoints")
    assert cli.main(plan_args(out, "--current-field", congaree_tiffs,
                              "--start-window", "2027-03-01T08:00Z/2027-03-01T11:00Z")) == 0
    facts = json.loads(capsys.readouterr().out)
    assert facts["start_time"].startswith("2027-03-01T") and 4.5 * 3600 < facts["time_s"] < 5.5 * 3600
    assert facts["start_saving_s"] > 0 and os.path.exists(out)
    os.remove(out)

    tide = tidal(ch)
    sampler_of = lambda p: tide_sampler(tide, p)  # noqa: E731
    times = step_times("2027-03-01T09:00Z", "2027-03-01T11:00Z")
    no_time = write_netcdf(tmp_path / "no_time.nc", ch, sampler_of, times[:1], with_time=False)
    backwards = write_netcdf(tmp_path / "back.nc", ch, sampler_of, times[:3], time_values=[9.0, 9.5, 9.25])
    short = write_netcdf(tmp_path / "short.nc", ch, sampler_of, times)
    small_transform = from_origin(ch.xy[0][0] - 100, ch.xy[0][1] + 100, 20.0, 20.0)
    small = write_tiffs(tmp_path / "small", lambda t: np.zeros((100, 2)), times[:2], small_transform, 10, 10)
    for extra, words in [
        (["--current-field", no_time], "has no time coordinate"),
        (["--current-field", backwards], "the times do not increase at step 3"),
        (["--current-field", small], "does not cover the reach"),
        (["--current-field", short, "--start-time", "2027-03-02T09:00Z"], "is outside the current field"),
        (["--current-field", short, "--start-time", "2027-03-01T09:30Z"], "takes about"),
        (["--current-field", short, "--tide", shared_file("tide_synthetic.csv")], "not both"),
        (["--current-field", str(tmp_path / "nowhere")], "current field not found"),
    ]:
        assert cli.main(plan_args(out, *extra)) == 2, extra
        err = capsys.readouterr().err.strip()
        assert words in err and len(err.splitlines()) == 1, (extra, err)
        assert not os.path.exists(out), extra


@NEEDS_RIVERS
def test_the_times_come_from_the_names_or_the_tiff_tag_and_a_glob_or_one_file_names_the_steps(tmp_path):
    from rivercover_core.model.tide_field import read_current_field, time_in_name

    assert time_in_name("current_20270301T0600Z.tif") == epoch("2027-03-01T06:00Z")
    assert time_in_name("hydro-2027-03-01T06:30:15+01:00.tif") == epoch("2027-03-01T05:30:15Z")
    assert time_in_name("current.tif") is None
    ch = channel_of("congaree_long")
    transform, rows, cols, points = utm_grid(ch, 100.0)
    for k, stamp in enumerate(("2027:03:01 07:00:00", "2027:03:01 06:00:00", "2027:03:01 06:30:00")):
        with rasterio.open(tmp_path / f"step_{k}.tif", "w", driver="GTiff", width=cols, height=rows, count=2,
                           dtype="float32", crs=f"EPSG:{UTM}", transform=transform) as ds:
            ds.write(np.full((2, rows, cols), float(k), "float32"))
            ds.update_tags(TIFFTAG_DATETIME=stamp)
    field = read_current_field(str(tmp_path / "step_*.tif"), ch)
    assert (field.describe()["first"], field.describe()["last"]) == ("2027-03-01T06:00:00Z", "2027-03-01T07:00:00Z")
    assert field.steps == ("step_1.tif", "step_2.tif", "step_0.tif")  # in time order
    assert field.velocity_at(ch.xy[:1], epoch("2027-03-01T06:45Z"))[0] == pytest.approx([1.0, 1.0], abs=1e-9)
    named = write_tiffs(tmp_path / "named", lambda t: np.ones((len(points), 2)), step_times(
        "2027-03-01T06:00Z", "2027-03-01T07:00Z"), transform, rows, cols)
    one = read_current_field(os.path.join(named, "current_20270301T0610Z.tif"), ch)  # one file: its series
    assert len(one.time) == 7 and one.source.endswith("current_20270301T0610Z.tif")


@NEEDS_RIVERS
def test_the_tide_aware_planner_through_the_field_is_the_tide_models(congaree_tiffs):
    """--tide-plan with --current-field: the tide-blind plan under the field's time mean, the candidates under its
    mean over each survey span; measured 15,651 s from 11:48Z against the tide-blind 17,763 s (0.881; through the
    tide model 0.882, test_tide.py)."""
    from rivercover_core.coverage.planners.tidal import plan_tidal
    from rivercover_core.model.tide import parse_window
    from rivercover_core.model.tide_field import read_current_field

    ch, case = channel_of("congaree_long"), cases()["congaree_long"]
    result = plan_tidal(ch, case["spacing_m"], read_current_field(congaree_tiffs, ch), Vehicle(speed=1.5),
                        parse_window("2027-03-01T00:00Z/2027-03-01T12:25Z"), start_lonlat=case["start"])
    assert result.ratio <= 0.90
    assert result.choice.best_time == pytest.approx(15650.7, rel=0.01)
