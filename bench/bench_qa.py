"""QA benchmark: 10 million multibeam soundings through `rivercover qa` (a fresh process each), as a lon/lat
CSV and as a LAZ point cloud, on the Congaree at IHO S-44 (2020) Special (0.5 m nodes, 1.6 M of them).

The soundings are the simulated Special survey of tests/simulated_multibeam.py (120 degrees, 96 beams at
5 Hz, two dropouts and a drifted stretch), its first 10,000,000. Prints per source the file's size, the
wall time and the peak memory of the qa process (its maximum resident set), the verdict and the holidays.
Targets (issue 26): at most 2 GB and a few minutes on 2 cores.
Measured at the merge of main (2 cores, load about 4): lon/lat CSV (310 MB) 26.2 s, 723 MB peak; LAZ (23 MB)
21.7 s, 734 MB peak (1,048 / 1,060 MB at 065a06a, before the GeoTIFF was written by windows). Not a test: run it by hand,
`.venv/bin/python bench/bench_qa.py [--soundings N] [--keep DIR]`.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tests"))


# a fresh process that runs the command and reports its peak resident set (kB), so each row's peak is its own
MEASURED = ("import resource, subprocess, sys; p = subprocess.run(sys.argv[1:]); "
            "sys.stderr.write('\\nmaxrss %d\\n' % resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss); "
            "sys.exit(p.returncode)")


def rivercover_qa(path: str, folder: str, reach: list[str], depth: str) -> tuple[float, float, dict]:
    """(wall s, peak MB, summary) of one `rivercover qa` process."""
    exe = os.path.join(os.path.dirname(sys.executable), "rivercover")
    cmd = [exe, "qa", path, *reach, "--standard", "special", "--depth-raster", depth, "--min-depth", "1.5",
           "-o", os.path.join(folder, "qa.tif"), "--holidays", os.path.join(folder, "holidays.geojson"),
           "--report", os.path.join(folder, "report.html"), "-q"]
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", MEASURED, *cmd], capture_output=True, text=True,
                          env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        raise SystemExit(f"rivercover qa failed: {proc.stderr}")
    peak_kb = int(proc.stderr.strip().splitlines()[-1].split()[-1])
    return wall, peak_kb / 1024.0, json.loads(proc.stdout)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--soundings", type=int, default=10_000_000)
    parser.add_argument("--keep", help="write the files here and keep them")
    args = parser.parse_args()

    import simulated_multibeam as sm
    from conftest import cases, shared_file

    c = cases()["congaree_long"]
    reach = ["--water", shared_file(c["file"]), f"--upstream={c['upstream'][0]},{c['upstream'][1]}",
             f"--downstream={c['downstream'][0]},{c['downstream'][1]}"]
    t = time.perf_counter()
    run = sm.congaree_run()
    soundings = run.soundings[: args.soundings]
    print(f"simulated survey: {len(run.soundings):,} soundings in {time.perf_counter() - t:.0f} s; using {len(soundings):,}")
    folder = args.keep or tempfile.mkdtemp(prefix="bench_qa_")
    os.makedirs(folder, exist_ok=True)
    files = {}
    t = time.perf_counter()
    files["lon/lat CSV"] = sm.write_lonlat_csv(soundings, os.path.join(folder, "survey.csv"), run.plan.epsg)
    files["LAZ"] = sm.write_laz(soundings, os.path.join(folder, "survey.laz"), run.plan.epsg)
    print(f"written in {time.perf_counter() - t:.0f} s to {folder}\n")
    print(f"| source | file MB | soundings | wall s | peak MB | verdict | holidays | holiday m2 |")
    print(f"|---|---|---|---|---|---|---|---|")
    for name, path in files.items():
        wall, peak, s = rivercover_qa(path, folder, reach, shared_file(sm.DEPTH_FILE))
        print(f"| {name} | {os.path.getsize(path) / 1e6:.0f} | {s['soundings']:,} | {wall:.1f} | {peak:.0f} | "
              f"{'PASS' if s['pass'] else 'FAIL'} | {s['holidays']['count']} | {s['holidays']['area_m2']:,.0f} |",
              flush=True)
    if not args.keep:
        for path in os.listdir(folder):
            os.unlink(os.path.join(folder, path))
        os.rmdir(folder)
    return 0


if __name__ == "__main__":
    sys.exit(main())
