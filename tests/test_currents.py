"""Current models: the geometric (IPS) model's profile, lag and signs; rasters in other CRSs; point
measurements; and bad input."""
from __future__ import annotations

import numpy as np
import pytest
from pyproj import Proj, Transformer

from rivercover_core.model.currents import (GeometricCurrent, bank_excess, current_from_options, lateral_profile,
                                      read_current_points, read_current_raster, relaxed_curvature)
from rivercover_core.errors import RiverCoverError
from rivercover_core.objectives.simulate import simulate
from rivercover_core.model.vehicle import Vehicle
from channels import arc_channel, straight_channel, write_uv_raster

# a straight reach flowing grid-east, 2.4 degrees east of UTM 17N's central meridian (-81):
# the grid north there is turned about 1.5 degrees from true north
LON, LAT = -78.6, 40.0
TO_UTM = Transformer.from_crs(4326, 32617, always_xy=True)
TO_LL = Transformer.from_crs(32617, 4326, always_xy=True)
ORIGIN = TO_UTM.transform(LON, LAT)


def convergence_deg(lon, lat) -> float:
    """Meridian convergence of UTM 17N (angle from true north to grid north), by pyproj."""
    return Proj("EPSG:32617").get_factors(lon, lat).meridian_convergence


def reach(length=1000.0, width=100.0):
    return straight_channel(length=length, width=width, origin=ORIGIN)


# ---------------------------------------------------------------- geometric model


def test_lateral_profile_is_manning_over_a_parabolic_section_with_mean_one():
    eta = np.linspace(-1, 1, 20001)
    f = lateral_profile(eta, bank_depth=0.1)
    assert np.trapz(f, eta) / 2 == pytest.approx(1.0, abs=1e-6)
    assert f.argmax() == len(eta) // 2 and f.min() > 0
    assert f[len(eta) // 2] / f[0] == pytest.approx(10 ** (2 / 3), rel=1e-9)  # (H_max / h_bank)^(2/3)
    np.testing.assert_allclose(lateral_profile(eta, bank_depth=1.0), 1.0)


def test_relaxed_curvature_is_a_causal_exponential_filter():
    ds, lam = 2.0, 50.0
    step = np.r_[np.zeros(100), np.ones(400)]
    out = relaxed_curvature(step, ds, lam)
    a = np.exp(-ds / lam)
    assert np.all(out[:100] == 0.0)  # nothing before the bend begins
    n = np.arange(400)
    np.testing.assert_allclose(out[100:], 1 - a ** (n + 1), rtol=1e-12)
    assert out[100 + 25] == pytest.approx(1 - np.exp(-1), abs=0.02)  # one relaxation length on
    np.testing.assert_allclose(relaxed_curvature(np.full(50, 0.003), ds, lam), 0.003)


def test_bank_excess_in_a_long_bend_tends_to_b_c_gamma_minus_one():
    c = np.r_[np.zeros(50), np.full(5000, 1 / 400.0)]
    e = bank_excess(c, half_width=50.0, ds=1.0, depth=3.0, friction=0.006, gamma=2.5)
    assert e[60] < 0  # at the entry the potential-flow term makes the inner bank fast
    assert e[-1] == pytest.approx(50.0 / 400.0 * 1.5, rel=1e-6)
    assert np.abs(bank_excess(c * 50, 50.0, 1.0, 3.0, 0.006, 2.5)).max() == pytest.approx(0.9)


def test_in_a_left_bend_the_fast_water_moves_to_the_outer_right_bank_and_lags_the_apex():
    ch, s_in, s_out = arc_channel(radius=400.0, angle_deg=90.0, lead=600.0, width=100.0, left=True)
    current = GeometricCurrent(ch, mean_speed=0.5, depth=3.0, friction=0.006, gamma=2.5)
    apex = 0.5 * (s_in + s_out)
    s = current.channel.s
    e = current.excess(s)
    assert current.relaxation_length == pytest.approx(250.0)
    assert s[np.argmax(e)] > apex + 0.5 * current.relaxation_length  # lags the apex
    inside = (s > s_in + 5) & (s < s_out - 5)
    lagged = relaxed_curvature(ch.curvature, ch.ds, 250.0)
    expected = 50.0 * (-ch.curvature + 2.5 * lagged)
    np.testing.assert_allclose(e[inside], expected[inside], atol=2e-3)

    def speed(s_, eta):
        return float(current.speed_sn(np.array([s_]), np.array([eta]))[0])

    assert speed(s_out, -0.5) > 1.2 * speed(s_out, +0.5)  # outer (right) bank faster past the apex
    assert speed(s_in + 10, +0.5) > speed(s_in + 10, -0.5)  # inner faster at the entry (potential flow)
    mirror, _, _ = arc_channel(radius=400.0, angle_deg=90.0, lead=600.0, width=100.0, left=False)
    m = GeometricCurrent(mirror)
    assert m.excess(np.array([s_out]))[0] == pytest.approx(-current.excess(np.array([s_out]))[0], rel=1e-6)


def test_continuity_speeds_the_flow_where_the_river_narrows():
    ch = straight_channel(length=3000.0, width=100.0, ds=5.0)
    narrow = ch.s > 1500
    from dataclasses import replace

    ch = replace(ch, left=np.where(narrow, 30.0, 50.0), right=np.where(narrow, 30.0, 50.0))
    current = GeometricCurrent(ch, mean_speed=0.5)
    U = current.section_speed(ch.s)
    far_wide, far_narrow = ch.s < 1000, ch.s > 2000
    assert U[far_narrow].mean() / U[far_wide].mean() == pytest.approx(100 / 60, rel=1e-3)
    assert U[far_wide].mean() == pytest.approx(0.5 * np.mean(ch.width) / 100.0, rel=1e-3)


def test_geometric_velocity_runs_along_the_centreline_tangent():
    ch, _, _ = arc_channel()
    rng = np.random.default_rng(1)
    s = rng.uniform(0, ch.length, 500)
    n = rng.uniform(-45, 45, 500)
    v = GeometricCurrent(ch).velocity(ch.to_xy(s, n))
    assert v.shape == (500, 2)
    t = np.column_stack([np.interp(s, ch.s, ch.tangent[:, 0]), np.interp(s, ch.s, ch.tangent[:, 1])])
    cross = v[:, 0] * t[:, 1] - v[:, 1] * t[:, 0]
    assert np.abs(cross).max() < 1e-3 * np.abs(v).max()
    assert (np.einsum("ij,ij->i", v, t) > 0).all()


def test_congaree_geometric_current_has_the_mean_speed_asked_for(mask_reach):
    ch, _ = mask_reach
    current = GeometricCurrent(ch)  # the field-trial defaults
    rng = np.random.default_rng(0)
    x0, y0, x1, y1 = ch.water.bounds
    pts = rng.uniform([x0, y0], [x1, y1], (40000, 2))
    import shapely

    pts = pts[shapely.contains_xy(ch.water, pts[:, 0], pts[:, 1])]
    speed = np.hypot(*current.velocity(pts).T)
    assert 0.42 < speed.mean() < 0.58
    assert np.abs(current.excess(ch.s)).max() <= 0.9
    assert 0.05 < np.abs(current.excess(ch.s)).mean() < 0.3


def test_bad_geometric_options():
    ch = straight_channel()
    with pytest.raises(RiverCoverError, match="friction"):
        GeometricCurrent(ch, friction=0.0)
    with pytest.raises(RiverCoverError, match="depth"):
        GeometricCurrent(ch, depth=-3)
    assert isinstance(current_from_options(ch, {"current_speed": 0.3}), GeometricCurrent)
    assert GeometricCurrent(ch).warnings == ()
    assert "outside the usual" in GeometricCurrent(ch, friction=0.05).warnings[0]


# ---------------------------------------------------------------- rasters


def box_lonlat(ch, pad=200.0):
    x0, y0, x1, y1 = ch.water.bounds
    lon0, lat0 = TO_LL.transform(x0 - pad, y0 - pad)
    lon1, lat1 = TO_LL.transform(x1 + pad, y1 + pad)
    return lon0, lat1, lon1, lat0  # west, north, east, south


def test_uniform_uv_raster_in_wgs84_is_turned_into_the_utm_grid(tmp_path):
    ch = reach()
    w, n, e, s = box_lonlat(ch)
    path = tmp_path / "uv.tif"
    write_uv_raster(path, w, n, e, s, u=0.4, v=0.0)  # true east, 0.4 m/s
    current = read_current_raster(str(path), ch)
    v = current.velocity(ch.xy)
    np.testing.assert_allclose(np.hypot(*v.T), 0.4, rtol=1e-6)
    gamma = convergence_deg(LON, LAT)
    assert abs(gamma) > 1.0
    # true east is gamma anticlockwise from grid east when grid north is gamma clockwise from true north
    angle = np.degrees(np.arctan2(v[:, 1], v[:, 0]))
    np.testing.assert_allclose(angle, gamma, atol=0.05)
    assert current.warnings == ()


def test_uniform_raster_recovers_the_closed_form_time(tmp_path):
    V, u, L = 1.5, 0.45, 1000.0
    ch = reach(length=L)
    w, n, e, s = box_lonlat(ch)
    gamma = np.radians(convergence_deg(LON, LAT))
    path = tmp_path / "uv.tif"
    # east and north parts that make a current along grid east: turn grid east into true east/north
    write_uv_raster(path, w, n, e, s, u=u * np.cos(gamma), v=-u * np.sin(gamma))
    current = read_current_raster(str(path), ch)
    plan = up_and_down_plan_at(ORIGIN, L, 20.0)
    sim = simulate(plan, current, Vehicle(speed=V))
    expected = L / (V - u) + L / (V + u) + 20.0 / np.sqrt(V**2 - u**2)
    assert sim.travel_time == pytest.approx(expected, rel=0.005)


def up_and_down_plan_at(origin, length, offset):
    from rivercover_core.model.plan import DOWN, SURVEY, TRANSIT, UP, Leg, Plan

    x0, y0 = origin
    legs = (Leg(kind=SURVEY, coords=np.array([[x0 + length, y0], [x0, y0]]), pass_id=0, direction=UP),
            Leg(kind=TRANSIT, coords=np.array([[x0, y0], [x0, y0 + offset]])),
            Leg(kind=SURVEY, coords=np.array([[x0, y0 + offset], [x0 + length, y0 + offset]]), pass_id=1, direction=DOWN))
    return Plan(method="test", legs=legs, epsg=32617, spacing=20.0, start=(x0 + length, y0))


def test_speed_direction_raster_in_web_mercator(tmp_path):
    ch = reach()
    w, n, e, s = box_lonlat(ch)
    to_merc = Transformer.from_crs(4326, 3857, always_xy=True)
    (mw, mn), (me, ms) = to_merc.transform(w, n), to_merc.transform(e, s)
    path = tmp_path / "sd.tif"
    # speed 0.3 toward 270 degrees (west), in the bands named speed and direction
    write_uv_raster(path, mw, mn, me, ms, u=0.3, v=270.0, crs="EPSG:3857", descriptions=("speed", "direction"))
    v = read_current_raster(str(path), ch).velocity(ch.xy[::20])
    np.testing.assert_allclose(np.hypot(*v.T), 0.3, rtol=1e-6)
    angle = np.degrees(np.arctan2(v[:, 1], v[:, 0])) % 360.0  # mercator north is true north
    np.testing.assert_allclose(angle, 180.0 + convergence_deg(LON, LAT), atol=0.05)


def test_raster_with_nodata_and_partial_cover(tmp_path):
    ch = reach(length=2000.0)
    w, n, e, s = box_lonlat(ch)
    mid = 0.5 * (w + e)
    path = tmp_path / "half.tif"
    cols = np.arange(40)
    mask = np.broadcast_to(cols[None, :] >= 28, (20, 40))  # no data on the east 30%
    write_uv_raster(path, w, n, mid, s, u=0.25, v=0.0, shape=(20, 40), nodata=-9999.0, mask=mask)
    current = read_current_raster(str(path), ch)
    assert current.warnings and "covers" in current.warnings[0]
    np.testing.assert_allclose(np.hypot(*current.velocity(ch.xy).T), 0.25, rtol=1e-6)  # nearest data elsewhere


def test_raster_that_misses_the_river_is_an_error(tmp_path):
    ch = reach()
    path = tmp_path / "far.tif"
    write_uv_raster(path, 10.0, 10.5, 10.5, 10.0, u=0.3, v=0.0)
    with pytest.raises(RiverCoverError, match="does not overlap the reach"):
        read_current_raster(str(path), ch)
    with pytest.raises(RiverCoverError, match="not found"):
        read_current_raster(str(tmp_path / "none.tif"), ch)


def test_one_band_raster_is_an_error(tmp_path):
    import rasterio
    from rasterio.transform import from_bounds

    ch = reach()
    w, n, e, s = box_lonlat(ch)
    path = tmp_path / "one.tif"
    with rasterio.open(path, "w", driver="GTiff", width=4, height=4, count=1, dtype="float32", crs="EPSG:4326",
                       transform=from_bounds(w, s, e, n, 4, 4)) as ds:
        ds.write(np.ones((4, 4), np.float32), 1)
    with pytest.raises(RiverCoverError, match="two"):
        read_current_raster(str(path), ch)


# ---------------------------------------------------------------- point measurements


def write_points(path, lonlat, speed, direction, header="lon,lat,speed,direction"):
    rows = [header] + [f"{lo:.9f},{la:.9f},{sp},{d}" for (lo, la), sp, d in zip(lonlat, speed, direction)]
    path.write_text("\n".join(rows) + "\n")


def test_uniform_point_measurements_recover_the_closed_form_time(tmp_path):
    V, u, L = 1.5, 0.35, 1000.0
    ch = reach(length=L)
    s, n = np.meshgrid(np.linspace(0, L, 11), [-30, 0, 30])
    lonlat = np.column_stack(TO_LL.transform(*ch.to_xy(s.ravel(), n.ravel()).T))
    gamma = convergence_deg(LON, LAT)
    # the water flows along grid east, which is 90 + gamma degrees clockwise from true north
    path = tmp_path / "adcp.csv"
    write_points(path, lonlat, np.full(len(lonlat), u), np.full(len(lonlat), 90.0 + gamma))
    current = read_current_points(str(path), ch)
    v = current.velocity(ch.to_xy(np.array([123.0, 777.0]), np.array([10.0, -40.0])))
    np.testing.assert_allclose(v, [[u, 0], [u, 0]], atol=1e-4)
    sim = simulate(up_and_down_plan_at(ORIGIN, L, 20.0), current, Vehicle(speed=V))
    expected = L / (V - u) + L / (V + u) + 20.0 / np.sqrt(V**2 - u**2)
    assert sim.travel_time == pytest.approx(expected, rel=0.005)


def test_point_direction_is_toward_clockwise_from_north(tmp_path):
    ch = reach()
    lonlat = np.column_stack(TO_LL.transform(*ch.to_xy(np.array([300.0, 700.0]), np.array([0.0, 0.0])).T))
    for toward, sign in ((90.0, 1), (270.0, -1)):
        path = tmp_path / f"p{int(toward)}.csv"
        write_points(path, lonlat, [0.5, 0.5], [toward, toward], header="Longitude,Latitude,Speed,Direction")
        v = read_current_points(str(path), ch).velocity(ch.xy[::50])
        assert np.sign(v[:, 0]).tolist() == [sign] * len(v)  # toward east flows downstream here


def test_points_are_exact_where_measured_and_follow_the_bend(tmp_path):
    ch, s_in, s_out = arc_channel()
    ll = Transformer.from_crs(32617, 4326, always_xy=True)
    s = np.linspace(0, ch.length, 15)
    xy = ch.to_xy(s, np.zeros_like(s))
    lonlat = np.column_stack(ll.transform(*xy.T))
    t = np.column_stack([np.interp(s, ch.s, ch.tangent[:, 0]), np.interp(s, ch.s, ch.tangent[:, 1])])
    north = [Proj("EPSG:32617").get_factors(lo, la).meridian_convergence for lo, la in lonlat]
    bearing = (90.0 - np.degrees(np.arctan2(t[:, 1], t[:, 0])) - np.asarray(north)) % 360.0  # grid angle to compass
    speed = np.linspace(0.3, 0.7, 15)
    path = tmp_path / "drifter.csv"
    write_points(path, lonlat, speed, bearing)
    current = read_current_points(str(path), ch)
    at = current.velocity(xy)
    np.testing.assert_allclose(np.hypot(*at.T), speed, atol=1e-6)
    q = np.linspace(s_in, s_out, 40)
    v = current.velocity(ch.to_xy(q, np.full(40, 20.0)))
    tq = np.column_stack([np.interp(q, ch.s, ch.tangent[:, 0]), np.interp(q, ch.s, ch.tangent[:, 1])])
    cross = v[:, 0] * tq[:, 1] - v[:, 1] * tq[:, 0]
    assert np.abs(cross).max() < 1e-3  # along the local tangent all round the bend


@pytest.mark.parametrize("text, match", [
    ("lon,lat,speed\n-78.6,40,0.3\n", "no direction column"),
    ("lon,lat,speed,direction\n-78.6,40,fast,90\n", "row 2: speed is 'fast', not a number"),
    ("lon,lat,speed,direction\n-78.6,40,-0.3,90\n", "negative"),
    ("lon,lat,speed,direction\n", "has no data rows"),
    ("lon,lat,speed,direction\n10.0,10.0,0.3,90\n", "lies on the reach"),
])
def test_bad_point_files(tmp_path, text, match):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(RiverCoverError, match=match):
        read_current_points(str(path), reach())
