"""The QGIS plugin: registers the Processing provider and adds a menu / toolbar entry for planning.

When packages are missing or clash, the desktop's message bar says which and offers an Install
button: installer.install_packages fills the plugin's vendor/ folder in a QgsTask (progress in the
task manager), then the bar asks for a restart."""
from __future__ import annotations

import sys

from qgis.core import Qgis, QgsApplication, QgsMessageLog, QgsTask

from . import bootstrap

PLAN_ALGORITHM = "rivercover:plan"
MENU = "&RiverCover"
ICON = bootstrap.resource("icon.svg")


class RiverCoverPlugin:
    def __init__(self, iface=None):
        self.iface = iface  # None under qgis_process
        self.provider = None
        self.actions = []
        self.toolbar = None
        self.install_task = None  # kept: a QgsTask without a Python reference is deleted mid-run
        self.problem_message = None

    # qgis_process calls only this; QGIS desktop calls it from initGui
    def initProcessing(self):  # noqa: N802
        if self.provider is not None:
            return
        from .provider import RiverCoverProvider

        self.provider = RiverCoverProvider()  # kept here: an unreferenced provider loses its algorithms
        QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):  # noqa: N802
        self.initProcessing()
        if self.iface is None:
            return
        from qgis.PyQt.QtGui import QIcon
        from qgis.PyQt.QtWidgets import QAction

        action = QAction(QIcon(ICON), "Plan a coverage survey…", self.iface.mainWindow())
        action.setObjectName("rivercoverPlanAction")
        action.setToolTip("RiverCover: plan a coverage survey of a river reach")
        action.triggered.connect(self.open_plan_dialog)
        self.iface.addPluginToMenu(MENU, action)
        self.toolbar = self.iface.addToolBar("RiverCover")
        self.toolbar.setObjectName("RiverCoverToolbar")
        self.toolbar.addAction(action)
        self.actions.append(action)
        problem = bootstrap.dependency_problem()
        if problem:
            self.offer_install(problem)
        else:  # the log's RiverCover tab says what was checked (it only appeared on a problem before)
            QgsMessageLog.logMessage(bootstrap.ready_line(), "RiverCover", Qgis.Info)

    def offer_install(self, problem: str) -> None:
        """The message bar names what is missing or clashes; on Linux an Install button fixes it."""
        from qgis.PyQt.QtWidgets import QPushButton

        modules = [ln.split()[1] for ln in problem.splitlines() if ln.startswith("  - ") and len(ln.split()) > 1]
        bar = self.iface.messageBar()
        widget = bar.createMessage("RiverCover", f"cannot run: {', '.join(modules) or 'its core'} missing or "
                                                 f"clashing with QGIS (the message log, tab RiverCover, says more)")
        if sys.platform.startswith("linux") and modules:
            button = QPushButton("Install", widget)
            button.setObjectName("rivercoverInstallButton")
            button.setToolTip(f"pip-install the verified packages into {bootstrap.VENDOR_DIR}")
            button.clicked.connect(lambda: self.install_packages(button))
            widget.layout().addWidget(button)
        bar.pushWidget(widget, Qgis.Warning, 0)
        self.problem_message = widget

    def install_packages(self, button=None) -> None:
        from . import installer

        if button is not None:
            button.setEnabled(False)
        versions = installer.Qgis(process="", python=installer.qgis_python(sys.version_info[:2]),
                                  version=Qgis.QGIS_VERSION, python_version=tuple(sys.version_info[:2]),
                                  geos=(Qgis.geosVersionMajor(), Qgis.geosVersionMinor()))

        def work(task):
            def say(text):
                QgsMessageLog.logMessage(text, "RiverCover", Qgis.Info)
                task.setProgress(min(90.0, task.progress() + 30.0))

            return installer.install_packages(bootstrap.PLUGIN_DIR, versions, say)

        def finished(exception, result=None):
            self.install_task = None
            bar = self.iface.messageBar()
            if exception is not None:
                QgsMessageLog.logMessage(f"install failed: {exception}", "RiverCover", Qgis.Critical)
                bar.pushMessage("RiverCover", f"install failed: {exception}", Qgis.Critical, 0)
                if button is not None:
                    button.setEnabled(True)
                return
            if self.problem_message is not None:
                bar.popWidget(self.problem_message)
                self.problem_message = None
            bar.pushMessage("RiverCover", f"packages installed into {bootstrap.VENDOR_DIR} "
                                          f"({', '.join(result) or 'nothing was missing'}); restart QGIS to use them",
                            Qgis.Success, 0)

        self.install_task = QgsTask.fromFunction("Installing RiverCover's Python packages", work, on_finished=finished)
        QgsApplication.taskManager().addTask(self.install_task)

    def open_plan_dialog(self):
        import processing

        problem = bootstrap.dependency_problem()
        if problem:
            QgsMessageLog.logMessage(problem, "RiverCover", Qgis.Critical)
        return processing.execAlgorithmDialog(PLAN_ALGORITHM, {})

    def unload(self):
        for action in self.actions:
            if self.iface is not None:
                self.iface.removePluginMenu(MENU, action)
            action.deleteLater()
        self.actions = []
        if self.toolbar is not None:
            self.toolbar.deleteLater()
            self.toolbar = None
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
