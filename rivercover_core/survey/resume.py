"""Resume after an interruption: what a run left unsurveyed, re-planned as a mission of its own.

From the planned-versus-flown matching (report.compare_to_plan), every survey pass seen less than
`min_seen` (the share of its planned swath inside the flown swath) is surveyed again where the
track did not run along it: the pass minus the core of the flown swath (the track buffered by
SEEN_CORE spacings, so a pass flown within that distance counts as flown there), pieces shorter
than a spacing dropped. The pieces keep the plan's order and directions, beginning with the pass
the run was on when it stopped and wrapping round to the ones it missed before; the mission
starts where the log ends (or at a given point), joins them by the Router's transits on the
water, and ends at the launch or the landing point quickest to reach from the last piece.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from ..objectives.swath import reach_coverage
from ..model.plan import SURVEY, Leg, Origin, Plan
from ..coverage.route import RouteBuilder
from ..coverage.sorties import LANDING_TOLERANCE, quickest_transits
from ..errors import RiverCoverError
from ..model.channel import snap_to_water
from ..options import MIN_SEEN
from .report import NO_PASS, FlownReport

SEEN_CORE = 0.1  # spacings: a pass within this of the flown track is flown there


@dataclass(frozen=True)
class Rest:
    """The rest mission of an interrupted run and what it is made of."""

    plan: Plan
    report: FlownReport
    passes: tuple[int, ...]  # pass ids surveyed again (wholly or in part)
    end_landing: int  # index into the landing points it ends at

    def union_coverage(self, water) -> float:
        """Share of the water inside the flown swath or the rest's swath."""
        rest = shapely.buffer(shapely.LineString(self.plan.path), self.plan.spacing / 2.0, quad_segs=4)
        both = shapely.union(self.report.flown_swath, rest)
        return float(shapely.intersection(water, both).area / water.area)

    def summary(self, water) -> dict:
        return {"passes_seen": len(self.report.passes) - len(self.passes), "passes_left": len(self.passes),
                "pass_ids_left": list(self.passes), "rest_survey_length_m": round(self.plan.survey_length, 1),
                "flown_coverage": round(float(shapely.intersection(water, self.report.flown_swath).area
                                              / water.area), 4),
                "rest_coverage": round(reach_coverage(self.plan.path, water, self.plan.spacing), 4),
                "union_coverage": round(self.union_coverage(water), 4)}


def unsurveyed_pieces(plan: Plan, report: FlownReport, min_seen: float = MIN_SEEN) -> list[list[Leg]]:
    """Per survey pass of the plan (in order), the pieces of it the run did not fly, when the
    pass was seen less than min_seen; an empty list for the passes it did."""
    core = shapely.buffer(report.flown_swath, SEEN_CORE * plan.spacing - plan.spacing / 2.0)
    shapely.prepare(core)
    out = []
    for leg, stats in zip(plan.passes, report.passes):
        seen = stats.coverage if np.isfinite(stats.coverage) else 0.0
        if seen >= min_seen:
            out.append([])
            continue
        rest = shapely.difference(leg.line, core)
        parts = [np.asarray(g.coords) for g in shapely.get_parts(shapely.line_merge(rest))
                 if g.geom_type == "LineString" and g.length >= plan.spacing]
        parts.sort(key=lambda xy: shapely.line_locate_point(leg.line, shapely.Point(xy[0])))
        out.append([Leg(kind=SURVEY, coords=_along(xy, leg.line), pass_id=leg.pass_id, cluster=leg.cluster,
                        direction=leg.direction, bend=leg.bend) for xy in parts])
    return out


def _along(xy: np.ndarray, line) -> np.ndarray:
    """A piece driven the way its pass runs."""
    ends = shapely.line_locate_point(line, shapely.points(xy[[0, -1]]))
    return xy if ends[0] <= ends[1] else xy[::-1]


def resume_order(pieces: list[list[Leg]], report: FlownReport) -> list[Leg]:
    """The pieces from the pass the run was last on, to the plan's end, then the ones before it."""
    flown = report.pass_of_point[report.pass_of_point != NO_PASS]
    ids = [leg.pass_id if leg.pass_id is not None else i for i, leg in enumerate(report.plan.passes)]
    last = ids.index(int(flown[-1])) if len(flown) else 0
    return [leg for group in pieces[last:] + pieces[:last] for leg in group]


def check_min_seen(min_seen: float) -> None:
    if not 0.0 < min_seen <= 1.0:
        raise RiverCoverError(f"--min-seen must be a share of a pass's swath in (0, 1], not {min_seen:g}")


def resume_start(water, xy, given: bool) -> np.ndarray:
    """Where the rest begins, on the water: a given start or the log's last position."""
    return snap_to_water(water, np.asarray(xy, float), LANDING_TOLERANCE,
                         "resume start" if given else "last position of the log",
                         fix="give --start on the river", step=1.0)


def plan_rest(plan: Plan, report: FlownReport, router, current, vehicle, landings, start=None,
              min_seen: float = MIN_SEEN) -> Rest:
    """The rest mission: from `start` (metres; default the track's last position) over what the run
    did not survey, to the landing point (the launch among them) quickest to reach at the end."""
    check_min_seen(min_seen)
    pieces = unsurveyed_pieces(plan, report, min_seen)
    order = resume_order(pieces, report)
    if not order:
        raise RiverCoverError(f"the run surveyed every pass of the plan (each seen at least {min_seen:.0%}); "
                              f"there is nothing left to resume")
    here = resume_start(router.channel.river.water, report.track_xy[-1] if start is None else start,
                        given=start is not None)
    builder = RouteBuilder(router, here)
    for leg in order:
        builder.survey(leg.coords, pass_id=leg.pass_id, cluster=leg.cluster, direction=leg.direction, bend=leg.bend)
    _, landing, _ = quickest_transits(builder.position[None], landings, router, current, vehicle, outbound=False)
    builder.goto(landings[int(landing[0])])
    rest = Plan(method=plan.method, legs=tuple(builder.legs), epsg=plan.epsg, spacing=plan.spacing,
                start=tuple(map(float, here)), closed=False, design=plan.design,
                origin=Origin(resumed=True, min_seen=min_seen))
    left = tuple(sorted({leg.pass_id for leg in order if leg.pass_id is not None}))
    return Rest(plan=rest, report=report, passes=left, end_landing=int(landing[0]))
