"""LM-cover (width-based M-cover): width clusters first, then M-cover inside each.

Meander segments are cut at the cluster boundaries; each piece takes its cluster's pass count,
rounded up to even, so a widening river gets more passes where it needs them.
"""
from __future__ import annotations

from ...model.segments import Span, meander_segments, width_clusters
from .mcover import meander_tour


def plan(request):
    ch = request.channel
    lane_width = request.geometry.lane_width
    clusters = width_clusters(ch, request.spacing, min_length=request.options.get("min_cluster_length"),
                              widths=lane_width)
    bends = meander_segments(ch, min_length=request.options.get("min_segment_length"))
    pieces = []
    for c in clusters:
        for bend in bends:
            s0, s1 = max(c.s0, bend.s0), min(c.s1, bend.s1)
            if s1 - s0 > 1e-6:
                k = 1 if request.centre_only else c.k
                pieces.append(Span(s0, s1, request.passes(k, even=True), len(pieces), bend.side, c.width))
    return meander_tour(request, pieces, "lmcover", clusters=clusters)
