"""Pictures of rivers, channels and plans (matplotlib, no display needed)."""
from __future__ import annotations

import numpy as np

from ..fileio import atomic_path
from ..geo.vectors import polygons_of

WATER, REACH, LAND = "#d7e9f7", "#a9cbe8", "#f4f1ea"
SHALLOW = "#e8d9a8"  # water too shallow to plan
DIRECTION_COLOURS = {"up": "#d62728", "down": "#1f77b4", None: "#2ca02c"}


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import warnings

    import matplotlib

    matplotlib.use("Agg", force=False)
    with warnings.catch_warnings():  # Debian's mpl_toolkits beside pip's matplotlib: no 3D needed here
        warnings.simplefilter("ignore", UserWarning)
        import matplotlib.pyplot as plt
    return plt


def _figure(geom, size=9.0):
    plt = pyplot()
    x0, y0, x1, y1 = geom.bounds
    aspect = (y1 - y0) / max(x1 - x0, 1e-9)
    w = size if aspect <= 1 else size / aspect
    h = size * aspect if aspect <= 1 else size
    fig, ax = plt.subplots(figsize=(max(w, 4), max(h, 4)))
    ax.set_facecolor(LAND)
    ax.set_aspect("equal")
    ax.set_xlabel("easting (m)")
    ax.set_ylabel("northing (m)")
    ax.ticklabel_format(useOffset=False, style="plain")
    return fig, ax


def _fill(ax, geom, colour, **kw):
    for poly in polygons_of(geom):
        ax.fill(*poly.exterior.xy, color=colour, lw=0, **kw)
        for ring in poly.interiors:
            ax.fill(*ring.xy, color=LAND, lw=0)


def _fill_with_holes(ax, geom, colour):
    """Polygons filled with their holes left open (what lies under a hole stays visible)."""
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path
    from shapely.geometry.polygon import orient

    for poly in polygons_of(geom):
        poly = orient(poly, 1.0)  # exterior counter-clockwise, holes clockwise: the non-zero rule opens the holes
        rings = [np.asarray(poly.exterior.coords)] + [np.asarray(r.coords) for r in poly.interiors]
        codes = [np.r_[Path.MOVETO, np.full(len(r) - 1, Path.LINETO)] for r in rings]
        ax.add_patch(PathPatch(Path(np.vstack(rings), np.concatenate(codes)), facecolor=colour, lw=0))


def _save(fig, path):
    import matplotlib.pyplot as plt

    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png")
    plt.close(fig)


def plot_channel(channel, path: str, title: str = "") -> None:
    fig, ax = _figure(channel.water)
    x0, y0, x1, y1 = channel.water.bounds
    pad = 0.05 * max(x1 - x0, y1 - y0)
    _fill(ax, channel.river.water, WATER)
    _fill(ax, channel.water, REACH)
    ax.plot(*channel.left_points.T, color="#2ca02c", lw=1.0, label="left bank")
    ax.plot(*channel.right_points.T, color="#9467bd", lw=1.0, label="right bank")
    ax.plot(*channel.xy.T, color="k", lw=0.8, label="centreline")
    step = max(1, int(round(channel.median_width / channel.ds)))
    for sec in channel.sections(slice(None, None, step)):
        ax.plot(sec[:, 0], sec[:, 1], color="#ff7f0e", lw=0.4)
    ax.plot(*channel.upstream, "^", color="k", ms=7, label="upstream end")
    ax.plot(*channel.downstream, "v", color="k", ms=7, label="downstream end")
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + pad)
    ax.set_title(title or f"channel: {channel.length / 1000:.2f} km, median width {channel.median_width:.0f} m")
    ax.legend(loc="best", fontsize=8)
    _save(fig, path)


TIE_COLOUR = "#d4a017"


def plot_plan(plan, water, path: str, title: str = "", reach=None, marks=None) -> None:
    """The plan over the water: survey legs coloured by direction, transits dashed, numbered passes."""
    fig, ax = _figure(reach if reach is not None else water)
    box = (reach if reach is not None else water).bounds
    pad = 0.05 * max(box[2] - box[0], box[3] - box[1])
    _fill(ax, water, WATER)
    if reach is not None:
        _fill(ax, reach, REACH)
    if getattr(plan, "shallow", None) is not None:
        _fill_with_holes(ax, plan.shallow, SHALLOW)
    for leg in plan.legs:
        c = np.asarray(leg.coords)
        if leg.kind == "survey":
            colour = "#ff7f0e" if leg.bend == "crossing" else DIRECTION_COLOURS.get(leg.direction, "#2ca02c")
            ax.plot(c[:, 0], c[:, 1], color=colour, lw=1.1)
            if len(c) > 2:
                m = len(c) // 2
                ax.annotate("", xy=c[m + 1], xytext=c[m], arrowprops=dict(arrowstyle="->", color=colour, lw=1.2))
        elif leg.kind == "tie":
            ax.plot(c[:, 0], c[:, 1], color=TIE_COLOUR, lw=1.4)
        else:
            ax.plot(c[:, 0], c[:, 1], color="#555555", lw=0.8, ls="--")
    handles = [
        ax.plot([], [], color=DIRECTION_COLOURS["up"], label="survey upstream")[0],
        ax.plot([], [], color=DIRECTION_COLOURS["down"], label="survey downstream")[0],
        ax.plot([], [], color="#ff7f0e", label="crossing")[0],
        ax.plot([], [], color="#555555", ls="--", label="transit")[0],
        *([ax.plot([], [], color=TIE_COLOUR, lw=1.4, label="tie line")[0]] if plan.ties else []),
        ax.plot(*plan.start, "o", color="k", ms=8, label="launch")[0],
    ]
    for label, pts, style in (marks or []):
        pts = np.asarray(pts)
        if len(pts):
            handles.append(ax.plot(pts[:, 0], pts[:, 1], style, ms=4, label=label)[0])
    if getattr(plan, "shallow", None) is not None:
        handles.append(ax.fill([], [], color=SHALLOW, label="too shallow, not planned")[0])
    ax.legend(loc="best", fontsize=8, handles=handles)
    ax.set_xlim(box[0] - pad, box[2] + pad)
    ax.set_ylim(box[1] - pad, box[3] + pad)
    ax.set_title(title or f"{plan.method}: {plan.length / 1000:.2f} km, {len(plan.passes)} survey legs")
    _save(fig, path)


def plot_depth_map(dmap, path: str, soundings_xy=None) -> None:
    """Mean depth and its standard deviation side by side (stacked for a wide reach), map metres."""
    plt = pyplot()
    rows, cols = dmap.mean.shape
    t = dmap.transform
    extent = (t.c, t.c + t.a * cols, t.f + t.e * rows, t.f)
    wide = cols >= rows
    panel = float(np.clip(9.0 * (rows / cols if wide else cols / rows), 2.0, 6.0))  # the short side, inches
    size = (11.0, 2 * panel + 1.2) if wide else (2 * panel + 2.5, 9.0)
    fig, axes = plt.subplots(2 if wide else 1, 1 if wide else 2, figsize=size)
    for ax, band, cmap, label in ((axes[0], dmap.mean, "viridis_r", "mean depth (m)"),
                                  (axes[1], dmap.std, "magma", "standard deviation (m)")):
        ax.set_facecolor(LAND)
        image = ax.imshow(np.ma.masked_invalid(band), extent=extent, cmap=cmap, interpolation="nearest")
        fig.colorbar(image, ax=ax, label=label, shrink=0.8)
        if soundings_xy is not None and len(soundings_xy) and band is dmap.std:
            step = max(1, len(soundings_xy) // 20000)
            ax.plot(*np.asarray(soundings_xy)[::step].T, ",", color="#ffffff", alpha=0.4)
        ax.set_aspect("equal")
        ax.ticklabel_format(useOffset=False, style="plain")
        ax.set_xlabel(f"easting (m, EPSG:{dmap.epsg})")
        ax.set_ylabel("northing (m)")
    rmse = f", hold-out RMSE {dmap.holdout_rmse:.3f} m" if np.isfinite(dmap.holdout_rmse) else ""
    fig.suptitle(f"depth map: {dmap.soundings_used:,} soundings, {dmap.resolution:g} m cells{rmse}")
    _save(fig, path)


def plot_sorties(sorties, landings, water, path: str, reach=None, title: str = "") -> None:
    """Each sortie of a split in its own colour (transits dashed), the landing points marked."""
    plt = pyplot()
    area = reach if reach is not None else water
    fig, ax = _figure(area)
    box = area.bounds
    pad = 0.05 * max(box[2] - box[0], box[3] - box[1])
    _fill(ax, water, WATER)
    if reach is not None:
        _fill(ax, reach, REACH)
    colours = plt.get_cmap("tab10")
    for k, sortie in enumerate(sorties):
        colour = colours(k % 10)
        for leg in sortie.plan.legs:
            c = np.asarray(leg.coords)
            ax.plot(c[:, 0], c[:, 1], color=colour, lw=1.1 if leg.kind == "survey" else 0.8,
                    ls="-" if leg.kind == "survey" else "--")
        ax.plot([], [], color=colour, label=f"sortie {k + 1}: {sortie.time_s / 60:.0f} min")
    xy = np.asarray(landings, float)
    ax.plot(xy[:, 0], xy[:, 1], "s", color="k", ms=6, label="landing points")
    ax.legend(loc="best", fontsize=8)
    ax.set_xlim(box[0] - pad, box[2] + pad)
    ax.set_ylim(box[1] - pad, box[3] + pad)
    ax.set_title(title or f"{len(sorties)} sorties, {sum(s.time_s for s in sorties) / 3600:.1f} h in all")
    _save(fig, path)
