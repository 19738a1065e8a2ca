"""What every RiverCover algorithm shares: names and help, the dependency check, the water /
ends parameters, the core's progress and errors mapped onto QGIS's feedback and exceptions."""
from __future__ import annotations

import re

from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterFeatureSink,
)
from qgis.PyQt.QtGui import QIcon

from .. import bootstrap
from ..feedback import CoreProgress, cancel_watch
from ..qgis_io import WGS84, is_polygon_layer, is_raster, point_outside_layer, river_from_layer
from ..styles import style_on_load

ICON = bootstrap.resource("icon.svg")


class RiverCoverAlgorithm(QgsProcessingAlgorithm):
    """Subclasses set NAME, DISPLAY, GROUP, HELP (and OPTIONS, the name of their option table in
    rivercover_core.options, whose parameters are added before define()) and implement define() and perform()."""

    NAME = ""
    OPTIONS = ""
    DISPLAY = ""
    GROUP = "Coverage planning"
    GROUP_ID = "planning"
    HELP = ""

    # ------------------------------------------------------------ QGIS boilerplate

    def name(self):
        return self.NAME

    def displayName(self):  # noqa: N802
        return self.DISPLAY

    def group(self):
        return self.GROUP

    def groupId(self):  # noqa: N802
        return self.GROUP_ID

    def shortHelpString(self):  # noqa: N802
        problem = bootstrap.dependency_problem()
        warning = f"<p><b>Not ready:</b> {problem}</p>".replace("\n", "<br>") if problem else ""
        return warning + (self.HELP or self.INTRO + self.options_help())

    INTRO = ""

    def help_options(self):
        """The core options this algorithm's parameters are built from (their help and defaults are shown)."""
        if not self.OPTIONS:
            return ()
        from rivercover_core import options

        return getattr(options, self.OPTIONS)

    def options_help(self) -> str:
        rows = "".join(f"<li><b>{o.qgis}</b>: {o.label}{o.describe_default()}</li>" for o in self.help_options())
        return f"<ul>{rows}</ul>" if rows else ""

    def helpUrl(self):  # noqa: N802
        return bootstrap.help_url()

    def icon(self):
        return QIcon(ICON)

    def createInstance(self):  # noqa: N802
        return type(self)()

    def initAlgorithm(self, config=None):  # noqa: N802
        try:
            if self.OPTIONS:
                from ..parameters import add_parameters

                add_parameters(self, self.help_options())
            self.define()
        except ImportError:  # the core cannot load: dependency_problem() says why, and the algorithm refuses to run
            pass

    def define(self) -> None:
        raise NotImplementedError

    # ------------------------------------------------------------ checks and running

    def checkParameterValues(self, parameters, context):  # noqa: N802
        ok, message = super().checkParameterValues(parameters, context)
        if not ok:
            return ok, message
        problem = bootstrap.dependency_problem()
        if problem:
            return False, problem
        try:
            message = self.check(parameters, context)
        except QgsProcessingException as exc:
            message = str(exc)
        return (False, message) if message else (True, "")

    def check(self, parameters, context) -> str | None:
        """Further checks of the parameter values: None if fine, else the message for the user."""
        return None

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        problem = bootstrap.dependency_problem()
        if problem:
            raise QgsProcessingException(problem)
        from rivercover_core.errors import RiverCoverError
        from rivercover_core.progress import Cancelled

        try:
            return self.perform(parameters, context, feedback)
        except Cancelled:
            raise QgsProcessingException("Cancelled by the user; nothing was written") from None
        except RiverCoverError as exc:
            if feedback is not None and feedback.isCanceled():
                raise QgsProcessingException("Cancelled by the user; nothing was written") from None
            raise QgsProcessingException(str(exc)) from None

    def perform(self, parameters, context, feedback) -> dict:
        raise NotImplementedError

    # ------------------------------------------------------------ helpers

    @staticmethod
    def progress(feedback, lo=0.0, hi=1.0) -> CoreProgress:
        return CoreProgress(feedback, lo, hi)

    @staticmethod
    def cancellable(feedback):
        return cancel_watch(feedback)

    @staticmethod
    def decimals(param, places: int = 2):
        """A number parameter shown with `places` decimals (QGIS shows 6 by default)."""
        meta = dict(param.metadata() or {})
        meta["widget_wrapper"] = {**meta.get("widget_wrapper", {}), "decimals": places}
        param.setMetadata(meta)
        return param

    def addParameter(self, param, createOutput=True):  # noqa: N802
        from qgis.core import QgsProcessingParameterNumber as Number

        if isinstance(param, Number) and param.dataType() == Number.Double:
            self.decimals(param)
        return super().addParameter(param, createOutput)

    def add_layer_output(self, name: str, label: str, layer_type, by_default: bool = True) -> None:
        """An output layer the user may switch off (or on)."""
        self.addParameter(QgsProcessingParameterFeatureSink(name, label, layer_type, optional=True,
                                                            createByDefault=by_default))

    def add_number_outputs(self, *named: tuple[str, str]) -> None:
        for name, label in named:
            self.addOutput(QgsProcessingOutputNumber(name, label))

    @staticmethod
    def advanced(param):
        param.setFlags(param.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
        return param

    def sink(self, parameters, name, context, fields, wkb_type, crs, style, layer_name=None):
        """(sink, destination id) of an output layer; (None, None) when that optional output was not asked for."""
        value = parameters.get(name)
        if value is None or (isinstance(value, str) and not value.strip()):
            return None, None
        sink, dest_id = self.parameterAsSink(parameters, name, context, fields, wkb_type, crs)
        if sink is None:
            if not self.parameterDefinition(name).flags() & QgsProcessingParameterDefinition.FlagOptional:
                raise QgsProcessingException(self.invalidSinkError(parameters, name))
            return None, None
        style_on_load(context, dest_id, style, layer_name)
        return sink, dest_id

    @staticmethod
    def add_features(sink, features, feedback=None) -> int:
        from qgis.core import QgsFeatureSink

        if sink is None:
            return 0
        features = list(features)
        if features and not sink.addFeatures(features, QgsFeatureSink.FastInsert):
            raise QgsProcessingException(f"could not write {len(features)} features to the output layer")
        return len(features)

    # ------------------------------------------------------------ water and ends

    def add_water_parameters(self, with_ends: bool = True, optional: bool = False, ends_optional: bool = False) -> None:
        """WATER (a raster or polygon layer), WATER_VALUES, MIN_AREA and, with the ends, UPSTREAM, DOWNSTREAM,
        SNAP_TOLERANCE and DS: the core's water and reach options."""
        from rivercover_core.options import REACH, WATER, with_changes

        from ..parameters import add_parameters

        options = with_changes(WATER, water={"required": not optional})
        if with_ends:
            options += with_changes(REACH, upstream={"required": not ends_optional},
                                    downstream={"required": not ends_optional})
        add_parameters(self, options)

    def water_layer(self, parameters, context):
        layer = self.parameterAsLayer(parameters, "WATER", context)
        if layer is None or not layer.isValid():
            raise QgsProcessingException(
                f"WATER: cannot open {parameters.get('WATER')!r} as a raster or polygon layer; give a water-mask "
                f"GeoTIFF or a polygon file")
        if not (is_raster(layer) or is_polygon_layer(layer)):
            raise QgsProcessingException(f"WATER: layer {layer.name()!r} is neither a raster nor a polygon layer")
        return layer

    def water_values(self, parameters, context):
        text = (self.parameterAsString(parameters, "WATER_VALUES", context) or "").strip()
        if not text:
            return None
        values = []
        for part in re.split(r"[,;\s]+", text):
            if not part:
                continue
            try:
                values.append(float(part))
            except ValueError:
                raise QgsProcessingException(
                    f"WATER_VALUES: {part!r} is not a number; give raster values like '1' or '1,2'") from None
        return values or None

    def min_area(self, parameters, context):
        if parameters.get("MIN_AREA") in (None, ""):
            return None
        return self.parameterAsDouble(parameters, "MIN_AREA", context)

    def water_min(self, parameters, context):
        if parameters.get("WATER_MIN") in (None, ""):
            return None
        return self.parameterAsDouble(parameters, "WATER_MIN", context)

    def snap_tolerance(self, parameters, context) -> float:
        from rivercover_core.options import SNAP_TOLERANCE

        if parameters.get("SNAP_TOLERANCE") in (None, ""):
            return SNAP_TOLERANCE
        return self.parameterAsDouble(parameters, "SNAP_TOLERANCE", context)

    def reach_points(self, parameters, context):
        """The core's ReachPoints of the UPSTREAM, DOWNSTREAM (and START) parameters, or None without both ends."""
        from rivercover_core.geo.window import ReachPoints

        names = {p.name() for p in self.parameterDefinitions()}
        ends = [self.lonlat(parameters, n, context) if n in names else None for n in ("UPSTREAM", "DOWNSTREAM")]
        if None in ends:
            return None
        start = self.lonlat(parameters, "START", context) if "START" in names else None
        return ReachPoints(ends=tuple(ends), others=(start,) if start else (),
                           snap_tolerance_m=self.snap_tolerance(parameters, context))

    def lonlat(self, parameters, name, context):
        """The point parameter in WGS84 (lon, lat), or None when not given."""
        if parameters.get(name) in (None, ""):
            return None
        p = self.parameterAsPoint(parameters, name, context, WGS84)
        return (p.x(), p.y())

    def check_ends(self, parameters, context, names=("UPSTREAM", "DOWNSTREAM", "START")) -> str | None:
        from qgis.core import QgsPointXY

        layer = self.parameterAsLayer(parameters, "WATER", context)
        if layer is None or not layer.isValid():
            return (f"WATER: cannot open {parameters.get('WATER')!r} as a raster or polygon layer; give a "
                    f"water-mask GeoTIFF or a polygon file")
        if not (is_raster(layer) or is_polygon_layer(layer)):
            return f"WATER: layer {layer.name()!r} is neither a raster nor a polygon layer"
        tolerance = self.snap_tolerance(parameters, context)
        for name in names:
            if name not in {p.name() for p in self.parameterDefinitions()}:
                continue
            ll = self.lonlat(parameters, name, context)
            if ll is None:
                continue
            if not (-180 <= ll[0] <= 180 and -90 <= ll[1] <= 90):
                return (f"{name} ({ll[0]:g}, {ll[1]:g}) is not a position on Earth; give it as 'x,y [CRS]', "
                        f"e.g. '-80.66,33.77 [EPSG:4326]'")
            why = point_outside_layer(QgsPointXY(*ll), layer, context, tolerance)
            if why:
                return f"{name} {why}"
        return None

    def river(self, parameters, context, feedback, progress: CoreProgress, epsg=None, around=None):
        """The water of the WATER layer; read only round `around` (the core's ReachPoints) or else round the
        UPSTREAM and DOWNSTREAM ends when the algorithm has them."""
        layer = self.water_layer(parameters, context)
        progress(0.0, f"reading the water of {layer.name()}")
        river = river_from_layer(layer, self.water_values(parameters, context), self.min_area(parameters, context),
                                 feedback, epsg=epsg, around=around or self.reach_points(parameters, context),
                                 water_min=self.water_min(parameters, context))
        for note in river.warnings:
            feedback.reportError(note, False)
        taken = f", water = {river.water_rule}" if river.water_rule else ""
        feedback.pushInfo(f"water: {river.water.area / 1e6:.3f} km², {river.islands} islands, EPSG:{river.epsg}{taken}")
        progress(1.0, "water read")
        return river

    def channel(self, parameters, context, feedback, river, progress: CoreProgress):
        from rivercover_core.options import REACH
        from rivercover_core.pipeline import reach_channel

        from ..parameters import values_of

        channel = reach_channel(river, values_of(self, REACH, parameters, context), progress=progress)
        feedback.pushInfo(f"channel: {channel.length:,.0f} m long, median width {channel.median_width:.1f} m, "
                          f"{len(channel.s)} stations")
        return channel
