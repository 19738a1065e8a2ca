"""QML styles of the output layers (resources/styles/NAME.qml), applied when QGIS loads them."""
from __future__ import annotations

import os

from qgis.core import QgsProcessingLayerPostProcessorInterface

from .bootstrap import resource

STYLE_DIR = resource("styles")
STYLES = ("passes", "waypoints", "ends", "centreline", "banks", "clusters", "vertices", "water", "track", "soundings",
          "report_passes", "swath", "gaps", "holidays")  # vector layers; qa_grid.qml is the QA GeoTIFF's


def style_path(name: str) -> str:
    return os.path.join(STYLE_DIR, f"{name}.qml")


def apply_style(layer, name: str) -> bool:
    """Load resources/styles/NAME.qml onto the layer; True if it was applied."""
    path = style_path(name)
    if layer is None or not os.path.exists(path):
        return False
    _message, ok = layer.loadNamedStyle(path)
    if ok:
        layer.triggerRepaint()
    return bool(ok)


class StylePostProcessor(QgsProcessingLayerPostProcessorInterface):
    """Styles (and names) an output layer once Processing has loaded it into the project."""

    # QGIS does not take ownership of post-processors: keep them alive here until they have run.
    _alive: list = []

    def __init__(self, style: str, name: str | None = None):
        super().__init__()
        self.style = style
        self.name = name

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802 (QGIS API)
        if self.name:
            layer.setName(self.name)
        if not apply_style(layer, self.style) and feedback is not None:
            feedback.pushInfo(f"style {self.style} not found in {STYLE_DIR}")

    @classmethod
    def create(cls, style: str, name: str | None = None) -> "StylePostProcessor":
        processor = cls(style, name)
        cls._alive.append(processor)
        del cls._alive[:-64]
        return processor


def style_on_load(context, dest_id: str, style: str, name: str | None = None) -> None:
    """If the output `dest_id` is to be loaded into the project, style it with resources/styles/STYLE.qml."""
    if dest_id and context.willLoadLayerOnCompletion(dest_id):
        context.layerToLoadOnCompletionDetails(dest_id).setPostProcessor(StylePostProcessor.create(style, name))
