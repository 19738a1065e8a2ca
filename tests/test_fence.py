"""Missions that fit a 16 KB board by default, and the geofence and rally point of every part
(rivercover_core/mission/fence.py), checked on the files written, on real reaches and a synthetic
river with islands."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest
import shapely
from pymavlink import mavutil, mavwp
from pyproj import Transformer
from shapely.geometry import LineString, Polygon

from conftest import MASK_REACH, cases, channel_of, plan_of, run_cli, shared_file
from mission_checks import check_missions
from rivercover_core.errors import RiverCoverError
from rivercover_core.geo.synth import SynthParams, make_synth
from rivercover_core.mission.fence import FENCE_STORE_ITEMS, Fence, fence_for, fence_holds
from rivercover_core.mission.items import CMD_FENCE_VERTEX_EXCLUSION, CMD_FENCE_VERTEX_INCLUSION, CMD_NAV_WAYPOINT
from rivercover_core.mission.output import DEFAULT_MAX_ITEMS, ExportSettings, export_plan
from rivercover_core.mission.parts import MAX_LAND_SHARE
from rivercover_core.mission.qgcplan import read_plan_file
from rivercover_core.model.channel import build_channel
from rivercover_core.coverage.planners import make_plan

MARGIN = 2.0
def metres(epsg: int, latlon) -> np.ndarray:
    fwd = Transformer.from_crs(4326, epsg, always_xy=True)
    ll = np.asarray(latlon, float).reshape(-1, 2)
    return np.column_stack(fwd.transform(ll[:, 1], ll[:, 0]))


def check_parts(written, epsg: int, water, max_items: int = DEFAULT_MAX_ITEMS) -> list[dict]:
    """Every part's route at least MARGIN inside its fence, home and a rally point inside it, the fence
    within the 16 KB board's store (tests/mission_checks.py, read from the files)."""
    return check_missions(written.paths, water, epsg, max_items)


# the Congaree M-cover mission has 427 items since its survey lines are whole (issue 14): split at 400
@pytest.mark.parametrize("name, method, items", [(MASK_REACH, "mcover", 400), ("jurua_2017_30km", "optimal", 655)])
def test_real_reaches_split_to_fit_655_items_each_part_fenced(name, method, items, tmp_path):
    plan, channel = plan_of(name, method), channel_of(name)
    written = export_plan(plan, str(tmp_path / "m.plan"),
                          ExportSettings(max_deviation=plan.design.max_deviation, max_items=items),
                          water=channel.river.water)
    rows = check_parts(written, plan.epsg, channel.river.water, items)
    assert len(rows) >= 2  # both are longer than one mission
    for row, reported in zip(rows, written.fences):
        assert reported["vertices"] == row["fence_items"] <= 84 and reported["bytes"] == row["fence_bytes"] <= 664
        assert reported["land_share"] == pytest.approx(row["land_share"], abs=0.01)
        print(name, row)
        assert row["land_share"] <= MAX_LAND_SHARE + 1e-9
    assert written.fences[0]["home_is_launch"]  # the first part starts at the launch


def test_a_synthetic_river_with_islands_gets_exclusions(tmp_path):
    synth = make_synth(SynthParams(seed=3, islands=3, length=3000, width=120))
    channel = build_channel(synth.river, synth.upstream, synth.downstream)
    plan = make_plan(channel, "mcover", 20.0)
    written = export_plan(plan, str(tmp_path / "isl.plan"), water=synth.river.water)
    rows = check_parts(written, plan.epsg, synth.river.water)
    # each island excluded from the part that surrounds it, by a polygon or by circles
    assert sum(r["exclusions"] + r["circles"] for r in rows) >= 3
    for r in rows:
        assert r["fence_items"] <= 84 and r["fence_bytes"] <= 672


def test_fence_files_load_in_mavproxy_fence_and_rally_loaders(tmp_path):
    plan, channel = plan_of(MASK_REACH, "mcover"), channel_of(MASK_REACH)
    written = export_plan(plan, str(tmp_path / "m.waypoints"), ExportSettings(max_items=400),  # 427 items: 2 parts
                          water=channel.river.water)
    fences = [p for p in written.paths if p.endswith(".fence")]
    assert len(fences) == len([p for p in written.paths if p.endswith(".waypoints")]) >= 2
    os.environ["MAVLINK20"] = "1"  # MAVProxy's fence and rally loaders need MAVLink 2
    mavutil.set_dialect("ardupilotmega")
    try:
        _load_with_mavproxy_loaders(fences)
    finally:
        del os.environ["MAVLINK20"]
        mavutil.set_dialect("ardupilotmega")


def _load_with_mavproxy_loaders(fences):
    for path in fences:
        loader = mavwp.MissionItemProtocol_Fence(target_system=1, target_component=1)
        loader.load(path)
        commands = {loader.item(k).command for k in range(loader.count())}
        assert commands <= {CMD_FENCE_VERTEX_INCLUSION, CMD_FENCE_VERTEX_EXCLUSION} and loader.count() <= 84
        rally = mavwp.MissionItemProtocol_Rally(target_system=1, target_component=1)
        rally.load(path[:-len(".fence")] + ".rally")
        assert rally.count() >= 1 and {rally.item(k).command for k in range(rally.count())} == {5100}


def test_make_demo_fits_655_items(tmp_path):
    folder = str(tmp_path / "demo")
    code, _, err = run_cli("synth", "-o", folder, "--seed", "7")
    assert code == 0, err
    up, down = (open(os.path.join(folder, f"{k}.txt")).read().strip() for k in ("upstream", "downstream"))
    code, out, err = run_cli("plan", os.path.join(folder, "river_mask.tif"), f"--upstream={up}", f"--downstream={down}",
                             "--spacing", "25", "--method", "mcover", "-o", os.path.join(folder, "mission.waypoints"),
                             "--quiet")
    assert code == 0, err
    summary = json.loads(out)
    missions = [p for p in summary["files"] if p.endswith(".waypoints")]
    sizes = [len(open(p).read().splitlines()) - 1 for p in missions]
    # whole survey lines (issue 14) take fewer waypoints: the demo may now fit one mission
    assert len(missions) >= 1 and max(sizes) <= 655
    assert [f["mission"] for f in summary["fences"]] == missions
    assert all(f["vertices"] <= 84 and f["land_area_m2"] >= 0 for f in summary["fences"])


def test_fence_holds_every_leg_not_only_the_waypoints():
    water = shapely.box(0, 0, 1000, 100)
    route = np.array([[10.0, 50.0], [990.0, 50.0]])
    fence = fence_for(route, water, 84, MARGIN)
    assert fence_holds(fence, route, MARGIN) and fence.land_area_m2 == pytest.approx(0, abs=1.0)
    u_shape = Fence(Polygon([(0, 0), (300, 0), (300, 300), (200, 300), (200, 100), (100, 100), (100, 300), (0, 300)]),
                    (), 0.0)
    tips = np.array([[50.0, 250.0], [250.0, 250.0]])  # both waypoints inside, the leg between them is not
    assert all(u_shape.inclusion.contains(shapely.points(tips)))
    assert not fence_holds(u_shape, tips, MARGIN)
    assert fence_holds(u_shape, np.array([[50.0, 250.0], [50.0, 50.0], [250.0, 50.0], [250.0, 250.0]]), MARGIN)


def test_a_fence_budget_that_cannot_hold_the_part_is_refused(tmp_path):
    c = cases()[MASK_REACH]
    out = tmp_path / "m.plan"
    code, _, err = run_cli("plan", shared_file(c["file"]), f"--upstream={c['upstream'][0]},{c['upstream'][1]}",
                           f"--downstream={c['downstream'][0]},{c['downstream'][1]}",
                           f"--start={c['start'][0]},{c['start'][1]}", "--spacing", str(c["spacing_m"]),
                           "-o", str(out), "--fence-vertices", "3", "--quiet")
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "--fence-vertices 3 cannot hold the fence" in lines[0]
    assert os.listdir(tmp_path) == []


def test_fence_budget_below_a_triangle_is_a_usage_error():
    with pytest.raises(RiverCoverError, match="--fence-vertices must be a whole number >= 3"):
        fence_for(np.array([[0.0, 0.0], [10.0, 0.0]]), shapely.box(-50, -50, 50, 50), 2, MARGIN)
