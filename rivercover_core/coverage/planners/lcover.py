"""L-cover: longitudinal passes over width clusters (IROS 2019).

The reach is split into clusters of about the same width (segments.width_clusters), each with k
passes at the centres of k equal strips, k the fewest that keep them at most a spacing apart at every
station of the cluster (the spacing is a maximum). From the launch point at the downstream end the boat works
upstream: a cluster with an odd k is surveyed whole (up, down, ..., up) and left at its upstream
end; one with an even k gets k - 1 passes on the way up and its last pass on the way back down, so
the return to the launch point is survey wherever a pass is left and transit elsewhere.
"""
from __future__ import annotations

from ..plan import DOWN, UP, Spans
from ..passes import strip_fraction
from ...model.segments import width_clusters


def cluster_order(k: int, from_left: bool) -> list[int]:
    """Pass indices (from the right bank) in driving order, starting at the bank the boat is nearest."""
    order = list(range(k))
    return order[::-1] if from_left else order


def plan(request):
    ch, g = request.channel, request.geometry
    clusters = width_clusters(ch, request.spacing, min_length=request.options.get("min_cluster_length"),
                              widths=g.lane_width)
    one_pass = request.centre_only
    clusters = [c.__class__(s0=c.s0, s1=c.s1, k=1 if one_pass else request.passes(c.k), index=c.index, width=c.width)
                for c in clusters]
    b = request.builder()
    saved = []  # the last pass of each even cluster, surveyed on the way back down
    pid = 0
    for c in reversed(clusters):  # downstream cluster first
        _, f_now = request.router.fraction(b.position)
        order = cluster_order(c.k, from_left=bool(f_now[0] > 0.5))
        now = order if c.k % 2 else order[:-1]
        for n, j in enumerate(now):
            up = n % 2 == 0
            s0, s1 = (c.s1, c.s0) if up else (c.s0, c.s1)
            for piece in g.survey_line(s0, s1, strip_fraction(j, c.k)):
                b.survey(piece, pass_id=pid, cluster=c.index, direction=UP if up else DOWN)
            pid += 1
        saved.append((c, None if c.k % 2 else order[-1]))
    for c, j in reversed(saved):  # upstream cluster first, on the way down
        if j is None:
            b.transit(g.line(c.s0, c.s1, 0.5))  # along the middle, where the current is fastest
            continue
        for piece in g.survey_line(c.s0, c.s1, strip_fraction(j, c.k)):
            b.survey(piece, pass_id=pid, cluster=c.index, direction=DOWN)
        pid += 1
    b.home()
    return request.plan("lcover", b.legs, closed=True, details=Spans(clusters=tuple(clusters)))
