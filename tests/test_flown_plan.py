"""`report` and `simulate` given the mission that flew (.waypoints, .plan) instead of the saved plan."""
from __future__ import annotations

import json

import numpy as np
import pytest

from rivercover_core.cli import main
from rivercover_core.model.plan import SURVEY, plan_to_geojson
from rivercover_core.errors import RiverCoverError
from rivercover_core.mission import write_output
from rivercover_core.mission.flown_plan import load_plan
from rivercover_core.mission.upload import load_mission

from simulated_survey import SIGMA, SPEED, noisy_survey


@pytest.fixture(scope="module")
def flown(tmp_path_factory):
    """The plan, its missions (one speed; survey 1.5 and transit 2.5 m/s) and the noisy run's log."""
    folder = tmp_path_factory.mktemp("flown")
    _reach, plan, _run, tlog = noisy_survey(folder)
    write_output(plan, str(folder / "one_speed.waypoints"), speed=SPEED)
    write_output(plan, str(folder / "two_speeds.plan"), speed=SPEED, transit_speed=2.5)
    write_output(plan, str(folder / "ours.plan"), speed=SPEED)
    (folder / "plan.geojson").write_text(json.dumps(plan_to_geojson(plan)))
    # the first two as another planner writes them: without the plan a RiverCover mission carries
    (folder / "one_speed.rivercover.geojson").unlink()
    doc = json.loads((folder / "two_speeds.plan").read_text())
    del doc["rivercover"]
    (folder / "two_speeds.plan").write_text(json.dumps(doc))
    assert tlog == str(folder / "run.tlog")
    return plan, folder


def test_a_rivercover_mission_gives_back_the_plan_it_carries(flown):
    """What `plan` wrote carries its lines as flown (thinned) and the options it was planned with: no spacing
    needs to be given, and every pass keeps its number and direction."""
    plan, folder = flown
    mission = load_plan(str(folder / "ours.plan"))
    assert [(leg.kind, leg.pass_id, leg.direction) for leg in mission.legs] == \
        [(leg.kind, leg.pass_id, leg.direction) for leg in plan.legs]
    assert mission.spacing == plan.spacing and mission.method == plan.method
    assert mission.length == pytest.approx(plan.length, rel=1e-3)


def test_a_mission_with_a_transit_speed_gives_back_the_survey_passes(flown):
    plan, folder = flown
    mission = load_plan(str(folder / "two_speeds.plan"), spacing=plan.spacing)
    assert len(mission.passes) == len(plan.passes)  # transits may be cut at their turns, passes are not
    assert mission.length == pytest.approx(plan.length, rel=1e-3)
    assert mission.survey_length == pytest.approx(plan.survey_length, rel=1e-3)  # thinned to 1 m
    for mine, theirs in zip(mission.passes, plan.passes):
        np.testing.assert_allclose(mine.coords[[0, -1]], theirs.coords[[0, -1]], atol=0.05)
    assert mission.closed and mission.epsg == plan.epsg and mission.spacing == plan.spacing


def test_a_one_speed_mission_is_cut_into_legs_at_its_turns(flown):
    plan, folder = flown
    mission = load_plan(str(folder / "one_speed.waypoints"), spacing=plan.spacing)
    assert {leg.kind for leg in mission.legs} == {SURVEY}
    assert mission.length == pytest.approx(plan.length, rel=1e-3)  # thinned to 1 m
    # every planned pass lies in one leg of the mission (within the 1 m thinning): the route turns at its
    # ends, unless a transit runs on almost straight (from the launch point into the first pass)
    for leg in plan.passes:
        assert sum(m.line.buffer(1.01).contains(leg.line) for m in mission.legs) == 1
    assert len(plan.passes) < len(mission.legs) < len(plan.legs)


@pytest.mark.parametrize("mission", ["two_speeds.plan", "one_speed.waypoints"])
def test_report_of_the_mission_that_flew(flown, mission, capsys):
    plan, folder = flown
    assert main(["report", str(folder / "run.tlog"), "--plan", str(folder / "plan.geojson"),
                 "-o", str(folder / "saved.geojson"), "-q"]) == 0
    saved = json.loads(capsys.readouterr().out)
    out = folder / f"{mission}.report.geojson"
    assert main(["report", str(folder / "run.tlog"), "--plan", str(folder / mission), "--spacing",
                 str(plan.spacing), "-o", str(out), "-q"]) == 0
    flown_summary = json.loads(capsys.readouterr().out)
    expected = load_plan(str(folder / mission), spacing=plan.spacing)
    assert flown_summary["passes_planned"] == len(expected.passes)
    assert flown_summary["passes_flown"] == flown_summary["passes_planned"]
    assert flown_summary["coverage"] == pytest.approx(saved["coverage"], abs=0.005)
    assert flown_summary["cross_track_mean_abs_m"] == pytest.approx(SIGMA * np.sqrt(2 / np.pi), rel=0.15)


def test_simulate_a_mission_file_as_the_saved_plan(capsys):
    from conftest import MASK_REACH, cases, plan_of, shared_file

    c = cases()[MASK_REACH]
    plan = plan_of(MASK_REACH, "mcover")
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        write_output(plan, f"{folder}/plan.geojson")
        write_output(plan, f"{folder}/mission.plan", max_items=5000, transit_speed=2.5)
        ends = ["--water", shared_file(c["file"]), "--upstream", "{},{}".format(*c["upstream"]),
                "--downstream", "{},{}".format(*c["downstream"])]
        assert main(["simulate", f"{folder}/plan.geojson", *ends]) == 0
        saved = json.loads(capsys.readouterr().out)
        assert main(["simulate", f"{folder}/mission.plan", "--spacing", str(c["spacing_m"]), *ends]) == 0
        mission = json.loads(capsys.readouterr().out)
        assert main(["simulate", f"{folder}/mission.plan", *ends]) == 0  # it carries its plan and spacing
        carried = json.loads(capsys.readouterr().out)
        assert carried["time_s"] == pytest.approx(mission["time_s"], rel=0.01)
        doc = json.load(open(f"{folder}/mission.plan"))
        del doc["rivercover"]  # as another planner writes it
        json.dump(doc, open(f"{folder}/other.plan", "w"))
        assert main(["simulate", f"{folder}/other.plan", *ends]) == 2
        assert "carries no line spacing; give the spacing" in capsys.readouterr().err
    assert mission["length_m"] == pytest.approx(saved["length_m"], rel=1e-3)  # the route thinned to 1 m
    assert mission["survey_length_m"] == pytest.approx(saved["survey_length_m"], rel=1e-3)
    assert mission["time_s"] == pytest.approx(saved["time_s"], rel=0.01)
    assert mission["coverage"] == pytest.approx(saved["coverage"], abs=0.002)


def test_mission_files_that_are_no_route_are_refused(tmp_path):
    from rivercover_core.mission.items import home_item, speed_item
    from rivercover_core.mission.waypoints import format_waypoints

    path = tmp_path / "home_only.waypoints"
    path.write_text(format_waypoints([home_item(33.75, -80.65), speed_item(1.5)]))
    with pytest.raises(RiverCoverError, match="fewer than two distinct waypoints"):
        load_plan(str(path), spacing=28)
    with pytest.raises(RiverCoverError, match="positive line spacing"):
        load_plan(str(path), spacing=-1)
    assert load_mission(str(path))  # the file itself reads
