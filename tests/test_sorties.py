"""Sorties: a tour cut into trips within the endurance, from landing points and back to them."""
from __future__ import annotations

import itertools
import json
import os

import numpy as np
import pytest
import shapely

from conftest import LAND_IN_MASK, LANDING_ON_MASK, MASK_REACH, cases, channel_of, plan_of, run_cli, shared_file
from rivercover_core.coverage import sorties as so
from rivercover_core.coverage.passes import PassGeometry
from rivercover_core.objectives.swath import length_outside
from rivercover_core.model.plan import SURVEY, TRANSIT, Leg
from rivercover_core.coverage.route import Router
from rivercover_core.errors import RiverCoverError
from rivercover_core.model.currents import CurrentOptions, current_model
from rivercover_core.model.vehicle import Vehicle
from rivercover_core.objectives.simulate import simulate

JURUA = "jurua_2017_30km"
ENDURANCE_MIN = 300.0


def jurua_landings(every_m: float = 5000.0):
    """Landing points (WGS84) on the centreline every `every_m` from the upstream end."""
    channel = channel_of(JURUA)
    s = np.arange(0.0, channel.length, every_m)
    return channel, plan_of(JURUA, "optimal").to_lonlat(channel.to_xy(s, np.zeros_like(s)))


@pytest.fixture(scope="module")
def jurua_split():
    channel, landings_ll = jurua_landings()
    plan = plan_of(JURUA, "optimal")
    current, vehicle = current_model(channel, CurrentOptions()), Vehicle()
    router = Router(PassGeometry(channel, plan.design.clearance, plan.design.max_deviation))
    settings = so.SortieSettings(ENDURANCE_MIN * 60.0, so.landing_points(channel, plan.start, landings_ll))
    return plan, channel, current, vehicle, so.split_into_sorties(plan, router, current, vehicle, settings)


def test_jurua_sorties_fit_the_endurance_in_the_simulator(jurua_split):
    plan, channel, current, vehicle, split = jurua_split
    times = [simulate(s.plan, current, vehicle).total_time for s in split.sorties]
    assert max(times) <= ENDURANCE_MIN * 60.0
    assert np.allclose(times, [s.time_s for s in split.sorties])
    # 32.8 h of tour need at least seven 5 h sorties
    assert len(split.sorties) >= int(np.ceil(split.lower_bound_s / (ENDURANCE_MIN * 60.0)))
    print(json.dumps(split.summary()))


def test_jurua_sorties_start_and_end_at_landing_points_on_the_water(jurua_split):
    plan, channel, _, _, split = jurua_split
    landings = np.asarray(split.settings.landings)
    for sortie in split.sorties:
        path = sortie.plan.path
        assert np.allclose(path[0], landings[sortie.start_landing])
        assert np.allclose(path[-1], landings[sortie.end_landing])
        assert np.allclose(sortie.plan.start, path[0])
        assert sortie.plan.legs[0].kind == TRANSIT and sortie.plan.legs[-1].kind == TRANSIT
        assert length_outside(path, channel.river.water) == 0.0


def test_jurua_sorties_together_survey_every_pass_of_the_tour(jurua_split):
    plan, _, _, _, split = jurua_split
    pieces = {}
    for sortie in split.sorties:
        for leg in sortie.plan.passes:
            pieces.setdefault(leg.pass_id, []).append(leg.line)
    for leg in plan.passes:
        flown = shapely.union_all(pieces[leg.pass_id])
        assert shapely.difference(leg.line, flown.buffer(0.01)).length < 0.01, leg.pass_id
    survey = sum(leg.length for s in split.sorties for leg in s.plan.passes)
    assert survey == pytest.approx(plan.survey_length, rel=1e-9)


def test_jurua_sorties_added_time_against_the_lower_bound(jurua_split):
    """The least total over the cuts, within 2% of the bound; the unsplit tour's own long ways back
    to the launch are what the landing points save."""
    plan, _, current, vehicle, split = jurua_split
    assert split.unsplit_time_s == pytest.approx(simulate(plan, current, vehicle).total_time)
    assert split.lower_bound_s <= split.total_time_s <= 1.02 * split.lower_bound_s
    assert split.total_time_s < split.unsplit_time_s


def test_jurua_from_the_launch_alone_300_minutes_cannot_reach_the_upstream_passes():
    channel = channel_of(JURUA)
    plan = plan_of(JURUA, "optimal")
    router = Router(PassGeometry(channel, plan.design.clearance, plan.design.max_deviation))
    settings = so.SortieSettings(ENDURANCE_MIN * 60.0, so.landing_points(channel, plan.start))
    with pytest.raises(RiverCoverError, match=r"cannot reach the survey pass .* km from the upstream end.*--landing"):
        so.split_into_sorties(plan, router, current_model(channel, CurrentOptions()), Vehicle(), settings)


# ---------------------------------------------------------------- the split on its own


def brute_force(cost, endurance):
    m = len(cost)
    best, best_groups = np.inf, None
    for cuts in itertools.product([False, True], repeat=m - 1):
        bounds = [0] + [k + 1 for k, c in enumerate(cuts) if c] + [m]
        groups = [(a, b - 1) for a, b in zip(bounds[:-1], bounds[1:])]
        times = [cost[i, j] for i, j in groups]
        if max(times) <= endurance and sum(times) + so.SORTIE_PENALTY_S * len(groups) < best:
            best, best_groups = sum(times) + so.SORTIE_PENALTY_S * len(groups), groups
    return best_groups


def random_costs(rng, m):
    """Sortie costs shaped like real ones: a ride out, the tour between, a ride back."""
    step = rng.uniform(10, 100, m)
    leave, back = rng.uniform(5, 80, m), rng.uniform(5, 80, m)
    prefix = np.r_[0.0, np.cumsum(step)]
    i, j = np.meshgrid(np.arange(m), np.arange(m), indexing="ij")
    return np.where(j >= i, leave[:, None] + (prefix[j + 1] - prefix[i]) + back[None, :], np.inf)


@pytest.mark.parametrize("seed", range(12))
def test_best_split_is_the_least_total_of_all_splits(seed):
    rng = np.random.default_rng(seed)
    cost = random_costs(rng, 9)
    endurance = float(rng.uniform(np.diag(cost).max(), cost[0, -1]))
    groups = so.best_split(cost, endurance)
    assert groups == brute_force(cost, endurance)
    counts = [len(g) for g in [brute_force(cost, endurance)]]
    assert so.fewest_sorties(cost, endurance) <= counts[0]
    assert so.lower_bound(cost, endurance) <= sum(cost[i, j] for i, j in groups)


def test_pieces_are_at_most_the_piece_length_and_join_back_to_the_leg():
    coords = np.column_stack([np.linspace(0, 2500, 6), np.zeros(6)])
    legs = [Leg(TRANSIT, np.array([[-10.0, 0.0], [0.0, 0.0]])), Leg(SURVEY, coords, pass_id=3, direction="up")]
    pieces = so.cut_into_pieces(legs, 1000.0)
    assert [p.kind for p in pieces] == [TRANSIT, SURVEY, SURVEY, SURVEY]
    assert all(p.length <= 1000.0 + 1e-9 for p in pieces[1:])
    assert sum(p.length for p in pieces[1:]) == pytest.approx(2500.0)
    merged = so.merged_legs(pieces)
    assert len(merged) == 2 and merged[1].pass_id == 3
    assert shapely.LineString(merged[1].coords).equals(shapely.LineString(coords))


# ---------------------------------------------------------------- the command


def congaree_args(out, *extra):
    c = cases()[MASK_REACH]
    ll = lambda p: f"{p[0]},{p[1]}"  # noqa: E731
    return ["plan", shared_file(c["file"]), f"--upstream={ll(c['upstream'])}", f"--downstream={ll(c['downstream'])}",
            f"--start={ll(c['start'])}", "--spacing", str(c["spacing_m"]), "--method", "mcover", "-o", out, *extra]


LANDING = LANDING_ON_MASK  # half way up the reach (on the Congaree 15 m off the mask's water)


def test_cli_writes_one_mission_per_sortie_with_its_fence_and_summarises_them(tmp_path):
    out = str(tmp_path / "m.plan")
    code, stdout, stderr = run_cli(*congaree_args(out, "--endurance", "120", "--landing={},{}".format(*LANDING),
                                                  "--quiet"))
    assert code == 0, stderr
    summary = json.loads(stdout)
    sorties = summary["sorties"]
    assert len(sorties) == summary["sortie_totals"]["count"] >= 3  # 5 h 05 m of M-cover
    assert all(s["time_s"] <= 120 * 60 for s in sorties)
    stems = [str(tmp_path / f"m_s{k:02d}") for k in range(1, len(sorties) + 1)]
    assert [s["files"] for s in sorties] == [[f"{t}.plan", f"{t}.fence", f"{t}.rally"] for t in stems]
    assert len({p for s in sorties for p in s["passes"]}) == summary["passes"]
    assert sorted(os.listdir(tmp_path)) == sorted(os.path.basename(p) for s in sorties for p in s["files"])
    landings = [cases()[MASK_REACH]["start"], list(LANDING)]
    for sortie, stem in zip(sorties, stems):
        doc = json.load(open(f"{stem}.plan"))
        home = doc["mission"]["plannedHomePosition"]
        assert [home[1], home[0]] == pytest.approx(sortie["start"], abs=1e-6)
        assert min(np.hypot(*(np.subtract(sortie["end"], p))) for p in landings) < 50 / 111e3  # within the snap
        (inclusion,) = [p["polygon"] for p in doc["geoFence"]["polygons"] if p["inclusion"]]
        fence = shapely.Polygon([(lon, lat) for lat, lon in inclusion])
        waypoints = [(i["params"][5], i["params"][4]) for i in doc["mission"]["items"] if i["command"] == 16]
        assert fence.contains(shapely.MultiPoint(waypoints)) and len(inclusion) <= 84
        assert sortie["fences"][0]["vertices"] <= 84 and sortie["fences"][0]["land_area_m2"] >= 0
        # the launch and the landing point where this sortie's fence holds them (ArduPilot Rover ignores
        # rally points outside the fence), and at least one
        rally = shapely.MultiPoint([(lon, lat) for lat, lon, _ in doc["rallyPoints"]["points"]])
        assert len(rally.geoms) >= 1 and fence.contains(rally)


ON_LAND = {MASK_REACH: LAND_IN_MASK, "congaree_long": (-80.66, 33.76)}[MASK_REACH]


@pytest.mark.parametrize("extra, message", [
    (["--endurance", "1"], "--endurance 1 min is shorter than the way to the nearest survey pass and back"),
    (["--endurance", "120", f"--landing={ON_LAND[0]:.4f},{ON_LAND[1]:.4f}"],
     f"the landing point {ON_LAND[0]:.6f},{ON_LAND[1]:.6f} is on land"),
])
def test_cli_bad_sortie_input_is_one_line_exit_2_nothing_written(tmp_path, extra, message):
    code, stdout, stderr = run_cli(*congaree_args(str(tmp_path / "m.waypoints"), *extra, "--quiet"))
    assert code == 2 and stdout == ""
    assert len(stderr.strip().splitlines()) == 1 and message in stderr, stderr
    assert os.listdir(tmp_path) == []
