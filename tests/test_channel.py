"""Channel model on real and synthetic rivers: length, widths, curvature, the (s, n) frame, bad ends."""
import numpy as np
import pytest
import rasterio
import shapely

from conftest import (MASK_LABEL, MASK_REACH, OFF_THE_MASK, STANDIN, cases, channel_of, lonlat_text, needs_congaree,
                      needs_shared, river_of, run_cli, shared_file)

COLVILLE = needs_shared("the Colville delta's islands and channels are the point")
from rivercover_core.model.channel import build_channel
from rivercover_core.errors import RiverCoverError
from rivercover_core.geo.river import load_river
from rivercover_core.geo.vectors import polygons_of
from rivercover_core.geo.synth import SynthParams, make_synth

COLVILLE_UP = (-151.081570834995, 70.09346632569603)  # main stem at the south edge of the mask
COLVILLE_DOWN = (-150.68341794934338, 70.3761413143278)  # a distributary 37 km into the delta


@needs_congaree("the paper's reach, 4.12 km")
def test_congaree_reach_matches_the_paper():
    ch = channel_of("congaree_long")
    print(f"Congaree: centreline {ch.length:.0f} m, median width {ch.median_width:.1f} m")
    assert 4000 <= ch.length <= 4200  # the paper's reach is 4.12 km
    assert 95 <= ch.median_width <= 125
    assert shapely.contains_xy(ch.river.water, ch.xy[:, 0], ch.xy[:, 1]).all()


def synthetic(seed):
    rng = np.random.default_rng(seed)
    width = float(rng.uniform(10, 500))
    return make_synth(SynthParams(seed=seed, width=width, length=40 * width, theta0=float(rng.uniform(0.5, 1.5)),
                                  islands=int(rng.integers(0, 3)), heading=float(rng.uniform(-3, 3)),
                                  lon=float(rng.uniform(-120, 120)), lat=float(rng.uniform(-60, 60))))


@pytest.mark.parametrize("seed", range(12))
def test_synthetic_length_width_curvature_against_truth(seed):
    sr = synthetic(seed)
    ch = build_channel(sr.river, sr.upstream, sr.downstream)
    length_error = abs(ch.length - sr.length) / sr.length
    width_error = abs(ch.median_width - np.median(sr.width)) / np.median(sr.width)
    true_c = np.interp(ch.s / ch.length, sr.s / sr.length, sr.curvature)
    in_bend = np.abs(true_c) > 0.3 * np.abs(sr.curvature).max()  # away from the inflections
    agree = float(np.mean(np.sign(ch.curvature[in_bend]) == np.sign(true_c[in_bend])))
    print(f"seed {seed}: W={sr.params.width:.0f} m length err {length_error:.3%} width err {width_error:.3%} "
          f"curvature sign {agree:.3f}")
    assert length_error < 0.02
    assert width_error < 0.05
    assert agree >= 0.95


@pytest.mark.parametrize("name", ["jurua_2017_30km", "tarauaca_2017_20km"])
def test_long_tight_reaches_stay_in_the_water_and_never_cross_a_neck(name):
    ch = channel_of(name)
    assert shapely.contains_xy(ch.river.water, ch.xy[:, 0], ch.xy[:, 1]).all()
    ratio = float(ch.width.max() / ch.median_width)
    print(f"{name}: {ch.length / 1000:.1f} km, median width {ch.median_width:.0f} m, max/median {ratio:.2f}")
    assert ratio <= 3.0
    # every cross-section lies in the water (it stops at the first bank)
    sections = shapely.linestrings(ch.sections())
    outside = shapely.length(shapely.difference(sections, ch.river.water.buffer(1.0)))
    assert outside.max() < 1.0


def test_sn_frame_round_trip():
    ch = channel_of(MASK_REACH)
    rng = np.random.default_rng(1)
    s = rng.uniform(50, ch.length - 50, 500)
    n = rng.uniform(-0.4, 0.4, 500) * ch.at(s, "width")
    xy = ch.to_xy(s, n)
    s2, n2 = ch.to_sn(xy)
    # exact but for points inside a bend tighter than their offset, where the frame folds
    assert np.mean((np.abs(s2 - s) < 1.0) & (np.abs(n2 - n) < 1.0)) > 0.97
    assert np.median(np.abs(s2 - s)) < 0.5
    # left of downstream is positive: the left bank points have n > 0
    assert (ch.to_sn(ch.left_points[5:-5])[1] > 0).all() and (ch.to_sn(ch.right_points[5:-5])[1] < 0).all()


def test_banks_are_oriented_downstream():
    ch = channel_of(MASK_REACH)
    up = np.asarray(ch.upstream)
    for bank in (ch.left_bank, ch.right_bank):
        first, last = np.asarray(bank.coords[0]), np.asarray(bank.coords[-1])
        assert np.hypot(*(first - up)) < np.hypot(*(last - up))


@COLVILLE
def test_colville_delta_follows_one_channel_and_keeps_its_islands():
    river = load_river(shared_file("colville_islands_mask.tif"))
    ch = build_channel(river, COLVILLE_UP, COLVILLE_DOWN)
    islands = sum(len(p.interiors) for p in polygons_of(ch.water))
    print(f"Colville: {ch.length / 1000:.1f} km, median width {ch.median_width:.0f} m, {islands} islands in the reach")
    assert 30_000 < ch.length < 50_000
    assert islands >= 1
    assert shapely.contains_xy(river.water, ch.xy[:, 0], ch.xy[:, 1]).mean() > 0.99


@COLVILLE
def test_unconnected_water_bodies_give_a_clear_error(tmp_path):
    src = shared_file("colville_islands_mask.tif")
    with rasterio.open(src) as ds:
        data, profile = ds.read(1), ds.profile
        row = int(ds.index(345000, 7790000)[0])
    data[row - 3:row + 3, :] = 0  # a dam of land across the whole delta
    cut = str(tmp_path / "cut.tif")
    with rasterio.open(cut, "w", **profile) as ds:
        ds.write(data, 1)
    river = load_river(cut)
    with pytest.raises(RiverCoverError, match="do not connect"):
        build_channel(river, COLVILLE_UP, COLVILLE_DOWN)


def test_end_far_on_land_and_identical_ends():
    river = river_of(MASK_REACH)
    c = cases()[MASK_REACH]
    with pytest.raises(RiverCoverError, match="from the water"):
        build_channel(river, c["upstream"], OFF_THE_MASK)  # about 2 km onto land
    with pytest.raises(RiverCoverError, match="same point"):
        build_channel(river, c["upstream"], c["upstream"])


def test_channel_command_writes_layers_and_picture(tmp_path, artifacts):
    import json

    c = cases()[MASK_REACH]
    out, png = tmp_path / "channel.geojson", f"{artifacts}/channel_{MASK_LABEL}.png"
    # the negative longitude as a separate word, as a user types it
    code, stdout, stderr = run_cli("channel", shared_file(c["file"]), "--upstream", lonlat_text(c["upstream"]),
                                   f"--downstream={lonlat_text(c['downstream'])}", "-o", str(out), "--png", png)
    assert code == 0, stderr
    layers = [f["properties"]["layer"] for f in json.loads(out.read_text())["features"]]
    assert layers.count("centreline") == 1 and layers.count("bank") == 2
    assert layers.count("station") > 300 and layers.count("section") > 30
    summary = json.loads(stdout)
    assert {"congaree_long": 4000, STANDIN: 4450}[MASK_REACH] <= summary["length_m"] <= {
        "congaree_long": 4200, STANDIN: 4550}[MASK_REACH]


UP, DOWN = (lonlat_text(cases()[MASK_REACH][end]) for end in ("upstream", "downstream"))


@pytest.mark.parametrize("argv, expect", [
    (["--upstream", UP, "--downstream", lonlat_text(OFF_THE_MASK)], "from the water"),
    (["--upstream", UP, "--downstream", DOWN.lstrip("-")], "from the water"),
    (["--upstream", UP.replace(",", ";"), "--downstream", DOWN], "is not LON,LAT"),
])
def test_channel_bad_ends_exit_2_nothing_written(tmp_path, argv, expect):
    out = tmp_path / "c.geojson"
    code, _, stderr = run_cli("channel", shared_file(cases()[MASK_REACH]["file"]), *argv, "-o", str(out))
    assert code == 2 and expect in stderr and "Traceback" not in stderr
    assert not out.exists()
