"""The simulator in time: every sub-segment of a plan timed under the current at the moment the boat is on it.

The route is cut into the steady simulator's sub-segments (at most `step` long, objectives/simulate.py) and
the boat marches along them in order: on sub-segment i, reached at t_i, it takes dt_i = length / ground speed
under the tidal current at the sub-segment's midpoint at t_i + dt_i / 2 (a predictor-corrector step: a
midpoint rule in time as in space). The march is sequential over the sub-segments and vectorised over many
starts at once (the start choice). A leg's turning is placed at its start (seconds against a tide of hours).
Where the current beats the vehicle, or leaves it less than SLOW x its speed over the ground, the boat holds
on (at the bank, at anchor) until the stream lets it make that, in WAIT_STEP steps, and the wait is part of
the leg's time; where no stream within a tidal day would, it crawls on if it can, and where it cannot move
at all the leg is infeasible (its time infinite, as in the steady simulator).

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
SLOW = 0.25  # a boat making less than this share of its speed over the ground waits for the stream to turn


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
    floor: object = None  # tide_level.PreparedFloor: survey lines a level can leave too shallow, or None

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
        if hasattr(current, "at_points") and len(recorder.points):  # a current field over time (model/tide_field.py)
            tide = current.at_points(recorder.points, sub.tangent)
        elif hasattr(current, "lag_and_gain") and len(recorder.points):
            from ..model.tide import FLOOD_UP, PreparedTide

            lag, gain = current.lag_and_gain(recorder.points)
            tide = PreparedTide(river=sub.current, shape=FLOOD_UP * current.shape.velocity(recorder.points), lag=lag,
                                gain=gain, stream=current.stream)
        return cls(plan=plan, polylines=polylines, gaps=gaps, lines=lines, sub=sub, length=length, owner=owner,
                   turn_s=turn_s, ahead=ahead, tide=tide, speed=vehicle.speed,
                   floor=floor_of(plan, current, recorder.points, sub.leg) if tide is not None else None)

    # ------------------------------------------------------------ marching

    def _ground(self, i: int, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Ground speed on sub-segment i at times t (K,), and where the current lets the boat on."""
        along, cross = self._along_across(i, t)
        room = self.speed * self.speed - cross * cross
        g = along + np.sqrt(np.maximum(room, 0.0))
        return g, (room >= 0.0) & (g > 0.0)

    def _along_across(self, i: int, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The current along and across sub-segment i at times t: a field over time interpolates its own (S, K)
        tables (tide_field.FieldAtPoints); a tide is the river's plus the tide's per m/s times the stream."""
        if hasattr(self.tide, "along_across"):
            return self.tide.along_across(i, t)
        u = self.tide.gain[i] * self.tide.stream.speed_at(t - self.tide.lag[i])
        ra, rc, sa, sc = self._components[:, i]
        return ra + sa * u, rc + sc * u

    @property
    def _components(self) -> np.ndarray:
        """(4, S): the river's and the tide's (per m/s of stream) components along and across each sub-segment."""
        cached = self.__dict__.get("_parts")
        if cached is None:
            t = self.sub.tangent

            def parts(v):
                return np.einsum("ij,ij->i", v, t), v[:, 0] * t[:, 1] - v[:, 1] * t[:, 0]

            cached = np.vstack([*parts(self.tide.river), *parts(self.tide.shape)])
            object.__setattr__(self, "_parts", cached)
        return cached

    def _wait(self, i: int, t: np.ndarray) -> np.ndarray:
        """Seconds until the boat makes SLOW x its speed over the ground on sub-segment i (WAIT_STEP steps, within
        a tidal day; else 0 if it can crawl on, inf if it cannot move at all)."""
        later = t[:, None] + WAIT_STEP * np.arange(1, MAX_WAIT_STEPS + 1)[None]
        g, fine = self._ground(i, later.ravel())
        fine = (fine & (g >= SLOW * self.speed)).reshape(later.shape)
        first = np.argmax(fine, axis=1)
        never = np.where(self._ground(i, t)[1], 0.0, np.inf)
        return np.where(fine[np.arange(len(t)), first], WAIT_STEP * (first + 1.0), never)

    def march(self, starts) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For each start (K,): the time the boat is half way along each sub-segment, the seconds on it (the
        wait included) and the wait, (K, S) each. Sequential over the sub-segments, vectorised over the starts;
        the stream is taken at the middle of each sub-segment in time (a predictor-corrector step)."""
        t = np.atleast_1d(np.asarray(starts, float)).copy()
        n = len(self.sub.length)
        mid, dts, waits = np.empty((len(t), n)), np.empty((len(t), n)), np.zeros((len(t), n))
        turn_in = np.diff(np.r_[0.0, self.ahead])
        for i, piece in enumerate(self.sub.length):
            t = t + turn_in[i]
            g0, ok = self._ground(i, t)
            ok &= g0 >= SLOW * self.speed
            if not ok.all():
                wait = self._wait(i, t[~ok])
                waits[~ok, i] = wait
                t[~ok] = t[~ok] + wait
                g0[~ok] = self._ground(i, t[~ok])[0]
            g0 = np.where(g0 > 0, g0, self.speed)
            g, ok = self._ground(i, t + 0.5 * piece / g0)
            dt = piece / np.where(ok, g, g0)
            mid[:, i], dts[:, i] = t + 0.5 * dt, dt + waits[:, i]
            t = t + dt
        return mid, dts, waits

    def totals(self, starts) -> np.ndarray:
        """Survey time (s, inf where a leg cannot be driven) for each start: the quick face of simulation()."""
        return self.timed(starts)[0]

    def timed(self, starts) -> tuple[np.ndarray, np.ndarray]:
        """(survey time, inf where a leg cannot be driven or a survey line is too shallow then; and where a survey
        line is driven over water shallower than --min-depth) for each start."""
        starts = np.atleast_1d(np.asarray(starts, float))
        if self.tide is None:
            return np.full(len(starts), self.simulation(float(starts[0])).total_time), np.zeros(len(starts), bool)
        mid, dts, _ = self.march(starts)
        total = dts.sum(axis=1) + float(self.turn_s.sum())
        if self.floor is None:
            return total, np.zeros(len(starts), bool)
        shallow = self.floor.too_shallow(mid)
        return np.where(shallow, np.inf, total), shallow

    def shallows_report(self, start: float) -> dict | None:
        """When the survey lines a level can leave too shallow are driven from `start`, and the water then."""
        if self.floor is None:
            return None
        return self.floor.report(self.march([start])[0], self.sub.leg, self.plan)

    def simulation(self, start: float) -> Simulation:
        """simulate() of the plan leaving at `start`."""
        sub, k = self.sub, self.lines.count
        if self.tide is None:
            dt, ok, c, along_track = sub.dt, sub.ok, sub.current, sub.along
        else:
            mid, marched, waits = (a[0] for a in self.march([start]))
            c = self.tide.velocity(mid)
            g, fine, along_track = _ground_speed_and_along(c, sub.tangent, self.speed)
            dt = np.where(fine, sub.length / np.where(fine, g, 1.0), np.inf)
            dt = np.where((waits == 0) & fine, dt, marched)  # the steady numbers exactly where nothing waited
            ok = np.isfinite(dt)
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
    too_shallow: np.ndarray | None = None  # where a survey line is then over water shallower than --min-depth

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
                "starts_tried": int(len(self.starts)), "starts_infeasible": int((~feasible).sum()),
                **({} if self.too_shallow is None or not self.too_shallow.any() else
                   {"starts_too_shallow": int(self.too_shallow.sum())})}


COARSE_S = 600.0  # 10 min between starts on the first grid
REFINE_S = 30.0
LATE_S = 300.0  # a chosen start stays good when the boat leaves up to 5 min late:
FRAGILE_S = 600.0  # the survey then takes at most 10 min more


def choose_start(route: Route, first: float, last: float, coarse: float = COARSE_S, fine: float = REFINE_S,
                 late: float = LATE_S) -> StartChoice:
    """The best start in [first, last]: every `coarse` seconds, then every `fine` round the best. A start is
    scored by the longest survey of the starts up to `late` after it: a wait for the stream is a threshold,
    and a start just early enough to slip through before the ebb blocks a lane is one a few minutes' delay
    (or another model of the stream) turns into a wait of hours."""
    n = max(1, int(np.floor((last - first) / coarse + 1e-9)) + 1)
    starts = first + coarse * np.arange(n)
    if starts[-1] < last - 1e-6:
        starts = np.r_[starts, last]
    times, shallow = batched_timed(route, starts)
    if not np.isfinite(times).any():
        if shallow.all():
            raise RiverCoverError("every start in --start-window drives a survey line over water shallower than "
                                  "--min-depth (the tidal shallows at a low level); give a longer window or a lower "
                                  "--min-depth")
        raise RiverCoverError("the current beats the vehicle somewhere on the plan at every start in --start-window; "
                              "give a faster --vehicle-speed or another window")
    robust = fragile(times, np.maximum(times, np.r_[times[1:], times[-1]]))  # and when starting a coarse step late
    i = int(np.argmin(robust))
    lo, hi = max(first, starts[i] - coarse), min(last, starts[i] + coarse)
    fine_starts = np.arange(lo, hi + late + 1e-6, fine)
    fine_times = batched_totals(route, fine_starts)
    ahead = int(round(late / fine))
    fine_robust = fragile(fine_times, np.array([fine_times[j:j + ahead + 1].max() for j in range(len(fine_starts))]))
    fine_robust[fine_starts > hi + 1e-6] = np.inf
    j = int(np.argmin(fine_robust))
    best, best_time = (fine_starts[j], fine_times[j]) if fine_robust[j] <= robust[i] else (starts[i], times[i])
    w = int(np.argmax(np.where(shallow, -np.inf, times))) if not shallow.all() else 0  # of the starts not refused
    return StartChoice(best=float(best), best_time=float(best_time), worst=float(starts[w]),
                       worst_time=float(times[w]), starts=starts, times=times, too_shallow=shallow)


def fragile(times: np.ndarray, later: np.ndarray) -> np.ndarray:
    """The survey time of a start, or the longest of those up to LATE_S after it where that is FRAGILE_S more."""
    with np.errstate(invalid="ignore"):  # inf - inf: an infeasible start stays infeasible
        return np.where(later - times > FRAGILE_S, later, times)


def batched_totals(route: Route, starts: np.ndarray, batch: int = 16) -> np.ndarray:
    """route.totals in batches of starts (the arrays are starts x sub-segments)."""
    return np.concatenate([route.totals(starts[i:i + batch]) for i in range(0, len(starts), batch)]) \
        if len(starts) else np.zeros(0)


def batched_timed(route: Route, starts: np.ndarray, batch: int = 16) -> tuple[np.ndarray, np.ndarray]:
    """route.timed in batches of starts."""
    parts = [route.timed(starts[i:i + batch]) for i in range(0, len(starts), batch)]
    return (np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])) if parts else \
        (np.zeros(0), np.zeros(0, bool))


def floor_of(plan, current, points: np.ndarray, leg: np.ndarray):
    """The tide_level.PreparedFloor of a current whose level moves the depths (tide_level.LevelledTide) at the
    sub-segments of the plan's survey lines, or None."""
    floor = getattr(current, "floor", None)
    if floor is None or not len(points):
        return None
    return floor.prepared(current, points, floor.checked_legs(plan)[leg])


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
    shallows = route.shallows_report(start)
    if shallows is not None:
        facts["tidal_shallows_driven"] = shallows
        facts["warnings"] = [f"survey leg {leg['seq']} (pass {leg['pass_id']}) is driven at {leg['at']} over "
                             f"{leg['water_m']:.2f} m of water, under --min-depth: start when the level allows "
                             f"(--start-window chooses such a start)" for leg in shallows["too_shallow_legs"]]
    if "start_choice" in facts:
        c = facts["start_choice"]
        facts["start_saving_s"] = c["saving_s"]
        if c["saving_s"] is not None:
            facts["start_saving"] = f"{hours(c['saving_s'])}: starting {iso(start)} rather than {c['worst_start']}"
    return sim, facts
