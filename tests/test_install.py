"""The plugin installed as a user installs it: the README's QGIS section, run as written.

A fresh HOME (a temporary folder), no PYTHONPATH and no venv: `make install-plugin` from the clone
(pip's cache of the real HOME is allowed), then the README's `qgis_process.bin` lines and its PyQGIS
script with QGIS's own /usr/bin/python3, in a folder holding the Congaree mask. Also: a clashing
shapely (2.2, GEOS 3.14) first on QGIS's path, and the installer's bad input (no QGIS, no write
access, no package registry): one line, exit 2, nothing installed.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys

import pytest

pytestmark = pytest.mark.qgis

from conftest import MASK_REACH, ROOT, cases, needs_shared, shared_file  # noqa: E402

QGIS_PROCESS = "/usr/bin/qgis_process.bin"
QGIS_PYTHON = "/usr/bin/python3"
ALGORITHMS = ("watermask", "channel", "plan", "exportmission", "uploadmission", "simulate", "importlog", "report",
              "depthmap")
INSTALL_TIMEOUT = 1200
RUN_TIMEOUT = 300

if not os.path.exists(QGIS_PROCESS):  # pragma: no cover - depends on the machine
    pytest.skip(f"{QGIS_PROCESS} not found; install QGIS 3.22 (make qgis)", allow_module_level=True)


def pip_cache() -> str:
    return os.environ.get("PIP_CACHE_DIR") or os.path.join(os.path.expanduser("~"), ".cache", "pip")


def user_env(home: str, **changes) -> dict:
    """A new user's shell: HOME, no PYTHONPATH, no venv on PATH, pip's cache of the real HOME."""
    venv_bin = os.path.dirname(sys.executable)
    path = os.pathsep.join(p for p in os.environ.get("PATH", "").split(os.pathsep) if p and p != venv_bin)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("QGIS", "PYTHON", "VIRTUAL_ENV", "PIP_"))}
    runtime = os.path.join(home, ".xdg-runtime")
    os.makedirs(runtime, mode=0o700, exist_ok=True)
    env.update(HOME=home, PATH=path, XDG_RUNTIME_DIR=runtime, QT_QPA_PLATFORM="offscreen", PIP_CACHE_DIR=pip_cache())
    env.update({k: v for k, v in changes.items() if v is not None})
    for key in [k for k, v in changes.items() if v is None]:
        env.pop(key, None)
    return env


def bash(line: str, cwd: str, env: dict, timeout: float = RUN_TIMEOUT) -> subprocess.CompletedProcess:
    return subprocess.run(["bash", "-c", line], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)


def readme_qgis_blocks() -> tuple[list[str], str]:
    """The shell lines (continuations joined) and the Python script of README.md's QGIS section."""
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    section = re.search(r"^## QGIS\n(.*?)(?=^## )", text, flags=re.S | re.M).group(1)
    shell = "\n".join(re.findall(r"```sh\n(.*?)```", section, flags=re.S)).replace("\\\n", " ")
    lines = [ln.strip() for ln in shell.splitlines() if ln.strip() and not ln.strip().startswith("#")]
    python = re.findall(r"```python\n(.*?)```", section, flags=re.S)
    assert len(python) == 1, "the README's QGIS section has one PyQGIS script"
    return lines, python[0]


def profile_of(home: str) -> str:
    return os.path.join(home, ".local", "share", "QGIS", "QGIS3", "profiles", "default")


README_LINES = needs_shared("the README's qgis_process and PyQGIS lines plan the Congaree mask by its name and ends")


@pytest.fixture(scope="module")
def congaree():
    c = dict(cases()[MASK_REACH])
    c["path"] = shared_file(c["file"])
    return c


@pytest.fixture(scope="module")
def user(tmp_path_factory, congaree):
    """A new user who ran the README's install line: (home, work folder with the mask, env, README lines)."""
    home = str(tmp_path_factory.mktemp("home"))
    work = str(tmp_path_factory.mktemp("work"))
    shutil.copy(congaree["path"], work)
    env = user_env(home)
    lines, script = readme_qgis_blocks()
    install = [ln for ln in lines if ln.startswith("make ")]
    assert install == ["make install-plugin"], lines
    out = bash(install[0], ROOT, env, INSTALL_TIMEOUT)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return {"home": home, "work": work, "env": env, "lines": lines, "script": script, "install": out}


def core_plan(c):
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.river import load_river
    from rivercover_core.model.channel import build_channel

    channel = build_channel(load_river(c["path"]), c["upstream"], c["downstream"])
    return make_plan(channel, "mcover", c["spacing_m"], start_lonlat=c["start"])


def assert_mission_loads(path: str, c) -> int:
    from pymavlink import mavwp

    loader = mavwp.MAVWPLoader()
    count = loader.load(path)
    assert count == loader.count() > 100
    assert abs(loader.wp(0).x - c["start"][1]) < 1e-6 and abs(loader.wp(0).y - c["start"][0]) < 1e-6  # home
    return count


# ---------------------------------------------------------------- installed as the README says


def test_make_install_plugin_fills_the_profile_and_the_vendor_folder(user):
    plugin = os.path.join(profile_of(user["home"]), "python", "plugins", "rivercover")
    vendor = os.path.join(plugin, "vendor")
    assert os.path.isfile(os.path.join(plugin, "metadata.txt")) and os.path.isdir(os.path.join(plugin, "rivercover_core"))
    assert os.path.isdir(os.path.join(vendor, "shapely-2.0.6.dist-info"))  # its GEOS is QGIS's 3.11
    assert not [n for n in os.listdir(vendor) if n.startswith("pyproj")]  # the distribution's pyproj stays
    ini = open(os.path.join(profile_of(user["home"]), "QGIS", "QGIS3.ini"), encoding="utf-8").read()
    assert "[PythonPlugins]\nrivercover=true" in ini
    leftovers = [n for n in os.listdir(os.path.dirname(plugin)) if n.startswith(".")]
    assert leftovers == []
    assert "shapely==2.0.6" in user["install"].stdout


@README_LINES
def test_readme_qgis_process_lines_list_and_plan(user, congaree):
    runs = [ln for ln in user["lines"] if ln.startswith("qgis_process.bin")]
    assert [ln.split()[1] for ln in runs] == ["plugins", "list", "run"], runs
    plugins, listed, planned = (bash(ln, user["work"], user["env"]) for ln in runs)
    assert "* rivercover" in plugins.stdout, plugins.stdout + plugins.stderr
    assert listed.returncode == 0
    for name in ALGORITHMS:
        assert f"rivercover:{name}" in listed.stdout, name
    assert "cannot run" not in listed.stdout + listed.stderr  # every package imports and passes the self-test
    assert planned.returncode == 0, planned.stdout[-3000:] + planned.stderr[-3000:]
    results = json.loads(planned.stdout)["results"]
    plan = core_plan(congaree)  # the venv's pinned packages; QGIS used Debian's numpy, scipy, pyproj and vendor/
    assert results["PATH_LENGTH_M"] == pytest.approx(plan.length, rel=1e-6)
    assert results["METHOD_NAME"] == "mcover" and results["COVERAGE"] > 0.98
    mission = os.path.join(user["work"], "mission.waypoints")
    assert os.path.join(user["work"], results["MISSION"]) == mission
    assert assert_mission_loads(mission, congaree) > results["WAYPOINT_COUNT"]


@README_LINES
def test_readme_pyqgis_script_runs_processing_in_qgis_python(user, congaree):
    script = os.path.join(user["work"], "plan_pyqgis.py")
    with open(script, "w", encoding="utf-8") as fh:
        fh.write(user["script"])
    out = subprocess.run([QGIS_PYTHON, script], cwd=user["work"], env=user["env"], capture_output=True, text=True,
                         timeout=RUN_TIMEOUT)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    length, mission = out.stdout.split()[-2:]
    assert float(length) == pytest.approx(core_plan(congaree).length, rel=1e-6)
    assert assert_mission_loads(os.path.join(user["work"], mission), congaree) > 100


# ---------------------------------------------------------------- a clashing shapely on QGIS's path


@pytest.fixture(scope="module")
def shapely_2_2(tmp_path_factory):
    target = str(tmp_path_factory.mktemp("shapely22"))
    out = subprocess.run([QGIS_PYTHON, "-m", "pip", "install", "-q", "--no-deps", "--target", target, "shapely==2.2.0"],
                         capture_output=True, text=True, timeout=INSTALL_TIMEOUT,
                         env=dict(os.environ, PIP_CACHE_DIR=pip_cache()))
    if out.returncode != 0:  # pragma: no cover - needs PyPI or the cache
        pytest.skip(f"could not pip-install shapely 2.2.0 ({out.stderr.strip()[-300:]})")
    return target


def plan_line(user) -> str:
    return next(ln for ln in user["lines"] if ln.startswith("qgis_process.bin run rivercover:plan"))


@README_LINES
def test_vendored_shapely_wins_over_a_clashing_one_on_the_path(user, congaree, shapely_2_2, tmp_path):
    env = dict(user["env"], PYTHONPATH=shapely_2_2)
    out = bash(plan_line(user).replace("mission.waypoints", str(tmp_path / "m.waypoints")), user["work"], env)
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    assert json.loads(out.stdout)["results"]["PATH_LENGTH_M"] == pytest.approx(core_plan(congaree).length, rel=1e-6)


def test_a_clashing_shapely_is_named_with_its_fix_and_no_river_is_reported(user, congaree, shapely_2_2, tmp_path):
    # the zip installed by hand (no vendor/), the other packages from the vendor folder, shapely 2.2 first
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    installed = os.path.join(profile_of(user["home"]), "python", "plugins", "rivercover")
    shutil.copytree(installed, plugins / "rivercover", ignore=shutil.ignore_patterns("vendor"))
    others = tmp_path / "others"
    shutil.copytree(os.path.join(installed, "vendor"), others, ignore=shutil.ignore_patterns("shapely*"))
    env = user_env(str(tmp_path / "home"), QGIS_PLUGINPATH=str(plugins), PYTHONPATH=f"{shapely_2_2}:{others}")
    assert bash("qgis_process.bin plugins enable rivercover", user["work"], env).returncode == 0
    mission = tmp_path / "m.waypoints"
    out = bash(plan_line(user).replace("mission.waypoints", str(mission)), user["work"], env)
    text = out.stdout + out.stderr
    assert out.returncode != 0 and "Traceback" not in text
    assert "shapely 2.2.0" in text and "GEOS 3.14 but QGIS runs GEOS 3.11" in text, text[-2000:]
    assert "make install-plugin" in text and "Install button" in text
    assert "km²" not in text and "too small" not in text  # no "water: 0.460 km²", no "water too small to trace"
    assert not mission.exists()


# ---------------------------------------------------------------- the installer's bad input


def run_install(tmp_path, **changes) -> subprocess.CompletedProcess:
    env = user_env(str(tmp_path / "home"), **changes)
    return bash("make install-plugin", ROOT, env, INSTALL_TIMEOUT)


def installer_lines(out: subprocess.CompletedProcess) -> list[str]:
    return [ln for ln in out.stderr.splitlines() if ln.startswith("install-plugin:")]


def assert_nothing_installed(profile: str) -> None:
    plugins = os.path.join(profile, "python", "plugins")
    assert not os.path.exists(os.path.join(plugins, "rivercover"))
    assert not os.path.isdir(plugins) or os.listdir(plugins) == []
    assert not os.path.exists(os.path.join(profile, "QGIS", "QGIS3.ini"))


def test_no_qgis_is_one_line_and_exit_2(tmp_path):
    out = run_install(tmp_path, QGIS_PROCESS=str(tmp_path / "no-qgis" / "qgis_process.bin"))
    assert out.returncode == 2
    assert installer_lines(out) == [installer_lines(out)[0]] and "QGIS not found" in installer_lines(out)[0]
    assert "sudo apt install qgis" in installer_lines(out)[0] and "Traceback" not in out.stderr
    assert_nothing_installed(profile_of(str(tmp_path / "home")))


def test_no_write_access_to_the_profile_is_one_line_and_exit_2(tmp_path):
    locked = tmp_path / "locked"
    if os.geteuid() == 0:  # root writes anywhere: a profile below a plain file cannot be made either
        locked.write_text("not a folder")
    else:
        locked.mkdir(mode=0o500)
    out = run_install(tmp_path, QGIS_PROFILE_DIR=str(locked / "profile"))
    assert out.returncode == 2
    lines = installer_lines(out)
    assert len(lines) == 1 and "no write access to the QGIS profile's plugin folder" in lines[0], out.stderr
    assert "QGIS_PROFILE_DIR" in lines[0] and "Traceback" not in out.stderr


def test_no_package_registry_is_one_line_exit_2_and_nothing_installed(tmp_path):
    profile = tmp_path / "profile"
    out = run_install(tmp_path, QGIS_PROFILE_DIR=str(profile), PIP_INDEX_URL="http://127.0.0.1:9/simple",
                      PIP_NO_CACHE_DIR="1")
    assert out.returncode == 2
    lines = installer_lines(out)
    assert len(lines) == 1 and lines[0].startswith("install-plugin: no package registry reachable"), out.stderr
    assert "http://127.0.0.1:9/simple" in lines[0] and "Traceback" not in out.stderr
    assert_nothing_installed(str(profile))


# ---------------------------------------------------------------- the Install button in QGIS desktop

DESKTOP_SCRIPT = '''
import json, os, traceback
from qgis.PyQt.QtCore import QTimer
from qgis.PyQt.QtWidgets import QPushButton
from qgis.core import QgsApplication
import qgis.utils

OUT = os.environ["RC_OUT"]
result = {"polls": 0}
bar = qgis.utils.iface.messageBar()


def texts():
    return [w.text() for w in bar.items()] if hasattr(bar, "items") else []


def finish():
    result["after"] = texts()
    with open(OUT, "w") as fh:
        json.dump(result, fh, indent=1)
    QgsApplication.exit(0)


def wait():
    result["polls"] += 1
    plugin = qgis.utils.plugins["rivercover"]
    if plugin.install_task is None or result["polls"] > 600:
        QTimer.singleShot(200, finish)
    else:
        QTimer.singleShot(500, wait)


def click():
    result["before"] = texts()
    buttons = [b for w in bar.items() for b in w.findChildren(QPushButton, "rivercoverInstallButton")]
    result["buttons"] = len(buttons)
    if buttons:
        buttons[0].click()
    QTimer.singleShot(500, wait if buttons else finish)


def click_or_report():
    try:
        click()
    except Exception:
        result["error"] = traceback.format_exc()
        QTimer.singleShot(100, finish)


QTimer.singleShot(1500, click_or_report)
'''


def test_the_install_button_in_qgis_fills_the_vendor_folder_and_asks_for_a_restart(user, tmp_path):
    if shutil.which("xvfb-run") is None or shutil.which("qgis") is None:  # pragma: no cover
        pytest.skip("xvfb-run or qgis not found (make qgis)")
    plugins = tmp_path / "plugins"
    installed = os.path.join(profile_of(user["home"]), "python", "plugins", "rivercover")
    shutil.copytree(installed, plugins / "rivercover", ignore=shutil.ignore_patterns("vendor"))  # the bare zip
    profiles = tmp_path / "profiles"
    ini = profiles / "profiles" / "default" / "QGIS" / "QGIS3.ini"
    ini.parent.mkdir(parents=True)
    ini.write_text("[PythonPlugins]\nrivercover=true\n\n[qgis]\ncheckVersion=false\nshowTips322=false\n")
    script, out_json = tmp_path / "click_install.py", tmp_path / "desktop.json"
    script.write_text(DESKTOP_SCRIPT)
    env = user_env(str(tmp_path / "home"), QT_QPA_PLATFORM="xcb", QGIS_PLUGINPATH=str(plugins), RC_OUT=str(out_json))
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1400x900x24", "qgis", "--nologo", "--noversioncheck",
           "--profiles-path", str(profiles), "--code", str(script)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=INSTALL_TIMEOUT, env=env, cwd=str(tmp_path))
    assert out_json.exists(), proc.stdout[-2000:] + proc.stderr[-2000:]
    result = json.loads(out_json.read_text())
    assert "error" not in result, result["error"]
    assert result["buttons"] == 1
    assert any("shapely" in t and "rasterio" in t and "pymavlink" in t for t in result["before"]), result["before"]
    assert any("packages installed into" in t and "restart QGIS" in t for t in result["after"]), result["after"]
    vendor = plugins / "rivercover" / "vendor"
    assert (vendor / "shapely-2.0.6.dist-info").is_dir() and (vendor / "cv2").is_dir()
    assert [n for n in os.listdir(plugins / "rivercover") if n.startswith(".")] == []
