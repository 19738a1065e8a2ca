"""QML styles of the output layers (resources/styles/NAME.qml), applied when QGIS loads them."""
from __future__ import annotations

import os

from qgis.core import QgsProcessingLayerPostProcessorInterface

from .bootstrap import resource

STYLE_DIR = resource("styles")
STYLES = ("passes", "waypoints", "ends", "centreline", "banks", "clusters", "vertices", "water", "track", "soundings",
          "report_passes", "swath", "gaps", "fences", "ties", "shallow", "holidays")  # vector layers; qa_grid.qml
# is the QA GeoTIFF's
PART_STYLES = ("waypoints", "fences")  # categorized by the mission part: one category a part the layer holds
OUTPUT_PROPERTY = "rivercover/output"  # on every layer an algorithm loads: the dialog never offers it as WATER


def style_path(name: str) -> str:
    return os.path.join(STYLE_DIR, f"{name}.qml")


def apply_style(layer, name: str) -> bool:
    """Load resources/styles/NAME.qml onto the layer (a parts style then categorized by the parts the layer
    holds); True if it was applied."""
    path = style_path(name)
    if layer is None or not os.path.exists(path):
        return False
    _message, ok = layer.loadNamedStyle(path)
    if ok and name in PART_STYLES:
        categorize_parts(layer)
    if ok:
        layer.triggerRepaint()
    return bool(ok)


def categorize_parts(layer, field: str = "mission") -> int:
    """One category for each mission part the layer holds, in the style's colours (cycled past twelve),
    named by the part's file: `part 2: survey_02.waypoints`. The number of categories."""
    from qgis.core import QgsCategorizedSymbolRenderer, QgsFeatureRequest, QgsRendererCategory

    renderer = layer.renderer()
    index = layer.fields().indexOf(field)
    if not isinstance(renderer, QgsCategorizedSymbolRenderer) or index < 0 or not renderer.categories():
        return 0
    template = renderer.categories()  # kept: each category owns its symbol
    symbols = [c.symbol().clone() for c in template]
    has_file = layer.fields().indexOf("file") >= 0
    files: dict = {}
    request = QgsFeatureRequest().setFlags(QgsFeatureRequest.NoGeometry)
    request.setSubsetOfAttributes([field, "file"] if has_file else [field], layer.fields())
    for f in layer.getFeatures(request):
        files.setdefault(f[field], f["file"] if has_file else "")
    parts = sorted(k for k in files if k is not None)
    categories = [QgsRendererCategory(k, symbols[(int(k) - 1) % len(symbols)].clone(),  # the style's, cycled
                                      f"part {k}: {files[k]}" if files[k] else f"part {k}") for k in parts]
    layer.setRenderer(QgsCategorizedSymbolRenderer(field, categories))
    layer.emitStyleChanged()
    return len(categories)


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
        layer.setCustomProperty(OUTPUT_PROPERTY, self.style)  # after the style, whose custom properties replace all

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
