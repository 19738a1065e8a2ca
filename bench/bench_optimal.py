"""The optimal planner at scale against L-cover on the same reach (issue 16); prints a markdown table.

Reaches: every reach of ../shared/rivers/cases.json (the Colville delta between the ends of
tests/test_channel.py, 60 m spacing) and two synthetic analogues of the shapes issue 16 names:
`wide_islands` (a 400 m wide, 20 km river with 8 islands, as a UTM raster, 25 m spacing: 16 lanes)
and `narrow_fine` (a 25 m wide, 18.6 km river at 8 m spacing, as a UTM raster).
Each reach and method is planned in a fresh process, so its peak resident memory is its own
(imports and the channel model included). Plan s is make_plan's wall time, after the channel is built.
States: the largest number of search states of one piece; bound gap: how far the plan may be from the
best tour of the unnarrowed family (optimal's `bound_gap`, 0 where the search is exact).

Not a test: `.venv/bin/python bench/bench_optimal.py [--quick]` (--quick leaves out the 517 km Jurua
and the Colville delta). `--case NAME METHOD` runs one row and prints it as JSON.
"""
from __future__ import annotations

import time

STARTED = time.perf_counter()  # before the imports: the total is what a CLI run of `plan` waits, less writing

import json
import os
import resource
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(ROOT, "..", "shared", "rivers"))
COLVILLE = {"file": "colville_islands_mask.tif", "upstream": (-151.081570834995, 70.09346632569603),
            "downstream": (-150.68341794934338, 70.3761413143278), "spacing_m": 60}
SYNTHETIC = {
    "wide_islands": (dict(seed=5, length=20000.0, width=400.0, width_variation=0.15, islands=8,
                          wavelength_widths=10.0, theta0=0.9), 20.0, 25.0),
    "narrow_fine": (dict(seed=6, length=18600.0, width=25.0, width_variation=0.2, theta0=1.1), 1.25, 8.0),
}
REAL = ["congaree_long", "jurua_2017_30km", "tarauaca_2017_20km", "jurua_2017_full", "colville_islands"]
QUICK_SKIP = {"jurua_2017_full", "colville_islands"}
METHODS = ["lcover", "optimal"]


def synthetic_case(name: str, folder: str) -> dict:
    """The analogue written as a UTM mask raster (the ragged edges of a classified image)."""
    import rasterio

    from rivercover_core.geo.synth import SynthParams, make_synth, mask_raster

    params, pixel, spacing = SYNTHETIC[name]
    synth = make_synth(SynthParams(**params))
    mask, transform, crs = mask_raster(synth, pixel=pixel)
    path = os.path.join(folder, f"{name}.tif")
    with rasterio.open(path, "w", driver="GTiff", height=mask.shape[0], width=mask.shape[1], count=1,
                       dtype="uint8", crs=crs, transform=transform, compress="deflate") as ds:
        ds.write(mask, 1)
    return {"file": path, "upstream": synth.upstream, "downstream": synth.downstream, "start": synth.downstream,
            "spacing_m": spacing}


def case_of(name: str, folder: str) -> dict:
    if name in SYNTHETIC:
        return synthetic_case(name, folder)
    if name == "colville_islands":
        return {**COLVILLE, "file": os.path.join(RIVERS, COLVILLE["file"])}
    case = json.load(open(os.path.join(RIVERS, "cases.json")))[name]
    return {**case, "file": os.path.join(RIVERS, case["file"])}


def run_case(name: str, method: str) -> dict:
    from rivercover_core.model.plan import Search
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.river import load_river
    from rivercover_core.model.channel import build_channel
    from rivercover_core.model.currents import GeometricCurrent
    from rivercover_core.model.vehicle import Vehicle
    from rivercover_core.objectives.summary import summary

    with tempfile.TemporaryDirectory() as tmp:
        case = case_of(name, tmp)
        channel = build_channel(load_river(case["file"]), case["upstream"], case["downstream"])
    current, vehicle = GeometricCurrent(channel), Vehicle(speed=1.5)
    started = time.perf_counter()
    plan = make_plan(channel, method, case["spacing_m"], start_lonlat=case.get("start"), current=current,
                     vehicle=vehicle)
    seconds = time.perf_counter() - started
    total = time.perf_counter() - STARTED
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    out = summary(plan, channel, current, vehicle)
    search = plan.details.search if isinstance(plan.details, Search) else {}
    return {"reach_km": channel.length / 1000, "width_m": channel.median_width, "plan_s": seconds, "total_s": total, "peak_mb": peak,
            "time_s": out["time_s"], "coverage": out["coverage"], "passes": out["passes"],
            "states": search.get("states_max"), "bound_gap": search.get("bound_gap"),
            "narrowed": search.get("narrowed")}


def row_of(name: str, method: str) -> dict | str:
    proc = subprocess.run([sys.executable, __file__, "--case", name, method], capture_output=True, text=True)
    if proc.returncode != 0:
        return proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else "failed"
    return json.loads(proc.stdout.strip().splitlines()[-1])


def hours(seconds) -> str:
    return "-" if seconds is None else f"{int(seconds // 3600)} h {int(seconds % 3600 // 60):02d} m"


def main() -> int:
    if len(sys.argv) > 3 and sys.argv[1] == "--case":
        print(json.dumps(run_case(sys.argv[2], sys.argv[3])))
        return 0
    names = list(SYNTHETIC)
    if os.path.exists(os.path.join(RIVERS, "cases.json")):
        names = REAL + names
    if "--quick" in sys.argv:
        names = [n for n in names if n not in QUICK_SKIP]
    print("### Optimal against L-cover, planned in the same run\n")
    print("| reach | km | width m | method | plan s | total s | peak MB | states | bound gap | survey time | coverage "
          "| plan / L-cover | total / L-cover |")
    print("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name in names:
        rows = {m: row_of(name, m) for m in METHODS}
        base = rows["lcover"] if isinstance(rows["lcover"], dict) else None
        for method, r in rows.items():
            if isinstance(r, str):
                print(f"| {name} | | | {method} | failed: {r} | | | | | | | | |")
                continue
            gap = "-" if r["bound_gap"] is None else f"{100 * r['bound_gap']:.2f}%"
            ratios = " | ".join(f"{r[key] / base[key]:.2f}" if base else "-" for key in ("plan_s", "total_s"))
            print(f"| {name} | {r['reach_km']:.1f} | {r['width_m']:.0f} | {method} | {r['plan_s']:.2f} | "
                  f"{r['total_s']:.2f} | {r['peak_mb']:.0f} | {r['states'] or '-'} | {gap} | {hours(r['time_s'])} | "
                  f"{100 * r['coverage']:.2f}% | {ratios} |", flush=True)
    print("\nPlan s: make_plan alone; total s: the process from before its imports to the plan (imports, ingest, "
          "channel model, plan; what `rivercover plan` waits, less writing). States: the most search states of one "
          "piece; bound gap: (plan time - lower bound) / lower bound, no tour of optimal's family being faster "
          "than the bound.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
