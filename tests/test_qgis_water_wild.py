"""Issue 17 in QGIS: a large tile read by window through QGIS's provider, --water-min as WATER_MIN,
and rivercover:waterimage on a synthetic scene of the Congaree."""
from __future__ import annotations

import numpy as np
import pytest
import rasterio
import shapely

pytestmark = pytest.mark.qgis

pytest.importorskip("qgis.core", reason="QGIS Python bindings are not importable; install python3-qgis (make qgis)")

from conftest import MASK_REACH, cases, shared_file  # noqa: E402
from qgis_inprocess import layer_of, plan_params, rows, run  # noqa: E402
from tiles import embed_mask  # noqa: E402


def test_plan_on_a_tile_reads_a_window_through_qgis(plugin, tmp_path):
    from qgis.core import QgsProcessingFeedback, QgsRasterLayer

    from qgis_plugin.qgis_io import river_from_layer
    from rivercover_core.geo.river import load_river
    from rivercover_core.geo.window import ReachPoints

    c = dict(cases()[MASK_REACH])
    tile = str(tmp_path / "tile.tif")
    embed_mask(shared_file(c["file"]), tile, 8000)
    around = ReachPoints(ends=(tuple(c["upstream"]), tuple(c["downstream"])), others=(tuple(c["start"]),))
    river = river_from_layer(QgsRasterLayer(tile, "tile"), around=around)
    core = load_river(tile, around=around)
    assert river.window == core.window and river.window.pixels < 3 * 615 * 491
    assert shapely.symmetric_difference(river.water, core.water).area < 1e-3
    c["path"] = tile
    feedback = QgsProcessingFeedback()
    small = run("plan", plan_params(dict(c, path=shared_file(c["file"])), tmp_path))
    result = run("plan", plan_params(c, tmp_path), feedback=feedback)
    assert result["PATH_LENGTH_M"] == pytest.approx(small["PATH_LENGTH_M"], rel=1e-3)
    assert result["COVERAGE"] == pytest.approx(small["COVERAGE"], abs=1e-4)


def test_watermask_water_min_on_an_occurrence_raster(plugin, tmp_path):
    from rivercover_core.geo.river import load_river

    with rasterio.open(shared_file(cases()[MASK_REACH]["file"])) as ds:
        mask, profile = ds.read(1) == 1, ds.profile
    occurrence = np.where(mask, 80, 20).astype(np.uint8)
    occurrence[:30] = 255
    profile.update(nodata=255)
    path = str(tmp_path / "occ.tif")
    with rasterio.open(path, "w", **profile) as dst:
        dst.write(occurrence, 1)
    result = run("watermask", {"WATER": path, "WATER_MIN": 50, "OUTPUT": "memory:"})
    assert result["AREA_M2"] == pytest.approx(load_river(path, water_min=50).water.area, rel=1e-9)


def test_waterimage_traces_a_synthetic_scene(plugin, tmp_path):
    from rivercover_core.geo.river import load_river
    from scenes import scene_from_mask, write_scene

    with rasterio.open(shared_file(cases()[MASK_REACH]["file"])) as ds:
        mask, transform, crs = ds.read(1) == 1, ds.transform, ds.crs
    scene = write_scene(str(tmp_path / "scene.tif"), scene_from_mask(mask, seed=2, clouds=((40, 40, 10),)), transform,
                        crs)
    out_mask = str(tmp_path / "mask.tif")
    result = run("waterimage", {"IMAGE": scene, "INDEX": 0, "GREEN_BAND": 2, "OTHER_BAND": 4, "OUTPUT": "memory:",
                                "MASK": out_mask})
    truth = load_river(shared_file(cases()[MASK_REACH]["file"]))
    traced = load_river(out_mask)
    iou = shapely.intersection(traced.water, truth.water).area / shapely.union(traced.water, truth.water).area
    assert iou >= 0.97
    assert result["AREA_M2"] == pytest.approx(traced.water.area, rel=1e-6)
    (row,) = rows(layer_of(result["OUTPUT"]))
    assert row["index"] == "ndwi" and -1 < row["threshold"] < 1


def test_exportmission_reads_only_the_plans_part_of_a_huge_water_raster(plugin, tmp_path):
    from rivercover_core.cli import main

    c = dict(cases()[MASK_REACH], path=shared_file(cases()[MASK_REACH]["file"]))
    huge = str(tmp_path / "huge.tif")
    embed_mask(c["path"], huge, 12_000)  # too large to read whole
    saved = run("plan", plan_params(c, tmp_path, METHOD="lcover", MISSION=str(tmp_path / "plan.geojson")))
    run("exportmission", {"INPUT": saved["MISSION"], "OUTPUT": str(tmp_path / "qgis.waypoints"), "WATER": huge})
    assert main(["export", saved["MISSION"], "-o", str(tmp_path / "cli.waypoints"), "--water", c["path"], "-q"]) == 0
    with open(tmp_path / "qgis.fence") as a, open(tmp_path / "cli.fence") as b:
        assert a.read() == b.read()
