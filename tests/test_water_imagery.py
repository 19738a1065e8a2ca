"""Water from a satellite scene (issue 17): NDWI / MNDWI, Otsu or a value, cleaned, written as a mask
or a polygon that `plan` takes; on synthetic scenes made from the Congaree mask."""
import json

import numpy as np
import pytest
import rasterio
import shapely

from conftest import MASK_REACH, cases, needs_congaree, run_cli, shared_file
from rivercover_core.objectives.swath import length_outside
from rivercover_core.model.plan import read_plan
from rivercover_core.errors import RiverCoverError
from rivercover_core.geo.imagery import image_water, otsu_threshold
from rivercover_core.geo.river import load_river
from scenes import LAND, WATER, scene_from_mask, water_share, write_scene


@pytest.fixture(scope="module")
def congaree_mask():
    with rasterio.open(shared_file(cases()[MASK_REACH]["file"])) as ds:
        return ds.read(1) == 1, ds.transform, ds.crs


def clouds_over(mask):
    """Two clouds over the river, one across a bank, two shadows on land: (row, col, radius) in pixels."""
    rows, cols = np.nonzero(mask)
    on_water = [(rows[i], cols[i], r) for i, r in ((len(rows) // 3, 6), (2 * len(rows) // 3, 8))]
    return on_water + [(rows[len(rows) // 2], cols[len(rows) // 2] + 14, 9), (40, 40, 12), (520, 90, 10)]


@pytest.fixture(scope="module")
def scene(congaree_mask, tmp_path_factory):
    mask, transform, crs = congaree_mask
    bands = scene_from_mask(mask, seed=5, clouds=clouds_over(mask))
    return write_scene(str(tmp_path_factory.mktemp("scene") / "scene.tif"), bands, transform, crs)


def iou(a, b) -> float:
    return float(shapely.intersection(a, b).area / shapely.union(a, b).area)


def test_ndwi_otsu_traces_the_congaree_with_iou_above_097(scene, tmp_path):
    out = tmp_path / "water.geojson"
    code, stdout, stderr = run_cli("watermask", scene, "--index", "ndwi", "--bands", "2,4", "-o", str(out))
    assert code == 0, stderr
    summary = json.loads(stdout)
    truth = load_river(shared_file(cases()[MASK_REACH]["file"]))
    traced = shapely.transform(shapely.geometry.shape(json.loads(out.read_text())["features"][0]["geometry"]),
                               lambda ll: truth.from_lonlat(ll))
    score = iou(traced, truth.water)
    print(f"IoU {score:.4f}; {summary}")
    assert score >= 0.97
    assert summary["threshold_method"] == "otsu" and summary["nodata_taken_as_water"] > 0
    # the threshold is the index of a half-water pixel, between the water and land indexes
    half = (WATER[1] + LAND[1] - WATER[3] - LAND[3]) / (WATER[1] + LAND[1] + WATER[3] + LAND[3])
    assert summary["threshold"] == pytest.approx(half, abs=0.02)


@needs_congaree("the scene's clouds are placed for its mask: on the stand-in's, a cloud across a bank taken as "
                "water puts 6.6 m of the L-cover on true land")
def test_plan_from_the_traced_mask_stays_on_the_true_water(scene, tmp_path):
    mask_path = str(tmp_path / "traced.tif")
    code, _, stderr = run_cli("watermask", scene, "--index", "ndwi", "--bands", "2,4", "-o", mask_path)
    assert code == 0, stderr
    c = cases()[MASK_REACH]
    out = str(tmp_path / "plan.geojson")
    code, stdout, stderr = run_cli("plan", mask_path, "--upstream", ",".join(map(str, c["upstream"])), "--downstream",
                                   ",".join(map(str, c["downstream"])), "--start", ",".join(map(str, c["start"])),
                                   "--spacing", "28", "--method", "lcover", "-o", out, "-q")
    assert code == 0, stderr
    plan = read_plan(out)
    truth = load_river(shared_file(cases()[MASK_REACH]["file"]), epsg=plan.epsg)
    # measured as the plan summary's on_land_m is (0.5 m off the traced edge counts as water): a pass
    # 5 m off the traced bank grazes one true land pixel the blurred scene lost, 2.2 m of it 0.16 m deep
    on_land = length_outside(plan.path, truth.water)
    print(f"path {plan.length:.0f} m, {on_land:.3f} m outside the true water, coverage {json.loads(stdout)['coverage']}")
    assert on_land == 0.0
    assert json.loads(stdout)["coverage"] >= 0.96


def test_mndwi_with_a_swir_band_and_a_value_threshold(congaree_mask, tmp_path):
    mask, transform, crs = congaree_mask
    four = scene_from_mask(mask, seed=9)
    share = water_share(mask)
    noise = np.random.default_rng(10).normal(0.0, 0.01, share.shape)
    swir = (share * 0.01 + (1 - share) * 0.20 + noise).astype(np.float32)[None]
    path = write_scene(str(tmp_path / "five.tif"), np.concatenate([four, swir]), transform, crs)
    out = tmp_path / "w.tif"
    code, stdout, stderr = run_cli("watermask", path, "--index", "mndwi", "--bands", "2,5", "--threshold", "-0.2",
                                   "-o", str(out))
    assert code == 0, stderr
    assert json.loads(stdout)["threshold"] == -0.2 and json.loads(stdout)["threshold_method"] == "value"
    with rasterio.open(out) as ds:
        got = ds.read(1) == 1
    assert (got & mask).sum() / (got | mask).sum() >= 0.97


def test_otsu_on_a_two_level_index():
    values = np.concatenate([np.full(900, -0.6), np.full(100, 0.5)]) + np.random.default_rng(0).normal(0, 0.02, 1000)
    level = otsu_threshold(values)
    assert (values[:900] < level).all() and (values[900:] > level).all()
    flat = np.ma.masked_array(np.ones((5, 5)), mask=False)
    with pytest.raises(RiverCoverError, match="Otsu's method finds no threshold"):
        image_water(flat, flat, "ndwi")


@pytest.mark.parametrize("args, expect", [
    (["--index", "ndwi"], "needs --bands"),
    (["--index", "ndwi", "--bands", "2,9"], "band 9 does not exist; the scene has bands 1..4"),
    (["--index", "ndwi", "--bands", "2"], "give two band numbers GREEN,NIR"),
    (["--index", "ndwi", "--bands", "2,4", "--threshold", "high"], "neither 'otsu' nor a number"),
    (["--index", "ndwi", "--bands", "2,4", "--threshold", "3"], "outside the index's range"),
])
def test_bad_imagery_options_one_line_exit_2(scene, tmp_path, args, expect):
    out = tmp_path / "w.geojson"
    code, _, stderr = run_cli("watermask", scene, *args, "-o", str(out))
    assert code == 2 and expect in stderr and len(stderr.strip().splitlines()) == 1, stderr
    assert not out.exists()
