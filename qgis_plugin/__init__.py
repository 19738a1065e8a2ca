"""RiverCover QGIS plugin: coverage planning of river reaches for an autonomous surface vehicle."""


def classFactory(iface):  # noqa: N802 (QGIS entry point)
    from .plugin import RiverCoverPlugin

    return RiverCoverPlugin(iface)
