"""The QGIS plugin in-process: every rivercover: algorithm through processing.run against QGIS 3.22,
memory-layer outputs, styles, parameter errors, cancellation, the dependency check.

The plugin is loaded from the repository (qgis_plugin/ beside rivercover_core/); the installed-zip
layout is tested through qgis_process in test_qgis_process.py.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
import zipfile

import numpy as np
import pytest

pytestmark = pytest.mark.qgis

try:
    from qgis.core import (
        QgsApplication,
        QgsProcessingContext,
        QgsProcessingException,
        QgsProcessingFeedback,
        QgsProject,
        QgsRasterLayer,
        QgsVectorLayer,
        QgsWkbTypes,
    )
except ImportError as exc:  # pragma: no cover - depends on the machine
    pytest.skip(f"QGIS Python bindings are not importable ({exc}); install python3-qgis (make qgis) and run "
                f"from a venv made with --system-site-packages", allow_module_level=True)

from conftest import (LAND_IN_MASK, LANDING_ON_MASK, MASK_REACH, ROOT, STANDIN, cases, lonlat_text,  # noqa: E402
                      needs_shared, shared_file)
from qgis_inprocess import layer_of, plan_params, point, rows, run  # noqa: E402

ALGORITHMS = ("watermask", "waterimage", "channel", "plan", "exportmission", "uploadmission")
SURVEY_ALGORITHMS = ("simulate", "importlog", "report", "resume", "depthmap", "qa", "infill")


# ---------------------------------------------------------------- fixtures


@pytest.fixture(scope="session")
def congaree(plugin):
    """The mask reach (the Congaree, or the stand-in without ../shared)."""
    c = dict(cases()[MASK_REACH])
    c["path"] = shared_file(c["file"])
    return c


@pytest.fixture(scope="session")
def core_congaree(congaree):
    """The same reach through the core directly, to compare the algorithms' numbers with."""
    from rivercover_core.model.channel import build_channel
    from rivercover_core.geo.river import load_river

    river = load_river(congaree["path"])
    return river, build_channel(river, congaree["upstream"], congaree["downstream"])


# ---------------------------------------------------------------- the provider


def test_provider_lists_every_algorithm_with_help(plugin):
    registry = QgsApplication.processingRegistry()
    provider = registry.providerById("rivercover")
    assert provider is not None and provider.name() == "RiverCover"
    assert provider.warningMessage() == ""  # every dependency imports in this venv
    ids = {a.id() for a in provider.algorithms()}
    assert ids == {f"rivercover:{name}" for name in ALGORITHMS + SURVEY_ALGORITHMS}
    for alg in provider.algorithms():
        assert len(alg.shortHelpString()) > 100, alg.id()
        assert not alg.icon().isNull()


def test_plan_has_a_parameter_for_every_cli_option_with_its_default(plugin):
    """Both faces come from rivercover_core.options.PLAN: the CLI's `plan` options (from its argparse
    parser) are the QGIS algorithm's parameters under the same names in capitals, with the same defaults."""
    from rivercover_core.cli import build_parser
    from rivercover_core.options import PLAN

    alg = QgsApplication.processingRegistry().algorithmById("rivercover:plan")
    plan_parser = build_parser()._subparsers._group_actions[0].choices["plan"]
    cli = {a.dest for a in plan_parser._actions} - {"help", "quiet", "png"}
    table = {o.name: o for o in PLAN}
    assert cli == set(table)
    for name, option in table.items():
        param = alg.parameterDefinition(option.qgis)
        assert param is not None, option.qgis
        if option.default is not None and option.kind != "choice":
            assert param.defaultValue() == option.default, name
    assert alg.parameterDefinition("METHOD").defaultValue() == "mcover"
    assert alg.parameterDefinition("METHOD").options() == ["zcover", "tcover", "lcover", "mcover", "lmcover",
                                                           "optimal"]
    assert alg.parameterDefinition("START").flags() & alg.parameterDefinition("START").FlagOptional
    assert "(default 500 m)" in alg.shortHelpString() and alg.helpUrl().endswith("docs/qgis.md")
    outputs = {o.name() for o in alg.outputDefinitions()}
    assert {"PATH_LENGTH_M", "SURVEY_TIME_S", "COVERAGE", "MISSION", "PASSES", "WAYPOINTS", "REACH_WATER",
            "CENTRELINE", "REACH_ENDS"} <= outputs


# the command line's name of each algorithm built from an option table, and the table
TABLE_COMMANDS = {"importlog": ("importlog", "IMPORTLOG"), "report": ("report", "REPORT"),
                  "depth": ("depthmap", "DEPTH"), "export": ("exportmission", "EXPORT"),
                  "upload": ("uploadmission", "UPLOAD"), "qa": ("qa", "QA"), "infill": ("infill", "INFILL")}


@pytest.mark.parametrize("command", sorted(TABLE_COMMANDS))
def test_other_commands_have_a_parameter_for_every_cli_option_with_its_default(plugin, command):
    """As for plan: every option of the command's table that is not cli_only is a parameter of its
    algorithm, same name in capitals, same default; the CLI's options are the table's."""
    from rivercover_core import options
    from rivercover_core.cli import build_parser

    algorithm, table_name = TABLE_COMMANDS[command]
    table = getattr(options, table_name)
    parser = build_parser()._subparsers._group_actions[0].choices[command]
    assert {a.dest for a in parser._actions} - {"help", "quiet"} == {o.name for o in table}
    alg = QgsApplication.processingRegistry().algorithmById(f"rivercover:{algorithm}")
    shared = [o for o in table if not o.cli_only]
    assert len(shared) >= 4
    for option in shared:
        param = alg.parameterDefinition(option.qgis)
        assert param is not None, (command, option.qgis)
        assert param.defaultValue() == option.default, (command, option.name)
        if option.default is None:  # an option without a default may be left out unless it is required
            assert bool(param.flags() & param.FlagOptional) == (not option.required), (command, option.name)
    flags = [o for o in shared if not o.positional]
    cli_defaults = {a.dest: a.default for a in parser._actions if a.dest in {o.name for o in flags}}
    assert cli_defaults == {o.name: (False if o.kind == "bool" else o.default) for o in flags}


# ---------------------------------------------------------------- algorithms


def test_watermask_matches_the_core_and_reads_through_qgis(plugin, congaree, core_congaree):
    river, _ = core_congaree
    result = run("watermask", {"WATER": congaree["path"], "OUTPUT": "memory:"})
    layer = layer_of(result["OUTPUT"])
    assert layer.featureCount() == 1
    assert layer.crs().authid() == f"EPSG:{river.epsg}"
    (row,) = rows(layer)
    assert row["area_m2"] == pytest.approx(river.water.area, abs=0.051)  # stored to 0.1 m²
    assert row["islands"] == river.islands
    assert result["AREA_M2"] == pytest.approx(river.water.area, rel=1e-9)
    geom = next(layer.getFeatures()).geometry()
    assert QgsWkbTypes.geometryType(geom.wkbType()) == QgsWkbTypes.PolygonGeometry
    assert geom.area() == pytest.approx(river.water.area, rel=1e-6)


def test_watermask_of_a_polygon_layer(plugin):
    from rivercover_core.geo.river import load_river

    path = shared_file(cases()["tarauaca_2017_20km"]["file"])
    river = load_river(path)
    result = run("watermask", {"WATER": path, "OUTPUT": "memory:"})
    assert result["AREA_M2"] == pytest.approx(river.water.area, rel=1e-6)
    assert result["EPSG"] == river.epsg


def test_channel_layers(plugin, congaree, core_congaree):
    from rivercover_core.model.segments import bank_vertices, width_clusters

    _, channel = core_congaree
    result = run("channel", {"WATER": congaree["path"], "UPSTREAM": point(congaree["upstream"]),
                             "DOWNSTREAM": point(congaree["downstream"]), "SPACING": congaree["spacing_m"],
                             "CENTRELINE": "memory:", "BANKS": "memory:", "CLUSTERS": "memory:",
                             "VERTICES": "memory:"})
    assert result["LENGTH_M"] == pytest.approx(channel.length, rel=1e-9)
    assert result["MEDIAN_WIDTH_M"] == pytest.approx(channel.median_width, rel=1e-9)
    centre = rows(layer_of(result["CENTRELINE"]))
    assert len(centre) == len(channel.s) - 1
    s = np.array([r["s"] for r in centre])
    assert np.all(np.diff(s) > 0) and s[0] == pytest.approx(0.0, abs=1e-6)
    assert all(r["width"] > 0 and r["left"] > 0 and r["right"] > 0 for r in centre)
    assert any(r["curvature"] > 0 for r in centre) and any(r["curvature"] < 0 for r in centre)
    banks = rows(layer_of(result["BANKS"]))
    assert sorted(r["side"] for r in banks) == ["left", "right"]
    clusters = rows(layer_of(result["CLUSTERS"]))
    expected = width_clusters(channel, congaree["spacing_m"])
    assert len(clusters) == len(expected) == result["CLUSTER_COUNT"]
    assert [r["passes"] for r in clusters] == [c.k for c in expected]
    vertices = rows(layer_of(result["VERTICES"]))
    assert len(vertices) == sum(len(b.label) for b in bank_vertices(channel))
    labels = {r["label"] for r in vertices}
    assert {"inner", "outer"} <= labels <= {"inner", "outer", "straight"}


def test_plan_writes_layers_mission_and_summary(plugin, congaree, core_congaree, tmp_path):
    from pymavlink import mavwp

    from rivercover_core.objectives.swath import reach_coverage
    from rivercover_core.coverage.planners import make_plan

    _, channel = core_congaree
    expected = make_plan(channel, "mcover", congaree["spacing_m"], start_lonlat=congaree["start"])
    result = run("plan", plan_params(congaree, tmp_path, MAX_ITEMS=2000))
    assert result["METHOD_NAME"] == "mcover"
    assert result["PATH_LENGTH_M"] == pytest.approx(expected.length, rel=1e-9)
    assert result["SURVEY_LENGTH_M"] == pytest.approx(expected.survey_length, rel=1e-9)
    assert result["COVERAGE"] == pytest.approx(reach_coverage(expected.path, channel.water, congaree["spacing_m"]), abs=1e-4)
    assert result["COVERAGE"] > 0.95
    from rivercover_core.model.currents import GeometricCurrent
    from rivercover_core.model.vehicle import Vehicle
    from rivercover_core.objectives.summary import summary
    from rivercover_core.options import MIN_TURN_RADIUS

    # the defaults, at SPEED; the boat turns no tighter than MIN_TURN_RADIUS (15 m), as the lines are smoothed
    sim = summary(expected, channel, GeometricCurrent(channel), Vehicle(speed=1.5, min_turn_radius=MIN_TURN_RADIUS))
    assert result["SURVEY_TIME_S"] == pytest.approx(sim["time_s"], rel=1e-6)
    assert result["FEASIBLE"] is sim["feasible"]
    assert result["SURVEY_TIME_S"] > expected.length / 3.0
    assert result["PASS_COUNT"] == len(expected.passes)

    passes = rows(layer_of(result["PASSES"]))
    assert len(passes) == len(expected.legs)
    assert {r["kind"] for r in passes} == {"survey", "transit"}
    assert {r["direction"] for r in passes if r["kind"] == "survey"} >= {"up", "down"}
    assert sum(r["length_m"] for r in passes) == pytest.approx(expected.length, rel=1e-6)
    assert layer_of(result["PASSES"]).crs().authid() == f"EPSG:{expected.epsg}"

    waypoints = rows(layer_of(result["WAYPOINTS"]))
    assert len(waypoints) == result["WAYPOINT_COUNT"] > 10
    assert {r["mission"] for r in waypoints} == {1}

    assert result["MISSION"] == str(tmp_path / "mission.waypoints")
    loader = mavwp.MAVWPLoader()
    assert loader.load(result["MISSION"]) == loader.count() > len(waypoints)
    nav = [loader.wp(i) for i in range(1, loader.count()) if loader.wp(i).command == 16]
    assert len(nav) == len(waypoints)
    for row in waypoints:  # each waypoint's number is its item number in the mission
        item = loader.wp(row["item"])
        assert item.command == 16 and item.x == pytest.approx(row["lat"], abs=1e-6)
        assert item.y == pytest.approx(row["lon"], abs=1e-6)


@pytest.mark.parametrize("method", ["zcover", "tcover", "lcover", "mcover", "lmcover", "optimal"])
def test_every_method(plugin, congaree, tmp_path, method):

    params = plan_params(congaree, tmp_path, METHOD=method,
                         MISSION=str(tmp_path / f"{method}.plan"))
    result = run("plan", params)
    assert result["PATH_LENGTH_M"] > 4000
    assert result["COVERAGE"] > (0.4 if method == "zcover" else 0.95)
    assert json.load(open(result["MISSION"]))["fileType"] == "Plan"


def test_plan_in_sorties_the_endurance_allows(plugin, congaree, tmp_path):
    """ENDURANCE and LANDING as the CLI's --endurance and --landing: one mission per sortie, with its fence."""
    landing = lonlat_text(LANDING_ON_MASK)  # on the river half way up the reach
    result = run("plan", plan_params(congaree, tmp_path, ENDURANCE=120, LANDING=landing))
    summary = json.loads(result["SORTIES"])
    sorties, totals = summary["sorties"], summary["sortie_totals"]
    assert result["SORTIE_COUNT"] == totals["count"] == len(sorties) >= 3
    assert all(s["time_s"] <= 120 * 60 for s in sorties)
    expected = [str(tmp_path / f"mission_s{k:02d}.waypoints") for k in range(1, result["SORTIE_COUNT"] + 1)]
    files = [[p, p.replace(".waypoints", ".fence"), p.replace(".waypoints", ".rally"),
              p.replace(".waypoints", ".rivercover.geojson")] for p in expected]
    assert result["MISSION_FILES"].split(";") == [p for f in files for p in f]
    assert [s["files"] for s in sorties] == files and all(os.path.exists(p) for p in expected)
    assert all(s["fences"][0]["vertices"] <= 84 for s in sorties)
    assert result["SORTIES_TIME_S"] == pytest.approx(totals["total_time_s"], abs=0.1)
    assert totals["lower_bound_s"] <= totals["total_time_s"]
    # every sortie's mission file with its time and its waypoints numbered as its part over the whole tour
    missions = json.loads(result["MISSIONS"])
    assert [m["file"] for m in missions] == expected and [m["sortie"] for m in missions] == list(
        range(1, len(expected) + 1))
    assert [m["time_s"] for m in missions] == pytest.approx([s["time_s"] for s in sorties], rel=0.05)
    waypoints = rows(layer_of(result["WAYPOINTS"]))
    assert {(r["mission"], r["sortie"], r["file"]) for r in waypoints} == {
        (k, k, os.path.basename(f)) for k, f in enumerate(expected, 1)}


def test_plan_without_start_or_mission_writes_a_real_mission_beside_the_water(plugin, congaree, tmp_path):
    import shutil

    from pymavlink import mavwp

    water = shutil.copy(congaree["path"], str(tmp_path / "congaree.tif"))
    # MAX_ITEMS above the 655 default: the L-cover mission is one file, named as the default path says
    params = plan_params({**congaree, "path": water}, tmp_path, METHOD="lcover", MAX_ITEMS=2000)
    del params["START"]
    params["MISSION"] = None
    params["MAX_ITEMS"] = 1000  # one file (the 669-item L-cover is split at the default 655)
    first, second = run("plan", params), run("plan", params)
    assert first["MISSION"] == str(tmp_path / "congaree_lcover.waypoints")
    assert second["MISSION"] == str(tmp_path / "congaree_lcover_2.waypoints")  # the first is not overwritten
    assert mavwp.MAVWPLoader().load(first["MISSION"]) == first["WAYPOINT_COUNT"] + 2  # home and a speed item
    assert layer_of(first["PASSES"]).featureCount() > 5


def test_a_long_mission_is_split_and_every_part_loads(plugin, congaree, tmp_path):
    from pymavlink import mavwp

    result = run("plan", plan_params(congaree, tmp_path, MAX_ITEMS=300))
    files = [f for f in result["MISSION_FILES"].split(";") if f.endswith(".waypoints")]  # each with .fence, .rally
    assert len(files) >= 2 and result["MISSION"] == files[0]
    assert [os.path.basename(f) for f in files] == [f"mission_{k:02d}.waypoints" for k in range(1, len(files) + 1)]
    loaders = []
    for f in files:
        loaders.append(mavwp.MAVWPLoader())
        assert 3 <= loaders[-1].load(f) <= 300
    waypoints = rows(layer_of(result["WAYPOINTS"]))
    assert {r["mission"] for r in waypoints} == set(range(1, len(files) + 1))
    for row in waypoints:  # numbered as the items of the part that drives them
        item = loaders[row["mission"] - 1].wp(row["item"])
        assert item.command == 16 and item.x == pytest.approx(row["lat"], abs=1e-6)


def test_exportmission_writes_every_format(plugin, congaree, tmp_path):
    from pymavlink import mavwp

    from rivercover_core.model.plan import read_plan

    saved = run("plan", plan_params(congaree, tmp_path, MISSION=str(tmp_path / "plan.geojson")))
    plan = read_plan(saved["MISSION"])
    assert plan.length == pytest.approx(saved["PATH_LENGTH_M"], rel=1e-6)
    for ext in (".waypoints", ".plan", ".gpx", ".kml", ".csv", ".lnw", ".geojson"):
        out = str(tmp_path / f"export{ext}")
        result = run("exportmission", {"INPUT": saved["MISSION"], "OUTPUT": out, "SPEED": 2.0, "MAX_ITEMS": 5000})
        files = result["FILES"].split(";")
        assert files[0] == out and os.path.getsize(out) > 100, ext
        # CRS (and CSV types) beside; the mission's own plan beside a .waypoints
        companions = {".lnw": [out + ".prj"], ".csv": [out + "t", out[:-4] + ".prj"],
                      ".waypoints": [out.replace(".waypoints", ".rivercover.geojson")]}
        assert files[1:] == companions.get(ext, [])
    loader = mavwp.MAVWPLoader()
    assert loader.load(str(tmp_path / "export.waypoints")) > 10
    speeds = [loader.wp(i).param2 for i in range(loader.count()) if loader.wp(i).command == 178]
    assert speeds and speeds[0] == pytest.approx(2.0)


FENCE_VERTICES = {"congaree_long": 40, STANDIN: 70}[MASK_REACH]  # fewest that fence the reach in one part, and below 84


def test_exportmission_with_the_water_writes_the_geofence_as_the_cli_does(plugin, congaree, tmp_path):
    """FENCE_VERTICES, FENCE_MARGIN and NO_FENCE act in QGIS too: with WATER a .waypoints gets its .fence
    and .rally beside it, the same files `rivercover export --water` writes."""
    from rivercover_core.cli import main

    saved = run("plan", plan_params(congaree, tmp_path, METHOD="lcover", MISSION=str(tmp_path / "plan.geojson")))
    out = str(tmp_path / "qgis.waypoints")
    result = run("exportmission", {"INPUT": saved["MISSION"], "OUTPUT": out, "WATER": congaree["path"],
                                   "FENCE_VERTICES": FENCE_VERTICES})
    assert result["FILES"].split(";") == [out, str(tmp_path / "qgis.fence"), str(tmp_path / "qgis.rally"),
                                          str(tmp_path / "qgis.rivercover.geojson")]
    assert main(["export", saved["MISSION"], "-o", str(tmp_path / "cli.waypoints"), "--water", congaree["path"],
                 "--fence-vertices", str(FENCE_VERTICES), "-q"]) == 0
    for suffix in (".waypoints", ".fence", ".rally"):
        with open(tmp_path / f"qgis{suffix}") as a, open(tmp_path / f"cli{suffix}") as b:
            assert a.read() == b.read(), suffix
    with open(tmp_path / "qgis.fence") as fh:
        assert 3 < len(fh.read().strip().splitlines()) - 1 <= FENCE_VERTICES  # QGC WPL header, then the vertices
    bare = run("exportmission", {"INPUT": saved["MISSION"], "OUTPUT": str(tmp_path / "bare.waypoints"),
                                 "WATER": congaree["path"], "NO_FENCE": True})
    assert bare["FILES"] == f'{tmp_path / "bare.waypoints"};{tmp_path / "bare.rivercover.geojson"}'


def test_uploadmission_to_an_emulated_vehicle(plugin, congaree, tmp_path):
    from mavlink_emulator import VehicleEmulator

    from rivercover_core.mission.upload import load_mission

    # the default fence fits the 672-byte fence store the emulator enforces (84 vertices took 679 and were refused)
    mission = run("plan", plan_params(congaree, tmp_path, METHOD="lcover", MISSION=str(tmp_path / "m.waypoints")))
    items = load_mission(mission["MISSION"])
    with VehicleEmulator() as vehicle:
        result = run("uploadmission", {"MISSION": mission["MISSION"], "CONNECTION": vehicle.connection_string,
                                       "TIMEOUT": 5, "ITEM_TIMEOUT": 0.3, "RETRIES": 3})
    assert result["ITEMS"] == len(items) == len(vehicle.stored)
    assert result["VERIFIED"] is True
    assert "verified" in result["SUMMARY"]


def test_uploadmission_to_nobody_is_a_clear_error(plugin, congaree, tmp_path):
    mission = run("plan", plan_params(congaree, tmp_path, METHOD="lcover", MISSION=str(tmp_path / "m.waypoints")))
    with pytest.raises(QgsProcessingException) as err:
        run("uploadmission", {"MISSION": mission["MISSION"], "CONNECTION": "udpout:127.0.0.1:9", "TIMEOUT": 1})
    assert "heartbeat" in str(err.value).lower() or "vehicle" in str(err.value).lower()
    assert "Traceback" not in str(err.value)


# ---------------------------------------------------------------- invalid parameters


def check(alg_id: str, params: dict) -> tuple[bool, str]:
    alg = QgsApplication.processingRegistry().createAlgorithmById(alg_id)
    context = QgsProcessingContext()
    return alg.checkParameterValues(params, context)


# beside the mask reach's raster: its upstream end moved 0.5 degrees west, and a launch farther still
FAR_UPSTREAM, FAR_START = {"congaree_long": ((-81.2, 33.76968), (-80.0, 34.5)),
                           STANDIN: ((-71.2, -7.94522), (-70.0, -7.2))}[MASK_REACH]
MASK_LAYER = os.path.splitext(os.path.basename(cases()[MASK_REACH]["file"]))[0]


@pytest.mark.parametrize("change, words", [
    ({"SPACING": -5}, ["Incorrect value for “Line spacing” (SPACING): -5; give a positive line spacing in metres"]),
    ({"SPACING": 0}, ["Incorrect value for “Line spacing” (SPACING): 0"]),
    ({"SPEED": -1}, ["Incorrect value for “Survey speed” (SPEED): -1; give a number above 0 and at most 50 m/s"]),
    ({"METHOD": 17}, ["Incorrect value for “Coverage method” (METHOD): 17; give one of Z-cover (one zig-zag, not "
                      "complete), T-cover"]),
    ({"UPSTREAM": point(FAR_UPSTREAM)}, [f"“Upstream end” (UPSTREAM) ({FAR_UPSTREAM[0]:.6f}, {FAR_UPSTREAM[1]:.6f} in "
                                         f"EPSG:4326) is outside the water layer '{MASK_LAYER}'",
                                         "pick a point on the river"]),
    ({"START": point(FAR_START)}, [f"“Launch point” (START) ({FAR_START[0]:.6f}, {FAR_START[1]:.6f} in EPSG:4326) is "
                                   f"outside the water layer"]),
    ({"DOWNSTREAM": point((FAR_START[0], 95.0))}, [f"“Downstream end” (DOWNSTREAM) ({FAR_START[0]:g}, 95) is not a "
                                                   f"position on Earth"]),
    ({"MISSION": "/tmp/mission.docx"}, ["“Mission file” (MISSION) '/tmp/mission.docx': unknown format '.docx'; use "
                                        "one of .waypoints, .plan"]),
    ({"WATER": "/no/such/mask.tif"}, ["“Water (mask raster or river polygons)” (WATER): cannot open "
                                      "'/no/such/mask.tif' as a raster or polygon layer"]),
    ({"WATER_VALUES": "one"}, ["“Raster values that are water” (WATER_VALUES): 'one' is not a number"]),
    ({"SPACING": None}, ["give the survey's line spacing: “Line spacing” (SPACING) in metres (the sensor's footprint), "
                         "or choose the “Sensor” (SENSOR) that sets it from the depth"]),
    ({"STANDARD": "iho-1b"}, ["“IHO S-44 order” (STANDARD) belongs to a sensor; give “Sensor” (SENSOR) "
                              "singlebeam or multibeam with it"]),
])
def test_invalid_parameters_give_qgis_parameter_errors(plugin, congaree, tmp_path, change, words):
    params = plan_params(congaree, tmp_path)
    params.update(change)
    ok, message = check("rivercover:plan", params)
    if ok:  # QGIS's own checks (ranges, enum, layer) run in processing.run before checkParameterValues
        pytest.fail(f"{change} passed checkParameterValues")
    for word in words:
        assert word in message, message
    assert "--" not in message and "-o " not in message, message
    with pytest.raises(QgsProcessingException) as err:
        run("plan", params)
    text = str(err.value)
    assert "Traceback" not in text
    assert all(word in text for word in words), text
    assert os.listdir(tmp_path) == []


def test_an_end_far_from_the_water_but_inside_the_raster(plugin, congaree, tmp_path):
    # inside the raster's extent, but on land: the core's snapping message comes through as is
    params = plan_params(congaree, tmp_path, UPSTREAM=point(LAND_IN_MASK))
    with pytest.raises(QgsProcessingException, match="upstream end is .* m from the water"):
        run("plan", params)


# ---------------------------------------------------------------- cancellation


def _cancel_after(feedback, seconds: float, stamp: list):
    def go():
        stamp.append(time.monotonic())
        feedback.cancel()

    timer = threading.Timer(seconds, go)
    timer.start()
    return timer


@pytest.fixture(scope="session")
def jurua_full(plugin):
    c = dict(cases()["jurua_2017_full"])
    c["path"] = shared_file(c["file"])
    return c


# How soon a cancel stops the plan (it lands between two Python bytecodes of the core, so inside one long
# C call it waits for that call to return) is measured by bench/bench_qgis_cancel.py, not asserted here.
HANG_GUARD_S = 600  # only so that a cancel that is never seen fails the test instead of hanging it


LONG_PLAN = needs_shared("a plan long enough to cancel in its channel and planner stages: the Jurua's 517 km")


@LONG_PLAN
@pytest.mark.parametrize("after", [0.8, 5.0])
def test_cancelling_a_long_plan_stops_it_and_writes_nothing(plugin, jurua_full, tmp_path, after):
    # 517 km of the Jurua: about 4 s for the channel and 13 s for the M-cover plan, which reports no
    # progress in between; 0.8 s cancels in the channel stage, 5 s in the planner.
    params = plan_params(jurua_full, tmp_path, PASSES=str(tmp_path / "passes.gpkg"),
                         WAYPOINTS=str(tmp_path / "waypoints.gpkg"))
    feedback = QgsProcessingFeedback()
    stamp: list = []
    timer = _cancel_after(feedback, after, stamp)
    try:
        with pytest.raises(QgsProcessingException, match="Cancelled by the user; nothing was written"):
            run("plan", params, feedback=feedback)
    finally:
        timer.cancel()
    assert stamp, "the plan finished before the cancel"
    assert os.listdir(tmp_path) == []


@LONG_PLAN
def test_cancelling_in_a_worker_thread(plugin, jurua_full, tmp_path):
    # the algorithm dialog runs algorithms in a background thread: the cancel must reach that thread
    import processing

    params = plan_params(jurua_full, tmp_path)
    feedback = QgsProcessingFeedback()
    outcome: dict = {}

    def work():
        try:
            context = QgsProcessingContext()
            processing.run("rivercover:plan", params, feedback=feedback, context=context)
            outcome["result"] = "finished"
        except QgsProcessingException as exc:
            outcome["result"] = str(exc)

    worker = threading.Thread(target=work)
    worker.start()
    time.sleep(6.0)  # in the planner, which reports no progress for about 13 s
    feedback.cancel()
    worker.join(timeout=HANG_GUARD_S)
    assert not worker.is_alive()
    assert outcome["result"] == "Cancelled by the user; nothing was written"
    assert os.listdir(tmp_path) == []


def test_cancelled_before_it_starts(plugin, congaree, tmp_path):
    feedback = QgsProcessingFeedback()
    feedback.cancel()
    with pytest.raises(QgsProcessingException, match="Cancelled"):
        run("plan", plan_params(congaree, tmp_path), feedback=feedback)
    assert os.listdir(tmp_path) == []


def test_progress_is_reported(plugin, congaree, tmp_path):
    feedback = QgsProcessingFeedback()
    seen: list = []
    feedback.progressChanged.connect(seen.append)
    run("plan", plan_params(congaree, tmp_path), feedback=feedback)
    assert len(seen) >= 5 and seen == sorted(seen) and seen[-1] == 100


# ---------------------------------------------------------------- styles


def test_loaded_outputs_get_the_plugin_styles(plugin, congaree, tmp_path):
    """A plan split into parts loads its layers styled to be read at a glance: passes by direction, waypoints
    and fences in their part's colour (one category a part, named by its file), waypoints hidden below
    1:25,000 and labelled part:item from 1:10,000 in, the launch and the ends each their marker, no empty
    shallow-water layer without a depth raster; every layer marked as RiverCover's own (never offered as WATER)."""
    import processing

    from qgis_plugin.styles import OUTPUT_PROPERTY

    class Errors(QgsProcessingFeedback):
        seen: list = []

        def reportError(self, error, fatalError=False):  # noqa: N802
            self.seen.append(error)
            super().reportError(error, fatalError)

    project = QgsProject.instance()
    before = set(project.mapLayers())
    feedback = Errors()
    result = processing.runAndLoadResults("rivercover:plan", plan_params(
        congaree, tmp_path, MAX_ITEMS=300, PASSES="TEMPORARY_OUTPUT", WAYPOINTS="TEMPORARY_OUTPUT",
        FENCES="TEMPORARY_OUTPUT", REACH_ENDS="TEMPORARY_OUTPUT", SHALLOW="TEMPORARY_OUTPUT"), feedback=feedback)
    assert feedback.seen == []  # every layer loaded (not "The following layers were not correctly generated")
    processing.runAndLoadResults("rivercover:channel", {
        "WATER": congaree["path"], "UPSTREAM": point(congaree["upstream"]), "DOWNSTREAM": point(congaree["downstream"]),
        "SPACING": congaree["spacing_m"], "CENTRELINE": "TEMPORARY_OUTPUT", "BANKS": "TEMPORARY_OUTPUT",
        "CLUSTERS": "TEMPORARY_OUTPUT", "VERTICES": "TEMPORARY_OUTPUT"})
    new = {layer.name(): layer for lid, layer in project.mapLayers().items() if lid not in before}
    try:
        assert {"Passes (mcover)", "Waypoints (mcover)", "Fences", "Launch and reach ends", "Centreline", "Banks",
                "Width clusters", "Meander vertices"} <= set(new)
        assert "Too shallow to plan" not in new and result["SHALLOW"] is None  # no depth raster: no empty layer
        assert all(layer.customProperty(OUTPUT_PROPERTY) for layer in new.values())
        passes = new["Passes (mcover)"].renderer()
        assert passes.type() == "RuleRenderer"
        expressions = " ".join(rule.filterExpression() for rule in passes.rootRule().children())
        assert "'up'" in expressions and "'down'" in expressions and "'transit'" in expressions
        parts = result["MISSION_COUNT"]
        files = [os.path.basename(f) for f in result["MISSION_FILES"].split(";") if f.endswith(".waypoints")]
        assert parts == len(files) >= 2
        waypoints = new["Waypoints (mcover)"]
        assert waypoints.hasScaleBasedVisibility() and waypoints.minimumScale() == 25000  # hidden when zoomed out
        label = waypoints.labeling().settings()
        assert waypoints.labelsEnabled() and label.fieldName == "label" and label.minimumScale == 10000
        rows_ = rows(waypoints)
        assert all(r["label"] == f"{r['mission']}:{r['item']}" for r in rows_)
        assert {r["file"] for r in rows_} == set(files)
        for layer in (waypoints, new["Fences"]):
            renderer = layer.renderer()
            assert renderer.type() == "categorizedSymbol" and renderer.classAttribute() == "mission"
            assert [c.label() for c in renderer.categories()] == [
                f"part {k}: {name.replace('.waypoints', '.fence') if layer is not waypoints else name}"
                for k, name in enumerate(files, 1)]
            colours = [c.symbol().color().name() for c in renderer.categories()]
            assert len(set(colours)) == parts  # told apart
        ends = new["Launch and reach ends"].renderer()
        assert {c.value() for c in ends.categories()} == {"launch", "upstream end", "downstream end"}
        assert sorted(r["role"] for r in rows(new["Launch and reach ends"])) == ["downstream end", "launch",
                                                                                 "upstream end"]
        centre = new["Centreline"].renderer().symbol().symbolLayer(0)
        assert '"width"' in centre.dataDefinedProperties().property(centre.PropertyStrokeColor).expressionString()
        assert new["Meander vertices"].renderer().type() == "categorizedSymbol"
    finally:
        project.removeMapLayers(list(set(project.mapLayers()) - before))


def test_every_style_file_loads(plugin):
    from qgis_plugin.styles import STYLES, style_path

    geometry = {"passes": "LineString", "waypoints": "Point", "ends": "Point", "centreline": "LineString", "banks": "LineString",
                "clusters": "MultiPolygon", "vertices": "Point", "water": "MultiPolygon", "track": "LineString",
                "soundings": "Point", "report_passes": "LineString", "swath": "MultiPolygon", "gaps": "MultiPolygon",
                "fences": "Polygon", "ties": "LineString", "shallow": "MultiPolygon", "holidays": "MultiPolygon"}
    for name in STYLES:
        layer = QgsVectorLayer(f"{geometry[name]}?crs=EPSG:32617&field=kind:string", name, "memory")
        message, ok = layer.loadNamedStyle(style_path(name))
        assert ok, (name, message)
    waypoints = QgsVectorLayer("Point?crs=EPSG:32617&field=mission:integer&field=item:integer&field=label:string",
                               "w", "memory")
    waypoints.loadNamedStyle(style_path("waypoints"))
    label = waypoints.labeling().settings()
    assert label.fieldName == "label" and label.scaleVisibility and label.minimumScale == 10000  # zoomed in only
    assert waypoints.hasScaleBasedVisibility() and waypoints.minimumScale() == 25000


# ---------------------------------------------------------------- dependencies and layout


def test_dependency_check_names_what_is_missing_and_how_to_install(plugin, monkeypatch):
    from qgis_plugin import bootstrap

    assert bootstrap.missing_dependencies() == []
    fake = bootstrap.REQUIREMENTS + (("rivercover_no_such_module", "no-such-wheel>=1", None, "a test"),)
    monkeypatch.setattr(bootstrap, "REQUIREMENTS", fake)
    message = bootstrap.dependency_problem(refresh=True)
    try:
        assert "rivercover_no_such_module is not importable" in message
        assert 'python -m pip install "no-such-wheel>=1" "numpy<2"' in message  # OSGeo4W shell
        assert "make install-plugin" in message and "Install button" in message  # Debian: the plugin's installer
        assert f"installer.py --packages {bootstrap.PLUGIN_DIR}" in message
        provider = QgsApplication.processingRegistry().providerById("rivercover")
        assert "no-such-wheel" in provider.warningMessage()
        ok, why = check("rivercover:watermask", {"WATER": shared_file(cases()[MASK_REACH]["file"]), "OUTPUT": "memory:"})
        assert not ok and "no-such-wheel" in why
        with pytest.raises(QgsProcessingException, match="no-such-wheel"):
            run("watermask", {"WATER": shared_file(cases()[MASK_REACH]["file"]), "OUTPUT": "memory:"})
    finally:
        monkeypatch.undo()
        assert bootstrap.dependency_problem(refresh=True) is None


def test_shapely_1_is_reported_as_too_old(plugin, monkeypatch):
    import shapely

    from qgis_plugin import bootstrap

    monkeypatch.setattr(shapely, "__version__", "1.8.5")
    try:
        missing = bootstrap.missing_dependencies()
        assert [m[0] for m in missing] == ["shapely"] and "too old" in missing[0][2]
    finally:
        monkeypatch.undo()


def test_the_zip_layout_imports_its_vendored_core(tmp_path):
    """Unzipped dist/rivercover.zip imports rivercover_core from inside itself, not from the repo."""
    zip_path = tmp_path / "rivercover.zip"
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "package_plugin.py"), str(zip_path)], check=True,
                   capture_output=True, timeout=60)
    with zipfile.ZipFile(zip_path) as zf:
        names = zf.namelist()
        zf.extractall(tmp_path / "plugins")
    assert all(n.startswith("rivercover/") for n in names)
    for required in ("rivercover/__init__.py", "rivercover/metadata.txt", "rivercover/resources/icon.svg",
                     "rivercover/resources/styles/passes.qml", "rivercover/algorithms/plan.py",
                     "rivercover/rivercover_core/__init__.py", "rivercover/rivercover_core/coverage/planners/mcover.py",
                     "rivercover/installer.py",
                     "rivercover/rivercover_core/mission/waypoints.py"):
        assert required in names
    assert not any("__pycache__" in n or n.endswith(".pyc") for n in names)
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import rivercover; from rivercover import bootstrap; "
            "core = bootstrap.import_core(); import rivercover_core.coverage.planners as p; "
            "print(core.__file__); print(p.__file__)")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = subprocess.run([sys.executable, "-I", "-c", code, str(tmp_path / "plugins")], capture_output=True,
                         text=True, timeout=60, cwd=str(tmp_path), env=env)
    assert out.returncode == 0, out.stderr
    vendored = str(tmp_path / "plugins" / "rivercover" / "rivercover_core")
    assert all(line.startswith(vendored) for line in out.stdout.split()), out.stdout


# ---------------------------------------------------------------- survey side


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    """A synthetic reach, a plan of it, and the .tlog of a simulated run (tests/simulated_survey.py)."""
    from simulated_survey import boustrophedon_plan, make_reach, simulate_run, write_tlog

    from rivercover_core.views.layers import feature_collection, water_feature
    from rivercover_core.model.plan import plan_to_geojson

    folder = tmp_path_factory.mktemp("survey")
    reach = make_reach()
    plan = boustrophedon_plan(reach)
    run_ = simulate_run(plan, reach, sonar_hz=1.0)
    paths = {"tlog": str(folder / "run.tlog"), "plan": str(folder / "plan.geojson"),
             "water": str(folder / "water.geojson")}
    write_tlog(run_, paths["tlog"])
    with open(paths["plan"], "w") as fh:
        json.dump(plan_to_geojson(plan), fh)
    with open(paths["water"], "w") as fh:
        json.dump(feature_collection([water_feature(reach.river)]), fh)
    ends = reach.river.to_lonlat(np.array([reach.to_xy(5.0, 0.0), reach.to_xy(reach.length - 5.0, 0.0)]))
    return {"reach": reach, "plan_obj": plan, "run": run_, "upstream": ends[0], "downstream": ends[1], **paths}


def test_importlog_track_and_soundings(plugin, survey):
    from rivercover_core.survey.logs import read_log

    expected = read_log(survey["tlog"])
    result = run("importlog", {"LOG": survey["tlog"], "TRACK": "memory:", "SOUNDINGS": "memory:"})
    assert result["TRACK_POINTS"] == len(expected.track) and result["SOUNDING_COUNT"] == len(expected.soundings)
    track = layer_of(result["TRACK"])
    assert track.featureCount() >= 1 and track.crs().authid() == "EPSG:4326"
    assert sum(r["points"] for r in rows(track)) == len(expected.track)
    depths = [r["depth_m"] for r in rows(layer_of(result["SOUNDINGS"]))]
    assert len(depths) == len(expected.soundings)
    assert min(depths) == pytest.approx(result["DEPTH_MIN_M"], abs=1e-3)


def test_report_planned_versus_flown(plugin, survey):
    result = run("report", {"PLAN": survey["plan"], "LOG": survey["tlog"], "WATER": survey["water"],
                            "PASSES": "memory:", "SWATH": "memory:", "GAPS": "memory:"})
    assert result["PASSES_PLANNED"] == len(survey["plan_obj"].passes) == result["PASSES_FLOWN"]
    assert result["COVERAGE"] > 0.9 and 0 < result["WATER_COVERAGE"] <= 1
    sigma = survey["run"].gps_sigma  # GPS noise: |cross-track error| is half-normal, 95% below 1.96 sigma
    assert result["CROSS_TRACK_P95_M"] == pytest.approx(1.96 * sigma, rel=0.2)
    passes = rows(layer_of(result["PASSES"]))
    assert len(passes) == result["PASSES_PLANNED"] and all(r["completion"] > 0.95 for r in passes)
    assert all(r["cross_track_rms_m"] == pytest.approx(sigma, rel=0.2) for r in passes)
    assert layer_of(result["SWATH"]).featureCount() == 1
    assert sum(r["area_m2"] for r in rows(layer_of(result["GAPS"]))) == pytest.approx(result["GAP_AREA_M2"], abs=1)


def test_resume_a_run_stopped_at_40_percent(plugin, congaree, tmp_path):
    """The Congaree M-cover run stopped after 40% of its time: the rest mission and the flown part
    together cover the reach, the same as the core's rest."""
    from simulated_survey import FlatBed, simulate_run, stopped_after, write_tlog

    from rivercover_core.model.plan import plan_to_geojson
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.river import load_river
    from rivercover_core.model.channel import build_channel

    channel = build_channel(load_river(congaree["path"]), congaree["upstream"], congaree["downstream"])
    plan = make_plan(channel, "mcover", congaree["spacing_m"], start_lonlat=congaree["start"])
    write_tlog(stopped_after(simulate_run(plan, FlatBed(), gps_hz=2.0, sonar_hz=1.0), 0.4 * plan.length / 1.5),
               str(tmp_path / "run.tlog"))
    (tmp_path / "plan.geojson").write_text(json.dumps(plan_to_geojson(plan)))
    result = run("resume", {"PLAN": str(tmp_path / "plan.geojson"), "LOG": str(tmp_path / "run.tlog"),
                            "WATER": congaree["path"], "UPSTREAM": point(congaree["upstream"]),
                            "DOWNSTREAM": point(congaree["downstream"]), "MISSION": str(tmp_path / "rest.plan"),
                            "REST": "memory:"})
    assert result["UNION_COVERAGE"] >= 0.96 and result["FLOWN_COVERAGE"] < 0.6
    assert result["MISSION_FILES"].split(";") == [str(tmp_path / f"rest.{ext}") for ext in ("plan", "fence", "rally")]
    doc = json.loads((tmp_path / "rest.plan").read_text())
    assert doc["fileType"] == "Plan" and any(p["inclusion"] for p in doc["geoFence"]["polygons"])
    legs = rows(layer_of(result["REST"]))
    assert len({r["pass_id"] for r in legs if r["kind"] == "survey"}) == result["PASSES_LEFT"] > 0


def test_depthmap_writes_a_two_band_geotiff(plugin, survey, tmp_path):
    out = str(tmp_path / "depth.tif")
    result = run("depthmap", {"LOG": survey["tlog"], "WATER": survey["water"], "DRAFT": survey["run"].draft,
                              "RESOLUTION": 4.0, "FIT_SOUNDINGS": 200, "OUTPUT": out})
    assert result["OUTPUT"] == out
    layer = QgsRasterLayer(out, "depth")
    assert layer.isValid() and layer.bandCount() == 2 and layer.crs().authid() == "EPSG:32617"
    assert result["SOUNDINGS_USED"] > 500 and result["WATER_CELLS"] > 100
    assert result["HOLDOUT_RMSE_M"] < 0.5
    true_depth = survey["run"].sonar_true_depth
    assert result["DEPTH_MAX_M"] == pytest.approx(true_depth.max(), abs=0.6)


def test_cancelling_a_depth_map_during_the_kernel_fit(plugin, survey, tmp_path):

    class CancelInsideTheFit(QgsProcessingFeedback):
        """Cancels at the third optimiser step of the depth model's fit."""

        def __init__(self):
            super().__init__()
            self.fitting, self.steps, self.stamp = False, 0, []

        def setProgressText(self, text):
            super().setProgressText(text)
            self.fitting = "fitting the depth model" in text

        def setProgress(self, value):
            super().setProgress(value)
            if self.fitting:
                self.steps += 1
                if self.steps == 3:
                    self.stamp.append(time.monotonic())
                    self.cancel()

    feedback = CancelInsideTheFit()
    with pytest.raises(QgsProcessingException, match="Cancelled"):
        run("depthmap", {"LOG": survey["tlog"], "WATER": survey["water"], "OUTPUT": str(tmp_path / "d.tif")},
            feedback=feedback)
    assert feedback.stamp  # cancelled inside the fit, not after it
    assert not os.listdir(tmp_path)


def test_depthmap_needs_both_ends_or_neither(plugin, survey, tmp_path):
    params = {"LOG": survey["tlog"], "WATER": survey["water"], "UPSTREAM": point(survey["upstream"]),
              "OUTPUT": str(tmp_path / "depth.tif")}
    with pytest.raises(QgsProcessingException, match=r"give both “Upstream end” \(UPSTREAM\) and “Downstream end” "
                                                     r"\(DOWNSTREAM\)"):
        run("depthmap", params)
    assert not os.listdir(tmp_path)


def test_simulate_a_saved_plan(plugin, congaree, tmp_path):
    planned = run("plan", plan_params(congaree, tmp_path, MISSION=str(tmp_path / "plan.geojson")))
    result = run("simulate", {"PLAN": planned["MISSION"], "WATER": congaree["path"],
                              "UPSTREAM": point(congaree["upstream"]), "DOWNSTREAM": point(congaree["downstream"]),
                              "VEHICLE_SPEED": 1.5, "LEGS": "memory:"})
    assert result["TIME_S"] == pytest.approx(planned["SURVEY_TIME_S"], rel=1e-3)
    assert result["FEASIBLE"] is planned["FEASIBLE"]
    assert result["TRAVEL_S"] + result["TURN_S"] == pytest.approx(result["TIME_S"], rel=1e-3)
    legs = rows(layer_of(result["LEGS"]))
    assert len(legs) == planned["PASS_COUNT"] + sum(1 for r in legs if r["kind"] == "transit")

    def mean_current(direction):
        chosen = [r for r in legs if r["direction"] == direction]
        return sum(r["current_along_m_s"] * r["length_m"] for r in chosen) / sum(r["length_m"] for r in chosen)

    # against the boat upstream, with it downstream (0.5 m/s mean current)
    assert -0.6 < mean_current("up") < -0.4 and 0.4 < mean_current("down") < 0.65
    faster = run("simulate", {"PLAN": planned["MISSION"], "WATER": congaree["path"],
                              "UPSTREAM": point(congaree["upstream"]), "DOWNSTREAM": point(congaree["downstream"]),
                              "VEHICLE_SPEED": 3.0})
    assert faster["TIME_S"] < result["TIME_S"]


def test_simulate_and_report_take_the_mission_file_that_flew(plugin, congaree, tmp_path):
    planned = run("plan", plan_params(congaree, tmp_path, MISSION=str(tmp_path / "plan.geojson")))
    mission = run("plan", plan_params(congaree, tmp_path, MISSION=str(tmp_path / "mission.plan"), MAX_ITEMS=5000))
    reach = {"WATER": congaree["path"], "UPSTREAM": point(congaree["upstream"]),
             "DOWNSTREAM": point(congaree["downstream"]), "SPEED": 1.5}
    saved = run("simulate", {"PLAN": planned["MISSION"], **reach})
    flown = run("simulate", {"PLAN": mission["MISSION"], "SPACING": congaree["spacing_m"], **reach})
    assert flown["LENGTH_M"] == pytest.approx(saved["LENGTH_M"], rel=1e-3)  # the mission: the route thinned to 1 m
    assert flown["TIME_S"] == pytest.approx(saved["TIME_S"], rel=0.01)
    carried = run("simulate", {"PLAN": mission["MISSION"], **reach})  # the plan it carries: no spacing needed
    assert carried["TIME_S"] == pytest.approx(flown["TIME_S"], rel=0.01)
    doc = json.load(open(mission["MISSION"]))
    del doc["rivercover"]  # as another planner writes it
    other = str(tmp_path / "other.plan")
    json.dump(doc, open(other, "w"))
    with pytest.raises(QgsProcessingException, match="carries no line spacing"):
        run("simulate", {"PLAN": other, **reach})
