"""Depth-map benchmark: 100,000 soundings to a 2 m grid over a 5 km x 100 m meandering reach.

Prints a table of wall time per stage, peak memory (the process's maximum resident set) and the
map's errors. Target: 60 s and 4 GB on a 2-core machine. Not a test: run it by hand,
`.venv/bin/python bench/bench_depth.py [--soundings N] [--resolution M] [--blas-threads N]`.

--blas-threads sets OPENBLAS_NUM_THREADS before numpy loads: on a 2-core machine shared with other
busy processes, OpenBLAS's two threads contend for the cores and run several times slower than one.

Measured with --blas-threads 1 on 2 cores at a load average of 5.8 (other jobs running), main and
this version run alternately, twice each (seconds):

| stage                              | constant mean, Matern 5/2 | trend, waterline, Matern 3/2 |
| ---------------------------------- | ------------------------- | ---------------------------- |
| check soundings, frame (and banks) | 0.61 / 0.24               | 2.95 / 1.60                  |
| fit kernel                         | 6.93 / 3.60 (ML)          | 3.66 / 2.20 (REML)           |
| water's edge (bank variance)       | -                         | 2.18 / 1.53                  |
| predict 10% hold-out               | 2.20 / 1.73               | 2.44 / 2.30                  |
| predict grid (local GP)            | 19.23 / 11.93             | 13.29 / 16.29                |
| depth_map total                    | 29.8 / 17.9               | 25.2 / 24.4                  |
| map RMSE between the outer passes  | 0.017 m                   | 0.019 m                      |
| map RMSE over all water            | 0.019 m                   | 0.059 m                      |

The last line: this reach's bed is 1 +- 0.5 m deep at its banks, varying along them (a wall, not
a shore), while the waterline is taken as a contour of the bed; the synthetic rivers of the tests
(a shore of 0.3 m) are where the map's error and its sd are checked against the truth.
"""
from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from dataclasses import dataclass

if "--blas-threads" in sys.argv[:-1]:  # must be set before numpy (OpenBLAS) loads
    os.environ["OPENBLAS_NUM_THREADS"] = sys.argv[sys.argv.index("--blas-threads") + 1]

import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
sys.path.insert(0, os.path.join(HERE, "..", "tests"))

from rivercover_core.survey import bathymetry as bm
from simulated_survey import SyntheticReach, make_reach  # noqa: E402


@dataclass(frozen=True)
class RoughReach(SyntheticReach):
    """The synthetic bed with dunes across the flow on top."""

    dune_wavelength: float = 60.0

    def depth_sn(self, s, n):
        s, n = np.asarray(s, float), np.asarray(n, float)
        dunes = 0.3 * np.sin(2 * np.pi * s / self.dune_wavelength) * np.cos(np.pi * n / self.width)
        return super().depth_sn(s, n) + dunes


def synthetic_soundings(reach, count: int, spacing: float, gps_sigma: float, depth_sigma: float, seed: int):
    """Soundings evenly along passes `spacing` apart across the reach, with GPS and sonar noise."""
    rng = np.random.default_rng(seed)
    offsets = -reach.width / 2 + spacing / 2 + spacing * np.arange(int(reach.width // spacing))
    per_pass = count // len(offsets)
    s = np.tile(np.linspace(5.0, reach.length - 5.0, per_pass), len(offsets))
    n = np.repeat(offsets, per_pass)
    true_xy = reach.to_xy(s, n)
    depth = reach.depth_sn(s, n) + rng.normal(0.0, depth_sigma, len(s))
    logged_xy = true_xy + rng.normal(0.0, gps_sigma, true_xy.shape)
    return logged_xy, depth


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # Linux: kB


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--soundings", type=int, default=100_000)
    ap.add_argument("--resolution", type=float, default=2.0)
    ap.add_argument("--length", type=float, default=5000.0)
    ap.add_argument("--width", type=float, default=100.0)
    ap.add_argument("--blas-threads", type=int, metavar="N", help="OpenBLAS threads (default: its own choice)")
    ap.add_argument("--bedforms", type=float, default=0.0,
                    help="add dunes of this wavelength (m) and 0.3 m amplitude, a rougher bed (shorter length scales)")
    args = ap.parse_args()

    rows = []
    t0 = time.perf_counter()
    reach = make_reach(length=args.length, width=args.width, amplitude=150.0, wavelength=1500.0)
    if args.bedforms:
        reach = RoughReach(xy=reach.xy, width=reach.width, epsg=reach.epsg, dune_wavelength=args.bedforms)
    xy, depth = synthetic_soundings(reach, args.soundings, spacing=10.0, gps_sigma=0.8, depth_sigma=0.15, seed=3)
    rows.append(("make reach and soundings", time.perf_counter() - t0))

    stages = {"checking": "check soundings, (s, n) frame", "fitting": "fit kernel (REML)",
              "weighing": "water's edge (bank variance)",
              "predicting": "predict 10% hold-out", "laying": "grid cells and their (s, n)",
              "depth block": "predict grid (local GP)"}
    marks = []  # (time, stage) at the first message of each stage

    def progress(fraction, message):
        stage = next((label for prefix, label in stages.items() if message.startswith(prefix)), None)
        if stage and (not marks or marks[-1][1] != stage):
            marks.append((time.perf_counter(), stage))

    t1 = time.perf_counter()
    dmap = bm.depth_map(xy, depth, reach.water, reach.epsg, to_sn=reach.to_sn, resolution=args.resolution,
                        progress=progress)
    t_map = time.perf_counter() - t1
    ends = [t for t, _ in marks[1:]] + [t1 + t_map]
    rows.extend((f"  {stage}", end - start) for (start, stage), end in zip(marks, ends))
    rows.append(("depth_map total", t_map))
    with tempfile.TemporaryDirectory() as tmp:
        t2 = time.perf_counter()
        bm.write_depth_geotiff(dmap, os.path.join(tmp, "depth.tif"))
        rows.append(("write GeoTIFF", time.perf_counter() - t2))
    total = time.perf_counter() - t0

    # error of the map against the true bed at the water cells
    rr, cc = np.nonzero(np.isfinite(dmap.mean))
    a = dmap.transform
    centres = np.column_stack([a.c + (cc + 0.5) * a.a, a.f + (rr + 0.5) * a.e])
    truth = reach.depth_at(centres)
    inside = np.abs(reach.to_sn(centres)[1]) <= reach.width / 2 - 10.0  # between the outer passes
    err = dmap.mean[rr, cc] - truth

    s = dmap.summary()
    print(f"depth benchmark: {args.soundings:,} soundings, {args.length / 1000:g} km x {args.width:g} m reach, "
          f"{args.resolution:g} m grid ({s['rows']} x {s['cols']}, {s['water_cells']:,} water cells), "
          f"{os.cpu_count()} cores, OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}, "
          f"load average {os.getloadavg()[0]:.1f} at the end")
    print(f"{'stage':<40}{'seconds':>10}")
    for name, sec in rows:
        print(f"{name:<40}{sec:>10.2f}")
    print(f"{'total wall time':<40}{total:>10.2f}")
    print(f"{'peak memory (max RSS, MB)':<40}{peak_rss_mb():>10.0f}")
    k = dmap.kernel
    print(f"kernel: along {k.length_along:.1f} m, across {k.length_across:.1f} m, "
          f"signal sd {np.sqrt(k.variance):.3f} m, noise sd {np.sqrt(k.noise):.3f} m, "
          f"bank sd {np.sqrt(k.bank_variance or 0.0):.3f} m ({s['waterline_points']} waterline points)")
    print(f"hold-out RMSE {dmap.holdout_rmse:.3f} m over {dmap.holdout_count:,} soundings "
          f"(injected sonar noise 0.150 m, GPS 0.8 m); z RMS {dmap.holdout_z_rms:.2f}")
    sd = dmap.std[rr, cc]
    print(f"map vs true bed: RMSE {np.sqrt(np.mean(err[inside] ** 2)):.3f} m between the outer passes, "
          f"{np.sqrt(np.mean(err ** 2)):.3f} m over all water; median std {s['std_median_m']} m; "
          f"within 2 std {np.mean(np.abs(err) <= 2 * sd):.1%} of the cells")
    verdict = "PASS" if total <= 60 and peak_rss_mb() <= 4096 else "OVER TARGET"
    print(f"target 60 s and 4096 MB: {verdict}")


if __name__ == "__main__":
    main()
