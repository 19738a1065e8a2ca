"""Simulator: closed forms (along, against and across a uniform current; a current varying along the
track), infeasible legs, the plan summary on the Congaree, and the `simulate` command.
"""
from __future__ import annotations

import json

import numpy as np
import pytest

from rivercover_core import cli
from rivercover_core.model.currents import CurrentModel, GeometricCurrent, UniformCurrent
from rivercover_core.model.plan import DOWN, SURVEY, TRANSIT, UP, Leg, Plan, plan_to_geojson
from rivercover_core.objectives.simulate import (Ragged, dedupe, driven_legs, ground_speed, heading_changes, simulate,
                                                 travel, travel_both_ways)
from rivercover_core.objectives.summary import summary
from rivercover_core.model.vehicle import Vehicle
from rivercover_core.options import MIN_TURN_RADIUS
from channels import EPSG, X0, Y0, straight_channel, write_uv_raster
from conftest import shared_file

def plan_of(legs, start, spacing=20.0, method="test") -> Plan:
    return Plan(method=method, legs=tuple(legs), epsg=EPSG, spacing=spacing, start=tuple(map(float, start)))


# ---------------------------------------------------------------- closed forms


def test_ground_speed_along_against_and_across():
    V, u = 1.5, 0.5
    t = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.6, 0.8]])
    c = np.tile([u, 0.0], (4, 1))
    g, ok = ground_speed(c, t, V)
    cross = u * 0.8
    assert ok.all()
    np.testing.assert_allclose(g, [V + u, V - u, np.sqrt(V**2 - u**2), 0.6 * u + np.sqrt(V**2 - cross**2)], rtol=1e-12)


def test_ground_speed_marks_currents_that_beat_the_vehicle():
    t = np.array([[-1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]])
    c = np.array([[1.6, 0.0], [1.6, 0.0], [1.5, 0.0]])  # against, across, exactly equal against
    _, ok = ground_speed(c, t, 1.5)
    assert not ok.any()


def up_and_down_plan(length=1000.0, offset=20.0):
    """Up the centreline of a +x channel, across `offset` to the left, back down."""
    up = Leg(kind=SURVEY, coords=np.array([[X0 + length, Y0], [X0, Y0]]), pass_id=0, direction=UP)
    across = Leg(kind=TRANSIT, coords=np.array([[X0, Y0], [X0, Y0 + offset]]))
    down = Leg(kind=SURVEY, coords=np.array([[X0, Y0 + offset], [X0 + length, Y0 + offset]]), pass_id=1, direction=DOWN)
    return plan_of([up, across, down], start=(X0 + length, Y0))


def test_uniform_current_up_and_down_a_straight_channel_matches_the_closed_form():
    V, u, L, w = 1.5, 0.5, 1000.0, 20.0
    vehicle = Vehicle(speed=V, turn_rate=10.0, free_turn=15.0)
    sim = simulate(up_and_down_plan(L, w), UniformCurrent(u, 0.0), vehicle)
    expected = L / (V - u) + L / (V + u) + w / np.sqrt(V**2 - u**2)
    assert sim.travel_time == pytest.approx(expected, rel=1e-9)
    # two right-angle turns at the top: (90 - 15) / 10 s each
    assert sim.turn_time == pytest.approx(2 * 7.5, rel=1e-9)
    assert [round(leg.travel_s, 6) for leg in sim.legs] == [round(L / (V - u), 6), round(w / np.sqrt(V**2 - u**2), 6),
                                                             round(L / (V + u), 6)]


def test_mean_current_along_the_track_upstream_and_downstream_is_the_uniform_current():
    u = 0.5
    plan = up_and_down_plan(1000.0, 20.0)
    out = summary(plan, straight_channel(length=1000.0, width=100.0), UniformCurrent(u, 0.0), Vehicle(speed=1.5),
                  legs=True)
    assert out["current_against_upstream_m_s"] == pytest.approx(u, abs=1e-9)
    assert out["current_with_downstream_m_s"] == pytest.approx(u, abs=1e-9)
    assert [leg["along_current_m_s"] for leg in out["legs"]] == [-u, 0.0, u]  # the crossing: all cross-current


def test_geometric_model_of_a_flat_straight_channel_is_the_uniform_closed_form():
    V, u, L = 1.5, 0.4, 1000.0
    ch = straight_channel(length=L, width=100.0)
    flat = GeometricCurrent(ch, mean_speed=u, bank_depth=1.0)  # a flat bed: no lateral profile, no bends
    sim = simulate(up_and_down_plan(L, 20.0), flat, Vehicle(speed=V))
    expected = L / (V - u) + L / (V + u) + 20.0 / np.sqrt(V**2 - u**2)
    assert sim.travel_time == pytest.approx(expected, rel=0.005)


def test_pure_cross_current_gives_the_crab_angle_speed():
    V, u, W = 2.0, 0.8, 150.0
    leg = Leg(kind=TRANSIT, coords=np.array([[X0, Y0], [X0, Y0 + W]]))
    sim = simulate(plan_of([leg], (X0, Y0)), UniformCurrent(u, 0.0), Vehicle(speed=V))
    assert sim.total_time == pytest.approx(W / np.sqrt(V**2 - u**2), rel=1e-12)


class LinearAlongX(CurrentModel):
    """u(x) = u0 + (u1 - u0) (x - X0) / L along +x."""

    def __init__(self, u0, u1, length):
        self.u0, self.u1, self.length = u0, u1, length

    def velocity(self, xy):
        p = np.asarray(xy, float).reshape(-1, 2)
        u = self.u0 + (self.u1 - self.u0) * (p[:, 0] - X0) / self.length
        return np.column_stack([u, np.zeros(len(p))])

    def describe(self):
        return {"model": "linear"}


@pytest.mark.parametrize("step, rel", [(10.0, 2e-4), (1.0, 2e-6)])
def test_sub_segments_integrate_a_current_that_varies_along_the_track(step, rel):
    V, u0, u1, L = 1.5, 0.1, 0.9, 2000.0
    leg = Leg(kind=SURVEY, coords=np.array([[X0, Y0], [X0 + L, Y0]]), pass_id=0, direction=DOWN)
    sim = simulate(plan_of([leg], (X0, Y0)), LinearAlongX(u0, u1, L), Vehicle(speed=V), step=step)
    exact = L / (u1 - u0) * np.log((V + u1) / (V + u0))  # int dx / (V + u(x))
    assert sim.total_time == pytest.approx(exact, rel=rel)


def test_heading_changes_and_turn_time():
    v = Vehicle(speed=1.5, turn_rate=20.0, free_turn=10.0)
    square = Ragged.of([np.array([[0, 0], [10, 0], [10, 10], [0, 10.0]])])
    turn, _ = heading_changes(square)
    np.testing.assert_allclose(turn, [np.pi / 2, np.pi / 2])
    assert v.turn_time(np.pi) == pytest.approx(170 / 20)
    assert v.turn_time(np.radians(5)) == 0.0
    capped = Vehicle(speed=1.0, turn_rate=90.0, min_turn_radius=10.0)  # 0.1 rad/s
    assert capped.rate == pytest.approx(0.1)


def test_ragged_drops_duplicates_but_keeps_ends():
    lines = Ragged.of([np.array([[0, 0], [0, 0], [5, 0], [5, 1e-9]]), np.array([[1, 1], [2, 2.0]])])
    assert lines.count == 2
    np.testing.assert_array_equal(lines.points[: lines.start[1]], [[0, 0], [5, 1e-9]])
    np.testing.assert_array_equal(dedupe(np.array([[0, 0], [3, 0], [3, 1e-8]])), [[0, 0], [3, 1e-8]])


def test_travel_is_per_polyline_in_one_call():
    lines = Ragged.of([np.array([[0, 0], [100, 0.0]]), np.array([[0, 0], [0, 50.0]]), np.array([[3, 3.0]])])
    out = travel(lines, UniformCurrent(0.5, 0.0), 1.5)
    np.testing.assert_allclose(out.time, [100 / 2.0, 50 / np.sqrt(1.5**2 - 0.25), 0.0])
    np.testing.assert_allclose(out.length, [100, 50, 0])


# ---------------------------------------------------------------- infeasible legs, gaps


def test_a_current_faster_than_the_vehicle_makes_the_leg_infeasible_and_is_named():
    ch = straight_channel()
    plan = up_and_down_plan(800.0)
    sim = simulate(plan, UniformCurrent(1.6, 0.0), Vehicle(speed=1.5))
    assert [leg.seq for leg in sim.infeasible] == [0, 1]  # up against it; across it (1.6 > 1.5)
    assert sim.legs[0].blocked_m == pytest.approx(800.0)
    assert sim.legs[2].feasible and np.isfinite(sim.legs[2].travel_s)
    assert not np.isfinite(sim.total_time)
    out = summary(plan, ch, UniformCurrent(1.6, 0.0), Vehicle(speed=1.5))
    assert out["feasible"] is False and out["time_s"] is None and out["time"] == "infeasible"
    assert "survey pass 0" in out["warnings"][0] and "upstream" in out["warnings"][0]
    assert "1.60 m/s against 1.50 m/s" in out["warnings"][0]


def test_gaps_between_legs_are_driven_straight():
    a = Leg(kind=SURVEY, coords=np.array([[X0, Y0], [X0 + 100, Y0]]), pass_id=0)
    b = Leg(kind=SURVEY, coords=np.array([[X0 + 100, Y0 + 30], [X0 + 200, Y0 + 30]]), pass_id=1)
    plan = plan_of([a, b], (X0, Y0))
    polylines, gaps = driven_legs(plan)
    assert gaps == pytest.approx(30.0)
    sim = simulate(plan, UniformCurrent(), Vehicle(speed=2.0, turn_rate=10, free_turn=0))
    assert sim.travel_time == pytest.approx((100 + 30 + 100) / 2.0)
    assert sim.turn_time == pytest.approx(2 * 9.0)  # two right angles at 10 deg/s


def test_summary_counts_metres_on_land():
    ch = straight_channel(length=1000.0, width=100.0)
    on_water = Leg(kind=SURVEY, coords=np.array([[X0 + 1000, Y0], [X0 + 100, Y0]]), pass_id=0, direction=UP)
    ashore = Leg(kind=TRANSIT, coords=np.array([[X0 + 100, Y0], [X0 + 100, Y0 + 130]]))  # 80 m past the bank
    out = summary(plan_of([on_water, ashore], (X0 + 1000, Y0)), ch, UniformCurrent(), Vehicle())
    assert out["on_land_m"] == pytest.approx(80.0 - 0.5, abs=0.6)  # the water is grown by 0.5 m
    assert 0.0 < out["coverage"] < 1.0


# ---------------------------------------------------------------- a real reach and the command


def test_summary_of_the_congaree_l_cover(mask_reach):
    from rivercover_core.coverage.planners import make_plan

    ch, case = mask_reach
    plan = make_plan(ch, "lcover", case["spacing_m"], start_lonlat=case["start"])
    current, vehicle = GeometricCurrent(ch), Vehicle(speed=1.5)
    out = summary(plan, ch, current, vehicle, legs=True)
    sim = simulate(plan, current, vehicle)
    assert out["time_s"] == pytest.approx(sim.total_time, abs=0.1)
    assert out["feasible"] and out["on_land_m"] == 0.0 and out["coverage"] >= 0.97
    # upstream passes are slower than downstream ones, each on average
    up = [r for r, leg in zip(sim.legs, plan.legs) if leg.direction == UP]
    down = [r for r, leg in zip(sim.legs, plan.legs) if leg.direction == DOWN]
    speed_up = sum(r.length_m for r in up) / sum(r.travel_s for r in up)
    speed_down = sum(r.length_m for r in down) / sum(r.travel_s for r in down)
    assert 0.8 < speed_up < 1.1 < 1.8 < speed_down < 2.2  # V -+ about 0.5 m/s
    assert len(out["legs"]) == len(plan.legs)


def test_simulate_command(mask_reach, tmp_path, monkeypatch, capsys):
    from rivercover_core.coverage.planners import make_plan

    ch, case = mask_reach
    plan = make_plan(ch, "lcover", case["spacing_m"], start_lonlat=case["start"])
    path = tmp_path / "plan.geojson"
    path.write_text(json.dumps(plan_to_geojson(plan)))
    if "rivercover_core.cli.simulate" not in cli.COMMAND_MODULES:
        monkeypatch.setattr(cli, "COMMAND_MODULES", cli.COMMAND_MODULES + ["rivercover_core.cli.simulate"])
    ends = ["--upstream", "%.6f,%.6f" % tuple(case["upstream"]), "--downstream", "%.6f,%.6f" % tuple(case["downstream"])]
    water = shared_file(case["file"])
    assert cli.main(["simulate", str(path), "--water", water, *ends, "--legs", "--vehicle-speed", "2.0"]) == 0
    out = json.loads(capsys.readouterr().out)
    # the command line's boat turns no tighter than --min-turn-radius (default 15 m), as plan smooths to
    expected = summary(plan, ch, GeometricCurrent(ch), Vehicle(speed=2.0, min_turn_radius=MIN_TURN_RADIUS))
    assert out["time_s"] == pytest.approx(expected["time_s"], rel=1e-3)  # the plan went through WGS84 and back
    assert out["vehicle"]["speed"] == 2.0 and out["current"]["model"] == "geometric"
    assert len(out["legs"]) == len(plan.legs)
    # a current raster far from the river: one line, exit 2
    far = tmp_path / "far.tif"
    write_uv_raster(far, west=10.0, north=10.5, east=10.5, south=10.0, u=0.3, v=0.0)
    assert cli.main(["simulate", str(path), "--water", water, *ends, "--current-raster", str(far)]) == 2
    assert "does not overlap the reach" in capsys.readouterr().err
    assert cli.main(["simulate", str(tmp_path / "none.geojson"), "--water", water, *ends]) == 2
    assert "plan file not found" in capsys.readouterr().err


def test_one_current_look_up_times_a_polyline_both_ways():
    """travel_both_ways: the reverse's time is travel() of the reversed polyline (optimal's down pass-throughs
    are its up ones reversed, their time taken from the up ones' look-ups)."""
    from channels import sine_channel

    ch = sine_channel()
    current = GeometricCurrent(ch, mean_speed=0.6)
    rng = np.random.default_rng(5)
    lines = [ch.to_xy(np.sort(rng.uniform(0, ch.length, 12)), rng.uniform(-0.4, 0.4, 12) * 40.0) for _ in range(30)]
    lines.append(ch.to_xy(np.array([10.0, 400.0]), np.array([0.0, 5.0])))
    forward, backward = travel_both_ways(Ragged.of(lines), current, 1.5)
    assert forward == pytest.approx(travel(Ragged.of(lines), current, 1.5).time, rel=1e-12)
    assert backward == pytest.approx(travel(Ragged.of([c[::-1] for c in lines]), current, 1.5).time, rel=1e-9)
    assert (backward > 1.2 * forward).mean() > 0.9  # upstream against the current, most of them
    slow = travel_both_ways(Ragged.of(lines), current, 0.5)  # where the current beats a slow boat, either way
    assert np.isinf(slow[1]).all() and np.isfinite(slow[0]).sum() >= 5
    assert np.array_equal(np.isinf(slow[0]), np.isinf(travel(Ragged.of(lines), current, 0.5).time))
