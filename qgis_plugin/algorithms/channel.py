"""rivercover:channel: the channel model of a reach as layers (centreline, banks, width clusters,
meander vertices)."""
from __future__ import annotations

from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)

from ..qgis_io import DOUBLE, INT, STRING, feature, fields, point, polyline, qgs_geometry, utm_crs
from .base import RiverCoverAlgorithm


class ChannelAlgorithm(RiverCoverAlgorithm):
    NAME = "channel"
    DISPLAY = "Channel model (centreline, banks, width clusters, meanders)"
    GROUP_ID = "river"
    HELP = (
        "<p>Builds the channel model of the reach between <b>UPSTREAM</b> and <b>DOWNSTREAM</b>: the main "
        "channel's centreline (keeping to the middle, preferring the widest branch), a cross-section at "
        "every station and the banks where they meet land.</p>"
        "<p><b>CENTRELINE</b>: one segment per station, with chainage <i>s</i> (m from the upstream end), "
        "<i>width</i>, <i>left</i>/<i>right</i> distances to the banks and signed <i>curvature</i> (1/m, "
        "positive turning left). <b>BANKS</b>: left and right bank lines, oriented downstream. "
        "<b>CLUSTERS</b>: stretches of about the same width, each with the number of passes "
        "at <i>SPACING</i> (the L-cover segmentation). <b>VERTICES</b>: the meander test's bank vertices, "
        "labelled inner, outer or straight (the M-cover segmentation).</p>"
        "<p>Points may be in any CRS; ends within <i>SNAP_TOLERANCE</i> of the water are moved onto it.</p>"
    )

    def define(self):
        self.add_water_parameters(with_ends=True)
        self.addParameter(self.decimals(QgsProcessingParameterNumber(
            "SPACING", "Line spacing for the width clusters (m)", QgsProcessingParameterNumber.Double, 20.0,
            minValue=0.01), 2))
        self.add_layer_output("CENTRELINE", "Centreline", QgsProcessing.TypeVectorLine)
        self.add_layer_output("BANKS", "Banks", QgsProcessing.TypeVectorLine)
        self.add_layer_output("CLUSTERS", "Width clusters", QgsProcessing.TypeVectorPolygon)
        self.add_layer_output("VERTICES", "Meander vertices", QgsProcessing.TypeVectorPoint)
        self.add_number_outputs(("LENGTH_M", "Reach length (m)"),
                                ("MEDIAN_WIDTH_M", "Median width (m)"),
                                ("CLUSTER_COUNT", "Width clusters"))

    def check(self, parameters, context):
        message = self.check_ends(parameters, context)
        if message:
            return message
        self.water_values(parameters, context)
        return None

    def perform(self, parameters, context, feedback):
        import shapely

        from rivercover_core.geo.river import polygons_of
        from rivercover_core.model.segments import bank_vertices, width_clusters

        spacing = self.parameterAsDouble(parameters, "SPACING", context)
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            river = self.river(parameters, context, feedback, progress.part(0.0, 0.2))
            channel = self.channel(parameters, context, feedback, river, progress.part(0.2, 0.8))
            progress(0.8, "width clusters and meander vertices")
            clusters = width_clusters(channel, spacing)
            vertices = bank_vertices(channel)
            polygons = [shapely.MultiPolygon(polygons_of(channel.water_between(c.s0, c.s1))) for c in clusters]
        crs = utm_crs(river.epsg)
        results = {"LENGTH_M": channel.length, "MEDIAN_WIDTH_M": channel.median_width,
                   "CLUSTER_COUNT": len(clusters)}

        spec = fields(("station", INT), ("s", DOUBLE), ("width", DOUBLE), ("left", DOUBLE), ("right", DOUBLE),
                      ("curvature", DOUBLE))
        sink, results["CENTRELINE"] = self.sink(parameters, "CENTRELINE", context, spec, QgsWkbTypes.LineString,
                                                crs, "centreline", "Centreline")
        w = channel.width
        mid = lambda a: 0.5 * (a[:-1] + a[1:])  # noqa: E731 (segment values: mean of the two stations)
        seg_w, seg_l, seg_r, seg_k = mid(w), mid(channel.left), mid(channel.right), mid(channel.curvature)
        self.add_features(sink, (
            feature(spec, polyline(channel.xy[i:i + 2]),
                    [i, round(float(channel.s[i]), 3), round(float(seg_w[i]), 3), round(float(seg_l[i]), 3),
                     round(float(seg_r[i]), 3), float(seg_k[i])])
            for i in range(len(channel.s) - 1)))

        spec = fields(("side", STRING), ("length_m", DOUBLE))
        sink, results["BANKS"] = self.sink(parameters, "BANKS", context, spec, QgsWkbTypes.LineString, crs, "banks",
                                           "Banks")
        self.add_features(sink, [
            feature(spec, polyline(channel.left_points), ["left", round(channel.left_bank.length, 2)]),
            feature(spec, polyline(channel.right_points), ["right", round(channel.right_bank.length, 2)])])

        spec = fields(("cluster", INT), ("s0", DOUBLE), ("s1", DOUBLE), ("length_m", DOUBLE), ("passes", INT),
                      ("width_m", DOUBLE))
        sink, results["CLUSTERS"] = self.sink(parameters, "CLUSTERS", context, spec, QgsWkbTypes.MultiPolygon, crs,
                                              "clusters", "Width clusters")
        self.add_features(sink, [
            feature(spec, qgs_geometry(poly),
                    [c.index, round(c.s0, 2), round(c.s1, 2), round(c.length, 2), c.k, round(c.width, 2)])
            for c, poly in zip(clusters, polygons)])

        spec = fields(("side", STRING), ("s", DOUBLE), ("label", STRING))
        sink, results["VERTICES"] = self.sink(parameters, "VERTICES", context, spec, QgsWkbTypes.Point, crs,
                                              "vertices", "Meander vertices")
        self.add_features(sink, [feature(spec, point(xy), [bank.side, round(float(s), 2), str(label)])
                                 for bank in vertices for xy, s, label in zip(bank.xy, bank.s, bank.label)])
        feedback.setProgress(100)
        return results
