"""The line spacing is a maximum: no two neighbouring survey lines farther apart than the spacing anywhere
off the bank strips, in every method, measured by the interior holidays (objectives/holidays.py) and by the
gaps between neighbouring lines.

The floor: a plan's lines are its thinned waypoint lines, each within its waypoint deviation (1 m here) of the
lane laid; two neighbours a spacing apart may so open a sliver up to two deviations wide. What is left on
the real reaches is such slivers: at most 0.45 m wide, 6.6 m2 in all (L-cover on the Jurua 30 km's 4.4 km2 of
interior). A stripe wider than one deviation, or more than a hundred-thousandth of the interior, fails.
"""
from __future__ import annotations

import numpy as np
import pytest
import shapely

from conftest import cases, channel_of, plan_of, reach_cases
from channels import X0, Y0, centreline_channel, straight_channel
from rivercover_core.coverage.planners import make_plan
from rivercover_core.model.segments import lanes_needed, width_clusters
from rivercover_core.objectives.holidays import (SwathModel, interior, interior_holidays, neighbour_gaps,
                                                 plan_holidays)

METHODS = ["zcover", "tcover", "lcover", "mcover", "lmcover", "optimal"]
ACROSS = {"zcover": False, "tcover": False}  # T-cover's lines and Z-cover's legs run across: gaps along the river


def assert_no_holidays(plan, water, label: str) -> None:
    holes = plan_holidays(plan, water)
    print(f"{label}: {holes.area_m2:.1f} m2 unswept of {holes.interior_m2:,.0f} m2, {holes.stripes} stripes, "
          f"widest {holes.widest_m:.2f} m")
    assert holes.widest_m <= plan.design.max_deviation, label
    # on the stand-in mask (no ../shared) one stripe each, under the waypoint deviation wide: L-cover 1.9 m2
    # (0.21 m), optimal 7.9 m2 (0.60 m): measured, not fixed
    assert holes.area_m2 <= max(1e-5 * holes.interior_m2, 8.0 if "tarauaca_mask" in label else 0.0), label


def largest_gap(plan, channel, method: str) -> float:
    gaps = neighbour_gaps([leg.coords for leg in plan.passes], channel, plan.spacing, across=ACROSS.get(method, True))
    return float(gaps.max()) if len(gaps) else 0.0


@pytest.mark.parametrize("name", reach_cases())
@pytest.mark.parametrize("method", METHODS)
def test_no_interior_holidays_on_the_real_reaches(name, method):
    """At 84bdb46 (the 96% rule): Congaree L-cover 3,964 m2 in 23 stripes up to 4.3 m wide, optimal 3,816 m2;
    Jurua 30 km L-cover 45,803 m2 up to 15.7 m, optimal 45,288 m2; Tarauaca L-cover 13,995 m2, M-cover 22,884
    m2; T-cover 66-2,070 m2 in stripes across the bends' outer halves; Z-cover 71-74% of the interior."""
    assert_no_holidays(plan_of(name, method), channel_of(name).water, f"{name} {method}")


@pytest.mark.parametrize("name", reach_cases())
@pytest.mark.parametrize("method", METHODS)
def test_neighbouring_lines_are_at_most_a_spacing_apart(name, method):
    """Off the bank strips, no two neighbouring lines farther apart than the spacing plus the waypoint deviation
    (at 84bdb46 up to 42-51 m at 28 m on the Congaree, 97-99 m at 60 m on the Jurua 30 km)."""
    plan = plan_of(name, method)
    gap = largest_gap(plan, channel_of(name), method)
    print(f"{name} {method}: largest gap {gap:.2f} m at {plan.spacing:g} m spacing")
    assert plan.spacing * 0.8 < gap <= plan.spacing + plan.design.max_deviation


def widening_channel():
    """A reach meandering gently (100 m of amplitude over 800 m) and widening from 120 to 190 m."""
    x = np.arange(0.0, 1000.0 + 1e-9, 4.0)
    xy = np.column_stack([X0 + x, Y0 + 100.0 * np.sin(2 * np.pi * x / 800.0)])
    s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(xy, axis=0).T))]
    return centreline_channel(xy, 120.0 + 70.0 * s / s[-1])


@pytest.mark.parametrize("method", METHODS)
def test_a_widening_reach_has_no_stripes_between_its_lines(method):
    """At 84bdb46 L-cover left 2.5% of the interior unswept (2,712 m2) in 6 stripes up to 3.5 m wide, M-cover
    2.5%, optimal 3.0% up to 13.6 m: one cluster of 6 lanes over sections from 120 to 190 m (31.7 m apart at
    the wide end at 28 m spacing)."""
    ch = widening_channel()
    plan = make_plan(ch, method, 28.0)
    assert_no_holidays(plan, ch.water, f"widening {method}")
    assert largest_gap(plan, ch, method) <= 28.0 + plan.design.max_deviation


@pytest.mark.parametrize("name", reach_cases())
def test_every_cluster_holds_the_spacing_at_every_station(name):
    ch, spacing = channel_of(name), cases()[name]["spacing_m"]
    clusters = width_clusters(ch, spacing)
    for c in clusters:
        assert c.k == lanes_needed(ch.width[(ch.s >= c.s0) & (ch.s <= c.s1)], spacing)
    assert all(a.k != b.k for a, b in zip(clusters, clusters[1:]))


def test_a_short_widening_gets_a_cluster_of_its_own():
    """100 m wide, 130 m over 300 m in the middle of 4 km, at 25 m spacing: 6 lanes over 510 m (the clusters'
    least length, 5 mean widths, round the widening) and 4 elsewhere, 17.0 lane-km, rather than the whole reach
    on 6 (24.0 lane-km: raising a span's count for the sake of its widest section)."""
    s = np.arange(0.0, 4000.0 + 1e-9, 5.0)
    width = np.where(np.abs(s - 2000.0) < 150.0, 130.0, 100.0)
    ch = centreline_channel(np.column_stack([X0 + s, np.full_like(s, Y0)]), width)
    clusters = width_clusters(ch, 25.0)
    assert [c.k for c in clusters] == [4, 6, 4]
    wide = clusters[1]
    assert wide.s0 <= 1850.0 and wide.s1 >= 2150.0 and wide.length < 5.5 * float(np.mean(width))
    assert sum(c.k * c.length for c in clusters) < 17_500.0


def test_an_oblique_line_gap_is_the_room_between_the_lines():
    """Two lines 20 m apart crossing a probe at 60 degrees: the probe meets them 23.1 m apart, the gap is 20 m."""
    ch = straight_channel(length=400.0, width=100.0)
    tilt = np.tan(np.radians(30.0))
    lines = [np.array([[X0 + 100.0 + n * tilt, Y0 + n] for n in (-50.0, 50.0)]) + [dx, 0.0]
             for dx in (0.0, 20.0 / np.cos(np.radians(30.0)))]
    gaps = neighbour_gaps(lines, ch, 10.0, across=False)
    assert len(gaps) and gaps.max() == pytest.approx(20.0, abs=0.05)


def test_the_swath_model_replaces_the_half_spacing_buffer():
    """A model of half a spacing everywhere measures what the buffer does; a swath half as wide leaves stripes
    between lines a spacing apart, each a half spacing wide (the interior is 50 m across, the lines at -12.5
    and 12.5 m sweep 12.5 m each: three stripes, 6.25, 12.5 and 6.25 m wide)."""
    ch = straight_channel(length=600.0, width=100.0)
    lines = [np.array([[X0, Y0 + n], [X0 + 600.0, Y0 + n]]) for n in (-37.5, -12.5, 12.5, 37.5)]
    buffered = interior_holidays(lines, ch.water, 25.0)
    # the model's half swaths are rounded down to classes 2% apart (swath.WIDTH_CLASS): 2% more than half a spacing
    modelled = interior_holidays(lines, ch.water, 25.0, SwathModel(lambda xy: np.full(len(xy), 12.5 * 1.02)))
    narrow = interior_holidays(lines, ch.water, 25.0, SwathModel(lambda xy: np.full(len(xy), 6.25)))
    assert buffered.area_m2 == modelled.area_m2 == 0.0 and buffered.interior_m2 == pytest.approx(550.0 * 50.0, rel=0.02)
    # the narrow swath rounded down to its class (up to 2% of 6.25 m off each line): a stripe up to 0.25 m wider
    assert narrow.stripes == 3 and 12.5 - 0.05 <= narrow.widest_m <= 12.5 + 0.3
    assert narrow.area_m2 == pytest.approx(550.0 * 25.0, rel=0.03)


def test_the_interior_is_a_spacing_off_every_shore_and_both_end_sections():
    ch = straight_channel(length=1000.0, width=100.0)
    inside = interior(ch.water, 20.0)
    x0, y0, x1, y1 = shapely.bounds(inside)
    assert (x0, x1) == pytest.approx((X0 + 20.0, X0 + 980.0), abs=0.01)
    assert (y0, y1) == pytest.approx((Y0 - 30.0, Y0 + 30.0), abs=0.01)


def test_the_summary_states_the_interior_holidays():
    from rivercover_core import pipeline
    from rivercover_core.model.currents import GeometricCurrent
    from rivercover_core.model.vehicle import Vehicle

    ch = widening_channel()
    plan = make_plan(ch, "lcover", 28.0)
    out = pipeline.plan_summary(plan, ch, GeometricCurrent(ch), Vehicle())
    assert out["interior_holidays_m2"] == 0.0 and out["interior_holidays"] == 0
    assert out["interior_holidays_share"] == 0.0 and out["interior_holiday_widest_m"] == 0.0


def test_forced_passes_fewer_than_the_spacing_needs_are_warned():
    ch = widening_channel()
    plan = make_plan(ch, "lcover", 28.0, passes=5)
    assert any(w.startswith("--passes 5 is fewer than the ") for w in plan.warnings)
    assert plan_holidays(plan, ch.water).stripes > 0
    assert not any("--passes" in w for w in make_plan(ch, "lcover", 28.0, passes=7).warnings)


def test_optimal_rules_out_lanes_that_fan_out_of_their_order_at_a_change_of_count():
    """Six lanes above four: where the two outer lanes of the six turn at the boundary and the middle four run on
    into the four, the lines at the section lie a lane of six apart; where the two middle ones turn, the four that
    run on leave half the width between them at the section, and the fewer piece's zone a triangle unswept (on
    the Jurua 30 km at 5.6 km, up to 9 m wide at 60 m spacing)."""
    from rivercover_core.coverage.passes import strip_fraction
    from rivercover_core.coverage.planners.optimal import NOT_LANE, spread_apart

    six, four = [strip_fraction(j, 6) for j in range(6)], [strip_fraction(j, 4) for j in range(4)]
    fractions = (np.array(six), np.array(four))
    apart = 1.0 / 5.5  # a section 5.5 spacings wide

    def share(through_six, turning_six):
        above, below = np.array([through_six]), np.array([[0, 1, 2, 3]])
        none = np.zeros((1, 4), np.int64)
        turn_a = np.array([turning_six])
        turn_b = np.full((1, 0), NOT_LANE)
        return spread_apart(fractions, 1.0, above, below, none, none, turn_a, turn_b, np.array([6]), np.array([4]), 6, 4)[0]

    assert share([1, 2, 3, 4], [0, 5]) == 0.0  # a lane of six apart: within what both counts hold
    assert share([0, 1, 4, 5], [2, 3]) == pytest.approx(0.5) and 0.5 > apart  # 0.083, 0.25 | 0.75, 0.917
