"""The desktop dialog of the RiverCover algorithms: QGIS's own algorithm dialog (its widgets, map picking,
Advanced folding, progress and Cancel), with the parameters under the option table's section headings
(the reach, the survey, the method, the vehicle and the current, the mission and its safety), the choices
shown by their names (M-cover (meander-based), not mcover; the value stays the code scripts give), and
WATER never preselected as one of RiverCover's own output layers (the fences of the last plan, say).

RiverCoverAlgorithm.createCustomParametersWidget returns it, which is how the toolbox, the menus, the
locator and processing.execAlgorithmDialog open an algorithm (as QGIS's GDAL algorithms do)."""
from __future__ import annotations

from processing.gui.AlgorithmDialog import AlgorithmDialog
from processing.gui.ParametersPanel import ParametersPanel
from qgis.core import QgsMapLayerType, QgsProcessingParameterDefinition, QgsProject, QgsSettings, QgsWkbTypes
from qgis.PyQt.QtWidgets import QComboBox, QLabel

from .styles import OUTPUT_PROPERTY  # on the layers the algorithms load (styles.StylePostProcessor)
LAST_WATER_KEY = "RiverCover/lastWater"


def section_of(param) -> str:
    return ((param.metadata() or {}).get("rivercover") or {}).get("section") or ""


class SectionedParametersPanel(ParametersPanel):
    def initWidgets(self):  # noqa: N802
        self._shown_sections: dict[bool, str] = {}
        self.section_labels: list[QLabel] = []
        super().initWidgets()
        self._name_choices()
        self._choose_water()

    # ------------------------------------------------------------ section headings

    def _heading(self, param) -> None:
        section = section_of(param)
        advanced = bool(param.flags() & QgsProcessingParameterDefinition.FlagAdvanced)
        if not section or self._shown_sections.get(advanced) == section:
            return
        self._shown_sections[advanced] = section
        heading = QLabel(f"<b>{section}</b>")
        heading.setObjectName("rivercoverSection")
        heading.setContentsMargins(0, 8 if self._shown_sections and len(self.section_labels) else 0, 0, 0)
        self.section_labels.append(heading)
        super().addParameterLabel(param, heading)

    def addParameterLabel(self, param, label):  # noqa: N802
        self._heading(param)
        label.setWordWrap(True)
        super().addParameterLabel(param, label)

    def addParameterWidget(self, param, widget, stretch=0):  # noqa: N802
        self._heading(param)  # a checkbox has no label of its own
        super().addParameterWidget(param, widget, stretch)

    # ------------------------------------------------------------ choices and water

    def _name_choices(self) -> None:
        """A choice's combo box shows the option table's names for its codes (the values stay the codes)."""
        for param in self.algorithm().parameterDefinitions():
            labels = ((param.metadata() or {}).get("rivercover") or {}).get("choice_labels") or []
            wrapper = self.wrappers.get(param.name())
            if not labels or wrapper is None or not hasattr(wrapper, "wrappedWidget"):
                continue
            combos = [wrapper.wrappedWidget()] + wrapper.wrappedWidget().findChildren(QComboBox)
            names = dict(zip(param.options(), labels))
            for combo in (c for c in combos if isinstance(c, QComboBox)):
                for i in range(combo.count()):
                    shown = names.get(combo.itemData(i)) or names.get(combo.itemText(i))
                    if shown:
                        combo.setItemText(i, shown)

    def _choose_water(self) -> None:
        """WATER: not one of our own output layers (QGIS preselects the active layer, which after a plan is
        one of them); the water last planned on when it is in the project, else the first raster or polygon
        layer that is not ours."""
        wrapper = self.wrappers.get("WATER")
        if wrapper is None:
            return
        project = QgsProject.instance()
        current = project.mapLayer(str(wrapper.parameterValue() or "")) if wrapper.parameterValue() else None
        if current is not None and not current.customProperty(OUTPUT_PROPERTY):
            return
        candidates = [layer for layer in project.mapLayers().values() if not layer.customProperty(OUTPUT_PROPERTY)
                      and (layer.type() == QgsMapLayerType.RasterLayer or (
                          layer.type() == QgsMapLayerType.VectorLayer and
                          QgsWkbTypes.geometryType(layer.wkbType()) == QgsWkbTypes.PolygonGeometry))]
        last = QgsSettings().value(LAST_WATER_KEY, "")
        chosen = next((layer for layer in candidates if layer.source() == last), candidates[0] if candidates else None)
        if chosen is not None:
            wrapper.setParameterValue(chosen.id(), self.processing_context)


class RiverCoverDialog(AlgorithmDialog):
    def getParametersPanel(self, alg, parent):  # noqa: N802
        return SectionedParametersPanel(parent, alg, self.in_place, self.active_layer)


def remember_water(source: str) -> None:
    """The water a plan was made on, for the next dialog's preselection."""
    if source:
        QgsSettings().setValue(LAST_WATER_KEY, source)
