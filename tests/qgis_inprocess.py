"""Running the plugin's algorithms in this process (processing.run) and reading their outputs."""
from __future__ import annotations

from qgis.core import QgsProcessingFeedback, QgsRasterLayer, QgsVectorLayer


def point(lonlat) -> str:
    return f"{lonlat[0]},{lonlat[1]} [EPSG:4326]"


def run(alg: str, params: dict, feedback=None, context=None):
    import processing

    return processing.run(f"rivercover:{alg}", params, feedback=feedback or QgsProcessingFeedback(),
                          context=context)


def layer_of(value, context=None):
    if isinstance(value, (QgsVectorLayer, QgsRasterLayer)):
        return value
    if context is not None:
        found = context.getMapLayer(value)
        if found is not None:
            return found
    return QgsVectorLayer(value, "out", "ogr")


def rows(layer) -> list[dict]:
    names = layer.fields().names()
    return [dict(zip(names, f.attributes())) for f in layer.getFeatures()]


def plan_params(c, tmp_path, **extra) -> dict:
    params = {"WATER": c["path"], "UPSTREAM": point(c["upstream"]), "DOWNSTREAM": point(c["downstream"]),
              "START": point(c["start"]), "SPACING": c["spacing_m"], "METHOD": "mcover", "SPEED": 1.5,
              "MISSION": str(tmp_path / "mission.waypoints"), "PASSES": "memory:", "WAYPOINTS": "memory:"}
    params.update(extra)
    return params
