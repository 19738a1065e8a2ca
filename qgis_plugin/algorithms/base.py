"""What every RiverCover algorithm shares: names and help, the dependency check, the water /
ends parameters, the core's progress and errors mapped onto QGIS's feedback and exceptions (in the
dialog's terms: qgis_plugin/wording.py), and outputs that land only when a run succeeds (outputs.py)."""
from __future__ import annotations

import html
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
from ..outputs import Outputs
from ..qgis_io import WGS84, point_outside_layer, river_from_layer, water_layer_of
from ..styles import style_on_load
from ..wording import in_dialog_terms, term

ICON = bootstrap.resource("icon.svg")
CANCELLED = "Cancelled by the user; nothing was written"
GROUPS = {"river": "River model", "planning": "Coverage planning", "mission": "Mission", "survey": "Survey results"}


class RiverCoverAlgorithm(QgsProcessingAlgorithm):
    """Subclasses set NAME, DISPLAY, GROUP_ID (a key of GROUPS), HELP (and OPTIONS, the name of their option table in
    rivercover_core.options, whose parameters are added before define()) and implement define() and perform()."""

    NAME = ""
    OPTIONS = ""
    DISPLAY = ""
    GROUP_ID = "planning"
    HELP = ""

    # ------------------------------------------------------------ QGIS boilerplate

    def name(self):
        return self.NAME

    def displayName(self):  # noqa: N802
        return self.DISPLAY

    def group(self):
        return GROUPS[self.GROUP_ID]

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
        """The parameters by section, each with its label, name and long help (in the dialog's terms)."""
        from rivercover_core.options import section_of

        from ..parameters import help_of, in_dialog_order

        options = self.help_options()
        parts, section = [], None
        for o in in_dialog_order(options):
            if o.cli_only:
                continue
            title = section_of(o)[2]
            if title != section:
                parts.append(("</ul>" if section is not None else "") + (f"<h3>{title}</h3>" if title else "") + "<ul>")
                section = title
            parts.append(f"<li><b>{html.escape(o.caption)}</b> ({o.qgis}): {html.escape(help_of(o, options))}</li>")
        return "".join(parts) + "</ul>" if parts else ""

    def option_named(self, name: str):
        """The option behind the parameter `name` (None for a parameter no option table declares)."""
        from ..wording import flag_table

        for option in self.help_options():
            if option.qgis == name:
                return option
        return next((o for o in flag_table().values() if o.qgis == name), None)

    def term(self, name: str) -> str:
        """How messages name the parameter `name`: “its label” (NAME)."""
        option = self.option_named(name)
        if option is not None:
            return term(option)
        definition = self.parameterDefinition(name)
        return f"“{definition.description()}” ({name})" if definition is not None else name

    def in_dialog_terms(self, text: str) -> str:
        return in_dialog_terms(text, self.help_options())

    def helpUrl(self):  # noqa: N802
        return bootstrap.help_url()

    def icon(self):
        return QIcon(ICON)

    def createInstance(self):  # noqa: N802
        return type(self)()

    def createCustomParametersWidget(self, parent=None):  # noqa: N802
        """The desktop dialog: the parameters under section headings, choices by their names (dialog.py)."""
        try:
            from ..dialog import RiverCoverDialog
        except ImportError:  # no QGIS GUI (qgis_process): QGIS's own dialog, were one asked for
            return None
        return RiverCoverDialog(self, parent=parent)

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
        """QGIS's checks (a value's type and range) in the dialog's terms, the water layer first (so that a
        line layer or a multi-layer GeoPackage gets our message, not QGIS's "Incorrect parameter value"),
        then the algorithm's own checks; every message names the parameters as the dialog shows them."""
        problem = bootstrap.dependency_problem()
        water = self.water_problem(parameters, context) if not problem else None
        if water:
            return False, water
        ok, message = super().checkParameterValues(parameters, context)
        if not ok:
            return ok, self.qgis_check_message(message, parameters)
        if problem:
            return False, problem
        from rivercover_core.errors import RiverCoverError

        try:
            message = self.check(parameters, context)
        except (QgsProcessingException, RiverCoverError) as exc:
            message = str(exc)
        return (False, self.in_dialog_terms(message)) if message else (True, "")

    def qgis_check_message(self, message: str, parameters) -> str:
        """QGIS's "Incorrect parameter value for NAME" with the parameter's label and what it must be."""
        m = re.match(r"Incorrect parameter value for (\w+)", message or "")
        option = self.option_named(m.group(1)) if m else None
        if option is None:
            return message
        from ..wording import must_be

        value = parameters.get(option.qgis)
        return f"Incorrect value for {term(option)}: {value!r}; give {must_be(option)}"

    def water_problem(self, parameters, context) -> str | None:
        """Why the WATER parameter cannot be the river's water (None when it can, or there is none)."""
        if self.parameterDefinition("WATER") is None or parameters.get("WATER") in (None, ""):
            return None
        from rivercover_core.errors import RiverCoverError

        try:
            self.water_layer(parameters, context)
        except (RiverCoverError, QgsProcessingException) as exc:
            return self.in_dialog_terms(str(exc))
        return None

    def check(self, parameters, context) -> str | None:
        """Further checks of the parameter values: None if fine, else the message for the user."""
        return None

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        problem = bootstrap.dependency_problem()
        if problem:
            raise QgsProcessingException(problem)
        from rivercover_core.errors import RiverCoverError
        from rivercover_core.progress import Cancelled

        self.outputs, self._sinks = Outputs(), []
        try:
            results = self.perform(parameters, context, feedback)
            if feedback is not None and feedback.isCanceled():  # cancelled while the layers were written, or after
                raise Cancelled(CANCELLED)
            self.commit_outputs(results)
            return results
        except BaseException as exc:
            self._sinks.clear()  # QGIS closes an output layer's file when its sink goes
            self.outputs.discard()
            cancelled = feedback is not None and feedback.isCanceled()
            if isinstance(exc, Cancelled) or (cancelled and isinstance(exc, (RiverCoverError, QgsProcessingException))):
                raise QgsProcessingException(CANCELLED) from None
            if isinstance(exc, (RiverCoverError, QgsProcessingException)):
                raise QgsProcessingException(self.in_dialog_terms(str(exc))) from None
            raise

    def commit_outputs(self, results: dict) -> None:
        """Move the staged files into place (outputs.Outputs) and name their destinations in the results."""
        self.outputs.commit()
        for key, value in results.items():
            if isinstance(value, str):
                results[key] = self.outputs.finals(value)

    def perform(self, parameters, context, feedback) -> dict:
        raise NotImplementedError

    # ------------------------------------------------------------ helpers

    @staticmethod
    def progress(feedback, lo=0.0, hi=1.0) -> CoreProgress:
        return CoreProgress(feedback, lo, hi)

    @staticmethod
    def cancellable(feedback):
        return cancel_watch(feedback)

    def warn(self, feedback, note: str) -> None:
        """A warning about the plan (orange in the log, not an error)."""
        if feedback is not None:
            feedback.pushWarning(self.in_dialog_terms(note))

    @staticmethod
    def decimals(param, places: int):
        """A number parameter no option table declares, shown with `places` decimals (those of the option
        tables have theirs from the table: parameters.parameter_of)."""
        meta = dict(param.metadata() or {})
        meta["widget_wrapper"] = {**meta.get("widget_wrapper", {}), "decimals": places}
        param.setMetadata(meta)
        return param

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
        destination = _destination_file(value, context)
        if destination:
            self.outputs.layer_file(destination)  # removed again should the run fail
        sink, dest_id = self.parameterAsSink(parameters, name, context, fields, wkb_type, crs)
        self._sinks.append(sink)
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

    def water_layer(self, parameters, context, notes: list | None = None):
        """The WATER parameter's raster or polygon layer: of a file of several layers its one polygon layer,
        else a RiverCoverError naming the layers there are (qgis_io.water_layer_of); `notes` gets what was
        chosen."""
        layer = self.parameterAsLayer(parameters, "WATER", context)
        chosen, note = water_layer_of(layer, parameters.get("WATER"), self.term("WATER"))
        if note and notes is not None:
            notes.append(note)
        return chosen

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
                    f"{self.term('WATER_VALUES')}: {part!r} is not a number; give raster values like '1' or '1,2'"
                ) from None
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

    def check_ends_and_mission(self, parameters, context) -> str | None:
        """check_ends, then the mission file's extension (a format the core writes)."""
        from rivercover_core.errors import RiverCoverError
        from rivercover_core.options import by_name
        from rivercover_core.pipeline import check_extension

        from ..parameters import values_of

        message = self.check_ends(parameters, context)
        if message:
            return message
        try:
            check_extension(values_of(self, self.help_options(), parameters, context).output,
                            by_name(self.help_options())["output"])
        except RiverCoverError as exc:
            return self.in_dialog_terms(str(exc))
        return None

    def check_ends(self, parameters, context, names=("UPSTREAM", "DOWNSTREAM", "START")) -> str | None:
        from qgis.core import QgsPointXY

        from rivercover_core.errors import RiverCoverError

        try:
            layer = self.water_layer(parameters, context)
        except RiverCoverError as exc:
            return str(exc)
        tolerance = self.snap_tolerance(parameters, context)
        for name in names:
            if name not in {p.name() for p in self.parameterDefinitions()}:
                continue
            ll = self.lonlat(parameters, name, context)
            if ll is None:
                continue
            if not (-180 <= ll[0] <= 180 and -90 <= ll[1] <= 90):
                return (f"{self.term(name)} ({ll[0]:g}, {ll[1]:g}) is not a position on Earth; give it as 'x,y [CRS]', "
                        f"e.g. '-80.66,33.77 [EPSG:4326]', or pick it on the map")
            why = point_outside_layer(QgsPointXY(*ll), layer, context, tolerance)
            if why:
                return f"{self.term(name)} {why}"
        return None

    def river(self, parameters, context, feedback, progress: CoreProgress, epsg=None, around=None):
        """The water of the WATER layer; read only round `around` (the core's ReachPoints) or else round the
        UPSTREAM and DOWNSTREAM ends when the algorithm has them."""
        notes: list = []
        layer = self.water_layer(parameters, context, notes)
        progress(0.0, f"reading the water of {layer.name()}")
        river = river_from_layer(layer, self.water_values(parameters, context), self.min_area(parameters, context),
                                 feedback, epsg=epsg, around=around or self.reach_points(parameters, context),
                                 water_min=self.water_min(parameters, context))
        for note in notes + list(river.warnings):  # notes: what was read and what was left out, not errors
            feedback.pushInfo(self.in_dialog_terms(note))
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


def _destination_file(value, context) -> str:
    """The file an output layer parameter's value names ('' for a memory or temporary layer). Read from the
    value itself: parameterAsOutputLayer would add the destination to the layers QGIS loads a second time."""
    from qgis.core import QgsProcessingOutputLayerDefinition

    if isinstance(value, QgsProcessingOutputLayerDefinition):
        value = value.sink.valueAsString(context.expressionContext())[0]
    text = str(value or "")
    if text.startswith("ogr:"):
        match = re.search(r"dbname='([^']+)'", text)
        text = match.group(1) if match else ""
    text = text.split("|")[0]
    return "" if not text or text.startswith(("memory:", "TEMPORARY_OUTPUT")) else text
