"""rivercover:uploadmission: a mission file to the vehicle over MAVLink, read back and compared."""
from __future__ import annotations

from qgis.core import (
    QgsProcessingOutputBoolean,
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

from .base import RiverCoverAlgorithm

CONNECTION_HELP = ("udpout:HOST:PORT, udpin:HOST:PORT, tcp:HOST:PORT or serial:DEVICE:BAUD (e.g. tcp:127.0.0.1:5760 "
                   "for SITL, udpin:0.0.0.0:14550, serial:/dev/ttyACM0:115200)")


class UploadMissionAlgorithm(RiverCoverAlgorithm):
    NAME = "uploadmission"
    DISPLAY = "Upload a mission to the vehicle (MAVLink)"
    GROUP = "Mission"
    GROUP_ID = "mission"
    HELP = (
        "<p>Uploads a .waypoints or .plan mission to an ArduPilot vehicle over MAVLink (MISSION_COUNT, "
        "MISSION_REQUEST(_INT), MISSION_ITEM_INT, MISSION_ACK), then reads it back and compares it item by "
        "item (item 0, home, only by command: ArduPilot keeps its own).</p>"
        f"<p><b>CONNECTION</b>: {CONNECTION_HELP}. Silent links are retried <b>RETRIES</b> times, "
        "<b>ITEM_TIMEOUT</b> seconds each. A .plan's geofence and rally points go first (unless "
        "<b>NO_FENCE</b>). A vehicle that holds fewer items than the mission answers NO_SPACE at once: its "
        "capacity is found by further counts, the parts that fit are written beside the mission as MISSION_01, "
        "MISSION_02, ... and part <b>PART</b> is uploaded. <b>SIGNING_KEY</b>: a file of the vehicle's 32-byte "
        "MAVLink 2 signing key (or its 64 hex digits) for vehicles that accept only signed messages.</p>"
    )

    def define(self):
        self.addParameter(QgsProcessingParameterFile(
            "MISSION", "Mission file (.waypoints or .plan)", QgsProcessingParameterFile.File,
            fileFilter="Missions (*.waypoints *.plan *.txt)"))
        self.addParameter(QgsProcessingParameterString("CONNECTION", f"MAVLink connection: {CONNECTION_HELP}",
                                                       "udpin:0.0.0.0:14550"))
        self.addParameter(QgsProcessingParameterNumber(
            "TIMEOUT", "Seconds to wait for the vehicle's heartbeat", QgsProcessingParameterNumber.Double, 10.0,
            minValue=0.1))
        self.addParameter(self.advanced(QgsProcessingParameterNumber(
            "ITEM_TIMEOUT", "Seconds to wait for each reply before resending", QgsProcessingParameterNumber.Double, 1.5,
            minValue=0.05)))
        self.addParameter(self.advanced(QgsProcessingParameterNumber(
            "RETRIES", "Resends after silence before giving up", QgsProcessingParameterNumber.Integer, 5, minValue=0)))
        self.addParameter(QgsProcessingParameterBoolean("CLEAR", "Clear the vehicle's mission first", False))
        self.addParameter(QgsProcessingParameterBoolean("VERIFY", "Read the mission back and compare", True))
        self.addParameter(self.advanced(QgsProcessingParameterNumber(
            "PART", "Part to upload when the vehicle holds fewer items than the mission",
            QgsProcessingParameterNumber.Integer, 1, minValue=1)))
        self.addParameter(self.advanced(QgsProcessingParameterBoolean(
            "NO_FENCE", "Upload the mission only, not the fence and rally points of a .plan", False)))
        self.addParameter(self.advanced(QgsProcessingParameterFile(
            "SIGNING_KEY", "MAVLink 2 signing key file (32 bytes or 64 hex digits)", QgsProcessingParameterFile.File,
            optional=True)))
        self.addOutput(QgsProcessingOutputNumber("ITEMS", "Items uploaded"))
        self.addOutput(QgsProcessingOutputBoolean("VERIFIED", "Read back and verified"))
        self.addOutput(QgsProcessingOutputString("SUMMARY", "Summary"))
        self.addOutput(QgsProcessingOutputNumber("TARGET_SYSTEM", "Vehicle system id"))

    def check(self, parameters, context):
        text = (self.parameterAsString(parameters, "CONNECTION", context) or "").strip()
        if not text:
            return f"CONNECTION is empty; give {CONNECTION_HELP}"
        from rivercover_core.errors import RiverCoverError
        from rivercover_core.mission.upload import parse_connection

        try:
            parse_connection(text)
        except RiverCoverError as exc:
            return f"CONNECTION: {exc}"
        return None

    def perform(self, parameters, context, feedback):
        from rivercover_core.mission.signing import read_signing_key
        from rivercover_core.mission.upload import LinkTimeouts, UploadOptions, load_mission_file, upload_file

        path = self.parameterAsFile(parameters, "MISSION", context)
        connection = self.parameterAsString(parameters, "CONNECTION", context).strip()
        key_path = self.parameterAsFile(parameters, "SIGNING_KEY", context) if parameters.get("SIGNING_KEY") else ""
        key = read_signing_key(key_path) if key_path else None
        mission = load_mission_file(path, fence=not self.parameterAsBool(parameters, "NO_FENCE", context))
        feedback.pushInfo(f"{len(mission.mission)} items, {len(mission.fence)} fence items, {len(mission.rally)} "
                          f"rally points from {path}; connecting to {connection}")
        timeouts = LinkTimeouts(heartbeat=self.parameterAsDouble(parameters, "TIMEOUT", context),
                                item=self.parameterAsDouble(parameters, "ITEM_TIMEOUT", context),
                                retries=self.parameterAsInt(parameters, "RETRIES", context))
        options = UploadOptions(clear=self.parameterAsBool(parameters, "CLEAR", context),
                                verify=self.parameterAsBool(parameters, "VERIFY", context),
                                part=self.parameterAsInt(parameters, "PART", context), signing_key=key)
        with self.cancellable(feedback):  # upload_file closes the link however it ends
            report = upload_file(mission, connection, timeouts=timeouts, options=options,
                                 progress=self.progress(feedback))
        for note in report.notes:
            feedback.reportError(note, False)
        feedback.pushInfo(report.summary())
        return {"ITEMS": report.items, "VERIFIED": bool(report.verified), "SUMMARY": report.summary(),
                "TARGET_SYSTEM": report.target_system}
