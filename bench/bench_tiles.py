"""A reach inside a tile of a global water product: time and peak memory beside the same reach cut small.

Tiles of 40,000 x 40,000 and 60,000 x 60,000 pixels are built in a temporary folder as sparse, tiled,
deflated GeoTIFFs (only the blocks holding water are written): the Congaree mask embedded with its own
pixel grid, and the 517 km Jurua rasterised at 0.0001 degree (about 11 m). Each plan runs in a fresh
process, so its peak resident memory (imports included) is its own; time is load + channel + plan.
Not a test: read the table (issue 17 asks the Congaree in the 60k tile for the same path within 0.1%,
the same coverage, under 2 GB and within 3 times the small mask's time).
"""
from __future__ import annotations

import json
import os
import resource
import sys
import tempfile
import time

from fresh_process import print_table_head, row_in_fresh_process, served_or_skipped

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RIVERS = os.environ.get("RIVERCOVER_RIVERS", os.path.join(ROOT, "..", "shared", "rivers"))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tests"))
METHOD = os.environ.get("RIVERCOVER_BENCH_METHOD", "mcover")
JURUA_PIXEL_DEG = 0.0001
SIZES = (40_000, 60_000)


def plan_case(water: str, case_name: str) -> dict:
    """Load, channel and plan one reach from `water` (in this process); the numbers of the table."""
    from rivercover_core.coverage.planners import make_plan
    from rivercover_core.geo.river import load_river
    from rivercover_core.geo.window import ReachPoints
    from rivercover_core.model.channel import build_channel
    from rivercover_core.objectives.swath import reach_coverage

    case = json.load(open(os.path.join(RIVERS, "cases.json")))[case_name]
    t = time.perf_counter()
    around = ReachPoints(ends=(tuple(case["upstream"]), tuple(case["downstream"])), others=(tuple(case["start"]),))
    river = load_river(water, around=around)
    channel = build_channel(river, case["upstream"], case["downstream"])
    plan = make_plan(channel, METHOD, case["spacing_m"], start_lonlat=case["start"])
    seconds = time.perf_counter() - t
    w = river.window
    return {"seconds": seconds, "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
            "path_m": plan.length, "reach_m": channel.length, "box": [w.col, w.row, w.width, w.height], "coverage": reach_coverage(plan.path, channel.water, case["spacing_m"]), "window": f"{w.width:,} x {w.height:,}",
            "notes": len(river.warnings)}


def build_congaree(folder: str, size: int) -> str:
    from tiles import embed_mask

    path = os.path.join(folder, f"congaree_{size}.tif")
    embed_mask(os.path.join(RIVERS, "congaree_long_mask.tif"), path, size)
    return path


def jurua_lonlat(name: str):
    from rivercover_core.geo.river import load_river
    import shapely

    river = load_river(os.path.join(RIVERS, name))
    return shapely.transform(river.water, lambda xy: river.to_lonlat(xy))


def build_jurua(folder: str, size: int, full) -> str:
    from tiles import rasterize_into_tile

    path = os.path.join(folder, f"jurua_{size}.tif")
    rasterize_into_tile(full, path, size, JURUA_PIXEL_DEG)
    return path


def build_jurua_small(folder: str) -> str:
    """The 30 km reach's own polygon rasterised on the same 0.0001 degree grid, cut to it."""
    from tiles import rasterize_into_tile

    reach = jurua_lonlat("jurua_2017_30km.geojson")
    x0, y0, x1, y1 = reach.bounds
    size = int(max(x1 - x0, y1 - y0) / JURUA_PIXEL_DEG) + 20
    path = os.path.join(folder, "jurua_30km_small.tif")
    rasterize_into_tile(reach, path, size, JURUA_PIXEL_DEG, at=(0.0, 0.0))
    return path


def cut_window(tile: str, box, folder: str) -> str:
    """The window a plan read from `tile`, written as a small GeoTIFF of its own."""
    import rasterio
    from rasterio.windows import Window

    path = os.path.join(folder, "window_cut.tif")
    with rasterio.open(tile) as src:
        win = Window(*box)
        profile = dict(src.profile, width=win.width, height=win.height, transform=src.window_transform(win))
        profile.pop("sparse_ok", None)
        with rasterio.open(path, "w", **profile) as dst:
            dst.write(src.read(1, window=win), 1)
    return path


def row(label: str, water: str, case_name: str, small: dict | None) -> dict:
    r = row_in_fresh_process(__file__, water, case_name)
    if "error" in r:
        print(f"| {label} | failed: {r['error']} |")
        return r
    disk = os.path.getsize(water) / 1024
    rel = "" if small is None else f"{(r['path_m'] / small['path_m'] - 1) * 100:+.3f}%"
    speed = "" if small is None else f"{r['seconds'] / small['seconds']:.2f}"
    print(f"| {label} | {disk:,.0f} | {r['window']} | {r['seconds']:.2f} | {r['peak_mb']:.0f} | "
          f"{r['reach_m'] / 1000:.3f} | {r['path_m'] / 1000:.3f} | {rel} | {r['coverage'] * 100:.2f}% | {speed} |", flush=True)
    return r


def main() -> int:
    if served_or_skipped(plan_case, RIVERS, __file__):
        return 0
    print_table_head(f"### A reach inside a water-product tile ({METHOD})",
                     ["water", "file KB", "window read px", "time s", "peak MB", "reach km", "path km",
                      "path vs small", "coverage", "time / small"])
    with tempfile.TemporaryDirectory(prefix="rivercover-tiles-") as folder:
        small = row("Congaree mask (615 x 491)", os.path.join(RIVERS, "congaree_long_mask.tif"), "congaree_long", None)
        for size in SIZES:
            row(f"Congaree in a {size:,} tile", build_congaree(folder, size), "congaree_long", small)
        full = jurua_lonlat("jurua_2017_full.geojson")
        small = row("Jurua 30 km rasterised, cut small", build_jurua_small(folder), "jurua_2017_30km", None)
        for size in SIZES:
            tile = build_jurua(folder, size, full)
            r = row(f"Jurua 517 km in a {size:,} tile", tile, "jurua_2017_30km", small)
        if "box" in r:
            row("Jurua: that tile's window cut small", cut_window(tile, r["box"], folder), "jurua_2017_30km", small)
    print("\nPeak MB is the process's resident peak, imports included. The Jurua tiles hold the whole 517 km "
          "river, so its water runs out of any window: the window stops at 16 times the reach's box and the "
          "plan is that of the river cut to the window (the small one is the 30 km reach's own polygon).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
