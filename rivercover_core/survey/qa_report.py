"""What a surveyor files after the QA: the map (PNG) and an HTML report (map, tables, verdict) in one file."""
from __future__ import annotations

import base64
import datetime
import html
import io

import numpy as np
import shapely

from ..model.orders import DENSITY_SHARE, MIN_SOUNDINGS, TVU_SHARE

MAX_PIXELS = 1600  # the map's longer side, in grid nodes shown (the grid is strided down to it)


def plot_qa(qa, holidays, path_or_buffer, title: str | None = None) -> None:
    """Sounding count per node (log scale; grey where empty) and the holidays outlined in red. Drawn on a
    bare matplotlib Figure (no pyplot: inside QGIS pyplot's backend would be Qt's, and a GeoPackage layer
    written in the same qgis_process run then lost its table)."""
    import matplotlib
    from matplotlib.figure import Figure

    from ..views.render import LAND
    s = qa.stats
    f = s.frame
    step = max(1, int(np.ceil(max(f.rows, f.cols) / MAX_PIXELS)))
    row, col = np.divmod(s.nodes, f.cols)  # every step-th node of every step-th row: the picture's pixels
    on = (row % step == 0) & (col % step == 0)
    shown = np.full((-(-f.rows // step), -(-f.cols // step)), np.nan, np.float32)
    shown[row[on] // step, col[on] // step] = s.count[on]
    extent = (f.x0, f.x0 + f.res * f.cols, f.y1 - f.res * f.rows, f.y1)
    wide = f.cols >= f.rows
    fig = Figure(figsize=(11, 8.5) if wide else (8.5, 11))
    ax = fig.subplots()
    ax.set_facecolor(LAND)
    cmap = matplotlib.colormaps["viridis"].copy()
    cmap.set_under("#bdbdbd")
    from matplotlib.colors import LogNorm

    top = max(2.0, float(np.nanpercentile(shown[shown > 0], 99))) if np.any(shown > 0) else 2.0
    image = ax.imshow(np.ma.masked_invalid(np.where(shown == 0, 0.5, shown)), extent=extent, cmap=cmap,
                      norm=LogNorm(vmin=1.0, vmax=top), interpolation="nearest")
    fig.colorbar(image, ax=ax, label="soundings per node (grey: none)", shrink=0.7, extend="min")
    for poly in holidays:
        for part in shapely.get_parts(poly):
            if part.geom_type == "Polygon":
                ax.plot(*part.exterior.xy, color="#dc2626", lw=1.2)
    for part in shapely.get_parts(qa.water):
        if part.geom_type == "Polygon":
            ax.plot(*part.exterior.xy, color="#1e3a8a", lw=0.4)
    ax.set_aspect("equal")
    ax.ticklabel_format(useOffset=False, style="plain")
    ax.set_xlabel(f"easting (m, EPSG:{f.epsg})")
    ax.set_ylabel("northing (m)")
    r = qa.asked
    verdict = "PASS" if not r.failures else "FAIL"
    ax.set_title(title or f"IHO S-44 (2020) {qa.order.title}: {verdict}; {f.res:g} m nodes, {len(r.holiday_nodes)} "
                          f"holidays (red), {qa.soundings:,} soundings")
    fig.tight_layout()
    fig.savefig(path_or_buffer, dpi=110, format="png")


def write_qa_png(qa, holidays, path: str) -> None:
    from ..fileio import atomic_path

    with atomic_path(path) as tmp:
        plot_qa(qa, holidays, tmp)


def _pct(value) -> str:
    return "not assessed" if value is None else f"{100 * value:.1f}%"


def report_html(qa, holidays, features, inputs: list[str]) -> str:
    """The report: verdict, what was checked and how, the map, every order's numbers, the holidays."""
    buffer = io.BytesIO()
    plot_qa(qa, holidays, buffer)
    picture = base64.b64encode(buffer.getvalue()).decode("ascii")
    s = qa.summary()
    e = html.escape
    verdict = "PASS" if s["pass"] else "FAIL"
    colour = "#15803d" if s["pass"] else "#b91c1c"
    rows = [("Order", f"IHO S-44 (2020) {qa.order.title}"), ("Grid", f"{s['resolution_m']:g} m nodes, EPSG:"
            f"{s['grid']['epsg']}; {s['resolution_rule']}"), ("Survey area", f"{s['area_m2']:,.0f} m2, "
            f"{s['nodes']:,} nodes"), ("Soundings", f"{s['soundings']:,} read, {s['soundings_in_area']:,} in the "
            f"area"), (f"Nodes with {MIN_SOUNDINGS}+ soundings", f"{_pct(s['dense_share'])} (needs "
            f"{DENSITY_SHARE:.0%})"), ("Nodes within TVU", f"{_pct(s['tvu_share'])} (needs {TVU_SHARE:.0%}; "
            f"TVU estimate 1.96 sd against sqrt(a² + (b d)²) = a {qa.order.a:g} m, b {qa.order.b:g})"),
            ("Coverage", f"{s['coverage_pct']:.2f}% of the nodes sounded"),
            ("Holidays", f"{s['holidays']['count']} ({s['holidays']['area_m2']:,.1f} m2 of whole nodes): "
            f"{s['holidays']['rule']}")]
    table = "".join(f"<tr><th>{e(k)}</th><td>{e(v)}</td></tr>" for k, v in rows)
    orders = []
    for name, o in s["orders"].items():
        if o.get("pass") is None:
            orders.append(f"<tr><td>{e(name)}</td><td colspan=7>{e(o['why'])}</td></tr>")
            continue
        mark = "pass" if o["pass"] else "fail"
        orders.append(f"<tr class={mark}><td>{e(name)}</td><td>{o['resolution_m']:g} m</td>"
                      f"<td>{_pct(o['dense_share'])}</td><td>{_pct(o['tvu_share'])}</td>"
                      f"<td>{o['coverage_pct']:.2f}%</td><td>{o['holidays']} ({o['holiday_area_m2']:,.1f} m2)</td>"
                      f"<td><b>{mark.upper()}</b></td><td>{e('; '.join(o['fails']))}</td></tr>")
    listed = sorted(features, key=lambda f: -f["properties"]["area_m2"])[:200]
    holiday_rows = "".join(
        f"<tr><td>{e(p['name'])}</td><td>{p['area_m2']:,.1f}</td><td>{p['nodes']}</td>"
        f"<td>{'' if p['depth_m'] is None else p['depth_m']}</td><td>{p['lon']:.7f}</td><td>{p['lat']:.7f}</td></tr>"
        for p in (f["properties"] for f in listed))
    notes = "".join(f"<li>{e(n)}</li>" for n in s["notes"])
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    sources = "".join(f"<li>{e(p)}</li>" for p in inputs)
    more = f" (the {len(listed)} largest of {len(features)})" if len(features) > len(listed) else ""
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>RiverCover QA: {e(qa.order.title)} {verdict}</title>
<style>body{{font-family:sans-serif;margin:2em;max-width:70em}} table{{border-collapse:collapse;margin:1em 0}}
th,td{{border:1px solid #ccc;padding:0.3em 0.6em;text-align:left;vertical-align:top}} tr.pass td{{background:#f0fdf4}}
tr.fail td{{background:#fef2f2}} .verdict{{font-size:2em;font-weight:bold;color:{colour}}} img{{max-width:100%}}</style>
</head><body>
<h1>Survey QA against IHO S-44 (2020)</h1>
<p class="verdict">{e(qa.order.title)}: {verdict}</p>
<p>{e('; '.join(s['fails'])) if s['fails'] else 'Every check of the order is met.'}</p>
<table>{table}</table>
<h2>Map</h2><img alt="sounding count per node and holidays" src="data:image/png;base64,{picture}">
<h2>Every order</h2>
<table><tr><th>order</th><th>node</th><th>nodes with {MIN_SOUNDINGS}+</th><th>within TVU</th><th>coverage</th>
<th>holidays</th><th>verdict</th><th>why</th></tr>{''.join(orders)}</table>
<p>Density: at least {DENSITY_SHARE:.0%} of the nodes with {MIN_SOUNDINGS} soundings or more (Exclusive, Special, 1a;
for 1b and 2, judged by line spacing, the share of the sounded nodes is reported only). Uncertainty: at least {TVU_SHARE:.0%} of those nodes within the order's TVU. Coverage: 1b and 2 at least 5%.
Holidays: none (Exclusive, Special, 1a: gaps that hold a square of the feature size; 1b, 2: gaps wider than the
5th edition's line spacing).</p>
<h2>Holidays{more}</h2>
<table><tr><th>name</th><th>area (m2)</th><th>nodes</th><th>depth (m)</th><th>lon</th><th>lat</th></tr>{holiday_rows}</table>
<h2>Inputs and notes</h2><ul>{sources}</ul><ul>{notes}</ul>
<p>Written by RiverCover, {stamp}.</p>
</body></html>
"""


def write_report(qa, holidays, features, inputs, path: str) -> None:
    from ..fileio import atomic_write

    text = report_html(qa, holidays, features, inputs)
    with atomic_write(path) as fh:
        fh.write(text)
