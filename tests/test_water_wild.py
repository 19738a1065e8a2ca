"""Water from the wild (issue 17): tile-sized rasters read by window, occurrence rasters, vector files
with many features, malformed geometry and CRS mistakes, water from a satellite scene."""
import json
import os

import numpy as np
import pytest
import rasterio
import shapely
from rasterio.transform import from_origin

from conftest import MASK_REACH, cases, plan_of, run_cli, shared_file
from rivercover_core.errors import RiverCoverError
from rivercover_core.geo import window as window_mod
from rivercover_core.geo.river import load_river
from rivercover_core.geo.vectors import polygons_of
from rivercover_core.geo.window import ReachPoints
from tiles import embed_mask

CONGAREE = MASK_REACH  # the Congaree, or the stand-in without ../shared


def congaree_points(tolerance=500.0) -> ReachPoints:
    c = cases()[CONGAREE]
    return ReachPoints(ends=(tuple(c["upstream"]), tuple(c["downstream"])), others=(tuple(c["start"]),),
                       snap_tolerance_m=tolerance)


def plan_args(water, out, method="mcover"):
    c = cases()[CONGAREE]
    return ["plan", water, "--upstream", ",".join(map(str, c["upstream"])), "--downstream",
            ",".join(map(str, c["downstream"])), "--start", ",".join(map(str, c["start"])), "--spacing",
            str(c["spacing_m"]), "--method", method, "-o", out, "-q"]


def no_leftovers(folder) -> bool:
    return not [f for f in os.listdir(folder) if f.startswith(".rivercover-")]


# ---------------------------------------------------------------- rasters read by window


@pytest.fixture(scope="module")
def congaree_tile(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("tile") / "congaree_8000.tif")
    embed_mask(shared_file(cases()[MASK_REACH]["file"]), path, 8000)
    return path


def test_window_of_a_small_mask_is_the_whole_mask():
    small = shared_file(cases()[MASK_REACH]["file"])
    whole, windowed = load_river(small), load_river(small, around=congaree_points())
    # the water holding the ends is closed inside the reach's box and tolerance: a window of the mask
    with rasterio.open(small) as ds:
        assert windowed.window.pixels <= ds.width * ds.height  # the Congaree's 615 x 491
    assert shapely.symmetric_difference(whole.water, windowed.water).area == 0.0
    assert windowed.water_rule == "non-zero values (nodata never)"


def test_congaree_in_an_8000_pixel_tile_reads_a_window_round_the_reach(congaree_tile):
    small = load_river(shared_file(cases()[MASK_REACH]["file"]))
    river = load_river(congaree_tile, around=congaree_points())
    print(f"window {river.window} of 8000 x 8000")
    # the water is closed inside the mask's extent, so the window is that extent and the tolerance round it
    assert river.window.pixels < 3 * 615 * 491
    assert not river.warnings
    assert shapely.symmetric_difference(small.water, river.water).area < 1e-3  # float rounding of the offsets
    assert river.islands == small.islands


def test_plan_from_the_tile_is_the_plan_from_the_small_mask(congaree_tile, tmp_path):
    small = plan_of(CONGAREE, "mcover")
    code, stdout, stderr = run_cli(*plan_args(congaree_tile, str(tmp_path / "plan.geojson")))
    assert code == 0, stderr
    summary = json.loads(stdout)
    print(f"tile {summary['path_length_m']} m, small mask {small.length:.1f} m")
    assert summary["path_length_m"] == pytest.approx(small.length, rel=1e-3)
    code, stdout_small, _ = run_cli(*plan_args(shared_file(cases()[MASK_REACH]["file"]), str(tmp_path / "small.geojson")))
    assert json.loads(stdout_small)["coverage"] == summary["coverage"]


def test_huge_raster_read_whole_fails_naming_its_size(tmp_path):
    path = str(tmp_path / "huge.tif")
    embed_mask(shared_file(cases()[MASK_REACH]["file"]), path, 12_000)
    out = tmp_path / "water.geojson"
    code, _, stderr = run_cli("watermask", path, "-o", str(out))
    assert code == 2 and "12,000 x 12,000 pixels, too large to read whole" in stderr and "gdal_translate" in stderr
    assert len(stderr.strip().splitlines()) == 1 and not out.exists() and no_leftovers(tmp_path)
    c = cases()[CONGAREE]  # with the ends, watermask reads the window round them
    code, stdout, stderr = run_cli("watermask", path, "-o", str(out), "--upstream", ",".join(map(str, c["upstream"])),
                                   "--downstream", ",".join(map(str, c["downstream"])))
    assert code == 0, stderr
    assert json.loads(stdout)["area_m2"] == pytest.approx(load_river(shared_file(c["file"])).water.area, rel=1e-6)


@pytest.fixture(scope="module")
def congaree_huge_tile(tmp_path_factory):
    """The Congaree mask in a 12,000 x 12,000 tile: too large to read whole."""
    path = str(tmp_path_factory.mktemp("huge") / "congaree_12000.tif")
    embed_mask(shared_file(cases()[MASK_REACH]["file"]), path, 12_000)
    return path


def test_a_saved_plan_reads_only_its_own_part_of_a_huge_raster(congaree_huge_tile):
    plan = plan_of(CONGAREE, "mcover")
    small = load_river(shared_file(cases()[MASK_REACH]["file"]), epsg=plan.epsg)
    river = load_river(congaree_huge_tile, epsg=plan.epsg, around=plan.reach_points())
    print(f"window {river.window} of 12000 x 12000")
    assert river.window.pixels < 3 * 615 * 491 and not river.warnings
    assert shapely.symmetric_difference(small.water, river.water).area < 1e-3


def test_export_with_a_huge_water_raster_writes_the_fence_of_the_small_mask(congaree_huge_tile, tmp_path):
    code, _, stderr = run_cli(*plan_args(shared_file(cases()[MASK_REACH]["file"]), str(tmp_path / "plan.geojson")))
    assert code == 0, stderr
    fences = []
    for name, water in (("small", shared_file(cases()[MASK_REACH]["file"])), ("huge", congaree_huge_tile)):
        out = tmp_path / name / "mission.waypoints"
        out.parent.mkdir()
        code, _, stderr = run_cli("export", str(tmp_path / "plan.geojson"), "-o", str(out), "--water", water, "-q")
        assert code == 0, stderr  # before: "too large to read whole; give the reach's ends", which export has not
        fences.append((out.parent / "mission.fence").read_text())
    assert fences[0] == fences[1] and len(fences[0].splitlines()) > 10


def write_mask(path, data, transform=None, crs="EPSG:32617", nodata=None):
    transform = transform or from_origin(500000.0, 3700000.0, 10.0, 10.0)
    with rasterio.open(path, "w", driver="GTiff", width=data.shape[1], height=data.shape[0], count=1,
                       dtype=data.dtype, crs=crs, transform=transform, nodata=nodata) as ds:
        ds.write(data, 1)
    return path


def open_river_mask(rows=1200, cols=20000, bands=((600, 40),)):
    """Straight-ish rivers 40 px wide crossing the whole raster west to east (centre row, half width)."""
    r = np.arange(rows)[:, None]
    c = np.arange(cols)[None, :]
    mask = np.zeros((rows, cols), np.uint8)
    for centre, half in bands:
        mask |= (np.abs(r - (centre + 60 * np.sin(c / 300.0))) < half / 2).astype(np.uint8)
    return mask


def lonlat_of(x, y, epsg=32617):
    from pyproj import Transformer

    return Transformer.from_crs(epsg, 4326, always_xy=True).transform(x, y)


def test_open_river_stops_at_the_growth_limit_and_equals_the_mask_cut_to_that_window(tmp_path):
    path = write_mask(str(tmp_path / "long.tif"), open_river_mask())
    # ends 2 km apart on the river's centre (10 m pixels from x 500000, y 3700000)
    ends = [lonlat_of(500000 + 10 * c, 3700000 - 10 * (600 + 60 * np.sin(c / 300.0))) for c in (9900, 10100)]
    river = load_river(path, around=ReachPoints(ends=tuple(ends), snap_tolerance_m=200.0))
    assert river.warnings and "the river runs on beyond it" in river.warnings[0]
    w = river.window
    assert window_mod.MIN_WINDOW_LIMIT / 2 < w.pixels <= window_mod.MIN_WINDOW_LIMIT  # a small reach's limit
    assert w.width < 20000 / 4 and w.col < 9900 and w.col + w.width > 10100
    with rasterio.open(path) as ds:
        cut = ds.read(1, window=rasterio.windows.Window(w.col, w.row, w.width, w.height))
        cut_transform = ds.window_transform(rasterio.windows.Window(w.col, w.row, w.width, w.height))
    small = load_river(write_mask(str(tmp_path / "cut.tif"), cut, cut_transform))
    assert shapely.symmetric_difference(small.water, river.water).area < 1e-3  # the cut's origin, rounded
    assert small.water.area == pytest.approx(river.water.area, rel=1e-12)


def test_ends_on_two_rivers_that_never_join_in_the_window(tmp_path):
    path = write_mask(str(tmp_path / "two.tif"), open_river_mask(bands=((400, 30), (800, 30))))
    ends = [lonlat_of(500000 + 10 * 10000, 3700000 - 10 * (r + 60 * np.sin(10000 / 300.0))) for r in (400, 800)]
    with pytest.raises(RiverCoverError, match="not joined by water within a"):
        load_river(path, around=ReachPoints(ends=tuple(ends), snap_tolerance_m=200.0))


def test_ends_outside_the_raster(tmp_path):
    path = write_mask(str(tmp_path / "m.tif"), open_river_mask(rows=200, cols=200, bands=((100, 40),)))
    with pytest.raises(RiverCoverError, match="lie outside raster"):
        load_river(path, around=ReachPoints(ends=((10.0, 10.0), (10.01, 10.0))))


# ---------------------------------------------------------------- occurrence rasters


def test_occurrence_raster_with_water_min_matches_the_binary_mask(tmp_path):
    with rasterio.open(shared_file(cases()[MASK_REACH]["file"])) as ds:
        mask, transform, crs = ds.read(1) == 1, ds.transform, ds.crs
    rng = np.random.default_rng(3)
    occurrence = np.where(mask, rng.integers(50, 101, mask.shape), rng.integers(0, 50, mask.shape)).astype(np.uint8)
    occurrence[:40, :] = 255  # nodata (a strip over water and land): never water, though 255 >= 50
    occurrence[300:320, 200:230] = 255
    binary = np.where(occurrence == 255, 0, mask).astype(np.uint8)
    occ_path = write_mask(str(tmp_path / "occurrence.tif"), occurrence, transform, crs, nodata=255)
    bin_path = write_mask(str(tmp_path / "binary.tif"), binary, transform, crs)
    from_occurrence = load_river(occ_path, water_min=50)
    assert shapely.symmetric_difference(from_occurrence.water, load_river(bin_path).water).area == 0.0
    assert from_occurrence.water_rule == "values >= 50 (nodata never)"
    code, stdout, stderr = run_cli("watermask", occ_path, "--water-min", "50", "-o", str(tmp_path / "w.geojson"))
    assert code == 0, stderr
    assert json.loads(stdout)["water"] == "values >= 50 (nodata never)"
    code, _, stderr = run_cli("watermask", occ_path, "--water-min", "50", "--water-values", "1",
                              "-o", str(tmp_path / "x.geojson"))
    assert code == 2 and "not both" in stderr


# ---------------------------------------------------------------- vector files with many features


def split_into_tiles(geom, step):
    x0, y0, x1, y1 = geom.bounds
    boxes = [shapely.box(x, y, x + step, y + step) for x in np.arange(x0, x1, step) for y in np.arange(y0, y1, step)]
    return [p for p in (shapely.intersection(geom, b) for b in boxes) if not p.is_empty]


def test_water_split_over_many_features_with_lakes_lines_and_points(tmp_path):
    source = load_river(shared_file("jurua_2017_30km.geojson"))
    ll = shapely.transform(source.water, lambda xy: source.to_lonlat(xy))
    pieces = split_into_tiles(ll, 0.01)  # as OpenStreetMap's water polygons come, in grid cells
    x0, y0, x1, y1 = ll.bounds
    lake = shapely.Point(x1 + 0.05, y0).buffer(0.01)  # another water body, 5 km off
    features = [{"type": "Feature", "properties": {}, "geometry": shapely.geometry.mapping(g)} for g in pieces + [lake]]
    features += [{"type": "Feature", "properties": {"highway": "track"},
                  "geometry": {"type": "LineString", "coordinates": [[x0, y0], [x1, y1]]}},
                 {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [x0, y0]}}]
    path = tmp_path / "osm.geojson"
    path.write_text(json.dumps({"type": "FeatureCollection", "features": features}))
    c = cases()["jurua_2017_30km"]
    river = load_river(str(path), around=ReachPoints(ends=(tuple(c["upstream"]), tuple(c["downstream"]))))
    print(f"{len(pieces)} pieces; notes: {river.warnings}")
    assert river.water.area == pytest.approx(source.water.area, rel=1e-6)  # the lake is gone, the pieces dissolved
    assert river.islands == source.islands
    notes = " ".join(river.warnings)
    assert "ignored 2 feature(s)" in notes and "1 LineString, 1 Point" in notes and "ignored 1 other water body" in notes
    assert len(polygons_of(load_river(str(path)).water)) == len(polygons_of(source.water)) + 1  # without ends: all


def test_geopackage_other_layers_are_ignored_with_a_note(tmp_path):
    pyogrio = pytest.importorskip("pyogrio")
    source = load_river(shared_file("tarauaca_2017_20km.geojson"))
    ll = shapely.transform(source.water, lambda xy: source.to_lonlat(xy))
    path = str(tmp_path / "many.gpkg")
    x0, y0, x1, y1 = ll.bounds
    road = shapely.LineString([(x0, y0), (x1, y1)])
    pyogrio.raw.write(path, geometry=np.array([shapely.to_wkb(road)], dtype=object), field_data=[], fields=[],
                      crs="EPSG:4326", driver="GPKG", geometry_type="LineString", layer="roads")
    pyogrio.raw.write(path, geometry=np.array([shapely.to_wkb(ll)], dtype=object), field_data=[], fields=[],
                      crs="EPSG:4326", driver="GPKG", geometry_type="Polygon", layer="water", append=True)
    river = load_river(path)
    assert river.water.area == pytest.approx(source.water.area, rel=1e-6)
    assert any("read layer 'water'" in n and "'roads'" in n for n in river.warnings)


# ---------------------------------------------------------------- malformed geometry and CRS mistakes


SQUARE = [[-80.0, 33.0], [-79.99, 33.0], [-79.99, 33.01], [-80.0, 33.01], [-80.0, 33.0]]


def geojson_doc(rings, crs=None):
    doc = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [r]}} for r in rings]}
    if crs:
        doc["crs"] = {"type": "name", "properties": {"name": crs}}
    return doc


def make_bad_input(kind: str, folder) -> str:
    """A malformed water file of the given kind, in `folder`."""
    geojson = str(folder / "water.geojson")
    if kind in ("nan", "inf"):
        bad = [list(p) for p in SQUARE]
        bad[2][0] = float(kind)
        open(geojson, "w").write(json.dumps(geojson_doc([SQUARE, bad])))
    elif kind == "utm_without_crs":
        x, y = 531000.0, 3736000.0
        ring = [[x, y], [x + 500, y], [x + 500, y + 300], [x, y + 300], [x, y]]
        open(geojson, "w").write(json.dumps(geojson_doc([ring])))
    elif kind == "degrees_declared_utm":
        open(geojson, "w").write(json.dumps(geojson_doc([SQUARE], crs="EPSG:32617")))
    elif kind == "zero_area":
        flat = [[-80.0, 33.0], [-79.99, 33.0], [-79.98, 33.0], [-80.0, 33.0]]
        open(geojson, "w").write(json.dumps(geojson_doc([flat])))
    elif kind == "empty":
        open(geojson, "w").write(json.dumps({"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": []}}]}))
    elif kind == "tiff_named_geojson":
        write_mask(str(folder / "m.tif"), np.ones((10, 10), np.uint8))
        os.replace(str(folder / "m.tif"), geojson)
    elif kind == "geojson_named_tif":
        path = str(folder / "water.tif")
        open(path, "w").write(json.dumps(geojson_doc([SQUARE])))
        return path
    elif kind == "text_named_gpkg":
        path = str(folder / "water.gpkg")
        open(path, "w").write("id,name\n1,river\n")
        return path
    elif kind == "rotated_raster":
        from affine import Affine

        return write_mask(str(folder / "rot.tif"), np.ones((20, 20), np.uint8),
                          Affine(10.0, 2.0, 500000.0, 2.0, -10.0, 3700000.0))
    elif kind == "utm_raster_declared_wgs84":
        return write_mask(str(folder / "wrong.tif"), np.ones((20, 20), np.uint8), crs="EPSG:4326")
    return geojson


BAD = [
    ("nan", "feature 2 has a NaN or infinite coordinate"),
    ("inf", "feature 2 has a NaN or infinite coordinate"),
    ("utm_without_crs", "outside WGS 84 (the CRS assumed because the file has no crs member"),
    ("degrees_declared_utm", "degrees read as metres?"),
    ("zero_area", "zero area"),
    ("empty", "holds no polygon"),
    ("tiff_named_geojson", "is not GeoJSON but a TIFF/GeoTIFF raster (.tif)"),
    ("geojson_named_tif", "is not a GeoTIFF but JSON text (GeoJSON: .geojson)"),
    ("text_named_gpkg", "is not a polygon file"),
    ("rotated_raster", "has a rotation term in its geotransform; warp it north-up first"),
    ("utm_raster_declared_wgs84", "are outside WGS 84 (its declared CRS"),
]


@pytest.mark.parametrize("kind, expect", BAD, ids=[k for k, _ in BAD])
def test_malformed_water_one_line_exit_2_nothing_written(tmp_path, kind, expect):
    path = make_bad_input(kind, tmp_path)
    with pytest.raises(RiverCoverError, match=expect.replace("(", r"\(").replace(")", r"\)").replace("?", r"\?")):
        load_river(path)
    for command in (["watermask", path, "-o", str(tmp_path / "out.geojson")],
                    plan_args(path, str(tmp_path / "out.waypoints"))):
        code, stdout, stderr = run_cli(*command)
        assert code == 2, stderr
        assert expect in stderr and "Traceback" not in stderr, stderr
        assert len(stderr.strip().splitlines()) == 1, stderr
        assert not any(f.startswith("out") for f in os.listdir(tmp_path)) and no_leftovers(tmp_path)
    print(stderr.strip())


def test_the_utm_message_says_how_to_declare_the_crs(tmp_path):
    code, _, stderr = run_cli("watermask", make_bad_input("utm_without_crs", tmp_path), "-o", str(tmp_path / "o.geojson"))
    assert code == 2 and "they look like projected metres" in stderr and '"crs" member' in stderr
    assert "ogr2ogr -t_srs EPSG:4326" in stderr


@pytest.mark.parametrize("reach", [MASK_REACH, "jurua_2017_30km", "tarauaca_2017_20km"])
def test_reading_round_the_reach_leaves_the_real_reaches_water_as_it_was(reach):
    """The CLI now reads round the ends: the water (so every fingerprinted plan) is the same numbers."""
    c = cases()[reach]
    around = ReachPoints(ends=(tuple(c["upstream"]), tuple(c["downstream"])), others=(tuple(c["start"]),))
    whole, near = load_river(shared_file(c["file"])), load_river(shared_file(c["file"]), around=around)
    assert near.water.equals_exact(whole.water, 0.0) and not near.warnings
