"""Z-cover: one zig-zag from bank to bank along the reach (IROS 2019), for tight budgets.

From the launch point to the upstream end bouncing between the banks at `angle` degrees to the
flow (option, default 30), then straight back along the centre to the launch point. Not complete
coverage by design.
"""
from __future__ import annotations

import numpy as np

from ...errors import RiverCoverError
from ..plan import DOWN, UP, Sweep


def plan(request):
    ch, g = request.channel, request.geometry
    angle = float(request.options.get("angle", 30.0))
    if not 5.0 <= angle <= 85.0:
        raise RiverCoverError(f"--angle must be between 5 and 85 degrees to the flow, not {angle}")
    cot = 1.0 / np.tan(np.radians(angle))
    # zig-zag vertices: each leg advances (its width) x cot(angle) upstream
    s, f, vertices = ch.length, 0.0, []
    while s > 0:
        vertices.append((s, f))
        s -= max(ch.at(s, "width") * cot, g.max_deviation)
        f = 1.0 - f
    vertices.append((0.0, f))
    b = request.builder()
    for n, ((s0, f0), (s1, f1)) in enumerate(zip(vertices[:-1], vertices[1:])):
        ss = g.stations_between(s0, s1)
        frac = f0 + (f1 - f0) * (ss - s0) / (s1 - s0)
        for piece in g.clip(g.at_fraction(ss, frac)):
            b.survey(piece, pass_id=n, cluster=0, direction=UP)
    b.home()
    return request.plan("zcover", b.legs, closed=True,
                        details=Sweep(lines=len(vertices) - 1, angle_deg=angle, return_direction=DOWN))
