"""Property tests over generated rivers (hypothesis): every planner, every kind of mask.

Rivers: Kinoshita parameters, widths 10-500 m, varying width, islands, speckled masks, masks in
geographic and projected CRSs, both hemispheres, reaches across a UTM zone boundary. Each plan must
raise nothing, keep off the land, keep its clearance, cover its documented share of the water,
close its tour, and give a mission that reloads identically. `make test` runs a bounded,
derandomised set; `make fuzz` (RIVERCOVER_FUZZ=1) a long random one.
"""
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from pymavlink import mavwp

from rivercover_core.model.channel import build_channel
from rivercover_core.mission import write_output
from rivercover_core.mission.waypoints import format_waypoints, read_waypoints
from rivercover_core.coverage.planners import make_plan
from rivercover_core.geo.river import load_river
from rivercover_core.geo.synth import SynthParams, make_synth, write_mask
from helpers import assert_valid_plan

FUZZ = bool(os.environ.get("RIVERCOVER_FUZZ"))
PROFILE = settings(max_examples=400 if FUZZ else 12, deadline=None, derandomize=not FUZZ,
                   suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
# the documented thresholds (README, Methods): T-cover's lines are a spacing apart everywhere; the
# longitudinal planners give each cluster or segment the passes that keep its lanes at most a spacing apart
COVERAGE = {"zcover": 0.0, "tcover": 0.97, "lcover": 0.96, "mcover": 0.96, "lmcover": 0.96, "optimal": 0.96}
ZONE_EDGES = [-84.0, -78.0, -72.0, 6.0, 12.0, 144.0]


@st.composite
def rivers(draw):
    width = draw(st.floats(10, 500))
    near_zone_edge = draw(st.booleans())
    if near_zone_edge:
        lon = draw(st.sampled_from(ZONE_EDGES)) - width * 8 / 111_000.0
        heading = draw(st.floats(-0.3, 0.3))  # running east, across the zone edge
    else:
        lon, heading = draw(st.floats(-170, 170)), draw(st.floats(-3.1, 3.1))
    params = SynthParams(
        seed=draw(st.integers(0, 10_000)), width=width, length=draw(st.floats(12, 25)) * width,
        width_variation=draw(st.floats(0.0, 0.35)), theta0=draw(st.floats(0.3, 1.35)),
        skewness=draw(st.floats(0.0, 0.03)), flatness=draw(st.floats(0.0, 0.03)),
        # islands only where the channel beside them is wider than twice the clearance: in a river
        # under 30 m an island leaves strips the clearance rule keeps the boat out of
        islands=draw(st.integers(0, 2)) if width >= 30 else 0, heading=heading, lon=lon, lat=draw(st.floats(-60, 60)))
    mask = draw(st.sampled_from(["polygon", "utm", "geographic"]))
    speckle = draw(st.sampled_from([0.0, 0.0, 0.005, 0.02])) if mask != "polygon" else 0.0
    spacing = width / draw(st.floats(2.2, 6.0))
    return params, mask, speckle, spacing


def water_of(sr, mask, speckle, folder):
    if mask == "polygon":
        return sr.river
    path = write_mask(sr, os.path.join(folder, "mask.tif"), geographic=mask == "geographic", speckle=speckle,
                      seed=sr.params.seed)
    return load_river(path)


def check_every_planner(case, folder):
    params, mask, speckle, spacing = case
    sr = make_synth(params)
    river = water_of(sr, mask, speckle, folder)
    channel = build_channel(river, sr.upstream, sr.downstream)
    for method, needed in COVERAGE.items():
        plan = make_plan(channel, method, spacing)  # the default clearance: at most half the swath less two deviations
        assert plan.design.clearance <= spacing / 2 and plan.design.bank_strips_m2 == 0, method
        coverage = assert_valid_plan(plan, channel, water=river.water)
        assert coverage >= needed, f"{method} covers {coverage:.3f}"
        assert plan.closed, method
        if method == "mcover":
            out = os.path.join(folder, "m.waypoints")
            written = write_output(plan, out, max_items=10_000)
            items = read_waypoints(written[0])
            assert format_waypoints(items) == open(written[0]).read()  # reloads identically
            loader = mavwp.MAVWPLoader()
            assert loader.load(written[0]) == len(items)
            assert np.allclose([[w.x, w.y] for w in loader.wpoints], [[i.lat, i.lon] for i in items], atol=1e-7)


@pytest.mark.slow
@PROFILE
@given(case=rivers())
@example(case=(SynthParams(seed=4, width=15.3, length=260.0, islands=2, theta0=0.7), "polygon", 0.0, 4.73))
@example(case=(SynthParams(seed=2196, length=400.0, width=16.0, width_variation=0.1875, theta0=1.0, islands=2,
                           heading=-0.28125, lon=-84.00115315315315, lat=0.0), "polygon", 0.0, 3.0476190476190474))
@example(case=(SynthParams(seed=0, width=10.0, length=120.0, width_variation=0.0, theta0=1.0, skewness=0.0,
                           flatness=0.0, lon=-84.00072072072072, lat=0.0), "polygon", 0.0, 1.927710843373494))
@example(case=(SynthParams(seed=0, length=547.5, width=30.0, width_variation=0.25, theta0=0.3046875, skewness=0.0,
                           flatness=0.0, heading=0.25, lon=-84.00216216216216, lat=0.0), "polygon", 0.0, 5.0))
@example(case=(SynthParams(seed=1721, length=6000.0, width=500.0, width_variation=0.0, theta0=1.3046875, skewness=0.0,
                           flatness=0.0, islands=1, lon=0.0, lat=0.0), "utm", 0.0, 166.66666666666666))
@example(case=(SynthParams(seed=44, width=19.8, length=550.0, theta0=1.2), "utm", 0.02, 4.2))
@example(case=(SynthParams(seed=1, width=251.0, length=3800.0, islands=2, theta0=0.59, lat=-48.2, lon=44.2), "geographic", 0.005, 90.3))
# optimal (seed 3) turned and crossed at an island, where the lanes it joins are broken: 95.9% (pieces and
# bends now end off the islands). The same river with seed 4 was the README's island gap (LM-cover 95.9% with
# a clearance of half the swath less one deviation); 96.2% with the default that leaves two.
@example(case=(SynthParams(seed=3, length=360.0, width=30.0, width_variation=0.0, theta0=1.0, skewness=0.0, flatness=0.0,
                           islands=1, lon=-84.00216216216216, lat=0.0), "polygon", 0.0, 7.2727272727272725))
@example(case=(SynthParams(seed=4, length=360.0, width=30.0, width_variation=0.0, theta0=1.0, skewness=0.0, flatness=0.0,
                           islands=1, lon=-84.00216216216216, lat=0.0), "polygon", 0.0, 7.2727272727272725))
# make fuzz's first failures with the default clearance: a 23 m river from a speckled geographic mask at
# 9.2 m spacing, L-cover 95.1% (the swaths' edges touched only the nearest bank pixels; 99.8% now), and a
# 14 m river widening downstream, M-cover 95.98% (96.06%: one segment of 2 passes)
@example(case=(SynthParams(seed=808, width=22.771131835172056, length=500.0801579353556, width_variation=0.15266476472619425,
                           theta0=0.7257867950729593, skewness=0.02212418719096913, flatness=0.029122038868673726,
                           heading=-2.6065256839141884, lon=-115.9115704131948, lat=-16.52079602115321),
               "geographic", 0.02, 9.214033624009813))
@example(case=(SynthParams(seed=0, length=228.375, width=14.0, width_variation=0.296875, theta0=0.3046875, skewness=0.0,
                           flatness=0.0, lon=-84.00100900900901, lat=0.0), "polygon", 0.0, 6.3602484472049685))
# make fuzz (seed 101): M-cover's pass 29 started where the boat was (no sub-metre hop onto it) and its new
# first segment cut 0.11 m of the clearance band of a speckled 10 m river; the start moves only when it keeps it
@example(case=(SynthParams(seed=7654, length=120.0, width=10.0, width_variation=0.1314238678351867, theta0=0.958984375,
                           skewness=0.01171875, flatness=0.0, heading=0.9921875, lon=70.125, lat=0.0),
               "geographic", 0.02, 2.5))
# make fuzz (seed 202), the same start moved onto the boat: a Z-cover leg of a 499 m river 4 m off a bank (clearance 5 m)
@example(case=(SynthParams(seed=10000, length=12475.0, width=499.0, width_variation=0.33203125, theta0=1.35, skewness=0.0,
                           flatness=0.03, islands=2, heading=0.17103554711293287, lon=-169.0, lat=0.0), "utm", 0.0,
               166.33333333333334))
# make fuzz (seed 505): optimal's route on a 10 m river buffered into an invalid swath, and the coverage raised
@example(case=(SynthParams(seed=503, length=120.0, width=10.0, width_variation=0.19190523208513316, theta0=1.35,
                           skewness=0.0, flatness=0.0, heading=-0.11661945075842615, lon=-78.00072072072072, lat=0.001953125),
               "geographic", 0.0, 2.0))
# make fuzz (seed 777): L-cover 95.9% of a 10 m river at 4.5 m spacing: 2 lanes over sections up to 10.9 m wide,
# 5.4 m apart (the 96% rule); with the spacing a maximum 3 lanes, 100%
@example(case=(SynthParams(seed=1, length=120.0, width=10.0, width_variation=0.09375, wavelength_widths=12.0, theta0=1.0,
                           skewness=0.0, flatness=0.0, islands=0), "polygon", 0.0, 4.507))
# make fuzz (seed 777) on the way: optimal's end zones, cut where they leave the survey water (survey_runs), kept
# segments whose ends were inside it but which cut 9.35 m of the clearance between them (a speckled 499 m river)
@example(case=(SynthParams(seed=9831, length=10447.8125, width=499.0, width_variation=0.0, wavelength_widths=12.0,
                           theta0=1.015625, skewness=0.0, flatness=0.0, islands=1, heading=-0.13761827166435525,
                           lon=-84.03596396396397, lat=0.0), "utm", 0.005, 199.6))
def test_every_planner_on_generated_rivers(case, tmp_path_factory):
    check_every_planner(case, str(tmp_path_factory.mktemp("river")))
