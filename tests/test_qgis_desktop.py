"""QGIS desktop (3.22, under Xvfb) loads the installed plugin: initGui runs, the menu and toolbar entry
exists, and it opens the Processing dialog of rivercover:plan -- kept as test-artifacts/plan_dialog.png.

A temporary profile (--profiles-path) enables the plugin with [PythonPlugins] rivercover=true and
QGIS_PLUGINPATH points at the unzipped dist/rivercover.zip; a startup script (--code) inspects
qgis.utils.plugins, triggers the menu action, grabs the dialog and quits QGIS.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import textwrap

import pytest

pytestmark = pytest.mark.qgis

from conftest import cases, shared_file  # noqa: E402
from qgis_install import install  # noqa: E402

DESKTOP_TIMEOUT = 150

for tool in ("xvfb-run", "qgis"):
    if shutil.which(tool) is None:  # pragma: no cover - depends on the machine
        pytest.skip(f"{tool} not found; install QGIS and Xvfb (make qgis: apt-get install qgis xvfb xauth)",
                    allow_module_level=True)

STARTUP = textwrap.dedent('''
    import json, os, traceback
    from qgis.PyQt.QtCore import QTimer
    from qgis.PyQt.QtWidgets import QApplication
    from qgis.core import QgsApplication, QgsProject, QgsRasterLayer
    import qgis.utils

    OUT, PNG, WATER = os.environ["RC_OUT"], os.environ["RC_PNG"], os.environ["RC_WATER"]
    result = {"active_plugins": sorted(qgis.utils.active_plugins)}

    def finish():
        with open(OUT, "w") as fh:
            json.dump(result, fh, indent=1)
        QgsApplication.exit(0)

    def algorithm_dialog():
        modal = QApplication.activeModalWidget()
        if modal is not None:
            return modal
        shown = [w for w in QApplication.topLevelWidgets() if w.isVisible() and type(w).__name__ == "AlgorithmDialog"]
        return shown[0] if shown else None

    def grab():
        try:
            dialog = algorithm_dialog()
            result["dialog"] = type(dialog).__name__ if dialog else None
            if dialog is not None:
                result["dialog_title"] = dialog.windowTitle()
                dialog.resize(1100, 760)
                QApplication.processEvents()
                result["screenshot"] = bool(dialog.grab().save(PNG))
                dialog.reject()
        except Exception:
            result["error"] = traceback.format_exc()
        QTimer.singleShot(300, finish)

    def open_dialog():
        try:
            plugin.actions[0].trigger()
        except Exception:
            result["error"] = traceback.format_exc()

    try:
        plugin = qgis.utils.plugins.get("rivercover")
        result["loaded"] = plugin is not None
        if plugin is not None:
            iface = qgis.utils.iface
            result["actions"] = [a.text() for a in plugin.actions]
            menus = [a for a in iface.pluginMenu().actions() if a.text().replace("&", "") == "RiverCover"]
            result["menu"] = [a.text() for m in menus if m.menu() for a in m.menu().actions()]
            result["toolbar"] = [a.text() for a in plugin.toolbar.actions()] if plugin.toolbar else []
            result["provider"] = QgsApplication.processingRegistry().providerById("rivercover") is not None
            result["provider_warning"] = QgsApplication.processingRegistry().providerById("rivercover").warningMessage()
            layer = QgsRasterLayer(WATER, "congaree_long_mask")
            QgsProject.instance().addMapLayer(layer)
            result["layer_valid"] = layer.isValid()
            QTimer.singleShot(300, open_dialog)
            QTimer.singleShot(3500, grab)
        else:
            QTimer.singleShot(100, finish)
    except Exception:
        result["error"] = traceback.format_exc()
        QTimer.singleShot(100, finish)
''')


def test_qgis_desktop_loads_the_plugin_and_opens_the_plan_dialog(tmp_path, artifacts):
    installed = install(str(tmp_path))
    profiles = tmp_path / "profiles"
    ini = profiles / "profiles" / "default" / "QGIS" / "QGIS3.ini"
    ini.parent.mkdir(parents=True)
    ini.write_text("[PythonPlugins]\nrivercover=true\n\n[qgis]\ncheckVersion=false\nshowTips322=false\n")
    script = tmp_path / "startup.py"
    script.write_text(STARTUP)
    out_json, png = tmp_path / "desktop.json", os.path.join(artifacts, "plan_dialog.png")
    if os.path.exists(png):
        os.remove(png)
    env = installed.env_with(QT_QPA_PLATFORM="xcb", RC_OUT=str(out_json), RC_PNG=png,
                             RC_WATER=shared_file(cases()["congaree_long"]["file"]))
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", "qgis", "--nologo", "--noversioncheck",
           "--profiles-path", str(profiles), "--code", str(script)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=DESKTOP_TIMEOUT, env=env, cwd=str(tmp_path))
    assert out_json.exists(), f"QGIS exited ({proc.returncode}) without running the startup script:\n" \
                              f"{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
    result = json.loads(out_json.read_text())
    assert "error" not in result, result["error"]
    assert result["loaded"] and "rivercover" in result["active_plugins"]  # classFactory + initGui ran
    assert result["actions"] == ["Plan a coverage survey…"]
    assert result["menu"] == result["actions"] and result["toolbar"] == result["actions"]
    assert result["provider"] and result["provider_warning"] == ""
    assert result["layer_valid"]
    assert result["dialog"] == "AlgorithmDialog" and result["dialog_title"] == "Plan a coverage survey"
    assert result["screenshot"] and os.path.getsize(png) > 10_000
    from qgis.PyQt.QtGui import QImage

    image = QImage(png)
    assert image.width() >= 1000 and image.height() >= 700
