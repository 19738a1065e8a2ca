"""Shared fixtures: the real rivers in ../shared/rivers (skipped when absent) and their channels."""
from __future__ import annotations

import json
import os
import sys
from functools import lru_cache

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED_RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(ROOT, "..", "shared", "rivers"))
ARTIFACTS = os.path.join(ROOT, "test-artifacts")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


NEEDS_RIVERS = pytest.mark.skipif(not os.path.exists(os.path.join(SHARED_RIVERS, "cases.json")),
                                  reason="the real rivers (../shared/rivers beside the checkout) are missing")


SAMPLES = os.path.join(ROOT, "resources", "samples")  # the Tarauaca and Jurua reaches, the same files as ../shared's


class SampleCases(dict):
    """The bundled samples' cases (samples.json) where ../shared is absent: a reach only ../shared holds skips."""

    def __missing__(self, name):
        pytest.skip(f"real river {name!r} not found: only the bundled samples are here (../shared/rivers beside "
                    f"the checkout holds it)")


def shared_file(name: str) -> str:
    path = os.path.join(SHARED_RIVERS, name)
    if not os.path.exists(path) and os.path.exists(os.path.join(SAMPLES, name)) and name != "cases.json":
        return os.path.join(SAMPLES, name)
    if not os.path.exists(path):
        pytest.skip(f"real river data not found at {path} (../shared/rivers beside the checkout)")
    return path


@lru_cache(maxsize=None)
def cases() -> dict:
    path = os.path.join(SHARED_RIVERS, "cases.json")
    if not os.path.exists(path):
        return SampleCases(json.load(open(os.path.join(SAMPLES, "samples.json"))))
    return json.load(open(path))


def reach_cases() -> list[str]:
    """Names of the cases with ends (all but the Colville stress mask), long ones excluded."""
    path = os.path.join(SHARED_RIVERS, "cases.json")
    if not os.path.exists(path):
        return ["congaree_long", *json.load(open(os.path.join(SAMPLES, "samples.json")))]
    data = json.load(open(path))
    return [k for k, v in data.items() if "upstream" in v and k != "jurua_2017_full"]


@lru_cache(maxsize=None)
def river_of(name: str):
    from rivercover_core.geo.river import load_river

    return load_river(shared_file(cases()[name]["file"]))


@lru_cache(maxsize=None)
def channel_of(name: str):
    from rivercover_core.model.channel import build_channel

    c = cases()[name]
    return build_channel(river_of(name), c["upstream"], c["downstream"])


@lru_cache(maxsize=None)
def plan_of(name: str, method: str):
    from rivercover_core.coverage.planners import make_plan

    c = cases()[name]
    return make_plan(channel_of(name), method, c["spacing_m"], start_lonlat=c.get("start"))


@pytest.fixture(scope="module")
def congaree():
    """The Congaree's channel and its case."""
    return channel_of("congaree_long"), cases()["congaree_long"]


@pytest.fixture(scope="session")
def artifacts() -> str:
    os.makedirs(ARTIFACTS, exist_ok=True)
    return ARTIFACTS


def run_cli(*argv) -> tuple[int, str, str]:
    """The CLI in a subprocess: exit code, stdout, stderr."""
    import subprocess

    exe = os.path.join(os.path.dirname(sys.executable), "rivercover")
    cmd = [exe, *argv] if os.path.exists(exe) else [sys.executable, "-m", "rivercover_core.cli", *argv]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)
    return proc.returncode, proc.stdout, proc.stderr


QGIS_PLUGINS = "/usr/share/qgis/python/plugins"  # Debian's: Processing itself


@pytest.fixture(scope="session")
def qgis_app():
    """QGIS in this process (offscreen) with Processing started: for the in-process plugin tests."""
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from qgis.testing import start_app

    app = start_app()
    if QGIS_PLUGINS not in sys.path:
        sys.path.append(QGIS_PLUGINS)
    from processing.core.Processing import Processing

    Processing.initialize()
    return app


@pytest.fixture(scope="session")
def plugin(qgis_app):
    """The plugin loaded from the repository, its provider registered (shared by every in-process test)."""
    if ROOT not in sys.path:
        sys.path.insert(0, ROOT)
    import qgis_plugin

    instance = qgis_plugin.classFactory(None)  # as qgis_process does: no iface
    instance.initProcessing()
    yield instance
    instance.unload()


def pytest_terminal_summary(terminalreporter):
    """The combination matrix's counts (tests/test_combinations.py), when it ran."""
    module = sys.modules.get("test_combinations")
    for line in (module.write_outcomes() if module is not None else []):
        terminalreporter.write_line(line)
