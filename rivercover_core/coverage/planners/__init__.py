"""Coverage planners: one module per method over the shared stages, and one registry.

Every planner takes a PlanRequest (channel, spacing, launch point, options) and returns a Plan.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from ...model.channel import Channel, snap_to_water
from ... import options
from ...errors import RiverCoverError
from ..lines import MIN_TURN_RADIUS, short_lines_as_transits, tight_turns
from ...options import LAUNCH_TOLERANCE
from ..passes import PassGeometry
from ..ties import tie_interval, tie_lines, with_ties
from ..plan import Design, Details, Plan
from ...progress import ProgressFn, report
from ..lanes import SpacingChoice, bank_strips, default_clearance, plan_deviation
from ..route import RouteBuilder, Router
from ...model.segments import check_spacing

# name -> module; the order is the public one (QGIS enum, CLI choices)
METHODS = {name: name for name in options.METHODS}
PASSES_METHODS = ("lcover", "mcover", "lmcover", "optimal")  # the methods --passes K applies to
ACROSS_METHODS = ("tcover",)  # survey lines across the river: as long as it is wide


@dataclass
class PlanRequest:
    channel: Channel
    spacing: float
    start: np.ndarray  # launch point, metres
    clearance: float = 5.0
    max_deviation: float = 1.0
    options: dict = field(default_factory=dict)
    progress: ProgressFn = None
    warnings: list = field(default_factory=list)
    choice: SpacingChoice | None = None  # how the spacing was set (and the depth layout, if any)

    def __post_init__(self):
        # lanes are smoothed to the turn radius, but over no more than 3/4 of the spacing: a lane moved by a good
        # part of a narrow spacing would open gaps between the swaths
        self.turn_radius = float(self.options.get("min_turn_radius", MIN_TURN_RADIUS))
        self.choice = self.choice or SpacingChoice(self.spacing, f"given: --spacing {self.spacing:g} m")
        self.geometry = PassGeometry(self.channel, self.clearance, self.max_deviation,
                                     turn_radius=min(self.turn_radius, 0.75 * self.spacing), layout=self.choice.layout)
        self.router = Router(self.geometry)

    @property
    def centre_only(self) -> bool:
        """The spacing is at least the widest lane span: one pass down the middle is the survey."""
        return self.spacing >= float(self.geometry.lane_width.max())

    def builder(self) -> RouteBuilder:
        # full coverage needs about area / spacing metres of line: the progress scale
        return RouteBuilder(self.router, self.start, progress=self.progress,
                            expected_survey=self.channel.water.area / self.spacing)

    def passes(self, needed: int, even: bool = False) -> int:
        """A cluster's or segment's pass count: `needed`, or the --passes option where given; M-cover
        (even=True) drives half its lanes up and half down, so an odd --passes K runs K + 1 (warned)."""
        k = int(self.options.get("passes") or needed)
        self.note_short_passes(needed)
        if even and k % 2:
            note = (f"--passes {k}: M-cover drives half of a segment's passes up and half down, so it "
                    f"runs {k + 1} passes per segment")
            if self.options.get("passes") and note not in self.warnings:
                self.warnings.append(note)
            k += 1
        return max(2, k) if even else k

    def note_short_passes(self, needed: int) -> None:
        """A warning (once) where --passes K is fewer than the `needed` passes that keep a cluster's or segment's
        lines at most the spacing apart: the spacing is a maximum, and K lanes leave stripes between them."""
        forced = self.options.get("passes")
        if forced and int(forced) < needed and not any(w.startswith(f"--passes {forced} ") for w in self.warnings):
            self.warnings.append(f"--passes {forced} is fewer than the {needed} passes that keep the lines of some "
                                 f"clusters at most {self.spacing:g} m apart: there they are farther apart and leave "
                                 f"stripes unswept between them; leave --passes out to hold the spacing")

    def plan(self, method: str, legs, closed: bool, details: Details = None) -> Plan:
        """The Plan of the legs a planner laid (a RouteBuilder's, or its own), with the facts every plan has:
        no survey line under lines.MIN_LINE (driven as transits), but T-cover's lines, which run across the
        river (on one narrower than 10 m and two clearances they are shorter: they are the method)."""
        if method not in ACROSS_METHODS:
            legs = short_lines_as_transits(list(legs), self.max_deviation)
        return Plan(method=method, legs=tuple(legs), epsg=self.channel.river.epsg, spacing=self.spacing,
                    start=tuple(map(float, self.start)), closed=closed, design=self.design,
                    warnings=tuple(self.warnings), details=details, shallow=self.choice.shallow)

    @cached_property
    def design(self) -> Design:
        """The clearance, the spacing rule, the bank strips the clearance leaves and the water too shallow to plan."""
        water = float(self.channel.water.area)
        strips = round(bank_strips(self.geometry, self.choice.half_swath), 1)
        shallow = {}
        if self.choice.shallow is not None:
            area = float(self.choice.shallow.area)
            shallow = dict(shallow_m2=round(area, 1), shallow_share=round(area / water, 4),
                           min_depth_m=self.choice.min_depth, swath_angle_deg=self.choice.swath_angle,
                           depth_raster=self.choice.depth_raster)
        return Design(clearance=self.clearance, max_deviation=self.max_deviation, spacing_rule=self.choice.rule,
                      bank_strips_m2=strips, bank_strips_share=round(strips / water, 4), **shallow)


def check_passes(method: str, passes) -> None:
    """--passes K: a whole number >= 1, for the methods that lay lanes along the river."""
    if passes is None:
        return
    if method not in PASSES_METHODS:
        raise RiverCoverError(f"--passes applies to {', '.join(PASSES_METHODS)}, not {method}; "
                              f"leave it out or choose one of those methods")
    if isinstance(passes, bool) or not isinstance(passes, (int, np.integer)) or passes < 1:
        raise RiverCoverError(f"--passes must be a whole number of passes >= 1, not {passes!r}")


def with_tie_lines(plan: Plan, request: PlanRequest) -> Plan:
    """The plan with tie lines (--tie-spacing or --tie-ratio) flown where they cost least."""
    interval = tie_interval(request.spacing, request.options.get("tie_spacing"), request.options.get("tie_ratio"))
    if interval is None:
        return plan
    ties = tie_lines(request.geometry, interval)
    legs = with_ties(list(plan.legs), ties, request.router)
    design = replace(plan.design, tie_interval_m=interval, tie_stations_m=tuple(round(s, 1) for s, _ in ties))
    return replace(plan, legs=tuple(legs), design=design)


def snap_launch(channel, start_xy) -> np.ndarray:
    return snap_to_water(channel.river.water, start_xy, LAUNCH_TOLERANCE, "launch point",
                         fix="give --start on the river", step=1.0)


def make_plan(channel, method: str, spacing: float | SpacingChoice, start_lonlat=None, clearance: float | None = None,
              max_deviation: float = 1.0, progress: ProgressFn = None, **options) -> Plan:
    """Plan a survey of the channel by `method` from the launch point (default: the downstream end).

    spacing: metres, or a lanes.SpacingChoice (a sensor's spacing, a depth layout). max_deviation: at most a
    tenth of the narrowest swath (lanes.plan_deviation). clearance: default lanes.default_clearance (5 m, at
    most half the narrowest swath less twice the waypoint deviation)."""
    if method not in METHODS:
        raise RiverCoverError(f"unknown method {method!r}; choose one of {', '.join(METHODS)}")
    choice = spacing if isinstance(spacing, SpacingChoice) else None
    spacing = choice.spacing if choice else spacing
    check_spacing(spacing)
    choice = choice or SpacingChoice(float(spacing), f"given: --spacing {float(spacing):g} m")
    if max_deviation <= 0:
        raise RiverCoverError(f"--max-deviation must be > 0 m, not {max_deviation}")
    max_deviation = plan_deviation(choice, max_deviation)
    if clearance is None:
        clearance = default_clearance(choice, max_deviation)
    if clearance < 0:
        raise RiverCoverError(f"--clearance must be >= 0 m, not {clearance}")
    if 2 * clearance >= float(np.median(channel.width)):
        raise RiverCoverError(
            f"--clearance {clearance} m leaves no water to survey in a river {np.median(channel.width):.0f} m "
            f"wide; lower it below {np.median(channel.width) / 4:.0f} m"
        )
    check_passes(method, options.get("passes"))
    tie_interval(spacing, options.get("tie_spacing"), options.get("tie_ratio"))  # bad tie options fail first
    start = channel.river.from_lonlat(np.asarray(start_lonlat, float)) if start_lonlat is not None else np.asarray(channel.downstream)
    start = snap_launch(channel, start)
    request = PlanRequest(channel=channel, spacing=float(spacing), start=start, clearance=float(clearance),
                          max_deviation=float(max_deviation), options=options, progress=progress, choice=choice)
    request.warnings.extend(design_warnings(request, method))
    if spacing >= float(channel.width.max()):
        request.warnings.append(
            f"the spacing ({spacing:g} m) is wider than the river (at most {channel.width.max():.0f} m): "
            f"one centre pass is planned"
        )
    module = importlib.import_module(f"{__name__}.{METHODS[method]}")
    report(progress, 0.0, f"planning {method}")
    plan = with_tie_lines(module.plan(request), request)
    plan = replace(plan, warnings=plan.warnings + tuple(tight_turns(plan, channel, request.turn_radius)))
    report(progress, 1.0, "plan done")
    return plan


def design_warnings(request: PlanRequest, method: str) -> list[str]:
    """What the survey design leaves out, said before planning: bank strips, shallow water, and the
    methods that lay lines a constant spacing apart under a depth layout."""
    notes = list(request.choice.notes)
    half = request.choice.half_swath
    design = request.design
    if design.bank_strips_m2 > 0:
        notes.append(f"--clearance {request.clearance:g} m keeps the lanes more than half a swath ({half:.2f} m) off "
                     f"the banks: strips along them, {design.bank_strips_m2:,.0f} m^2 "
                     f"({100 * design.bank_strips_share:.1f}% of the water), stay unsurveyed; "
                     f"lower --clearance to {half:.2f} m or less to cover them")
    if design.min_depth_m is not None:
        notes.append(f"water shallower than {request.choice.min_depth:g} m is not planned: "
                     f"{design.shallow_m2:,.0f} m^2 ({100 * design.shallow_share:.1f}% of the reach)")
    if request.choice.layout is not None and method in ("zcover", "tcover"):
        notes.append(f"{method} lays its lines a constant spacing apart: {request.spacing:.1f} m, the lane spacing at "
                     f"the 10th-percentile depth; lcover, mcover, lmcover and optimal place lanes by the depth")
    return notes
