"""QGIS cancel promptness: seconds from feedback.cancel() to the plan algorithm stopping.

The 517 km Jurua (about 4 s for the channel and 13 s for the M-cover plan, no progress reported in
between) is planned through the QGIS plugin and cancelled at 0.8 s (the channel stage), at 5 s (the
planner) and, from the main thread, at 6 s while the plan runs in a worker thread as the algorithm
dialog runs it. A cancel lands between two Python bytecodes of the core, so inside one long C call
(scipy's Dijkstra over the reach) it waits for that call to return. tests/test_qgis_plugin.py checks
that a cancel stops the plan with "Cancelled by the user; nothing was written" and writes nothing;
this prints how soon. Not a test: `RIVERCOVER_RIVERS=/work/shared/rivers .venv/bin/python
bench/bench_qgis_cancel.py` (QGIS 3.22 Python bindings and the shared rivers needed).
"""
from __future__ import annotations

import os
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
QGIS_PLUGINS = "/usr/share/qgis/python/plugins"
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tests"))

from conftest import cases, shared_file  # noqa: E402


def start_plugin():
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from qgis.testing import start_app

    app = start_app()
    sys.path.append(QGIS_PLUGINS)
    from processing.core.Processing import Processing

    Processing.initialize()
    import qgis_plugin

    plugin = qgis_plugin.classFactory(None)
    plugin.initProcessing()
    return app, plugin


def plan_params(case: dict, folder: str) -> dict:
    def point(lonlat):
        return f"{lonlat[0]},{lonlat[1]} [EPSG:4326]"

    return {"WATER": shared_file(case["file"]), "UPSTREAM": point(case["upstream"]),
            "DOWNSTREAM": point(case["downstream"]), "START": point(case["start"]), "SPACING": case["spacing_m"],
            "METHOD": "mcover", "MISSION": os.path.join(folder, "mission.waypoints"), "PASSES": "memory:",
            "WAYPOINTS": "memory:"}


def cancelled_run(params: dict, after: float, in_worker: bool) -> tuple[str, float, bool]:
    """(what the run ended with, seconds from the cancel to the end, whether it wrote nothing)."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingException, QgsProcessingFeedback

    feedback = QgsProcessingFeedback()
    outcome: dict = {}

    def work():
        try:
            processing.run("rivercover:plan", params, feedback=feedback, context=QgsProcessingContext())
            outcome["result"] = "finished"
        except QgsProcessingException as exc:
            outcome["result"] = str(exc)
        outcome["end"] = time.monotonic()

    stamp: list = []

    def cancel():
        stamp.append(time.monotonic())
        feedback.cancel()

    if in_worker:
        worker = threading.Thread(target=work)
        worker.start()
        time.sleep(after)
        cancel()
        worker.join()
    else:
        timer = threading.Timer(after, cancel)
        timer.start()
        work()
        timer.cancel()
    folder = os.path.dirname(params["MISSION"])
    return outcome["result"], (outcome["end"] - stamp[0]) if stamp else float("nan"), not os.listdir(folder)


def main() -> int:
    _app, plugin = start_plugin()
    case = dict(cases()["jurua_2017_full"])
    print("| run | cancel at (s) | cancel to stop (s) | ended with | wrote nothing |")
    print("|---|---:|---:|---|---|")
    for label, after, in_worker in (("plan, channel stage", 0.8, False), ("plan, planner", 5.0, False),
                                    ("plan in a worker thread", 6.0, True)):
        with tempfile.TemporaryDirectory() as folder:
            result, seconds, clean = cancelled_run(plan_params(case, folder), after, in_worker)
        print(f"| {label} | {after:g} | {seconds:.2f} | {result} | {'yes' if clean else 'NO'} |", flush=True)
    plugin.unload()
    return 0


if __name__ == "__main__":
    sys.exit(main())
