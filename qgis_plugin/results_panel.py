"""The desktop's account of a plan: a message in the bar that stays (the headline, with the folder and the
report a click away) and the RiverCover results panel, which lists every mission file with its time,
length, coverage and fence until the next plan replaces it. Main thread only (postProcessAlgorithm)."""
from __future__ import annotations

import html
import os

from qgis.core import Qgis
from qgis.PyQt.QtCore import Qt, QUrl
from qgis.PyQt.QtGui import QDesktopServices
from qgis.PyQt.QtWidgets import QHBoxLayout, QPushButton, QTextBrowser, QVBoxLayout, QWidget

from .plan_results import duration, headline, short_headline

PANEL_NAME = "RiverCoverResults"
_state: dict = {}  # the panel and the bar's message, kept between runs


def open_path(path: str) -> bool:
    return QDesktopServices.openUrl(QUrl.fromLocalFile(path))


def results_html(summary: dict) -> str:
    def link(path, text=None):
        return f"<a href='{QUrl.fromLocalFile(path).toString()}'>{html.escape(text or os.path.basename(path))}</a>"

    rows = []
    for r in summary["rows"]:
        fence = r.get("fence")
        fenced = f"{fence['vertices']} vertices, {fence['bytes']} B, {100 * fence['land_share']:.0f}% land" if fence \
            else "none"
        sortie = f"<td>{r['sortie']:02d}</td>" if summary.get("sorties") else ""
        coverage = "n/a" if r["coverage"] is None else f"{100 * r['coverage']:.1f}%"
        rows.append(f"<tr><td>{r['mission']}</td>{sortie}<td>{link(r['file'])}</td><td>{duration(r['time_s'])}</td>"
                    f"<td>{r['length_m'] / 1000:.2f} km</td><td>{coverage}</td><td>{r['waypoints']}</td>"
                    f"<td>{fenced}</td><td>{', '.join(link(p) for p in r['files'][1:])}</td></tr>")
    head = "<th>Sortie</th>" if summary.get("sorties") else ""
    report = f"<p>Plan report: {link(summary['report'])}</p>" if summary.get("report") else ""
    return (f"<p><b>{html.escape(headline(summary))}</b></p>"
            f"<p>Folder: {link(summary['folder'], summary['folder'])}</p>{report}"
            f"<table border='1' cellspacing='0' cellpadding='3'><tr><th>Part</th>{head}<th>Mission file</th>"
            f"<th>Time</th><th>Length</th><th>Coverage</th><th>Waypoints</th><th>Fence</th><th>With it</th></tr>"
            f"{''.join(rows)}</table>")


def results_panel(iface):
    """The RiverCover results dock (made once, at the bottom)."""
    from qgis.gui import QgsDockWidget

    dock = _state.get("dock")
    if dock is not None:
        return dock
    dock = QgsDockWidget("RiverCover results", iface.mainWindow())
    dock.setObjectName(PANEL_NAME)
    body = QWidget(dock)
    layout = QVBoxLayout(body)
    text = QTextBrowser(body)
    text.setObjectName("rivercoverResultsText")
    text.setOpenLinks(False)
    text.anchorClicked.connect(lambda url: QDesktopServices.openUrl(url))
    layout.addWidget(text)
    buttons = QHBoxLayout()
    folder = QPushButton("Open folder", body)
    folder.setObjectName("rivercoverOpenFolder")
    report = QPushButton("Open report", body)
    report.setObjectName("rivercoverOpenReport")
    buttons.addWidget(folder)
    buttons.addWidget(report)
    buttons.addStretch(1)
    layout.addLayout(buttons)
    dock.setWidget(body)
    folder.clicked.connect(lambda: open_path(_state["summary"]["folder"]))
    report.clicked.connect(lambda: _state["summary"].get("report") and open_path(_state["summary"]["report"]))
    iface.addDockWidget(Qt.BottomDockWidgetArea, dock)  # wide enough for the table of mission files
    _state.update(dock=dock, text=text, report_button=report)
    return dock


def show_results(iface, summary: dict) -> None:
    _state["summary"] = summary
    dock = results_panel(iface)
    _state["text"].setHtml(results_html(summary))
    _state["report_button"].setEnabled(bool(summary.get("report")))
    dock.show()
    dock.raise_()
    bar = iface.messageBar()
    if _state.get("message") is not None:
        try:
            bar.popWidget(_state["message"])
        except RuntimeError:  # closed by the user: already gone
            pass
    widget = bar.createMessage("RiverCover", short_headline(summary))
    widget.setToolTip(headline(summary))
    widget.setObjectName("rivercoverResultMessage")
    for text, name, action in (("Open folder", "rivercoverBarFolder", lambda: open_path(summary["folder"])),
                               ("Open report", "rivercoverBarReport",
                                lambda: summary.get("report") and open_path(summary["report"])),
                               ("Mission files", "rivercoverBarPanel", lambda: (dock.show(), dock.raise_()))):
        if name == "rivercoverBarReport" and not summary.get("report"):
            continue
        button = QPushButton(text, widget)
        button.setObjectName(name)
        button.clicked.connect(action)
        widget.layout().addWidget(button)
    bar.pushWidget(widget, Qgis.Success, 0)  # stays until closed or the next plan
    _state["message"] = widget
