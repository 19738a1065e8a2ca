"""Defaults never fail on the vehicle (issue 24): the commands a new user runs first write every mission part
with a fence that fits a 16 KB board's 672-byte fence store, home and a rally point inside it, and at most a
quarter of each fence on land; each refused or thrown away before."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest

from conftest import ARTIFACTS, run_cli
from mission_checks import check_missions
from rivercover_core.geo.river import load_river
from rivercover_core.mission.parts import MAX_LAND_SHARE

SAMPLES = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "resources", "samples")
TARAUACA = os.path.join(SAMPLES, "tarauaca_2017_20km.geojson")
UP, DOWN = (-70.676299, -7.94522), (-70.632046, -7.904702)
# ends clicked on the map 40-60 m from the sample's (what a QGIS user does)
UP_MOVED, DOWN_MOVED = (UP[0] + 0.0004, UP[1] + 0.0002), (DOWN[0] - 0.0003, DOWN[1] - 0.0004)


def plan_and_check(tmp_path, water, *args):
    out = tmp_path / "out"
    out.mkdir()
    code, stdout, stderr = run_cli("plan", water, *args, "-o", str(out / "m.plan"), "--quiet")
    assert code == 0, stderr
    summary = json.loads(stdout)
    river = load_river(water)
    rows = check_missions(summary["files"], river.water, river.epsg)
    assert len(rows) == len(summary["fences"]) >= 1
    for row, reported in zip(rows, summary["fences"]):
        assert reported["bytes"] == row["fence_bytes"] <= 672 - 8  # a vertex of room below the store
        assert reported["land_share"] == pytest.approx(row["land_share"], abs=0.01)
    return summary, rows


@pytest.mark.parametrize("ends", [(UP, DOWN), (UP_MOVED, DOWN_MOVED)], ids=["sample_ends", "ends_moved_50m"])
def test_tarauaca_mcover_with_ties_at_defaults_fits_every_fence(tmp_path, ends):
    """Before: part 3's fence needed 61 inclusion vertices beside 41 for 'island exclusions' (land inside the
    meander necks) and the plan was thrown away; every 84-vertex default fence was refused by the board."""
    (up, down) = ends
    summary, rows = plan_and_check(tmp_path, TARAUACA, f"--upstream={up[0]},{up[1]}", f"--downstream={down[0]},{down[1]}",
                                   "--spacing", "25", "--method", "mcover", "--tie-spacing", "300")
    shares = [r["land_share"] for r in rows]
    print("Tarauaca M-cover parts", len(rows), "land shares", np.round(shares, 3).tolist())
    os.makedirs(ARTIFACTS, exist_ok=True)
    with open(os.path.join(ARTIFACTS, f"tarauaca_mcover_fences_{len(rows)}.json"), "w") as fh:
        json.dump(summary["fences"], fh, indent=1)
    assert max(shares) <= MAX_LAND_SHARE + 1e-9
    assert summary["fences"][0]["home_is_launch"]


def test_a_prairie_river_25_m_wide_and_20_km_long_with_mcover_at_defaults(tmp_path):
    """A narrow river winding for 20 km: the default M-cover mission is split where its fences fit."""
    from rivercover_core.geo.synth import SynthParams, make_synth, write_mask

    river = make_synth(SynthParams(seed=5, width=25.0, length=20000.0))
    mask = write_mask(river, str(tmp_path / "prairie.tif"), pixel=2.5)  # 10 pixels across, as Sentinel-2 at 2.5 m
    (ux, uy), (dx, dy) = river.upstream, river.downstream
    summary, rows = plan_and_check(tmp_path, mask, f"--upstream={ux},{uy}", f"--downstream={dx},{dy}",
                                   "--spacing", "8", "--method", "mcover")
    print("prairie parts", len(rows), "land shares", [round(r["land_share"], 3) for r in rows])
    assert len(rows) >= 2 and max(r["land_share"] for r in rows) <= MAX_LAND_SHARE + 1e-9


def test_every_default_fence_of_the_readme_commands_is_stored_by_a_16_kb_board(tmp_path, capsys):
    """The emulator keeps ArduPilot's 672-byte fence store (tests/mavlink_emulator.py): each part of the
    Tarauaca M-cover with ties and each sortie of the README's Jurua example uploads, fence and rally points
    included, and reads back; before, every 84-vertex default fence was refused after its last item."""
    from mavlink_emulator import VehicleEmulator
    from rivercover_core.cli import main

    jurua = os.path.join(SAMPLES, "jurua_2017_30km.geojson")
    runs = {"tarauaca": ["plan", TARAUACA, f"--upstream={UP[0]},{UP[1]}", f"--downstream={DOWN[0]},{DOWN[1]}",
                         "--spacing", "25", "--method", "mcover", "--tie-spacing", "300"],
            "jurua": ["plan", jurua, "--upstream=-67.917165,-6.123662", "--downstream=-67.834858,-6.007979",
                      "--spacing", "60", "--method", "optimal", "--endurance", "300",
                      "--landing=-67.887598,-6.147061", "--landing=-67.852218,-6.084877"]}
    uploaded = {}
    for name, argv in runs.items():
        folder = tmp_path / name
        folder.mkdir()
        assert main([*argv, "-o", str(folder / "m.plan"), "--quiet"]) == 0
        files = json.loads(capsys.readouterr().out)["files"]
        for mission in [f for f in files if f.endswith(".plan")]:
            with VehicleEmulator() as vehicle:
                assert main(["upload", mission, "--connection", vehicle.connection_string, "--timeout", "5",
                             "--item-timeout", "0.3", "--retries", "5", "--quiet"]) == 0, capsys.readouterr().err
                assert vehicle.fence and vehicle.rally and vehicle.stored
            uploaded[name] = uploaded.get(name, 0) + 1
            capsys.readouterr()
    assert uploaded == {"tarauaca": 9, "jurua": 9}  # 9 parts (10 before the spacing became a maximum), 9 sorties


@pytest.mark.qgis
def test_tarauaca_mcover_with_ends_moved_50_m_at_defaults_in_qgis(plugin, tmp_path):
    """The QGIS face of the same: ends clicked on the map 40-60 m from the sample's, METHOD mcover and every
    other parameter at its default (MAX_ITEMS 500, as the old message advised, failed on part 04)."""
    from qgis_inprocess import point, run

    out = tmp_path / "qgis"
    out.mkdir()
    result = run("plan", {"WATER": TARAUACA, "UPSTREAM": point(UP_MOVED), "DOWNSTREAM": point(DOWN_MOVED),
                          "SPACING": 25, "METHOD": "mcover", "MISSION": str(out / "m.plan"),
                          "PASSES": "TEMPORARY_OUTPUT", "WAYPOINTS": "TEMPORARY_OUTPUT"})
    files = result["MISSION_FILES"].split(";")
    river = load_river(TARAUACA)
    rows = check_missions(files, river.water, river.epsg)
    assert len(rows) >= 5 and max(r["land_share"] for r in rows) <= MAX_LAND_SHARE + 1e-9
    assert all(r["fence_bytes"] <= 664 for r in rows)
