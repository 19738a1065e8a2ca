"""Survey design (issue 14, items 1, 2, 6): spacing from the sensor and a standard, depth-adaptive
multibeam lanes, clearance that keeps coverage, and the bad input of those options."""
import json
import os
from functools import lru_cache

import numpy as np
import pytest
import rasterio
import shapely

from conftest import MASK_REACH, STANDIN, cases, channel_of, shared_file
from helpers import assert_valid_plan
from rivercover_core.cli import main
from rivercover_core.coverage.lines import MIN_LINE
from rivercover_core.objectives.swath import reach_coverage
from rivercover_core.model.plan import read_plan
from rivercover_core.coverage.planners import make_plan
from rivercover_core.errors import RiverCoverError
from rivercover_core.geo.river import load_river
from rivercover_core.geo.synth import SynthParams, make_synth, true_depth, write_synth
from rivercover_core.model.channel import build_channel
from rivercover_core.mission.thin import plan_line_quality, route_from_plan
from rivercover_core.model.sensors import SensorOptions, iho_spacing, lane_spacing, read_depth_raster, survey_spacing
from rivercover_core.objectives.swath import depth_swath, swath_coverage, swath_of_track

CONGAREE_DEPTH = cases()[MASK_REACH]["depth_raster_synthetic"]  # the stand-in's without ../shared
MULTIBEAM = dict(sensor="multibeam", swath_angle=120.0, overlap=10.0, min_depth=1.5)


def congaree_args(*extra):
    c = cases()[MASK_REACH]
    ll = lambda p: f"{p[0]},{p[1]}"  # noqa: E731
    return ["plan", shared_file(c["file"]), f"--upstream={ll(c['upstream'])}", f"--downstream={ll(c['downstream'])}",
            f"--start={ll(c['start'])}", "-q", *extra]


def test_iho_and_multibeam_spacing_rules():
    assert iho_spacing("iho-1b", 3.0) == 25.0 and iho_spacing("iho-1b", 10.0) == 30.0
    assert iho_spacing("iho-2", 20.0) == 200.0 and iho_spacing("iho-2", 60.0) == 240.0
    # 120 degrees: the swath is 2 d tan 60 = 3.46 d; 10% overlap leaves 3.12 d between lanes
    assert float(lane_spacing(4.0, 120.0, 0.1)) == pytest.approx(2 * 4.0 * np.sqrt(3) * 0.9)


def test_congaree_singlebeam_iho_1b_gives_25_m_and_names_the_rule(tmp_path, capsys):
    out = tmp_path / "plan.geojson"
    assert main(congaree_args("--sensor", "singlebeam", "--standard", "iho-1b", "--depth", "3",
                              "--method", "lcover", "-o", str(out))) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["spacing_m"] == 25.0
    assert "IHO S-44" in summary["spacing_rule"] and "Order 1b" in summary["spacing_rule"]
    meta = json.load(open(out))["rivercover"]
    assert meta["spacing_m"] == 25.0 and meta["spacing_rule"] == summary["spacing_rule"]
    assert read_plan(str(out)).spacing == 25.0


def test_multibeam_at_one_depth_is_a_constant_spacing():
    choice = survey_spacing(channel_of(MASK_REACH), None, SensorOptions(depth=4.0, **MULTIBEAM))
    assert choice.layout is None and choice.spacing == pytest.approx(12.47, abs=0.01)
    assert "flat bed" in choice.rule


@lru_cache(maxsize=None)
def congaree_adaptive():
    ch = channel_of(MASK_REACH)
    choice = survey_spacing(ch, None, SensorOptions(depth_raster=shared_file(CONGAREE_DEPTH), **MULTIBEAM))
    return ch, choice, read_depth_raster(shared_file(CONGAREE_DEPTH), ch)


@pytest.mark.slow
def test_congaree_depth_adaptive_multibeam_covers_the_deep_water_near_the_ideal_length():
    ch, choice, raster = congaree_adaptive()
    plan = make_plan(ch, "lcover", choice, start_lonlat=cases()[MASK_REACH]["start"])
    seen = swath_coverage(plan.path, raster, ch.water, 120.0, 0.1, 1.5)
    assert seen.coverage >= 0.95  # measured 0.995
    # measured 1.27: every cluster holds a lane at every station of it (1.11 at the 96% rule)
    assert plan.length <= {"congaree_long": 1.30, STANDIN: 1.35}[MASK_REACH] * seen.ideal_length_m  # stand-in 1.31
    # the constant spacing at the 10th-percentile depth drives much further for the same water
    constant = make_plan(ch, "lcover", choice.spacing, start_lonlat=cases()[MASK_REACH]["start"])
    assert constant.length > 1.5 * plan.length
    # lane counts follow the depth, not the width alone
    ks = [c.k for c in plan.details.clusters]
    assert len(set(ks)) > 1
    assert 0.05 < plan.design.shallow_share < 0.15  # measured 9.2%


@pytest.mark.slow
@pytest.mark.parametrize("method", ["lcover", "mcover", "lmcover", "optimal"])
def test_joined_survey_lines_do_not_cross_shallow_water(method):
    """A lane cut by water shallower than --min-depth stays cut: its pieces are joined only over water
    deep enough to survey (before, 243-458 m of the Congaree's survey lines ran over it)."""
    ch, choice, _ = congaree_adaptive()
    plan = make_plan(ch, method, choice, start_lonlat=cases()[MASK_REACH]["start"])
    deep = choice.layout.deep_water.buffer(plan.design.max_deviation + 0.01)  # the waypoint thinning's leeway
    assert sum(shapely.difference(leg.line, deep).length for leg in plan.passes) == 0.0, method


def test_lanes_are_closer_in_shallow_water_than_over_the_thalweg():
    ch, choice, raster = congaree_adaptive()
    layout, k = choice.layout, 8
    i = int(np.argmax(layout.lanes))
    t = layout.bank_fraction(np.full(k, ch.s[i]), (np.arange(k) + 0.5) / k)
    pts = ch.right_points[i] + (ch.left_points[i] - ch.right_points[i]) * t[:, None]
    gaps = np.hypot(*np.diff(pts, axis=0).T)
    depth_between = raster.at(0.5 * (pts[1:] + pts[:-1]))
    assert np.corrcoef(gaps, depth_between)[0, 1] > 0.9
    assert gaps.max() > 1.5 * gaps.min()


@lru_cache(maxsize=None)
def synthetic_river(folder):
    sr = make_synth(SynthParams(seed=3, width=80.0, length=2000.0))
    paths = write_synth(sr, folder)
    river = load_river(paths["mask"])
    return sr, paths, build_channel(river, sr.upstream, sr.downstream)


def test_synth_writes_a_depth_truth_raster(tmp_path):
    sr, paths, ch = synthetic_river(str(tmp_path))
    with rasterio.open(paths["depth"]) as ds:
        depth = ds.read(1, masked=True)
        assert ds.crs.to_epsg() == sr.river.epsg
    assert depth.min() == pytest.approx(sr.params.bank_depth, abs=0.2)
    assert depth.max() == pytest.approx(sr.params.max_depth, abs=0.05)
    assert np.isnan(true_depth(sr, np.array([[0.0, 0.0]])))[0]
    # the thalweg is off the centre toward the outer bank in bends
    i = int(np.argmax(np.abs(sr.curvature)))
    normal = np.array([-np.gradient(sr.xy[:, 1])[i], np.gradient(sr.xy[:, 0])[i]])
    normal /= np.hypot(*normal)
    n = np.linspace(-0.45, 0.45, 91) * sr.width[i]
    d = true_depth(sr, sr.xy[i] + n[:, None] * normal)
    outer = -np.sign(sr.curvature[i])
    assert np.sign(n[np.nanargmax(d)]) == outer


@pytest.mark.slow
@pytest.mark.parametrize("method", ["lcover", "mcover", "lmcover", "optimal"])
def test_synthetic_river_multibeam_plan_against_its_true_depth(method, tmp_path_factory):
    sr, paths, ch = synthetic_river(str(tmp_path_factory.getbasetemp() / "synth_depth"))
    choice = survey_spacing(ch, None, SensorOptions(depth_raster=paths["depth"], **MULTIBEAM))
    plan = make_plan(ch, method, choice)
    seen = swath_coverage(plan.path, read_depth_raster(paths["depth"], ch), ch.water, 120.0, 0.1, 1.5)
    assert seen.coverage >= 0.95, method  # measured 0.995-1.0
    # measured 1.25 (lcover), 1.28 (mcover), 1.27 (optimal): every span's count holds a lane's spacing at every
    # station (1.21-1.23 at the 96% rule); LM-cover has crossings in every cluster
    assert plan.length <= (1.35 if method == "lmcover" else 1.30) * seen.ideal_length_m, method
    assert plan.shallow is not None and plan.design.shallow_m2 == pytest.approx(plan.shallow.area, abs=0.1)


def test_shallow_water_is_written_beside_the_plan_and_in_it(tmp_path, capsys):
    sr, paths, _ = synthetic_river(str(tmp_path / "river"))
    out = tmp_path / "plan.geojson"
    up, dn = ",".join(map(str, sr.upstream)), ",".join(map(str, sr.downstream))
    assert main(["plan", paths["mask"], f"--upstream={up}", f"--downstream={dn}", "-q", "--method", "lcover",
                 "--sensor", "multibeam", "--swath-angle", "120", "--depth-raster", paths["depth"],
                 "--min-depth", "1.5", "-o", str(out)]) == 0
    summary = json.loads(capsys.readouterr().out)
    shallow = tmp_path / "plan_shallow.geojson"
    assert str(shallow) in summary["files"]
    layer = json.load(open(shallow))["features"][0]
    assert layer["geometry"]["type"] in ("Polygon", "MultiPolygon")
    assert layer["properties"]["area_m2"] == pytest.approx(summary["shallow_m2"], rel=1e-6)
    reloaded = read_plan(str(out))
    assert reloaded.shallow.area == pytest.approx(summary["shallow_m2"], rel=0.01)
    assert 0.1 < summary["shallow_share"] < 0.25  # the banks shallower than 1.5 m: 16%


def test_default_clearance_keeps_a_narrow_river_covered():
    """A 25 m river with an 8 m spacing: a 5 m clearance leaves strips along the banks, said with
    their area; the default does not."""
    sr = make_synth(SynthParams(seed=1, width=25.0, length=600.0, width_variation=0.0))
    ch = build_channel(sr.river, sr.upstream, sr.downstream)
    wide = make_plan(ch, "lcover", 8.0, clearance=5.0)
    assert 0.04 < wide.design.bank_strips_share < 0.12  # measured 8.5% (1,268 m^2); coverage 90.3% against 99.4%
    assert any("stay unsurveyed" in w and "--clearance" in w for w in wide.warnings)
    default = make_plan(ch, "lcover", 8.0)
    assert default.design.clearance <= 4.0 and default.design.bank_strips_m2 == 0
    assert reach_coverage(default.path, ch.water, 8.0) > reach_coverage(wide.path, ch.water, 8.0) + 0.03


def test_real_reaches_keep_the_5_m_default_clearance():
    for name in (MASK_REACH,):
        plan = make_plan(channel_of(name), "lcover", cases()[name]["spacing_m"])
        assert plan.design.clearance == 5.0


def shifted_raster(tmp_path, dx: float) -> str:
    src = shared_file(CONGAREE_DEPTH)
    out = str(tmp_path / "far.tif")
    with rasterio.open(src) as ds:
        profile = ds.profile
        profile["transform"] = ds.transform * ds.transform.translation(dx / ds.transform.a, 0)
        with rasterio.open(out, "w", **profile) as dst:
            dst.write(ds.read())
    return out


BAD = {
    "both sources": (["--spacing", "28", "--sensor", "singlebeam", "--standard", "iho-1b", "--depth", "3"], "one way"),
    "no source": ([], "one way"),
    "no depth": (["--sensor", "multibeam", "--swath-angle", "120"], "needs the depth"),
    "swath angle 0": (["--sensor", "multibeam", "--swath-angle", "0", "--depth", "3"], "--swath-angle"),
    "swath angle 180": (["--sensor", "multibeam", "--swath-angle", "180", "--depth", "3"], "--swath-angle"),
    "overlap below 0": (["--sensor", "multibeam", "--swath-angle", "120", "--overlap", "-1", "--depth", "3"], "--overlap"),
    "overlap 100": (["--sensor", "multibeam", "--swath-angle", "120", "--overlap", "100", "--depth", "3"], "--overlap"),
    "no standard": (["--sensor", "singlebeam", "--depth", "3"], "--standard"),
    "raster off the reach": (["--sensor", "multibeam", "--swath-angle", "120", "--depth-raster", "FAR"],
                             "does not overlap the reach"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_sensor_input_is_one_line_exit_2_nothing_written(case, tmp_path, capsys):
    extra, words = BAD[case]
    extra = [shifted_raster(tmp_path, 50_000.0) if a == "FAR" else a for a in extra]
    out = tmp_path / "plan.geojson"
    try:
        code = main(congaree_args(*extra, "-o", str(out)))
    except SystemExit as exc:  # a value argparse rejects: the same one line and exit 2
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and words in err and "Traceback" not in err, err
    assert not out.exists() and not (tmp_path / "plan_shallow.geojson").exists()


def test_no_deep_water_is_an_error():
    ch = channel_of(MASK_REACH)
    with pytest.raises(RiverCoverError, match="--min-depth"):
        survey_spacing(ch, None, SensorOptions(depth_raster=shared_file(CONGAREE_DEPTH),
                                               **{**MULTIBEAM, "min_depth": 50.0}))


def test_a_depth_raster_in_another_crs_gives_the_same_lanes(tmp_path):
    """The Congaree depth warped from UTM 17N to WGS84 degrees: the same lanes needed, within 3%."""
    from rasterio.warp import Resampling, calculate_default_transform, reproject

    src_path, out = shared_file(CONGAREE_DEPTH), str(tmp_path / "depth_4326.tif")
    with rasterio.open(src_path) as src:
        transform, width, height = calculate_default_transform(src.crs, "EPSG:4326", src.width, src.height, *src.bounds)
        profile = {**src.profile, "crs": "EPSG:4326", "transform": transform, "width": width, "height": height}
        with rasterio.open(out, "w", **profile) as dst:
            reproject(rasterio.band(src, 1), rasterio.band(dst, 1), resampling=Resampling.nearest,
                      src_nodata=src.nodata, dst_nodata=src.nodata)
    ch, choice, _ = congaree_adaptive()
    warped = survey_spacing(ch, None, SensorOptions(depth_raster=out, **MULTIBEAM))
    assert warped.layout.lanes.sum() == pytest.approx(choice.layout.lanes.sum(), rel=0.03)
    assert warped.spacing == pytest.approx(choice.spacing, rel=0.03)


def test_singlebeam_reads_the_mean_depth_of_a_raster():
    ch = channel_of(MASK_REACH)
    choice = survey_spacing(ch, None, SensorOptions(sensor="singlebeam", standard="iho-2",
                                                    depth_raster=shared_file(CONGAREE_DEPTH)))
    assert choice.spacing == 200.0 and choice.layout is None  # 4 x about 2.5 m is under 200 m
    assert "Order 2" in choice.rule and os.path.basename(CONGAREE_DEPTH) in choice.rule


# ---------------------------------------------------------------- every --min-depth (issue 24)

MIN_DEPTHS = (0.5, 1.0, 1.5, 3.0)
EVERY_METHOD = ("lcover", "mcover", "lmcover", "optimal", "zcover", "tcover")


@lru_cache(maxsize=None)
def congaree_multibeam_plan(min_depth: float, method: str):
    ch = channel_of(MASK_REACH)
    choice = survey_spacing(ch, None, SensorOptions(depth_raster=shared_file(CONGAREE_DEPTH),
                                                    **{**MULTIBEAM, "min_depth": min_depth}))
    return ch, choice, make_plan(ch, method, choice, start_lonlat=cases()[MASK_REACH]["start"])


def test_the_readme_multibeam_line_plans_at_the_default_min_depth(tmp_path, capsys):
    """The README's multibeam line with the default --min-depth 1 ended in a GEOS traceback (exit 1): the
    clearance (0.14 m: half the 3.1 m lane spacing at 1 m less two deviations) was smaller than the
    deviation (0.71 m, a tenth of the 7.1 m reference spacing), and the clearance check got -0.57 m."""
    for method in ("optimal", "lcover"):
        out = tmp_path / f"{method}.waypoints"
        assert main(congaree_args("--sensor", "multibeam", "--swath-angle", "120", "--depth-raster",
                                  shared_file(CONGAREE_DEPTH), "--method", method, "-o", str(out))) == 0
        summary = json.loads(capsys.readouterr().out)
        assert summary["min_depth_m"] == 1.0 and summary["on_land_m"] == 0.0
        # a tenth of the 3.12 m lanes at 1 m, and the clearance 0.3 of them: more than the deviation
        assert summary["max_deviation_m"] == pytest.approx(0.312, abs=0.001)
        assert summary["clearance_m"] == pytest.approx(0.935, abs=0.006)  # rounded to cm
        assert any(path.endswith(".waypoints") for path in summary["files"])


@pytest.mark.slow
@pytest.mark.parametrize("method", EVERY_METHOD)
@pytest.mark.parametrize("min_depth", MIN_DEPTHS)
def test_every_min_depth_plans_every_method_off_the_land_and_the_banks(min_depth, method):
    """Deviation and clearance from the narrowest swath (the lanes at --min-depth): never a negative
    tolerance, and the lines as the vehicle gets them keep the clearance less the deviation. Measured
    (waypoints, path km): at 0.5 m L-cover 4,630 / 52.5, optimal 4,376 / 53.7; at 1 m 2,540 / 44.0 and
    2,582 / 44.7; at 1.5 m 1,752 / 37.6 and 1,836 / 37.9; at 3 m 658 / 27.9 and 733 / 27.8."""
    ch, choice, plan = congaree_multibeam_plan(min_depth, method)
    narrowest = float(lane_spacing(min_depth, 120.0, 0.1))
    assert plan.design.max_deviation == pytest.approx(min(1.0, narrowest / 10))
    assert plan.design.clearance == pytest.approx(min(5.0, narrowest / 2 - 2 * plan.design.max_deviation))
    assert plan.design.clearance > plan.design.max_deviation
    assert_valid_plan(plan, ch, label=f"min depth {min_depth}")
    route = route_from_plan(plan, plan.design.max_deviation)
    flown = [xy for xy, leg in zip(route.legs_xy, plan.legs) if leg.kind != "transit"]
    lines = shapely.linestrings(np.concatenate(flown), indices=np.repeat(np.arange(len(flown)), [len(xy) for xy in flown]))
    nearest = float(shapely.distance(ch.river.water.boundary, lines).min())
    assert nearest >= plan.design.clearance - plan.design.max_deviation - 1e-6, (nearest, plan.design)


@pytest.mark.parametrize("clearance", [0.0, 0.5, 1.0])
def test_a_clearance_at_or_under_the_deviation_plans(clearance):
    """--spacing 28 --clearance 1 (or 0.5) raised "Clipping rectangle must be non-empty": the clearance
    check of joined lines got the clearance less the 1 m deviation, 0 m or less."""
    ch = channel_of(MASK_REACH)
    plan = make_plan(ch, "lcover", 28.0, clearance=clearance, start_lonlat=cases()[MASK_REACH]["start"])
    assert plan.design.clearance == clearance and plan.design.max_deviation == 1.0
    assert_valid_plan(plan, ch)


SPACING_SOURCES = {
    "--spacing 28": lambda ch: 28.0,
    "singlebeam iho-1b, depth 3": lambda ch: survey_spacing(ch, None, SensorOptions(sensor="singlebeam",
                                                                                  standard="iho-1b", depth=3.0)),
    "multibeam, depth 4": lambda ch: survey_spacing(ch, None, SensorOptions(depth=4.0, **MULTIBEAM)),
}


@pytest.mark.slow
@pytest.mark.parametrize("method", EVERY_METHOD)
@pytest.mark.parametrize("source", list(SPACING_SOURCES) + [f"multibeam, depth raster, min depth {d:g}" for d in MIN_DEPTHS])
def test_no_survey_line_under_10_m_in_any_sensor_mode(source, method):
    """A lane cut by water too shallow to plan left its pieces over deep pockets as survey lines: a
    multibeam plan at --min-depth 1.5 had 1-5 lines of 4.7-9.3 m per method (a 6.3 m P014 in GPX, KML, LNW
    and GeoJSON), at --min-depth 1 7-12; none now, as with the constant spacings."""
    if source in SPACING_SOURCES:
        ch = channel_of(MASK_REACH)
        plan = make_plan(ch, method, SPACING_SOURCES[source](ch), start_lonlat=cases()[MASK_REACH]["start"])
    else:
        ch, _, plan = congaree_multibeam_plan(float(source.rsplit(" ", 1)[1]), method)
    quality = plan_line_quality(plan)
    assert quality.short_lines == 0 and quality.shortest_m >= MIN_LINE, (source, method, quality)


# ---------------------------------------------------------------- coverage means one thing (issue 24)

def multibeam_summary(tmp_path, capsys, method="lcover", min_depth="1.5"):
    out = tmp_path / f"{method}.geojson"
    assert main(congaree_args("--sensor", "multibeam", "--swath-angle", "120", "--depth-raster",
                              shared_file(CONGAREE_DEPTH), "--min-depth", min_depth, "--method", method,
                              "-o", str(out))) == 0
    return json.loads(capsys.readouterr().out), out


def test_multibeam_coverage_is_the_swath_at_the_local_depth_and_deep_water_coverage_its_share_of_the_deep_water(
        tmp_path, capsys):
    """The multibeam summary's `coverage` said 0.574 (the route buffered by half the 7.1 m reference spacing)
    while the deep water was 99.5% covered: two measures under one name. Now `coverage` is the reach's
    water under the plan's own swath model (the swath at the local depth: 0.913, the 9.2% of the water under
    1.5 m being mostly unplanned) and `deep_water_coverage` the water at least 1.5 m deep under it (0.991)."""
    summary, out = multibeam_summary(tmp_path, capsys)
    ch, choice, raster = congaree_adaptive()
    plan = read_plan(str(out))
    swath = swath_of_track(plan.path, depth_swath(raster, 120.0))
    deep = shapely.difference(ch.water, plan.shallow)
    assert summary["coverage"] == pytest.approx(shapely.intersection(ch.water, swath).area / ch.water.area, abs=1e-4)
    assert summary["deep_water_coverage"] == pytest.approx(shapely.intersection(deep, swath).area / deep.area, abs=1e-4)
    assert summary["deep_water_coverage"] >= 0.985  # measured 0.9907 (the cells under the swath: 0.995)
    assert 0.88 < summary["coverage"] < 1 - 0.5 * summary["shallow_share"]  # measured 0.913
    # the reference spacing's buffer, which `coverage` was, is no measure of this plan
    assert reach_coverage(plan.path, ch.water, plan.spacing) < summary["coverage"] - 0.2
    # simulate reads the swath model from the saved plan: the same numbers
    c = cases()[MASK_REACH]
    assert main(["simulate", str(out), "--water", shared_file(c["file"]), "--upstream", f"{c['upstream'][0]},{c['upstream'][1]}",
                 "--downstream", f"{c['downstream'][0]},{c['downstream'][1]}"]) == 0
    simulated = json.loads(capsys.readouterr().out)
    assert simulated["coverage"] == summary["coverage"]
    assert simulated["deep_water_coverage"] == summary["deep_water_coverage"]


def test_a_constant_spacing_coverage_is_its_spacing_buffer_and_has_no_deep_water_field(tmp_path, capsys):
    out = tmp_path / "plan.geojson"
    assert main(congaree_args("--sensor", "multibeam", "--swath-angle", "120", "--depth", "4", "--method", "lcover",
                              "-o", str(out))) == 0
    summary = json.loads(capsys.readouterr().out)
    plan = read_plan(str(out))
    ch = channel_of(MASK_REACH)
    assert summary["coverage"] == round(reach_coverage(plan.path, ch.water, plan.spacing), 4)
    assert "deep_water_coverage" not in summary


def test_a_moved_depth_raster_leaves_the_coverage_unmeasured_with_a_warning(tmp_path, capsys):
    summary, out = multibeam_summary(tmp_path, capsys)
    doc = json.load(open(out))
    doc["rivercover"]["design"]["depth_raster"] = str(tmp_path / "gone.tif")
    json.dump(doc, open(out, "w"))
    c = cases()[MASK_REACH]
    assert main(["simulate", str(out), "--water", shared_file(c["file"]), "--upstream", f"{c['upstream'][0]},{c['upstream'][1]}",
                 "--downstream", f"{c['downstream'][0]},{c['downstream'][1]}"]) == 0
    simulated = json.loads(capsys.readouterr().out)
    assert simulated["coverage"] is None and simulated["deep_water_coverage"] is None
    assert any("coverage not measured" in w and "gone.tif" in w for w in simulated["warnings"])
    # the plan file keeps coordinates to 1e-8 degrees, so the time read back may differ in its last digit
    assert simulated["time_s"] == pytest.approx(summary["time_s"], abs=0.5)


@pytest.mark.qgis
def test_the_qgis_plan_coverage_is_the_cli_coverage(plugin, tmp_path, capsys):
    """The plan algorithm's COVERAGE is the summary's `coverage`, the swath at the local depth too."""
    from qgis_inprocess import plan_params, run

    summary, _ = multibeam_summary(tmp_path, capsys)
    c = {**cases()[MASK_REACH], "path": shared_file(cases()[MASK_REACH]["file"])}
    params = plan_params(c, tmp_path, METHOD="lcover", SPACING=None, SENSOR="multibeam", SWATH_ANGLE=120.0,
                         DEPTH_RASTER=shared_file(CONGAREE_DEPTH), MIN_DEPTH=1.5, MISSION=str(tmp_path / "q.waypoints"))
    result = run("plan", params)
    assert result["COVERAGE"] == pytest.approx(summary["coverage"], abs=1e-4)
