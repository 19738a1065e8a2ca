"""IHO S-44 (2020) orders in design (issue 26, item 1): each order's rule for the line spacing on the Congaree,
what its swaths then see, and the pairings that cannot meet an order refused in one line."""
import numpy as np
import pytest
import shapely

from conftest import MASK_REACH, cases, channel_of, shared_file
from rivercover_core.cli import main
from rivercover_core.model.sensors import survey_spacing
from rivercover_core.coverage.planners import make_plan
from rivercover_core.model.orders import ORDER_TABLE, order_of
from rivercover_core.model.sensors import SensorOptions, swath_width

ANGLE, DEPTH = 120.0, 4.0


def congaree_plan(tmp_path, *extra):
    c = cases()[MASK_REACH]
    ll = lambda p: f"{p[0]},{p[1]}"  # noqa: E731
    out = tmp_path / "plan.geojson"
    code = main(["plan", shared_file(c["file"]), f"--upstream={ll(c['upstream'])}",
                 f"--downstream={ll(c['downstream'])}", f"--start={ll(c['start'])}", "-q", "--method", "lcover",
                 *extra, "-o", str(out)])
    return code, out


def times_seen(plan, points, half_swath: float) -> np.ndarray:
    """How many survey legs' swaths (flat bed) hold each point."""
    swaths = [shapely.buffer(shapely.LineString(leg.coords), half_swath, quad_segs=4) for leg in plan.passes]
    shapely.prepare(swaths)
    return sum(shapely.contains_xy(s, points[:, 0], points[:, 1]).astype(int) for s in swaths)


def interior_points(channel, margin: float, step: float = 3.0) -> np.ndarray:
    """A grid of points of the water `margin` off the banks, the reach's end sections left out."""
    inner = channel.water.buffer(-margin)
    shapely.prepare(inner)
    x0, y0, x1, y1 = inner.bounds
    xx, yy = np.meshgrid(np.arange(x0, x1, step), np.arange(y0, y1, step))
    xy = np.column_stack([xx.ravel(), yy.ravel()])
    xy = xy[shapely.contains_xy(inner, xy[:, 0], xy[:, 1])]
    s, _ = channel.to_sn(xy)
    return xy[(s > 100.0) & (s < channel.length - 100.0)]


def test_the_2020_table():
    assert order_of("Exclusive").tvu(0.0) == pytest.approx(0.15)
    assert float(order_of("special").tvu(10.0)) == pytest.approx(np.hypot(0.25, 0.075))
    assert float(order_of("2").tvu(100.0)) == pytest.approx(np.hypot(1.0, 2.3))
    assert float(order_of("1a").thu(20.0)) == pytest.approx(6.0) and float(order_of("2").thu(10.0)) == 21.0
    assert [o.coverage for o in ORDER_TABLE.values()] == [200.0, 100.0, 100.0, 5.0, 5.0]
    # the QA node: half the feature (Exclusive 0.25 m, Special 0.5 m, 1a 1 m, and 1a beyond 40 m 5% of the
    # depth), NOAA's complete-coverage band where no feature is named (1b, 2: 1 m to 20 m, 2 m to 40 m)
    assert [o.node_size(5.0) for o in ORDER_TABLE.values()] == [0.25, 0.5, 1.0, 1.0, 1.0]
    assert order_of("1a").node_size(60.0) == pytest.approx(3.0) and order_of("2").node_size(30.0) == 2.0


def order_plan(order: str):
    """An L-cover plan of the Congaree from a 120-degree multibeam at 4 m and the order's rule (as `plan`
    makes it: survey_spacing, then the planner)."""
    channel = channel_of(MASK_REACH)
    choice = survey_spacing(channel, None, SensorOptions(sensor="multibeam", swath_angle=ANGLE, depth=DEPTH,
                                                         standard=order))
    return make_plan(channel, "lcover", choice, start_lonlat=cases()[MASK_REACH]["start"]), choice


@pytest.mark.parametrize("order", ["special", "1a"])
def test_full_coverage_orders_see_every_point_once(order):
    plan, choice = order_plan(order)
    swath = float(swath_width(DEPTH, ANGLE))
    assert plan.spacing == pytest.approx(swath * 0.9, abs=0.01)  # 100%: the swath less the 10% overlap
    assert "100% coverage" in choice.rule
    seen = times_seen(plan, interior_points(channel_of(MASK_REACH), swath), swath / 2)
    assert (seen >= 1).mean() >= 0.99
    assert (seen >= 2).mean() < 0.5  # overlaps only


def test_exclusive_sees_every_point_twice():
    plan, choice = order_plan("exclusive")
    swath = float(swath_width(DEPTH, ANGLE))
    assert plan.spacing == pytest.approx(swath * 0.9 / 2, abs=0.01)
    assert "200% coverage" in choice.rule
    seen = times_seen(plan, interior_points(channel_of(MASK_REACH), swath), swath / 2)
    assert (seen >= 2).mean() >= 0.99


def test_exclusive_halves_the_depth_adaptive_lanes_too():
    channel = channel_of(MASK_REACH)
    raster = shared_file(cases()[MASK_REACH]["depth_raster_synthetic"])
    common = dict(sensor="multibeam", swath_angle=ANGLE, depth_raster=raster, min_depth=1.5)
    special = survey_spacing(channel, None, SensorOptions(standard="special", **common))
    exclusive = survey_spacing(channel, None, SensorOptions(standard="exclusive", **common))
    assert exclusive.spacing == pytest.approx(special.spacing / 2, rel=1e-6)
    assert exclusive.swath_at_min_depth == pytest.approx(special.swath_at_min_depth / 2, rel=1e-6)


@pytest.mark.parametrize("order, spacing", [("1b", 25.0), ("2", 200.0), ("iho-1b", 25.0), ("iho-2", 200.0)])
def test_single_beam_orders_keep_the_documented_spacing(order, spacing):
    choice = survey_spacing(channel_of(MASK_REACH), None,
                            SensorOptions(sensor="singlebeam", standard=order, depth=3.0))
    assert choice.spacing == spacing
    assert ("2020" in choice.rule) == (not order.startswith("iho"))


def test_multibeam_for_1b_is_the_100_percent_spacing():
    choice = survey_spacing(channel_of(MASK_REACH), None,
                            SensorOptions(sensor="multibeam", swath_angle=ANGLE, standard="1b", depth=DEPTH))
    assert choice.spacing == pytest.approx(float(swath_width(DEPTH, ANGLE)) * 0.9, abs=0.01)


@pytest.mark.parametrize("order", ["exclusive", "special", "1a"])
def test_single_beam_for_a_full_coverage_order_is_refused_in_one_line(tmp_path, capsys, order):
    code, out = congaree_plan(tmp_path, "--sensor", "singlebeam", "--depth", "3", "--standard", order)
    err = capsys.readouterr().err.strip()
    assert code == 2 and not out.exists()
    assert len(err.splitlines()) == 1
    assert f"--standard {order}" in err and "single beam cannot" in err and "--sensor multibeam" in err


def test_a_5th_edition_name_with_multibeam_is_refused_in_one_line(tmp_path, capsys):
    code, out = congaree_plan(tmp_path, "--sensor", "multibeam", "--swath-angle", "120", "--depth", "3",
                              "--standard", "iho-2")
    err = capsys.readouterr().err.strip()
    assert code == 2 and not out.exists() and len(err.splitlines()) == 1 and "2020 order" in err
