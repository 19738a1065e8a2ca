"""rivercover:uploadmission: a mission file to the vehicle over MAVLink, read back and compared."""
from __future__ import annotations

from qgis.core import QgsProcessingOutputBoolean, QgsProcessingOutputNumber, QgsProcessingOutputString

from ..parameters import values_of
from .base import RiverCoverAlgorithm


class UploadMissionAlgorithm(RiverCoverAlgorithm):
    NAME = "uploadmission"
    DISPLAY = "Upload a mission to the vehicle (MAVLink)"
    GROUP_ID = "mission"
    OPTIONS = "UPLOAD"
    HELP = (
        "<p>Uploads a .waypoints or .plan mission to an ArduPilot vehicle over MAVLink (MISSION_COUNT, "
        "MISSION_REQUEST(_INT), MISSION_ITEM_INT, MISSION_ACK), then reads it back and compares it item by "
        "item (item 0, home, only by command: ArduPilot keeps its own).</p>"
        "<p><b>CONNECTION</b>: udpout:HOST:PORT, udpin:HOST:PORT, tcp:HOST:PORT or serial:DEVICE:BAUD (e.g. "
        "tcp:127.0.0.1:5760 for SITL, udpin:0.0.0.0:14550, serial:/dev/ttyACM0:115200). Silent links are retried "
        "<b>RETRIES</b> times, <b>ITEM_TIMEOUT</b> seconds each; <b>NO_VERIFY</b> skips the read-back. A .plan's "
        "geofence and rally points, or the .fence and .rally files beside a .waypoints, go first (unless "
        "<b>NO_FENCE</b>). A vehicle that holds fewer items than the mission answers NO_SPACE at once: its "
        "capacity is found by further counts, the parts that fit are written beside the mission as MISSION_01, "
        "MISSION_02, ... and part <b>PART</b> is uploaded. <b>SIGNING_KEY</b>: a file of the vehicle's 32-byte "
        "MAVLink 2 signing key (or its 64 hex digits) for vehicles that accept only signed messages.</p>"
    )

    def define(self):
        self.addOutput(QgsProcessingOutputNumber("ITEMS", "Items uploaded"))
        self.addOutput(QgsProcessingOutputBoolean("VERIFIED", "Read back and verified"))
        self.addOutput(QgsProcessingOutputString("SUMMARY", "Summary"))
        self.addOutput(QgsProcessingOutputNumber("TARGET_SYSTEM", "Vehicle system id"))

    def check(self, parameters, context):
        text = (self.parameterAsString(parameters, "CONNECTION", context) or "").strip()
        if not text:
            from rivercover_core.options import CONNECTIONS

            return f"{self.term('CONNECTION')} is empty; give {CONNECTIONS}"
        from rivercover_core.errors import RiverCoverError
        from rivercover_core.mission.upload import parse_connection

        try:
            parse_connection(text)
        except RiverCoverError as exc:
            return f"{self.term('CONNECTION')}: {exc}"
        return None

    def perform(self, parameters, context, feedback):
        from rivercover_core.mission.signing import read_signing_key
        from rivercover_core.mission.upload import LinkTimeouts, UploadOptions, load_mission_file, upload_file

        from rivercover_core.options import UPLOAD

        values = values_of(self, UPLOAD, parameters, context)
        connection = values.connection.strip()
        key = read_signing_key(values.signing_key) if values.signing_key else None
        mission = load_mission_file(values.mission, fence=not values.no_fence)
        feedback.pushInfo(f"{len(mission.mission)} items, {len(mission.fence)} fence items, {len(mission.rally)} "
                          f"rally points from {values.mission}; connecting to {connection}")
        timeouts = LinkTimeouts(heartbeat=values.timeout, item=values.item_timeout, retries=values.retries)
        options = UploadOptions(clear=values.clear, verify=not values.no_verify, part=values.part, signing_key=key)
        with self.cancellable(feedback):  # upload_file closes the link however it ends
            report = upload_file(mission, connection, timeouts=timeouts, options=options,
                                 progress=self.progress(feedback))
        for note in report.notes:
            self.warn(feedback, note)
        feedback.pushInfo(report.summary())
        return {"ITEMS": report.items, "VERIFIED": bool(report.verified), "SUMMARY": report.summary(),
                "TARGET_SYSTEM": report.target_system}
