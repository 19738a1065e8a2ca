"""Tidal rivers (issue #28): the stream carried up the reach, the simulator in time, the start choice.

The oracles: a closed form (a straight channel under a sinusoidal stream, where the time of a run and the
best start are known), and a judge written here, independent of model/tide.py and objectives/timed.py: it
reads the CSV itself, carries the stream up the reach itself and walks the boat along the mission's
waypoints in 5 m steps, sequentially, with the stream taken at the middle of each step (a midpoint rule,
where the module takes it at the start of each sub-segment and solves for all at once).
"""
from __future__ import annotations

import csv
import json
import math
from datetime import datetime
from types import SimpleNamespace

import numpy as np
import pytest
from scipy.optimize import brentq

from rivercover_core import cli
from rivercover_core.coverage.plan import SURVEY, UP, Leg, Plan, plan_to_geojson
from rivercover_core.errors import RiverCoverError
from rivercover_core.model.currents import GeometricCurrent, UniformCurrent, lateral_profile
from rivercover_core.model.vehicle import Vehicle
from rivercover_core.objectives.simulate import simulate, summary
from channels import EPSG, straight_channel
from conftest import NEEDS_RIVERS, cases, channel_of, plan_of, shared_file

WINDOW = "2027-03-01T00:00Z/2027-03-01T12:25Z"
CELERITY, DECAY, RIVER_SPEED = 8.0, 0.2, 0.3


def epoch(text: str) -> float:
    return datetime.fromisoformat(text.replace("Z", "+00:00")).timestamp()


# ---------------------------------------------------------------- the judge (independent of the module)


def judge_series(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return np.array([epoch(r["time"]) for r in rows]), np.array([float(r["speed_m_s"]) for r in rows])


def judge_time(waypoints, start, channel, series, vehicle, river_speed=RIVER_SPEED, celerity=CELERITY, decay=DECAY,
               step=5.0, wait=10.0) -> float:
    """Seconds to drive the waypoints from `start` through the tidal field built here; a boat the current
    beats, or leaves less than a quarter of its speed over the ground, waits `wait` seconds at a time."""
    times, speeds = series
    p = np.asarray(waypoints, float)
    p = p[np.r_[True, np.hypot(*np.diff(p, axis=0).T) > 1e-6]]
    seg = np.diff(p, axis=0)
    seg_len = np.hypot(*seg.T)
    pieces = np.maximum(1, np.ceil(seg_len / step)).astype(int)
    owner = np.repeat(np.arange(len(seg)), pieces)
    frac = (np.arange(len(owner)) - np.repeat(np.cumsum(pieces) - pieces, pieces) + 0.5) / pieces[owner]
    mid = p[:-1][owner] + seg[owner] * frac[:, None]
    tangent = (seg / seg_len[:, None])[owner]
    length = (seg_len / pieces)[owner]
    s, _ = channel.to_sn(mid)
    d = np.clip(channel.s[-1] - s, 0.0, channel.length)
    lag, gain = d / celerity, 1.0 - decay * d / channel.length
    river = GeometricCurrent(channel, mean_speed=river_speed).velocity(mid)
    flood = -GeometricCurrent(channel, mean_speed=1.0, gamma=0.0, omega=0.0).velocity(mid)  # + flood: upstream
    heading = np.arctan2(seg[:, 1], seg[:, 0])
    turn = vehicle.turn_time(np.angle(np.exp(1j * np.diff(heading))))
    first_of_segment = np.r_[True, owner[1:] != owner[:-1]]
    V = vehicle.speed

    def ground(i, when):
        c = river[i] + flood[i] * gain[i] * np.interp(when - lag[i], times, speeds)
        along = c @ tangent[i]
        cross = c[0] * tangent[i, 1] - c[1] * tangent[i, 0]
        room = V * V - cross * cross
        return along + math.sqrt(room) if room >= 0 else -1.0

    t = start
    for i in range(len(owner)):
        if first_of_segment[i] and owner[i] > 0:
            t += turn[owner[i] - 1]
        while True:  # a boat making less than a quarter of its speed over the ground waits
            g0 = ground(i, t)
            if g0 >= 0.25 * V:
                g = ground(i, t + 0.5 * length[i] / g0)
                if g > 0:
                    break
            t += wait
        t += length[i] / g
    return t - start


def mission_waypoints(plan):
    from rivercover_core.mission import route_from_plan

    return np.vstack([np.asarray(plan.start, float)[None], route_from_plan(plan, plan.design.max_deviation).xy])


def tidal(channel, path=None, river_speed=RIVER_SPEED, **values):
    from rivercover_core.model.tide import tidal_current

    args = SimpleNamespace(tide=path or shared_file("tide_synthetic.csv"), tide_constituents=None,
                           tide_celerity=CELERITY, tide_decay=DECAY, start_time=None, start_window=None, depth=None)
    for k, v in values.items():
        setattr(args, k, v)
    return tidal_current(channel, GeometricCurrent(channel, mean_speed=river_speed), args)


# ---------------------------------------------------------------- a closed form


def up_the_centreline(channel) -> Plan:
    coords = channel.to_xy(np.array([channel.length, 0.0]), np.zeros(2))
    leg = Leg(kind=SURVEY, coords=coords, pass_id=1, direction=UP)
    return Plan(method="test", legs=(leg,), epsg=EPSG, spacing=20.0, start=tuple(coords[0]))


def test_a_run_up_a_straight_channel_under_a_sinusoidal_stream_and_its_best_start():
    """dx/dt = V + k A cos(w t) up the centreline (k = the lateral profile at the centre: the tide is shaped like
    the river's current), so D = V T + (k A / w)(sin w(t0 + T) - sin w t0); the best start centres the run on
    the flood's peak (t0 = -T/2 with D = V T + (2 k A / w) sin(w T / 2)) and the worst on the ebb's."""
    from rivercover_core.model.tide import Constituent, TidalCurrent, TideHarmonics
    from rivercover_core.objectives.timed import Route, choose_start, timed_simulate

    ch = straight_channel(length=3000.0, width=100.0)
    period, amp, V = 12 * 3600.0, 0.5, 1.5
    w, k, D = 2 * math.pi / period, float(lateral_profile(0.0)), 3000.0
    stream = TideHarmonics(epoch=0.0, constituents=(Constituent("T", period / 3600.0, amp, 0.0),))
    current = TidalCurrent(channel=ch, river=UniformCurrent(), stream=stream, celerity=1e12, decay=0.0)
    vehicle = Vehicle(speed=V, min_turn_radius=0.0)
    plan = up_the_centreline(ch)
    for t0 in (0.0, 5000.0, 20000.0, 31000.0):
        exact = brentq(lambda T: V * T + k * amp / w * (math.sin(w * (t0 + T)) - math.sin(w * t0)) - D, 1.0, 1e5)
        assert timed_simulate(plan, current, vehicle, start=t0).total_time == pytest.approx(exact, rel=2e-4)
    best_T = brentq(lambda T: V * T + 2 * k * amp / w * math.sin(w * T / 2) - D, 1.0, 1e5)
    worst_T = brentq(lambda T: V * T - 2 * k * amp / w * math.sin(w * T / 2) - D, 1.0, 1e5)
    choice = choose_start(Route.of(plan, current, vehicle), 0.0, period)
    assert abs(choice.best - (period - best_T / 2)) <= 30.0
    assert choice.best_time == pytest.approx(best_T, rel=2e-4)
    assert abs(choice.worst - (period / 2 - worst_T / 2)) <= 600.0
    assert choice.worst_time == pytest.approx(worst_T, rel=1e-3)
    assert choice.saving_s == pytest.approx(worst_T - best_T, rel=2e-3)  # 1,845 s against 1,238 s


def test_harmonic_constituents_are_the_synthetic_series():
    """The README's synthetic stream is M2 0.8 m/s plus S2 0.25 m/s in phase at 2027-03-01T00:00Z."""
    from rivercover_core.model.tide import TideHarmonics, parse_constituents, read_tide

    series = read_tide(shared_file("tide_synthetic.csv"))
    harmonics = TideHarmonics(*parse_constituents("2027-03-01T00:00Z;M2:0.8:0;S2:0.25:0"))
    assert np.max(np.abs(harmonics.speed_at(series.time) - series.speed)) < 1e-3  # the CSV's 4 decimals
    assert len(series.time) == 577 and series.level is None


# ---------------------------------------------------------------- zero tide: today's times bit for bit


@NEEDS_RIVERS
@pytest.mark.parametrize("method", ["optimal", "lcover"])
def test_a_zero_tide_gives_todays_times_bit_for_bit(method, tmp_path):
    from rivercover_core.objectives.timed import Route, timed_simulate

    ch = channel_of("congaree_long")
    zero = tmp_path / "zero.csv"
    zero.write_text("time,speed_m_s\n2027-03-01T00:00Z,0\n2027-03-02T00:00Z,0.0\n")
    plan, vehicle = plan_of("congaree_long", method), Vehicle(speed=1.5)
    river = GeometricCurrent(ch, mean_speed=RIVER_SPEED)
    current = tidal(ch, str(zero))
    steady = simulate(plan, river, vehicle)
    timed = timed_simulate(plan, current, vehicle, start=epoch("2027-03-01T03:00Z")).simulation
    assert timed == steady  # every leg's every number
    assert Route.of(plan, current, vehicle).totals([epoch("2027-03-01T01:00Z")])[0] == pytest.approx(
        steady.total_time, rel=1e-12)
    facts = summary(plan, ch, current, vehicle)
    assert facts["time_s"] == summary(plan, ch, river, vehicle)["time_s"] == round(steady.total_time, 1)
    assert facts["start_time"] == "2027-03-01T00:09:00Z"  # the tide has reached the upstream end (4.1 km at 8 m/s)


# ---------------------------------------------------------------- the Congaree with the synthetic tide


@NEEDS_RIVERS
def test_the_timed_simulator_agrees_with_the_judge_on_the_congaree():
    """The summary's time_s is within 2% of the judge's along the mission's waypoints at the best start the
    summary reports, and at the hourly starts over a tidal cycle (most of which wait for the stream to turn:
    0-5 h of waiting). A wait is a threshold: where the boat is a few cm/s from a quarter of its speed, one
    model waits for the next tide and the other does not; at most one start in 13 may be such a case (the
    optimal plan at 03:00Z today: 7.7 h against the judge's 10.7 h); the others agree within 0.2%."""
    from rivercover_core.objectives.timed import timed_simulate

    ch = channel_of("congaree_long")
    series = judge_series(shared_file("tide_synthetic.csv"))
    vehicle = Vehicle(speed=1.5)
    for method in ("optimal", "lcover"):
        plan = plan_of("congaree_long", method)
        waypoints = mission_waypoints(plan)
        facts = summary(plan, ch, tidal(ch, start_window=WINDOW), vehicle)
        start = epoch(facts["start_time"])
        assert facts["time_s"] == pytest.approx(judge_time(waypoints, start, ch, series, vehicle), rel=0.02)
        ratios = []
        for hour in range(13):
            start = epoch("2027-03-01T00:00Z") + 3600.0 * hour
            ours = timed_simulate(plan, tidal(ch), vehicle, start=start).total_time
            ratios.append(ours / judge_time(waypoints, start, ch, series, vehicle))
        ratios = np.array(ratios)
        assert np.sum(np.abs(ratios - 1.0) > 0.02) <= 1, (method, ratios)
        assert np.median(np.abs(ratios - 1.0)) < 0.002, (method, ratios)


MEASURED_H = {  # best and worst start in the window, hours, the tide-blind plans of today
    "optimal": (4.953, 10.679), "lcover": (4.879, 10.282), "mcover": (4.672, 11.276)}


@NEEDS_RIVERS
@pytest.mark.parametrize("method", sorted(MEASURED_H))
def test_the_congaree_under_the_synthetic_tide_best_and_worst_start(method):
    """The start choice on today's tide-blind plans (planned at the 0.3 m/s river current): the best start
    (10:07Z-11:49Z, late on the ebb, one that stays good when the boat leaves 5 min late) saves 5.4-6.6 h against the worst, which meets the ebb's peak (1.05 m/s
    at the downstream end, up to 1.9 x that mid-channel in the narrows) on its upstream lanes and waits there
    for the stream to turn. Steady (no tide): optimal 4.395 h, L-cover 4.589 h, M-cover 4.662 h."""
    from rivercover_core.model.tide import parse_window
    from rivercover_core.objectives.timed import Route, choose_start

    ch, case = channel_of("congaree_long"), cases()["congaree_long"]
    from rivercover_core.coverage.planners import make_plan

    river = GeometricCurrent(ch, mean_speed=RIVER_SPEED)
    vehicle = Vehicle(speed=1.5)
    plan = make_plan(ch, method, case["spacing_m"], start_lonlat=case["start"], current=river, vehicle=vehicle)
    choice = choose_start(Route.of(plan, tidal(ch), vehicle), *parse_window(WINDOW))
    best, worst = MEASURED_H[method]
    assert choice.best_time / 3600 == pytest.approx(best, abs=0.005)
    assert choice.worst_time / 3600 == pytest.approx(worst, abs=0.005)
    assert np.isfinite(choice.times).all()


# ---------------------------------------------------------------- bad input: one line, exit 2


@NEEDS_RIVERS
def test_bad_tide_input_is_one_line_and_exit_2(tmp_path, capsys):
    case = cases()["congaree_long"]
    plan = plan_of("congaree_long", "lcover")
    path = tmp_path / "plan.geojson"
    path.write_text(json.dumps(plan_to_geojson(plan)))
    base = ["simulate", str(path), "--water", shared_file(case["file"]),
            "--upstream", "%.6f,%.6f" % tuple(case["upstream"]), "--downstream", "%.6f,%.6f" % tuple(case["downstream"]),
            "--current-speed", "0.3", "--tide-celerity", "8", "--tide-decay", "0.2"]
    tide = shared_file("tide_synthetic.csv")
    backwards = tmp_path / "backwards.csv"
    backwards.write_text("time,speed_m_s\n2027-03-01T00:00Z,0.1\n2027-03-01T01:00Z,0.2\n2027-03-01T00:30Z,0.3\n")
    short = tmp_path / "short.csv"
    short.write_text("time,speed_m_s\n2027-03-01T00:00Z,0.1\n2027-03-01T02:00Z,0.2\n")
    for extra, words in [
        (["--tide", str(backwards)], "the times do not increase at line 4"),
        (["--tide", str(short), "--start-time", "2027-03-01T00:30Z"], "takes about"),
        (["--tide", tide, "--start-time", "2027-03-09T00:00Z"], "is outside the tide series"),
        (["--tide", tide, "--start-window", "2027-03-01T06:00Z/2027-03-01T05:00Z"], "ends (2027-03-01T05:00:00Z) before"),
        (["--tide", tide, "--start-time", "noon"], "is not an ISO 8601 time"),
        (["--start-time", "2027-03-01T06:00Z"], "give --tide too"),
    ]:
        assert cli.main(base + extra) == 2, extra
        err = capsys.readouterr().err.strip()
        assert words in err and len(err.splitlines()) == 1, err
    cli.main(base + ["--tide", str(short), "--start-time", "2027-03-01T00:30Z"])
    assert "until 2027-03-01T05:" in capsys.readouterr().err  # how long the survey needs: about 4.6 h


# ---------------------------------------------------------------- a first tide-aware planner


@NEEDS_RIVERS
def test_the_tide_aware_plan_beats_the_tide_blind_optimal_at_its_best_start_by_the_judge():
    """Issue #28's must-show: the tide-aware plan, from the start it chooses in the window, takes at most 0.90 x
    the tide-blind optimal plan at that plan's own best start, both timed by the judge (measured: 4.37 h from
    11:49Z against 4.95 h from 10:07Z, 0.88; the winner was planned under the tide averaged over 11:00Z-16:00Z)."""
    from rivercover_core.coverage.planners.tidal import plan_tidal
    from rivercover_core.model.tide import parse_window

    ch, case = channel_of("congaree_long"), cases()["congaree_long"]
    vehicle = Vehicle(speed=1.5)
    series = judge_series(shared_file("tide_synthetic.csv"))
    result = plan_tidal(ch, case["spacing_m"], tidal(ch), vehicle, parse_window(WINDOW), start_lonlat=case["start"])
    aware = judge_time(mission_waypoints(result.plan), result.choice.best, ch, series, vehicle)
    blind = judge_time(mission_waypoints(result.blind.plan), result.blind.choice.best, ch, series, vehicle)
    assert aware <= 0.90 * blind, (aware / 3600, blind / 3600)
    assert result.ratio <= 0.90 and aware == pytest.approx(result.choice.best_time, rel=0.02)
    assert result.blind.plan.method == result.plan.method == "optimal"
