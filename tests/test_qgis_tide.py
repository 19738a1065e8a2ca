"""The tide options through QGIS (issue #28, Build 5), in this process (offscreen): rivercover:plan with a tide and
a start window (and with a current field over time) gives the CLI's start, end and survey time in its TIMING
output, names the start time in its log and in the message bar's line; bad tide input is one line and nothing is
written; the tide options' labels and help read in survey terms."""
from __future__ import annotations

import json
import os
import re

import pytest

pytestmark = pytest.mark.qgis

try:
    from qgis.core import QgsApplication, QgsProcessingContext, QgsProcessingException, QgsProcessingFeedback
except ImportError as exc:  # pragma: no cover - depends on the machine
    pytest.skip(f"QGIS Python bindings are not importable ({exc}); install python3-qgis (make qgis) and run "
                f"from a venv made with --system-site-packages", allow_module_level=True)

from conftest import NEEDS_RIVERS, cases, shared_file  # noqa: E402
from qgis_inprocess import plan_params  # noqa: E402

WINDOW = "2027-03-01T00:00Z/2027-03-01T12:25Z"
TIDE_NAMES = ("tide", "tide_constituents", "tide_celerity", "tide_decay", "start_time", "start_window", "tide_plan",
              "current_field")
CLI_FLAG = re.compile(r"(?<![\w-])(--[a-z][a-z0-9-]*|-o(?=[\s'\"]))")


class Log(QgsProcessingFeedback):
    """The feedback's lines as the Processing dialog's log shows them."""

    def __init__(self):
        super().__init__()
        self.lines = []

    def pushInfo(self, info):  # noqa: N802
        self.lines.append(info)
        super().pushInfo(info)


@pytest.fixture(scope="module")
def congaree(plugin):
    c = dict(cases()["congaree_long"])
    c["path"] = shared_file(c["file"])
    return c


def tide_params(c, tmp_path, **extra):
    return plan_params(c, tmp_path, METHOD="lcover", CURRENT_SPEED=0.3, TIDE=shared_file("tide_synthetic.csv"),
                       TIDE_CELERITY=8.0, TIDE_DECAY=0.2, START_WINDOW=WINDOW, **extra)


def run_plan(params):
    """The algorithm's processAlgorithm on this instance (run() works on a copy), so that the summary the desktop's
    message bar shows (postProcessAlgorithm) can be read."""
    alg = QgsApplication.processingRegistry().createAlgorithmById("rivercover:plan")
    context, log = QgsProcessingContext(), Log()
    ok, message = alg.checkParameterValues(params, context)
    assert ok, message
    results = alg.processAlgorithm(params, context, log)
    return alg, results, True, log


def cli_summary(c, tmp_path, *extra):
    from rivercover_core import cli

    out = str(tmp_path / "cli" / "m.waypoints")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    ll = lambda p: f"{p[0]},{p[1]}"  # noqa: E731
    import contextlib
    import io

    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        assert cli.main(["plan", c["path"], f"--upstream={ll(c['upstream'])}", f"--downstream={ll(c['downstream'])}",
                         f"--start={ll(c['start'])}", "--spacing", str(c["spacing_m"]), "--method", "lcover",
                         "--speed", "1.5", "--current-speed", "0.3", "-q", "-o", out, *extra]) == 0
    return json.loads(buffer.getvalue())


@NEEDS_RIVERS
def test_a_plan_under_the_tide_gives_the_clis_start_end_and_time_and_names_the_start(plugin, congaree, tmp_path):
    from qgis_plugin.plan_results import short_headline

    alg, results, ok, log = run_plan(tide_params(congaree, tmp_path))
    assert ok, log.lines
    timing = json.loads(results["TIMING"])
    assert {"start_time", "end_time", "time_s", "start_saving", "start_saving_s", "start_choice"} <= set(timing)
    cli = cli_summary(congaree, tmp_path, "--tide", shared_file("tide_synthetic.csv"), "--tide-celerity", "8",
                      "--tide-decay", "0.2", "--start-window", WINDOW)
    assert (timing["start_time"], timing["end_time"], timing["time_s"]) == (cli["start_time"], cli["end_time"],
                                                                             cli["time_s"])
    assert results["SURVEY_TIME_S"] == pytest.approx(timing["time_s"])
    # today's L-cover at 0.3 m/s (test_tide.py): best 4.88 h, late on the ebb; the worst start waits ~5 h
    assert 4.8 * 3600 < timing["time_s"] < 5.0 * 3600 and timing["start_saving_s"] > 4 * 3600
    assert timing["start_time"].startswith("2027-03-01T1")
    start = timing["start_time"]
    headline = next(line for line in log.lines if line.startswith("RiverCover lcover:"))
    assert f"from {start}" in headline and "saving" in headline, headline
    assert f"from {start}" in short_headline(alg.summary)  # the message bar's line
    assert os.path.exists(results["MISSION"])


@NEEDS_RIVERS
def test_a_plan_without_a_tide_has_no_timing(plugin, congaree, tmp_path):
    alg, results, ok, log = run_plan(plan_params(congaree, tmp_path, METHOD="lcover"))
    assert ok and results["TIMING"] == "" and " from 20" not in "\n".join(log.lines)


@NEEDS_RIVERS
def test_a_plan_through_a_current_field_in_qgis(plugin, congaree, tmp_path):
    """--current-field as CURRENT_FIELD: the start chosen in the window through the field, as the CLI's."""
    import numpy as np

    from conftest import channel_of
    from test_tide import tidal
    from test_tide_field import step_times, tide_sampler, utm_grid, write_tiffs

    ch = channel_of("congaree_long")
    transform, rows, cols, points = utm_grid(ch, 40.0)
    folder = write_tiffs(tmp_path / "field", tide_sampler(tidal(ch), points),
                         step_times("2027-03-01T06:00Z", "2027-03-01T20:00Z"), transform, rows, cols)
    window = "2027-03-01T08:00Z/2027-03-01T11:00Z"
    one_step = os.path.join(folder, "current_20270301T0600Z.tif")  # a file picker gives one of the steps
    alg, results, ok, log = run_plan(plan_params(congaree, tmp_path, METHOD="lcover", CURRENT_FIELD=one_step,
                                                 START_WINDOW=window))
    assert ok, log.lines
    timing = json.loads(results["TIMING"])
    cli = cli_summary(congaree, tmp_path, "--current-field", folder, "--start-window", window)
    assert (timing["start_time"], timing["time_s"]) == (cli["start_time"], cli["time_s"])
    assert np.isfinite(timing["time_s"]) and f"from {timing['start_time']}" in "\n".join(log.lines)


@NEEDS_RIVERS
@pytest.mark.parametrize("change, words", [
    ({"TIDE": "BACKWARDS"}, "the times do not increase at line 4"),
    ({"START_WINDOW": "2027-03-01T06:00Z/2027-03-01T05:00Z"}, "ends (2027-03-01T05:00:00Z) before it starts"),
    ({"START_WINDOW": "2027-03-09T00:00Z/2027-03-09T06:00Z"}, "is outside the tide series"),
    ({"TIDE": "SHORT", "START_WINDOW": None, "START_TIME": "2027-03-01T00:30Z"}, "takes about"),
    ({"START_WINDOW": "noon/midnight"}, "is not an ISO 8601 time"),
])
def test_bad_tide_input_is_one_line_and_nothing_is_written(plugin, congaree, tmp_path, change, words):
    backwards = tmp_path / "backwards.csv"
    backwards.write_text("time,speed_m_s\n2027-03-01T00:00Z,0.1\n2027-03-01T01:00Z,0.2\n2027-03-01T00:30Z,0.3\n")
    short = tmp_path / "short.csv"
    short.write_text("time,speed_m_s\n2027-03-01T00:00Z,0.1\n2027-03-01T02:00Z,0.2\n")
    files = {"BACKWARDS": str(backwards), "SHORT": str(short)}
    out = tmp_path / "out"
    out.mkdir()
    params = tide_params(congaree, out)
    for key, value in change.items():
        if value is None:
            params.pop(key, None)
        else:
            params[key] = files.get(value, value)
    import processing

    with pytest.raises(QgsProcessingException) as err:
        processing.run("rivercover:plan", params, feedback=QgsProcessingFeedback())
    text = str(err.value).strip()
    assert words in text and len(text.splitlines()) == 1 and "Traceback" not in text, text
    assert not CLI_FLAG.search(text), text  # in the dialog's words: the options by their labels
    assert os.listdir(out) == []


def test_the_tide_options_read_in_survey_terms(plugin):
    """Each tide option's label is the table's caption in a surveyor's words, and neither the label nor the
    help names a command-line flag (--tide is “Tidal stream at the downstream end (CSV)” (TIDE))."""
    from rivercover_core.options import PLAN, by_name

    alg = QgsApplication.processingRegistry().algorithmById("rivercover:plan")
    table = by_name(PLAN)
    for name in TIDE_NAMES:
        option, param = table[name], alg.parameterDefinition(name.upper())
        assert param is not None, name
        assert param.description() == option.caption and option.label, name
        assert "_" not in param.description() and not CLI_FLAG.search(param.description()), name
        assert not CLI_FLAG.search(param.help()), (name, param.help())
        assert param.flags() & param.FlagAdvanced if option.advanced else True
    assert "“Tidal stream at the downstream end (CSV)”" in alg.parameterDefinition("CURRENT_FIELD").help()
    assert "“Choose the start within (UTC, first/last)”" in alg.parameterDefinition("TIDE_PLAN").help()


@NEEDS_RIVERS
def test_sorties_and_mission_rows_under_the_tide_are_timed_from_their_own_start(plugin, congaree, tmp_path):
    """With an endurance, each sortie in SORTIES and each mission row in MISSIONS carries the start and end the
    tide gives it, flown back to back from the chosen start; the rows' times are the tide's, not the steady
    simulator's (which said 4 h 40 m under a headline of 4 h 57 m before)."""
    from rivercover_core.model.tide import parse_time

    alg, results, ok, log = run_plan(tide_params(congaree, tmp_path, ENDURANCE=150.0))
    assert ok, log.lines
    timing = json.loads(results["TIMING"])
    sorties = json.loads(results["SORTIES"])["sorties"]
    rows = json.loads(results["MISSIONS"])
    assert len(sorties) >= 3 and all({"start_time", "end_time", "tide_time_s"} <= set(s) for s in sorties)
    assert sorties[0]["start_time"] == timing["start_time"]
    for before, after in zip(sorties, sorties[1:]):
        assert after["start_time"] == before["end_time"]
    for k, s in enumerate(sorties, 1):  # a sortie's parts one after another from the sortie's start
        own = [r for r in rows if r["sortie"] == k]
        assert own[0]["start_time"] == s["start_time"]
        assert all(after["start_time"] == before["end_time"] for before, after in zip(own, own[1:]))
        assert parse_time(own[-1]["end_time"]) == pytest.approx(parse_time(s["end_time"]), abs=60.0)
    for row in rows:
        span = parse_time(row["end_time"]) - parse_time(row["start_time"])
        assert span == pytest.approx(row["time_s"], abs=1.0)
    by_sortie = {}
    for row in rows:
        by_sortie.setdefault(row["sortie"], []).append(row["time_s"])
    for k, s in enumerate(sorties, 1):
        assert sum(by_sortie[k]) == pytest.approx(s["tide_time_s"], rel=0.01)
