"""River ingest: masks and polygons in any CRS to water in UTM, islands as holes, pixel edges exact."""
import json
import os

import numpy as np
import pytest
import rasterio
import shapely
from rasterio.transform import from_origin

from conftest import MASK_REACH, STANDIN, cases, needs_shared, river_of, run_cli, shared_file
from rivercover_core.errors import RiverCoverError
from rivercover_core.geo.river import load_river, utm_epsg
from rivercover_core.geo.vectors import polygons_of


def write_mask(path, data, crs="EPSG:32617", transform=None, nodata=None):
    transform = transform or from_origin(500000.0, 3700000.0, 10.0, 10.0)
    with rasterio.open(path, "w", driver="GTiff", width=data.shape[1], height=data.shape[0], count=1,
                       dtype=data.dtype, crs=crs, transform=transform, nodata=nodata) as ds:
        ds.write(data, 1)
    return path


def test_pixel_edges_are_exact_and_islands_are_holes(tmp_path):
    mask = np.zeros((60, 80), np.uint8)
    mask[10:50, 5:75] = 1  # a 70 x 40 pixel lake
    mask[25:35, 30:40] = 0  # a 10 x 10 pixel island
    river = load_river(write_mask(str(tmp_path / "m.tif"), mask), min_area_m2=0)
    assert river.epsg == 32617
    x0, y0, x1, y1 = river.water.bounds
    # columns 5..75 and rows 10..50 of 10 m pixels from (500000, 3700000): edges, not centres
    assert (x0, x1) == pytest.approx((500050.0, 500750.0), abs=1e-6)
    assert (y0, y1) == pytest.approx((3699500.0, 3699900.0), abs=1e-6)
    assert river.islands == 1
    # contours trace 8-connected pixel centres, so each concave (island) corner loses a quarter pixel
    assert river.water.area == pytest.approx((70 * 40 - 100) * 100.0, abs=4 * 0.25 * 100.0 + 1e-6)


def test_any_dtype_and_chosen_water_values(tmp_path):
    data = np.full((40, 40), 7.5, np.float32)
    data[5:35, 10:30] = 2.0
    data[0, 0] = 2.0  # a one-pixel speck
    path = write_mask(str(tmp_path / "f.tif"), data)
    river = load_river(path, water_values=[2.0], min_area_m2=500)
    assert len(polygons_of(river.water)) == 1  # the speck went
    assert river.water.area == pytest.approx(30 * 20 * 100.0)


def test_small_holes_are_filled_and_specks_dropped(tmp_path):
    mask = np.zeros((50, 50), np.uint8)
    mask[5:45, 5:45] = 1
    mask[20, 20] = 0  # a one-pixel hole (noise)
    mask[10:20, 30:40] = 0  # a real island, 100 pixels
    mask[48, 48] = 1  # a speck
    river = load_river(write_mask(str(tmp_path / "n.tif"), mask), min_area_m2=900)
    assert river.islands == 1 and len(polygons_of(river.water)) == 1


def test_geographic_raster_goes_to_its_utm_zone():
    """The mask reach's EPSG:4326 raster (the Congaree, or the stand-in without ../shared) in its UTM zone."""
    c = cases()[MASK_REACH]
    river = river_of(MASK_REACH)
    assert river.epsg == {"congaree_long": 32617, STANDIN: 32719}[MASK_REACH]
    lon, lat = river.to_lonlat(np.array(river.water.representative_point().coords[0]))

    assert abs(lon - c["upstream"][0]) < 0.05 and abs(lat - c["upstream"][1]) < 0.05
    inside = np.array([river.water.representative_point().coords[0]])
    assert np.allclose(river.from_lonlat(river.to_lonlat(inside)), inside, atol=1e-6)
    # the Congaree: 28,923 water pixels of about 3.7 m x 4.6 m (0.000041 deg at 33.76 N)
    with rasterio.open(shared_file(c["file"])) as ds:
        px_deg = abs(ds.transform.a * ds.transform.e)
        count = int((ds.read(1) == 1).sum())
    px_m2 = px_deg * 111_320.0 ** 2 * np.cos(np.radians(lat))
    assert river.water.area == pytest.approx(count * px_m2, rel=0.01)


@needs_shared("the Colville delta's islands are the point")
def test_colville_islands_are_holes():
    river = load_river(shared_file("colville_islands_mask.tif"))
    big = [r for p in polygons_of(river.water) for r in p.interiors if shapely.Polygon(r).area > 5 * 900.0]
    print(f"Colville: {river.islands} islands, {len(big)} above 5 pixels")
    assert len(big) >= 90


def test_southern_hemisphere_polygon_and_utm_zone():
    river = river_of("jurua_2017_30km")
    assert river.epsg == 32719  # UTM 19 S
    assert river.water.is_valid and river.water.area > 7e6


def test_utm_zone_numbers():
    assert utm_epsg(-80.66, 33.77) == 32617
    assert utm_epsg(-67.9, -6.1) == 32719
    assert utm_epsg(179.9, 10) == 32660 and utm_epsg(-180, 10) == 32601


def test_one_transformer_per_pair_and_thread_and_points_of_any_shape():
    """geo/crs.py: every part of the core goes through it; a transformer is made once per CRS pair in
    a thread (QGIS's worker threads get their own), and points keep their array's shape."""
    import threading

    from rivercover_core.geo import crs

    assert crs.transformer(4326, 32617) is crs.transformer(4326, 32617)
    assert crs.transformer(4326, 32617) is not crs.transformer(32617, 4326)
    other = []
    worker = threading.Thread(target=lambda: other.append(crs.transformer(4326, 32617)))
    worker.start()
    worker.join()
    assert other[0] is not crs.transformer(4326, 32617)
    congaree = np.array([[-80.66, 33.77], [-80.65, 33.78]])
    xy = crs.to_metric(congaree, 32617)
    # zone 17's central meridian, 81 W, is easting 500 km; the equator is northing 0 (south: 10,000 km)
    assert crs.to_metric((-81.0, 0.0), 32617) == pytest.approx([500_000.0, 0.0], abs=1e-6)
    assert crs.to_metric((-69.0, -1e-9), 32719) == pytest.approx([500_000.0, 10_000_000.0], abs=1e-3)
    assert xy[0, 0] > 500_000 and crs.to_metric((-81.0, 33.77), 32617)[0] == pytest.approx(500_000.0, abs=1e-6)
    assert crs.to_metric(congaree[0], 32617).shape == (2,) and crs.to_metric(congaree[None], 32617).shape == (1, 2, 2)
    assert np.abs(crs.to_lonlat(xy, 32617) - congaree).max() < 1e-9
    assert crs.to_metric(congaree[:0], 32617).shape == (0, 2)


def test_multipolygon_and_invalid_polygon_repaired_with_warning(tmp_path):
    bowtie = [[-80.0, 33.0], [-79.99, 33.01], [-79.99, 33.0], [-80.0, 33.01], [-80.0, 33.0]]
    square = [[-79.98, 33.0], [-79.97, 33.0], [-79.97, 33.01], [-79.98, 33.01], [-79.98, 33.0]]
    doc = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon", "coordinates": [[bowtie], [square]]}}]}
    path = tmp_path / "w.geojson"
    path.write_text(json.dumps(doc))
    river = load_river(str(path))
    assert river.warnings and "repaired" in river.warnings[0]
    code, _, stderr = run_cli("watermask", str(path), "-o", str(tmp_path / "out.geojson"))
    assert code == 0 and stderr.count("repaired") == 1, stderr
    assert river.water.is_valid and len(polygons_of(river.water)) == 3  # two bowtie halves and the square


def test_geopackage_through_pyogrio(tmp_path):
    pyogrio = pytest.importorskip("pyogrio")
    source = river_of("tarauaca_2017_20km")
    ll = shapely.transform(source.water, lambda xy: source.to_lonlat(xy))
    path = str(tmp_path / "river.gpkg")
    pyogrio.raw.write(path, geometry=np.array([shapely.to_wkb(ll)], dtype=object), field_data=[], fields=[],
                      crs="EPSG:4326", driver="GPKG", geometry_type="Polygon")
    river = load_river(path)
    assert river.epsg == source.epsg
    assert river.water.area == pytest.approx(source.water.area, rel=1e-6)


@pytest.mark.parametrize("make, expect", [
    ("no_water", "holds no water"),
    ("no_crs", "has no CRS"),
    ("no_polygon", "holds no polygon"),
    ("missing", "not found"),
    ("bad_extension", "unknown water file type"),
])
def test_bad_water_inputs_one_message_exit_2_nothing_written(tmp_path, make, expect):
    path = str(tmp_path / "in.tif")
    if make == "no_water":
        write_mask(path, np.zeros((20, 20), np.uint8))
    elif make == "no_crs":
        with rasterio.open(path, "w", driver="GTiff", width=20, height=20, count=1, dtype="uint8",
                           transform=from_origin(0, 20, 1, 1)) as ds:
            ds.write(np.ones((20, 20), np.uint8), 1)
    elif make == "no_polygon":
        path = str(tmp_path / "in.geojson")
        with open(path, "w") as fh:
            json.dump({"type": "FeatureCollection", "features": [
                {"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}}]}, fh)
    elif make == "missing":
        path = str(tmp_path / "nothing.tif")
    elif make == "bad_extension":
        path = str(tmp_path / "in.txt")
        open(path, "w").write("water")
    with pytest.raises(RiverCoverError, match=expect):
        load_river(path)
    out = tmp_path / "out.geojson"
    code, stdout, stderr = run_cli("watermask", path, "-o", str(out))
    assert code == 2, stderr
    assert expect in stderr and "Traceback" not in stderr
    assert len(stderr.strip().splitlines()) == 1
    assert not out.exists() and not [f for f in os.listdir(tmp_path) if f.startswith(".rivercover-")]


@needs_shared("the Colville delta's islands are the point")
def test_watermask_command_writes_polygon_with_islands(tmp_path):
    out = tmp_path / "water.geojson"
    code, stdout, stderr = run_cli("watermask", shared_file("colville_islands_mask.tif"), "-o", str(out))
    assert code == 0, stderr
    doc = json.loads(out.read_text())
    assert doc["features"][0]["properties"]["islands"] >= 90
    assert json.loads(stdout)["islands"] >= 90
