"""Parameters shared by the algorithms that read what the vehicle logged (.tlog, .bin, sounding CSV)."""
from __future__ import annotations

from qgis.core import (
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
)

POSITION_SOURCES = ("auto", "GLOBAL_POSITION_INT", "GPS_RAW_INT", "GPS", "POS")
DEPTH_SOURCES = ("auto", "DISTANCE_SENSOR", "RANGEFINDER", "RFND")
LOG_FILTER = "Vehicle logs (*.tlog *.bin *.BIN *.log);;All files (*.*)"
LOG_CSV_FILTER = "Vehicle logs and sounding tables (*.tlog *.bin *.BIN *.csv *.tsv *.txt *.xyz);;All files (*.*)"


def add_log_parameters(alg, with_csv: bool = False, with_depth: bool = True) -> None:
    what = ("ArduPilot telemetry log (.tlog), DataFlash log (.bin)"
            + (" or sounding CSV (lon, lat, depth[, time])" if with_csv else ""))
    alg.addParameter(QgsProcessingParameterFile("LOG", what, QgsProcessingParameterFile.File,
                                                fileFilter=LOG_CSV_FILTER if with_csv else LOG_FILTER))
    alg.addParameter(alg.advanced(QgsProcessingParameterEnum(
        "POSITION_SOURCE", "Position messages", list(POSITION_SOURCES), False, 0)))
    if with_depth:
        alg.addParameter(alg.advanced(QgsProcessingParameterEnum(
            "DEPTH_SOURCE", "Range messages", list(DEPTH_SOURCES), False, 0)))
        alg.addParameter(QgsProcessingParameterNumber(
            "DRAFT", "Draft: metres added to every range (transducer depth)", QgsProcessingParameterNumber.Double,
            0.0))
        alg.addParameter(alg.advanced(QgsProcessingParameterNumber(
            "MIN_RANGE", "Ranges at or below this are dropouts (m; default: the sensor's own minimum)",
            QgsProcessingParameterNumber.Double, optional=True, minValue=0.0)))
        alg.addParameter(alg.advanced(QgsProcessingParameterNumber(
            "MAX_RANGE", "Ranges at or above this are dropouts (m; default: the sensor's own maximum)",
            QgsProcessingParameterNumber.Double, optional=True, minValue=0.0)))
        alg.addParameter(alg.advanced(QgsProcessingParameterNumber(
            "ORIENTATION", "Rangefinder orientation to keep (MAV_SENSOR_ORIENTATION, 25 = down; -1 = any)",
            QgsProcessingParameterNumber.Integer, 25, minValue=-1, maxValue=100)))
        alg.addParameter(alg.advanced(QgsProcessingParameterNumber(
            "SENSOR_ID", "Keep only this rangefinder id", QgsProcessingParameterNumber.Integer, optional=True,
            minValue=0)))
    alg.addParameter(alg.advanced(QgsProcessingParameterNumber(
        "SYSID", "Vehicle MAVLink system id in a .tlog (default: the one sending most positions)",
        QgsProcessingParameterNumber.Integer, optional=True, minValue=1, maxValue=255)))
    alg.addParameter(alg.advanced(QgsProcessingParameterNumber(
        "MAX_GAP", "A range is positioned only between fixes at most this far apart (s)",
        QgsProcessingParameterNumber.Double, 2.0, minValue=0.01)))


def _optional(alg, parameters, name, context, kind=float):
    if parameters.get(name) in (None, ""):
        return None
    if kind is int:
        return alg.parameterAsInt(parameters, name, context)
    return alg.parameterAsDouble(parameters, name, context)


def log_options(alg, parameters, context) -> dict:
    """Keyword arguments of rivercover_core.survey.logs.read_log from the parameters."""
    names = {p.name() for p in alg.parameterDefinitions()}
    options = {
        "position_source": POSITION_SOURCES[alg.parameterAsEnum(parameters, "POSITION_SOURCE", context)].upper(),
        "system_id": _optional(alg, parameters, "SYSID", context, int),
        "max_gap_s": alg.parameterAsDouble(parameters, "MAX_GAP", context),
    }
    if "DEPTH_SOURCE" in names:
        orientation = alg.parameterAsInt(parameters, "ORIENTATION", context)
        options.update(
            depth_source=DEPTH_SOURCES[alg.parameterAsEnum(parameters, "DEPTH_SOURCE", context)].upper(),
            draft=alg.parameterAsDouble(parameters, "DRAFT", context),
            min_range=_optional(alg, parameters, "MIN_RANGE", context),
            max_range=_optional(alg, parameters, "MAX_RANGE", context),
            orientation=None if orientation < 0 else orientation,
            sensor_id=_optional(alg, parameters, "SENSOR_ID", context, int),
        )
    if options["position_source"] == "AUTO":
        options["position_source"] = "auto"
    if options.get("depth_source") == "AUTO":
        options["depth_source"] = "auto"
    return options
