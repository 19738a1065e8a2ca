"""The installed plugin zip through qgis_process (QGIS 3.22 from Debian): enable, list, run.

dist/rivercover.zip is built, unzipped into a temporary plugins folder (QGIS_PLUGINPATH) with a
temporary HOME, enabled with `qgis_process.bin plugins enable rivercover`, then run on the command
line. Debian's /usr/bin/qgis_process wrapper passes --noversioncheck, which 3.22 rejects, so the
binary is called directly.

QGIS embeds Debian's /usr/bin/python3, which has no shapely 2, OpenCV or pymavlink; the venv's
site-packages provide them through PYTHONPATH -- all but pip's pyproj, whose bundled PROJ aborts a
QGIS executable (std::bad_alloc) because QGIS's own libproj is already loaded: Debian's
python3-pyproj is used inside QGIS instead (see bootstrap.pyproj_clash and the test below).
"""
from __future__ import annotations

import json
import re
import os

import numpy as np
import pytest

pytestmark = pytest.mark.qgis

from conftest import MASK_REACH, STANDIN, cases, shared_file  # noqa: E402
from qgis_install import QGIS_PROCESS, Installed, install, venv_site_packages  # noqa: E402

ALGORITHMS = ("watermask", "waterimage", "channel", "plan", "exportmission", "uploadmission")
SURVEY_ALGORITHMS = ("simulate", "importlog", "report", "resume", "depthmap", "qa", "infill")

if not os.path.exists(QGIS_PROCESS):  # pragma: no cover - depends on the machine
    pytest.skip(f"{QGIS_PROCESS} not found; install QGIS 3.22 (make qgis: apt-get install qgis python3-qgis "
                f"qgis-providers)", allow_module_level=True)


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Installed:
    return install(str(tmp_path_factory.mktemp("qgis-process")))


@pytest.fixture(scope="module")
def congaree():
    """The mask reach (the Congaree, or the stand-in without ../shared)."""
    c = dict(cases()[MASK_REACH])
    c["path"] = shared_file(c["file"])
    return c


def point(lonlat) -> str:
    return f"{lonlat[0]},{lonlat[1]} [EPSG:4326]"


def plan_args(c, folder: str, **changes) -> list[str]:
    params = {"WATER": c["path"], "UPSTREAM": point(c["upstream"]), "DOWNSTREAM": point(c["downstream"]),
              "START": point(c["start"]), "SPACING": c["spacing_m"], "METHOD": "mcover", "SPEED": 1.5, "MAX_ITEMS": 1000,
              "MISSION": os.path.join(folder, "mission.waypoints"), "PASSES": os.path.join(folder, "passes.gpkg"),
              "WAYPOINTS": os.path.join(folder, "waypoints.gpkg")}
    params.update(changes)
    return [f"{k}={v}" for k, v in params.items()]


# ---------------------------------------------------------------- tests


def test_plugins_enable_and_list_show_every_algorithm(installed):
    listed = installed.run("plugins")
    assert "* rivercover" in listed.stdout, listed.stdout  # enabled, with a Processing provider
    out = installed.run("list")
    assert out.returncode == 0, out.stderr
    assert "RiverCover" in out.stdout
    for name in ALGORITHMS:
        assert f"rivercover:{name}" in out.stdout, name
    for name in SURVEY_ALGORITHMS:
        assert f"rivercover:{name}" in out.stdout, name
    assert "cannot run" not in out.stdout + out.stderr  # every dependency imports


def test_help_lists_a_parameter_for_every_plan_option(installed):
    """`qgis_process help rivercover:plan` against the one option table the CLI is built from too."""
    from rivercover_core.options import PLAN

    out = installed.run("help", "rivercover:plan")
    assert out.returncode == 0, out.stderr
    listed = set(re.findall(r"^([A-Z][A-Z0-9_]+): ", out.stdout, re.M))
    assert {o.qgis for o in PLAN if not o.cli_only} <= listed, out.stdout
    assert "optimal" in out.stdout and "(default 500 m)" in out.stdout


@pytest.mark.parametrize("command, algorithm, table", [
    ("importlog", "importlog", "IMPORTLOG"), ("report", "report", "REPORT"), ("depth", "depthmap", "DEPTH"),
    ("export", "exportmission", "EXPORT"), ("upload", "uploadmission", "UPLOAD"), ("qa", "qa", "QA"),
    ("infill", "infill", "INFILL")])
def test_help_of_the_other_commands_lists_their_options_with_the_defaults(installed, command, algorithm, table):
    """`qgis_process help rivercover:NAME` lists every option of the command's table that is not cli_only,
    with the table's default in its help text."""
    from rivercover_core import options

    out = installed.run("help", f"rivercover:{algorithm}")
    assert out.returncode == 0, out.stderr
    blocks = dict(re.findall(r"^([A-Z][A-Z0-9_]+): (.*?)(?=^[A-Z][A-Z0-9_]+: |^-{5,}|\Z)", out.stdout, re.M | re.S))
    shared = [o for o in getattr(options, table) if not o.cli_only]
    assert {o.qgis for o in shared} <= set(blocks), out.stdout
    for option in shared:  # the help QGIS 3.22 prints has no default value: the one the table gives is in the text
        assert option.describe_default() in blocks[option.qgis], (option.qgis, blocks[option.qgis])
        if option.kind != "output":  # an output's block in the help is its layer, without the parameter's help
            assert option.caption in blocks[option.qgis]  # the dialog's label, not a command-line flag
            assert not re.search(r"(?<![\w-])--[a-z]", blocks[option.qgis]), blocks[option.qgis]


def test_run_plan_on_the_command_line(installed, congaree, tmp_path):
    import pyogrio
    from pymavlink import mavwp

    from rivercover_core.model.channel import build_channel
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.river import load_river

    out = installed.run("run", "rivercover:plan", "--json", "--", *plan_args(congaree, str(tmp_path)))
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    doc = json.loads(out.stdout)
    results = doc["results"]
    for key in ("PATH_LENGTH_M", "SURVEY_TIME_S", "COVERAGE", "PASS_COUNT", "WAYPOINT_COUNT"):
        assert isinstance(results[key], (int, float)), key
    assert results["METHOD_NAME"] == "mcover"
    assert 0.95 < results["COVERAGE"] <= 1.0

    # the same numbers as the core in this (pip pyproj) Python: QGIS's Debian pyproj transforms alike
    river = load_river(congaree["path"])
    channel = build_channel(river, congaree["upstream"], congaree["downstream"])
    plan = make_plan(channel, "mcover", congaree["spacing_m"], start_lonlat=congaree["start"])
    assert results["PATH_LENGTH_M"] == pytest.approx(plan.length, rel=1e-6)
    assert results["PASS_COUNT"] == len(plan.passes)

    mission = results["MISSION"]
    assert mission == str(tmp_path / "mission.waypoints") and results["MISSION_FILES"].split(";")[0] == mission  # then its .fence, .rally
    loader = mavwp.MAVWPLoader()
    count = loader.load(mission)
    assert count == loader.count() > results["WAYPOINT_COUNT"]
    lat, lon = congaree["start"][1], congaree["start"][0]
    assert abs(loader.wp(0).x - lat) < 1e-3 and abs(loader.wp(0).y - lon) < 1e-3  # home: the launch point
    assert pyogrio.read_info(results["PASSES"])["features"] == len(plan.legs)
    assert pyogrio.read_info(results["WAYPOINTS"])["features"] == results["WAYPOINT_COUNT"]


def test_plan_with_tie_lines_writes_them_as_a_layer(installed, congaree, tmp_path):
    import pyogrio

    ties = str(tmp_path / "ties.gpkg")
    out = installed.run("run", "rivercover:plan", "--json", "--",
                        *plan_args(congaree, str(tmp_path), SPACING=28, TIE_SPACING=150, TIES=ties,
                                  FIXED_PASSES=4))
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    results = json.loads(out.stdout)["results"]
    assert 15.5e3 + 2.5e3 < results["PATH_LENGTH_M"] < 18e3 + 6e3  # --passes 4 (15.5-18 km) and the ties
    _, _, _, table = pyogrio.raw.read(results["TIES"], read_geometry=False)
    names, s_m, length_m = table[0].tolist(), np.asarray(table[1]), np.asarray(table[2])
    ties_measured = {"congaree_long": 28, STANDIN: 31}[MASK_REACH]  # 4.1 km and 4.5 km at 150 m
    assert names == [f"TIE_{k:03d}" for k in range(1, ties_measured + 1)]
    assert (length_m > 50).all() and np.diff(np.sort(s_m)).max() <= 165.0


FAR = {"congaree_long": (-81.3, 33.7), STANDIN: (-71.3, -7.9)}[MASK_REACH]  # beside the mask reach's raster


@pytest.mark.parametrize("change, words", [
    ({"SPACING": -5}, ["Incorrect value for “Line spacing” (SPACING): '-5'"]),
    ({"UPSTREAM": point(FAR)}, [f"“Upstream end” (UPSTREAM) ({FAR[0]:.6f}, {FAR[1]:.6f} in EPSG:4326) is outside "
                                "the water layer"]),
    ({"METHOD": 9}, ["Incorrect value for “Coverage method” (METHOD): '9'; give one of"]),
    ({"MISSION": "/tmp/mission.exe"}, ["“Mission file” (MISSION) '/tmp/mission.exe': unknown format '.exe'; use one "
                                       "of .waypoints"]),
    ({"WATER": "/no/such/mask.tif"}, ["“Water (mask raster or river polygons)” (WATER): cannot open"]),
])
def test_invalid_parameters_are_qgis_parameter_errors(installed, congaree, tmp_path, change, words):
    out = installed.run("run", "rivercover:plan", "--", *plan_args(congaree, str(tmp_path), **change))
    text = out.stdout + out.stderr
    assert out.returncode != 0
    assert "An error was encountered while checking parameter values" in text, text
    assert "Traceback" not in text, text
    for word in words:
        assert word in text, text
    assert text.count(words[0]) == 1, text  # once: not three times (the log, the error, the exception)
    assert not re.search(r"(?<![\w-])--[a-z]", text.replace("--json", "")), text
    assert not (tmp_path / "mission.waypoints").exists()


def test_missing_dependencies_are_reported_and_the_provider_still_loads(installed, congaree, tmp_path):
    # Debian's own python3 alone: no shapely 2, cv2 or pymavlink
    env = installed.env_with(PYTHONPATH=None)
    listed = installed.run("list", env=env)
    assert listed.returncode == 0
    for name in ALGORITHMS:
        assert f"rivercover:{name}" in listed.stdout
    out = installed.run("run", "rivercover:watermask", "--", f"WATER={congaree['path']}",
                        f"OUTPUT={tmp_path / 'w.gpkg'}", env=env)
    text = out.stdout + out.stderr
    assert out.returncode != 0 and "Traceback" not in text
    assert "shapely" in text and "pymavlink" in text
    assert 'python -m pip install "shapely>=2"' in text  # OSGeo4W shell
    assert "make install-plugin" in text and "installer.py --packages" in text  # Debian: into vendor/
    assert not (tmp_path / "w.gpkg").exists()


def test_a_pip_pyproj_inside_qgis_is_reported_instead_of_aborting_qgis(installed):
    env = installed.env_with(PYTHONPATH=venv_site_packages())  # pip's pyproj first on the path
    out = installed.run("list", env=env)
    assert out.returncode == 0, out.stderr[-2000:]  # without the check: SIGABRT, std::bad_alloc
    text = out.stdout + out.stderr
    assert "rivercover:plan" in out.stdout
    assert "pyproj" in text and "its own PROJ" in text and "python3-pyproj" in text


def test_run_plan_with_a_multibeam_and_a_depth_raster_gives_the_shallow_layer(installed, congaree, tmp_path):
    """The sensor options reach QGIS from the option table; SHALLOW holds the water under MIN_DEPTH."""
    import pyogrio

    depth = shared_file(congaree["depth_raster_synthetic"])
    args = [a for a in plan_args(congaree, str(tmp_path), METHOD="lcover", SENSOR="multibeam", SWATH_ANGLE=120,
                                 DEPTH_RASTER=depth, MIN_DEPTH=1.5, SHALLOW=str(tmp_path / "shallow.gpkg"))
            if not a.startswith("SPACING=")]
    out = installed.run("run", "rivercover:plan", "--json", "--", *args)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    results = json.loads(out.stdout)["results"]
    meta, _, geometry, values = pyogrio.raw.read(results["SHALLOW"])
    shallow = dict(zip(meta["fields"], values))
    assert len(geometry) == 1
    # 9.2% of the Congaree's reach, as the CLI says; 7.5% of the stand-in's
    assert shallow["area_m2"][0] == pytest.approx({"congaree_long": 41_311, STANDIN: 34_857}[MASK_REACH], rel=0.01)
    assert shallow["min_depth_m"][0] == 1.5
