"""Upload a mission to an ArduPilot vehicle over MAVLink (pymavlink) and read it back to check it.

Protocol (MAVLink mission protocol, as ArduPilot speaks it):
    GCS MISSION_COUNT -> vehicle MISSION_REQUEST_INT(seq) or legacy MISSION_REQUEST(seq)
    -> GCS MISSION_ITEM_INT(seq) ... -> vehicle MISSION_ACK(result)
then MISSION_REQUEST_LIST -> MISSION_COUNT -> MISSION_REQUEST_INT(seq) -> MISSION_ITEM_INT, each item
compared with what was sent (item 0 only by command: ArduPilot keeps its own home there).

The same protocol with mission_type FENCE and RALLY carries the geofence and the rally points of a
.plan (sent first, so that a fence the vehicle refuses leaves its mission untouched). The mission's
MISSION_COUNT is answered at once with NO_SPACE when it does not fit: the vehicle's capacity is then
found by further counts (bisection), the mission is split into parts that fit, written beside it,
and the part asked for is uploaded, never a mission the vehicle can only half store.

Every wait is bounded: a silent vehicle gets `retries` resends of `item_timeout` seconds each, and a
whole transfer has an overall budget. ArduPilot answers a repeated item with MISSION_ACK
INVALID_SEQUENCE and asks again by itself a second later, so that ACK is not an error here.

What the vehicle says (STATUSTEXT) is kept: ArduPilot queues its reason for a refusal ("Fence
exceeds storage size", "Only 84 items are supported") and sends it after the MISSION_ACK, so a
refusal waits a moment for it and quotes it. A failed upload says which of fence, rally points and
mission it was, and what this upload left on the vehicle (ArduPilot stores mission and rally items
as they arrive, a fence only whole).

The modules, each importing only the ones before it: files (what a mission file asks to store), link (the
connection), messages (what the user is told), capacity (what fits), transfer (the protocol), store (the
upload of a file).
"""
from .files import MissionFile, load_mission, load_mission_file
from .link import LinkTimeouts, parse_connection
from .transfer import compare_missions
from .store import UploadOptions, UploadReport, upload_file, upload_mission
