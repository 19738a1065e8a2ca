"""Mission and survey-line writers: each format read back by an independent parser (pymavlink's
MAVWPLoader, json, lxml, csv, and the real readers of tests/readers.py: the KML 2.2 schema, fastkml,
gpxpy, GDAL, QGIS) or by our reader, thinning bounds, splitting, tie numbering, and bad input."""
from __future__ import annotations

import csv
import json
import os

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from lxml import etree
from pymavlink import mavwp
from pyproj import Transformer

from rivercover_core import cli
from rivercover_core.coverage.lines import heading_changes
from rivercover_core.errors import RiverCoverError
from rivercover_core.mission import FORMATS, plan_missions, route_from_plan, thin_polyline, write_output
from rivercover_core.mission import output as output_module
from rivercover_core.mission.hypack import parse_lnw, read_lnw
from rivercover_core.mission.items import items_equal
from rivercover_core.mission.names import leg_names
from rivercover_core.mission.output import ExportSettings, unsplit_item_count
from rivercover_core.mission.qgcplan import (REQUIRED_ITEM_KEYS, REQUIRED_MISSION_KEYS, REQUIRED_TOP_KEYS,
                                             read_qgc_plan)
from rivercover_core.mission.waypoints import read_waypoints
from rivercover_core.model.plan import SURVEY, TIE, TRANSIT, Leg, Plan, plan_to_geojson, read_plan

import readers
from conftest import MASK_REACH, STANDIN, cases, shared_file

EPSG = 32617  # UTM 17N (the Congaree)
X0, Y0 = 500_000.0, 3_740_000.0
GPX = "{http://www.topografix.com/GPX/1/1}"
KML = "{http://www.opengis.net/kml/2.2}"


# ---------------------------------------------------------------- plans built directly

def wiggly_pass(x_start: float, x_end: float, y: float, amplitude: float, wavelength: float, step: float = 2.0):
    x = np.arange(x_start, x_end, step if x_end > x_start else -step)
    x = np.append(x, x_end)
    return np.c_[x, y + amplitude * np.sin(2 * np.pi * (x - x_start) / wavelength)]


def build_plan(n_passes: int, pass_length: float, amplitude: float = 15.0, wavelength: float = 120.0,
               spacing: float = 20.0) -> Plan:
    """Passes up and down a wiggly reach, joined by short transit legs; starts and ends at launch."""
    start = np.array([X0, Y0 - 30.0])
    legs, here = [], start
    for k in range(n_passes):
        y = Y0 + k * spacing
        forward = k % 2 == 0
        xy = wiggly_pass(X0, X0 + pass_length, y, amplitude, wavelength)
        xy = xy if forward else xy[::-1]
        legs.append(Leg(TRANSIT, np.array([here, xy[0]])))
        legs.append(Leg(SURVEY, xy, pass_id=k + 1, cluster=k // 3, direction="up" if forward else "down",
                        bend="inner" if k % 3 == 0 else None))
        here = xy[-1]
    legs.append(Leg(TRANSIT, np.array([here, start])))
    return Plan(method="test", legs=tuple(legs), epsg=EPSG, spacing=spacing, start=tuple(start), closed=True)


@pytest.fixture(scope="module")
def small_plan() -> Plan:
    return build_plan(n_passes=3, pass_length=600.0)


@pytest.fixture(scope="module")
def long_plan() -> Plan:
    """8 wiggly passes along 5 km each (40 km of reach, 66 km driven): thinned at 1 m it still needs
    about 5000 items, far above 700."""
    return build_plan(n_passes=8, pass_length=5_000.0, amplitude=25.0, wavelength=80.0)


def to_metres(lonlat, epsg: int = EPSG) -> np.ndarray:
    fwd = Transformer.from_crs(4326, epsg, always_xy=True)
    a = np.asarray(lonlat, dtype=float)
    return np.stack(fwd.transform(a[..., 0], a[..., 1]), axis=-1)


def load_with_pymavlink(path: str) -> list:
    loader = mavwp.MAVWPLoader()
    loader.load(path)
    return [loader.wp(i) for i in range(loader.count())]


def nav_latlon(wps) -> np.ndarray:
    return np.array([(w.x, w.y) for w in wps[1:] if w.command == 16])


# ---------------------------------------------------------------- .waypoints

def test_waypoints_load_in_mavwploader_with_the_route_coordinates(small_plan, tmp_path):
    path = str(tmp_path / "mission.waypoints")
    # the part's plan and the options it was planned with beside it, for resume, report and simulate
    assert write_output(small_plan, path, speed=1.8) == [path, str(tmp_path / "mission.rivercover.geojson")]
    wps = load_with_pymavlink(path)
    route = route_from_plan(small_plan, 1.0)

    home = wps[0]
    start_lon, start_lat = small_plan.to_lonlat(np.asarray(small_plan.start))
    assert (home.seq, home.current, home.frame, home.command) == (0, 1, 0, 16)
    assert abs(home.x - start_lat) < 1e-7 and abs(home.y - start_lon) < 1e-7
    assert (wps[1].command, wps[1].param2) == (178, 1.8)
    assert all(w.command == 16 and w.frame == 3 and w.current == 0 and w.autocontinue == 1 for w in wps[2:])
    expected = small_plan.to_lonlat(route.xy)[:, ::-1]
    np.testing.assert_allclose(nav_latlon(wps), expected, atol=1e-7, rtol=0)
    assert len(wps) == 2 + len(route)


def test_waypoints_file_layout(small_plan, tmp_path):
    path = str(tmp_path / "mission.waypoints")
    write_output(small_plan, path)
    lines = open(path, encoding="utf-8").read().splitlines()
    assert lines[0] == "QGC WPL 110"
    for seq, line in enumerate(lines[1:]):
        fields = line.split("\t")
        assert len(fields) == 12 and int(fields[0]) == seq
        assert len(fields[8].split(".")[1]) >= 8 and len(fields[9].split(".")[1]) >= 8


def test_waypoints_stay_within_the_deviation_of_the_plan(small_plan, tmp_path):
    path = str(tmp_path / "mission.waypoints")
    write_output(small_plan, path, max_deviation=1.0)
    mission_line = shapely.LineString(to_metres(nav_latlon(load_with_pymavlink(path))[:, ::-1]))
    for leg in small_plan.legs:
        distances = shapely.distance(shapely.points(np.asarray(leg.coords)), mission_line)
        assert distances.max() <= 1.0


def test_transit_speed_and_rtl(small_plan, tmp_path):
    path = str(tmp_path / "mission.waypoints")
    write_output(small_plan, path, speed=1.2, transit_speed=3.0, rtl=True)
    wps = load_with_pymavlink(path)
    route = route_from_plan(small_plan, 1.0)
    expected_speed = np.where(route.is_transit(small_plan), 3.0, 1.2)
    assert wps[-1].command == 20
    speed, driven = None, []
    for w in wps[1:-1]:
        if w.command == 178:
            speed = w.param2
        else:
            driven.append(speed)
    np.testing.assert_array_equal(driven, expected_speed)
    n_changes = sum(w.command == 178 for w in wps)
    assert n_changes == 1 + np.count_nonzero(np.diff(expected_speed))


def test_waypoints_reader_round_trip(small_plan, tmp_path):
    path = str(tmp_path / "mission.waypoints")
    write_output(small_plan, path, transit_speed=2.0, rtl=True)
    expected = plan_missions(small_plan, route_from_plan(small_plan, 1.0),
                             ExportSettings(transit_speed=2.0, rtl=True))[0]
    read = read_waypoints(path)
    assert len(read) == len(expected)
    assert all(items_equal(a, b) for a, b in zip(expected, read))


# ---------------------------------------------------------------- .plan

def test_qgc_plan_has_the_documented_keys_and_round_trips(small_plan, tmp_path):
    path = str(tmp_path / "mission.plan")
    write_output(small_plan, path, speed=2.0, transit_speed=2.5)
    doc = json.load(open(path, encoding="utf-8"))
    assert set(REQUIRED_TOP_KEYS) <= doc.keys()
    assert (doc["fileType"], doc["version"], doc["groundStation"]) == ("Plan", 1, "RiverCover")
    mission = doc["mission"]
    assert set(REQUIRED_MISSION_KEYS) <= mission.keys()
    assert (mission["version"], mission["firmwareType"], mission["vehicleType"]) == (2, 3, 11)
    assert mission["cruiseSpeed"] == 2.0 and len(mission["plannedHomePosition"]) == 3
    assert doc["geoFence"] == {"circles": [], "polygons": [], "version": 2}
    assert doc["rallyPoints"] == {"points": [], "version": 2}
    for jump_id, item in enumerate(mission["items"], start=1):
        assert set(REQUIRED_ITEM_KEYS) | {"AMSLAltAboveTerrain", "Altitude"} <= item.keys()
        assert item["type"] == "SimpleItem" and item["doJumpId"] == jump_id and len(item["params"]) == 7
        assert item["AMSLAltAboveTerrain"] is None

    expected = plan_missions(small_plan, route_from_plan(small_plan, 1.0),
                             ExportSettings(speed=2.0, transit_speed=2.5))[0]
    assert read_qgc_plan(path) == expected
    assert len(mission["items"]) == len(expected) - 1  # home is the plannedHomePosition


# ---------------------------------------------------------------- GPX, KML

def test_gpx_parses_with_a_route_per_pass_and_one_track(small_plan, tmp_path):
    path = str(tmp_path / "plan.gpx")
    write_output(small_plan, path)
    root = etree.parse(path).getroot()
    route = route_from_plan(small_plan, 1.0)
    assert root.tag == f"{GPX}gpx" and root.get("version") == "1.1"
    routes = root.findall(f"{GPX}rte")
    survey = [i for i, leg in enumerate(small_plan.legs) if leg.kind == SURVEY]
    assert len(routes) == len(small_plan.passes) == 3
    for rte, leg_index in zip(routes, survey):
        points = rte.findall(f"{GPX}rtept")
        assert len(points) == len(route.legs_xy[leg_index])
        assert rte.findtext(f"{GPX}number") == str(small_plan.legs[leg_index].pass_id)
        first = to_metres([float(points[0].get("lon")), float(points[0].get("lat"))])
        np.testing.assert_allclose(first, small_plan.legs[leg_index].coords[0], atol=1e-3)
    tracks = root.findall(f"{GPX}trk")
    assert len(tracks) == 1
    assert len(tracks[0].findall(f"{GPX}trkseg/{GPX}trkpt")) == len(route)


def test_kml_parses_with_styled_lines_in_survey_and_transit_folders(small_plan, tmp_path):
    path = str(tmp_path / "plan.kml")
    write_output(small_plan, path)
    doc = etree.parse(path).getroot().find(f"{KML}Document")
    folders = {f.findtext(f"{KML}name"): f for f in doc.findall(f"{KML}Folder")}
    assert set(folders) == {"Survey", "Transit"}
    survey = folders["Survey"].findall(f"{KML}Placemark")
    transit = folders["Transit"].findall(f"{KML}Placemark")
    assert len(survey) == len(small_plan.passes)
    assert len(transit) == sum(leg.kind == TRANSIT for leg in small_plan.legs)
    styles = {s.get("id") for s in doc.findall(f"{KML}Style")}
    route = route_from_plan(small_plan, 1.0)
    survey_legs = [i for i, leg in enumerate(small_plan.legs) if leg.kind == SURVEY]
    for placemark, leg_index in zip(survey, survey_legs):
        assert placemark.findtext(f"{KML}styleUrl").lstrip("#") in styles
        coords = placemark.findtext(f"{KML}LineString/{KML}coordinates").split()
        assert len(coords) == len(route.legs_xy[leg_index])
    assert {p.findtext(f"{KML}styleUrl") for p in survey} == {"#survey-up", "#survey-down"}


# ---------------------------------------------------------------- GeoJSON, CSV

def test_geojson_is_a_saved_plan_with_waypoints(small_plan, tmp_path):
    path = str(tmp_path / "plan.geojson")
    write_output(small_plan, path)
    loaded = read_plan(path)
    assert [leg.kind for leg in loaded.legs] == [leg.kind for leg in small_plan.legs]
    assert [leg.pass_id for leg in loaded.legs] == [leg.pass_id for leg in small_plan.legs]
    for a, b in zip(loaded.legs, small_plan.legs):
        np.testing.assert_allclose(a.coords, b.coords, atol=1e-3)
    doc = json.load(open(path, encoding="utf-8"))
    points = [f for f in doc["features"] if f["properties"]["kind"] == "waypoint"]
    assert len(points) == len(route_from_plan(small_plan, 1.0))
    assert all(f["geometry"]["type"] == "Point" for f in points)
    assert {f["properties"]["leg_kind"] for f in points} == {SURVEY, TRANSIT}


def test_geojson_without_waypoints_still_loads(small_plan, tmp_path):
    path = tmp_path / "plain.geojson"
    path.write_text(json.dumps(plan_to_geojson(small_plan)), encoding="utf-8")
    assert len(read_plan(str(path)).legs) == len(small_plan.legs)


def test_csv_has_a_row_per_waypoint(small_plan, tmp_path):
    path = str(tmp_path / "waypoints.csv")
    assert write_output(small_plan, path) == [path, str(tmp_path / "waypoints.csvt"), str(tmp_path / "waypoints.prj")]
    with open(path, newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    # the columns of before first, in their places; then the tie number and the line's name
    assert rows[0] == ["seq", "lat", "lon", "pass", "kind", "direction", "tie", "line"]
    route = route_from_plan(small_plan, 1.0)
    assert len(rows) - 1 == len(route)
    expected_pass = [small_plan.legs[i].pass_id for i in route.leg]
    assert [r[3] for r in rows[1:]] == ["" if p is None else str(p) for p in expected_pass]
    assert [r[7] for r in rows[1:]] == [leg_names(small_plan.legs)[i] for i in route.leg]
    lat_lon = np.array([(float(r[1]), float(r[2])) for r in rows[1:]])
    np.testing.assert_allclose(lat_lon, small_plan.to_lonlat(route.xy)[:, ::-1], atol=1e-8)


def test_csv_opens_as_points_in_gdal_and_qgis(congaree_tied, qgis_app, tmp_path):
    """Dropped on QGIS or opened by GDAL, the waypoint CSV is a Point layer in EPSG:4326 with numbers
    as numbers (the .csvt and .prj beside it); before, a table of strings without geometry."""
    from qgis.core import QgsVectorLayer, QgsWkbTypes

    plan = congaree_tied
    path = str(tmp_path / "waypoints.csv")
    write_output(plan, path)
    route = route_from_plan(plan, 1.0)
    read = readers.read_csv(path)
    assert len(read.layer.rows) == len(route) == {"congaree_long": 482, STANDIN: 523}[MASK_REACH]
    np.testing.assert_allclose(read.lonlat, plan.to_lonlat(route.xy), rtol=0, atol=1e-9)
    assert {k: read.layer.field_types[k] for k in ("seq", "lat", "lon", "pass", "tie")} == {
        "seq": "int32", "lat": "float64", "lon": "float64", "pass": "int32", "tie": "int32"}
    layer = QgsVectorLayer(path, "waypoints", "ogr")
    assert layer.isValid()
    assert QgsWkbTypes.geometryType(layer.wkbType()) == QgsWkbTypes.PointGeometry
    assert layer.featureCount() == len(route) and layer.crs().authid() == "EPSG:4326"
    first = next(layer.getFeatures())
    point = first.geometry().asPoint()
    assert (point.x(), point.y()) == pytest.approx(tuple(plan.to_lonlat(route.xy[0])), abs=1e-9)
    assert isinstance(first["seq"], int) and isinstance(first["lat"], float)


# ---------------------------------------------------------------- HYPACK .lnw

def test_lnw_round_trips_through_the_reader(small_plan, tmp_path):
    path = str(tmp_path / "lines.lnw")
    written = write_output(small_plan, path)
    assert written == [path, str(tmp_path / "lines.lnw.prj")]
    text = open(path, encoding="utf-8").read().splitlines()
    assert text[0] == "LNS 3" and text[1].startswith("LIN ") and text[-1] == "EOL"
    lines = read_lnw(path)
    assert lines.epsg == EPSG
    route = route_from_plan(small_plan, 1.0)
    survey = [i for i, leg in enumerate(small_plan.legs) if leg.kind == SURVEY]
    assert [line.name for line in lines.lines] == [leg_names(small_plan.legs)[i] for i in survey]
    for line, leg_index in zip(lines.lines, survey):
        np.testing.assert_allclose(line.xy, route.legs_xy[leg_index], atol=5e-4)


def test_lnw_reader_skips_unknown_records_and_rejects_broken_files():
    text = "LNS 1\nLIN 2\nPTS 1.5 2.5\nLLN 4\nPTS 3.5 4.5\nLNN 7\nEOL\n"
    [line] = parse_lnw(text)
    assert line.name == "7"
    np.testing.assert_array_equal(line.xy, [[1.5, 2.5], [3.5, 4.5]])
    with pytest.raises(RiverCoverError, match="declares 3 points"):
        parse_lnw("LNS 1\nLIN 3\nPTS 1 2\nPTS 3 4\nLNN 1\nEOL\n")
    with pytest.raises(RiverCoverError, match="LNS says 2"):
        parse_lnw("LNS 2\nLIN 1\nPTS 1 2\nLNN 1\nEOL\n")
    with pytest.raises(RiverCoverError, match="no EOL"):
        parse_lnw("LNS 1\nLIN 1\nPTS 1 2\nLNN 1\n")
    with pytest.raises(RiverCoverError, match="not a HYPACK"):
        parse_lnw("QGC WPL 110\n")


# ---------------------------------------------------------------- thinning

centimetres = st.integers(-50_000, 50_000).map(lambda v: v / 100)
polylines = st.lists(st.tuples(centimetres, centimetres), min_size=2, max_size=60)


@settings(max_examples=150, deadline=None)
@given(polylines, st.floats(0.01, 20.0))
def test_thinning_keeps_ends_and_bounds_the_deviation(points, tolerance):
    pts = np.array(points) + [X0, Y0]
    thinned = thin_polyline(pts, tolerance)
    np.testing.assert_array_equal(thinned[[0, -1]], pts[[0, -1]])
    assert np.all(np.isin(thinned.view([("", float)] * 2), pts.view([("", float)] * 2)))
    if len(thinned) >= 2:
        deviation = shapely.distance(shapely.points(pts), shapely.LineString(thinned))
        assert deviation.max() <= tolerance * (1 + 1e-9) + 1e-9


def test_thinning_is_per_leg_so_joints_stay(long_plan):
    route = route_from_plan(long_plan, 1.0)
    for leg, xy in zip(long_plan.legs, route.legs_xy):
        np.testing.assert_array_equal(xy[[0, -1]], np.asarray(leg.coords)[[0, -1]])
    # the wiggles (radius 6.5 m) are tighter than any planned line: survey legs keep the vertices that
    # hold their heading changes to 30 degrees (coverage/lines.py), so the route thins 2.8x here, not 3x
    assert len(route) < sum(len(leg.coords) for leg in long_plan.legs) / 2.5
    for leg, xy in zip(long_plan.legs, route.legs_xy):
        if leg.kind == "survey":
            assert heading_changes(xy).max(initial=0.0) <= 30.0


def test_zero_deviation_keeps_every_vertex(small_plan):
    route = route_from_plan(small_plan, 0.0)
    assert sum(len(c) for c in route.legs_xy) == sum(len(leg.coords) for leg in small_plan.legs)


# ---------------------------------------------------------------- splitting a 40 km plan

@pytest.mark.parametrize("extension", [".waypoints", ".plan"])
def test_a_40_km_plan_is_split_into_numbered_missions(long_plan, tmp_path, extension):
    assert long_plan.length > 40_000
    route = route_from_plan(long_plan, 1.0)
    settings_ = ExportSettings(rtl=True)
    needed = unsplit_item_count(long_plan, route, settings_)
    assert needed > 700
    requested = str(tmp_path / f"mission{extension}")
    notes = []
    paths = [p for p in write_output(long_plan, requested, rtl=True, log=notes.append) if p.endswith(extension)]
    expected_count = int(np.ceil((needed - 3) / (700 - 3)))
    assert len(paths) >= expected_count >= 2
    assert paths == [str(tmp_path / f"mission_{k:02d}{extension}") for k in range(1, len(paths) + 1)]
    assert not os.path.exists(requested)
    assert "split into" in notes[0] and os.path.basename(paths[-1]) in notes[0]

    pieces = [read_waypoints(p) if extension == ".waypoints" else read_qgc_plan(p) for p in paths]
    for k, items in enumerate(pieces):
        assert 6 <= len(items) <= 700
        assert items[0].command == 16 and items[0].frame == 0
        assert items[1].command == 178 and items[1].params[1] == 1.5
        assert (items[-1].command == 20) == (k == len(pieces) - 1)
    navs = [np.array([(i.lat, i.lon) for i in items[1:] if i.command == 16]) for items in pieces]
    for before, after in zip(navs, navs[1:]):
        np.testing.assert_array_equal(before[-1], after[0])  # consecutive pieces share the joint
    joined = np.concatenate([navs[0]] + [n[1:] for n in navs[1:]])
    np.testing.assert_allclose(joined, long_plan.to_lonlat(route.xy)[:, ::-1], atol=1e-7, rtol=0)

    mission_line = shapely.LineString(to_metres(joined[:, ::-1]))
    for leg in long_plan.passes:
        assert shapely.distance(shapely.points(np.asarray(leg.coords)), mission_line).max() <= 1.0


def test_split_missions_load_in_mavwploader(long_plan, tmp_path):
    paths = [p for p in write_output(long_plan, str(tmp_path / "m.waypoints"), max_items=300) if p.endswith(".waypoints")]
    total_nav = 0
    for path in paths:
        wps = load_with_pymavlink(path)
        assert len(wps) <= 300 and wps[0].frame == 0 and wps[1].command == 178
        total_nav += len(nav_latlon(wps))
    assert total_nav == len(route_from_plan(long_plan, 1.0)) + len(paths) - 1


def test_split_prefers_the_end_of_a_leg(small_plan, tmp_path):
    route = route_from_plan(small_plan, 1.0)
    joints = {tuple(np.round(small_plan.to_lonlat(xy[-1])[::-1] * 1e7).astype(int)) for xy in route.legs_xy}
    paths = [p for p in write_output(small_plan, str(tmp_path / "m.waypoints"), max_items=60) if p.endswith(".waypoints")]
    assert len(paths) > 1
    for path in paths[:-1]:
        last = read_waypoints(path)[-1]
        assert (last.lat_e7, last.lon_e7) in joints


# ---------------------------------------------------------------- bad input

def _leftovers(folder) -> list[str]:
    return sorted(os.listdir(folder))


@pytest.mark.parametrize("name", ["plan.shp", "plan", "plan.txt", "plan.WAYPOINT"])
def test_unknown_extension_names_the_supported_ones(small_plan, tmp_path, name):
    with pytest.raises(RiverCoverError, match=r"\.waypoints.*\.lnw"):
        write_output(small_plan, str(tmp_path / name))
    assert _leftovers(tmp_path) == []


def test_extension_is_case_insensitive(small_plan, tmp_path):
    path = str(tmp_path / "MISSION.WAYPOINTS")
    assert write_output(small_plan, path) == [path, str(tmp_path / "MISSION.rivercover.geojson")]


def test_empty_plan_is_refused(tmp_path):
    empty = Plan(method="test", legs=(), epsg=EPSG, spacing=20, start=(X0, Y0), closed=True)
    for extension in FORMATS:
        with pytest.raises(RiverCoverError, match="no legs"):
            write_output(empty, str(tmp_path / f"out{extension}"))
    assert _leftovers(tmp_path) == []


@pytest.mark.parametrize("options", [dict(speed=0), dict(speed=-1.0), dict(speed=float("nan")), dict(speed="2"),
                                     dict(transit_speed=0.0), dict(max_items=5), dict(max_items=700.5),
                                     dict(max_deviation=-1.0), dict(max_deviation=float("inf"))])
def test_bad_options_are_refused_and_nothing_is_written(small_plan, tmp_path, options):
    with pytest.raises(RiverCoverError):
        write_output(small_plan, str(tmp_path / "mission.waypoints"), **options)
    assert _leftovers(tmp_path) == []


def test_non_finite_coordinates_are_refused(tmp_path):
    bad = Plan(method="test", legs=(Leg(SURVEY, np.array([[X0, Y0], [np.nan, Y0]]), pass_id=1),),
               epsg=EPSG, spacing=20, start=(X0, Y0))
    with pytest.raises(RiverCoverError, match="finite"):
        write_output(bad, str(tmp_path / "m.gpx"))
    assert _leftovers(tmp_path) == []


def test_a_failure_while_writing_split_missions_leaves_no_file(long_plan, tmp_path, monkeypatch):
    calls = []

    def failing_render(items):
        calls.append(len(items))
        if len(calls) == 2:
            raise OSError("disk full")
        return "QGC WPL 110\n"

    monkeypatch.setattr(output_module.waypoints, "format_waypoints", failing_render)
    with pytest.raises(OSError):
        write_output(long_plan, str(tmp_path / "mission.waypoints"))
    assert len(calls) == 2 and _leftovers(tmp_path) == []


def test_an_existing_file_is_kept_when_writing_fails(small_plan, tmp_path, monkeypatch):
    path = tmp_path / "plan.kml"
    path.write_text("old", encoding="utf-8")
    monkeypatch.setattr(output_module.kml, "format_kml", lambda plan, route: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        write_output(small_plan, str(path))
    assert path.read_text(encoding="utf-8") == "old" and _leftovers(tmp_path) == ["plan.kml"]


# ---------------------------------------------------------------- rivercover export

def _saved_plan(plan: Plan, folder) -> str:
    path = folder / "plan.geojson"
    path.write_text(json.dumps(plan_to_geojson(plan)), encoding="utf-8")
    return str(path)


def test_cli_export_writes_by_extension(small_plan, tmp_path, capsys):
    plan_path = _saved_plan(small_plan, tmp_path)
    out = str(tmp_path / "out" / "mission.waypoints")
    assert cli.main(["export", plan_path, "-o", out, "--speed", "2.5", "--rtl", "--transit-speed", "3"]) == 0
    captured = capsys.readouterr()
    assert captured.out.split() == [out, out.replace(".waypoints", ".rivercover.geojson")]
    assert "waypoints from" in captured.err
    items = read_waypoints(out)
    assert items[1].params[1] in (2.5, 3.0) and items[-1].command == 20
    assert {i.params[1] for i in items if i.command == 178} == {2.5, 3.0}


def test_cli_export_splits_and_is_quiet_on_request(long_plan, tmp_path, capsys):
    plan_path = _saved_plan(long_plan, tmp_path)
    out = str(tmp_path / "m.plan")
    assert cli.main(["--quiet", "export", plan_path, "-o", out, "--max-items", "500"]) == 0
    captured = capsys.readouterr()
    written = captured.out.split()
    assert len(written) > 1 and all(os.path.exists(p) for p in written) and captured.err == ""


def test_cli_export_errors_exit_2_without_output(small_plan, tmp_path, capsys):
    plan_path = _saved_plan(small_plan, tmp_path)
    assert cli.main(["export", plan_path, "-o", str(tmp_path / "m.shp")]) == 2
    assert "unknown extension" in capsys.readouterr().err
    assert cli.main(["export", str(tmp_path / "missing.geojson"), "-o", str(tmp_path / "m.csv")]) == 2
    for bad in (["--max-items", "2"], ["--speed", "0"], ["--fence-vertices", "2"], ["--fence-margin", "-1"]):
        with pytest.raises(SystemExit) as exc:  # refused by the option table's ranges: one usage line, exit 2
            cli.main(["export", plan_path, "-o", str(tmp_path / "m.csv"), *bad])
        assert exc.value.code == 2
    assert _leftovers(tmp_path) == ["plan.geojson"]


# ---------------------------------------------------------------- line names, typed KML, the CRS companion


TIES = {"congaree_long": 14, STANDIN: 16}[MASK_REACH]  # 4.1 km and 4.5 km at 300 m


@pytest.fixture(scope="module")
def congaree_mcover():
    from conftest import plan_of

    return plan_of(MASK_REACH, "mcover")


@pytest.fixture(scope="module")
def congaree_tied():
    """L-cover of the mask reach with a tie every 300 m (TIES of them), flown from the downstream end."""
    from conftest import cases, channel_of
    from rivercover_core.coverage.planners import make_plan

    c = cases()[MASK_REACH]
    return make_plan(channel_of(MASK_REACH), "lcover", c["spacing_m"], start_lonlat=c["start"], tie_spacing=300.0)


READ_KML_WITH_GDAL = """
import json, sys
from osgeo import ogr
source = ogr.GetDriverByName("LIBKML").Open(sys.argv[1])  # kept: a layer outlives no dataset
layer = source.GetLayerByName(sys.argv[2])
d = layer.GetLayerDefn()
fields = [d.GetFieldDefn(i) for i in range(d.GetFieldCount())]
print(json.dumps({"types": {f.GetName(): f.GetTypeName() for f in fields},
                  "rows": [{f.GetName(): feature.GetField(f.GetName()) for f in fields} for feature in layer]}))
"""


def read_kml_with_gdal(path: str, layer: str) -> dict:
    """A KML layer through GDAL's LIBKML driver, what QGIS uses: Debian's GDAL in its own process
    (its osgeo and pip's rasterio/pyogrio GDAL in one process crash)."""
    import subprocess

    out = subprocess.run(["/usr/bin/python3", "-c", READ_KML_WITH_GDAL, path, layer], capture_output=True,
                         text=True, timeout=60)
    if out.returncode != 0 and "No module named 'osgeo'" in out.stderr:
        pytest.skip("Debian's GDAL Python bindings (python3-gdal) are not installed")
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def survey_names_by_format(plan, folder) -> dict:
    """The survey line names as GPX, HYPACK and KML (through GDAL's LIBKML driver) store them."""
    for ext in ("gpx", "lnw", "kml"):
        write_output(plan, str(folder / f"out.{ext}"))
    gpx = [r.findtext(f"{GPX}name") for r in etree.parse(str(folder / "out.gpx")).getroot().findall(f"{GPX}rte")]
    lnw = [line.name for line in read_lnw(str(folder / "out.lnw")).lines]
    kml = [row["Name"] for row in read_kml_with_gdal(str(folder / "out.kml"), "Survey")["rows"]]
    return {"gpx": gpx, "lnw": lnw, "kml": kml}


@pytest.fixture(scope="module")
def islands_mcover():
    """M-cover of a synthetic 80 m river with two islands: 10 of its 50 passes are driven in pieces round
    them (the Congaree's M-cover drove 34 passes in 68 legs until the spacing became a maximum; now none)."""
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.synth import SynthParams, make_synth
    from rivercover_core.model.channel import build_channel

    synth = make_synth(SynthParams(seed=7, width=80.0, length=2000.0, islands=2))
    return make_plan(build_channel(synth.river, synth.upstream, synth.downstream), "mcover", 20.0,
                     start_lonlat=synth.downstream)


def test_survey_lines_have_unique_names_in_every_format(islands_mcover, tmp_path):
    plan = islands_mcover
    names = survey_names_by_format(plan, tmp_path)
    survey = [i for i, leg in enumerate(plan.legs) if leg.kind == SURVEY]
    expected = [leg_names(plan.legs)[i] for i in survey]
    assert names["gpx"] == names["lnw"] == names["kml"] == expected
    assert len(set(expected)) == len(expected) == len(plan.passes)
    # a pass driven in pieces (round the clearance at a bank corner): one name per piece, in driving order
    ids = [plan.legs[i].pass_id for i in survey]
    split = next(p for p in ids if ids.count(p) > 1)
    pieces = [i for i in survey if plan.legs[i].pass_id == split]
    assert [expected[survey.index(i)] for i in pieces][:2] == [f"P{split:03d}_a", f"P{split:03d}_b"]


def test_leg_names_per_kind_are_unique_and_numbered_in_order():
    line = np.array([[0.0, 0.0], [1.0, 0.0]])
    legs = [Leg(SURVEY, line, pass_id=3), Leg(TRANSIT, line), Leg(SURVEY, line, pass_id=3), Leg("tie", line),
            Leg(SURVEY, line), Leg("tie", line), Leg(SURVEY, line, pass_id=1), Leg(TRANSIT, line)]
    assert leg_names(legs) == ["P003_a", "TRANSIT_001", "P003_b", "TIE_001", "L003", "TIE_002", "P001",
                               "TRANSIT_002"]
    # ties named by their own numbers (1 the most upstream), not by the order they are flown; pass numbers
    # and tie numbers are two series; a tie without a number follows the highest
    flown = [Leg(TIE, line, tie=3), Leg(SURVEY, line, pass_id=3), Leg(TIE, line, tie=1), Leg(TIE, line),
             Leg(TIE, line, tie=2)]
    assert leg_names(flown) == ["TIE_003", "P003", "TIE_001", "TIE_004", "TIE_002"]
    many = [Leg(SURVEY, line, pass_id=7) for _ in range(28)]
    assert leg_names(many)[25:] == ["P007_z", "P007_aa", "P007_ab"]


def test_kml_numbers_stay_numbers_in_gdal(congaree_mcover, tmp_path):
    plan = congaree_mcover
    write_output(plan, str(tmp_path / "out.kml"))
    read = read_kml_with_gdal(str(tmp_path / "out.kml"), "Survey")
    types = read["types"]
    assert {k: types[k] for k in ("seq", "pass_id", "cluster", "length_m", "direction")} == {
        "seq": "Integer", "pass_id": "Integer", "cluster": "Integer", "length_m": "Real", "direction": "String"}
    rows = [(r["seq"], r["pass_id"], r["length_m"]) for r in read["rows"]]
    survey = [i for i, leg in enumerate(plan.legs) if leg.kind == SURVEY]
    assert [r[0] for r in rows] == survey
    assert [r[1] for r in rows] == [plan.legs[i].pass_id for i in survey]
    np.testing.assert_allclose([r[2] for r in rows], [plan.legs[i].length for i in survey], atol=5e-4)


def test_the_hypack_crs_file_is_not_claimed_by_a_csv_beside_it(congaree_mcover, tmp_path):
    write_output(congaree_mcover, str(tmp_path / "out.lnw"))
    write_output(congaree_mcover, str(tmp_path / "out.csv"))
    assert sorted(os.listdir(tmp_path)) == ["out.csv", "out.csvt", "out.lnw", "out.lnw.prj", "out.prj"]
    # GDAL's CSV driver takes a same-named out.prj as the CSV's CRS: the CSV's own (WGS84), not HYPACK's UTM
    assert readers.read_csv(str(tmp_path / "out.csv")).layer.epsg == 4326
    assert read_lnw(str(tmp_path / "out.lnw")).epsg == congaree_mcover.epsg
    # the CSV's out.prj (in degrees) is not taken for a line file without its own out.lnw.prj
    os.remove(tmp_path / "out.lnw.prj")
    assert read_lnw(str(tmp_path / "out.lnw")).epsg is None
    # a line file written before, with its CRS in out.prj, still reads
    write_output(congaree_mcover, str(tmp_path / "out.lnw"))
    os.replace(tmp_path / "out.lnw.prj", tmp_path / "out.prj")
    assert read_lnw(str(tmp_path / "out.lnw")).epsg == congaree_mcover.epsg


def test_the_json_summary_and_the_messages_count_the_same_passes(tmp_path):
    from conftest import run_cli

    assert run_cli("synth", "-o", str(tmp_path), "--seed", "7", "--width", "80", "--length", "2000",
                   "--islands", "2")[0] == 0
    ends = {name: (tmp_path / f"{name}.txt").read_text().strip() for name in ("upstream", "downstream")}
    code, out, err = run_cli("plan", str(tmp_path / "river_mask.tif"), f"--upstream={ends['upstream']}",
                             f"--downstream={ends['downstream']}", "--spacing", "20", "--method", "mcover",
                             "-o", str(tmp_path / "lines.gpx"))
    summary = json.loads(out) if code == 0 else None
    assert code == 0, err
    assert f"{summary['passes']} survey passes in {summary['survey_legs']} survey legs" in err
    assert summary["passes"] < summary["survey_legs"]  # M-cover drives some passes in pieces round the islands


# ---------------------------------------------------------------- KML 2.2 schema, ties, names in GeoJSON

def test_kml_is_valid_kml_2_2_with_and_without_ties(small_plan, congaree_tied, tmp_path):
    """The OGC KML 2.2 schema puts a Document's Styles before its Schema (fastkml's strict parser refused
    the files before; GDAL tolerated them): valid against ogckml22.xsd, read by fastkml strictly and GDAL."""
    for name, plan in (("plain", small_plan), ("tied", congaree_tied)):
        path = str(tmp_path / f"{name}.kml")
        write_output(plan, path)
        read = readers.read_kml(path)
        survey = [i for i, leg in enumerate(plan.legs) if leg.kind == SURVEY]
        assert read.names("Survey") == [leg_names(plan.legs)[i] for i in survey]
        assert read.gdal_layers["Survey"] == len(survey)
        assert [p.name for p in read.placemarks] == ["launch"]
        assert len(read.folders.get("Ties", [])) == len(plan.ties) == (TIES if name == "tied" else 0)
        assert [p.data["seq"] for p in read.folders["Survey"]] == survey


def _tie_chainages(plan) -> np.ndarray:
    from conftest import channel_of

    channel = channel_of(MASK_REACH)
    return np.array([float(np.mean(channel.to_sn(np.asarray(leg.coords))[0])) for leg in plan.ties])


def test_ties_are_numbered_from_upstream_with_numbers_of_their_own_in_every_format(congaree_tied, tmp_path):
    """TIE_001 is the most upstream tie (chainage from the upstream end) in every format, and a tie has a
    `tie` number, not a pass number: before, TIE_001 was the first tie flown (the most downstream, at
    3,676 m of 4,117 m) and ties carried pass_id 1-14 beside survey passes 0-12."""
    plan = congaree_tied
    order = np.argsort(_tie_chainages(plan))
    assert [plan.ties[k].tie for k in order] == list(range(1, TIES + 1))
    assert all(leg.pass_id is None for leg in plan.ties)
    by_number = {f"TIE_{leg.tie:03d}": leg.tie for leg in plan.ties}
    for ext in ("gpx", "kml", "geojson", "csv", "lnw"):
        write_output(plan, str(tmp_path / f"out.{ext}"))

    gpx = readers.read_gpx(str(tmp_path / "out.gpx"))
    ties = [r for r in gpx.routes if r.type == TIE]
    assert sorted(r.name for r in ties) == sorted(by_number) and all(r.desc == f"tie {by_number[r.name]}" for r in ties)
    assert not any("pass" in (r.desc or "") for r in ties)

    kml = readers.read_kml(str(tmp_path / "out.kml"))
    assert {p.name: p.data["tie"] for p in kml.folders["Ties"]} == by_number
    assert not any("pass_id" in p.data for p in kml.folders["Ties"])
    assert not any("tie" in p.data for p in kml.folders["Survey"])

    layer = readers.read_geojson(str(tmp_path / "out.geojson")).layer
    legs = [r for r in layer.rows if r["kind"] == TIE]
    assert {r["name"]: r["tie"] for r in legs} == by_number and all(r["pass_id"] is None for r in legs)
    points = [r for r in layer.rows if r["kind"] == "waypoint" and r["leg_kind"] == TIE]
    assert points and all(by_number[r["line"]] == r["tie"] and r["pass_id"] is None for r in points)

    rows = readers.read_csv(str(tmp_path / "out.csv")).layer.rows
    on_ties = [r for r in rows if r["kind"] == TIE]
    assert on_ties and all(r["pass"] is None and r["tie"] == by_number[r["line"]] for r in on_ties)
    assert {r["pass"] for r in rows if r["kind"] == SURVEY} == {leg.pass_id for leg in plan.passes}

    lnw = readers.read_lnw(str(tmp_path / "out.lnw"))
    assert sorted(n for n in lnw.names if n.startswith("TIE_")) == sorted(by_number)
    assert lnw.names == [n for n in gpx.route_names]


def test_the_saved_plan_geojson_names_its_legs_as_the_line_files(congaree_tied, tmp_path):
    """Leg features carry the name of the same line in the LNW/GPX/KML files (P024, P024_a, TIE_001,
    TRANSIT_003), so GIS layers join to the sonar's lines; read_plan keeps working, and a plan saved
    before (no names, ties numbered in pass_id) loads with the same names."""
    plan = congaree_tied
    path = str(tmp_path / "plan.geojson")
    write_output(plan, path)
    write_output(plan, str(tmp_path / "lines.lnw"))
    read = readers.read_geojson(path)
    names = [read.layer.rows[i]["name"] for i in read.legs]
    assert names == leg_names(plan.legs)
    lines = [read.layer.rows[i]["name"] for i in read.legs if read.layer.rows[i]["kind"] != TRANSIT]
    assert lines == readers.read_lnw(str(tmp_path / "lines.lnw")).names
    back = read_plan(path)
    assert leg_names(back.legs) == names and [leg.tie for leg in back.legs] == [leg.tie for leg in plan.legs]

    older = json.load(open(path, encoding="utf-8"))
    for feature in older["features"]:
        properties = feature["properties"]
        properties.pop("name", None)
        if properties.get("kind") == TIE:
            properties["pass_id"] = properties.pop("tie")
    (tmp_path / "older.geojson").write_text(json.dumps(older), encoding="utf-8")
    again = read_plan(str(tmp_path / "older.geojson"))
    assert leg_names(again.legs) == names
    assert [(leg.pass_id, leg.tie) for leg in again.legs] == [(leg.pass_id, leg.tie) for leg in plan.legs]


MULTIBEAM = ("--sensor", "multibeam", "--swath-angle", "120", "--min-depth", "1.5")


def test_export_thins_a_saved_plan_with_its_own_deviation(tmp_path, capsys):
    """A multibeam plan is thinned to at most a tenth of its narrowest swath (0.47 m on the Congaree); `export`
    of the saved plan thinned at the option's 1 m before (fewer waypoints in fewer parts than plan -o's).
    Now it takes the plan's own: the same waypoints, every plan vertex within 0.47 m."""
    c = cases()[MASK_REACH]
    reach = [shared_file(c["file"]), "--upstream", "{},{}".format(*c["upstream"]), "--downstream",
             "{},{}".format(*c["downstream"]), "--start", "{},{}".format(*c["start"]), *MULTIBEAM, "--depth-raster",
             shared_file(c["depth_raster_synthetic"]), "--quiet"]
    saved, planned, exported = (str(tmp_path / name) for name in ("plan.geojson", "plan.waypoints", "export.waypoints"))
    assert cli.main(["plan", *reach, "-o", saved]) == 0
    assert cli.main(["plan", *reach, "-o", planned, "--no-fence"]) == 0
    capsys.readouterr()
    assert cli.main(["--quiet", "export", saved, "-o", exported]) == 0
    exported_parts = [p for p in capsys.readouterr().out.split() if p.endswith(".waypoints")]
    plan = read_plan(saved)
    assert 0.4 < plan.design.max_deviation < 0.55
    planned_parts = sorted(str(p) for p in tmp_path.glob("plan_*.waypoints"))
    assert len(planned_parts) == len(exported_parts) == 4
    missions = [[readers.read_waypoints(p) for p in parts] for parts in (planned_parts, sorted(exported_parts))]
    for a, b in zip(*missions):  # the saved plan keeps 1e-9 degrees: a waypoint may round to the next 1e-7
        np.testing.assert_allclose(a.waypoints_lonlat, b.waypoints_lonlat, rtol=0, atol=1.01e-7)
    route = np.vstack([m.waypoints_lonlat for m in missions[1]])
    assert len(route) - (len(planned_parts) - 1) == len(route_from_plan(plan, plan.design.max_deviation)) > 1400  # parts share their ends
    line = shapely.LineString(to_metres(route, plan.epsg))
    vertices = np.vstack([leg.coords for leg in plan.legs])
    assert shapely.distance(shapely.points(vertices), line).max() <= plan.design.max_deviation
    # an explicit --max-deviation still wins
    assert cli.main(["--quiet", "export", saved, "-o", str(tmp_path / "coarse.waypoints"), "--max-deviation", "1"]) == 0
    assert len([p for p in capsys.readouterr().out.split() if p.endswith(".waypoints")]) == 2


def test_qgis_export_thins_a_saved_plan_with_its_own_deviation(plugin, tmp_path):
    """The QGIS export algorithm resolves MAX_DEVIATION as the CLI does: left empty, the plan's own."""
    from qgis_inprocess import run

    from dataclasses import replace

    built = build_plan(n_passes=3, pass_length=600.0, spacing=5.0)
    path = _saved_plan(replace(built, design=replace(built.design, max_deviation=0.5)), tmp_path)  # 5 m / 10
    plan = read_plan(path)
    own, coarse = str(tmp_path / "own.waypoints"), str(tmp_path / "coarse.waypoints")
    run("exportmission", {"INPUT": path, "OUTPUT": own})
    run("exportmission", {"INPUT": path, "OUTPUT": coarse, "MAX_DEVIATION": 1.0})
    assert len(readers.read_waypoints(own).waypoints_lonlat) == len(route_from_plan(plan, 0.5)) == 191
    assert len(readers.read_waypoints(coarse).waypoints_lonlat) == len(route_from_plan(plan, 1.0)) == 131


# ---------------------------------------------------------------- the real readers (tests/readers.py)

def fenced_files(plan, folder) -> list[str]:
    """Every format of `plan` written into `folder`, missions with a fence round its route."""
    water = shapely.box(X0 - 200.0, Y0 - 200.0, X0 + 800.0, Y0 + 300.0)
    paths = []
    for extension in FORMATS:
        paths += write_output(plan, str(folder / f"out{extension}"), water=water)
    return paths


def test_every_written_file_reads_back_in_its_real_reader(small_plan, tmp_path):
    paths = fenced_files(small_plan, tmp_path)
    # the .waypoints and the .plan each write the mission's out.fence and out.rally beside them
    assert sorted({os.path.basename(p) for p in paths}) == sorted(
        ["out.waypoints", "out.fence", "out.rally", "out.rivercover.geojson", "out.plan", "out.gpx", "out.kml", "out.geojson", "out.csv",
         "out.csvt", "out.prj", "out.lnw", "out.lnw.prj"])
    read = {os.path.splitext(p)[1]: readers.read_output(p) for p in paths}
    route = route_from_plan(small_plan, 1.0)
    lonlat = small_plan.to_lonlat(route.xy)
    for mission in (read[".waypoints"], read[".plan"].mission):
        np.testing.assert_allclose(mission.waypoints_lonlat, lonlat, rtol=0, atol=1e-7)
        assert mission.item_count == len(route) + 2 and mission.commands[:2] == [16, 178]
    for fence in (read[".fence"], read[".plan"].fence):
        assert fence.contains(lonlat).all() and fence.contains([read[".waypoints"].home_lonlat]).all()
        assert fence.store_bytes == 4 + 2 + 8 * fence.item_count + 1 <= readers.FENCE_STORE_BYTES
    np.testing.assert_allclose(read[".rally"].points_lonlat, [read[".waypoints"].home_lonlat], atol=1e-7)
    assert read[".gpx"].route_names == read[".lnw"].names == ["P001", "P002", "P003"]
    assert read[".kml"].names("Survey") == ["P001", "P002", "P003"]
    np.testing.assert_allclose(read[".csv"].lonlat, lonlat, rtol=0, atol=1e-9)
    np.testing.assert_allclose(read[".geojson"].waypoints_lonlat, lonlat, rtol=0, atol=1e-9)
    assert read[".lnw"].epsg == EPSG


def _edit(path: str, old: str, new: str, count: int = 1) -> None:
    text = open(path, encoding="utf-8").read()
    assert old in text, old
    open(path, "w", encoding="utf-8").write(text.replace(old, new, count))


def _kml_style_after_schema(path):
    """The element order written before: the Schema first, then the Styles."""
    from lxml import etree

    tree = etree.parse(path)
    doc = tree.getroot()[0]
    schema = doc.find(f"{KML}Schema")
    doc.remove(schema)
    doc.insert(2, schema)
    tree.write(path, xml_declaration=True, encoding="UTF-8")


def _fence_vertex_count(path):
    lines = open(path, encoding="utf-8").read().splitlines()
    fields = lines[1].split("\t")
    fields[4] = str(float(fields[4]) + 1)
    open(path, "w", encoding="utf-8").write("\n".join([lines[0], "\t".join(fields), *lines[2:]]) + "\n")


def _json_edit(change):
    def edit(path):
        doc = json.load(open(path, encoding="utf-8"))
        change(doc)
        open(path, "w", encoding="utf-8").write(json.dumps(doc))
    return edit


BROKEN = [
    ("out.kml", _kml_style_after_schema, "not valid KML 2.2"),
    ("out.kml", lambda p: _edit(p, "<name>P002</name>", "<name>P001</name>"), "placemark names repeat"),
    ("out.gpx", lambda p: _edit(p, "<name>P002</name>", "<name>P001</name>"), "route names repeat"),
    ("out.waypoints", lambda p: _edit(p, "\n2\t", "\n7\t"), "numbered '7'"),
    ("out.waypoints", lambda p: _edit(p, "\t1\n", "\t0\n", 3), "autocontinue 0"),
    ("out.fence", _fence_vertex_count, "polygon"),
    ("out.rally", lambda p: _edit(p, "\t5100\t", "\t16\t"), "not a rally point"),
    ("out.plan", _json_edit(lambda d: d.pop("geoFence")), "no 'geoFence'"),
    ("out.plan", _json_edit(lambda d: d["mission"]["items"][0]["params"].pop()), "7 numbers or nulls"),
    ("out.plan", _json_edit(lambda d: d["mission"]["items"][1].update(doJumpId=1)), "doJumpId values repeat"),
    ("out.plan", _json_edit(lambda d: d["rallyPoints"].update(points=[[33.8, -81.0]])), "lat, lon, alt"),
    ("out.csvt", os.remove, "not Point"),
    ("out.prj", os.remove, "not EPSG:4326"),
    ("out.geojson", _json_edit(lambda d: d["features"][1]["geometry"].update(coordinates=[[-81.0, 33.8]])),
     "feature 1: GEOS cannot build its geometry"),
    ("out.lnw", lambda p: _edit(p, "LNS 3", "LNS 4"), "expected 'LIN <count>'"),
    ("out.lnw", lambda p: _edit(p, "LNN P002", "LNN P001"), "line names repeat"),
]


@pytest.mark.parametrize("name, breaks, message", BROKEN, ids=[f"{n}-{m}" for n, _, m in BROKEN])
def test_the_readers_refuse_what_their_software_refuses(small_plan, tmp_path, name, breaks, message):
    """Each reader fails on a file its real reader (or the vehicle, or QGroundControl) would refuse or
    misread, with a message that names the rule."""
    fenced_files(small_plan, tmp_path)
    breaks(str(tmp_path / name))
    target = str(tmp_path / name.replace(".csvt", ".csv").replace(".prj", ".csv"))
    with pytest.raises(AssertionError, match=message):
        readers.read_output(target)


def test_the_fence_readers_take_circle_exclusions(small_plan, tmp_path):
    """MAV_CMD_NAV_FENCE_CIRCLE_EXCLUSION (5004, param1 radius) in a .fence and geoFence.circles in a
    .plan: read, counted 13 bytes each, and a point inside the circle is outside the fence."""
    fenced_files(small_plan, tmp_path)
    centre = small_plan.to_lonlat(np.array([X0 + 300.0, Y0 + 20.0]))
    fence = str(tmp_path / "out.fence")
    rows = open(fence, encoding="utf-8").read().splitlines()
    circle = "\t".join(map(str, [len(rows) - 1, 0, 0, 5004, 25.0, 0, 0, 0, f"{centre[1]:.8f}", f"{centre[0]:.8f}", 0, 1]))
    open(fence, "w", encoding="utf-8").write("\n".join([*rows, circle]) + "\n")
    _json_edit(lambda d: d["geoFence"]["circles"].append(
        {"circle": {"center": [centre[1], centre[0]], "radius": 25.0}, "inclusion": False, "version": 1}))(
        str(tmp_path / "out.plan"))
    near = small_plan.to_lonlat(np.array([[X0 + 300.0, Y0 + 30.0], [X0 + 300.0, Y0 + 60.0]]))  # 10 m and 40 m off
    for read in (readers.read_fence(fence), readers.read_qgc_plan(str(tmp_path / "out.plan")).fence):
        assert read.circles == [(False, pytest.approx(tuple(centre), abs=1e-8), 25.0)]
        assert read.store_bytes == 4 + 2 + 8 * len(read.polygons[0][1]) + 13 + 1
        assert read.contains(near).tolist() == [False, True]
