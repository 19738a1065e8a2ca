"""Why M-cover is not faster than L-cover under the geometric current (issue #4): where the time goes.

Two markdown tables:
1. the real reaches of ../shared/rivers/cases.json: for L-, M-, LM-cover and the optimal planner, the
   path, the survey driven upstream, the mean current against the boat on those upstream legs and
   with it on the downstream ones (the component along the direction of travel, m/s), and the time
   relative to L-cover;
2. constant-width synthetic meanders (Kinoshita, 100 m wide, 5 km, spacing 28 m, so every method
   drives four passes) over meander wavelength x amplitude: bend tightness R/W, mean |e| (the IPS
   bank excess), the phase lag of the bend flow behind the bend, M-cover's path and time relative to
   L-cover, and the mean currents against M-cover's upstream and L-cover's upstream legs;
3. the real reaches again, the plans fixed, under stronger and quicker bend flow: depth H, friction Cf
   and Gamma, with the relaxation length H / (2 Cf), the largest |e| and M- and LM-cover's time
   relative to L-cover (Gamma 10 is past the physical 2.5-3 of the IPS model; |e| clips at 0.9).

Reference scenario as in paper_table.py. Not a test: `.venv/bin/python bench/mcover_vs_lcover.py [--quick]`.
"""
from __future__ import annotations

import argparse
import itertools
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from paper_table import REFERENCE, RIVERS, VEHICLE_SPEED, channel_of, markdown  # noqa: E402
from rivercover_core.model.channel import build_channel  # noqa: E402
from rivercover_core.model.currents import GeometricCurrent  # noqa: E402
from rivercover_core.coverage.planners import make_plan  # noqa: E402
from rivercover_core.objectives.summary import summary  # noqa: E402
from rivercover_core.geo.synth import SynthParams, make_synth  # noqa: E402
from rivercover_core.model.vehicle import Vehicle  # noqa: E402

METHODS = ["lcover", "mcover", "lmcover", "optimal"]


def reach_rows(name: str, case: dict, vehicle: Vehicle) -> list[list[str]]:
    channel = channel_of(case)
    current = GeometricCurrent(channel, **REFERENCE)
    plans = {m: make_plan(channel, m, case["spacing_m"], start_lonlat=case["start"], current=current, vehicle=vehicle)
             for m in METHODS}
    out = {m: summary(p, channel, current, vehicle) for m, p in plans.items()}
    rows = []
    for method, plan in plans.items():
        up_km = sum(leg.length for leg in plan.passes if leg.direction == "up") / 1000.0
        rows.append([name, method, f"{plan.length / 1000:.1f}", f"{up_km:.1f}",
                     f"{out[method]['current_against_upstream_m_s']:.3f}",
                     f"{out[method]['current_with_downstream_m_s']:.3f}",
                     f"{out[method]['time_s'] / out['lcover']['time_s']:.3f}"])
    return rows


BEND_FLOWS = [(3.0, 0.006, 2.5), (3.0, 0.006, 5.0), (1.5, 0.01, 2.5), (1.5, 0.01, 5.0), (1.0, 0.01, 10.0)]


def bend_flow_rows(name: str, case: dict, vehicle: Vehicle) -> list[list[str]]:
    channel = channel_of(case)
    plans = {m: make_plan(channel, m, case["spacing_m"], start_lonlat=case["start"]) for m in ("lcover", "mcover", "lmcover")}
    rows = []
    for depth, friction, gamma in BEND_FLOWS:
        current = GeometricCurrent(channel, mean_speed=REFERENCE["mean_speed"], depth=depth, friction=friction, gamma=gamma)
        t = {m: summary(p, channel, current, vehicle)["time_s"] for m, p in plans.items()}
        rows.append([name, f"{depth:g}", f"{friction:g}", f"{gamma:g}", f"{current.relaxation_length:.0f}",
                     f"{np.max(np.abs(current.excess(channel.s))):.2f}",
                     f"{t['mcover'] / t['lcover']:.3f}", f"{t['lmcover'] / t['lcover']:.3f}"])
    return rows


def bend_lag_deg(wavelength: float, relaxation_length: float) -> float:
    """Phase by which the relaxed curvature <C> of a sine-generated meander trails C (first-order filter)."""
    return float(np.degrees(np.arctan(2 * np.pi * relaxation_length / wavelength)))


def synthetic_rows(quick: bool, vehicle: Vehicle) -> list[list[str]]:
    wavelengths = (8, 20) if quick else (8, 12, 20)
    amplitudes = (0.6, 1.4) if quick else (0.6, 1.0, 1.4)
    rows = []
    for wl, theta0 in itertools.product(wavelengths, amplitudes):
        synth = make_synth(SynthParams(seed=3, length=5000.0, width=100.0, width_variation=0.0,
                                       wavelength_widths=wl, theta0=theta0))
        channel = build_channel(synth.river, synth.upstream, synth.downstream)
        current = GeometricCurrent(channel, **REFERENCE)
        plans = {m: make_plan(channel, m, 28.0, start_lonlat=synth.downstream) for m in ("lcover", "mcover")}
        out = {m: summary(p, channel, current, vehicle) for m, p in plans.items()}
        radius = np.median(1.0 / np.maximum(np.abs(channel.curvature), 1e-9))
        rows.append([f"{wl}", f"{theta0:.1f}", f"{radius / channel.median_width:.1f}",
                     f"{np.mean(np.abs(current.excess(channel.s))):.2f}",
                     f"{bend_lag_deg(wl * 100.0, current.relaxation_length):.0f}",
                     f"{out['mcover']['length_m'] / out['lcover']['length_m']:.3f}",
                     f"{out['mcover']['time_s'] / out['lcover']['time_s']:.3f}",
                     f"{out['mcover']['current_against_upstream_m_s']:.3f}",
                     f"{out['lcover']['current_against_upstream_m_s']:.3f}"])
        print(f"... synthetic wavelength {wl} W, theta0 {theta0} done", file=sys.stderr)
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the Congaree only, and four synthetic rivers")
    args = parser.parse_args(argv)
    vehicle = Vehicle(speed=VEHICLE_SPEED)
    path = os.path.join(RIVERS, "cases.json")
    if os.path.exists(path):
        cases = {k: v for k, v in json.load(open(path)).items() if v.get("start") and k != "jurua_2017_full"}
        if args.quick:
            cases = {k: v for k, v in cases.items() if k == "congaree_long"}
        rows, flows = [], []
        for name, case in cases.items():
            rows += reach_rows(name, case, vehicle)
            flows += bend_flow_rows(name, case, vehicle)
            print(f"... {name} done", file=sys.stderr)
        print("### Where the time goes: current along the boat's track (reference scenario)\n")
        print(markdown(["reach", "method", "path km", "upstream survey km", "current against, upstream m/s",
                        "current with, downstream m/s", "time / L-cover"], rows))
    else:
        flows = []
        print(f"skipped the real reaches: {path} is missing")
    print("\n### Constant-width synthetic meanders (100 m, 4 passes): M-cover against L-cover\n")
    print(markdown(["wavelength W", "theta0 rad", "R/W", "mean abs e", "bend-flow lag deg", "M/L path",
                    "M/L time", "against M up m/s", "against L up m/s"], synthetic_rows(args.quick, vehicle)))
    if flows:
        print("\n### Stronger, quicker bend flow (plans fixed): time relative to L-cover\n")
        print(markdown(["reach", "H m", "Cf", "Gamma", "H/(2 Cf) m", "max abs e", "M/L time", "LM/L time"], flows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
