"""A first tide-aware planner: the optimal planner run under the tide as it will be, and the best of those plans.

The optimal planner (make_plan) assigns lanes and directions under a steady current. Under a tide the current
a piece meets depends on when it is driven; a first answer is to plan under the tidal current averaged over the
span of the survey from a start t0 (`TideAveraged`: the river's current plus the stream's mean over
[t0, t0 + T], carried up the reach), for starts t0 over the window, and to time every candidate with the
simulator in time (objectives/timed.py) at its best start near t0. The tide-blind plan (planned under the
river's current alone) is one candidate, so the result is never worse than it at its own best start.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import RiverCoverError
from ...model.currents import CurrentModel
from ...model.tide import FLOOD_UP, iso
from ...objectives.timed import Route, StartChoice, choose_start

AVERAGE_SAMPLES = 25  # times the stream is averaged over


@dataclass(frozen=True, eq=False)
class TideAveraged(CurrentModel):
    """A steady current: the tidal current (tide.TidalCurrent) averaged over [first, last] at every point."""

    tide: object
    first: float
    last: float
    samples: int = AVERAGE_SAMPLES

    def velocity(self, xy) -> np.ndarray:
        p = np.asarray(xy, float).reshape(-1, 2)
        if len(p) == 0:
            return np.empty((0, 2))
        lag, gain = self.tide.lag_and_gain(p)
        times = np.linspace(self.first, self.last, self.samples)
        mean = gain * self.tide.stream.speed_at(times[:, None] - lag[None]).mean(axis=0)
        return self.tide.river.velocity(p) + FLOOD_UP * self.tide.shape.velocity(p) * mean[:, None]

    def describe(self) -> dict:
        return {"model": "tide-averaged", "from": iso(self.first), "to": iso(self.last),
                "river": self.tide.river.describe()}


def averaged(tide, first: float, last: float) -> CurrentModel:
    """The current averaged over [first, last]: a field over time averages its own grids (tide_field.py)."""
    return tide.averaged(first, last) if hasattr(tide, "averaged") else TideAveraged(tide, first, last)


@dataclass(frozen=True)
class Candidate:
    planned_for: float | None  # the start whose survey span the current was averaged over; None: tide-blind
    plan: object
    choice: StartChoice


@dataclass(frozen=True)
class TidalPlan:
    plan: object
    choice: StartChoice
    blind: Candidate  # the tide-blind optimal plan at its own best start
    candidates: tuple[Candidate, ...]

    @property
    def ratio(self) -> float:
        """The survey time at the chosen start over the tide-blind plan's at its own best start."""
        return self.choice.best_time / self.blind.choice.best_time

    def facts(self) -> dict:
        return {"tide_aware_time_s": round(self.choice.best_time, 1), "start_time": iso(self.choice.best),
                "tide_blind_time_s": round(self.blind.choice.best_time, 1),
                "tide_blind_start_time": iso(self.blind.choice.best), "ratio_to_tide_blind": round(self.ratio, 4),
                "candidates": [{"planned_for": None if c.planned_for is None else iso(c.planned_for),
                                "best_start": iso(c.choice.best), "time_s": round(c.choice.best_time, 1)}
                               for c in self.candidates]}


def plan_tidal(channel, spacing, tide, vehicle, window: tuple[float, float], method: str = "optimal",
               every: float = 3600.0, around: float = 3600.0, **options) -> TidalPlan:
    """The best of the tide-blind plan and the plans made under the tide averaged over the survey from a start
    every `every` seconds in the window, each timed at its best start within `around` of the start it was
    planned for (in the window)."""
    from . import make_plan

    first, last = window
    blind_plan = make_plan(channel, method, spacing, current=tide.river, vehicle=vehicle, **options)
    blind = Candidate(None, blind_plan, choose_start(Route.of(blind_plan, tide, vehicle), first, last))
    span = blind.choice.best_time
    candidates = [blind]
    for t0 in np.arange(first, last + 1e-6, every):
        current = averaged(tide, float(t0), float(t0 + span))
        try:
            plan = make_plan(channel, method, spacing, current=current, vehicle=vehicle, **options)
        except RiverCoverError:  # the averaged ebb beats the vehicle somewhere across the whole river
            continue
        choice = choose_start(Route.of(plan, tide, vehicle), max(first, t0 - around), min(last, t0 + around))
        candidates.append(Candidate(float(t0), plan, choice))
    best = min(candidates, key=lambda c: c.choice.best_time)
    return TidalPlan(plan=best.plan, choice=best.choice, blind=blind, candidates=tuple(candidates))


def tidal_plan_of(channel, values, spacing, current, vehicle, options: dict, progress=None):
    """pipeline.plan_survey's --tide-plan: the tide-aware plan of the command line's values."""
    if values.method != "optimal":
        raise RiverCoverError(f"--tide-plan plans with --method optimal, not {values.method}; give --method optimal")
    if getattr(current, "window", None) is None:
        raise RiverCoverError("--tide-plan needs --tide (or --tide-constituents) and --start-window to choose the "
                              "start in")
    result = plan_tidal(channel, spacing, current, vehicle, current.window, start_lonlat=values.start,
                        clearance=values.clearance, max_deviation=values.max_deviation, **options)
    return with_facts(result)


def with_facts(result: TidalPlan):
    """The chosen plan with the tide-aware planner's facts in its search record (the summary's search.tide_plan:
    its time, the tide-blind plan's at its own best start, the ratio, the candidates)."""
    from dataclasses import replace

    details = result.plan.details
    if details is None or not hasattr(details, "search"):
        return result.plan
    return replace(result.plan, details=replace(details, search={**details.search, "tide_plan": result.facts()}))
