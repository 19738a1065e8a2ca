"""What a plan takes from its line spacing: the waypoint deviation and the default clearance, both set from
the narrowest swath, and the bank strips the clearance leaves unswept. The spacing itself, and the
depth-adaptive lane layout, come from model/sensors.py (SpacingChoice)."""
from __future__ import annotations

import shapely

from ..model.sensors import SpacingChoice
from ..options import DEFAULT_CLEARANCE


# ---------------------------------------------------------------- spacing, clearance


DEVIATION_SHARE = 0.1  # the waypoint deviation is at most this share of the narrowest swath


def plan_deviation(choice: SpacingChoice, max_deviation: float) -> float:
    """The waypoint thinning's deviation: --max-deviation, but at most a tenth of the narrowest swath (a
    deviation large beside the lanes' spacing would open gaps between their swaths). Of the narrowest, not
    of the reference spacing: at --min-depth 1 the depth-adaptive Congaree lanes are 3.1 m apart while the
    reference is 7.1 m, and a 0.71 m deviation came out larger than the default clearance (0.14 m)."""
    return float(min(float(max_deviation), DEVIATION_SHARE * choice.narrowest_swath))


def default_clearance(choice: SpacingChoice, max_deviation: float, ceiling: float = DEFAULT_CLEARANCE) -> float:
    """The clearance when none is given: 5 m, but never more than half the narrowest swath less twice
    the waypoint thinning's deviation, so that the swath of the lane nearest a bank still reaches it.
    Twice: a lane that comes closer than the clearance to a bank is moved out to the clearance plus one
    deviation (lines.off_banks, so that the thinned line keeps the clearance), and thinning may then
    move it one deviation further off; with one deviation only, the swath's edge just touched the
    nearest point of the bank and every pixel step and notch of a raster mask beyond it went unsurveyed
    (a 23 m river at 9.2 m spacing: 95.1% covered, 99.8% now). With the deviation of plan_deviation (at
    most a tenth of that swath) the clearance is at least 0.3 swath (or 5 m), more than the deviation, so
    the clearance less the deviation that joined lines keep is never negative."""
    return float(max(0.0, min(ceiling, choice.half_swath - 2.0 * max_deviation)))


def bank_strips(geometry, half_swath: float) -> float:
    """Area (m^2) of the surveyable water (deep enough, with a layout) that no swath reaches because the
    clearance keeps the lanes more than half a swath off the banks; 0 when the clearance does not."""
    if geometry.clearance <= half_swath + 1e-9:
        return 0.0
    target = geometry.channel.water
    if geometry.layout is not None and geometry.layout.deep_water is not None:
        target = shapely.intersection(target, geometry.layout.deep_water)
    reached = shapely.buffer(geometry.safe, half_swath, quad_segs=4)
    return float(shapely.difference(target, reached).area)
