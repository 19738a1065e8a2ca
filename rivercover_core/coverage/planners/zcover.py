"""Z-cover: one zig-zag from bank to bank along the reach (IROS 2019).

From the launch point to the upstream end bouncing between the banks, then straight back along the
centre to the launch point. Two consecutive legs meet at a bank and open towards the other; the line
spacing is the most they may be apart there, off the bank strips (within one spacing of the far bank
the V is wider, and the bank strips are the clearance's). So each leg advances along the river by at
most leg_advance (for the spacing less two waypoint deviations: the thinning may move each leg by one):
the zig-zag runs at `angle` degrees to the flow (option, default 30) where the spacing allows, and
steeper where it does not; a spacing of about the river's width gives the classic 30-degree zig-zag of
a quick look, a survey spacing a zig-zag of nearly transverse lines (on the Congaree at 28 m, 82 degrees:
1.3 times T-cover's path). Where a bend or a corner of the banks still leaves a stripe between two
legs (objectives.holidays), the legs of that V are tightened and the zig-zag laid again.
"""
from __future__ import annotations

import numpy as np
import shapely

from ...errors import RiverCoverError
from ...objectives import holidays
from ..passes import interior_arc
from ..plan import DOWN, UP, Sweep


def leg_advance(width, spacing: float, angle_deg: float, clearance: float = 0.0) -> np.ndarray:
    """How far along the river a leg across `width` may advance: width / tan(angle), and no more than keeps
    two consecutive legs a spacing apart one spacing in from the bank they open towards. The legs run between
    the lines `clearance` off the banks; one spacing from the far bank lies the share
    f = (width - spacing - clearance) / (width - 2 clearance) of a leg's run from their meeting, where they
    are f (a + a') apart along the river for advances a and a': so a <= spacing / (2 f). A river under two
    spacings has no such water."""
    width = np.asarray(width, float)
    free = width / np.tan(np.radians(angle_deg))
    share = (width - spacing - clearance) / np.maximum(width - 2.0 * clearance, 1e-9)
    with np.errstate(divide="ignore", invalid="ignore"):
        hold = np.where((width > 2.0 * spacing) & (share > 0), spacing / (2.0 * share), np.inf)
    return np.minimum(free, hold)


def plan(request):
    ch, g, sp = request.channel, request.geometry, request.spacing
    angle = float(request.options.get("angle", 30.0))
    if not 5.0 <= angle <= 85.0:
        raise RiverCoverError(f"--angle must be between 5 and 85 degrees to the flow, not {angle}")
    reach = sp - 2.0 * g.max_deviation  # each leg thinned by up to a deviation
    scale = np.ones(0)
    for _ in range(ZIGZAG_ROUNDS):  # laid, measured, and the V's that leave a stripe tightened (a bend, a corner)
        vertices = zigzag(ch, g, reach, angle, scale)
        legs = g.clip_many([g.at_fraction(ss, f0 + (f1 - f0) * (ss - s0) / (s1 - s0))
                            for (s0, f0), (s1, f1) in zip(vertices[:-1], vertices[1:])
                            for ss in [g.stations_between(s0, s1)]])
        tight = v_with_stripes(ch, vertices, [p for pieces in legs for p in pieces], sp)
        if not len(tight):
            break
        scale = np.r_[scale, np.ones(max(0, len(vertices) - 1 - len(scale)))]
        scale[np.r_[tight - 1, tight]] *= ZIGZAG_TIGHTEN
    b = request.builder()
    for n, pieces in enumerate(legs):
        for piece in pieces:
            b.survey(piece, pass_id=n, cluster=0, direction=UP)
    b.home()
    laid = angle_of(vertices, ch)
    return request.plan("zcover", b.legs, closed=True,
                        details=Sweep(lines=len(vertices) - 1, angle_deg=angle if laid is None else max(angle, laid),
                                      return_direction=DOWN))


ZIGZAG_ROUNDS = 4  # Z-cover lays its zig-zag at most this many times
ZIGZAG_TIGHTEN = 0.8  # the legs of a V that leaves a stripe advance this share of what they did


def zigzag(ch, g, reach: float, angle: float, scale: np.ndarray) -> list[tuple[float, float]]:
    """The zig-zag's vertices (chainage, fraction from the right bank) from the downstream end up: each leg's
    advance is leg_advance at the widest section of it and the next, along the farther interior edge (where the
    legs fan out), times its `scale` (1 past its end)."""
    arc = interior_arc(ch, reach + 2.0 * g.max_deviation)
    a, f, vertices = arc[-1], 0.0, []
    while a > 0:
        s = float(np.interp(a, arc, ch.s))
        vertices.append((s, f))
        step = float(leg_advance(ch.at(s, "width"), reach, angle, g.clearance))
        for _ in range(2):
            near = (ch.s <= s) & (ch.s >= float(np.interp(a - 2.0 * step, arc, ch.s)))
            width = max(float(ch.at(s, "width")), float(ch.width[near].max()) if near.any() else 0.0)
            step = float(leg_advance(width, reach, angle, g.clearance))
        leg = len(vertices) - 1
        a -= max(step * (scale[leg] if leg < len(scale) else 1.0), g.max_deviation)
        f = 1.0 - f
    vertices.append((0.0, f))
    return vertices


def v_with_stripes(ch, vertices, lines: list[np.ndarray], spacing: float) -> np.ndarray:
    """The inner vertices whose V holds a stripe of the interior holidays (objectives.holidays: its pieces of
    MIN_STRIPE_M2 or more), by chainage: the V of vertex v spans its two neighbours'."""
    inside = holidays.interior(ch.water, spacing)
    left = shapely.get_parts(holidays.unswept(inside, holidays.swaths(lines, spacing), spacing))
    left = left[shapely.area(left) >= holidays.MIN_STRIPE_M2] if len(left) else left
    if not len(left) or len(vertices) < 3:
        return np.zeros(0, np.int64)
    at, _ = ch.to_sn(shapely.get_coordinates(shapely.centroid(left)))
    s = np.array([v[0] for v in vertices])  # descending
    v = np.clip(np.searchsorted(-s, -at), 1, len(s) - 2)  # the first vertex upstream of each stripe
    nearer = np.where(np.abs(s[v - 1] - at) < np.abs(s[v] - at), np.maximum(v - 1, 1), v)
    return np.unique(np.r_[nearer, np.clip(nearer + 1, 1, len(s) - 2)])


def angle_of(vertices, channel) -> float | None:
    """The zig-zag's median angle to the flow (degrees), or None without a leg."""
    s = np.array([v[0] for v in vertices])
    advance = np.abs(np.diff(s))
    width = channel.at(0.5 * (s[1:] + s[:-1]), "width")
    return round(float(np.degrees(np.median(np.arctan2(width, np.maximum(advance, 1e-9))))), 1) if len(s) > 1 else None
