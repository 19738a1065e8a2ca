"""QGIS Processing parameters built from the core's option tables (rivercover_core.options), and the
option values read back from them: the same names (upper case), defaults and ranges as the CLI, the
table's short labels with units, its decimal places (no value rounded), its sections (the dialog's
headings, qgis_plugin/dialog.py) and its help in the dialog's terms (no command-line flag)."""
from __future__ import annotations

import math
import os
from types import SimpleNamespace

from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterMapLayer,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPoint,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterString,
)

WATER_LAYER = "water"  # the one FILE option that is a map layer in QGIS (raster or polygons)
TEMPORARY_OUTPUTS = ("", "TEMPORARY_OUTPUT", None)
RASTER_EXTENSIONS = (".tif", ".tiff")


def is_raster_output(option) -> bool:
    """An OUTPUT that is only ever a GeoTIFF: a raster destination, which QGIS loads as a layer."""
    from rivercover_core import options as o

    return option.kind == o.OUTPUT and bool(option.extensions) and set(option.extensions) <= set(RASTER_EXTENSIONS)


def parameter_of(option, options=()):
    """The QGIS parameter of one option (not yet added to an algorithm)."""
    from rivercover_core import options as o

    optional = not option.required
    name, label = option.qgis, option.caption
    if option.name == WATER_LAYER:
        param = QgsProcessingParameterMapLayer(name, label, optional=optional,
                                               types=[QgsProcessing.TypeRaster, QgsProcessing.TypeVectorPolygon])
    elif option.kind in (o.FLOAT, o.INT):
        kind = QgsProcessingParameterNumber.Double if option.kind == o.FLOAT else QgsProcessingParameterNumber.Integer
        param = QgsProcessingParameterNumber(name, label, kind, option.default, optional and option.default is None)
        if option.minimum is not None:  # above: the smallest number past it, so that QGIS refuses the minimum
            param.setMinimum(math.nextafter(option.minimum, math.inf) if option.above else option.minimum)
        if option.maximum is not None:
            param.setMaximum(option.maximum)
    elif option.kind == o.BOOL:
        param = QgsProcessingParameterBoolean(name, label, bool(option.default))
    elif option.kind == o.CHOICE:
        param = QgsProcessingParameterEnum(name, label, list(option.choices), False, option.default,
                                           optional and option.default is None,
                                           usesStaticStrings=True)
    elif option.kind == o.POINT:
        param = QgsProcessingParameterPoint(name, label, optional=optional)
    elif option.kind == o.FILE:
        # one extension is checked by QGIS; several (a plan or a mission file) go into the dialog's filter
        extension = option.extensions[0].lstrip(".") if len(option.extensions) == 1 else ""
        patterns = " ".join(f"*{e}" for e in option.extensions)
        param = QgsProcessingParameterFile(name, label, QgsProcessingParameterFile.File, extension, None, optional,
                                           f"{option.metavar or name} ({patterns})" if len(option.extensions) > 1
                                           else "")
    elif option.kind == o.FILES:  # one or more files (sounding tables, point clouds, logs)
        param = QgsProcessingParameterMultipleLayers(name, label, QgsProcessing.TypeFile, None, optional)
    elif is_raster_output(option):
        param = QgsProcessingParameterRasterDestination(name, label, None, optional, createByDefault=True)
    elif option.kind == o.OUTPUT:
        filters = ";;".join(f"{ext[1:].upper()} (*{ext})" for ext in option.extensions)
        param = QgsProcessingParameterFileDestination(name, label, filters, None, optional, createByDefault=False)
    else:
        param = QgsProcessingParameterString(name, label, option.default, False, optional)
    param.setHelp(help_of(option, options))
    if option.advanced:
        param.setFlags(param.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
    meta = dict(param.metadata() or {})
    section = o.section_of(option)
    meta["rivercover"] = {"option": option.name, "section": section[2], "group": option.group,
                          "choice_labels": list(option.choice_labels)}
    if option.kind == o.FLOAT:  # the table's places: FRICTION 0.006 stays 0.006 (QGIS would show 0.01 at 2)
        meta["widget_wrapper"] = {**meta.get("widget_wrapper", {}), "decimals": option.decimals}
    param.setMetadata(meta)
    return param


def help_of(option, options=()) -> str:
    """The option's long help in the dialog's terms, with its default and, for a choice, the name each
    choice is shown by."""
    from .wording import in_dialog_terms

    text = f"{option.help}{option.describe_default()}"
    if option.choice_labels:
        text += "; " + ", ".join(f"{code}: {shown}" for code, shown in zip(option.choices, option.choice_labels))
    return in_dialog_terms(text, options)


def in_dialog_order(options) -> list:
    """The options as the dialog shows them: by section (the reach, the survey, ...), then group, then table."""
    from rivercover_core.options import section_of

    indexed = list(enumerate(options))
    return [o for _, o in sorted(indexed, key=lambda io: (*section_of(io[1])[:2], io[0]))]


def add_parameters(algorithm, options) -> None:
    for option in in_dialog_order(options):
        if not option.cli_only:
            algorithm.addParameter(parameter_of(option, options))


def _given(parameters, name) -> bool:
    value = parameters.get(name)
    return value is not None and not (isinstance(value, str) and not value.strip())


def value_of(algorithm, option, parameters, context):
    """The option's value as the core takes it (WGS84 lon/lat for points, None when not given)."""
    from rivercover_core import options as o

    name = option.qgis
    if option.name == WATER_LAYER:
        return None  # read as a layer through QGIS (RiverCoverAlgorithm.river)
    if option.kind == o.BOOL:
        return algorithm.parameterAsBool(parameters, name, context)
    if option.kind == o.POINT:
        return algorithm.lonlat(parameters, name, context)
    if option.kind == o.OUTPUT:
        as_path = algorithm.parameterAsOutputLayer if is_raster_output(option) else algorithm.parameterAsFileOutput
        path = as_path(parameters, name, context) if _given(parameters, name) else None
        return None if path in TEMPORARY_OUTPUTS else path
    if not _given(parameters, name):
        return option.default
    if option.kind == o.FLOAT:
        return option.check(algorithm.parameterAsDouble(parameters, name, context))
    if option.kind == o.INT:
        return option.check(algorithm.parameterAsInt(parameters, name, context))
    if option.kind == o.CHOICE:
        return option.parse(algorithm.parameterAsEnumString(parameters, name, context))
    if option.kind == o.FLOATS:
        return _parsed(option, algorithm.parameterAsString(parameters, name, context), "values like '1' or '1,2'")
    if option.kind == o.POINTS:
        return _parsed(option, algorithm.parameterAsString(parameters, name, context),
                       "points as 'lon,lat; lon,lat' (WGS84)")
    if option.kind == o.FILES:
        return [os.path.expanduser(p) for p in algorithm.parameterAsFileList(parameters, name, context)]
    if option.kind == o.FILE:
        path = algorithm.parameterAsFile(parameters, name, context)
        return os.path.expanduser(path) if path else None
    return algorithm.parameterAsString(parameters, name, context)


def _parsed(option, text, example: str):
    from rivercover_core.errors import RiverCoverError

    from .wording import term

    try:
        return option.parse(text) or None
    except ValueError as exc:
        raise RiverCoverError(f"{term(option)}: {exc}; give {example}") from None


def values_of(algorithm, options, parameters, context) -> SimpleNamespace:
    """Every option's value, under its Python name: what the core's pipeline reads."""
    return SimpleNamespace(**{o.name: value_of(algorithm, o, parameters, context) for o in options
                              if not o.cli_only})
