"""The QGIS plugin: registers the Processing provider and adds a menu / toolbar entry for planning."""
from __future__ import annotations

import os

from qgis.core import Qgis, QgsApplication, QgsMessageLog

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
            first = problem.splitlines()[0]
            self.iface.messageBar().pushMessage("RiverCover", f"{first} (the message log says how to install them)",
                                                Qgis.Warning, 0)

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
