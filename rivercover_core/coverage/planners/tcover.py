"""T-cover: transversal boustrophedon (IROS 2019): lines across the channel every `spacing`.

The spacing holds along the outer bank of every bend (where cross-sections fan out), not just on
the centreline. From the launch point the lines run upstream bank to bank, alternating direction,
joined along the bank; then back down the channel to the launch point.
"""
from __future__ import annotations

import numpy as np

from ..plan import Sweep


def plan(request):
    ch, g, sp = request.channel, request.geometry, request.spacing
    # arc length along the farther bank grows by (1 + |C| b) per metre of centreline
    fan = 1.0 + np.abs(ch.curvature) * np.maximum(ch.left, ch.right)
    bank_arc = np.r_[0.0, np.cumsum(0.5 * (fan[1:] + fan[:-1]) * np.diff(ch.s))]
    n = max(1, int(np.ceil(bank_arc[-1] / sp)))
    at = (np.arange(n) + 0.5) * (bank_arc[-1] / n)
    stations = np.interp(at, bank_arc, ch.s)[::-1]  # from the downstream end up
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
