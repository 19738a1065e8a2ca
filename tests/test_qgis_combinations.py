"""The combination matrix through the QGIS algorithm (rivercover:plan in processing.run): the pairwise runs on
the Congaree and the synthetic river with islands, one per output format and method, give the CLI's outcome:
the same files, read back by their real readers, or one line naming the cause."""
from __future__ import annotations

import os

import pytest

import combinations as space
from conftest import MASK_REACH, SHARED_RIVERS, cases

pytestmark = pytest.mark.qgis

try:
    from qgis.core import QgsProcessingException
except ImportError as exc:  # pragma: no cover - depends on the machine
    pytest.skip(f"QGIS Python bindings are not importable ({exc})", allow_module_level=True)

from qgis_inprocess import run  # noqa: E402


def qgis_runs() -> list[dict]:
    """From the pairwise array: the first run of each output format and of each method on the two quick reaches."""
    chosen, formats, methods = [], set(), set()
    for combo in space.pairwise(space.factors()):
        if combo["reach"] not in ("congaree", "synth_islands"):
            continue
        if combo["output"] not in formats or combo["method"] not in methods:
            chosen.append(combo)
            formats.add(combo["output"])
            methods.add(combo["method"])
    return chosen


RUNS = qgis_runs()


@pytest.fixture(scope="module")
def quick_reaches(tmp_path_factory):
    found = {"congaree": space.real_reaches(SHARED_RIVERS, cases()[MASK_REACH])["congaree"],
             "synth_islands": space.synth_reach(str(tmp_path_factory.mktemp("synth_islands")))}
    return {name: space.with_landing(reach) for name, reach in found.items()}


@pytest.mark.parametrize("combo", RUNS, ids=[space.label(c) for c in RUNS])
def test_the_qgis_algorithm_gives_the_cli_outcome(combo, plugin, quick_reaches, tmp_path):
    reach = quick_reaches[combo["reach"]]
    cli_folder, qgis_folder = str(tmp_path / "cli"), str(tmp_path / "qgis")
    cli = space.run(combo, reach, cli_folder)
    os.makedirs(qgis_folder)
    params = space.qgis_params_of(combo, reach, os.path.join(qgis_folder, "survey" + combo["output"]))
    try:
        results = run("plan", params)
    except QgsProcessingException as exc:
        message = str(exc).strip()
        assert cli.code == 2, f"QGIS refused what the CLI planned: {message}"
        assert len(message.splitlines()) == 1 and "Traceback" not in message, message
        assert os.listdir(qgis_folder) == []
        return
    assert cli.code == 0, f"QGIS planned what the CLI refused: {cli.message}"
    files = results["MISSION_FILES"].split(";")
    assert sorted(os.path.basename(f) for f in files) == sorted(os.path.basename(f) for f in cli.summary["files"])
    assert sorted(os.listdir(qgis_folder)) == sorted(os.path.basename(f) for f in files)
    qgis = space.Outcome(combo, 0, "", 0.0, {**cli.summary, "files": files})
    space.check_run(qgis, reach, qgis_folder)
    assert results["SURVEY_TIME_S"] == pytest.approx(cli.summary["time_s"], rel=1e-9)
