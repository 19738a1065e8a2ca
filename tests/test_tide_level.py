"""A tidal river's water level moves the depths (issue #28): lanes at the low water, tidal shallows in the high.

The oracles: a closed form (a flat bed of known depth under a sinusoidal level, where a survey line is deep
enough exactly while depth + level >= --min-depth), today's depth-adaptive lanes on a raster written here
with the low level taken off (the lanes at low water must be those, bit for bit), and a zero level (today's
plans bit for bit).
"""
from __future__ import annotations

import json
import math
import os

import numpy as np
import pytest

from rivercover_core import cli
from rivercover_core.model.plan import SURVEY, UP, Leg, Plan
from rivercover_core.model.vehicle import Vehicle
from channels import EPSG, straight_channel
from conftest import NEEDS_RIVERS, cases, channel_of, shared_file

M2_S = 12.4206012 * 3600.0
WINDOW = "2027-03-01T00:00Z/2027-03-01T12:25Z"


def level_series(path, amplitude=1.0, mean=0.0, period=M2_S):
    """The synthetic stream of tide_synthetic.csv with a level `mean + amplitude cos(2 pi t / period)` in phase
    with its M2 (high water at the flood's peak), t from 2027-03-01T00:00Z."""
    from rivercover_core.model.tide import iso, read_tide

    stream = read_tide(shared_file("tide_synthetic.csv"))
    t = stream.time - stream.time[0]
    level = mean + amplitude * np.cos(2 * np.pi * t / period)
    with open(path, "w") as f:
        f.write("time,speed_m_s,level_m\n")
        for when, v, h in zip(stream.time, stream.speed, level):
            f.write(f"{iso(when)},{v:.4f},{h:.4f}\n")
    return str(path)


# ---------------------------------------------------------------- a closed form: a flat bed under a sinusoidal level


def flat_bed(channel, depth: float):
    """A DepthRaster of one depth over the channel's water, 2 m cells."""
    import rasterio
    from affine import Affine

    from rivercover_core.model.sensors import DepthRaster

    x0, y0, x1, y1 = channel.water.bounds
    cols, rows = int(math.ceil((x1 - x0) / 2.0)) + 2, int(math.ceil((y1 - y0) / 2.0)) + 2
    return DepthRaster(depth=np.full((rows, cols), depth), transform=Affine(2.0, 0, x0 - 2.0, 0, -2.0, y1 + 2.0),
                       crs_wkt=rasterio.crs.CRS.from_epsg(EPSG).to_wkt(), river_epsg=EPSG, source="flat")


def test_a_line_over_a_flat_bed_is_driven_only_while_depth_plus_level_reaches_min_depth():
    """A 1 km line up a straight channel over a bed 1.0 m below datum, level cos(2 pi t / 12 h), --min-depth 1.5,
    no stream: the line (666.7 s at 1.5 m/s) is deep enough from start t0 exactly when cos(w t) >= 0.49 (the
    0.01 m tolerance) over [t0, t0 + T]: t0 in [-a/w, a/w - T] (a = acos(0.49)), 1.4 h of the 12 h cycle. The
    start choice picks such a start, and the summary's facts say when the line is driven and the level then."""
    from rivercover_core.model.tide import TidalCurrent, TideSeries
    from rivercover_core.model.tide_level import Floor, LevelledTide, LevelSpan
    from rivercover_core.model.currents import UniformCurrent
    from rivercover_core.objectives.timed import Route, choose_start

    ch = straight_channel(length=1000.0, width=100.0)
    period, depth, min_depth, speed = 12 * 3600.0, 1.0, 1.5, 1.5
    w = 2 * math.pi / period
    t = np.arange(-period, 3 * period + 1, 60.0)
    series = TideSeries(time=t, speed=np.zeros_like(t), level=np.cos(w * t), source="sine")
    tide = TidalCurrent(channel=ch, river=UniformCurrent(), stream=series, celerity=1e12, decay=0.0)
    floor = Floor(flat_bed(ch, depth), min_depth, LevelSpan(low=-1.0, high=1.0, first=0.0, last=2 * period))
    current = LevelledTide.of(tide, floor)
    coords = ch.to_xy(np.array([ch.length, 0.0]), np.zeros(2))
    plan = Plan(method="test", legs=(Leg(kind=SURVEY, coords=coords, pass_id=1, direction=UP),), epsg=EPSG,
                spacing=20.0, start=tuple(coords[0]))
    vehicle = Vehicle(speed=speed, min_turn_radius=0.0)
    route = Route.of(plan, current, vehicle)
    T = ch.length / speed
    a = math.acos(min_depth - 0.01 - depth)
    first, last = -a / w, a / w - T  # the closed form, around the high water at t = 0 (and every period)
    starts = np.arange(-period / 2, period / 2, 30.0)
    times, shallow = route.timed(starts)
    sure = (np.abs(starts - first) > 15.0) & (np.abs(starts - last) > 15.0)  # a sub-segment's time from the edges
    expected = ~((starts >= first) & (starts <= last))
    assert np.array_equal(shallow[sure], expected[sure])
    assert (~shallow).sum() * 30.0 == pytest.approx(last - first, abs=60.0)  # 5,050 s of starts
    assert np.all(np.isinf(times[shallow])) and np.allclose(times[~shallow], T, rtol=1e-9)

    choice = choose_start(route, 0.0, period)  # a window of one cycle: its feasible starts lie before high water
    assert period + first <= choice.best <= period + last or 0.0 <= choice.best <= last
    assert choice.facts()["starts_too_shallow"] == int(np.sum(~(((np.arange(73) * 600.0) <= last)
                                                               | ((np.arange(73) * 600.0) >= period + first))))
    report = route.shallows_report(choice.best)
    assert report["too_shallow_legs"] == [] and report["least_water_m"] >= min_depth - 0.01
    assert report["level_m"][0] >= min_depth - 0.01 - depth
    early = route.shallows_report(period / 4)  # low water's side: the line is reported too shallow
    assert early["too_shallow_legs"][0]["seq"] == 0 and early["too_shallow_legs"][0]["water_m"] < min_depth


def test_the_level_at_a_point_is_carried_up_the_reach_like_the_stream():
    """level(s, t) = m + gain (level(t - lag) - m): the upstream end of a 4 km reach at 8 m/s and decay 0.2
    sees the downstream level 500 s later, its range 0.8 of it about the mean."""
    from rivercover_core.model.tide import TidalCurrent, TideSeries
    from rivercover_core.model.tide_level import level_at, level_span
    from rivercover_core.model.currents import UniformCurrent

    ch = straight_channel(length=4000.0, width=100.0)
    t = np.arange(0.0, 2 * M2_S, 60.0)
    series = TideSeries(time=t, speed=np.zeros_like(t), level=1.5 + np.cos(2 * np.pi * t / M2_S))
    tide = TidalCurrent(channel=ch, river=UniformCurrent(), stream=series, celerity=8.0, decay=0.2)
    lag, gain = tide.lag_and_gain(ch.xy[[0, -1]])
    assert lag == pytest.approx([500.0, 0.0]) and gain == pytest.approx([0.8, 1.0])
    mean = float(series.level.mean())
    at = level_at(tide, lag, gain, np.array([3600.0, 3600.0]))
    assert at[1] == pytest.approx(1.5 + math.cos(2 * np.pi * 3600 / M2_S), abs=1e-4)
    assert at[0] == pytest.approx(mean + 0.8 * (1.5 + math.cos(2 * np.pi * 3100 / M2_S) - mean), abs=1e-4)
    span = level_span(tide, ch, 0.0, M2_S)
    assert span.low == pytest.approx(0.5, abs=1e-3)  # the downstream end's low water
    assert span.high == pytest.approx(mean + 0.8 * (2.5 - mean), abs=2e-3)  # the upstream end's high water


# ---------------------------------------------------------------- the Congaree's synthetic depth raster


def congaree_values(tide, **more):
    """The plan options of the Congaree with multibeam depth-adaptive lanes and `tide` (parsed by the CLI)."""
    c = cases()["congaree_long"]
    argv = ["plan", shared_file(c["file"]), "--upstream", "%.6f,%.6f" % tuple(c["upstream"]),
            "--downstream", "%.6f,%.6f" % tuple(c["downstream"]), "--start", "%.7f,%.7f" % tuple(c["start"]),
            "--sensor", "multibeam", "--swath-angle", "120", "--min-depth", "1.5",
            "--depth-raster", more.pop("depth_raster", shared_file(c["depth_raster_synthetic"])),
            "--current-speed", "0.3", "--tide-celerity", "8", "--tide-decay", "0.2", "-o", "/nonexistent/x.geojson"]
    if tide:
        argv += ["--tide", tide]
    for k, v in more.items():
        argv += [f"--{k.replace('_', '-')}"] + ([] if v is True else [str(v)])
    return cli.build_parser().parse_args(cli._glue_negative_points(argv))


def lowered_raster(tmp_path, by: float) -> str:
    """The Congaree's synthetic depth raster with every depth `by` m less."""
    import rasterio

    with rasterio.open(shared_file(cases()["congaree_long"]["depth_raster_synthetic"])) as ds:
        profile, band = ds.profile, ds.read(1, masked=True)
    path = tmp_path / "lowered.tif"
    with rasterio.open(path, "w", **profile) as out:
        out.write(np.ma.filled(band - by, profile.get("nodata") or 0).astype(profile["dtype"]), 1)
    return str(path)


@NEEDS_RIVERS
def test_congaree_lanes_at_low_water_are_todays_lanes_on_the_raster_less_the_low_level(tmp_path):
    """A 1.0 m M2 level about the datum, in phase with the synthetic stream: the lanes are planned at its low,
    -1.00 m, and equal today's lanes on the raster written 1.00 m shallower (lanes, spacing and the L-cover plan
    bit for bit). The tidal shallows at the reach's high water (+0.80 m at the upstream end with decay 0.2) are
    the water 0.70-2.50 m below datum."""
    from rivercover_core import pipeline
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.coverage.planners.tidal_shallows import levelled_design
    from rivercover_core.model.sensors import survey_spacing

    ch = channel_of("congaree_long")
    values = congaree_values(level_series(tmp_path / "tide.csv"), start_window=WINDOW)
    design = levelled_design(ch, pipeline.sensor_of(values), pipeline.current_of(ch, values))
    assert design.span.low == pytest.approx(-1.0, abs=1e-3)
    assert design.span.high == pytest.approx(0.796, abs=1e-3)
    today = survey_spacing(ch, None, pipeline.sensor_of(congaree_values(None, depth_raster=lowered_raster(tmp_path, 1.0))))
    assert np.array_equal(design.choice.layout.lanes, today.layout.lanes)
    assert np.array_equal(design.choice.layout.table, today.layout.table)
    assert design.choice.spacing == today.spacing == pytest.approx(6.56, abs=0.01)  # 7.14 m on the datum
    assert float(today.layout.lanes.max()) == pytest.approx(10.59, abs=0.01)  # 10.61 on the datum
    start = cases()["congaree_long"]["start"]
    ours, theirs = (make_plan(ch, "lcover", c, start_lonlat=start) for c in (design.choice, today))
    assert len(ours.legs) == len(theirs.legs) and all(
        np.array_equal(a.coords, b.coords) for a, b in zip(ours.legs, theirs.legs))
    # water under 1.5 m at low water (41,311 m2 on the datum), of it the tidal shallows at the high water, and
    # what is too shallow even then
    assert today.shallow.area == pytest.approx(91_948, rel=0.001)
    assert design.shallows.area == pytest.approx(87_043, rel=0.001)
    assert design.choice.shallow.area == pytest.approx(11_987, rel=0.001)


@NEEDS_RIVERS
def test_a_zero_level_plans_as_today_bit_for_bit(tmp_path):
    """A level column of zeros: the same lanes, the same plan, no tidal shallows."""
    from rivercover_core import pipeline

    ch = channel_of("congaree_long")
    zero = level_series(tmp_path / "zero.csv", amplitude=0.0)
    plan, current, _ = pipeline.plan_survey(ch, congaree_values(zero, method="lcover", start_window=WINDOW))
    today, _, _ = pipeline.plan_survey(ch, congaree_values(None, method="lcover"))
    assert len(plan.legs) == len(today.legs) and all(
        np.array_equal(a.coords, b.coords) and a.pass_id == b.pass_id for a, b in zip(plan.legs, today.legs))
    assert plan.shallow.equals(today.shallow) and current.floor.shallows_m2 == 0.0


@NEEDS_RIVERS
def test_congaree_tidal_shallows_are_driven_while_the_level_allows(tmp_path):
    """The L-cover plan under the 1.0 m level: the tidal shallows the high water holds long enough for (at
    -0.70 m, 15,652 m2) are toured before the lanes (19.2 h from 09:20Z; after them 24.7 h); most starts in the
    window are refused (a shallow line met at low water), and the chosen one drives every shallow line with at
    least --min-depth of water under it."""
    from rivercover_core import pipeline

    ch = channel_of("congaree_long")
    values = congaree_values(level_series(tmp_path / "tide.csv"), method="lcover", start_window=WINDOW)
    plan, current, vehicle = pipeline.plan_survey(ch, values)
    facts = pipeline.plan_summary(plan, ch, current, vehicle)
    level = facts["current"]["tide"]["level"]
    driven = facts["tidal_shallows_driven"]
    print(json.dumps({k: facts[k] for k in ("start_time", "time_s", "start_choice", "tidal_shallows_driven")}),
          json.dumps(level))
    assert level["lanes_level_m"] == -1.0 and level["shallows_level_m"] == pytest.approx(-0.70, abs=1e-6)
    assert level["tidal_shallows_m2"] == pytest.approx(15_652, rel=0.001)
    assert next(leg for leg in plan.legs if leg.kind == SURVEY).pass_id in current.floor.passes  # the tour first
    assert facts["time_s"] == pytest.approx(69_126, rel=0.002)
    assert driven["too_shallow_legs"] == [] and driven["least_water_m"] >= 1.49
    assert facts["start_choice"]["starts_too_shallow"] > 0
    assert facts["time_s"] is not None and facts["warnings"] == [w for w in facts["warnings"] if "under --min-depth" not in w]


# ---------------------------------------------------------------- --tide-plan end to end, and its bad input


TARAUACA_CUT = ("-70.67608,-7.945346", "-70.653761,-7.948101")  # the first 5.0 km of tarauaca_2017_20km


@NEEDS_RIVERS
def test_tide_plan_end_to_end_on_a_tarauaca_cut(tmp_path, capsys):
    """rivercover plan --tide --start-window --tide-plan on 5 km of the Tarauaca (25 m spacing, the synthetic
    stream): the summary's start, time and ratio to the tide-blind optimal plan at its own best start, as
    measured (17,267 s from 11:27:30Z against 18,266 s from 12:00Z: 0.945)."""
    out = tmp_path / "plan.geojson"
    base = ["plan", shared_file("tarauaca_2017_20km.geojson"), "--upstream", TARAUACA_CUT[0], "--downstream",
            TARAUACA_CUT[1], "--spacing", "25", "--current-speed", "0.3", "--tide", shared_file("tide_synthetic.csv"),
            "--tide-celerity", "8", "--tide-decay", "0.2", "-q", "-o", str(out)]
    assert cli.main(base + ["--method", "optimal", "--start-window", WINDOW, "--tide-plan"]) == 0
    facts = json.loads(capsys.readouterr().out)
    tide_plan = facts["search"]["tide_plan"]
    assert facts["start_time"] == tide_plan["start_time"] == "2027-03-01T11:27:30Z"
    assert facts["time_s"] == tide_plan["tide_aware_time_s"] == pytest.approx(17266.5, abs=1.0)
    assert tide_plan["tide_blind_time_s"] == pytest.approx(18266.4, abs=1.0)
    assert tide_plan["ratio_to_tide_blind"] == pytest.approx(0.9453, abs=1e-4)
    assert facts["end_time"] == "2027-03-01T16:15:17Z" and out.exists()
    for extra, words in [(["--method", "lcover", "--start-window", WINDOW, "--tide-plan"], "give --method optimal"),
                         (["--method", "optimal", "--tide-plan"], "needs --tide (or --tide-constituents) and --start-window")]:
        bad = tmp_path / "bad.geojson"
        assert cli.main(base[:-1] + [str(bad)] + extra) == 2
        err = capsys.readouterr().err.strip()
        assert words in err and len(err.splitlines()) == 1, err
        assert not bad.exists()


@NEEDS_RIVERS
def test_sorties_in_a_tide_carry_their_times_and_one_past_the_series_is_refused(tmp_path, capsys):
    """--endurance 150 with the synthetic stream from 00:10Z on the Tarauaca cut (L-cover, 25 m): four sorties
    flown back to back, each with its start and end time; the third meets the ebb and takes 7.5 h in the tide
    against 2.3 h in the river's steady current (measured), which the summary says (over_endurance_s). With a
    series ending at 10:00Z, which covers the unsplit survey (until 08:29Z), the third sortie would end after it:
    one line saying until when the sorties need the series, exit 2, no file."""
    out = tmp_path / "plan.geojson"
    base = ["plan", shared_file("tarauaca_2017_20km.geojson"), "--upstream", TARAUACA_CUT[0], "--downstream",
            TARAUACA_CUT[1], "--spacing", "25", "--method", "lcover", "--current-speed", "0.3", "--tide-celerity", "8",
            "--tide-decay", "0.2", "--start-time", "2027-03-01T00:10Z", "--endurance", "150", "-q", "-o", str(out)]
    assert cli.main(base + ["--tide", shared_file("tide_synthetic.csv")]) == 0
    facts = json.loads(capsys.readouterr().out)
    sorties = facts["sorties"]
    assert [s["start_time"] for s in sorties] == ["2027-03-01T00:10:00Z", "2027-03-01T01:30:52Z",
                                                  "2027-03-01T03:38:40Z", "2027-03-01T11:08:48Z"]
    assert all(a["end_time"] == b["start_time"] for a, b in zip(sorties, sorties[1:]))
    assert sorties[2]["tide_time_s"] == pytest.approx(27007.3, abs=1.0) and sorties[2]["over_endurance_s"] > 18000
    assert facts["end_time"] == "2027-03-01T08:29:20Z"  # the unsplit survey's
    short = tmp_path / "short.csv"
    short.write_text("".join(open(shared_file("tide_synthetic.csv")).readlines()[:62]))  # to 10:00Z
    assert not out.exists() and len(list(tmp_path.glob("plan_s*.geojson"))) == 4  # one mission a sortie
    for written in tmp_path.glob("plan_s*"):
        written.unlink()
    assert cli.main(base + ["--tide", str(short)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "sortie 03 of 4 ends at 2027-03-01T10:55:32Z" in err, err
    assert "need the series until about 2027-03-01T13:19:13Z" in err
    assert not list(tmp_path.glob("plan*"))
