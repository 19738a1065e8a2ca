"""QGIS desktop (3.22, under Xvfb) loads the installed plugin: initGui runs, the menu and toolbar entry
exists, and it opens the Processing dialog of rivercover:plan -- kept as test-artifacts/plan_dialog_opened.png;
then a plan of the Tarauaca sample run and cancelled in its dialog (test-artifacts/plan_*.png).

A temporary profile (--profiles-path) enables the plugin with [PythonPlugins] rivercover=true and
QGIS_PLUGINPATH points at the unzipped dist/rivercover.zip; a startup script (--code) inspects
qgis.utils.plugins, triggers the menu action, grabs the dialog and quits QGIS.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import textwrap

import pytest

pytestmark = pytest.mark.qgis

from conftest import MASK_REACH, cases, shared_file  # noqa: E402
from qgis_install import install, plugin_profile, run_desktop  # noqa: E402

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
        shown = [w for w in QApplication.topLevelWidgets() if w.isVisible() and type(w).__name__ == "RiverCoverDialog"]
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
            from qgis.PyQt.QtWidgets import QDockWidget, QTabWidget
            viewer = iface.mainWindow().findChild(QDockWidget, "MessageLog")
            tabs = viewer.findChildren(QTabWidget) if viewer is not None else []
            result["log_tabs"] = {t.tabText(i): t.widget(i).toPlainText() if hasattr(t.widget(i), "toPlainText") else ""
                                  for t in tabs for i in range(t.count())}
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
    profiles = plugin_profile(tmp_path)
    script = tmp_path / "startup.py"
    script.write_text(STARTUP)
    out_json, png = tmp_path / "desktop.json", os.path.join(artifacts, "plan_dialog_opened.png")
    if os.path.exists(png):
        os.remove(png)
    env = installed.env_with(QT_QPA_PLATFORM="xcb", RC_OUT=str(out_json), RC_PNG=png,
                             RC_WATER=shared_file(cases()[MASK_REACH]["file"]))
    result = run_desktop(profiles, script, env, out_json, tmp_path, DESKTOP_TIMEOUT, screen="1600x1000")
    assert result["loaded"] and "rivercover" in result["active_plugins"]  # classFactory + initGui ran
    assert result["actions"] == ["Plan a coverage survey…"]
    assert result["menu"] == result["actions"] and result["toolbar"] == result["actions"]
    assert result["provider"] and result["provider_warning"] == ""
    assert "RiverCover ready: its packages import and pass the self-test" in result["log_tabs"].get("RiverCover", "")
    assert result["layer_valid"]
    assert result["dialog"] == "RiverCoverDialog" and result["dialog_title"] == "Plan a coverage survey"
    assert result["screenshot"] and os.path.getsize(png) > 10_000
    from qgis.PyQt.QtGui import QImage

    image = QImage(png)
    assert image.width() >= 1000 and image.height() >= 700


# ---------------------------------------------------------------- a plan in the desktop, as a hydrographer runs it

PLAN_SCRIPT = textwrap.dedent(r'''
    import json, os, time, traceback
    from qgis.PyQt.QtCore import QTimer
    from qgis.PyQt.QtWidgets import QApplication, QCheckBox, QComboBox, QDoubleSpinBox, QLabel, QSpinBox, QTextBrowser, QTextEdit
    from qgis.core import QgsApplication, QgsProject, QgsVectorLayer
    import qgis.utils

    OUT, ART, WATER = os.environ["RC_OUT"], os.environ["RC_ARTIFACTS"], os.environ["RC_WATER"]
    CASE = json.loads(os.environ["RC_CASE"])
    iface = qgis.utils.iface
    result = {"runs": {}}
    state = {}

    def finish():
        with open(OUT, "w") as fh:
            json.dump(result, fh, indent=1, default=str)
        QgsApplication.exit(0)

    def guarded(function):
        def run(*args):
            try:
                function(*args)
            except Exception:
                result["error"] = traceback.format_exc()
                QTimer.singleShot(100, finish)
        return run

    def later(ms, function):
        QTimer.singleShot(ms, guarded(function))

    def plan_dialog():
        shown = [w for w in QApplication.topLevelWidgets() if w.isVisible() and type(w).__name__ == "RiverCoverDialog"]
        return shown[0] if shown else None

    def wait_for(condition, then, what, timeout_s=int(os.environ.get("RC_TIMEOUT", "240")), every_ms=20):
        start = time.monotonic()
        def poll():
            if condition():
                then()
            elif time.monotonic() - start > timeout_s:
                result["error"] = f"timed out waiting for {what}"
                from qgis.PyQt.QtWidgets import QMessageBox
                result["windows"] = [(type(w).__name__, w.windowTitle(), getattr(w, "text", lambda: "")())
                                     for w in QApplication.topLevelWidgets() if w.isVisible()]
                dialog = plan_dialog()
                if dialog is not None:
                    result["log"] = log_of(dialog)
                    dialog.grab().save(os.path.join(ART, "plan_timeout.png"))
                finish()
            else:
                later(every_ms, poll)
        later(every_ms, poll)

    def read_widgets(dialog):
        panel = dialog.mainWidget()
        widgets = {}
        for param in dialog.algorithm().parameterDefinitions():
            wrapper = panel.wrappers.get(param.name())
            if wrapper is None or param.isDestination():
                continue
            widget = wrapper.wrappedWidget()
            label = wrapper.wrappedLabel()
            spins = [widget] if isinstance(widget, (QDoubleSpinBox, QSpinBox)) else \
                widget.findChildren(QDoubleSpinBox) + widget.findChildren(QSpinBox)
            value = wrapper.parameterValue()
            widgets[param.name()] = {
                "label": label.text() if label is not None else (widget.text() if isinstance(widget, QCheckBox) else ""),
                "tooltip": (label.toolTip() if label is not None else widget.toolTip()),
                "decimals": spins[0].decimals() if spins and isinstance(spins[0], QDoubleSpinBox) else None,
                "shown": spins[0].text() if spins else None,
                "value": value if isinstance(value, (int, float, str, bool, type(None))) else str(value),
                "section": ((param.metadata() or {}).get("rivercover") or {}).get("section"),
                "choices": [widget.itemText(i) for i in range(widget.count())] if isinstance(widget, QComboBox) else None,
                "visible_in_form": widget.isVisibleTo(dialog)}
        return {"widgets": widgets, "headings": [l.text() for l in panel.section_labels]}

    def fill(dialog, mission):
        panel = dialog.mainWidget()
        context = panel.processing_context
        layer = state["water"]
        panel.wrappers["WATER"].setParameterValue(layer.id(), context)
        for name in ("UPSTREAM", "DOWNSTREAM", "START"):
            lon, lat = CASE[name.lower()]
            panel.wrappers[name].setParameterValue(f"{lon},{lat} [EPSG:4326]", context)
        panel.wrappers["SPACING"].setParameterValue(CASE["spacing"], context)
        panel.wrappers["MISSION"].setParameterValue(mission, context)

    def run(dialog, key):
        result["runs"][key] = {"started": time.monotonic()}
        def finished(ok, res):
            if "ok" not in result["runs"][key]:
                result["runs"][key].update(ok=ok, log=log_of(dialog), results={
                    k: v for k, v in res.items() if isinstance(v, (int, float, str, bool, type(None)))})
        dialog.algorithmFinished.connect(finished)
        dialog.runButton().click()

    def log_of(dialog):
        return dialog.findChild(QTextEdit, "txtLog").toPlainText()

    # ------------------------------------------------------------ steps

    def start():
        state["plugin"] = qgis.utils.plugins["rivercover"]
        layer = QgsVectorLayer(WATER, "tarauaca_2017_20km", "ogr")
        QgsProject.instance().addMapLayer(layer)
        state["water"] = layer
        result["layer_valid"] = layer.isValid()
        later(300, lambda: state["plugin"].actions[0].trigger())  # modal: the timers run in its event loop
        wait_for(lambda: plan_dialog() is not None, read_and_run, "the plan dialog")

    def read_and_run():
        dialog = plan_dialog()
        dialog.resize(1100, 900)
        result.update(read_widgets(dialog))
        QApplication.processEvents()
        result["dialog_screenshot"] = dialog.grab().save(os.path.join(ART, "plan_dialog.png"))
        fill(dialog, CASE["mission"])
        QApplication.processEvents()
        dialog.grab().save(os.path.join(ART, "plan_dialog_filled.png"))
        run(dialog, "plan")
        wait_for(lambda: "ok" in result["runs"]["plan"], after_plan, "the plan run")

    def after_plan():
        run_ = result["runs"]["plan"]
        run_["seconds"] = time.monotonic() - run_.pop("started")
        dialog = plan_dialog()
        if dialog is not None:  # kept open after a run (Processing's default): closed, as a user does
            dialog.close()
        later(1500, inspect_plan)

    def inspect_plan():
        project = QgsProject.instance()
        layers = {}
        for layer in project.mapLayers().values():
            info = {"renderer": layer.renderer().type() if hasattr(layer, "renderer") and layer.renderer() else None,
                    "features": layer.featureCount() if hasattr(layer, "featureCount") else None,
                    "scale_visibility": layer.hasScaleBasedVisibility(), "min_scale": layer.minimumScale(),
                    "output": layer.customProperty("rivercover/output")}
            renderer = layer.renderer() if hasattr(layer, "renderer") else None
            if renderer is not None and renderer.type() == "categorizedSymbol":
                info["categories"] = [c.label() for c in renderer.categories()]
                info["attribute"] = renderer.classAttribute()
            if hasattr(layer, "labelsEnabled") and layer.labelsEnabled():
                info["label_field"] = layer.labeling().settings().fieldName
            layers[layer.name()] = info
        result["layers"] = layers
        bar = iface.messageBar()
        result["bar"] = [{"text": w.text(), "buttons": [b.text() for b in w.findChildren(__import__("qgis.PyQt.QtWidgets", fromlist=["QPushButton"]).QPushButton)]}
                         for w in bar.items()]
        dock = iface.mainWindow().findChild(__import__("qgis.gui", fromlist=["QgsDockWidget"]).QgsDockWidget, "RiverCoverResults")
        result["panel"] = dock.findChild(QTextBrowser).toPlainText() if dock is not None else None
        result["panel_visible"] = dock is not None and dock.isVisible()
        from rivercover.styles import apply_style
        apply_style(state["water"], "water")  # the user's water layer, light blue as a surveyor would style it
        from qgis.PyQt.QtWidgets import QDockWidget
        for dock in iface.mainWindow().findChildren(QDockWidget):  # more map for the picture
            if dock.windowTitle() in ("Browser", "Results Viewer"):
                dock.hide()
        iface.mainWindow().resize(1600, 1000)
        panel = iface.mainWindow().findChild(QDockWidget, "RiverCoverResults")
        iface.mainWindow().resizeDocks([panel], [260], __import__("qgis.PyQt.QtCore", fromlist=["Qt"]).Qt.Vertical)
        later(1500, zoom_to_the_plan)
        later(3000, zoom_to_the_plan)  # again, once the window and its docks have settled
        later(7000, shoot_layers)

    def zoom_to_the_plan():
        passes = next(l for l in QgsProject.instance().mapLayers().values() if l.name().startswith("Passes"))
        canvas = iface.mapCanvas()
        canvas.setExtent(canvas.mapSettings().layerExtentToOutputExtent(passes, passes.extent()))
        canvas.zoomByFactor(1.3)  # the message bar covers the top of the map
        canvas.refresh()

    def shoot_layers():
        iface.mainWindow().grab().save(os.path.join(ART, "plan_layers.png"))
        result["full_scale"] = iface.mapCanvas().scale()
        waypoints = next(l for l in QgsProject.instance().mapLayers().values() if l.name().startswith("Waypoints"))
        boundary = next(f for f in waypoints.getFeatures() if f["mission"] == 2).geometry().asPoint()
        canvas = iface.mapCanvas()
        canvas.setCenter(canvas.mapSettings().layerToMapCoordinates(waypoints, boundary))
        canvas.zoomScale(6000)
        canvas.refresh()
        later(3000, shoot_zoomed)

    def shoot_zoomed():
        iface.mainWindow().grab().save(os.path.join(ART, "plan_parts_zoomed.png"))
        result["zoomed_scale"] = iface.mapCanvas().scale()
        later(300, lambda: state["plugin"].actions[0].trigger())
        wait_for(lambda: plan_dialog() is not None, cancel_run, "the second plan dialog")

    def cancel_run():
        dialog = plan_dialog()
        fill(dialog, CASE["cancel_mission"])
        run(dialog, "cancel")
        def writing():
            return any(l.text().startswith("writing the mission") for l in dialog.findChildren(QLabel))
        def click_cancel():
            result["runs"]["cancel"]["cancelled_at"] = [l.text() for l in dialog.findChildren(QLabel)
                                                        if l.text().startswith("writing")]
            dialog.cancelButton().click()
            wait_for(lambda: "ok" in result["runs"]["cancel"] or not dialog.cancelButton().isEnabled(),
                     lambda: later(1500, after_cancel), "the cancel")
        wait_for(writing, click_cancel, "the mission being written", every_ms=10)

    def after_cancel():
        dialog = plan_dialog()
        result["runs"]["cancel"]["log"] = log_of(dialog) if dialog is not None else ""
        folder = os.path.dirname(CASE["cancel_mission"])
        result["runs"]["cancel"]["files"] = sorted(os.listdir(folder))
        dialog.grab().save(os.path.join(ART, "plan_cancelled.png"))
        dialog.reject()
        later(500, finish)

    later(1000, start)
''')


def test_a_plan_in_the_desktop_reads_in_survey_terms_runs_as_the_cli_and_cancels_cleanly(tmp_path, artifacts):
    """The desktop under Xvfb, as a hydrographer: the toolbar opens the plan dialog (every widget against the
    option table: label, section, decimals, default; methods by name; no command-line flag); it plans the
    bundled Tarauaca sample (copied into a work folder) in 7 mission parts, with the survey time of the CLI
    and of qgis_process; the layers (passes, waypoints and fences by part, the launch and the ends; no empty
    shallow layer), the message that stays and the results panel listing every mission file; then a second
    run cancelled while its mission is written leaves no file and says it was cancelled. Screenshots of the
    dialog and the layers in test-artifacts/."""
    from rivercover_core.options import FLOAT, by_name, section_of

    from qgis_plugin.algorithms.plan import plan_options

    samples = os.path.join(os.path.dirname(__file__), "..", "resources", "samples")
    case = json.load(open(os.path.join(samples, "samples.json")))["tarauaca_2017_20km"]
    work = tmp_path / "work"
    (work / "cancelled").mkdir(parents=True)
    water = shutil.copy(os.path.join(samples, case["file"]), str(work))
    env_case = {"upstream": case["upstream"], "downstream": case["downstream"], "start": case["start"],
                "spacing": case["spacing_m"], "mission": str(work / "tarauaca.waypoints"),
                "cancel_mission": str(work / "cancelled" / "tarauaca.waypoints")}
    installed = install(str(tmp_path))
    profiles = plugin_profile(tmp_path)
    script = tmp_path / "plan_in_desktop.py"
    script.write_text(PLAN_SCRIPT)
    out_json = tmp_path / "desktop.json"
    env = installed.env_with(QT_QPA_PLATFORM="xcb", RC_OUT=str(out_json), RC_ARTIFACTS=artifacts, RC_WATER=water,
                             RC_TIMEOUT=os.environ.get("RC_TIMEOUT", "240"),
                             RC_CASE=json.dumps(env_case))
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", "qgis", "--nologo", "--noversioncheck",
           "--profiles-path", str(profiles), "--code", str(script)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env, cwd=str(work))
    assert out_json.exists(), f"QGIS exited ({proc.returncode}):\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
    result = json.loads(out_json.read_text())
    assert "error" not in result, (result["error"], result.get("windows"), result.get("log"))

    # the dialog, every widget against the option table
    table = {o.qgis: o for o in plan_options() if not o.cli_only}
    widgets = result["widgets"]
    assert set(widgets) == {name for name, o in table.items() if o.kind != "output"}
    for name, w in widgets.items():
        option = table[name]
        assert w["label"].replace(" [optional]", "") == option.caption, name
        assert not re.search(r"(?<![\w-])--[a-z]", w["label"] + w["tooltip"]), (name, w)
        assert w["section"] == section_of(option)[2]
        if option.kind == FLOAT:
            assert w["decimals"] == option.decimals, name
        if option.default is not None and name != "WATER":
            assert w["value"] == option.default, (name, w["value"], option.default)
    assert widgets["FRICTION"]["shown"] == "0.0060" and widgets["FRICTION"]["value"] == 0.006
    assert widgets["METHOD"]["choices"] == list(by_name(plan_options())["method"].choice_labels)
    assert list(dict.fromkeys(h.replace("<b>", "").replace("</b>", "") for h in result["headings"]))[:5] == [
        "The reach", "The survey: a sensor, or a line spacing", "The method", "The vehicle and the current",
        "The mission and its safety"]

    # the run: the CLI's survey time, every part's files
    plan = result["runs"]["plan"]
    assert plan["ok"] is True, plan["log"][-3000:]
    results = plan["results"]
    qp = installed.run("run", "rivercover:plan", "--json", "--", f"WATER={water}",
                       *[f"{k.upper()}={case[k][0]},{case[k][1]} [EPSG:4326]" for k in ("upstream", "downstream",
                                                                                          "start")],
                       f"SPACING={case['spacing_m']}", f"MISSION={tmp_path / 'qp' / 'tarauaca.gpx'}")
    assert qp.returncode == 0, qp.stderr[-2000:]
    qp_time, cli_time = json.loads(qp.stdout)["results"]["SURVEY_TIME_S"], cli_survey_time(water, case, tmp_path)
    assert results["SURVEY_TIME_S"] == qp_time == cli_time, (results["SURVEY_TIME_S"], qp_time, cli_time)
    missions = [f for f in results["MISSION_FILES"].split(";") if f.endswith(".waypoints")]
    assert len(missions) == results["MISSION_COUNT"] == 7
    written = sorted(os.listdir(work))
    assert "tarauaca.report.html" in written and "cancelled" in written
    assert all(os.path.basename(f) in written for f in results["MISSION_FILES"].split(";"))

    # the layers
    layers = result["layers"]
    assert {"Passes (mcover)", "Waypoints (mcover)", "Fences", "Launch and reach ends"} <= set(layers)
    assert "Too shallow to plan" not in layers
    names = [os.path.basename(m) for m in missions]
    assert layers["Waypoints (mcover)"]["categories"] == [f"part {k}: {n}" for k, n in enumerate(names, 1)]
    assert layers["Fences"]["categories"] == [f"part {k}: {n.replace('.waypoints', '.fence')}"
                                              for k, n in enumerate(names, 1)]
    assert layers["Waypoints (mcover)"]["scale_visibility"] and layers["Waypoints (mcover)"]["min_scale"] == 25000
    assert layers["Waypoints (mcover)"]["label_field"] == "label"
    assert layers["Launch and reach ends"]["features"] == 3
    assert result["full_scale"] > 25000 > result["zoomed_scale"]  # waypoints hidden at the full extent, shown zoomed in
    # the message that stays, the panel with every mission file
    message = [m for m in result["bar"] if "7 mission files" in m["text"]]
    assert len(message[0]["text"]) < 90  # one line in the bar; the panel has the rest
    assert message and {"Open folder", "Open report", "Mission files"} <= set(message[0]["buttons"])
    assert result["panel_visible"] and all(n in result["panel"] for n in names)
    assert "tarauaca.report.html" in result["panel"]

    # the cancel while the mission was written
    cancel = result["runs"]["cancel"]
    assert cancel["cancelled_at"] and cancel.get("ok") is not True
    assert "Cancelled by the user; nothing was written" in cancel["log"]
    assert cancel["files"] == []


def cli_survey_time(water, case, folder) -> float:
    """The CLI's survey time of the sample, from the summary it prints."""
    import contextlib
    import io

    from rivercover_core.cli import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["plan", water, f"--upstream={case['upstream'][0]},{case['upstream'][1]}",
                     f"--downstream={case['downstream'][0]},{case['downstream'][1]}",
                     f"--start={case['start'][0]},{case['start'][1]}", "--spacing", str(case["spacing_m"]),
                     "-o", str(folder / "cli" / "tarauaca.gpx"), "-q"]) == 0
    return json.loads(out.getvalue())["time_s"]
