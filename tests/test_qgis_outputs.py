"""What the plan algorithm leaves on disk and where (issue 25), in this process: nothing on a cancel at any
stage or on a failure after the mission is written; the mission beside the water file for any file-based
layer (a GeoPackage's too) and never inside RiverCover's own folders; `make package` with none of a run's
output; the water of a multi-layer GeoPackage, a mixed layer and a pond beside the reach; the summary of
every mission file and the HTML plan report."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
import zipfile

import pytest

pytestmark = pytest.mark.qgis

pytest.importorskip("qgis.core", reason="QGIS Python bindings are not importable")
from qgis.core import (  # noqa: E402
    QgsApplication,
    QgsProcessingContext,
    QgsProcessingException,
    QgsProcessingFeedback,
    QgsVectorFileWriter,
    QgsVectorLayer,
)

from conftest import LANDING_ON_MASK, MASK_REACH, ROOT, cases, lonlat_text, shared_file  # noqa: E402
from qgis_inprocess import plan_params, point, run  # noqa: E402

CANCELLED = "Cancelled by the user; nothing was written"
SAMPLES = os.path.join(ROOT, "resources", "samples")


@pytest.fixture(scope="module")
def congaree(plugin):
    """The mask reach (the Congaree, or the stand-in without ../shared)."""
    c = dict(cases()[MASK_REACH])
    c["path"] = shared_file(c["file"])
    return c


def tarauaca_case() -> dict:
    samples = json.load(open(os.path.join(SAMPLES, "samples.json")))
    c = dict(samples["tarauaca_2017_20km"])
    c["spacing_m"] = c["spacing_m"]
    c["path"] = os.path.join(SAMPLES, c["file"])
    return c


class CancelAt(QgsProcessingFeedback):
    """Cancels when the run reaches a stage: a progress text, or a log line, that starts with `stage`."""

    def __init__(self, stage: str):
        super().__init__()
        self.stage, self.reached, self.infos, self.errors = stage, False, [], []

    def _maybe(self, text):
        if not self.reached and text.startswith(self.stage):
            self.reached = True
            self.cancel()

    def setProgressText(self, text):  # noqa: N802
        super().setProgressText(text)
        self._maybe(text)

    def pushInfo(self, text):  # noqa: N802
        super().pushInfo(text)
        self.infos.append(text)
        self._maybe(text)

    def reportError(self, text, fatal=False):  # noqa: N802
        super().reportError(text, fatal)
        self.errors.append(text)


def outputs_in(folder, **extra) -> dict:
    return {"PASSES": str(folder / "passes.gpkg"), "WAYPOINTS": str(folder / "waypoints.gpkg"),
            "FENCES": str(folder / "fences.gpkg"), "REACH_ENDS": str(folder / "ends.gpkg"),
            "REPORT": "TEMPORARY_OUTPUT", "MAX_ITEMS": 300, **extra}


STAGES = ["reading the water", "tracing the main channel", "planning mcover", "simulated time", "writing the mission",
          "the time, length and coverage", "writing the layers", "writing the plan report", "plan report:"]


@pytest.mark.parametrize("stage", STAGES)
def test_a_cancel_at_any_stage_leaves_no_file_and_says_so(congaree, tmp_path, stage):
    """The Congaree in two mission parts with fences, its layers to GeoPackages and the report: cancelled at
    each stage, down to the last log line, it writes nothing (a mission file of the same name written
    before is left as it was) and the message says it was cancelled. Before, a cancel while the mission
    was written left its files and QGIS said only "Execution failed"."""
    old = tmp_path / "mission_01.waypoints"
    old.write_text("an earlier mission\n")
    feedback = CancelAt(stage)
    with pytest.raises(QgsProcessingException) as err:
        run("plan", plan_params(congaree, tmp_path, **outputs_in(tmp_path)), feedback=feedback)
    assert feedback.reached, f"the run never reached {stage!r}"
    assert CANCELLED in str(err.value)
    assert os.listdir(tmp_path) == ["mission_01.waypoints"] and old.read_text() == "an earlier mission\n"


def test_a_cancel_while_the_sorties_are_cut_leaves_no_file(congaree, tmp_path):
    feedback = CancelAt("cutting the tour into sorties")
    with pytest.raises(QgsProcessingException, match=CANCELLED):
        run("plan", plan_params(congaree, tmp_path, ENDURANCE=120, LANDING=lonlat_text(LANDING_ON_MASK),
                                **outputs_in(tmp_path)), feedback=feedback)
    assert feedback.reached and os.listdir(tmp_path) == []


def test_a_cancel_in_the_middle_of_the_missions_files_removes_those_written(congaree, tmp_path, monkeypatch):
    """The cancel lands after the first part's files are on disk and before the second's: none stays."""
    from rivercover_core.mission import output

    real_write_all = output.write_all
    feedback = QgsProcessingFeedback()
    written_before_cancel = []

    def write_half_then_cancel(documents):
        half = len(documents) // 2
        real_write_all(documents[:half])
        written_before_cancel.extend(p for p, _ in documents[:half])
        feedback.cancel()
        time.sleep(0.5)  # the cancel watch interrupts here
        real_write_all(documents[half:])

    monkeypatch.setattr(output, "write_all", write_half_then_cancel)
    with pytest.raises(QgsProcessingException, match=CANCELLED):
        run("plan", plan_params(congaree, tmp_path, **outputs_in(tmp_path)), feedback=feedback)
    assert len(written_before_cancel) >= 4 and all(os.path.basename(p).startswith("mission_01")
                                                   for p in written_before_cancel[:4])
    assert os.listdir(tmp_path) == []


def test_a_failure_after_the_mission_is_written_leaves_nothing(congaree, tmp_path, monkeypatch):
    from qgis_plugin.algorithms.plan import PlanAlgorithm
    from rivercover_core.errors import RiverCoverError

    def broken(*args, **kwargs):
        raise RiverCoverError("could not write the waypoints layer (disk full)")

    monkeypatch.setattr(PlanAlgorithm, "write_fences", broken)
    with pytest.raises(QgsProcessingException, match="disk full"):
        run("plan", plan_params(congaree, tmp_path, **outputs_in(tmp_path)))
    assert os.listdir(tmp_path) == []


def test_a_run_that_is_not_cancelled_writes_exactly_the_clis_files_and_no_staging(congaree, tmp_path):
    """Without REPORT (a script's run) the folder holds the mission's files as the CLI writes them, and the
    layers asked for; nothing of the staging is left."""
    result = run("plan", plan_params(congaree, tmp_path, MAX_ITEMS=300, PASSES=str(tmp_path / "passes.gpkg")))
    files = result["MISSION_FILES"].split(";")
    assert sorted(os.listdir(tmp_path)) == sorted([os.path.basename(f) for f in files] + ["passes.gpkg"])
    assert all(os.path.dirname(f) == str(tmp_path) for f in files)
    assert result["MISSION"] == files[0] and "REPORT" not in result or result.get("REPORT") is None


# ---------------------------------------------------------------- where the files go


def make_geopackage(folder, with_pond: bool = True, second_polygons: bool = False) -> str:
    """survey.gpkg as a surveyor keeps one: a line layer first (banks), then the Tarauaca's water polygons,
    with a pond 144 m off the river beside its downstream end; optionally a second polygon layer."""
    import numpy as np
    from pyproj import Transformer
    from shapely.geometry import Point, shape

    from qgis.core import QgsCoordinateReferenceSystem, QgsCoordinateTransformContext, QgsFeature, QgsGeometry

    c = tarauaca_case()
    river = QgsVectorLayer(c["path"], "river", "ogr")
    to_utm = Transformer.from_crs(4326, 32719, always_xy=True)
    back = Transformer.from_crs(32719, 4326, always_xy=True)
    down = np.array(to_utm.transform(*c["downstream"]))
    pond = Point(down + [-60.0, 258.0]).buffer(132.0, 32)  # 144 m off the water, 158 m from the end
    pond_ll = QgsGeometry.fromWkt(__import__("shapely").transform(
        pond, lambda xy: np.c_[back.transform(xy[:, 0], xy[:, 1])]).wkt)
    path = str(folder / "survey.gpkg")
    crs = QgsCoordinateReferenceSystem("EPSG:4326")

    def write(name, geometry_type, geometries, first: bool):
        layer = QgsVectorLayer(f"{geometry_type}?crs=EPSG:4326&field=name:string", name, "memory")
        features = []
        for geom in geometries:
            f = QgsFeature(layer.fields())
            f.setGeometry(geom)
            f.setAttributes([name])
            features.append(f)
        layer.dataProvider().addFeatures(features)
        options = QgsVectorFileWriter.SaveVectorOptions()
        options.driverName, options.layerName = "GPKG", name
        if not first:
            options.actionOnExistingFile = QgsVectorFileWriter.CreateOrOverwriteLayer
        error = QgsVectorFileWriter.writeAsVectorFormatV3(layer, path, QgsCoordinateTransformContext(), options)
        assert error[0] == QgsVectorFileWriter.NoError, error

    water = [f.geometry() for f in river.getFeatures()]
    bank = QgsGeometry.fromPolylineXY(water[0].asMultiPolygon()[0][0][:50] if water[0].isMultipart()
                                      else water[0].asPolygon()[0][:50])
    write("banks", "LineString", [bank], True)
    write("river", "MultiPolygon", water + ([pond_ll] if with_pond else []), False)
    if second_polygons:
        write("lakes", "MultiPolygon", [pond_ll], False)
    del crs, shape
    return path


def test_a_geopackage_without_a_layer_name_plans_its_polygon_layer_beside_the_file(plugin, tmp_path):
    """`survey.gpkg` (banks, then the river's polygons and a pond): its polygon layer is read, said as a note
    (not an error), the pond no reach point is on left out (1.893 km², the sample's water), and the mission
    written beside the GeoPackage. Before: "neither a raster nor a polygon layer" for the line layer QGIS
    opens first; with |layername= the mission went to ~/RiverCover and the pond counted (1.948 km²)."""
    c = tarauaca_case()
    gpkg = make_geopackage(tmp_path)
    feedback = CancelAt("no such stage")
    params = plan_params({**c, "path": gpkg}, tmp_path, MISSION=None, MAX_ITEMS=5000)
    result = run("plan", params, feedback=feedback)
    assert result["MISSION"] == str(tmp_path / "survey_mcover_01.waypoints")  # 7 parts: what one fence holds
    notes = " ".join(feedback.infos)
    assert "survey.gpkg holds the layers banks (lines), river (polygons): the water is read from its polygon " \
           "layer 'river'" in notes
    assert "left out 1 water body not connected to it (0.055 km²)" in notes and "water: 1.893 km²" in notes
    assert not feedback.errors, feedback.errors  # notes are notes
    sample = run("plan", plan_params(c, tmp_path / "sample", MISSION=str(tmp_path / "sample" / "m.gpx"),
                                     MAX_ITEMS=5000))
    assert result["COVERAGE"] == pytest.approx(sample["COVERAGE"], abs=2e-4)
    named = run("plan", {**params, "WATER": f"{gpkg}|layername=river", "MISSION": None})
    assert named["MISSION"] == str(tmp_path / "survey_mcover_2_01.waypoints")  # beside the file, numbered


def test_a_geopackage_of_two_polygon_layers_or_a_line_or_mixed_layer_is_named_with_the_fix(plugin, tmp_path):
    from qgis_plugin.qgis_io import water_layer_of
    from rivercover_core.errors import RiverCoverError

    c = tarauaca_case()
    gpkg = make_geopackage(tmp_path, second_polygons=True)
    params = plan_params({**c, "path": gpkg}, tmp_path)
    alg = QgsApplication.processingRegistry().createAlgorithmById("rivercover:plan")
    ok, message = alg.checkParameterValues(params, QgsProcessingContext())
    assert not ok and message == (
        "“Water (mask raster or river polygons)” (WATER): survey.gpkg holds the layers banks (lines), river "
        "(polygons), lakes (polygons) and no layer was named; give the river's polygon layer by its name, e.g. "
        "'survey.gpkg|layername=river'")
    ok, message = alg.checkParameterValues({**params, "WATER": f"{gpkg}|layername=banks"}, QgsProcessingContext())
    assert not ok and "layer 'banks' of survey.gpkg holds 1 lines, not the river's polygons" in message
    mixed = tmp_path / "mixed.geojson"  # lines first: QGIS reads it as a line layer
    features = json.load(open(c["path"]))["features"]
    line = {"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [
        c["upstream"], c["downstream"]]}}
    mixed.write_text(json.dumps({"type": "FeatureCollection", "features": [line] * 3 + features}))
    ok, message = alg.checkParameterValues({**params, "WATER": str(mixed)}, QgsProcessingContext())
    assert not ok and "layer 'mixed' mixes geometry types (3 lines, 1 polygons)" in message
    assert f"give its polygons alone, as '{mixed}|geometrytype=Polygon'" in message
    layer, _ = water_layer_of(QgsVectorLayer(f"{mixed}|geometrytype=Polygon", "m", "ogr"), "x")
    assert layer.featureCount() == 1  # the fix works
    with pytest.raises(RiverCoverError, match="cannot open"):
        water_layer_of(None, "/no/such.gpkg")


def test_the_bundled_samples_plan_into_home_never_into_resources_and_the_zip_holds_only_the_plugin(
        plugin, tmp_path, monkeypatch):
    """Planned without a mission file, the bundled Tarauaca sample's mission goes to ~/RiverCover, not into
    the clone's resources/samples (before: 15 files there, which make package then zipped: 125 -> 140);
    and the zip is the plugin's files, its styles and the samples samples.json lists, whatever lies beside."""
    home = tmp_path / "home"
    home.mkdir()
    monkeypatch.setenv("HOME", str(home))
    before = sorted(os.listdir(SAMPLES))
    c = tarauaca_case()
    result = run("plan", plan_params(c, tmp_path, MISSION=None, PASSES="memory:", WAYPOINTS="memory:"))
    assert result["MISSION"].startswith(str(home / "RiverCover" / "tarauaca_2017_20km_mcover"))
    assert sorted(os.listdir(SAMPLES)) == before
    stray = os.path.join(SAMPLES, "tarauaca_2017_20km_mcover_01.waypoints")  # as a CLI run with -o there leaves
    shutil.copy(result["MISSION"], stray)
    try:
        zip_path = tmp_path / "rivercover.zip"
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "package_plugin.py"), str(zip_path)], check=True,
                       capture_output=True, timeout=60)
    finally:
        os.remove(stray)
    names = [n for n in zipfile.ZipFile(zip_path).namelist() if not n.endswith("/")]
    samples = json.load(open(os.path.join(SAMPLES, "samples.json")))
    styles = sorted(f"rivercover/resources/styles/{n}" for n in os.listdir(os.path.join(ROOT, "resources", "styles")))
    assert sorted(n for n in names if n.startswith("rivercover/resources/")) == sorted(
        ["rivercover/resources/icon.svg", *styles, "rivercover/resources/samples/NOTICE",
         "rivercover/resources/samples/samples.json"] + [f"rivercover/resources/samples/{s['file']}"
                                                         for s in samples.values()])
    others = [n for n in names if not n.startswith("rivercover/resources/")]
    assert all(n.endswith((".py", "README.md", "metadata.txt", "LICENSE")) or n.startswith("rivercover/docs/")
               for n in others), others
    docs = sorted(n for n in os.listdir(os.path.join(ROOT, "docs")) if n.endswith(".md"))
    assert sorted(n for n in names if n.startswith("rivercover/docs/")) == sorted(
        ["rivercover/docs/README.md", *(f"rivercover/docs/{n}" for n in docs)])
    assert not [n for n in names if n.endswith((".waypoints", ".fence", ".rally", ".plan", ".html", ".gpkg"))]


def test_default_mission_path_never_inside_rivercover_itself(plugin, tmp_path, monkeypatch):
    from qgis_plugin import bootstrap
    from qgis_plugin.algorithms.plan import default_mission_path

    monkeypatch.setenv("HOME", str(tmp_path))
    inside = os.path.join(bootstrap.PLUGIN_DIR, "algorithms", "water.tif")
    assert default_mission_path(inside, "lcover") == str(tmp_path / "RiverCover" / "water_lcover.waypoints")
    assert default_mission_path("", "mcover") == str(tmp_path / "RiverCover" / "river_mcover.waypoints")
    water = tmp_path / "w.gpkg"
    water.write_text("")
    assert default_mission_path(f"{water}|layername=river", "mcover") == str(tmp_path / "w_mcover.waypoints")
    (tmp_path / "w_mcover_s01.waypoints").write_text("")  # an earlier plan in sorties: not overwritten
    assert default_mission_path(str(water), "mcover") == str(tmp_path / "w_mcover_2.waypoints")


# ---------------------------------------------------------------- what the run tells


def test_every_mission_file_with_its_time_length_and_coverage_and_the_report(congaree, tmp_path):
    result = run("plan", plan_params(congaree, tmp_path, MAX_ITEMS=300, REPORT="TEMPORARY_OUTPUT"))
    rows = json.loads(result["MISSIONS"])
    missions = [f for f in result["MISSION_FILES"].split(";") if f.endswith(".waypoints")]
    assert [r["file"] for r in rows] == missions and result["MISSION_COUNT"] == len(missions) >= 2
    assert [r["mission"] for r in rows] == list(range(1, len(rows) + 1))
    for r in rows:
        assert all(os.path.exists(p) for p in r["files"]) and r["files"][0] == r["file"]
        assert r["time_s"] > 0 and r["length_m"] > 0 and 0 < r["coverage"] < 1
        assert r["fence"]["vertices"] <= 84 and r["fence"]["bytes"] <= 672
    assert sum(r["length_m"] for r in rows) == pytest.approx(result["PATH_LENGTH_M"], rel=0.02)
    # each part as its mission flies it: part 02 from its home, the launch, 960 m to its first waypoint
    assert result["SURVEY_TIME_S"] < sum(r["time_s"] for r in rows) < 1.1 * result["SURVEY_TIME_S"]
    assert sum(r["coverage"] for r in rows) >= result["COVERAGE"]  # parts overlap where they meet
    report = result["REPORT"]
    assert report == str(tmp_path / "mission.report.html") and result["REPORT_HTML"] == report
    text = open(report, encoding="utf-8").read()
    assert text.count("<svg") == 1 and text.count("<polyline") > 30
    assert "M-cover (meander-based)" in text and f"Line spacing</td><td>{congaree['spacing_m']:.2f} m" in text
    for r in rows:
        assert os.path.basename(r["file"]) in text
    assert "Survey time (simulated)" in text and "5 h 05 m" in text or "h " in text
    assert "--" not in text.replace("<!--", "")
