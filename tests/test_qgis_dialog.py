"""The plan dialog in survey terms (issue 25), in this process (offscreen): every parameter of every algorithm
built from an option table shows the table's label, section and decimal places and keeps its default to
the last digit (FRICTION 0.006 runs as 0.006, not 0.01); no command-line flag in any label, tooltip, help
or message, the bad-input matrix's messages run through QGIS included; methods by their names; WATER not
preselected as one of RiverCover's own output layers."""
from __future__ import annotations

import os
import re

import pytest

pytestmark = pytest.mark.qgis

try:
    from qgis.core import (
        QgsApplication,
        QgsProcessingContext,
        QgsProcessingException,
        QgsProject,
        QgsRasterLayer,
        QgsVectorLayer,
    )
    from qgis.PyQt.QtWidgets import QCheckBox, QComboBox, QDoubleSpinBox, QLabel, QSpinBox
except ImportError as exc:  # pragma: no cover - depends on the machine
    pytest.skip(f"QGIS Python bindings are not importable ({exc})", allow_module_level=True)

import combinations as space  # noqa: E402
from conftest import MASK_REACH, SHARED_RIVERS, cases, shared_file  # noqa: E402
from qgis_inprocess import plan_params, point, run  # noqa: E402

# the algorithms built from an option table, and the table
TABLES = {"plan": None, "simulate": "SIMULATE", "resume": "RESUME", "exportmission": "EXPORT", "report": "REPORT",
          "depthmap": "DEPTH", "uploadmission": "UPLOAD"}
# a command-line flag, as the core writes one: --name-with-dashes, or -o
CLI_FLAG = re.compile(r"(?<![\w-])(--[a-z][a-z0-9-]*|-o(?=[\s'\"]))")


def table_of(algorithm: str):
    from rivercover_core import options

    if algorithm == "plan":
        from qgis_plugin.algorithms.plan import plan_options

        return plan_options()
    return getattr(options, TABLES[algorithm])


def dialog_of(algorithm: str):
    alg = QgsApplication.processingRegistry().createAlgorithmById(f"rivercover:{algorithm}")
    dialog = alg.createCustomParametersWidget(None)
    assert type(dialog).__name__ == "RiverCoverDialog"
    return alg, dialog


def spin_of(widget):
    if isinstance(widget, (QDoubleSpinBox, QSpinBox)):
        return widget
    found = widget.findChildren(QDoubleSpinBox) + widget.findChildren(QSpinBox)
    return found[0] if found else None


@pytest.fixture(scope="module")
def congaree_layer(plugin):
    path = shared_file(cases()[MASK_REACH]["file"])  # the Congaree, or the stand-in without ../shared
    layer = QgsRasterLayer(path, os.path.splitext(os.path.basename(path))[0])
    QgsProject.instance().addMapLayer(layer)
    yield layer
    QgsProject.instance().removeMapLayer(layer.id())


@pytest.mark.parametrize("algorithm", sorted(TABLES))
def test_every_widget_shows_the_tables_label_section_decimals_and_default(plugin, congaree_layer, algorithm):
    """Each parameter's widget against the option table: its label is the table's (with the unit), its
    section heading the table's, a FLOAT's spin box has the table's decimals and shows the default
    unrounded, and the value the dialog would run with is the default itself."""
    from rivercover_core import options as o
    from rivercover_core.options import section_of

    from qgis_plugin.parameters import in_dialog_order

    alg, dialog = dialog_of(algorithm)
    panel = dialog.mainWidget()
    shown = [o_ for o_ in table_of(algorithm) if not o_.cli_only]
    for option in shown:
        param = alg.parameterDefinition(option.qgis)
        assert param.description() == option.caption, option.name
        assert ((param.metadata() or {}).get("rivercover") or {}).get("section") == section_of(option)[2]
        if param.isDestination():
            continue
        wrapper = panel.wrappers[option.qgis]
        widget = wrapper.wrappedWidget()
        if option.kind == o.FLOAT:
            spin = spin_of(widget)
            assert isinstance(spin, QDoubleSpinBox), option.name
            assert option.decimals is not None and spin.decimals() == option.decimals, option.name
            if option.default is not None:
                assert spin.value() == pytest.approx(option.default, abs=0) and round(option.default,
                                                                                   option.decimals) == option.default
        if option.kind == o.INT:
            assert isinstance(spin_of(widget), QSpinBox), option.name
        if option.kind == o.BOOL:
            assert isinstance(widget, QCheckBox) and widget.text() == option.caption
        if option.default is not None and option.name != "water":
            assert wrapper.parameterValue() == option.default, (option.name, wrapper.parameterValue())
    headings = list(dict.fromkeys(re.sub("<[^>]+>", "", label.text()) for label in panel.section_labels))
    sections = [((p.metadata() or {}).get("rivercover") or {}).get("section") for p in alg.parameterDefinitions()
                if not p.isDestination()]
    assert headings == [s_ for s_ in dict.fromkeys(sections) if s_], headings
    assert [s_ for s_ in dict.fromkeys(section_of(o_)[2] for o_ in in_dialog_order(shown)
                                       if not alg.parameterDefinition(o_.qgis).isDestination()) if s_] == \
        [h for h in headings if h in {section_of(o_)[2] for o_ in shown}]  # the table's sections, in order
    dialog.deleteLater()


def test_friction_and_every_default_run_as_the_table_says(plugin, congaree_layer):
    """The parameters the plan dialog runs with, as its panel builds them: every default the table gives,
    to the last digit (FRICTION 0.006, CURRENT_SPEED 0.5, MIN_SEEN ...), the method by its code."""
    from qgis_plugin.algorithms.plan import plan_options

    c = cases()[MASK_REACH]
    _, dialog = dialog_of("plan")
    panel = dialog.mainWidget()
    for name, lonlat in (("UPSTREAM", c["upstream"]), ("DOWNSTREAM", c["downstream"])):
        panel.wrappers[name].setParameterValue(point(lonlat), panel.processing_context)
    params = panel.createProcessingParameters()
    assert params["FRICTION"] == 0.006
    for option in plan_options():
        if option.default is not None and not option.cli_only:
            assert params[option.qgis] == option.default, option.name
    combo = panel.wrappers["METHOD"].wrappedWidget()
    names = {combo.itemData(i): combo.itemText(i) for i in range(combo.count())}
    assert names["mcover"] == "M-cover (meander-based)" and names["optimal"] == "Optimal (current-aware)"
    assert combo.currentText() == "M-cover (meander-based)" and params["METHOD"] == "mcover"
    dialog.deleteLater()


def all_texts(alg, dialog=None) -> dict[str, str]:
    """Every text of an algorithm a user reads: its help, each parameter's label, help and tooltip, each
    output's description, and the dialog's labels and tooltips."""
    texts = {"help": alg.shortHelpString(), "name": alg.displayName()}
    for param in alg.parameterDefinitions():
        texts[f"{param.name()} label"] = param.description()
        texts[f"{param.name()} help"] = param.help()
        texts[f"{param.name()} tooltip"] = param.toolTip()
    for output in alg.outputDefinitions():
        texts[f"{output.name()} output"] = output.description()
    if dialog is not None:
        for k, label in enumerate(dialog.findChildren(QLabel)):
            texts[f"dialog label {k}"] = label.text() + " " + label.toolTip()
        for k, widget in enumerate(dialog.findChildren(QComboBox)):
            texts[f"dialog choices {k}"] = " ".join(widget.itemText(i) for i in range(widget.count()))
    return texts


def test_no_command_line_flag_in_any_label_tooltip_or_help(plugin, congaree_layer):
    provider = QgsApplication.processingRegistry().providerById("rivercover")
    seen = 0
    for alg in provider.algorithms():
        alg = alg.create()
        dialog = alg.createCustomParametersWidget(None)
        for where, text in all_texts(alg, dialog).items():
            found = CLI_FLAG.findall(text or "")
            assert not found, f"{alg.id()} {where}: {found} in {text!r}"
            seen += 1
        dialog.deleteLater()
    assert seen > 500


def check(alg_id: str, params: dict) -> tuple[bool, str]:
    alg = QgsApplication.processingRegistry().createAlgorithmById(alg_id)
    return alg.checkParameterValues(params, QgsProcessingContext())


def flags_to_parameters(params: dict, extra: list[str]) -> dict:
    """Command-line words (`--fence-vertices 3`) as the plan's QGIS parameters, through the option table."""
    from rivercover_core.options import BOOL, PLAN

    table = {flag: o for o in PLAN for flag in o.flags}
    out, k = dict(params), 0
    while k < len(extra):
        option = table[extra[k]]
        if option.kind == BOOL:
            out[option.qgis], k = True, k + 1
        else:
            out[option.qgis], k = extra[k + 1], k + 2
    return out


@pytest.mark.parametrize("change", [c for c, _ in __import__("test_combinations").REFUSED],
                         ids=[m[:40] for _, m in __import__("test_combinations").REFUSED])
def test_the_refused_combinations_through_qgis_name_no_flag(change, plugin, tmp_path):
    """test_combinations' REFUSED matrix through rivercover:plan: refused in one line that names parameters
    as the dialog shows them, never a command-line flag, and nothing written."""
    from dataclasses import replace

    from test_combinations import PAIRWISE

    reach = space.with_landing(space.real_reaches(SHARED_RIVERS, cases()[MASK_REACH])["congaree"])
    combo = {**PAIRWISE[0], "reach": "congaree", "method": "lcover", "spacing": "given", "ties": None, "passes": None,
             "sorties": None, "max_items": 655, "fence": True, "output": ".plan"}
    combo.update({k: v for k, v in change.items() if k in combo})
    if "endurance" in change:
        reach = replace(reach, endurance_min=change["endurance"])
    params = flags_to_parameters(space.qgis_params_of(combo, reach, str(tmp_path / "survey.plan")),
                                 change.get("extra", []))
    if "--sensor" in change.get("extra", []):
        params.pop("SPACING")  # a sensor and a standard, no depth: the core says what the sensor needs
    ok, message = check("rivercover:plan", params)
    if ok:
        with pytest.raises(QgsProcessingException) as err:
            run("plan", params)
        message = str(err.value)
    assert not CLI_FLAG.findall(message), message
    assert len(message.strip().splitlines()) == 1 and "Traceback" not in message, message
    assert "“" in message and "(" in message  # a parameter named by its label and name
    assert os.listdir(tmp_path) == []


def test_water_is_not_preselected_as_one_of_our_output_layers(plugin, congaree_layer, tmp_path):
    """After a plan the active layer is one of its outputs (the fences: polygons); the dialog offers the
    water planned on, or another layer that is not ours, never the fences."""
    from qgis_plugin.styles import OUTPUT_PROPERTY

    fences = QgsVectorLayer("Polygon?crs=EPSG:32617&field=mission:integer", "Fences", "memory")
    fences.setCustomProperty(OUTPUT_PROPERTY, "fences")
    QgsProject.instance().addMapLayer(fences)
    try:
        _, dialog = dialog_of("plan")
        value = dialog.mainWidget().wrappers["WATER"].parameterValue()
        layer = value if hasattr(value, "id") else QgsProject.instance().mapLayer(str(value))
        assert layer is not None and layer.id() != fences.id() and layer.id() == congaree_layer.id()
        dialog.deleteLater()
    finally:
        QgsProject.instance().removeMapLayer(fences.id())


def test_help_panel_lists_every_parameter_by_label_under_its_section(plugin):
    from rivercover_core.options import SECTIONS

    from qgis_plugin.algorithms.plan import plan_options

    alg = QgsApplication.processingRegistry().algorithmById("rivercover:plan")
    text = alg.shortHelpString()
    positions = [text.index(f"<h3>{title}</h3>") for title, _ in SECTIONS[:5]]
    assert positions == sorted(positions)
    for option in plan_options():
        assert f"({option.qgis})" in text, option.name
    assert "M-cover (meander-based)" in text and "(default 0.006)" in text
