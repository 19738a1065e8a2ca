"""Coverage planners on the real rivers and on 50 synthetic ones: water only, clearance, coverage."""
import json
import os

import numpy as np
import pytest

from conftest import (MASK_LABEL, MASK_REACH, OFF_THE_MASK, cases, channel_of, lonlat_text, needs_congaree, plan_of,
                      reach_cases, run_cli, shared_file)
from helpers import assert_valid_plan
from rivercover_core.model.channel import build_channel
from rivercover_core.coverage.planners import make_plan
from rivercover_core.model.plan import plan_from_geojson, plan_to_geojson, read_plan
from rivercover_core.views.render import plot_plan
from rivercover_core.model.segments import bank_vertices, meander_segments, width_clusters
from rivercover_core.geo.synth import SynthParams, make_synth

COMPLETE = ["tcover", "lcover", "mcover", "lmcover"]
ALL = ["zcover", *COMPLETE]


@pytest.mark.parametrize("name", reach_cases())
@pytest.mark.parametrize("method", ALL)
def test_real_rivers(name, method):
    coverage = assert_valid_plan(plan_of(name, method), channel_of(name), label=name)
    if method in COMPLETE:
        assert coverage >= 0.97


@needs_congaree("the paper's L-cover and M-cover of its field reach")
def test_congaree_lcover_and_mcover_against_the_paper(artifacts):
    ch = channel_of("congaree_long")
    lc, mc = plan_of("congaree_long", "lcover"), plan_of("congaree_long", "mcover")
    clusters = lc.details.clusters
    print(f"L-cover clusters {[c.k for c in clusters]}; L {lc.length / 1000:.2f} km, M {mc.length / 1000:.2f} km "
          f"(paper 16.3 / 16.6 km)")
    # the spacing is a maximum: every cluster's lanes at most 28 m apart at every station of it, so the
    # sections of 113-153 m take 5 and 6 lanes (the paper's 3 and 5 were over a mask about 90 m wide;
    # with the 96% rule the lanes spread to 30 m over most of the reach in 4 lanes: 17.9 lane-km, now 20.9)
    for c in clusters:
        assert ch.width[(ch.s >= c.s0) & (ch.s <= c.s1)].max() / c.k <= 28.0
    assert [c.k for c in clusters] == [5, 6, 4, 5]
    # 97% coverage of 0.447 km^2 at 28 m needs >= 15.5 km of swath; width changes cost more
    assert 15.5e3 <= lc.length <= 24e3
    assert 15.5e3 <= mc.length <= 27e3
    assert mc.closed and np.hypot(*(np.asarray(mc.end) - mc.start)) < 0.01
    assert all(seg.k % 2 == 0 for seg in mc.details.segments)


def test_mask_reach_pictures(artifacts):
    ch = channel_of(MASK_REACH)
    for method in ALL:
        path = os.path.join(artifacts, f"plan_{MASK_LABEL}_{method}.png")
        plot_plan(plan_of(MASK_REACH, method), ch.river.water, path, reach=ch.water)
        assert os.path.getsize(path) > 20_000


def test_mcover_directions_follow_the_bends():
    """Up passes keep to the inner bank, down passes to the outer."""
    ch = channel_of(MASK_REACH)
    plan = plan_of(MASK_REACH, "mcover")
    segs = plan.details.segments
    for leg in plan.passes:
        if leg.bend in ("inner", "outer"):
            mid = np.asarray(leg.coords)[len(leg.coords) // 2]
            s, n = ch.to_sn(mid)
            seg = next(x for x in segs if x.s0 <= s[0] <= x.s1)
            inner_sign = 1 if seg.inner == "left" else -1
            assert np.sign(n[0]) == (inner_sign if leg.direction == "up" else -inner_sign)


def synthetic(seed):
    rng = np.random.default_rng(1000 + seed)
    width = float(rng.uniform(15, 400))
    p = SynthParams(seed=seed, width=width, length=float(rng.uniform(15, 30)) * width,
                    theta0=float(rng.uniform(0.4, 1.4)), islands=int(rng.integers(0, 3)),
                    width_variation=float(rng.uniform(0, 0.35)), heading=float(rng.uniform(-3, 3)),
                    lon=float(rng.uniform(-170, 170)), lat=float(rng.uniform(-60, 60)))
    spacing = width / float(rng.uniform(2.2, 6.0))
    return make_synth(p), spacing


@pytest.mark.parametrize("seed", range(50))
def test_fifty_synthetic_rivers(seed):
    sr, spacing = synthetic(seed)
    ch = build_channel(sr.river, sr.upstream, sr.downstream)
    for method in ALL:
        plan = make_plan(ch, method, spacing)  # the default clearance
        coverage = assert_valid_plan(plan, ch, label=f"synth {seed} W={sr.params.width:.0f}")
        if method in COMPLETE:
            assert coverage >= 0.97


@pytest.mark.parametrize("seed", range(8))
def test_meander_labels_agree_with_true_curvature(seed):
    rng = np.random.default_rng(seed)
    width = float(rng.uniform(30, 300))
    sr = make_synth(SynthParams(seed=seed, width=width, length=40 * width, theta0=float(rng.uniform(0.7, 1.4))))
    ch = build_channel(sr.river, sr.upstream, sr.downstream)
    agree = total = 0
    for bank in bank_vertices(ch):
        c = np.interp(bank.s / ch.length, sr.s / sr.length, sr.curvature)
        in_bend = (np.abs(c) > 0.3 * np.abs(sr.curvature).max()) & (bank.label != "straight")
        # a left turn (c > 0) has its inner bank on the left
        expect_inner = (c > 0) if bank.side == "left" else (c < 0)
        agree += int(np.sum((bank.label == "inner")[in_bend] == expect_inner[in_bend]))
        total += int(in_bend.sum())
    print(f"seed {seed}: {agree}/{total} bank vertices labelled as the true curvature says")
    assert total > 20 and agree / total >= 0.9
    segments = meander_segments(ch)
    assert len(segments) >= 4 and all(s.side != 0 for s in segments)


def test_width_clusters_do_not_flicker():
    ch = channel_of("tarauaca_2017_20km")
    clusters = width_clusters(ch, 25.0)
    assert min(c.length for c in clusters[1:-1]) >= 5 * np.mean(ch.width) * 0.99
    assert all(a.k != b.k for a, b in zip(clusters, clusters[1:]))


def test_plan_command_and_saved_plan_round_trip(tmp_path):
    c = cases()[MASK_REACH]
    out = tmp_path / "plan.geojson"
    code, stdout, stderr = run_cli("plan", shared_file(c["file"]), "--upstream", lonlat_text(c["upstream"]),
                                   "--downstream", lonlat_text(c["downstream"]), "--start", lonlat_text(c["start"]),
                                   "--spacing", str(c["spacing_m"]), "--method", "lcover", "-o", str(out), "--quiet")
    assert code == 0, stderr
    summary = json.loads(stdout)
    plan = read_plan(str(out))
    assert plan.method == "lcover" and plan.closed
    assert plan.length == pytest.approx(summary["path_length_m"], abs=1.0)
    assert summary["coverage"] >= 0.97 and summary["on_land_m"] == 0 and summary["time_s"] > plan.length / 2.5


@pytest.mark.parametrize("method", ["lcover", "mcover", "zcover"])
def test_saved_plans_keep_the_typed_records(method):
    """Design, warnings and the method's record come back from the saved GeoJSON as they went in."""
    plan = plan_of(MASK_REACH, method)
    again = plan_from_geojson(json.loads(json.dumps(plan_to_geojson(plan))))
    assert again.design == plan.design and again.warnings == plan.warnings and again.details == plan.details
    assert again.design.clearance == 5.0
    assert again.design.spacing_rule == f"given: --spacing {cases()[MASK_REACH]['spacing_m']} m"
    if method == "lcover":
        assert [c.k for c in again.details.clusters] == [c.k for c in plan.details.clusters] and not again.details.segments
    if method == "mcover":
        assert again.details.segments and all(sp.k % 2 == 0 for sp in again.details.segments)
    if method == "zcover":
        assert again.details.lines >= 10 and 0 < again.details.angle_deg < 90


def test_plans_saved_with_an_info_member_still_load():
    """Saved plans written before the typed records kept clearance, deviation and warnings in "info"."""
    doc = plan_to_geojson(plan_of(MASK_REACH, "lcover"))
    meta = doc["rivercover"]
    for key in ("design", "warnings", "details"):
        meta.pop(key)
    meta["info"] = {"clearance_m": 4.0, "max_deviation_m": 0.5, "spacing_rule": "given: --spacing 28 m",
                    "warnings": ["a note"], "clusters": [{"s0": 0.0, "s1": 10.0, "k": 4, "width": 20.0}]}
    plan = plan_from_geojson(doc)
    assert (plan.design.clearance, plan.design.max_deviation, plan.warnings) == (4.0, 0.5, ("a note",))
    assert plan.details is None and len(plan.legs) == len(plan_of(MASK_REACH, "lcover").legs)


def test_spacing_wider_than_the_river_plans_one_centre_pass():
    ch = channel_of(MASK_REACH)
    plan = make_plan(ch, "lcover", 400.0)
    assert any("wider than the river" in w for w in plan.warnings)
    s, n = ch.to_sn(np.concatenate([leg.coords for leg in plan.passes]))
    assert np.percentile(np.abs(n), 95) < 0.1 * ch.median_width


@pytest.mark.parametrize("argv, expect", [
    (["--spacing", "0"], "positive line spacing"),
    (["--spacing", "-5"], "positive line spacing"),
    (["--spacing", "28", "--start", lonlat_text(OFF_THE_MASK)], "launch point is on land"),
    (["--spacing", "28", "--clearance", "80"], "leaves no water"),
    (["--spacing", "28", "--method", "wiggle"], "'wiggle' is not one of zcover, tcover, lcover, mcover"),
    (["--spacing", "28", "--turn-rate", "-1"], "argument --turn-rate: '-1' must be a finite number > 0 and <= 360 deg/s"),
    (["--spacing", "28", "--current-speed", "-0.5"], "'-0.5' must be a finite number >= 0 and <= 20 m/s"),
    (["--spacing", "28", "--speed", "0"], "argument --speed: '0' must be a finite number > 0 and <= 50 m/s"),
    (["--spacing", "28", "--clearance", "-1"], "argument --clearance: '-1' must be a finite number >= 0 m"),
])
def test_bad_plan_inputs_exit_2_nothing_written(tmp_path, argv, expect):
    out = tmp_path / "p.waypoints"
    c = cases()[MASK_REACH]
    code, _, stderr = run_cli("plan", shared_file(c["file"]), f"--upstream={lonlat_text(c['upstream'])}",
                              f"--downstream={lonlat_text(c['downstream'])}", *argv, "-o", str(out))
    assert code == 2 and expect in stderr and "Traceback" not in stderr
    assert not out.exists() and os.listdir(tmp_path) == []


def test_spacing_wider_than_river_is_said_on_the_terminal(tmp_path):
    out = tmp_path / "p.geojson"
    c = cases()[MASK_REACH]
    code, _, stderr = run_cli("plan", shared_file(c["file"]), f"--upstream={lonlat_text(c['upstream'])}",
                              f"--downstream={lonlat_text(c['downstream'])}", "--spacing", "500", "-o", str(out), "-q")
    assert code == 0 and "wider than the river" in stderr and out.exists()
