"""rivercover:qa and rivercover:infill in QGIS (issue 26): in this process (processing.run, with their layers
styled) and through qgis_process with the installed plugin zip, on the simulated Special survey of the
Congaree (tests/simulated_multibeam.py) as a LAZ point cloud."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest

pytestmark = pytest.mark.qgis

from conftest import MASK_REACH, cases, shared_file  # noqa: E402
import simulated_multibeam as sm  # noqa: E402

EPSG = sm.EPSG


def point(lonlat) -> str:
    return f"{lonlat[0]},{lonlat[1]} [EPSG:4326]"


@pytest.fixture(scope="module")
def survey_laz(tmp_path_factory):
    """A quarter of the survey's soundings (every 4th: fewer to read in QGIS; the holidays stay)."""
    run = sm.congaree_run()
    return sm.write_laz(run.soundings[::4], str(tmp_path_factory.mktemp("qgis-qa") / "survey.laz"), EPSG)


def qa_params(laz, folder) -> dict:
    c = cases()[MASK_REACH]
    return {"SOUNDINGS": [laz], "WATER": shared_file(c["file"]), "UPSTREAM": point(c["upstream"]),
            "DOWNSTREAM": point(c["downstream"]), "STANDARD": "1a", "DEPTH_RASTER": shared_file(sm.DEPTH_FILE),
            "MIN_DEPTH": sm.MIN_DEPTH, "OUTPUT": os.path.join(folder, "qa.tif"),
            "HOLIDAYS_FILE": os.path.join(folder, "holidays.geojson"), "REPORT": os.path.join(folder, "report.html")}


def infill_params(holidays, folder) -> dict:
    c = cases()[MASK_REACH]
    return {"HOLIDAYS": holidays, "WATER": shared_file(c["file"]), "UPSTREAM": point(c["upstream"]),
            "DOWNSTREAM": point(c["downstream"]), "START": point(c["start"]), "SWATH_ANGLE": 120.0,
            "DEPTH_RASTER": shared_file(sm.DEPTH_FILE), "MIN_DEPTH": sm.MIN_DEPTH, "FENCE_VERTICES": 80,
            "MISSION": os.path.join(folder, "infill.waypoints")}


def cli_summary(laz, folder) -> dict:
    """What `rivercover qa` says of the same file: the numbers QGIS must give."""
    import contextlib
    import io

    from rivercover_core.cli import main

    c = cases()[MASK_REACH]
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        assert main(["qa", laz, "--water", shared_file(c["file"]), f"--upstream={c['upstream'][0]},{c['upstream'][1]}",
                     f"--downstream={c['downstream'][0]},{c['downstream'][1]}", "--standard", "1a", "--depth-raster",
                     shared_file(sm.DEPTH_FILE), "--min-depth", str(sm.MIN_DEPTH), "-o",
                     os.path.join(folder, "cli.tif"), "-q"]) == 0
    return json.loads(buffer.getvalue())


def test_qa_and_infill_in_process_with_their_layers(plugin, survey_laz, tmp_path):
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback, QgsProject, QgsRasterLayer

    from qgis_inprocess import layer_of, rows, run

    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    params = qa_params(survey_laz, str(tmp_path))
    params["HOLIDAYS"] = "memory:"
    result = run("qa", params, context=context)
    expected = cli_summary(survey_laz, str(tmp_path))
    assert result["HOLIDAY_COUNT"] == expected["holidays"]["count"] > 0
    assert result["DENSE_SHARE"] == expected["dense_share"] and result["PASSED"] == 0
    summary = json.loads(result["SUMMARY"])
    assert summary["orders"]["2"]["pass"] is True and summary["resolution_m"] == 1.0
    holidays = layer_of(result["HOLIDAYS"], context)
    assert holidays.featureCount() == result["HOLIDAY_COUNT"]
    assert {r["name"] for r in rows(holidays)} == {f"H{k:03d}" for k in range(1, result["HOLIDAY_COUNT"] + 1)}
    grid = QgsRasterLayer(result["OUTPUT"], "qa")
    assert grid.isValid() and grid.bandCount() == 4 and grid.rasterUnitsPerPixelX() == 1.0
    assert "Order 1a: FAIL" in open(result["REPORT"]).read()

    params = infill_params(result["HOLIDAYS_FILE"], str(tmp_path))
    params["INFILL"] = "memory:"
    out = run("infill", params, context=context)
    assert out["HOLIDAYS_PLANNED"] > 0 and out["ON_LAND_M"] == 0.0
    files = out["MISSION_FILES"].split(";")
    assert files[0].endswith("infill.waypoints") and any(f.endswith(".fence") for f in files)
    from mission_checks import check_missions
    from conftest import channel_of

    channel = channel_of(MASK_REACH)
    assert check_missions(files, channel.river.water, channel.river.epsg)
    legs = layer_of(out["INFILL"], context)
    assert sum(1 for r in rows(legs) if r["kind"] == "survey") >= out["HOLIDAYS_PLANNED"]


def test_loaded_qa_layers_are_styled(plugin, survey_laz, tmp_path):
    import processing
    from qgis.core import QgsProject

    params = qa_params(survey_laz, str(tmp_path))
    params["HOLIDAYS"] = "TEMPORARY_OUTPUT"
    before = set(QgsProject.instance().mapLayers())
    processing.runAndLoadResults("rivercover:qa", params)
    new = {layer.name(): layer for key, layer in QgsProject.instance().mapLayers().items() if key not in before}
    try:
        assert new["Holidays"].renderer().symbol().color().name() == "#dc2626"
        grid = next(layer for name, layer in new.items() if name.startswith("QA grid"))
        assert grid.renderer().type() == "singlebandpseudocolor" and grid.renderer().band() == 1
    finally:
        QgsProject.instance().removeMapLayers(list(new))


def test_qa_and_infill_through_qgis_process(survey_laz, tmp_path):
    from qgis_install import QGIS_PROCESS, install

    if not os.path.exists(QGIS_PROCESS):
        pytest.skip(f"{QGIS_PROCESS} not found (make qgis)")
    installed = install(str(tmp_path / "qgis-process"))
    params = qa_params(survey_laz, str(tmp_path))
    params["HOLIDAYS"] = str(tmp_path / "holidays.gpkg")
    args = [f"{k}={v[0] if isinstance(v, list) else v}" for k, v in params.items()]
    out = installed.run("run", "rivercover:qa", "--json", "--", *args)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    results = json.loads(out.stdout)["results"]
    expected = cli_summary(survey_laz, str(tmp_path))
    assert results["HOLIDAY_COUNT"] == expected["holidays"]["count"] and results["PASSED"] == 0
    import pyogrio

    assert pyogrio.read_info(results["HOLIDAYS"])["features"] == results["HOLIDAY_COUNT"]
    params = infill_params(results["HOLIDAYS_FILE"], str(tmp_path))
    params["INFILL"] = str(tmp_path / "infill.gpkg")
    out = installed.run("run", "rivercover:infill", "--json", "--", *[f"{k}={v}" for k, v in params.items()])
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    results = json.loads(out.stdout)["results"]
    assert results["HOLIDAYS_PLANNED"] > 0 and results["ON_LAND_M"] == 0.0
    assert os.path.exists(results["MISSION"]) and pyogrio.read_info(results["INFILL"])["features"] > 0
