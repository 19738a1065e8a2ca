"""Planned vs flown: a simulated run of a plan, logged to a real .tlog with GPS noise, read back and
compared with the plan; the statistics must match the noise and the timing that went in."""
from __future__ import annotations

import json

import numpy as np
import pytest
import shapely

from rivercover_core.survey import logs, report
from rivercover_core.cli import main
from rivercover_core.errors import RiverCoverError
from rivercover_core.fileio import atomic_write
from rivercover_core.model.plan import plan_to_geojson

from simulated_survey import (EPSG, SIGMA, SPEED, boustrophedon_plan, make_reach, noisy_survey, simulate_run,
                              write_short_tlog)


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    folder = tmp_path_factory.mktemp("report")
    return *noisy_survey(folder), folder


def leg_of_fix(plan, run) -> np.ndarray:
    """Index of the plan leg the simulated vehicle was on at each GPS fix."""
    ends = np.cumsum([leg.length for leg in plan.legs])
    return np.searchsorted(ends, SPEED * run.gps_time)


def noisy_xy(run):
    track = logs.make_track(run.gps_time, run.gps_lon_e7 * 1e-7, run.gps_lat_e7 * 1e-7)
    return logs.track_xy(track, EPSG)


def test_cross_track_statistics_match_the_injected_noise(survey):
    reach, plan, run, tlog, _ = survey
    rep = report.report_track(plan, logs.read_log(tlog).track, reach.water)
    half_normal_mean = SIGMA * np.sqrt(2 / np.pi)  # E|e| of Gaussian cross-track noise
    p95 = SIGMA * 1.959964  # 95th percentile of |e|
    assert len(rep.passes) == 4
    for p in rep.passes:
        assert p.cross_track_mean_abs_m == pytest.approx(half_normal_mean, rel=0.15)
        assert p.cross_track_p95_m == pytest.approx(p95, rel=0.15)
        assert p.cross_track_rms_m == pytest.approx(SIGMA, rel=0.15)
        assert abs(p.cross_track_mean_m) < 0.1
        # time on the pass: its length at the run's speed; speed over ground along it
        assert p.time_s == pytest.approx(p.planned_length_m / SPEED, rel=0.02)
        assert p.speed_mps == pytest.approx(SPEED, rel=0.02)
        assert p.visits == 1 and p.completion > 0.99 and p.coverage > 0.999
    s = rep.summary()
    assert s["cross_track_mean_abs_m"] == pytest.approx(half_normal_mean, rel=0.05)
    assert s["coverage"] > 0.999 and s["gaps"] == 0
    assert 0.98 < s["water_coverage"] <= 1.0


def test_points_on_transits_are_not_matched_to_passes(survey):
    _, plan, run, tlog, _ = survey
    rep = report.compare_to_plan(plan, run.gps_time, noisy_xy(run))
    leg = leg_of_fix(plan, run)
    pass_of_leg = np.array([l.pass_id if l.kind == "survey" else report.NO_PASS for l in plan.legs])
    truth = pass_of_leg[np.clip(leg, 0, len(plan.legs) - 1)]
    on_survey = truth != report.NO_PASS
    assert np.mean(rep.pass_of_point[on_survey] == truth[on_survey]) > 0.98
    assert np.mean(rep.pass_of_point[~on_survey] != report.NO_PASS) < 0.1  # only the last metres into a pass


def test_a_transit_zigzagging_across_the_passes_is_not_flown_on_them():
    """The way out zigzags bank to bank at ~32 degrees to the passes (inside the heading tolerance),
    and the passes have different vertex counts; the crossings must not count as flying the passes."""
    from dataclasses import replace

    from rivercover_core.model.plan import TRANSIT, Leg

    reach = make_reach(amplitude=0.0)  # straight, so that the zigzag cuts the passes at 32 degrees throughout
    plan = boustrophedon_plan(reach)
    legs = list(plan.legs)
    legs[4] = replace(legs[4], coords=legs[4].coords[::3])  # pass 1 with a third of the vertices
    last_pass_end = legs[-1].coords[0]  # the last pass ends at the upstream end (s = 10)
    s_out = np.arange(50.0, reach.length, 80.0)
    zigzag = reach.to_xy(s_out, np.where(np.arange(len(s_out)) % 2 == 0, -25.0, 25.0))
    legs[-1] = Leg(TRANSIT, np.vstack([last_pass_end, zigzag]))  # out to the downstream end
    zplan = replace(plan, legs=tuple(legs), closed=False)
    run = simulate_run(zplan, reach, gps_sigma=SIGMA, speed=SPEED, seed=9)
    rep = report.compare_to_plan(zplan, run.gps_time, noisy_xy(run))
    leg = np.clip(leg_of_fix(zplan, run), 0, len(legs) - 1)
    on_way_out = leg == len(legs) - 1
    assert np.mean(rep.pass_of_point[on_way_out] != report.NO_PASS) < 0.05
    for p in rep.passes:
        assert p.visits == 1 and p.completion > 0.98
        assert p.cross_track_mean_abs_m == pytest.approx(SIGMA * np.sqrt(2 / np.pi), rel=0.15)


def test_cross_track_scales_with_the_noise(survey):
    reach, plan, _, _, _ = survey
    for sigma in (0.3, 2.0):
        run = simulate_run(plan, reach, gps_sigma=sigma, speed=SPEED, seed=5)
        rep = report.compare_to_plan(plan, run.gps_time, noisy_xy(run))
        err = np.abs(rep.cross_track[rep.pass_of_point != report.NO_PASS])
        assert err.mean() == pytest.approx(sigma * np.sqrt(2 / np.pi), rel=0.15)


def test_a_skipped_stretch_is_a_gap(survey):
    reach, plan, run, _, _ = survey
    leg = leg_of_fix(plan, run)
    third_pass = [i for i, l in enumerate(plan.legs) if l.pass_id == 2][0]
    s, _ = reach.to_sn(run.gps_true_xy)
    skipped = (leg == third_pass) & (s > 200) & (s < 300)
    keep = ~skipped
    rep = report.compare_to_plan(plan, run.gps_time[keep], noisy_xy(run)[keep], reach.water)
    by_id = {p.pass_id: p for p in rep.passes}
    assert by_id[2].visits == 2
    assert by_id[2].completion == pytest.approx(1 - 100 / by_id[2].planned_length_m, abs=0.02)
    assert by_id[2].coverage < 0.9 and by_id[1].coverage > 0.999
    assert len(rep.gaps) == 1
    gap = rep.gaps[0]
    # 100 m of a 15 m swath (1500 m2), less the round ends of the flown swath either side (2 x 88 m2)
    # and what the jitter of the neighbouring passes' tracks reaches into it (up to ~2 sigma a side)
    assert 1500 - 2 * 88 - 2 * 100 * 2 * SIGMA < gap.area < 1500 - 2 * 88
    gs, gn = reach.to_sn(np.array(gap.centroid.coords))
    assert 240 < gs[0] < 260 and abs(gn[0] - 7.5) < 1.5  # pass 2 runs at n = +7.5
    assert rep.coverage == pytest.approx(1 - gap.area / rep.target.area, abs=1e-3)


def test_outputs_geojson_png_and_cli(survey, capsys):
    reach, plan, run, tlog, folder = survey
    plan_path, water_path = folder / "plan.geojson", folder / "water.geojson"
    with atomic_write(str(plan_path)) as fh:
        json.dump(plan_to_geojson(plan), fh)
    water_ll = shapely.transform(reach.water, lambda xy: plan.to_lonlat(xy))
    water_path.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": shapely.geometry.mapping(water_ll)}]}))
    out, png = folder / "report.geojson", folder / "report.png"
    code = main(["report", tlog, "--plan", str(plan_path), "-o", str(out), "--png", str(png),
                 "--water", str(water_path), "-q"])
    assert code == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["passes_flown"] == 4 and summary["coverage"] > 0.999
    assert summary["cross_track_mean_abs_m"] == pytest.approx(SIGMA * np.sqrt(2 / np.pi), rel=0.15)
    doc = json.loads(out.read_text())
    assert doc["rivercover"]["format"] == "rivercover-report"
    kinds = [f["properties"]["kind"] for f in doc["features"]]
    assert kinds.count("flown_pass") == 4 and kinds.count("track") == 1
    lon, lat = doc["features"][0]["geometry"]["coordinates"][0][0]
    assert -81.1 < lon < -80.9 and 33.7 < lat < 33.9
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000


def test_a_track_elsewhere_is_refused(survey, tmp_path, capsys):
    _, plan, run, _, folder = survey
    far = noisy_xy(run) + [2000.0, 0.0]
    with pytest.raises(RiverCoverError, match="no part of the track"):
        report.compare_to_plan(plan, run.gps_time, far)
    with pytest.raises(RiverCoverError, match="fewer than two"):
        report.compare_to_plan(plan, run.gps_time[:1], far[:1])
    # the CLI: a log without positions, exit 2 and nothing written
    nopos = str(tmp_path / "nopos.tlog")
    write_short_tlog(nopos, positions=False)
    plan_path = tmp_path / "plan.geojson"
    plan_path.write_text(json.dumps(plan_to_geojson(plan)))
    out = tmp_path / "r.geojson"
    assert main(["report", nopos, "--plan", str(plan_path), "-o", str(out), "--png", str(tmp_path / "r.png")]) == 2
    assert "no position messages" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["nopos.tlog", "plan.geojson"]


@pytest.fixture(scope="module")
def m_cover_run():
    """An M-cover plan of a synthetic meander (crossings of different rounds lie almost on top of each
    other at every inflection) and a noisy 1 Hz track that drives it."""
    from rivercover_core.model.channel import build_channel
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.synth import SynthParams, make_synth

    synth = make_synth(SynthParams(seed=1, length=3000.0, width=100.0))
    channel = build_channel(synth.river, synth.upstream, synth.downstream)
    plan = make_plan(channel, "mcover", 28.0, start_lonlat=synth.downstream)
    return plan, *drive(plan.path, seed=0)


def drive(path, seed, t0=0.0):
    along = np.r_[0.0, np.cumsum(np.hypot(*np.diff(path, axis=0).T))]
    s = np.arange(0.0, along[-1], SPEED)
    xy = np.column_stack([np.interp(s, along, path[:, 0]), np.interp(s, along, path[:, 1])])
    return t0 + s / SPEED, xy + np.random.default_rng(seed).normal(0.0, SIGMA, xy.shape)


def test_every_pass_of_an_m_cover_plan_is_one_visit_crossings_included(m_cover_run):
    plan, time, xy = m_cover_run
    crossings = [leg for leg in plan.passes if leg.bend == "crossing"]
    assert len(crossings) >= 20
    rep = report.compare_to_plan(plan, time, xy)
    assert [p.visits for p in rep.passes] == [1] * len(plan.passes)
    # a crossing's ends are the corners where the heading turns: a few of its ~28 m go to its neighbours
    completion = {p.pass_id: p.completion for p in rep.passes}
    # (smoothed lanes, coverage/lines.py, meet the crossings at a gentler corner: the worst one is 0.786 here)
    assert min(completion[leg.pass_id] for leg in crossings) > 0.75
    assert min(completion[leg.pass_id] for leg in plan.passes if leg.bend != "crossing") > 0.95


def test_a_pass_flown_again_after_the_survey_is_its_second_visit(m_cover_run):
    plan, time, xy = m_cover_run
    again = max(plan.passes[:10], key=lambda leg: leg.length)  # an early long pass, flown once more at the end
    t2, xy2 = drive(np.asarray(again.coords), seed=1, t0=time[-1] + 60.0)
    rep = report.compare_to_plan(plan, np.r_[time, t2], np.vstack([xy, xy2]))
    visits = {p.pass_id: p.visits for p in rep.passes}
    assert visits.pop(again.pass_id) == 2
    assert set(visits.values()) == {1}


def test_the_plans_own_way_back_over_a_pass_is_not_a_second_visit():
    """L-cover leaves an odd cluster at its upstream end and comes back down its middle as a transit,
    right over the middle pass: the track there belongs to the transit. (90 m wide: five lanes; 100 m
    takes six since the spacing is a maximum.)"""
    from rivercover_core.model.channel import build_channel
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.synth import SynthParams, make_synth

    synth = make_synth(SynthParams(seed=2, length=2000.0, width=90.0, width_variation=0.0))
    channel = build_channel(synth.river, synth.upstream, synth.downstream)
    plan = make_plan(channel, "lcover", 20.0, start_lonlat=synth.downstream)
    assert [c.k for c in plan.details.clusters] == [5]
    way_back = max((leg for leg in plan.legs if leg.kind == "transit"), key=lambda leg: leg.length)
    middle = plan.passes[2]
    on_it = shapely.intersection(way_back.line, middle.line.buffer(2.0)).length / way_back.length
    assert on_it > 0.9  # the same line, driven again
    rep = report.compare_to_plan(plan, *drive(plan.path, seed=3))
    assert [p.visits for p in rep.passes] == [1] * 5
    assert min(p.completion for p in rep.passes) > 0.98
