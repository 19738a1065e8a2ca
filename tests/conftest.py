"""Shared fixtures: the real rivers in ../shared/rivers (skipped when absent) and their channels."""
from __future__ import annotations

import atexit
import json
import os
import shutil
import sys
import tempfile
from functools import lru_cache

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED_RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(ROOT, "..", "shared", "rivers"))
ARTIFACTS = os.path.join(ROOT, "test-artifacts")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


HAVE_SHARED = os.path.exists(os.path.join(SHARED_RIVERS, "cases.json"))
NEEDS_RIVERS = pytest.mark.skipif(not HAVE_SHARED,
                                  reason="the real rivers (../shared/rivers beside the checkout) are missing")

# The raster-mask reach of the tests whose point is a mask's mechanics, not the Congaree's numbers: the
# Congaree where ../shared holds it, else STANDIN, the bundled Tarauaca sample's first 4.5 km rasterised.
STANDIN = "tarauaca_mask"
MASK_REACH = "congaree_long" if HAVE_SHARED else STANDIN
MASK_LABEL = "congaree" if HAVE_SHARED else STANDIN  # in the names of the files the tests write
OFF_THE_MASK = {"congaree_long": (-80.62, 33.74), STANDIN: (-70.60, -7.90)}[MASK_REACH]  # beside its raster
LAND_IN_MASK = {"congaree_long": (-80.6455, 33.7700), STANDIN: (-70.6761, -7.9348)}[MASK_REACH]  # inside, on land
LANDING_ON_MASK = {"congaree_long": (-80.65585, 33.76045), STANDIN: (-70.66221, -7.93492)}[MASK_REACH]  # half way


def lonlat_text(point) -> str:
    return f"{point[0]},{point[1]}"


def needs_shared(why: str):
    """Skip without ../shared, saying why what only it holds is the point (no bundled sample stands in)."""
    return pytest.mark.skipif(not HAVE_SHARED, reason=f"{why}: only ../shared/rivers beside the checkout holds it")


def needs_congaree(why: str):
    return needs_shared(f"the Congaree is the point ({why})")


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


def samples() -> dict:
    with open(os.path.join(SAMPLES, "samples.json")) as fh:
        return json.load(fh)


STANDIN_LENGTH_M = 4500.0  # about the Congaree's 4.1 km
STANDIN_PIXEL_DEG = 2.0**-15  # 3.4 m, about the Congaree mask's 4 m; a binary fraction, so that QGIS's cell size
# from the extent (extent / columns) is the file's to the bit and the plugin reads what the core reads
STANDIN_MARGIN_M = 300.0  # water kept beyond the reach's ends and banks


@lru_cache(maxsize=None)
def standin_case() -> dict:
    """The STANDIN case, its files written once per session into a temporary folder: a uint8 GeoTIFF mask
    (1 water, 0 land, EPSG:4326, as the Congaree's) of the Tarauaca polygon rasterised over its first
    STANDIN_LENGTH_M, and a synthetic depth raster of that reach (as congaree_long_depth_synthetic.tif)."""
    import numpy as np
    import rasterio
    import shapely
    from rasterio.features import rasterize
    from rasterio.transform import from_origin

    from rivercover_core.geo.crs import to_lonlat
    from rivercover_core.geo.river import load_river
    from rivercover_core.model.channel import build_channel

    sample = samples()["tarauaca_2017_20km"]
    river = load_river(os.path.join(SAMPLES, sample["file"]))
    full = build_channel(river, sample["upstream"], sample["downstream"])
    end = int(np.searchsorted(full.s, STANDIN_LENGTH_M))
    downstream = [float(v) for v in river.to_lonlat(full.xy[end])]
    reach = full.xy[: end + 1]
    margin = full.median_width + STANDIN_MARGIN_M
    box = shapely.box(*(reach.min(axis=0) - margin), *(reach.max(axis=0) + margin))
    pieces = shapely.get_parts(shapely.intersection(river.water, box))  # other loops of the river cross the box
    water = shapely.union_all(pieces[shapely.intersects(pieces, shapely.linestrings(reach))])
    water_lonlat = shapely.transform(water, lambda xy: to_lonlat(xy, river.epsg))
    west, south, east, north = np.asarray(water_lonlat.bounds) / STANDIN_PIXEL_DEG
    west, north = np.floor(west) - 1, np.ceil(north) + 1
    cols, rows = int(np.ceil(east - west)) + 1, int(np.ceil(north - south)) + 1
    transform = from_origin(west * STANDIN_PIXEL_DEG, north * STANDIN_PIXEL_DEG, STANDIN_PIXEL_DEG, STANDIN_PIXEL_DEG)
    mask = rasterize([(water_lonlat, 1)], out_shape=(rows, cols), transform=transform, fill=0, dtype="uint8")
    folder = tempfile.mkdtemp(prefix="rivercover-standin-")
    atexit.register(shutil.rmtree, folder, True)
    mask_path = os.path.join(folder, f"{STANDIN}.tif")
    with rasterio.open(mask_path, "w", driver="GTiff", width=cols, height=rows, count=1, dtype="uint8",
                       crs="EPSG:4326", transform=transform) as ds:
        ds.write(mask, 1)
    case = {"file": mask_path, "upstream": sample["upstream"], "downstream": downstream, "start": downstream,
            "spacing_m": sample["spacing_m"], "depth_raster_synthetic": os.path.join(folder, f"{STANDIN}_depth.tif")}
    channel = build_channel(load_river(mask_path), case["upstream"], case["downstream"])
    write_synthetic_depth(channel, case["depth_raster_synthetic"])
    return case


def write_synthetic_depth(channel, path: str, bank_depth: float = 0.6, max_depth: float = 5.5,
                          pixel: float = 4.0) -> str:
    """A synthetic bathymetry of a channel's reach as the Congaree's (float32 m, nodata -9999, UTM, 4 m cells):
    the synthetic river's depth rule (rivercover_core.geo.synth.true_depth) about the channel's centreline."""
    from types import SimpleNamespace

    import shapely

    from rivercover_core.geo.synth import write_depth

    water = shapely.from_wkb(shapely.to_wkb(channel.water))  # a copy, prepared for the points-in-water test
    shapely.prepare(water)
    like_synth = SimpleNamespace(
        params=SimpleNamespace(bank_depth=bank_depth, max_depth=max_depth), xy=channel.xy,
        width=channel.left + channel.right, curvature=channel.curvature,
        river=SimpleNamespace(water=water, epsg=channel.river.epsg))
    return write_depth(like_synth, path, pixel=pixel)


@lru_cache(maxsize=None)
def cases() -> dict:
    path = os.path.join(SHARED_RIVERS, "cases.json")
    if not os.path.exists(path):
        return SampleCases({**samples(), STANDIN: standin_case()})
    return json.load(open(path))


def reach_cases() -> list[str]:
    """Names of the cases with ends (all but the Colville stress mask), long ones excluded: without ../shared
    the samples and the stand-in mask."""
    path = os.path.join(SHARED_RIVERS, "cases.json")
    if not os.path.exists(path):
        return [STANDIN, *samples()]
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


@pytest.fixture(scope="module")
def mask_reach():
    """The mask reach (MASK_REACH: the Congaree, or the stand-in without ../shared): its channel and case."""
    return channel_of(MASK_REACH), cases()[MASK_REACH]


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
