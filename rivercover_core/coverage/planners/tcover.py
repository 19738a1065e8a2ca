"""T-cover: transversal boustrophedon (IROS 2019): lines across the channel at most a spacing apart.

The spacing is a maximum between neighbouring lines anywhere off the bank strips: lines across the
river fan out towards the outer bank of every bend, so they are laid a spacing apart along the farther of
the two curves one spacing in from the banks (interior_arc), where they are farthest apart; nearer the
inner bank they are closer. From the launch point the lines run upstream bank to bank, alternating
direction, joined along the bank; then back down the channel to the launch point.
"""
from __future__ import annotations

import numpy as np

from ..passes import interior_arc
from ..plan import Sweep


def plan(request):
    ch, g, sp = request.channel, request.geometry, request.spacing
    arc = interior_arc(ch, sp)
    n = max(1, int(np.ceil(arc[-1] / sp - 1e-9)))
    at = (np.arange(n) + 0.5) * (arc[-1] / n)
    stations = np.interp(at, arc, ch.s)[::-1]  # from the downstream end up
    b = request.builder()
    pid = 0
    for i, s in enumerate(stations):
        f0, f1 = (0.0, 1.0) if i % 2 == 0 else (1.0, 0.0)
        across = g.at_fraction(np.full(2, s), np.array([f0, f1]))
        for piece in g.clip(np.linspace(across[0], across[1], 16)):
            b.survey(piece, pass_id=pid, cluster=0, direction=None, bend=None)
            pid += 1
    b.home()
    return request.plan("tcover", b.legs, closed=True, details=Sweep(lines=int(n)))
