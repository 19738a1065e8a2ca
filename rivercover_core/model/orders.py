"""IHO S-44, 6th edition (2020), Table 1: the survey orders, what each allows and what it needs.

Per order, at 95% confidence: the total horizontal uncertainty THU = fixed + k d, the total vertical
uncertainty TVU(d) = sqrt(a^2 + (b d)^2), the smallest cubic feature the survey must detect (none
for 1b and 2), and the bathymetric coverage (200% Exclusive, 100% Special and 1a, 5% 1b and 2).

What follows for the design (`plan --standard ORDER`):
* 200% (Exclusive): every point ensonified twice, so multibeam lanes half the 100% spacing apart;
* 100% (Special, 1a): multibeam lanes whose swaths overlap (the --overlap);
* 5% (1b, 2): single beam allowed, at the 5th edition's line spacing (1b max(3 d, 25 m), 2 max(4 d, 200 m),
  model/sensors.py), or a multibeam at its 100% spacing;
* a single beam for an order asking for 100% or 200% cannot meet it: refused in one line.

What follows for the QA grid (survey/qa.py): node size and holiday size from the feature size, the
TVU allowance per node, and the coverage the verdict asks for.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import RiverCoverError
from ..options import ORDERS

# NOAA HSSD complete-coverage grid resolution by depth band (m of depth: m of node), used where an order
# names no feature size (1b, 2): 1 m nodes to 20 m depth, 2 m to 40 m, 4 m to 80 m, 8 m to 160 m, 16 m beyond.
DEPTH_BANDS = ((20.0, 1.0), (40.0, 2.0), (80.0, 4.0), (160.0, 8.0), (np.inf, 16.0))
MIN_SOUNDINGS = 5  # a node is dense enough with this many soundings (common practice, HydrOffice QC Tools)
DENSITY_SHARE = 0.95  # ... and at least this share of the nodes must be
TVU_SHARE = 0.95  # at least this share of the nodes within the order's TVU


@dataclass(frozen=True)
class Order:
    """One order of S-44 (2020) Table 1."""

    name: str  # as --standard takes it: exclusive, special, 1a, 1b, 2
    title: str
    thu_fixed: float  # m
    thu_k: float  # share of the depth
    a: float  # m
    b: float  # share of the depth
    feature_m: float | None  # cubic features larger than this are detected (None: not specified)
    feature_share_beyond: float | None  # 1a: beyond FEATURE_DEPTH, features of this share of the depth
    coverage: float  # bathymetric coverage, percent

    def tvu(self, depth) -> np.ndarray:
        """Allowed total vertical uncertainty (95%) at `depth` metres."""
        d = np.asarray(depth, float)
        return np.sqrt(self.a ** 2 + (self.b * d) ** 2)

    def thu(self, depth) -> np.ndarray:
        return self.thu_fixed + self.thu_k * np.asarray(depth, float)

    def feature_size(self, depth) -> np.ndarray | None:
        """The smallest feature (m) the order must detect at `depth`; None where it specifies none."""
        if self.feature_m is None:
            return None
        d = np.asarray(depth, float)
        if self.feature_share_beyond is None:
            return np.full(d.shape, self.feature_m)
        return np.where(d <= FEATURE_DEPTH, self.feature_m, self.feature_share_beyond * d)

    @property
    def full_coverage(self) -> bool:
        """100% or 200%: a swath system and every node sounded."""
        return self.coverage >= 100.0

    @property
    def multiplicity(self) -> int:
        """How many times every point is to be seen (200%: 2)."""
        return max(1, int(round(self.coverage / 100.0)))

    def node_size(self, depth: float) -> float:
        """QA grid node (m) at `depth`: half the feature size, so that a feature fills at least one whole
        node; where the order names none, NOAA's complete-coverage band (1 m to 20 m depth, 2 m to 40 m, ...)."""
        band = next(node for deepest, node in DEPTH_BANDS if depth <= deepest)
        size = self.feature_size(depth)
        return band if size is None else float(min(band, 0.5 * float(size)))


FEATURE_DEPTH = 40.0  # m: 1a's 2 m features hold to this depth, 10% of the depth beyond

ORDER_TABLE = {o.name: o for o in (
    Order("exclusive", "Exclusive Order", 1.0, 0.0, 0.15, 0.0075, 0.5, None, 200.0),
    Order("special", "Special Order", 2.0, 0.0, 0.25, 0.0075, 1.0, None, 100.0),
    Order("1a", "Order 1a", 5.0, 0.05, 0.5, 0.013, 2.0, 0.10, 100.0),
    Order("1b", "Order 1b", 5.0, 0.05, 0.5, 0.013, None, None, 5.0),
    Order("2", "Order 2", 20.0, 0.10, 1.0, 0.023, None, None, 5.0),
)}
assert tuple(ORDER_TABLE) == ORDERS


def order_of(name: str) -> Order:
    try:
        return ORDER_TABLE[str(name).lower()]
    except KeyError:
        raise RiverCoverError(f"unknown IHO S-44 order {name!r}; use one of {', '.join(ORDERS)}") from None


def check_sensor_for(order: Order, sensor: str) -> None:
    """One line when the sensor cannot give the order's bathymetric coverage."""
    if sensor == "singlebeam" and order.full_coverage:
        raise RiverCoverError(
            f"--standard {order.name}: IHO S-44 (2020) {order.title} needs {order.coverage:g}% bathymetric coverage, "
            f"which a single beam cannot give; use --sensor multibeam --swath-angle DEG, or order 1b or 2 for a "
            f"single beam")
