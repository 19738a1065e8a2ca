"""Optimal, stage 8: the tour and the plan.

Takes the request; prepares the problem (pieces, states, geometry, tables), runs the search and gives the
`Plan`: the tour's joins and cost part by part, its legs built from the same geometry the tables timed,
the warnings for lanes the current blocks, and the search's facts (plan.details.search).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import shapely

from ....model.currents import current_from_options
from ....errors import RiverCoverError
from ....model.plan import DOWN, SURVEY, TRANSIT, UP, Leg, Search
from ....progress import report
from ....model.segments import LEFT_INNER, RIGHT_INNER, Span, width_clusters
from ....objectives.simulate import STEP, dedupe
from ....model.vehicle import vehicle_from_options
from ....options import OPTIMAL_BEAM as BEAM, OPTIMAL_MAX_STATES as MAX_STATES
from ..mcover import round_tour
from .pieces import Piece, make_pieces
from .states import States, piece_states
from .polylines import TO_ZONE, FROM_ZONE
from .geometry import Geometry
from .timing import Tables, Timer
from .joins import ISLANDS_ONLY, LAND_JOINS, TURNS
from .tables import build_tables
from .search import Solution, uncrossed_solution, lcover_solution
from .bound import joins_below, lower_bound


def joins_of(sequence) -> list[tuple[str, tuple, tuple]]:
    """The join between each pair of consecutive traversals: ('up' | 'down' | 'bottom' | 'top', a, b),
    with ('out', None, first) and ('in', last, None) at the launch."""
    out = [("out", None, sequence[0])]
    for a, b in zip(sequence[:-1], sequence[1:]):
        (i, _, a_up), (j, _, b_up) = a, b
        if a_up and b_up and j == i - 1:
            out.append(("up", a, b))
        elif not a_up and not b_up and j == i + 1:
            out.append(("down", a, b))
        elif a_up and not b_up and i == j:
            out.append(("top", a, b))
        elif not a_up and b_up and i == j:
            out.append(("bottom", a, b))
        else:  # pragma: no cover - tour() makes none
            raise AssertionError(f"no join from {a} to {b}")
    out.append(("in", sequence[-1], None))
    return out


def line_of(states: list[States], choice, traversal) -> int:
    i, r, up = traversal
    st = states[i]
    return int((st.up if up else st.down)[choice[i], r])


def tour_cost(states: list[States], tables: Tables, choice, through) -> float:
    """Seconds of the tour of these states and pass-throughs, part by part (independent of solve())."""
    rounds = [int(states[i].rounds[c]) for i, c in enumerate(choice)]
    seq = round_tour(rounds, list(through))
    total = sum(tables.middle[i][line_of(states, choice, t), int(t[2])] for t in seq for i in [t[0]])
    for kind, a, b in joins_of(seq):
        la = line_of(states, choice, a) if a else None
        lb = line_of(states, choice, b) if b else None
        if kind == "out":
            total += tables.launch_out[lb]
        elif kind == "in":
            total += tables.launch_in[la]
        elif kind == "up":
            total += tables.up[b[0]][la, lb]
        elif kind == "down":
            total += tables.down[a[0]][la, lb]
        elif kind == "bottom":
            total += tables.bottom[a[0]][la, lb]
        else:
            total += tables.top[a[0]][la, lb]
    return float(total)


def bend_label(piece: Piece, f: float) -> str | None:
    if piece.side not in (LEFT_INNER, RIGHT_INNER) or f == 0.5:
        return None
    on_left = f > 0.5
    return "inner" if on_left == (piece.side == LEFT_INNER) else "outer"


def join_polyline(geo: Geometry, kind: str, a, b, f_a: float, f_b: float, lines=None) -> np.ndarray:
    """The join of one kind from traversal a (on fraction f_a) to traversal b (on f_b): the one the tables
    timed between these `lines` (x, y) where they kept it, else laid again."""
    if lines is not None and (kind, (b if kind == "up" else a)[0]) in geo.joins:
        x, y, cores = geo.joins[(kind, (b if kind == "up" else a)[0])]
        row = np.flatnonzero((x == lines[0]) & (y == lines[1]))
        if len(row):
            return cores[row[0]]
    if kind == "up":
        return geo.across(b[0], [f_a], [f_b], up=True)[0]
    if kind == "down":
        return geo.across(a[0], [f_a], [f_b], up=False)[0]
    if kind == "bottom":
        return geo.turn_at_bottom(geo.pieces[a[0]], [f_a], [f_b])[0]
    return geo.turn_at_top(geo.pieces[a[0]], [f_a], [f_b])[0]


@dataclass(frozen=True)
class Part:
    """A stretch of the tour as it is built: consecutive parts with the same key are one pass."""

    kind: str
    coords: np.ndarray
    key: tuple | None  # (kind, up?, fraction) of the lane it runs along; None for crossings and hops
    traversal: tuple | None  # (piece, slot, up?) it belongs to, for the labels
    bend: str | None = None
    check: bool = False  # a survey stretch only where the survey water covers it (looked up for the whole


    # tour at once: checked_parts), else a transit


@dataclass(frozen=True)
class TourParts:
    """The parts of one solution's tour, from the same geometry the tables timed."""

    geo: Geometry
    states: list[States]
    choice: tuple[int, ...]

    def is_dead(self, t) -> bool:
        i, r, up = t
        d = int(self.states[i].dead[self.choice[i]])
        return r == 0 and ((d > 0 and up) or (d < 0 and not up))

    def on_slack(self, t) -> bool:
        """Whether traversal t is a deadhead on one of its piece's slack lines."""
        line = line_of(self.states, self.choice, t)
        return self.is_dead(t) and line in self.geo.pieces[t[0]].slack

    def frac(self, t) -> float:
        return self.geo.pieces[t[0]].lines[line_of(self.states, self.choice, t)]

    def kind_of(self, t) -> str:
        return TRANSIT if self.is_dead(t) else SURVEY

    def along(self, t, coords) -> Part:
        """A stretch along traversal t's lane (a transit where it comes near a bank)."""
        kind = self.kind_of(t)
        return Part(kind, coords, (kind, t[2], self.frac(t)), t, check=kind == SURVEY)

    def launch(self, kind: str, t) -> list[Part]:
        legs = self.geo.launch_out(self.frac(t)) if kind == "out" else self.geo.launch_in(self.frac(t))
        return [self.along(t, c) if what == "zone" else hop(c) for what, c in legs]

    def join_core(self, kind: str, a, b) -> np.ndarray:
        """The polyline of the join of this kind from traversal a to b."""
        lines = (line_of(self.states, self.choice, a), line_of(self.states, self.choice, b))
        return join_polyline(self.geo, kind, a, b, self.frac(a), self.frac(b), lines)

    def join(self, kind: str, a, b, core: np.ndarray, off_water: bool) -> list[Part]:
        """The parts of that join (its join_core; off_water: whether it crosses land)."""
        geo, fa, fb = self.geo, self.frac(a), self.frac(b)
        if off_water:
            parts = geo.replacement(core, kind in TURNS)
            return [self.along({FROM_ZONE: a, TO_ZONE: b}[what], c) if what in (FROM_ZONE, TO_ZONE) else hop(c)
                    for what, c in parts]
        if kind in TURNS:  # zone, across the section, zone
            half = len(core) // 2
            return [self.along(a, core[:half]), hop(core[half - 1:half + 1]), self.along(b, core[half:])]
        if fa == fb and self.kind_of(a) == self.kind_of(b):  # straight on along one lane
            return [self.along(a, core)]
        if self.on_slack(a) != self.on_slack(b):  # a slack deadhead moved across in its own zone (Geometry.across):
            # the survey lane's part begins past the section by the smoothing that rounds the bend there
            s, _ = geo.request.channel.to_sn(core)
            lane = b if self.on_slack(a) else a
            past = geo.g.smoothing_radius * (1.0 if lane[0] > min(a[0], b[0]) else -1.0)
            at = int(np.argmin(np.abs(s - (geo.pieces[min(a[0], b[0])].s1 + past))))
            return [self.along(a, core[:at + 1]), self.along(b, core[at:])]
        survey = SURVEY in (self.kind_of(a), self.kind_of(b))
        return [Part(SURVEY if survey else TRANSIT, core, None, b if survey else None,
                     "crossing" if fa != fb else None, check=survey)]

    def middle(self, t) -> list[Part]:
        """Traversal t's lane middle, which runs the other way when up."""
        middle = self.geo.middle(self.geo.pieces[t[0]], line_of(self.states, self.choice, t))
        up = t[2]
        return [self.along(t, c[::-1] if up else c) if what == SURVEY or self.is_dead(t) else hop(c[::-1] if up else c)
                for what, c in (middle[::-1] if up else middle)]


def hop(coords) -> Part:
    return Part(TRANSIT, coords, None, None)


def build_legs(geo: Geometry, states: list[States], solution: Solution) -> list[Leg]:
    """The plan's legs for a solution, from the same geometry the tables timed."""
    rounds = [int(states[i].rounds[c]) for i, c in enumerate(solution.states)]
    tour = TourParts(geo, states, solution.states)
    sequence = joins_of(round_tour(rounds, list(solution.through)))
    cores = [None if kind in ("out", "in") else tour.join_core(kind, a, b) for kind, a, b in sequence]
    off = iter(geo.off_water_lines([c for c in cores if c is not None]))  # one look-up for the tour's joins
    parts: list[Part] = []
    for (kind, a, b), core in zip(sequence, cores):
        parts += tour.launch(kind, b if kind == "out" else a) if core is None else tour.join(kind, a, b, core, next(off))
        if b is not None:
            parts += tour.middle(b)
    return legs_of(checked_parts(geo, parts), geo.pieces, tour.frac)


def checked_parts(geo: Geometry, parts: list[Part]) -> list[Part]:
    """The parts, those to check (Part.check) cut into survey stretches where the survey water covers them and
    transits where it does not (survey_runs)."""
    ask = [n for n, part in enumerate(parts) if part.check]
    out: list = [[part] for part in parts]
    for n, ok in zip(ask, geo.surveyable_many([parts[n].coords for n in ask])):
        part = parts[n]
        out[n] = [replace(part, check=False)] if ok else survey_runs(geo, part)
    return [p for pieces in out for p in pieces]


MIN_SURVEY_RUN = 10.0  # m: a shorter stretch inside the survey water stays a transit (no survey line under 10 m)


def survey_runs(geo: Geometry, part: Part) -> list[Part]:
    """A part the survey water does not cover, cut at its own vertices where it leaves and enters it: the runs of
    segments with both ends inside stay survey on their lane, the others (and runs shorter than MIN_SURVEY_RUN)
    are transits; the same vertices, so the plan is timed as the part was. Whole, a turn's end zone that ran into
    the clearance at the reach's end section was a transit, and a stripe a zone long went unswept between the
    lanes' ends and the end (38 m of a 190 m river at 28 m spacing)."""
    xy = np.asarray(part.coords, float)
    if len(xy) < 2:
        return [Part(TRANSIT, part.coords, None, None, part.bend)]
    inside = shapely.contains_xy(geo.survey_water, xy[:, 0], xy[:, 1])
    segment = inside[:-1] & inside[1:]
    cuts = np.flatnonzero(np.diff(segment.astype(np.int8))) + 1
    runs = [xy[a:b + 1] for a, b in zip(np.r_[0, cuts], np.r_[cuts, len(segment)])]  # segments a .. b-1
    inner = [bool(segment[a]) and float(np.hypot(*np.diff(run, axis=0).T).sum()) >= MIN_SURVEY_RUN
             for a, run in zip(np.r_[0, cuts], runs)]
    covered = iter(geo.surveyable_many([run for run, ok in zip(runs, inner) if ok]))  # between its vertices too
    out = [replace(part, coords=run, check=False) if ok and next(covered) else Part(TRANSIT, run, None, None, part.bend)
           for run, ok in zip(runs, inner)]
    return out or [Part(TRANSIT, part.coords, None, None, part.bend)]


def legs_of(parts: list[Part], pieces: list[Piece], frac) -> list[Leg]:
    """Legs from the parts: zero-length ones dropped, consecutive ones of one pass joined, passes numbered."""
    merged: list[Part] = []
    for part in parts:
        coords = dedupe(part.coords)
        if len(coords) < 2:
            continue
        if merged and part.key is not None and merged[-1].key == part.key:
            prev = merged[-1]
            merged[-1] = Part(prev.kind, np.vstack([prev.coords, coords[1:]]), prev.key, prev.traversal, prev.bend)
        else:
            merged.append(Part(part.kind, coords, part.key, part.traversal, part.bend))
    legs, pid = [], 0
    for part in merged:
        if part.kind != SURVEY and legs and legs[-1].kind == TRANSIT:  # one transit leg from survey line to survey line
            legs[-1] = Leg(kind=TRANSIT, coords=dedupe(np.vstack([legs[-1].coords, part.coords])))
            continue
        if part.kind != SURVEY:
            legs.append(Leg(kind=TRANSIT, coords=part.coords))
            continue
        t = part.traversal
        piece = pieces[t[0]]
        legs.append(Leg(kind=SURVEY, coords=part.coords, pass_id=pid, cluster=piece.cluster,
                        direction=UP if t[2] else DOWN, bend=part.bend or bend_label(piece, frac(t))))
        pid += 1
    return legs


def blocked_lanes(pieces: list[Piece], tables: Tables) -> list[tuple[int, int, bool]]:
    """(piece, line, up?) lanes the current makes impossible that way."""
    out = []
    for p, mid in zip(pieces, tables.middle):
        lanes = sorted({x for k in p.ks for x in p.lanes(k)})
        for x in lanes:
            for way in (0, 1):
                if not np.isfinite(mid[x, way]):
                    out.append((p.index, x, bool(way)))
    return out


def blocked_warnings(pieces, blocked, legs: list[Leg], geo: Geometry, vehicle) -> list[str]:
    """One warning per run of blocked water: where, which way, and the plan's passes there."""
    if not blocked:
        return []
    ch = geo.request.channel
    notes = []
    by_way = {}
    for i, x, up in blocked:
        by_way.setdefault(up, {}).setdefault(i, []).append(pieces[i].lines[x])
    for up, where in by_way.items():
        idx = sorted(where)
        runs, start = [], idx[0]
        for a, b in zip(idx[:-1], idx[1:]):
            if b != a + 1:
                runs.append((start, a))
                start = b
        runs.append((start, idx[-1]))
        for a, b in runs:
            s0, s1 = pieces[a].s0, pieces[b].s1
            fr = [f for i in range(a, b + 1) for f in where.get(i, [])]
            ids = sorted({leg.pass_id for leg in legs
                          if leg.kind == SURVEY and _overlaps(ch, leg, s0, s1, min(fr), max(fr))})
            way = "upstream" if up else "downstream"
            other = "downstream" if up else "upstream"
            notes.append(
                f"the current beats the vehicle ({vehicle.speed:g} m/s through the water) going {way} "
                f"{s0 / 1000:.2f}-{s1 / 1000:.2f} km from the upstream end, {100 * min(fr):.0f}-{100 * max(fr):.0f}% "
                f"of the width from the right bank: pass{'es' if len(ids) != 1 else ''} "
                f"{', '.join(map(str, ids)) or '(none)'} there run{'s' if len(ids) == 1 else ''} {other} only")
    return notes


def _overlaps(channel, leg: Leg, s0: float, s1: float, f0: float, f1: float) -> bool:
    s, n = channel.to_sn(leg.coords)
    f = (n + channel.at(s, "right")) / np.maximum(channel.at(s, "width"), 1e-9)
    inside = (s >= s0) & (s <= s1) & (f >= f0 - 0.02) & (f <= f1 + 0.02)
    return bool(inside.any())


@dataclass
class Problem:
    """Everything the optimiser needs, for one request."""

    pieces: list[Piece]
    states: list[States]
    geometry: Geometry
    tables: Tables
    current: object
    vehicle: object

    def legs(self, solution: Solution) -> list[Leg]:
        return build_legs(self.geometry, self.states, solution)

    def cost(self, choice, through) -> float:
        return tour_cost(self.states, self.tables, choice, through)


def options_max_states(request) -> int:
    return int(request.options.get("max_states") or MAX_STATES)


def prepare(request, route_joins: bool = False) -> Problem:
    """Pieces, their states and the time of every part of every tour, under the request's current; joins
    that would cross land (an island or a bank corner in the way) left out, or with `route_joins` timed
    as the transit that replaces them (a grid path each: slow among many islands)."""
    ch, options = request.channel, request.options
    current = current_from_options(ch, options)
    vehicle = vehicle_from_options(options)
    report(request.progress, 0.0, "cutting the reach into pieces")
    radius = max(request.turn_radius, vehicle.speed / vehicle.rate)  # the lanes' smoothing, the boat's own turn
    slack = not options.get("lane_deadheads")
    pieces = make_pieces(ch, request.spacing, options, widths=request.geometry.lane_width, turn_radius=radius,
                         clearance=request.geometry.clearance if slack else None)
    if options.get("passes"):
        request.note_short_passes(max(c.k for c in width_clusters(ch, request.spacing, options.get("min_cluster_length"),
                                                                  widths=request.geometry.lane_width)))
    by_counts: dict = {}  # a piece's states depend only on its pass-count options and slack lines: shared
    for p in pieces:
        if (p.ks, p.slack) not in by_counts:
            by_counts[(p.ks, p.slack)] = piece_states(p, options_max_states(request))
    states = [by_counts[(p.ks, p.slack)] for p in pieces]
    geo = Geometry(request, pieces, route_joins)
    timer = Timer(current, vehicle, float(options.get("step") or STEP))
    report(request.progress, 0.05, "timing the lanes")
    tables = build_tables(geo, timer, request.progress, states)
    return Problem(pieces=pieces, states=states, geometry=geo, tables=tables, current=current, vehicle=vehicle)


def joins_routed(problem: Problem, request, route_joins) -> Problem:
    """The problem with its joins across land timed as `route_joins` says (the lanes as they were laid)."""
    problem.geometry.route_joins = route_joins
    timer = Timer(problem.current, problem.vehicle, float(request.options.get("step") or STEP))
    return replace(problem, tables=build_tables(problem.geometry, timer, request.progress, problem.states))


def search_facts(problem: Problem, solution: Solution, beam: int | None, bound: float) -> dict:
    """How the search went: its size, whether it was narrowed, and how far the plan can be from the best
    tour of the whole family (the gap to the lower_bound, 0 or more)."""
    states = problem.states
    return {"pieces": len(states), "states": int(sum(s.count for s in states)),
            "states_max": int(max(s.count for s in states)), "beam": beam, "pairs": solution.pairs,
            "narrowed": solution.narrowed or any(s.narrowed for s in states),
            "lower_bound_s": round(bound, 3) if np.isfinite(bound) else None,
            "bound_gap": round(max(0.0, solution.cost / bound - 1.0), 5) if 0 < bound < np.inf else None}


def narrowed_warning(pieces: list[Piece], search: dict, max_states: int) -> str:
    return (f"some pieces have so many passes across the river (up to {max(max(p.ks) for p in pieces)}) that the "
            f"search keeps, of the ways to split their lanes into upstream and downstream ones, only some "
            f"(at most {max_states} states a piece): the plan is at most {100 * search['bound_gap']:.1f}% slower "
            f"than the best of all")


def plan(request):
    problem = prepare(request)
    pieces, states, vehicle = problem.pieces, problem.states, problem.vehicle
    blocked = blocked_lanes(pieces, problem.tables)
    beam = int(request.options.get("beam") or BEAM)
    below = joins_below(states, problem.tables)
    # the searches, the guard and the bound one after another: their numpy work is small arrays between lines
    # of Python, so side by side on two threads each waited for the GIL (the 517 km Jurua: 3.2 s of search
    # and 1.0 s of legs side by side against 2.3 + 0.9 s and 0.6 + 0.4 s one after another)
    # the spacing is a maximum: at no boundary may the tour's survey lines lie more than a spacing apart
    every = frozenset(range(len(pieces) - 1))
    solution = uncrossed_solution(states, problem.tables, request.progress, beam, below, every)
    for route_joins in (ISLANDS_ONLY, True):  # no tour without joins across land: time those round islands, then all
        if np.isfinite(solution.cost):
            break
        problem = joins_routed(problem, request, route_joins)
        below = joins_below(states, problem.tables)
        solution = uncrossed_solution(states, problem.tables, request.progress, beam, below, every)
    guard = lcover_solution(pieces, states, problem.tables, beam, below, spread=every)
    if guard.cost < solution.cost:  # the beam (or a narrowed split) lost it: never slower than L-cover's order
        solution = replace(guard, pairs=solution.pairs + guard.pairs, narrowed=solution.narrowed)
    if not np.isfinite(solution.cost):
        where = sorted({pieces[i].s0 for i, _, up in blocked if up}) or [pieces[0].s0]
        raise RiverCoverError(
            f"no tour can cover the reach: the current beats the vehicle ({vehicle.speed:g} m/s) going "
            f"upstream across the whole river near {where[0] / 1000:.2f} km from the upstream end; "
            f"give a faster vehicle (--vehicle-speed) or a reach without it")
    legs = problem.legs(solution)
    search = search_facts(problem, solution, beam, lower_bound(pieces, states, problem.tables, below))
    search["land_joins"] = LAND_JOINS[problem.geometry.route_joins]
    if problem.geometry.route_joins:
        request.warnings.append(f"no tour of optimal's family avoids every join across land here (islands or bank "
                                f"corners in the way): the search timed those joins {search['land_joins']}")
    request.warnings.extend(list(getattr(problem.current, "warnings", ())))
    request.warnings.extend(blocked_warnings(pieces, blocked, legs, problem.geometry, vehicle))
    if any(s.narrowed for s in states):
        request.warnings.append(narrowed_warning(pieces, search, options_max_states(request)))
    ks = [int(states[i].k[c]) for i, c in enumerate(solution.states)]
    through = list(solution.through) + [None]
    return request.plan("optimal", legs, closed=True, details=Search(
        optimum_s=round(solution.cost, 3),
        pieces=tuple(Span(p.s0, p.s1, k, p.index, p.side) for p, k in zip(pieces, ks)), through_below=tuple(through),
        search=search, current=problem.current.describe(), vehicle=problem.vehicle.describe()))
