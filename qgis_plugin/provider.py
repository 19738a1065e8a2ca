"""The RiverCover Processing provider (id "rivercover")."""
from __future__ import annotations


from qgis.core import Qgis, QgsMessageLog, QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from . import bootstrap

ICON = bootstrap.resource("icon.svg")
LOG_TAG = "RiverCover"


class RiverCoverProvider(QgsProcessingProvider):
    def id(self):
        return "rivercover"

    def name(self):
        return "RiverCover"

    def longName(self):  # noqa: N802
        return "RiverCover: coverage planning of river reaches for autonomous surface vehicles"

    def icon(self):
        return QIcon(ICON)

    def svgIconPath(self):  # noqa: N802
        return ICON

    def warningMessage(self):  # noqa: N802 (shown in the algorithm dialogs)
        return bootstrap.dependency_problem() or ""

    def load(self):
        problem = bootstrap.dependency_problem()
        if problem:
            QgsMessageLog.logMessage(problem, LOG_TAG, Qgis.Critical)
        return super().load()

    def loadAlgorithms(self):  # noqa: N802
        from .algorithms import algorithm_classes

        for cls in algorithm_classes():
            self.addAlgorithm(cls())
