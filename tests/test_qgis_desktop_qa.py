"""QGIS desktop (3.22, under Xvfb) with the installed plugin runs rivercover:qa and rivercover:infill as a
user's Processing run does (runAndLoadResults): the QA grid, the holidays and the infill lines are loaded
into the project with the plugin's styles, and the map canvas is kept as test-artifacts/qa_desktop.png."""
from __future__ import annotations

import json
import os
import shutil
import textwrap

import pytest

pytestmark = pytest.mark.qgis

from conftest import MASK_REACH, cases, shared_file  # noqa: E402
from qgis_install import install, plugin_profile, run_desktop  # noqa: E402
import simulated_multibeam as sm  # noqa: E402

DESKTOP_TIMEOUT = 300

for tool in ("xvfb-run", "qgis"):
    if shutil.which(tool) is None:  # pragma: no cover - depends on the machine
        pytest.skip(f"{tool} not found; install QGIS and Xvfb (make qgis)", allow_module_level=True)

STARTUP = textwrap.dedent('''
    import json, os, traceback
    from qgis.PyQt.QtCore import QTimer
    from qgis.core import QgsApplication, QgsProject
    import qgis.utils

    OUT, PNG = os.environ["RC_OUT"], os.environ["RC_PNG"]
    QA, INFILL = json.loads(os.environ["RC_QA"]), json.loads(os.environ["RC_INFILL"])
    result = {}

    def finish():
        with open(OUT, "w") as fh:
            json.dump(result, fh, indent=1)
        QgsApplication.exit(0)

    def run():
        try:
            import processing

            before = set(QgsProject.instance().mapLayers())
            qa = processing.runAndLoadResults("rivercover:qa", QA)
            result["qa"] = {k: v for k, v in qa.items() if k in ("HOLIDAY_COUNT", "PASSED", "HOLIDAYS_FILE")}
            INFILL["HOLIDAYS"] = qa["HOLIDAYS_FILE"]
            infill = processing.runAndLoadResults("rivercover:infill", INFILL)
            result["infill"] = {k: v for k, v in infill.items() if k in ("HOLIDAYS_PLANNED", "ON_LAND_M", "MISSION")}
            layers = [l for k, l in QgsProject.instance().mapLayers().items() if k not in before]
            result["layers"] = {l.name(): {"renderer": l.renderer().type(),
                                           "features": l.featureCount() if hasattr(l, "featureCount") else None}
                                for l in layers}
            canvas = qgis.utils.iface.mapCanvas()
            canvas.setLayers(layers)
            holidays = [l for l in layers if l.name() == "Holidays"][0]
            extent = holidays.extent()
            extent.scale(0.25)  # a close look at the downstream holidays and their infill
            canvas.setDestinationCrs(holidays.crs())
            canvas.setExtent(extent)
            canvas.resize(1400, 1000)
            canvas.refreshAllLayers()
            QTimer.singleShot(4000, shoot)
        except Exception:
            result["error"] = traceback.format_exc()
            QTimer.singleShot(100, finish)

    def shoot():
        try:
            canvas = qgis.utils.iface.mapCanvas()
            canvas.waitWhileRendering()
            canvas.saveAsImage(PNG)
            result["screenshot"] = os.path.exists(PNG)
        except Exception:
            result["error"] = traceback.format_exc()
        QTimer.singleShot(300, finish)

    QTimer.singleShot(500, run)
''')


def test_qgis_desktop_runs_qa_and_infill_and_loads_their_layers(tmp_path, artifacts):
    run = sm.congaree_run()
    laz = sm.write_laz(run.soundings[::4], str(tmp_path / "survey.laz"), run.plan.epsg)
    c = cases()[MASK_REACH]
    point = lambda p: f"{p[0]},{p[1]} [EPSG:4326]"  # noqa: E731
    reach = {"WATER": shared_file(c["file"]), "UPSTREAM": point(c["upstream"]), "DOWNSTREAM": point(c["downstream"]),
             "DEPTH_RASTER": shared_file(sm.DEPTH_FILE), "MIN_DEPTH": sm.MIN_DEPTH}
    qa = {**reach, "SOUNDINGS": [laz], "STANDARD": "1a", "OUTPUT": str(tmp_path / "qa.tif"),
          "HOLIDAYS_FILE": str(tmp_path / "holidays.geojson"), "HOLIDAYS": "TEMPORARY_OUTPUT"}
    infill = {**reach, "START": point(c["start"]), "SWATH_ANGLE": 120.0, "FENCE_VERTICES": 80,
              "MISSION": str(tmp_path / "infill.waypoints"), "INFILL": "TEMPORARY_OUTPUT"}
    installed = install(str(tmp_path / "qgis"))
    profiles = plugin_profile(tmp_path, processing=True)
    script = tmp_path / "startup.py"
    script.write_text(STARTUP)
    out_json, png = tmp_path / "desktop.json", os.path.join(artifacts, "qa_desktop.png")
    if os.path.exists(png):
        os.remove(png)
    env = installed.env_with(QT_QPA_PLATFORM="xcb", RC_OUT=str(out_json), RC_PNG=png, RC_QA=json.dumps(qa),
                             RC_INFILL=json.dumps(infill))
    result = run_desktop(profiles, script, env, out_json, tmp_path, DESKTOP_TIMEOUT, screen="1600x1100")
    assert result["qa"]["HOLIDAY_COUNT"] > 0 and result["qa"]["PASSED"] == 0
    assert result["infill"]["HOLIDAYS_PLANNED"] > 0 and result["infill"]["ON_LAND_M"] == 0.0
    layers = result["layers"]
    assert layers["Holidays"]["features"] == result["qa"]["HOLIDAY_COUNT"]
    assert layers["Holidays"]["renderer"] == "singleSymbol"
    grid = [v for k, v in layers.items() if k.startswith("QA grid")]
    assert grid and grid[0]["renderer"] == "singlebandpseudocolor"
    assert layers["Infill"]["renderer"] == "RuleRenderer" and layers["Infill"]["features"] > 0
    assert result["screenshot"] and os.path.getsize(png) > 20_000
