"""The simulator in time: every sub-segment of a plan timed under the current at the moment the boat is on it.

The route is cut into the steady simulator's sub-segments (at most `step` long, objectives/simulate.py); the
boat reaches sub-segment i at t_i = start + (turning of the legs up to its own) + sum of dt_j for j < i, and
dt_i is its length over the ground speed under the tidal current at its midpoint at t_i. That is a Volterra
system (t_i depends on the times before it), solved by fixed-point iteration on all sub-segments at once and
for many starts at once (numpy arrays of starts x sub-segments) until no time moves by more than TOLERANCE;
each pass is one vectorised look-up of the stream. Turning is placed at the start of each leg for the look-up
(a leg's turns are seconds against a tide of hours). Where the current beats the vehicle the leg is infeasible
where no stream would let it through; where the stream turns, the boat holds on (at the bank, at anchor)
until it can go on, to the next WAIT_STEP, and the wait is part of the leg's time. Unknown in a steady
current, waiting makes the tidal simulator report times where the steady one reports infinity.

With a zero stream the current at every sub-segment is the steady one exactly, and the legs' times are the
steady simulator's bit for bit.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import RiverCoverError
from .simulate import (STEP, LegResult, Ragged, Simulation, _ground_speed_and_along, driven_legs, leg_times,
                       route_turn_times, steps)

WAIT_STEP = 60.0  # s: a boat the current beats looks again this much later
MAX_WAIT_STEPS = int(25 * 3600 / WAIT_STEP)  # it waits at most a tidal day
TOLERANCE = 1e-3  # s: the fixed point is reached when no sub-segment's time moves more than this
MAX_PASSES = 200


class _Recorder:
    """A current that remembers the points it was asked about (the sub-segments' midpoints)."""

    def __init__(self, current):
        self.current, self.points = current, np.empty((0, 2))

    def velocity(self, xy):
        self.points = np.asarray(xy, float)
        return self.current.velocity(xy)


@dataclass(frozen=True, eq=False)
class Route:
    """A plan's route cut into sub-segments, with everything about them that does not change in time."""

    plan: object
    polylines: list
    gaps: float
    lines: Ragged
    sub: object  # simulate.Steps under the river's steady current
    length: np.ndarray  # per segment
    owner: np.ndarray
    turn_s: np.ndarray  # per leg
    ahead: np.ndarray  # (S,) turning done when the boat reaches each sub-segment
    tide: object  # tide.PreparedTide at the midpoints, or None
    speed: float
    waits: bool = True  # where the current beats the vehicle it holds on until the stream lets it through

    @classmethod
    def of(cls, plan, current, vehicle, step: float = STEP) -> "Route":
        polylines, gaps = driven_legs(plan)
        lines = Ragged.of(polylines)
        river = getattr(current, "river", current)
        recorder = _Recorder(river)
        sub, length, owner = steps(lines, recorder, vehicle.speed, step)
        turn_s = route_turn_times(polylines, vehicle)
        ahead = np.cumsum(turn_s)[sub.leg] if len(sub.leg) else np.zeros(0)
        tide = None
        if hasattr(current, "lag_and_gain") and len(recorder.points):
            from ..model.tide import FLOOD_UP, PreparedTide

            lag, gain = current.lag_and_gain(recorder.points)
            tide = PreparedTide(river=sub.current, shape=FLOOD_UP * current.shape.velocity(recorder.points), lag=lag,
                                gain=gain, stream=current.stream)
        return cls(plan=plan, polylines=polylines, gaps=gaps, lines=lines, sub=sub, length=length, owner=owner,
                   turn_s=turn_s, ahead=ahead, tide=tide, speed=vehicle.speed)

    # ------------------------------------------------------------ marching

    def _dt(self, t: np.ndarray):
        """Seconds on each sub-segment reached at times t (K, S); where possible; the current there."""
        sub = self.sub
        c = self.tide.river[None] + self.tide.shape[None] * self.tide.tide_speed(t)[..., None]
        k, s = t.shape
        g, ok, along = _ground_speed_and_along(c.reshape(-1, 2), np.tile(sub.tangent, (k, 1)), self.speed)
        g, ok, along = g.reshape(k, s), ok.reshape(k, s), along.reshape(k, s)
        dt = np.where(ok, sub.length / np.where(ok, g, 1.0), np.inf)
        if self.waits and not ok.all():
            dt = np.where(ok, dt, self._waits(t, ok))
            ok = np.isfinite(dt)
        return dt, ok, c, along

    def _waits(self, t: np.ndarray, ok: np.ndarray) -> np.ndarray:
        """Where the current beats the vehicle, it holds on until the stream lets it through (WAIT_STEP steps,
        for at most one tidal day); the wait then replaces the inf of dt by wait + the crossing's own time."""
        kk, ii = np.nonzero(~ok)
        tide, sub = self.tide, self.sub
        later = t[kk, ii][:, None] + WAIT_STEP * np.arange(1, MAX_WAIT_STEPS + 1)[None]
        speed = tide.gain[ii][:, None] * tide.stream.speed_at(later - tide.lag[ii][:, None])
        c = tide.river[ii][:, None] + tide.shape[ii][:, None] * speed[..., None]
        n = len(ii)
        g, fine, _ = _ground_speed_and_along(c.reshape(-1, 2), np.repeat(sub.tangent[ii], MAX_WAIT_STEPS, axis=0),
                                             self.speed)
        g, fine = g.reshape(n, MAX_WAIT_STEPS), fine.reshape(n, MAX_WAIT_STEPS)
        first = np.argmax(fine, axis=1)
        cleared = fine[np.arange(n), first]
        out = np.zeros(t.shape)
        out[kk, ii] = np.where(cleared, WAIT_STEP * (first + 1) + sub.length[ii] / g[np.arange(n), first], np.inf)
        return out

    def arrival(self, starts) -> np.ndarray:
        """(K, S) the time the boat reaches each sub-segment, for each start (seconds since the epoch)."""
        starts = np.atleast_1d(np.asarray(starts, float))
        base = starts[:, None] + self.ahead[None]
        if self.tide is None or len(self.sub.length) == 0:
            dt = np.where(self.sub.ok, self.sub.dt, self.sub.length / self.speed)
            return base + exclusive_cumsum(dt)[None]
        t = base + exclusive_cumsum(self.sub.length / self.speed)[None]
        for _ in range(MAX_PASSES):
            dt, ok, _, _ = self._dt(t)
            dt = np.where(ok, dt, self.sub.length / self.speed)
            new = base + exclusive_cumsum(dt, axis=1)
            moved = float(np.max(np.abs(new - t)))
            t = new
            if moved <= TOLERANCE:
                break
        return t

    def totals(self, starts) -> np.ndarray:
        """Survey time (s, inf where a leg cannot be driven) for each start: the quick face of simulate()."""
        starts = np.atleast_1d(np.asarray(starts, float))
        if self.tide is None:
            return np.full(len(starts), self.simulation(float(starts[0])).total_time)
        dt, _, _, _ = self._dt(self.arrival(starts))
        return dt.sum(axis=1) + float(self.turn_s.sum())

    def simulation(self, start: float) -> Simulation:
        """simulate() of the plan leaving at `start`."""
        sub, k = self.sub, self.lines.count
        if self.tide is None:
            dt, ok, c, along_track = sub.dt, sub.ok, sub.current, sub.along
        else:
            dt, ok, c, along_track = (a[0] for a in self._dt(self.arrival([start])))
        time, blocked = leg_times(sub.leg, sub.length, dt, ok, k)
        worst = np.zeros(k)
        if (~ok).any():
            np.maximum.at(worst, sub.leg[~ok], np.hypot(*c[~ok].T))
        total = np.bincount(self.owner, weights=self.length, minlength=k)
        pushed = np.bincount(sub.leg, weights=along_track * sub.length, minlength=k)
        along = np.divide(pushed, total, out=np.zeros(k), where=total > 0)
        legs = tuple(
            LegResult(seq=i, kind=leg.kind, pass_id=leg.pass_id, direction=leg.direction,
                      length_m=float(total[i]), travel_s=float(time[i]), turn_s=float(self.turn_s[i]),
                      blocked_m=float(blocked[i]), worst_current=float(worst[i]), along_current=float(along[i]))
            for i, leg in enumerate(self.plan.legs))
        return Simulation(legs=legs, gaps_m=self.gaps)


def exclusive_cumsum(x: np.ndarray, axis: int = -1) -> np.ndarray:
    """out[i] = sum of x[:i] along the axis."""
    c = np.cumsum(x, axis=axis)
    return c - x


@dataclass(frozen=True)
class TimedSimulation:
    simulation: Simulation
    start: float

    @property
    def total_time(self) -> float:
        return self.simulation.total_time

    @property
    def end(self) -> float:
        return self.start + self.total_time


def timed_simulate(plan, current, vehicle, start: float = 0.0, step: float = STEP) -> TimedSimulation:
    """The plan timed leg by leg under `current` (a tide.TidalCurrent, or a steady model) leaving at `start`.

    With a tidal current the series must cover the survey: RiverCoverError says how long the survey needs."""
    route = Route.of(plan, current, vehicle, step)
    if hasattr(current, "check_start"):
        current.check_start(start)
    sim = route.simulation(start)
    if hasattr(current, "check_covers"):
        end = start + (sim.total_time if np.isfinite(sim.total_time) else float(route.totals([start])[0]))
        if not np.isfinite(end):
            end = start + float(route.arrival([start])[0, -1] - start) if len(route.sub.length) else start
        current.check_covers(start, end)
    return TimedSimulation(simulation=sim, start=start)


# ---------------------------------------------------------------- choosing the start


@dataclass(frozen=True)
class StartChoice:
    """The best start of a plan in a window, from the times on a grid of starts refined round the best."""

    best: float
    best_time: float
    worst: float
    worst_time: float
    starts: np.ndarray  # the coarse grid
    times: np.ndarray  # the survey time at each (inf where infeasible)

    @property
    def saving_s(self) -> float:
        return self.worst_time - self.best_time

    def facts(self) -> dict:
        from ..model.tide import iso

        feasible = np.isfinite(self.times)
        return {"best_start": iso(self.best), "best_time_s": round(self.best_time, 1),
                "worst_start": iso(self.worst),
                "worst_time_s": round(self.worst_time, 1) if np.isfinite(self.worst_time) else None,
                "saving_s": round(self.saving_s, 1) if np.isfinite(self.saving_s) else None,
                "starts_tried": int(len(self.starts)), "starts_infeasible": int((~feasible).sum())}


COARSE_S = 600.0  # 10 min between starts on the first grid
REFINE_S = 30.0


def choose_start(route: Route, first: float, last: float, coarse: float = COARSE_S, fine: float = REFINE_S) -> StartChoice:
    """The best start in [first, last]: every `coarse` seconds, then every `fine` round the best."""
    n = max(1, int(np.floor((last - first) / coarse + 1e-9)) + 1)
    starts = first + coarse * np.arange(n)
    if starts[-1] < last - 1e-6:
        starts = np.r_[starts, last]
    times = batched_totals(route, starts)
    if not np.isfinite(times).any():
        raise RiverCoverError("the current beats the vehicle somewhere on the plan at every start in --start-window; "
                              "give a faster --vehicle-speed or another window")
    i = int(np.argmin(times))
    lo, hi = max(first, starts[i] - coarse), min(last, starts[i] + coarse)
    fine_starts = np.arange(lo, hi + 1e-6, fine)
    fine_times = batched_totals(route, fine_starts)
    j = int(np.argmin(fine_times))
    best, best_time = (fine_starts[j], fine_times[j]) if fine_times[j] < times[i] else (starts[i], times[i])
    w = int(np.argmax(times))
    return StartChoice(best=float(best), best_time=float(best_time), worst=float(starts[w]),
                       worst_time=float(times[w]), starts=starts, times=times)


def batched_totals(route: Route, starts: np.ndarray, batch: int = 16) -> np.ndarray:
    """route.totals in batches of starts (the arrays are starts x sub-segments)."""
    return np.concatenate([route.totals(starts[i:i + batch]) for i in range(0, len(starts), batch)]) \
        if len(starts) else np.zeros(0)


def timed_run(plan, current, vehicle, step: float = STEP) -> tuple[Simulation, dict]:
    """The plan under a tidal current from its start (current.start), or from the best start in current.window;
    and the summary's facts: start_time, end_time, time_s and the start choice. RiverCoverError where the
    series does not cover the survey (with how long it needs)."""
    from ..model.tide import hours, iso

    route = Route.of(plan, current, vehicle, step)
    facts = {}
    if current.window is not None:
        choice = choose_start(route, *current.window)
        ends = choice.starts + np.where(np.isfinite(choice.times), choice.times, 0.0)
        late = int(np.argmax(ends))
        current.check_covers(float(choice.starts[late]), float(ends[late]))
        start = choice.best
        facts["start_choice"] = choice.facts()
    else:
        start = current.start
    sim = route.simulation(start)
    total = sim.total_time
    if np.isfinite(total):
        current.check_covers(start, start + total)
    facts = {"start_time": iso(start), "end_time": iso(start + total) if np.isfinite(total) else None,
             "time_s": round(total, 1) if np.isfinite(total) else None, **facts}
    if "start_choice" in facts:
        c = facts["start_choice"]
        facts["start_saving_s"] = c["saving_s"]
        if c["saving_s"] is not None:
            facts["start_saving"] = f"{hours(c['saving_s'])}: starting {iso(start)} rather than {c['worst_start']}"
    return sim, facts
