"""Wall time and peak memory of each pipeline stage on the real reaches (prints a markdown table).

Each reach runs in a fresh process, so the peak resident memory is its own. Not a test: the
targets (the 517 km Jurua channel in 30 s / 2 GB, the whole Congaree plan in 1 s after imports,
the 517 km plan in 60 s / 2 GB) are read off the table, never asserted.
"""
from __future__ import annotations

import json
import os
import platform
import resource
import sys
import tempfile
import time

from fresh_process import print_table_head, row_in_fresh_process, served_or_skipped

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(ROOT, "..", "shared", "rivers"))
CASES = ["congaree_long", "jurua_2017_30km", "tarauaca_2017_20km", "jurua_2017_full"]
STAGES = ["ingest", "channel", "segments", "plan", "export", "total"]


def peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_case(name: str, method: str) -> dict:
    sys.path.insert(0, ROOT)
    from rivercover_core.model.channel import build_channel
    from rivercover_core.mission import write_output
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.river import load_river
    from rivercover_core.model.segments import meander_segments, width_clusters

    case = json.load(open(os.path.join(RIVERS, "cases.json")))[name]
    out, t_all = {}, time.perf_counter()

    def stage(label, fn):
        t = time.perf_counter()
        value = fn()
        out[label] = (time.perf_counter() - t, peak_mb())
        return value

    river = stage("ingest", lambda: load_river(os.path.join(RIVERS, case["file"])))
    channel = stage("channel", lambda: build_channel(river, case["upstream"], case["downstream"]))
    stage("segments", lambda: (width_clusters(channel, case["spacing_m"]), meander_segments(channel)))
    plan = stage("plan", lambda: make_plan(channel, method, case["spacing_m"], start_lonlat=case.get("start")))
    with tempfile.TemporaryDirectory() as tmp:
        files = stage("export", lambda: write_output(plan, os.path.join(tmp, "mission.waypoints")))
    out["total"] = (time.perf_counter() - t_all, peak_mb())
    out["_facts"] = {"reach_km": channel.length / 1000, "path_km": plan.length / 1000, "missions": len(files),
                     "stations": len(channel.s)}
    return out


def main() -> int:
    if served_or_skipped(run_case, RIVERS, __file__):
        return 0
    method = os.environ.get("RIVERCOVER_BENCH_METHOD", "lmcover")
    print_table_head(f"### Pipeline stages ({method}), {platform.processor() or platform.machine()}, "
                     f"{os.cpu_count()} cores, Python {platform.python_version()}",
                     ["reach", "reach km", "path km"] + [f"{s} s / MB" for s in STAGES])
    for name in CASES:
        r = row_in_fresh_process(__file__, name, method)
        if "error" in r:
            print(f"| {name} | failed: {r['error']} |")
            continue
        f = r["_facts"]
        cells = " | ".join(f"{r[s][0]:.2f} / {r[s][1]:.0f}" for s in STAGES)
        print(f"| {name} | {f['reach_km']:.1f} | {f['path_km']:.1f} | {cells} |")
    print("\nMB is the process's peak resident memory after the stage (imports included).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
