"""Mission upload against an emulated vehicle on UDP loopback (tests/mavlink_emulator.py): every
fault ends with the mission stored exactly, or with a clear error (exit 2), in bounded time."""
from __future__ import annotations

import json
import os
import socket
import time

import numpy as np
import pytest
import shapely
from pymavlink.dialects.v20 import ardupilotmega as mavlink2

from helpers import small_plan
from mavlink_emulator import ARDUPILOT_HOME, Faults, VehicleEmulator
from rivercover_core import cli
from rivercover_core.errors import RiverCoverError
from rivercover_core.mission import plan_missions, route_from_plan, write_output
from rivercover_core.mission.items import fence_items, fence_items_bytes, float32_equal, rally_item, split_items
from rivercover_core.mission.qgcplan import fence_circle_item, format_plan, read_plan_file
from rivercover_core.mission.signing import next_timestamp, read_signing_key
from rivercover_core.mission.waypoints import format_waypoints
from rivercover_core.mission.output import ExportSettings
from rivercover_core.mission.upload import (LinkTimeouts, MissionFile, UploadOptions, compare_missions, load_mission,
                                            load_mission_file, parse_connection, upload_file, upload_mission)
from rivercover_core.options import FENCE_STORE_BYTES

FAST = LinkTimeouts(heartbeat=2.0, item=0.2, retries=3)


@pytest.fixture(scope="module")
def items():
    plan = small_plan()
    mission = plan_missions(plan, route_from_plan(plan, 0.0), ExportSettings(transit_speed=2.5, rtl=True))[0]
    assert 25 <= len(mission) <= 40
    return mission


@pytest.fixture
def mission_file(tmp_path):
    return write_output(small_plan(), str(tmp_path / "mission.waypoints"), max_deviation=0.0)[0]


def assert_stored_exactly(vehicle: VehicleEmulator, items) -> None:
    stored = vehicle.stored
    assert len(stored) == len(items)
    home = ARDUPILOT_HOME if vehicle.faults.overwrite_home else (items[0].lat, items[0].lon)
    assert (stored[0].x, stored[0].y) == (round(home[0] * 1e7), round(home[1] * 1e7))
    for seq, (sent, kept) in enumerate(zip(items, stored)):
        assert (kept.seq, kept.command, kept.frame) == (seq, sent.command, sent.frame)
        assert all(float32_equal(a, b) for a, b in zip(sent.params, kept.params))
        if seq > 0 and sent.has_location:
            assert (kept.x, kept.y) == (sent.lat_e7, sent.lon_e7)
            assert (kept.x, kept.y) == (round(sent.lat * 1e7), round(sent.lon * 1e7))


def timed_upload(items, vehicle, **options):
    start = time.monotonic()
    try:
        return upload_mission(items, vehicle.connection_string, timeouts=options.pop("timeouts", FAST), **options)
    finally:
        timed_upload.elapsed = time.monotonic() - start


# ---------------------------------------------------------------- faults that the upload survives

RECOVERABLE = {  # Faults(**options)
    "clean": {},
    "drop a request": dict(drop_requests={0, 7}),
    "drop a request, vehicle never re-asks": dict(drop_requests={0, 7}, rerequest_after=None),
    "repeat a request": dict(repeat_requests={2, 9}),
    "ask out of order": dict(out_of_order=True),
    "legacy MISSION_REQUEST": dict(legacy_requests=True),
    "final ACK lost": dict(drop_final_ack=True),
    "read-back reply lost": dict(drop_readback_items={0, 5}),
    "keeps the home it was sent": dict(overwrite_home=False),
    "everything at once": dict(drop_requests={3}, repeat_requests={5}, out_of_order=True, legacy_requests=True,
                               drop_readback_items={1}),
}


@pytest.mark.parametrize("name", list(RECOVERABLE))
def test_upload_stores_the_mission_exactly(items, name):
    faults = Faults(**RECOVERABLE[name])
    with VehicleEmulator(faults) as vehicle:
        result = timed_upload(items, vehicle)
    assert result.verified and result.items == len(items)
    assert_stored_exactly(vehicle, items)
    assert vehicle.uploads_completed == 1
    if faults.repeat_requests or faults.drop_requests:
        assert vehicle.received.count("MISSION_ITEM_INT") > len(items)  # something was sent twice
    if faults.drop_final_ack:
        assert result.notes and "acknowledged" in result.notes[0]


def test_lost_requests_without_re_requests_recover_from_the_gcs_side(items):
    """The first request lost: MISSION_COUNT goes again. A later one lost: the repeat of the previous
    item earns INVALID_SEQUENCE, and the next item is offered unasked."""
    with VehicleEmulator(Faults(drop_requests={0, 7}, rerequest_after=None)) as vehicle:
        timed_upload(items, vehicle)
    assert vehicle.received.count("MISSION_COUNT") >= 2
    assert vehicle.received.count("MISSION_ITEM_INT") > len(items)
    assert_stored_exactly(vehicle, items)


def test_legacy_requests_are_answered_with_mission_item_int(items):
    with VehicleEmulator(Faults(legacy_requests=True)) as vehicle:
        timed_upload(items, vehicle)
    assert "MISSION_ITEM" not in vehicle.received and vehicle.received.count("MISSION_ITEM_INT") == len(items)


def test_clear_all_goes_first_when_asked(items):
    with VehicleEmulator() as vehicle:
        timed_upload(items, vehicle, clear=True)
    assert vehicle.received.index("MISSION_CLEAR_ALL") < vehicle.received.index("MISSION_COUNT")
    assert_stored_exactly(vehicle, items)


def test_a_full_size_mission_uploads_exactly():
    plan = small_plan(n_passes=4, points_per_pass=250)
    mission = plan_missions(plan, route_from_plan(plan, 0.0), ExportSettings(max_items=2000))[0][:655]
    assert len(mission) == 655
    with VehicleEmulator() as vehicle:
        timed_upload(mission, vehicle)
    assert_stored_exactly(vehicle, mission)


def test_udpin_link_where_the_vehicle_sends_first(items):
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    with VehicleEmulator(gcs_port=port) as vehicle:
        assert vehicle.connection_string == f"udpin:127.0.0.1:{port}"
        timed_upload(items, vehicle)
    assert_stored_exactly(vehicle, items)


# ---------------------------------------------------------------- faults that end in a clear error

def test_a_vehicle_with_room_for_too_few_items_is_a_clear_error(items):
    with VehicleEmulator(Faults(capacity=4)) as vehicle:
        with pytest.raises(RiverCoverError, match=r"room for only 4 mission items.*BRD_SD_MISSION"):
            timed_upload(items, vehicle)
    assert vehicle.stored == [] and "MISSION_ITEM_INT" not in vehicle.received


def test_no_space_at_item_level_names_the_limit(items):
    with VehicleEmulator(Faults(reject_item=(4, mavlink2.MAV_MISSION_NO_SPACE))) as vehicle:
        with pytest.raises(RiverCoverError, match=r"MAV_MISSION_NO_SPACE.*--max-items.*655.*BRD_SD_MISSION"):
            timed_upload(items, vehicle)


def test_a_vehicle_that_never_answers_is_given_up_on(items):
    with VehicleEmulator(Faults(silent=True)) as vehicle:
        with pytest.raises(RiverCoverError, match="never asked for the"):
            timed_upload(items, vehicle)
    assert vehicle.received.count("MISSION_COUNT") == FAST.retries + 1


def test_no_heartbeat_is_a_clear_error_within_the_timeout(items):
    with VehicleEmulator(Faults(no_heartbeat=True)) as vehicle:
        with pytest.raises(RiverCoverError, match="no vehicle heartbeat .* within 1 s"):
            timed_upload(items, vehicle, timeouts=LinkTimeouts(heartbeat=1.0, item=0.2, retries=2))
    assert timed_upload.elapsed >= 1.0 and "MISSION_COUNT" not in vehicle.received  # waited, sent nothing


def test_a_vehicle_that_stops_asking_mid_upload(items):
    faults = Faults(silent_after_item=5)
    with VehicleEmulator(faults) as vehicle:
        with pytest.raises(RiverCoverError, match="stopped asking for items after item 5"):
            timed_upload(items, vehicle)
    assert vehicle.received.count("MISSION_ITEM_INT") <= 6 + FAST.retries  # items 0-5, then item 5 retried


MISSION_RESULTS = [r for r in mavlink2.enums["MAV_MISSION_RESULT"]
                   if r not in (mavlink2.MAV_MISSION_ACCEPTED, mavlink2.MAV_MISSION_INVALID_SEQUENCE,
                                mavlink2.MAV_MISSION_RESULT_ENUM_END)]


@pytest.mark.parametrize("result", MISSION_RESULTS, ids=lambda r: mavlink2.enums["MAV_MISSION_RESULT"][r].name)
def test_every_refusal_is_named(items, result):
    name = mavlink2.enums["MAV_MISSION_RESULT"][result].name
    with VehicleEmulator(Faults(reject_item=(4, result))) as vehicle:
        with pytest.raises(RiverCoverError, match=name) as error:
            timed_upload(items, vehicle)
    if result != mavlink2.MAV_MISSION_NO_SPACE:
        assert "after item 4" in str(error.value)
    assert vehicle.received.count("MISSION_ITEM_INT") <= 5 + FAST.retries  # nothing after the refusal but retries


def test_invalid_sequence_as_a_refusal_ends_in_bounded_time(items):
    with VehicleEmulator(Faults(reject_item=(4, mavlink2.MAV_MISSION_INVALID_SEQUENCE))) as vehicle:
        with pytest.raises(RiverCoverError, match="stopped asking"):
            timed_upload(items, vehicle)
    assert vehicle.received.count("MISSION_ITEM_INT") <= 5 + FAST.retries  # items 0-4, then item 4 retried


def test_a_read_back_that_differs_is_an_error(items):
    with VehicleEmulator(Faults(corrupt_item=5)) as vehicle:
        with pytest.raises(RiverCoverError, match="differs from the one sent: item 5: position"):
            timed_upload(items, vehicle)


def test_without_verify_a_missing_final_ack_is_an_error(items):
    with VehicleEmulator(Faults(drop_final_ack=True)) as vehicle:
        with pytest.raises(RiverCoverError, match="never acknowledged"):
            timed_upload(items, vehicle, verify=False)
    assert "MISSION_REQUEST_LIST" not in vehicle.received


def test_compare_ignores_home_position_but_not_commands(items):
    moved_home = [type(items[0])(16, 0, lat=1.0, lon=2.0)] + list(items[1:])
    assert compare_missions(items, moved_home) == []
    assert compare_missions(items, items[:-1]) == [f"the vehicle holds {len(items) - 1} items, {len(items)} were sent"]
    swapped = list(items)
    swapped[1] = items[2]
    assert compare_missions(items, swapped)[0].startswith("item 1 is command 16")


# ---------------------------------------------------------------- connections and files

@pytest.mark.parametrize("text, expected", [
    ("udpout:127.0.0.1:14550", ("udpout:127.0.0.1:14550", {})),
    ("udpin:0.0.0.0:14550", ("udpin:0.0.0.0:14550", {})),
    ("tcp:localhost:5760", ("tcp:localhost:5760", {})),
    ("serial:/dev/ttyUSB0:57600", ("/dev/ttyUSB0", {"baud": 57600})),
    ("serial:/dev/ttyACM0", ("/dev/ttyACM0", {"baud": 115200})),
    ("serial:COM3:57600", ("COM3", {"baud": 57600})),
    ("/dev/ttyACM0", ("/dev/ttyACM0", {"baud": 115200})),
])
def test_connection_strings(text, expected):
    assert parse_connection(text) == expected


@pytest.mark.parametrize("text", ["udpout:127.0.0.1", "udpin::14550", "tcp:host:port", "udpout:h:70000",
                                  "localhost:14550", "bluetooth:x", "", "serial:"])
def test_bad_connection_strings_are_refused_not_exited(text):
    with pytest.raises(RiverCoverError, match="udpout:HOST:PORT"):
        parse_connection(text)


def test_unreachable_tcp_is_a_clear_error(items):
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    with pytest.raises(RiverCoverError, match="cannot reach"):
        upload_mission(items, f"tcp:127.0.0.1:{port}", timeouts=FAST)


def test_load_mission_reads_waypoints_and_plan(tmp_path, items):
    plan = small_plan()
    for extension in (".waypoints", ".plan"):
        path = write_output(plan, str(tmp_path / f"m{extension}"), max_deviation=0.0, transit_speed=2.5, rtl=True)[0]
        assert compare_missions(items, load_mission(path)) == []
    with pytest.raises(RiverCoverError, match=r"\.waypoints or \.plan"):
        load_mission(str(tmp_path / "m.gpx"))
    with pytest.raises(RiverCoverError, match="not found"):
        load_mission(str(tmp_path / "missing.waypoints"))


# ---------------------------------------------------------------- rivercover upload

def _cli_args(mission_file, vehicle, *extra):
    return ["upload", mission_file, "--connection", vehicle.connection_string, "--timeout", "2",
            "--item-timeout", "0.2", "--retries", "3", *extra]


def test_cli_upload_succeeds_with_progress_on_stderr(mission_file, capsys):
    with VehicleEmulator(Faults(drop_requests={3})) as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle)) == 0
    out, err = capsys.readouterr()
    assert "read back and verified" in out
    assert "waiting for a vehicle heartbeat" in err and "they match" in err
    assert_stored_exactly(vehicle, load_mission(mission_file))


def test_cli_upload_quiet(mission_file, capsys):
    with VehicleEmulator() as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle, "--quiet")) == 0
    out, err = capsys.readouterr()
    assert err == "" and out.startswith("uploaded")


def test_cli_upload_failure_exits_2_with_the_reason(mission_file, capsys):
    with VehicleEmulator(Faults(capacity=5)) as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle)) == 2
    err = capsys.readouterr().err
    assert "rivercover: error:" in err and "room for only 5" in err and "BRD_SD_MISSION" in err


def test_cli_upload_bad_connection_exits_2(mission_file, capsys):
    assert cli.main(["upload", mission_file, "--connection", "udpout:nowhere"]) == 2
    assert "is not one of" in capsys.readouterr().err


# ---------------------------------------------------------------- capacity: a mission longer than the vehicle holds

@pytest.fixture(scope="module")
def long_mission():
    plan = small_plan(n_passes=4, points_per_pass=250)
    mission = plan_missions(plan, route_from_plan(plan, 0.0), ExportSettings(max_items=2000, transit_speed=2.5))[0]
    return mission[:900]


def test_a_900_item_mission_stores_the_part_that_fits_and_leaves_the_rest(long_mission, tmp_path, capsys):
    path = str(tmp_path / "long.waypoints")
    with open(path, "w") as fh:
        fh.write(format_waypoints(long_mission))
    with VehicleEmulator() as vehicle:  # 655 slots, as a 16 KB board
        assert cli.main(_cli_args(path, vehicle, "--quiet")) == 0
    out, err = capsys.readouterr()
    parts = split_items(long_mission, 655)
    assert [len(p) for p in parts] == [655, 248]  # the second: home, speed, the last waypoint of the first, the rest
    assert_stored_exactly(vehicle, parts[0])
    assert "holds 655 mission items and the mission has 900: uploading part 1 of 2 (655 items)" in err
    assert "long_02.waypoints (248 items)" in err and "--part 2" in err
    assert sorted(os.listdir(tmp_path)) == ["long.waypoints", "long_01.waypoints", "long_02.waypoints"]
    assert compare_missions(parts[1], load_mission(str(tmp_path / "long_02.waypoints"))) == []
    # together the parts drive every waypoint of the mission, in order, the joint once
    nav = [(i.lat_e7, i.lon_e7) for i in long_mission[1:] if i.command == 16]
    joined = [(i.lat_e7, i.lon_e7) for i in parts[0][1:] if i.command == 16] + \
             [(i.lat_e7, i.lon_e7) for i in parts[1][1:] if i.command == 16][1:]
    assert joined == nav
    assert parts[1][1].command == 178 and parts[1][1].params == parts[0][max(
        k for k, i in enumerate(parts[0]) if i.command == 178)].params  # the speed in force
    with VehicleEmulator() as vehicle:
        assert cli.main(_cli_args(path, vehicle, "--quiet", "--part", "2")) == 0
    assert_stored_exactly(vehicle, parts[1])
    assert "uploading part 2 of 2" in capsys.readouterr().err


def test_the_capacity_is_found_by_counts_alone(long_mission):
    with VehicleEmulator(Faults(capacity=321)) as vehicle:
        report = timed_upload(long_mission, vehicle)
    assert report.items == 321 and len(vehicle.stored) == 321
    counts = vehicle.received.count("MISSION_COUNT")
    assert counts <= 2 + int(np.ceil(np.log2(900)))  # the first count, the bisection, the upload
    assert vehicle.uploads_completed == 1


def test_a_part_beyond_the_last_is_refused(long_mission, tmp_path, capsys):
    path = str(tmp_path / "long.waypoints")
    with open(path, "w") as fh:
        fh.write(format_waypoints(long_mission))
    with VehicleEmulator() as vehicle:
        assert cli.main(_cli_args(path, vehicle, "--part", "3")) == 2
    assert "splits into 2 parts of at most 655 items; there is no part 3" in capsys.readouterr().err
    assert vehicle.stored == []


# ---------------------------------------------------------------- fence and rally points

@pytest.fixture
def fenced_plan_file(tmp_path):
    plan = small_plan()
    water = shapely.box(499_950.0, 3_739_900.0, 500_450.0, 3_740_120.0)
    return write_output(plan, str(tmp_path / "fenced.plan"), max_deviation=0.0, water=water)[0]


def test_plan_upload_sends_fence_and_rally_and_reads_them_back(fenced_plan_file, capsys):
    contents = read_plan_file(fenced_plan_file)
    assert contents.fence and len(contents.rally) == 2  # the launch and where the mission ends
    with VehicleEmulator() as vehicle:
        assert cli.main(_cli_args(fenced_plan_file, vehicle, "--quiet")) == 0
    out = capsys.readouterr().out
    assert f"{len(contents.fence)} fence items, 2 rally items" in out
    assert [(f.command, f.params[0], f.x, f.y) for f in vehicle.fence] == \
        [(i.command, i.params[0], i.lat_e7, i.lon_e7) for i in contents.fence]
    assert [(r.command, r.x, r.y) for r in vehicle.rally] == [(5100, r.lat_e7, r.lon_e7) for r in contents.rally]
    assert_stored_exactly(vehicle, contents.mission)
    first = vehicle.received.index("MISSION_COUNT")
    assert vehicle.received.count("MISSION_REQUEST_LIST") == 3  # mission, fence and rally each read back
    assert first == 0


def test_no_fence_uploads_the_mission_only(fenced_plan_file):
    with VehicleEmulator() as vehicle:
        assert cli.main(_cli_args(fenced_plan_file, vehicle, "--quiet", "--no-fence")) == 0
    assert vehicle.fence == [] and vehicle.rally == [] and vehicle.stored


def test_a_fence_the_vehicle_cannot_hold_leaves_its_mission_alone(fenced_plan_file, capsys):
    fence_items = len(read_plan_file(fenced_plan_file).fence)
    with VehicleEmulator(Faults(fence_capacity=fence_items - 1)) as vehicle:
        assert cli.main(_cli_args(fenced_plan_file, vehicle, "--quiet")) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "fence store has no room" in err[0] and "--fence-vertices" in err[0]
    assert vehicle.stored == [] and vehicle.fence == []


@pytest.fixture
def fenced_waypoints_file(tmp_path):
    plan = small_plan()
    water = shapely.box(499_950.0, 3_739_900.0, 500_450.0, 3_740_120.0)
    written = write_output(plan, str(tmp_path / "fenced.waypoints"), max_deviation=0.0, water=water)
    assert sorted(os.path.basename(p) for p in written) == ["fenced.fence", "fenced.rally", "fenced.rivercover.geojson",
                                                           "fenced.waypoints"]
    return written[0]


def test_waypoints_upload_sends_the_fence_and_rally_files_beside_it(fenced_waypoints_file, capsys):
    """A .waypoints carries no fence: the .fence and .rally files written beside it go up as the
    FENCE and RALLY mission types, each read back, as a .plan's do."""
    fence = load_mission_file(fenced_waypoints_file).fence
    fence_file = fenced_waypoints_file.replace(".waypoints", ".fence")
    with open(fence_file) as fh:  # the fence file's items, as MAVProxy's `fence load` reads them
        assert len(fh.read().strip().splitlines()) == 1 + len(fence) >= 5
    with VehicleEmulator() as vehicle:
        assert cli.main(_cli_args(fenced_waypoints_file, vehicle, "--quiet")) == 0
    assert f"{len(fence)} fence items, 2 rally items" in capsys.readouterr().out
    assert [(f.command, f.params[0], f.x, f.y) for f in vehicle.fence] == \
        [(i.command, i.params[0], i.lat_e7, i.lon_e7) for i in fence]
    assert {f.command for f in vehicle.fence} == {5001}  # MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION
    assert [r.command for r in vehicle.rally] == [5100, 5100]
    assert vehicle.received.count("MISSION_REQUEST_LIST") == 3  # mission, fence and rally each read back
    assert_stored_exactly(vehicle, load_mission(fenced_waypoints_file))


def test_waypoints_upload_without_the_fence(fenced_waypoints_file, tmp_path):
    with VehicleEmulator() as vehicle:
        assert cli.main(_cli_args(fenced_waypoints_file, vehicle, "--quiet", "--no-fence")) == 0
    assert vehicle.fence == [] and vehicle.rally == [] and vehicle.stored
    for suffix in (".fence", ".rally"):  # a .waypoints alone (as other planners write it): the mission only
        os.remove(fenced_waypoints_file.replace(".waypoints", suffix))
    with VehicleEmulator() as vehicle:
        assert cli.main(_cli_args(fenced_waypoints_file, vehicle, "--quiet")) == 0
    assert vehicle.fence == [] and vehicle.rally == [] and vehicle.stored


# ---------------------------------------------------------------- signed links

KEY = bytes(range(7, 39))


@pytest.fixture
def key_file(tmp_path):
    path = tmp_path / "vehicle.key"
    path.write_text(KEY.hex() + "\n")
    return str(path)


def test_the_right_key_stores_the_mission_exactly(mission_file, key_file, capsys):
    with VehicleEmulator(Faults(signing_key=KEY)) as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle, "--signing-key", key_file)) == 0
    assert_stored_exactly(vehicle, load_mission(mission_file))
    out, err = capsys.readouterr()
    assert KEY.hex() not in out + err and "read back and verified" in out


def test_an_unsigned_upload_is_refused(mission_file, capsys):
    with VehicleEmulator(Faults(signing_key=KEY)) as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle, "--quiet")) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "accepts only signed commands" in err[0] and "--signing-key" in err[0]
    assert vehicle.stored == [] and vehicle.rejected_messages > 0


def test_a_wrong_key_is_refused(mission_file, tmp_path, capsys):
    wrong = tmp_path / "wrong.key"
    wrong.write_bytes(bytes(32))
    with VehicleEmulator(Faults(signing_key=KEY)) as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle, "--quiet", "--signing-key", str(wrong))) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "signed with another key" in err[0]
    assert vehicle.stored == [] and vehicle.rejected_messages > 0


@pytest.mark.parametrize("content", [b"short", bytes(31), bytes(33), b"ab" * 31, b"zz" * 32])
def test_a_key_file_that_is_not_32_bytes_or_64_hex_digits_is_refused(mission_file, tmp_path, capsys, content):
    bad = tmp_path / "bad.key"
    bad.write_bytes(content)
    with VehicleEmulator(Faults(signing_key=KEY)) as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle, "--signing-key", str(bad))) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"holds {len(content)} bytes" in err[0] and "64 hex digits" in err[0]
    assert "MISSION_COUNT" not in vehicle.received
    assert sorted(os.listdir(tmp_path)) == ["bad.key", "mission.rivercover.geojson", "mission.waypoints"]


def test_a_raw_key_file_works_and_timestamps_only_move_forward(tmp_path):
    raw = tmp_path / "raw.key"
    raw.write_bytes(KEY)
    assert read_signing_key(str(raw)) == KEY
    first = next_timestamp()
    assert next_timestamp(now=time.time() - 3600) > first  # a clock set back does not move it back


# ---------------------------------------------------------------- the fence store in bytes (issue 24)

LAT0, LON0 = ARDUPILOT_HOME


def _ring(n: int, radius_m: float, north_m: float = 0.0) -> list[tuple[float, float]]:
    angles = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    lat = LAT0 + (north_m + radius_m * np.cos(angles)) / 111_320.0
    lon = LON0 + radius_m * np.sin(angles) / (111_320.0 * np.cos(np.radians(LAT0)))
    return list(zip(lat, lon))


def fence_of(sizes, circles: int = 0, inclusion_circles: int = 0):
    """An inclusion polygon of sizes[0] vertices, exclusions of the other sizes inside it, then
    exclusion and inclusion circles (radii that float32 does not hold exactly)."""
    polygons = [(True, _ring(sizes[0], 400.0))] + [(False, _ring(v, 20.0, north_m=60.0 * k))
                                                   for k, v in enumerate(sizes[1:], start=1)]
    items = fence_items(polygons)
    items += [fence_circle_item(False, LAT0 - 0.001 + 0.0002 * k, LON0 + 1e-7 * k, 8.3 + 0.7 * k)
              for k in range(circles)]
    items += [fence_circle_item(True, LAT0, LON0, 450.1 + k) for k in range(inclusion_circles)]
    return items


def upload_fence(vehicle, fence, items, **options):
    return upload_file(MissionFile("", list(items), list(fence)), vehicle.connection_string, FAST,
                       UploadOptions(**options))


def assert_fence_stored(vehicle, fence) -> None:
    assert [(f.command, f.x, f.y) for f in vehicle.fence] == [(i.command, i.lat_e7, i.lon_e7) for i in fence]
    assert all(float32_equal(f.params[0], i.params[0]) for f, i in zip(vehicle.fence, fence))


@pytest.mark.parametrize("sizes, circles, expected_bytes", [([83], 0, 671), ([60], 10, 617), ([40, 4, 4], 3, 434)])
def test_a_fence_within_the_672_byte_store_is_stored_and_read_back(items, sizes, circles, expected_bytes):
    fence = fence_of(sizes, circles)
    assert fence_items_bytes(fence) == expected_bytes <= FENCE_STORE_BYTES
    with VehicleEmulator() as vehicle:
        result = upload_fence(vehicle, fence, items)
    assert result.verified and result.fence_items == len(fence)
    assert_fence_stored(vehicle, fence)
    assert_stored_exactly(vehicle, items)


def test_one_84_vertex_polygon_is_refused_after_its_last_item_as_ardupilot_does(items):
    """679 bytes: the count of 84 is accepted, every item is asked for, the last is answered with
    MAV_MISSION_ERROR and "Fence exceeds storage size"; the vehicle keeps the fence it had."""
    before = fence_of([20])
    fence = fence_of([84])
    assert fence_items_bytes(fence) == 679
    with VehicleEmulator() as vehicle:
        upload_fence(vehicle, before, items)
        stored_before = list(vehicle.fence)
        sent_before = vehicle.received.count("MISSION_ITEM_INT")
        with pytest.raises(RiverCoverError) as error:
            upload_fence(vehicle, fence, items)
    assert vehicle.received.count("MISSION_ITEM_INT") - sent_before == 84  # every item asked for once
    assert (mavlink2.MAV_SEVERITY_WARNING, "Fence exceeds storage size") in vehicle.texts
    assert vehicle.fence == stored_before
    message = str(error.value)
    assert "\n" not in message
    for part in ("refused the fence after item 83 of 84: MAV_MISSION_ERROR", 'it said "Fence exceeds storage size"',
                 "679 bytes", "1 polygon of 84 vertices", "holds 672", "--fence-vertices 83 or fewer", "--no-fence",
                 "nothing of this upload is on the vehicle (the mission was not sent)"):
        assert part in message
    assert "mission after" not in message and "is it running one" not in message


def test_a_fence_of_exactly_672_bytes_before_its_end_marker_is_taken_and_then_corrupt(items):
    """80 + 3 vertices in two polygons: 673 bytes with the end marker. ArduPilot's check passes (672 is
    not more than 672), the ACK says accepted, then "Fence corrupt" and no usable fence."""
    fence = fence_of([80, 3])
    assert fence_items_bytes(fence) == FENCE_STORE_BYTES + 1
    with VehicleEmulator() as vehicle:
        with pytest.raises(RiverCoverError) as error:
            upload_fence(vehicle, fence, items)
    assert vehicle.fence == [] and vehicle.stored == []
    assert (mavlink2.MAV_SEVERITY_WARNING, "Fence corrupt") in vehicle.texts
    message = str(error.value)
    for part in ('took the fence (83 items) and then said "Fence corrupt"', "no usable fence", "reads back 0 items",
                 "673 bytes", "2 polygons of 80 + 3 vertices", "--fence-vertices 82 or fewer", "--no-fence"):
        assert part in message


def test_a_corrupt_fence_is_reported_without_the_read_back_too(items):
    with VehicleEmulator() as vehicle:
        with pytest.raises(RiverCoverError, match='then said "Fence corrupt": it holds no usable fence now; '):
            upload_fence(vehicle, fence_of([80, 3]), items, verify=False)
    assert "MISSION_REQUEST_LIST" not in vehicle.received


def test_the_fence_count_handshake_takes_84_items_and_refuses_85_with_the_vehicles_words(items):
    fence = fence_of([40, 40, 5])  # 85 items, 691 bytes
    with VehicleEmulator() as vehicle:
        with pytest.raises(RiverCoverError) as error:
            upload_fence(vehicle, fence, items)
    assert "MISSION_ITEM_INT" not in vehicle.received  # refused at the count, before any item
    assert vehicle.texts == [(mavlink2.MAV_SEVERITY_WARNING, "Only 84 items are supported")]
    message = str(error.value)
    for part in ("fence store has no room for 85 fence items (MAV_MISSION_NO_SPACE)",
                 'it said "Only 84 items are supported"', "691 bytes", "3 polygons of 40 + 40 + 5 vertices",
                 "--fence-vertices 82 or fewer", "--no-fence"):
        assert part in message


def test_a_board_with_a_larger_fence_store_takes_what_a_16_kb_board_refuses(items):
    fence = fence_of([84])
    with VehicleEmulator(Faults(fence_store_bytes=1024)) as vehicle:
        upload_fence(vehicle, fence, items)
    assert_fence_stored(vehicle, fence)


def test_the_vehicle_says_how_many_mission_items_it_holds_when_a_count_does_not_fit(long_mission):
    with VehicleEmulator() as vehicle:
        timed_upload(long_mission, vehicle)
    assert (mavlink2.MAV_SEVERITY_WARNING, "Only 655 items are supported") in vehicle.texts
    assert vehicle.texts[-1] == (mavlink2.MAV_SEVERITY_INFO, "Flight plan received")


def test_a_fence_too_big_for_a_16_kb_board_is_said_before_it_is_sent(items):
    said = []
    with VehicleEmulator(Faults(fence_store_bytes=1024)) as vehicle:
        upload_file(MissionFile("", list(items), fence_of([84])), vehicle.connection_string, FAST,
                    progress=lambda _f, message="": said.append(message))
    assert any("679 bytes" in m and "such a board will refuse it" in m for m in said)


# ---------------------------------------------------------------- what a failed upload leaves on the vehicle

def test_rally_points_refused_after_the_fence_say_the_fence_is_stored(fenced_plan_file, capsys):
    contents = read_plan_file(fenced_plan_file)
    with VehicleEmulator(Faults(rally_capacity=0)) as vehicle:
        assert cli.main(_cli_args(fenced_plan_file, vehicle, "--quiet")) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert f"rally store has no room for {len(contents.rally)} rally points" in err[0]
    assert 'it said "Only 0 items are supported"' in err[0]
    assert "--no-fence" in err[0] and "fence store" not in err[0]
    assert err[0].endswith("the fence is on the vehicle, the rally points are not, and the mission was not sent")
    assert [(f.x, f.y) for f in vehicle.fence] == [(i.lat_e7, i.lon_e7) for i in contents.fence]
    assert vehicle.rally == [] and vehicle.stored == []


def test_a_mission_refused_half_way_says_what_the_vehicle_now_holds(fenced_plan_file, capsys):
    """ArduPilot stores mission items as they arrive: refused at item 4, it holds items 0-3 of this
    mission, after the fence and rally points that went first."""
    mission = read_plan_file(fenced_plan_file).mission
    with VehicleEmulator(Faults(reject_item=(4, mavlink2.MAV_MISSION_ERROR))) as vehicle:
        assert cli.main(_cli_args(fenced_plan_file, vehicle, "--quiet")) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "refused the mission after item 4: MAV_MISSION_ERROR" in err[0]
    assert err[0].endswith(f"the fence and the rally points are on the vehicle, and the vehicle holds 4 of the "
                           f"{len(mission)} mission items of this upload (ArduPilot stores each as it arrives): "
                           "upload again before it drives")
    assert len(vehicle.stored) == 4 and vehicle.fence and vehicle.rally


def test_a_link_lost_mid_mission_says_how_much_of_it_the_vehicle_holds(items):
    with VehicleEmulator(Faults(silent_after_item=5)) as vehicle:
        with pytest.raises(RiverCoverError) as error:
            timed_upload(items, vehicle)
    assert len(vehicle.stored) == 6
    assert str(error.value).endswith(f"the link was lost; the vehicle holds 6 of the {len(items)} mission items "
                                     "of this upload (ArduPilot stores each as it arrives): upload again before it "
                                     "drives")


def test_a_mission_only_refusal_adds_nothing_about_other_stores(items):
    with VehicleEmulator(Faults(reject_item=(0, mavlink2.MAV_MISSION_UNSUPPORTED_FRAME))) as vehicle:
        with pytest.raises(RiverCoverError) as error:
            timed_upload(items, vehicle)
    assert str(error.value).endswith("MAV_MISSION_UNSUPPORTED_FRAME (Coordinate frame is not supported)")


# ---------------------------------------------------------------- a signing vehicle on a link that lets unsigned in

def test_an_unsigned_upload_over_a_link_that_lets_it_through_warns_that_the_vehicle_signs(mission_file, capsys):
    with VehicleEmulator(Faults(signing_key=KEY, accepts_unsigned=True)) as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle, "--quiet")) == 0
    assert_stored_exactly(vehicle, load_mission(mission_file))
    assert vehicle.rejected_messages == 0
    out, err = capsys.readouterr()
    assert "read back and verified" in out
    (warning,) = err.strip().splitlines()
    assert warning.startswith("upload: warning: the vehicle signs its messages")
    for part in ("USB port (SERIAL0)", "telemetry radio", "--signing-key"):
        assert part in warning
    with VehicleEmulator(Faults(signing_key=KEY, accepts_unsigned=True)) as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle)) == 0
    err = capsys.readouterr().err.splitlines()
    sending = next(k for k, line in enumerate(err) if line.startswith("upload: sending"))
    assert err.count(warning) == 1 and err.index(warning) < sending  # said once, before anything is sent


def test_no_signing_warning_with_the_key(mission_file, key_file, capsys):
    with VehicleEmulator(Faults(signing_key=KEY, accepts_unsigned=True)) as vehicle:
        assert cli.main(_cli_args(mission_file, vehicle, "--quiet", "--signing-key", key_file)) == 0
    assert capsys.readouterr().err == ""


# ---------------------------------------------------------------- fences with circles

def test_plan_circles_are_read_as_fence_circle_items_and_written_back(tmp_path, items):
    fence = fence_of([30, 5], circles=3, inclusion_circles=1)
    path = tmp_path / "circles.plan"
    path.write_text(format_plan(list(items), 1.5, fence, [rally_item(LAT0, LON0)]))
    doc = json.loads(path.read_text())
    circles = doc["geoFence"]["circles"]
    assert [c["inclusion"] for c in circles] == [False, False, False, True]
    assert circles[0] == {"circle": {"center": [fence[35].lat, fence[35].lon], "radius": 8.3}, "inclusion": False,
                          "version": 1}
    assert [len(p["polygon"]) for p in doc["geoFence"]["polygons"]] == [30, 5]
    read = read_plan_file(str(path)).fence
    assert [i.command for i in read] == [5001] * 30 + [5002] * 5 + [5004] * 3 + [5003]
    assert compare_missions(fence, read, mission_type=mavlink2.MAV_MISSION_TYPE_FENCE) == []


def test_a_plan_with_fence_circles_uploads_and_reads_back(tmp_path, items):
    fence = fence_of([60], circles=10)
    path = tmp_path / "circles.plan"
    path.write_text(format_plan(list(items), 1.5, fence))
    with VehicleEmulator() as vehicle:
        result = upload_file(load_mission_file(str(path)), vehicle.connection_string, FAST)
    assert result.verified and result.fence_items == 70
    assert_fence_stored(vehicle, fence)
    assert {f.command for f in vehicle.fence} == {5001, 5004}


def test_a_fence_file_with_circles_beside_a_waypoints_mission_uploads(tmp_path, items):
    fence = fence_of([20], circles=2, inclusion_circles=1)
    (tmp_path / "m.waypoints").write_text(format_waypoints(list(items)))
    (tmp_path / "m.fence").write_text(format_waypoints(fence))
    mission = load_mission_file(str(tmp_path / "m.waypoints"))
    assert [i.command for i in mission.fence][-3:] == [5004, 5004, 5003]
    with VehicleEmulator() as vehicle:
        upload_file(mission, vehicle.connection_string, FAST)
    assert_fence_stored(vehicle, fence)


@pytest.mark.parametrize("circle", [{"center": [33.7, -80.6], "radius": 0}, {"center": [33.7], "radius": 5},
                                    {"radius": 5}, {"center": [33.7, -80.6], "radius": "5"}, None])
def test_a_plan_circle_without_a_centre_or_a_positive_radius_is_one_line(tmp_path, items, circle):
    doc = json.loads(format_plan(list(items), 1.5))
    doc["geoFence"]["circles"] = [{"circle": circle, "inclusion": False, "version": 1}]
    path = tmp_path / "bad.plan"
    path.write_text(json.dumps(doc))
    with pytest.raises(RiverCoverError, match=r"fence circle 1 needs a circle with a center \[lat, lon\] and a "
                                              r"radius above 0 m"):
        read_plan_file(str(path))
