"""The vehicle: speed through the water and how fast it turns."""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ..errors import RiverCoverError
from ..options import TURN_RATE, VEHICLE_SPEED

SPEED = VEHICLE_SPEED
FREE_TURN = 15.0  # deg


@dataclass(frozen=True)
class Vehicle:
    """An ASV driving GPS waypoints.

    speed: through the water, m/s. turn_rate: the fastest heading change, deg/s; min_turn_radius (m)
    caps it further at speed / radius. A heading change of dpsi at a waypoint costs
    max(0, |dpsi| - free_turn) / rate seconds on top of the travel time: gentle bends (up to
    free_turn degrees) are followed on the move, a U-turn at the end of a pass costs about
    (180 - free_turn) / turn_rate.
    """

    speed: float = SPEED
    turn_rate: float = TURN_RATE
    min_turn_radius: float = 0.0
    free_turn: float = FREE_TURN

    def __post_init__(self):
        if not (np.isfinite(self.speed) and self.speed > 0):
            raise RiverCoverError(f"--vehicle-speed must be a positive speed through the water (m/s), not {self.speed}")
        if not (np.isfinite(self.turn_rate) and self.turn_rate > 0):
            raise RiverCoverError(f"--turn-rate must be a positive rate in deg/s, not {self.turn_rate}")
        if not (np.isfinite(self.min_turn_radius) and self.min_turn_radius >= 0):
            raise RiverCoverError(f"the minimum turn radius must be >= 0 m, not {self.min_turn_radius}")
        if not 0 <= self.free_turn < 180:
            raise RiverCoverError(f"the free turn angle must be in [0, 180) degrees, not {self.free_turn}")

    @property
    def rate(self) -> float:
        """Effective turn rate, rad/s."""
        rate = np.radians(self.turn_rate)
        if self.min_turn_radius > 0:
            rate = min(rate, self.speed / self.min_turn_radius)
        return float(rate)

    def turn_time(self, heading_change) -> np.ndarray:
        """Seconds lost to heading changes (radians, any sign), vectorised."""
        extra = np.abs(np.asarray(heading_change, float)) - np.radians(self.free_turn)
        return np.maximum(extra, 0.0) / self.rate

    def describe(self) -> dict:
        return asdict(self)


def vehicle_from_options(options: dict) -> Vehicle:
    """A planner's options: a Vehicle under "vehicle", or vehicle_speed / turn_rate / min_turn_radius."""
    given = options.get("vehicle")
    if isinstance(given, Vehicle):
        return given
    return Vehicle(speed=float(options.get("vehicle_speed") or SPEED),
                   turn_rate=float(options.get("turn_rate") or TURN_RATE),
                   min_turn_radius=float(options.get("min_turn_radius") or 0.0))
