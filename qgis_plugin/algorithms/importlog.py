"""rivercover:importlog: an ArduPilot log (.tlog, .bin) to the vehicle's track and its soundings."""
from __future__ import annotations

from qgis.core import QgsProcessing, QgsWkbTypes

from ..qgis_io import DOUBLE, INT, STRING, WGS84, feature, fields, point, polyline
from .base import RiverCoverAlgorithm
from .logoptions import log_options

TRACK_GAP_S = 10.0  # the track line is broken where fixes are further apart in time


class ImportLogAlgorithm(RiverCoverAlgorithm):
    NAME = "importlog"
    DISPLAY = "Import a survey log (track and soundings)"
    GROUP_ID = "survey"
    OPTIONS = "IMPORTLOG"
    HELP = (
        "<p>Reads what the vehicle logged: an ArduPilot telemetry log (.tlog, as MAVProxy, Mission Planner or "
        "QGroundControl record it) or a DataFlash log (.bin from the autopilot's SD card).</p>"
        "<p><b>TRACK</b>: the vehicle's positions (GLOBAL_POSITION_INT or GPS_RAW_INT; GPS or POS in .bin) as "
        "lines, broken at time gaps. <b>SOUNDINGS</b>: each rangefinder reading (DISTANCE_SENSOR, RANGEFINDER, "
        "RFND) positioned by interpolating the track at its time, plus <b>DRAFT</b>; dropouts (no return, a "
        "range at the sensor's limits) are left out. WGS84.</p>"
    )

    def define(self):
        self.add_layer_output("TRACK", "Track", QgsProcessing.TypeVectorLine)
        self.add_layer_output("SOUNDINGS", "Soundings", QgsProcessing.TypeVectorPoint)
        self.add_number_outputs(("TRACK_POINTS", "Track positions"), ("SOUNDING_COUNT", "Soundings"),
                                ("DURATION_S", "Track duration (s)"), ("DEPTH_MIN_M", "Shallowest sounding (m)"),
                                ("DEPTH_MAX_M", "Deepest sounding (m)"))

    def perform(self, parameters, context, feedback):
        from rivercover_core.survey.logs import read_log, track_pieces

        path = self.parameterAsFile(parameters, "LOG", context)
        with self.cancellable(feedback):
            self.progress(feedback)(0.0, f"reading {path}")
            log = read_log(path, **log_options(self, parameters, context))
        for note in log.notes:
            feedback.pushInfo(note)
        track, sound = log.track, log.soundings
        results = {"TRACK_POINTS": len(track), "SOUNDING_COUNT": len(sound), "DURATION_S": track.duration,
                   "DEPTH_MIN_M": float(sound.depth.min()) if len(sound) else None,
                   "DEPTH_MAX_M": float(sound.depth.max()) if len(sound) else None}
        spec = fields(("piece", INT), ("points", INT), ("start_time", DOUBLE), ("end_time", DOUBLE),
                      ("time_base", STRING))
        sink, results["TRACK"] = self.sink(parameters, "TRACK", context, spec, QgsWkbTypes.LineString, WGS84,
                                           "track", "Track")
        self.add_features(sink, [
            feature(spec, polyline(track.lonlat[idx]), [k, len(idx), float(track.time[idx[0]]),
                                                        float(track.time[idx[-1]]), track.time_base])
            for k, idx in enumerate(p for p in track_pieces(track, TRACK_GAP_S) if len(p) >= 2)])
        spec = fields(("depth_m", DOUBLE), ("time", DOUBLE))
        sink, results["SOUNDINGS"] = self.sink(parameters, "SOUNDINGS", context, spec, QgsWkbTypes.Point, WGS84,
                                               "soundings", "Soundings")
        self.add_features(sink, (feature(spec, point(ll), [round(float(d), 3), float(t)])
                                 for ll, d, t in zip(sound.lonlat, sound.depth, sound.time)))
        feedback.pushInfo(f"{len(track)} positions over {track.duration:.0f} s, {len(sound)} soundings")
        feedback.setProgress(100)
        return results
