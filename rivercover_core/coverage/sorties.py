"""Sorties: a tour cut into trips the battery allows, each from a landing point and back to one.

The tour keeps its passes, their order and directions. It may be cut at the end of any survey
piece: every survey leg is divided into pieces of at most `piece_length` metres, so a long pass can
end one sortie and begin the next. A sortie over pieces a..b drives from the landing point it is
quickest to reach a from (the Router's transit on the water), the tour from a to b (the transits
between them included), and to the landing point quickest to reach from b. Its time is bounded
above by the simulator's travel and turn times of those parts plus the two turns at the joints
taken as U-turns, so every sortie of a feasible split is within the endurance in the simulator.
A dynamic program over the cut positions finds the split of least total time. The same program
with the endurance relaxed to "at least the fewest sorties" gives a lower bound on the total of any
split at these cuts.

Each sortie is a trip of its own, so they are flown in the order that chains them: each starts at the
landing point where the last one ended, beginning at the launch, wherever the landings allow; where
they do not, the boat is carried by land between two landing points, and the split names each carry
(chain_order: the sorties as the edges of a multigraph over the landing points, made Eulerian by
joining its unbalanced points to one extra point; the circuit from the launch, cut at that point).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..errors import RiverCoverError
from ..model.channel import snap_to_water
from ..options import LANDING_TOLERANCE
from ..objectives.simulate import Ragged, simulate, travel, turn_times
from .plan import SURVEY, TRANSIT, Leg, Origin, Plan

PIECE_LENGTH = 1000.0  # m, longest survey piece between two possible cuts
PIECES_PER_ENDURANCE = 10  # a piece takes at most about a tenth of the endurance to survey
MAX_PIECES = 1000  # pieces are made longer than that would need on very long tours
LANDINGS_PER_POINT = 3  # the nearest landing points (straight line) tried from each cut
SORTIE_PENALTY_S = 1.0  # s, breaks ties between splits of equal time towards fewer sorties


@dataclass(frozen=True)
class SortieSettings:
    """What the battery and the shore allow. endurance_s: the longest sortie in the simulator;
    landings: where a sortie may start and end (metres), the launch point always among them."""

    endurance_s: float
    landings: tuple[tuple[float, float], ...]
    piece_length: float = PIECE_LENGTH


@dataclass(frozen=True)
class Sortie:
    plan: Plan
    time_s: float  # simulated
    start_landing: int  # index into SortieSettings.landings
    end_landing: int

    @property
    def pass_ids(self) -> list[int]:
        return sorted({leg.pass_id for leg in self.plan.passes if leg.pass_id is not None})


@dataclass(frozen=True)
class Carry:
    """The boat carried by land from one landing point to another before sortie `before` (from 1)."""

    before: int
    from_landing: int  # index into SortieSettings.landings
    to_landing: int


@dataclass(frozen=True)
class SortieSplit:
    sorties: tuple[Sortie, ...]  # in the order they are flown
    unsplit_time_s: float  # the whole tour in the simulator
    lower_bound_s: float  # no split at these cuts can take less in total
    settings: SortieSettings
    carries: tuple[Carry, ...] = ()

    @property
    def total_time_s(self) -> float:
        return float(sum(s.time_s for s in self.sorties))

    def entries(self, files, fences=None) -> list[dict]:
        """Per sortie: time, length, passes, its landing points (WGS84), the files it was written to
        (and the fences of its mission parts, when given)."""
        lonlat = self.sorties[0].plan.to_lonlat(np.asarray(self.settings.landings, float)) if self.sorties else []
        return [{"time_s": round(s.time_s, 1), "length_m": round(s.plan.length, 1), "passes": s.pass_ids,
                 "start": np.round(lonlat[s.start_landing], 7).tolist(),
                 "end": np.round(lonlat[s.end_landing], 7).tolist(), "files": list(f),
                 **({"fences": fences[k]} if fences is not None and fences[k] else {})}
                for k, (s, f) in enumerate(zip(self.sorties, files))]

    def carry_entries(self, channel=None) -> list[dict]:
        """Per carry: before which sortie, from and to which landing point (WGS84), how far apart
        (straight, and along the centreline when the channel is given)."""
        if not self.sorties:
            return []
        xy = np.asarray(self.settings.landings, float)
        lonlat = self.sorties[0].plan.to_lonlat(xy)
        out = []
        for c in self.carries:
            entry = {"before_sortie": c.before, "from": np.round(lonlat[c.from_landing], 7).tolist(),
                     "to": np.round(lonlat[c.to_landing], 7).tolist(),
                     "straight_m": round(float(np.hypot(*(xy[c.to_landing] - xy[c.from_landing]))), 1)}
            if channel is not None:
                s = channel.to_sn(xy[[c.from_landing, c.to_landing]])[0]
                entry["along_river_m"] = round(float(abs(s[1] - s[0])), 1)
            out.append(entry)
        return out

    def summary(self) -> dict:
        return {"endurance_s": round(self.settings.endurance_s, 1), "landings": len(self.settings.landings),
                "carries": len(self.carries),
                "count": len(self.sorties), "unsplit_time_s": round(self.unsplit_time_s, 1),
                "total_time_s": round(self.total_time_s, 1),
                "added_time_s": round(self.total_time_s - self.unsplit_time_s, 1),
                "lower_bound_s": round(self.lower_bound_s, 1),
                "above_lower_bound_s": round(self.total_time_s - self.lower_bound_s, 1)}


def landing_points(channel, launch, landings_lonlat=()) -> tuple[tuple[float, float], ...]:
    """The launch point and the given landing points (WGS84), each moved onto the water when within
    LANDING_TOLERANCE of it; a landing point farther on land is an error."""
    points = [tuple(map(float, launch))]
    for lonlat in ([] if landings_lonlat is None else landings_lonlat):
        xy = channel.river.from_lonlat(np.asarray(lonlat, float))
        snapped = snap_to_water(channel.river.water, xy, LANDING_TOLERANCE,
                                f"landing point {lonlat[0]:.6f},{lonlat[1]:.6f}",
                                fix="give --landing on the river (a ramp or a bank within 50 m)", step=1.0)
        points.append(tuple(map(float, snapped)))
    return tuple(points)


def split_plan(plan: Plan, channel, current, vehicle, endurance_s: float, landings) -> SortieSplit:
    """split_into_sorties with the planner's own Router (the plan's clearance and thinning)."""
    from .passes import PassGeometry
    from .route import Router

    router = Router(PassGeometry(channel, plan.design.clearance, plan.design.max_deviation))
    return split_into_sorties(plan, router, current, vehicle, SortieSettings(float(endurance_s), tuple(landings)))


def split_into_sorties(plan: Plan, router, current, vehicle, settings: SortieSettings) -> SortieSplit:
    """The plan cut into sorties of at most settings.endurance_s each, with the least total time."""
    if not np.isfinite(settings.endurance_s) or settings.endurance_s <= 0:
        raise RiverCoverError(f"--endurance must be a positive time in minutes, not {settings.endurance_s / 60:g}")
    piece_length = float(np.clip(vehicle.speed * settings.endurance_s / PIECES_PER_ENDURANCE,
                                 plan.survey_length / MAX_PIECES, settings.piece_length))
    pieces = cut_into_pieces(plan.legs, piece_length)
    costs = SortieCosts.of(plan, pieces, router, current, vehicle, settings.landings)
    _check_reachable(costs, settings, router.channel)
    groups = best_split(costs.matrix(bounded=True), settings.endurance_s)
    trips = [(int(costs.leave_from[i]), int(costs.back_to[j])) for i, j in groups]
    order, carries = chain_order(trips, len(settings.landings))
    sorties = tuple(costs.sortie(plan, pieces, *groups[g], current, vehicle, k + 1) for k, g in enumerate(order))
    unsplit = simulate(plan, current, vehicle).total_time
    return SortieSplit(sorties=sorties, unsplit_time_s=unsplit,
                       lower_bound_s=lower_bound(costs.matrix(bounded=False), settings.endurance_s),
                       settings=settings, carries=tuple(carries))


# ---------------------------------------------------------------- the order they are flown in


def chain_order(trips: list[tuple[int, int]], landings: int, launch: int = 0) -> tuple[list[int], list[Carry]]:
    """The order to fly trips (start landing, end landing) in from the launch with the fewest carries by
    land (each carry joins two landing points; see the module's docstring), and the carries. Among the
    trips between the same landing points the tour's order is kept."""
    if not trips:
        return [], []
    extra = landings  # the point every carry goes through
    out_edges: dict[int, list[tuple[int, int]]] = {v: [] for v in range(landings + 1)}
    balance = np.zeros(landings + 1, int)
    for k, (a, b) in enumerate(trips):
        out_edges[a].append((b, k))
        balance[a] += 1
        balance[b] -= 1
    out_edges[extra].append((launch, -1))  # the boat starts at the launch
    balance[launch] -= 1
    for v in range(landings):  # carries in from, and out to, the unbalanced points
        out_edges[extra] += [(v, -1)] * max(int(balance[v]), 0)
        out_edges[v] += [(extra, -1)] * max(int(-balance[v]), 0)
    reached = _reached(out_edges, extra)
    for v in range(landings):  # a balanced group of trips the carries do not reach: one carry there and back
        if out_edges[v] and v not in reached:
            out_edges[extra].append((v, -1))
            out_edges[v].append((extra, -1))
            reached |= _reached(out_edges, extra)
    for v in out_edges:  # Hierholzer pops from the end: keep the tour's order among parallel trips
        out_edges[v].reverse()
    circuit = _euler_circuit(out_edges, extra)  # [(from, to, trip or -1)], from the extra point back to it
    first = next(i for i, (a, b, k) in enumerate(circuit) if a == extra and b == launch and k == -1)
    circuit = circuit[first:] + circuit[:first]
    order, carries, came_from = [], [], launch
    for a, b, k in circuit:
        if k < 0:
            if a == extra and b != came_from and order is not None:
                carries.append(Carry(before=len(order) + 1, from_landing=came_from, to_landing=b))
            came_from = a if b == extra else b
            continue
        order.append(k)
        came_from = b
    return order, carries


def _reached(out_edges, start) -> set:
    seen, stack = {start}, [start]
    while stack:
        for b, _ in out_edges[stack.pop()]:
            if b not in seen:
                seen.add(b)
                stack.append(b)
    return seen


def _euler_circuit(out_edges, start) -> list[tuple[int, int, int]]:
    """Hierholzer's algorithm on a balanced, connected multigraph: every edge once, from start back to it."""
    edges = {v: list(e) for v, e in out_edges.items()}
    stack, path = [(start, None)], []
    while stack:
        v, via = stack[-1]
        if edges[v]:
            b, k = edges[v].pop()
            stack.append((b, (v, b, k)))
        else:
            stack.pop()
            if via is not None:
                path.append(via)
    return path[::-1]


# ---------------------------------------------------------------- pieces


def cut_into_pieces(legs, piece_length: float) -> list[Leg]:
    """Every survey leg divided into equal pieces of at most piece_length (same labels); transits as they are."""
    out = []
    for leg in legs:
        coords = np.asarray(leg.coords, float)
        count = int(np.ceil(leg.length / piece_length)) if leg.kind == SURVEY else 1
        if count <= 1:
            out.append(leg)
            continue
        along = np.r_[0.0, np.cumsum(np.hypot(*np.diff(coords, axis=0).T))]
        cuts = np.linspace(0.0, along[-1], count + 1)
        for d0, d1 in zip(cuts[:-1], cuts[1:]):
            inner = (along > d0) & (along < d1)
            ends = np.column_stack([np.interp([d0, d1], along, coords[:, 0]), np.interp([d0, d1], along, coords[:, 1])])
            out.append(replace(leg, coords=np.vstack([ends[0], coords[inner], ends[1]])))
    return out


def merged_legs(pieces: list[Leg]) -> list[Leg]:
    """Consecutive pieces of one survey leg joined back into one leg."""
    out = []
    for leg in pieces:
        last = out[-1] if out else None
        same = (last is not None and leg.kind == SURVEY and last.kind == SURVEY and leg.pass_id == last.pass_id
                and leg.pass_id is not None and np.allclose(np.asarray(last.coords)[-1], np.asarray(leg.coords)[0]))
        if same:
            out[-1] = replace(last, coords=np.vstack([last.coords, np.asarray(leg.coords)[1:]]))
        else:
            out.append(leg)
    return out


# ---------------------------------------------------------------- costs


@dataclass(frozen=True)
class SortieCosts:
    """Times of the parts a sortie is made of, over the survey pieces (indices into the pieces list)."""

    survey: np.ndarray  # (m,) index in pieces of each survey piece
    travel_prefix: np.ndarray  # (len(pieces) + 1,) cumulative travel time of the pieces
    turn_prefix: np.ndarray  # (len(pieces) + 1,) cumulative turn time at each piece's vertices and start joint
    leave: np.ndarray  # (m,) quickest time from a landing to the start of survey piece i
    leave_from: np.ndarray  # (m,) that landing
    leave_path: list  # (m,) its transit polyline
    back: np.ndarray  # (m,) quickest time from the end of survey piece i to a landing
    back_to: np.ndarray
    back_path: list
    joint_bound: float  # a U-turn: the most a joint between parts can add
    landings: tuple
    piece_length: np.ndarray  # (m,) metres of each survey piece

    @classmethod
    def of(cls, plan, pieces, router, current, vehicle, landings) -> "SortieCosts":
        survey = np.array([k for k, leg in enumerate(pieces) if leg.kind == SURVEY], np.int64)
        if len(survey) == 0:
            raise RiverCoverError("the plan has no survey passes to split into sorties; plan a reach first")
        sim = simulate(replace(plan, legs=tuple(pieces)), current, vehicle)
        starts = np.array([np.asarray(pieces[k].coords, float)[0] for k in survey])
        ends = np.array([np.asarray(pieces[k].coords, float)[-1] for k in survey])
        leave, leave_from, leave_path = quickest_transits(starts, landings, router, current, vehicle, outbound=True)
        back, back_to, back_path = quickest_transits(ends, landings, router, current, vehicle, outbound=False)
        return cls(survey=survey,
                   travel_prefix=np.r_[0.0, np.cumsum([r.travel_s for r in sim.legs])],
                   turn_prefix=np.r_[0.0, np.cumsum([r.turn_s for r in sim.legs])],
                   leave=leave, leave_from=leave_from, leave_path=leave_path,
                   back=back, back_to=back_to, back_path=back_path,
                   joint_bound=float(vehicle.turn_time(np.pi)), landings=tuple(landings),
                   piece_length=np.array([pieces[k].length for k in survey]))

    def body(self) -> np.ndarray:
        """(m, m): time of the tour from the start of survey piece i to the end of piece j (j >= i),
        without the turn at i's start joint; inf below the diagonal."""
        a, b = self.survey[:, None], self.survey[None, :]
        t = (self.travel_prefix[b + 1] - self.travel_prefix[a]) + (self.turn_prefix[b + 1] - self.turn_prefix[a + 1])
        return np.where(b >= a, t, np.inf)

    def matrix(self, bounded: bool) -> np.ndarray:
        """(m, m): time of a sortie over survey pieces i..j; with the joints' turns bounded above
        (bounded) or left out (a lower bound)."""
        joints = 2.0 * self.joint_bound if bounded else 0.0
        return self.leave[:, None] + self.body() + self.back[None, :] + joints

    def sortie(self, plan, pieces, i, j, current, vehicle, number: int) -> Sortie:
        a, b = self.survey[i], self.survey[j]
        start, end = int(self.leave_from[i]), int(self.back_to[j])
        legs = [Leg(kind=TRANSIT, coords=self.leave_path[i]), *merged_legs(pieces[a:b + 1]),
                Leg(kind=TRANSIT, coords=self.back_path[j])]
        legs = [leg for leg in legs if len(leg.coords) >= 2]
        origin = Origin(sortie=number, start_landing=start, end_landing=end)
        sortie_plan = replace(plan, legs=tuple(legs), start=self.landings[start], closed=start == end, origin=origin)
        return Sortie(plan=sortie_plan, time_s=simulate(sortie_plan, current, vehicle).total_time,
                      start_landing=start, end_landing=end)


def quickest_transits(points, landings, router, current, vehicle, outbound: bool):
    """For each point: the least simulated time between it and one of its nearest landings (from the
    landing when outbound, to it otherwise), which landing, and the route on the water."""
    landings_xy = np.asarray(landings, float)
    distance = np.hypot(*(points[:, None, :] - landings_xy[None, :, :]).transpose(2, 0, 1))
    tried = np.argsort(distance, axis=1)[:, :LANDINGS_PER_POINT]
    paths, owners, which = [], [], []
    for k, point in enumerate(points):
        for landing in tried[k]:
            path = router.connect(landings_xy[landing], point)
            paths.append(path if outbound else path[::-1])
            owners.append(k)
            which.append(int(landing))
    lines = Ragged.of(paths)
    seconds = travel(lines, current, vehicle.speed).time + turn_times(lines, vehicle)
    owners, which = np.asarray(owners), np.asarray(which)
    best = np.full(len(points), np.inf)
    np.minimum.at(best, owners, seconds)
    chosen = np.array([np.flatnonzero((owners == k) & (seconds == best[k]))[0] for k in range(len(points))])
    return best, which[chosen], [np.asarray(paths[c], float) for c in chosen]


def _check_reachable(costs: SortieCosts, settings: SortieSettings, channel) -> None:
    """Every piece must fit a sortie of its own; else the endurance is too short for it."""
    alone = np.diag(costs.matrix(bounded=True))
    worst, nearest = int(np.argmax(alone)), int(np.argmin(alone))
    if alone[worst] <= settings.endurance_s:
        return
    if alone[nearest] > settings.endurance_s:
        raise RiverCoverError(
            f"--endurance {settings.endurance_s / 60:g} min is shorter than the way to the nearest survey pass and "
            f"back ({alone[nearest] / 60:.0f} min from a landing point, surveying {costs.piece_length[nearest]:.0f} m "
            f"of it); raise --endurance or add a --landing nearer the passes")
    s_km = float(channel.to_sn(np.asarray(costs.leave_path[worst][-1:], float))[0][0]) / 1000.0
    raise RiverCoverError(
        f"--endurance {settings.endurance_s / 60:g} min cannot reach the survey pass {s_km:.1f} km from the upstream "
        f"end: from its nearest landing point it takes {alone[worst] / 60:.0f} min there and back; raise --endurance "
        f"or add a --landing near it")


# ---------------------------------------------------------------- the split


def best_split(cost: np.ndarray, endurance: float) -> list[tuple[int, int]]:
    """Consecutive groups (i, j) of 0..m-1, each with cost[i, j] <= endurance, of least total cost."""
    m = len(cost)
    allowed = np.where(cost <= endurance, cost + SORTIE_PENALTY_S, np.inf)
    best = np.r_[0.0, np.full(m, np.inf)]
    first = np.zeros(m + 1, np.int64)
    for j in range(m):
        options = best[:j + 1] + allowed[:j + 1, j]
        i = int(np.argmin(options))
        best[j + 1], first[j + 1] = options[i], i
    groups, j = [], m
    while j > 0:
        groups.append((int(first[j]), j - 1))
        j = int(first[j])
    return groups[::-1]


def fewest_sorties(cost: np.ndarray, endurance: float) -> int:
    """The least number of consecutive groups each within the endurance."""
    m = len(cost)
    count = np.r_[0, np.full(m, np.iinfo(np.int64).max // 2)]
    for j in range(m):
        fits = cost[:j + 1, j] <= endurance
        count[j + 1] = (count[:j + 1][fits] + 1).min() if fits.any() else count[j + 1]
    return int(count[m])


def lower_bound(cost: np.ndarray, endurance: float) -> float:
    """The least total of splits into at least the fewest number of sorties the endurance allows,
    their lengths otherwise unbounded: no split within the endurance at these cuts takes less."""
    m = len(cost)
    need = fewest_sorties(cost, endurance)
    # least[c, j]: least total over pieces 0..j-1 in groups whose count, capped at `need`, is c
    least = np.full((need + 1, m + 1), np.inf)
    least[0, 0] = 0.0
    for j in range(m):
        ending = least[:, :j + 1] + cost[None, :j + 1, j]  # the last group i..j after each count
        best = ending.min(axis=1)
        least[1:, j + 1] = best[:-1]
        least[need, j + 1] = min(least[need, j + 1], best[need])
    return float(least[need, m])
