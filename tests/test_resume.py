"""Resume: what an interrupted run left unsurveyed, re-planned from where its log ends."""
from __future__ import annotations

import json
import os
import numpy as np
import pytest
import shapely

from conftest import ARTIFACTS, MASK_REACH, STANDIN, cases, channel_of, plan_of, run_cli, shared_file
from simulated_survey import FlatBed, simulate_run, stopped_after, write_tlog
from rivercover_core.coverage.passes import PassGeometry
from rivercover_core.objectives.swath import length_outside
from rivercover_core.model.plan import plan_to_geojson
from rivercover_core.coverage.route import Router
from rivercover_core.coverage.sorties import landing_points
from rivercover_core.errors import RiverCoverError
from rivercover_core.model.currents import CurrentOptions, current_model
from rivercover_core.model.vehicle import Vehicle
from rivercover_core.survey.logs import read_log
from rivercover_core.survey.report import report_track
from rivercover_core.survey.resume import plan_rest

CONGAREE = MASK_REACH  # the Congaree, or the stand-in without ../shared
# share of the plan's time the run lasts: on the stand-in 0.4 stops 7 m short of a pass's end, 0.42 inside one
STOP_AT = {"congaree_long": 0.4, STANDIN: 0.42}[MASK_REACH]


def stopped_run(plan, share: float, speed: float = 1.5):
    """A simulated run of the plan that stops after `share` of its duration."""
    run = simulate_run(plan, FlatBed(), speed=speed, gps_hz=2.0, sonar_hz=1.0)
    return stopped_after(run, share * plan.length / speed)


@pytest.fixture(scope="module")
def congaree_stopped(tmp_path_factory):
    plan = plan_of(CONGAREE, "mcover")
    path = str(tmp_path_factory.mktemp("resume") / "run.tlog")
    write_tlog(stopped_run(plan, STOP_AT), path)
    return plan, path


def rest_of(plan, log_path, **kw):
    channel = channel_of(CONGAREE)
    report = report_track(plan, read_log(log_path).track, channel.water)
    router = Router(PassGeometry(channel, plan.design.clearance, plan.design.max_deviation))
    return channel, plan_rest(plan, report, router, current_model(channel, CurrentOptions()), Vehicle(),
                              landing_points(channel, plan.start), **kw)


def test_rest_and_flown_part_cover_the_reach(congaree_stopped):
    plan, log_path = congaree_stopped
    channel, rest = rest_of(plan, log_path)
    flown = rest.summary(channel.water)
    assert 0.3 < flown["flown_coverage"] < 0.6  # the run stopped part way
    assert rest.union_coverage(channel.water) >= 0.96
    assert length_outside(rest.plan.path, channel.river.water) == 0.0
    # it starts where the log ends and ends at the launch, the only landing point
    assert np.allclose(rest.plan.path[0], rest.plan.start)
    assert np.hypot(*(np.asarray(rest.plan.start) - rest.report.track_xy[-1])) < 1.0
    assert np.allclose(rest.plan.path[-1], plan.start)
    # the rest is about the 60 % of the survey lines the run did not reach
    assert 0.5 * plan.survey_length < rest.plan.survey_length < 0.75 * plan.survey_length
    print(json.dumps(flown))
    from rivercover_core.views.render import plot_plan

    os.makedirs(ARTIFACTS, exist_ok=True)
    plot_plan(rest.plan, channel.river.water, os.path.join(ARTIFACTS, "resume_congaree.png"), reach=channel.water,
              marks=[("flown track", rest.report.track_xy[::10], ".k")])


def test_rest_begins_on_the_pass_the_run_was_on(congaree_stopped):
    plan, log_path = congaree_stopped
    _, rest = rest_of(plan, log_path)
    stopped_on = int(rest.report.pass_of_point[rest.report.pass_of_point >= 0][-1])
    assert rest.plan.passes[0].pass_id == stopped_on
    first = rest.plan.passes[0].coords[0]
    assert np.hypot(*(first - rest.report.track_xy[-1])) < 2 * plan.spacing


def test_a_complete_run_leaves_nothing_to_resume(tmp_path):
    plan = plan_of(CONGAREE, "mcover")
    path = str(tmp_path / "all.tlog")
    write_tlog(stopped_run(plan, 1.01), path)
    with pytest.raises(RiverCoverError, match="surveyed every pass of the plan"):
        rest_of(plan, path)


def test_min_seen_out_of_range_is_refused(congaree_stopped):
    with pytest.raises(RiverCoverError, match="--min-seen must be"):
        rest_of(*congaree_stopped, min_seen=1.5)


# ---------------------------------------------------------------- the command


def resume_args(tmp_path, plan, log_path, *extra):
    c = cases()[CONGAREE]
    saved = tmp_path / "plan.geojson"
    saved.write_text(json.dumps(plan_to_geojson(plan)))
    return ["resume", str(saved), "--log", log_path, "--water", shared_file(c["file"]),
            "--upstream={},{}".format(*c["upstream"]), "--downstream={},{}".format(*c["downstream"]), *extra]


def test_cli_writes_the_rest_mission(tmp_path, congaree_stopped):
    plan, log_path = congaree_stopped
    out = tmp_path / "rest" / "rest.waypoints"
    out.parent.mkdir()
    code, stdout, stderr = run_cli(*resume_args(tmp_path, plan, log_path, "-o", str(out),
                                                "--png", str(tmp_path / "rest" / "rest.png"), "--quiet"))
    assert code == 0, stderr
    summary = json.loads(stdout)
    assert summary["union_coverage"] >= 0.96 and summary["on_land_m"] == 0.0
    assert summary["end"] == pytest.approx(list(cases()[CONGAREE]["start"]), abs=1e-3)
    assert sorted(os.listdir(out.parent)) == ["rest.fence", "rest.png", "rest.rally", "rest.rivercover.geojson",
                                              "rest.waypoints"]
    lines = out.read_text().splitlines()
    assert lines[0] == "QGC WPL 110" and len(lines) > 20
    # its own fence round every waypoint of the rest, within the 84-item store
    (fence,) = summary["fences"]
    assert fence["fence"] == str(out.parent / "rest.fence") and fence["vertices"] <= 84
    rows = [line.split("\t") for line in lines[2:]]
    fence_rows = [line.split("\t") for line in (out.parent / "rest.fence").read_text().splitlines()[1:]]
    inclusion = shapely.Polygon([(float(r[9]), float(r[8])) for r in fence_rows if r[3] == "5001"])
    assert inclusion.contains(shapely.MultiPoint([(float(r[9]), float(r[8])) for r in rows if r[3] == "16"]))


@pytest.mark.parametrize("extra, message", [
    (["--start=-80.6600,33.7600"], "the resume start is on land"),
    (["--landing=-80.6600,33.7600"], "the landing point -80.660000,33.760000 is on land"),
    (["--min-seen", "2"], "argument --min-seen: '2' must be a share of a pass's swath in (0, 1]"),
])
def test_cli_bad_resume_input_is_one_line_exit_2_nothing_written(tmp_path, congaree_stopped, extra, message):
    plan, log_path = congaree_stopped
    out = tmp_path / "out"
    out.mkdir()
    code, stdout, stderr = run_cli(*resume_args(tmp_path, plan, log_path, "-o", str(out / "rest.plan"), *extra))
    assert code == 2 and stdout == ""
    assert len(stderr.strip().splitlines()) == 1 and message in stderr, stderr
    assert os.listdir(out) == []


def test_resume_from_the_mission_that_flew_needs_no_option_again(tmp_path):
    """The .plan a part flew carries its lines and the options it was planned with (the water, the ends, the
    landing point, the fence's margin): `resume PART.plan --log RUN -o REST` re-plans that part's unseen lines
    from where the log ends, ending at the landing point, within the margin, with no other option given."""
    c = cases()[CONGAREE]
    landing = {"congaree_long": "-80.659634,33.77282", STANDIN: "-70.670664,-7.945546"}[MASK_REACH]  # on the
    # centreline 0.6 km from the upstream end
    code, stdout, stderr = run_cli(
        "plan", shared_file(c["file"]), "--upstream={},{}".format(*c["upstream"]),
        "--downstream={},{}".format(*c["downstream"]), "--start={},{}".format(*c["start"]), "--spacing", str(c["spacing_m"]),
        "--method", "mcover", "--max-items", "400", "--landing", landing, "--fence-margin", "3",
        "-o", str(tmp_path / "m.plan"), "--quiet")
    assert code == 0, stderr
    parts = [p for p in json.loads(stdout)["files"] if p.endswith(".plan")]
    assert len(parts) == 2
    from rivercover_core.mission.flown_plan import load_plan

    part = load_plan(parts[0])
    assert part.origin.part == 1 and part.settings["landing"] == [list(map(float, landing.split(",")))]
    log_path = str(tmp_path / "run.tlog")
    write_tlog(stopped_run(part, 0.5), log_path)
    out = tmp_path / "rest"
    out.mkdir()
    code, stdout, stderr = run_cli("resume", parts[0], "--log", log_path, "-o", str(out / "rest.waypoints"), "--quiet")
    assert code == 0, stderr
    summary = json.loads(stdout)
    assert summary["on_land_m"] == 0.0 and summary["passes_left"] >= 1
    # the rest ends at the landing point the plan carried (nearer than the launch from part 1's far end)
    ends = [list(map(float, landing.split(","))), list(c["start"])]
    assert min(np.hypot(*np.subtract(summary["end"], e)) for e in ends) < 1e-3
    assert summary["fences"][0]["vertices"] <= 84
    rest = load_plan(str(out / "rest.waypoints"))  # the rest's own design, beside it
    assert rest.settings["fence_margin"] == 3.0 and rest.settings["water"] == os.path.abspath(shared_file(c["file"]))
    assert rest.settings["landing"] == [list(map(float, landing.split(",")))]


def test_resume_from_a_mission_of_another_planner_says_what_to_give(tmp_path, congaree_stopped):
    _, log_path = congaree_stopped
    mission = tmp_path / "other.waypoints"
    mission.write_text("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t33.75\t-80.64\t0\t1\n")
    code, stdout, stderr = run_cli("resume", str(mission), "--log", log_path, "-o", str(tmp_path / "rest.waypoints"))
    assert code == 2 and stdout == ""
    assert len(stderr.strip().splitlines()) == 1 and "carries no RiverCover plan" in stderr
    assert sorted(os.listdir(tmp_path)) == ["other.waypoints"]
