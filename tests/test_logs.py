"""Log import: real .tlog files written with pymavlink and DataFlash .bin files from a simulated run
read back to the track and soundings that were written; CSV variants; bad input."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest

from rivercover_core.survey import logs
from rivercover_core.cli import main
from rivercover_core.errors import RiverCoverError

from simulated_survey import (BOOT_AT_START, UNIX_START, boot_ms, boustrophedon_plan, expected_soundings,
                              make_reach, simulate_run, write_dataflash, write_short_tlog, write_tlog)


@pytest.fixture(scope="module")
def run():
    reach = make_reach()
    return simulate_run(boustrophedon_plan(reach), reach, depth_sigma=0.15)


@pytest.fixture(scope="module")
def tlog(run, tmp_path_factory):
    path = str(tmp_path_factory.mktemp("logs") / "run.tlog")
    write_tlog(run, path)
    return path


def test_tlog_track_is_what_was_written(run, tlog):
    log = logs.read_log(tlog)
    assert log.track.time_base == "boot"
    assert len(log.track) == len(run.gps_time)
    np.testing.assert_allclose(log.track.time, boot_ms(run.gps_time) / 1000.0, atol=1e-9)
    np.testing.assert_allclose(log.track.lon, run.gps_lon_e7 * 1e-7, atol=1e-12)
    np.testing.assert_allclose(log.track.lat, run.gps_lat_e7 * 1e-7, atol=1e-12)


def test_tlog_soundings_are_the_ranges_positioned_on_the_track(run, tlog):
    log = logs.read_log(tlog, draft=run.draft)
    keep, lon, lat, depth = expected_soundings(run)
    # the dropout rule (range <= min or >= max) removes exactly the injected dropouts
    written = run.range_cm
    assert np.array_equal(~run.dropout, (written > run.min_range_cm) & (written < run.max_range_cm))
    assert len(log.soundings) == keep.sum() > 0.9 * len(run.sonar_time)
    np.testing.assert_allclose(log.soundings.time, boot_ms(run.sonar_time[keep]) / 1000.0, atol=1e-9)
    np.testing.assert_allclose(log.soundings.depth, depth, atol=1e-9)
    np.testing.assert_allclose(log.soundings.lon, lon, atol=2e-9)  # boot_ms rounding of the times
    np.testing.assert_allclose(log.soundings.lat, lat, atol=2e-9)
    # against the truth: the sonar noise and the GPS noise that went in
    err = log.soundings.depth - run.sonar_true_depth[keep]
    assert abs(err.std() - run.depth_sigma) < 0.1 * run.depth_sigma
    xy = logs.track_xy(log.soundings, 32617)
    pos_err = xy - run.sonar_true_xy[keep]
    # interpolating between two noisy fixes averages them a little: sigma * ~0.8 per axis
    assert 0.6 * run.gps_sigma < pos_err.std(axis=0).mean() < 1.05 * run.gps_sigma
    notes = " ".join(log.notes)
    assert f"dropped {int(run.dropout.sum())} of {len(run.sonar_time)} ranges as sonar dropouts" in notes
    assert "no position within 2 s" in notes  # the GPS outage
    assert "other sensors" in notes  # the forward-looking rangefinder


def test_mavlink1_tlog_reads_the_same(run, tmp_path):
    path = str(tmp_path / "v1.tlog")
    write_tlog(run, path, mavlink2=False)
    v1 = logs.read_log(path, draft=run.draft)
    _, lon, _, depth = expected_soundings(run)
    np.testing.assert_allclose(v1.soundings.depth, depth)
    np.testing.assert_allclose(v1.soundings.lon, lon, atol=2e-9)


def test_dataflash_bin_reads_the_same(run, tmp_path):
    path = str(tmp_path / "run.bin")
    write_dataflash(run, path)
    log = logs.read_log(path, draft=run.draft)
    assert log.track.time_base == "boot"
    # only the first receiver (instance 0); its fixes as written
    assert len(log.track) == len(run.gps_time)
    np.testing.assert_allclose(log.track.lat, run.gps_lat_e7 * 1e-7, atol=1e-12)
    np.testing.assert_allclose(log.track.time, run.gps_time + BOOT_AT_START, atol=1e-6)
    keep, lon, lat, depth = expected_soundings(run)
    assert len(log.soundings) == keep.sum()
    np.testing.assert_allclose(log.soundings.depth, depth, atol=1e-9)
    np.testing.assert_allclose(log.soundings.lon, lon, atol=1e-11)
    np.testing.assert_allclose(log.soundings.lat, lat, atol=1e-11)


def test_draft_and_range_limits_are_options(run, tlog):
    plain = logs.read_log(tlog)
    deep = logs.read_log(tlog, draft=0.5)
    np.testing.assert_allclose(deep.soundings.depth - plain.soundings.depth, 0.5)
    capped = logs.read_log(tlog, max_range=3.0)
    assert len(capped.soundings) < len(plain.soundings)
    assert capped.soundings.depth.max() < 3.0
    with pytest.raises(RiverCoverError, match="orientation"):
        logs.read_log(tlog, orientation=4)
    forward = logs.read_log(tlog, orientation=0)  # the forward-looking sensor: 7 m every second
    assert np.all(forward.soundings.depth == 7.0)


def test_gps_raw_int_and_rangefinder_use_the_receive_clock(tmp_path):
    path = str(tmp_path / "raw.tlog")
    write_short_tlog(path, other_system=True)
    log = logs.read_log(path)
    assert log.track.time_base == "log" and "GPS_RAW_INT" in log.track.source
    assert len(log.track) == 50  # the other system's positions are ignored
    np.testing.assert_allclose(log.track.time - UNIX_START, 0.01 + 0.2 * np.arange(50), atol=5e-6)
    # RANGEFINDER at t + 0.1 s: halfway between two fixes
    k = np.arange(1, 50, 2)
    assert len(log.soundings) == len(k) - 1  # the last one is after the last fix
    np.testing.assert_allclose(log.soundings.depth, (2.0 + 0.01 * k)[:-1])
    np.testing.assert_allclose(log.soundings.lat, (337000000 + 10 * k[:-1] + 4.5) * 1e-7, atol=2e-12)
    with pytest.raises(RiverCoverError, match="no GLOBAL_POSITION_INT"):
        logs.read_log(path, position_source="GLOBAL_POSITION_INT", system_id=1)


# ---------------------------------------------------------------- CSV


def test_csv_with_named_columns_units_and_iso_times(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("Longitude,Latitude,Depth (m),Time\n"
                    "-80.61,33.77,2.5,2024-05-01T12:00:00Z\n"
                    "-80.6101,33.7701,,2024-05-01T12:00:01Z\n"
                    "-80.6102,33.7702,2.7,2024-05-01T12:00:02Z\n")
    s = logs.read_soundings_csv(str(path), draft=0.1)
    np.testing.assert_allclose(s.depth, [2.6, 2.8])
    np.testing.assert_allclose(s.lon, [-80.61, -80.6102])
    assert s.time[1] - s.time[0] == 2.0


def test_csv_variants_semicolons_xy_degrees_and_projected(tmp_path):
    p1 = tmp_path / "xy.csv"
    p1.write_text("X;Y;Z\n-80.61;33.77;1.5\n-80.62;33.78;1.6\n")
    s = logs.read_soundings_csv(str(p1))
    np.testing.assert_allclose(s.lat, [33.77, 33.78])
    assert np.isnan(s.time).all()
    p2 = tmp_path / "utm.csv"
    p2.write_text("easting,northing,depth\n500000,3740000,2.0\n500010,3740000,2.1\n")
    with pytest.raises(RiverCoverError, match="EPSG"):
        logs.read_soundings_csv(str(p2))
    s2 = logs.read_soundings_csv(str(p2), epsg=32617)
    assert -81.1 < s2.lon[0] < -80.9 and 33.7 < s2.lat[0] < 33.9
    xy = logs.track_xy(s2, 32617)
    np.testing.assert_allclose(xy, [[500000, 3740000], [500010, 3740000]], atol=1e-4)


def test_csv_round_trip_and_errors(run, tlog, tmp_path):
    log = logs.read_log(tlog)
    out = str(tmp_path / "soundings.csv")
    logs.write_soundings_csv(log.soundings, out)
    back = logs.read_soundings_csv(out)
    np.testing.assert_allclose(back.depth, log.soundings.depth, atol=5e-4)
    np.testing.assert_allclose(back.lon, log.soundings.lon, atol=1e-8)
    bad = tmp_path / "bad.csv"
    bad.write_text("lat,lon,height\n1,2,3\n")
    with pytest.raises(RiverCoverError, match="no depth column"):
        logs.read_soundings_csv(str(bad))
    bad.write_text("lat,lon,depth\n33.7,-80.6,deep\n")
    with pytest.raises(RiverCoverError, match="row 2"):
        logs.read_soundings_csv(str(bad))
    with pytest.raises(RiverCoverError, match="holds no track"):
        logs.read_log(out)


# ---------------------------------------------------------------- bad input


def test_log_without_positions(tmp_path):
    path = str(tmp_path / "nopos.tlog")
    write_short_tlog(path, positions=False, ranges="DISTANCE_SENSOR")
    with pytest.raises(RiverCoverError, match="no position messages"):
        logs.read_log(path)


def test_corrupt_logs(tmp_path, tlog):
    noise = tmp_path / "noise.tlog"
    noise.write_bytes(np.random.default_rng(0).integers(0, 256, 200_000, dtype=np.uint8).tobytes())
    with pytest.raises(RiverCoverError, match="not a readable telemetry log"):
        logs.read_log(str(noise))
    empty = tmp_path / "empty.tlog"
    empty.write_bytes(b"")
    with pytest.raises(RiverCoverError, match="empty"):
        logs.read_log(str(empty))
    with pytest.raises(RiverCoverError, match="not found"):
        logs.read_log(str(tmp_path / "missing.tlog"))
    # a good log with a stretch of garbage in the middle: the rest is kept, the damage reported
    data = bytearray(open(tlog, "rb").read())
    mid = len(data) // 2
    data[mid: mid + 5000] = np.random.default_rng(1).integers(0, 256, 5000, dtype=np.uint8).tobytes()
    damaged = tmp_path / "damaged.tlog"
    damaged.write_bytes(bytes(data))
    good = logs.read_log(tlog)
    log = logs.read_log(str(damaged))
    assert any("corrupt" in n for n in log.notes)
    assert 0.9 * len(good.track) < len(log.track) < len(good.track)
    assert np.all(np.isin(log.track.time, good.track.time))  # nothing invented
    # a DataFlash header followed by garbage
    bad_bin = tmp_path / "bad.bin"
    bad_bin.write_bytes(b"\xa3\x95\x80" + np.random.default_rng(2).integers(0, 256, 3000, dtype=np.uint8).tobytes())
    with pytest.raises(RiverCoverError, match="DataFlash"):
        logs.read_log(str(bad_bin))


def test_importlog_cli(tlog, tmp_path, capsys):
    out, csv_out = tmp_path / "log.geojson", tmp_path / "s.csv"
    assert main(["importlog", tlog, "-o", str(out), "--csv", str(csv_out), "--draft", "0.3", "-q"]) == 0
    summary = json.loads(capsys.readouterr().out)
    doc = json.loads(out.read_text())
    track = [f for f in doc["features"] if f["properties"]["kind"] == "track"]
    points = [f for f in doc["features"] if f["properties"]["kind"] == "sounding"]
    assert len(track) == 1 and len(points) == summary["soundings"] > 5000
    lon, lat = track[0]["geometry"]["coordinates"][0][0]
    assert -81.1 < lon < -80.9 and 33.7 < lat < 33.9
    assert len(logs.read_soundings_csv(str(csv_out))) == summary["soundings"]


def test_importlog_cli_bad_input_exits_2_and_writes_nothing(tmp_path, capsys):
    nopos = str(tmp_path / "nopos.tlog")
    write_short_tlog(nopos, positions=False, ranges="DISTANCE_SENSOR")
    noise = tmp_path / "noise.tlog"
    noise.write_bytes(os.urandom(50_000))
    for log in (nopos, str(noise)):
        out = tmp_path / "out.geojson"
        assert main(["importlog", log, "-o", str(out)]) == 2
        assert not out.exists()
        err = capsys.readouterr().err
        assert err.startswith("rivercover: error:") and len(err.strip().splitlines()) == 1
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".rivercover-")] == []
