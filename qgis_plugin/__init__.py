"""RiverCover QGIS plugin: coverage planning of river reaches for an autonomous surface vehicle."""
from . import bootstrap

# before anything imports shapely, rasterio, ...: the plugin's verified packages come first
bootstrap.use_vendor()


def classFactory(iface):  # noqa: N802 (QGIS entry point)
    from .plugin import RiverCoverPlugin

    return RiverCoverPlugin(iface)
