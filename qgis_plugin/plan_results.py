"""What a plan run tells the surveyor: every mission file with its time, length and coverage, the lines
for the log, and an HTML report to keep (the plan's picture, its design rule, the times and the files).

Pure Python over the core's objects (no QGIS): the numbers are the core's simulator and swath model
applied to each mission part as its mission flies it (rivercover_core.mission.parts.part_plan).
"""
from __future__ import annotations

import datetime
import html
import os

import numpy as np

PART_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf",
                "#bcbd22", "#7f7f7f", "#393b79", "#ad494a")  # the categorized parts of styles/fences.qml too
UP, DOWN, ACROSS, TIE, TRANSIT = "#1d4ed8", "#dc2626", "#7c3aed", "#d4a017", "#6b7280"


def duration(seconds) -> str:
    from rivercover_core.pipeline import duration_text

    return duration_text(seconds)


def mission_rows(plan, split, written, values, channel, current, vehicle, final=lambda p: p,
                 starts=None) -> list[dict]:
    """One row per mission file (each part of each sortie) in the order they are flown: its number, sortie,
    file and companion files (through `final`: where they land), waypoints, the simulator's time, its
    length and survey length, the share of the reach's water its swath covers, and its fence. With `starts`
    (the ISO start of each sortie, or of the survey, under a tide or a current field), each part is timed in
    time from where the one before it ends."""
    from rivercover_core.mission import route_from_plan
    from rivercover_core.mission.output import mission_paths
    from rivercover_core.mission.parts import part_plan
    from rivercover_core.model.tide import iso, parse_time
    from rivercover_core.objectives.simulate import simulate
    from rivercover_core.objectives.swath import plan_coverage
    from rivercover_core.objectives.timed import Route

    tours = [(plan, written[0], None)] if split is None else [
        (s.plan, w, k + 1) for k, (s, w) in enumerate(zip(split.sorties, written))]
    rows, number = [], 0
    for k, (tour_plan, files, sortie) in enumerate(tours):
        clock = None if starts is None else parse_time(starts[k])
        route = route_from_plan(tour_plan, plan.design.max_deviation)
        missions = mission_paths(files.paths, values.output)
        parts = list(files.parts)
        pieces = ([(part_plan(tour_plan, route, p, k, len(parts)), p, m)
                   for k, (p, m) in enumerate(zip(parts, missions), 1)] if parts
                  else [(tour_plan, None, missions[0])])
        for piece, part, mission in pieces:
            number += 1
            stem = os.path.splitext(mission)[0]
            own = [p for p in files.paths if p == mission or p.startswith(stem + ".")]
            coverage = plan_coverage(piece, channel)[0].get("coverage")
            timing = {}
            if clock is None:
                seconds = simulate(piece, current, vehicle).total_time
            else:
                seconds = Route.of(piece, current, vehicle).simulation(clock).total_time
                timing = {"start_time": iso(clock), "end_time": iso(clock + seconds) if np.isfinite(seconds) else None}
                clock = clock + seconds if np.isfinite(seconds) else clock
            row = {"mission": number, "sortie": sortie, "file": final(mission), "files": [final(p) for p in own],
                   "waypoints": int(part.last - part.first + 1) if part is not None else int(len(route.xy)),
                   "time_s": _seconds(seconds), **timing,
                   "length_m": round(float(piece.length), 1), "survey_length_m": round(float(piece.survey_length), 1),
                   "coverage": coverage}
            if part is not None and part.fence is not None:
                row["fence"] = {"vertices": part.fence.vertex_count, "bytes": part.fence.store_bytes,
                                "exclusions": len(part.fence.keep_out), "land_share": round(part.fence.land_share, 4)}
                row["home_is_launch"] = bool(np.allclose(part.home_xy, tour_plan.start))
            rows.append(row)
    listed = {p for r in rows for p in r["files"]}
    others = [final(p) for w in written for p in w.paths if final(p) not in listed]
    if others and rows:
        rows[-1]["files"] += others  # what belongs to no one part (the shallow water) goes with the last
    return rows


def _seconds(value) -> float | None:
    return round(float(value), 1) if value is not None and np.isfinite(value) else None


def _percent(share) -> str:
    return "n/a" if share is None else f"{100 * share:.1f}%"


def mission_line(row: dict) -> str:
    fence = row.get("fence")
    fenced = (f"; fence {fence['vertices']} vertices in {fence['bytes']} bytes, {100 * fence['land_share']:.0f}% land"
              if fence else "")
    sortie = f"sortie {row['sortie']:02d}, " if row.get("sortie") else ""
    return (f"{row['mission']:>3}. {os.path.basename(row['file'])}: {sortie}{duration(row['time_s'])}, "
            f"{row['length_m'] / 1000:.2f} km, {_percent(row['coverage'])} of the water, "
            f"{row['waypoints']} waypoints{fenced}")


def headline(summary: dict) -> str:
    count = len(summary["rows"])
    return (f"{summary['method']}: survey time {duration(summary['time_s'])}{_start(summary)}, path "
            f"{summary['length_m'] / 1000:.2f} km, coverage {_percent(summary['coverage'])}; {count} mission "
            f"file{'s' if count != 1 else ''} in {summary['folder']}")


def _start(summary: dict) -> str:
    """Under a tide: when the survey starts, and what that start saves against the worst in the window."""
    if not summary.get("start_time"):
        return ""
    saving = f", saving {summary['start_saving']}" if summary.get("start_saving") else ""
    return f" from {summary['start_time']}{saving}"


def short_headline(summary: dict) -> str:
    """The message bar's one line: the method, time, length, coverage and how many mission files."""
    count = len(summary["rows"])
    return (f"{summary['method']} plan: {duration(summary['time_s'])}"
            f"{' from ' + summary['start_time'] if summary.get('start_time') else ''}, {summary['length_m'] / 1000:.1f} km, "
            f"coverage {_percent(summary['coverage'])}, {count} mission file{'s' if count != 1 else ''}")


def summary_lines(summary: dict) -> list[str]:
    """The log's account of the run: the headline, then every mission file, then the report."""
    lines = [f"RiverCover {headline(summary)}:"] + [mission_line(r) for r in summary["rows"]]
    if summary.get("report"):
        lines.append(f"plan report: {summary['report']}")
    return lines


# ---------------------------------------------------------------- the HTML report


def _svg_polyline(xy, colour: str, width: float, dashed: bool = False, opacity: float = 1.0) -> str:
    points = " ".join(f"{x:.1f},{y:.1f}" for x, y in np.asarray(xy, float))
    dash = f' stroke-dasharray="{3 * width:.1f},{2 * width:.1f}"' if dashed else ""
    return (f'<polyline points="{points}" fill="none" stroke="{colour}" stroke-width="{width:.2f}" '
            f'stroke-linejoin="round" stroke-linecap="round" opacity="{opacity}"{dash}/>')


def _svg_polygon(geom, fill: str, stroke: str, width: float, fill_opacity: float) -> str:
    from rivercover_core.geo.river import polygons_of

    paths = []
    for poly in polygons_of(geom):
        rings = [poly.exterior, *poly.interiors]
        d = " ".join("M " + " L ".join(f"{x:.1f},{y:.1f}" for x, y in np.asarray(r.coords)[:, :2]) + " Z" for r in rings)
        paths.append(f'<path d="{d}" fill="{fill}" fill-opacity="{fill_opacity}" fill-rule="evenodd" '
                     f'stroke="{stroke}" stroke-width="{width:.2f}"/>')
    return "".join(paths)


def plan_svg(plan, channel, fences, width_px: int = 960) -> str:
    """The plan as an SVG picture in its metric CRS (north up): the reach's water, each part's fence in its
    colour, the passes by direction (transits dashed), the launch and the reach's ends."""
    import shapely

    water = channel.water
    minx, miny, maxx, maxy = shapely.union_all([water, *[f for _, f in fences]]).bounds if fences else water.bounds
    pad = 0.03 * max(maxx - minx, maxy - miny)
    minx, miny, maxx, maxy = minx - pad, miny - pad, maxx + pad, maxy + pad
    w, h = maxx - minx, maxy - miny
    line = w / width_px  # one pixel at the picture's width
    height_px = int(round(width_px * h / w))
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width_px}" height="{height_px}" '
           f'viewBox="{minx:.1f} {-maxy:.1f} {w:.1f} {h:.1f}" style="background:#f8fafc">',
           '<g transform="scale(1,-1)">', _svg_polygon(channel.river.water, "#a5d8ff", "#1c7ed6", 0.8 * line, 0.9)]
    for number, fence in fences:
        colour = PART_COLOURS[(number - 1) % len(PART_COLOURS)]
        out.append(_svg_polygon(fence, colour, colour, 1.2 * line, 0.10))
    colours = {"up": UP, "down": DOWN}
    for leg in plan.legs:
        if len(leg.coords) < 2:
            continue
        if leg.kind == "transit":
            out.append(_svg_polyline(leg.coords, TRANSIT, 1.2 * line, dashed=True, opacity=0.8))
        else:
            colour = TIE if leg.kind == "tie" else colours.get(leg.direction, ACROSS)
            out.append(_svg_polyline(leg.coords, colour, 1.6 * line))
    for xy, colour in ((channel.upstream, "#15803d"), (channel.downstream, "#b91c1c"), (plan.start, "#111827")):
        out.append(f'<circle cx="{xy[0]:.1f}" cy="{xy[1]:.1f}" r="{6 * line:.1f}" fill="{colour}" '
                   f'stroke="white" stroke-width="{1.5 * line:.1f}"/>')
    out.append("</g></svg>")
    return "".join(out)


def _table(header: list[str], rows: list[list]) -> str:
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def part_fences(written) -> list[tuple[int, object]]:
    """(part number, inclusion polygon) of every fenced mission part, numbered as mission_rows numbers them."""
    out, number = [], 0
    for w in written:
        for part in (w.parts or [None]):
            number += 1
            if part is not None and part.fence is not None:
                out.append((number, part.fence.inclusion))
    return out


def report_html(plan, channel, summary: dict, rows: list[dict], split, values, destination: str,
                written=()) -> str:
    """A self-contained HTML page of the plan: what a surveyor keeps with the mission files."""
    from rivercover_core import __version__
    from rivercover_core.options import METHODS, PLAN, by_name

    from .wording import in_dialog_terms

    method_names = dict(zip(METHODS, by_name(PLAN)["method"].choice_labels))
    fence_shapes = part_fences(written)
    design = [("Method", method_names.get(plan.method, plan.method)),
              ("Line spacing", f"{plan.spacing:.2f} m"),
              ("Spacing rule", in_dialog_terms(summary.get("spacing_rule", ""))),
              ("Clearance off the banks", f"{plan.design.clearance:.2f} m"),
              ("Waypoints within", f"{plan.design.max_deviation:.2f} m of the lines"),
              ("Reach", f"{channel.length / 1000:.2f} km long, median width {channel.median_width:.1f} m"),
              ("Survey speed", f"{values.speed:g} m/s through the water"),
              ("Current", _describe(summary.get("current"))),
              ("Vehicle", _describe(summary.get("vehicle")))]
    if plan.design.min_depth_m is not None:
        design.append(("Minimum depth planned", f"{plan.design.min_depth_m:g} m "
                                                f"({_percent(plan.design.shallow_share)} of the water shallower)"))
    if plan.ties:
        design.append(("Tie lines", f"{len(plan.ties)}, at most {plan.design.tie_interval_m:.0f} m apart"))
    times = [("Survey time (simulated)", duration(summary.get("time_s"))),
             ("Path length", f"{plan.length / 1000:.2f} km"), ("Survey lines", f"{plan.survey_length / 1000:.2f} km"),
             ("Coverage of the reach's water", _percent(summary.get("coverage"))),
             ("Every leg drivable against the current", "yes" if summary.get("feasible") else "no")]
    if split is not None:
        times.append(("Sorties", f"{len(split.sorties)}, {duration(split.total_time_s)} in all"))
    files = [[r["mission"], *([r["sortie"]] if split is not None else []), os.path.basename(r["file"]),
              duration(r["time_s"]), f"{r['length_m'] / 1000:.2f} km", _percent(r["coverage"]), r["waypoints"],
              f"{r['fence']['vertices']} / {r['fence']['bytes']} B / {100 * r['fence']['land_share']:.0f}% land"
              if r.get("fence") else "none", ", ".join(os.path.basename(p) for p in r["files"][1:])] for r in rows]
    header = ["Part", *(["Sortie"] if split is not None else []), "Mission file", "Time", "Length", "Coverage",
              "Waypoints", "Fence (vertices / bytes / land)", "With it"]
    warnings = list(plan.warnings) + list(summary.get("warnings", []))
    title = f"Survey plan: {os.path.basename(destination)}"
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>", f"<title>{html.escape(title)}</title>",
        "<style>body{font-family:sans-serif;margin:2em;color:#111827;max-width:1100px}"
        "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #cbd5e1;padding:3px 8px;"
        "text-align:left;font-size:0.92em}th{background:#e2e8f0}h2{margin-top:1.4em}.legend span{margin-right:1.2em}"
        "</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
        f"<p>Planned {datetime.datetime.now():%Y-%m-%d %H:%M} with RiverCover {__version__} in QGIS; water "
        f"{html.escape(os.path.basename(str(values.water or channel.river.source or '')))}; folder "
        f"{html.escape(os.path.dirname(os.path.abspath(destination)))}.</p>",
        plan_svg(plan, channel, fence_shapes),
        "<p class='legend'>" + "".join(f"<span style='color:{c}'>&#9632; {t}</span>" for c, t in (
            (UP, "survey upstream"), (DOWN, "survey downstream"), (TIE, "tie line"), (TRANSIT, "transit"),
            ("#15803d", "upstream end"), ("#b91c1c", "downstream end"), ("#111827", "launch"))) +
        ("<span>coloured outlines: each mission part's fence</span>" if fence_shapes else "") + "</p>",
        "<h2>Design</h2>", _table(["", ""], design),
        "<h2>Times</h2>", _table(["", ""], times),
        "<h2>Mission files, in the order they are flown</h2>", _table(header, files),
    ]
    if warnings:
        parts += ["<h2>Notes</h2><ul>"] + [f"<li>{html.escape(in_dialog_terms(w))}</li>" for w in warnings] + ["</ul>"]
    parts.append("</body></html>")
    return "\n".join(parts)


UNITS = {"speed": "m/s", "turn_rate": "deg/s", "min_turn_radius": "m", "free_turn": "deg"}  # the vehicle's
SUFFIXES = (("_m_s", "m/s"), ("_deg", "deg"), ("_m", "m"), ("_s", "s"))


def _describe(value) -> str:
    """A model's description (the core's describe(): {'mean_speed_m_s': 0.5, ...}) in words with units."""
    if not isinstance(value, dict):
        return str(value or "")
    words = []
    for key, v in value.items():
        if isinstance(v, (list, dict)):
            continue
        unit = UNITS.get(key, "")
        for suffix, name in SUFFIXES:
            if not unit and key.endswith(suffix):
                key, unit = key[:-len(suffix)], name
        shown = f"{v:g}" if isinstance(v, float) else str(v)
        words.append(f"{key.replace('_', ' ')} {shown}{' ' + unit if unit else ''}")
    return ", ".join(words)
