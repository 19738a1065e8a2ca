"""The paper's M-cover claim against the geometric current model, as documented rows (issue 14 moved them
here from tests/test_optimal.py: they record a research finding, not a property of the code).

Prints one markdown table, each row a measured figure beside what the model analysis of the README
section "M-cover against L-cover" expects and whether it still holds:
1. long meanders (wavelength 20 W = 2 km, 100 m wide, constant width, 28 m spacing): the bend flow puts
   M-cover's upstream lanes in slower water than its downstream ones (which without bend flow it does
   not), slower than L-cover's upstream lanes; yet its crossings make it 3-4.5% longer than L-cover and
   slower;
2. the real reaches: the paper's field trials found M-cover faster than L-cover (2 h 55 m / 3 h 35 m =
   0.81); under the geometric model it is not on the Congaree and the Jurua 30 km (even pass counts per
   meander segment, a crossing per inflection, round and direction; the IPS bank excess is small and
   trails the bends), and is on the Tarauaca only because L-cover's odd width clusters make it longer.

Reference scenario as in paper_table.py. Not a test: `.venv/bin/python bench/bench_mcover_claims.py`.
"""
from __future__ import annotations

import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from paper_table import REFERENCE, RIVERS, VEHICLE_SPEED, channel_of, markdown  # noqa: E402
from rivercover_core.coverage.planners import make_plan  # noqa: E402
from rivercover_core.geo.synth import SynthParams, make_synth  # noqa: E402
from rivercover_core.model.channel import build_channel  # noqa: E402
from rivercover_core.model.currents import GeometricCurrent  # noqa: E402
from rivercover_core.model.vehicle import Vehicle  # noqa: E402
from rivercover_core.objectives.summary import summary  # noqa: E402

# reach -> does the model make M-cover faster than L-cover there (README "M-cover against L-cover")
MODEL_SAYS_M_FASTER = {"congaree_long": False, "jurua_2017_30km": False, "tarauaca_2017_20km": True}


def long_meander_rows(vehicle: Vehicle) -> list[list[str]]:
    synth = make_synth(SynthParams(seed=3, length=5000.0, width=100.0, width_variation=0.0, wavelength_widths=20.0,
                                   theta0=1.0))
    channel = build_channel(synth.river, synth.upstream, synth.downstream)
    plans = {m: make_plan(channel, m, 28.0, start_lonlat=synth.downstream) for m in ("lcover", "mcover")}
    bends = summary(plans["mcover"], channel, GeometricCurrent(channel, **REFERENCE), vehicle)
    flat = summary(plans["mcover"], channel, GeometricCurrent(channel, **{**REFERENCE, "gamma": 0.0}, omega=0.0),
                   vehicle)
    lcover = summary(plans["lcover"], channel, GeometricCurrent(channel, **REFERENCE), vehicle)
    up, down = bends["current_against_upstream_m_s"], bends["current_with_downstream_m_s"]
    flat_up, flat_down = flat["current_against_upstream_m_s"], flat["current_with_downstream_m_s"]
    path, time = bends["length_m"] / lcover["length_m"], bends["time_s"] / lcover["time_s"]
    return [
        ["long meanders: M-cover's current up / down lanes, m/s", f"{up:.3f} / {down:.3f}",
         "up at least 0.015 slower (0.488 / 0.509)", str(up < down - 0.015)],
        ["long meanders, no bend flow: the same", f"{flat_up:.3f} / {flat_down:.3f}", "within 0.005 (0.499 / 0.497)",
         str(abs(flat_up - flat_down) < 0.005)],
        ["long meanders: current against M-cover / L-cover upstream, m/s",
         f"{up:.3f} / {lcover['current_against_upstream_m_s']:.3f}", "M at least 0.02 slower (0.488 / 0.514)",
         str(up < lcover["current_against_upstream_m_s"] - 0.02)],
        ["long meanders: M-cover / L-cover path", f"{path:.3f}", "1.030-1.045 (the crossings)", str(1.03 < path < 1.045)],
        ["long meanders: M-cover / L-cover time", f"{time:.3f}", "1.00-1.04 (1.023)", str(1.0 < time < 1.04)],
    ]


def reach_rows(vehicle: Vehicle) -> list[list[str]]:
    path = os.path.join(RIVERS, "cases.json")
    if not os.path.exists(path):
        return [["the real reaches", "skipped", f"{path} is missing", "-"]]
    cases = json.load(open(path))
    rows = []
    for name, faster in MODEL_SAYS_M_FASTER.items():
        case = cases[name]
        channel = channel_of(case)
        current = GeometricCurrent(channel, **REFERENCE)
        t = {m: summary(make_plan(channel, m, case["spacing_m"], start_lonlat=case["start"]), channel, current,
                        vehicle)["time_s"] for m in ("lcover", "mcover")}
        ratio = t["mcover"] / t["lcover"]
        rows.append([f"{name}: M-cover / L-cover time (paper 0.81)", f"{ratio:.3f}",
                     "below 1" if faster else "not below 1 (the model does not reproduce the field result)",
                     str((ratio < 1) == faster)])
    return rows


def main() -> int:
    vehicle = Vehicle(speed=VEHICLE_SPEED)
    print("### The paper's M-cover claim under the geometric current\n")
    print(markdown(["finding", "measured", "expected (README: M-cover against L-cover)", "holds"],
                   long_meander_rows(vehicle) + reach_rows(vehicle)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
