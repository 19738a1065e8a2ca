"""The pipeline from option values (options.py) to a plan and its summary: what `rivercover plan` and the
QGIS plan algorithm both run. `values` is any object with the options' names as attributes (argparse's
namespace, or the one qgis_plugin builds from its parameters)."""
from __future__ import annotations

import numpy as np

from .errors import RiverCoverError


def load_water(values):
    """The river of `values.water` (a file path); with both ends given, a raster is read only in the
    window round the reach and of a polygon file only the water at the reach's points is kept."""
    from .geo.river import load_river

    return load_river(values.water, water_values=values.water_values, min_area_m2=values.min_area,
                      around=reach_points(values), water_min=getattr(values, "water_min", None))


def reach_points(values):
    """The ReachPoints (ends, launch point, snap tolerance) of `values`, or None without both ends."""
    from .geo.window import ReachPoints
    from .options import SNAP_TOLERANCE

    up, down = getattr(values, "upstream", None), getattr(values, "downstream", None)
    if up is None and down is None:
        return None
    if up is None or down is None:
        raise RiverCoverError("give both --upstream and --downstream (the reach whose water is read), or neither")
    start = getattr(values, "start", None)
    tolerance = getattr(values, "snap_tolerance", None)
    return ReachPoints(ends=(tuple(up), tuple(down)), others=(tuple(start),) if start else (),
                       snap_tolerance_m=SNAP_TOLERANCE if tolerance is None else tolerance)


def reach_channel(river, values, progress=None):
    from .model.channel import build_channel

    return build_channel(river, values.upstream, values.downstream, ds=values.ds,
                         snap_tolerance=values.snap_tolerance, progress=progress)


def current_of(channel, values):
    from .model import currents
    from .model.currents import CurrentOptions, current_model
    from .model.tide import tidal_current

    if getattr(values, "current_field", None):  # a hydrodynamic model's current over time (model/tide_field.py)
        from .model.tide_field import field_current

        return field_current(channel, values)
    return tidal_current(channel, current_model(channel, CurrentOptions(
        mean_speed=values.current_speed, depth=currents.DEPTH if getattr(values, "depth", None) is None else values.depth,
        friction=values.friction, gamma=values.gamma,
        raster=values.current_raster, points=values.current_points)), values)


def vehicle_of(values, speed: float | None = None):
    """The vehicle at `speed` (plan's survey speed) or at values.vehicle_speed (simulate)."""
    from .model.vehicle import Vehicle

    return Vehicle(speed=values.vehicle_speed if speed is None else speed, turn_rate=values.turn_rate,
                   min_turn_radius=values.min_turn_radius)


PLANNER_OPTIONS = ("angle", "crossing_length", "min_cluster_length", "passes", "tie_spacing", "tie_ratio",
                   "min_turn_radius", "beam", "max_jump", "max_states", "lane_deadheads")


def plan_survey(channel, values, progress=None):
    """(plan, current, vehicle): the survey `values.method` plans, and the models it was planned and is timed with."""
    from .model.sensors import survey_spacing
    from .coverage.planners import make_plan
    from .coverage.planners.tidal_shallows import add_shallows, levelled_design

    current, vehicle = current_of(channel, values), vehicle_of(values, speed=values.speed)
    options = {k: getattr(values, k) for k in PLANNER_OPTIONS if getattr(values, k, None) is not None}
    sensor = sensor_of(values)
    levelled = levelled_design(channel, sensor, current)  # a tide's level: lanes at low water, tidal shallows
    if levelled is None or values.spacing is not None:  # (--spacing with a sensor: the one-source error)
        spacing = survey_spacing(channel, values.spacing, sensor)
    else:
        spacing, current = levelled.choice, levelled.current
    if getattr(values, "tide_plan", False):  # the tide-aware planner (coverage/planners/tidal.py)
        from .coverage.planners.tidal import tidal_plan_of

        plan = tidal_plan_of(channel, values, spacing, current, vehicle, options, progress)
    else:
        plan = make_plan(channel, values.method, spacing, start_lonlat=values.start, clearance=values.clearance,
                         max_deviation=values.max_deviation, progress=progress, current=current, vehicle=vehicle,
                         **options)
    plan, current = add_shallows(plan, levelled, channel, vehicle, current)
    return plan, current, vehicle


SENSOR_OPTIONS = ("standard", "swath_angle", "depth_raster")


def sensor_of(values):
    """The sensor options of `values`, or None when no sensor is named (then the spacing is given)."""
    from .model.sensors import SensorOptions

    if getattr(values, "sensor", None) is None:
        for name in SENSOR_OPTIONS:
            if getattr(values, name, None) is not None:
                raise RiverCoverError(f"--{name.replace('_', '-')} belongs to a sensor; give --sensor singlebeam or "
                                      f"multibeam with it, or leave it out and give --spacing")
        return None
    return SensorOptions(sensor=values.sensor, standard=values.standard, swath_angle=values.swath_angle,
                         overlap=values.overlap, depth=values.depth, depth_raster=values.depth_raster,
                         min_depth=values.min_depth)


def shallow_path(output: str) -> str:
    """Where the shallow-water layer goes: beside the plan, OUT_shallow.geojson."""
    import os

    return os.path.splitext(output)[0] + "_shallow.geojson"


def write_shallow(plan, path: str) -> str:
    import json

    from .model.plan import shallow_feature
    from .fileio import atomic_write

    doc = {"type": "FeatureCollection", "name": "rivercover shallow water", "features": [shallow_feature(plan)]}
    with atomic_write(path) as fh:
        json.dump(doc, fh)
    return path
# What a plan carries of the options it was written with, so that resume (and report, simulate) given the
# saved plan or the mission that flew need none of them again: the reach, the landing points, the
# mission's and the fence's settings, the current and the vehicle.
CARRIED_SETTINGS = ("water", "water_values", "water_min", "min_area", "upstream", "downstream", "snap_tolerance", "ds",
                    "start", "landing", "speed", "transit_speed", "max_items", "rtl", "fence_vertices", "fence_bytes",
                    "fence_margin", "no_fence", "current_speed", "depth", "friction", "gamma", "current_raster",
                    "current_points", "turn_rate", "min_turn_radius")
PATH_SETTINGS = ("water", "current_raster", "current_points")


def with_settings(plan, values):
    """The plan carrying the CARRIED_SETTINGS of `values` (files as absolute paths)."""
    import os
    from dataclasses import replace

    settings = {}
    for name in CARRIED_SETTINGS:
        value = getattr(values, name, None)
        if value is None:
            continue
        if name in PATH_SETTINGS and isinstance(value, str) and os.path.exists(value):
            value = os.path.abspath(value)
        settings[name] = [list(v) for v in value] if name == "landing" else (
            list(value) if isinstance(value, tuple) else value)
    return replace(plan, settings=settings)


def carried_value(values, name: str, plan, default=None):
    """values.name where the user gave it (not None), else what the plan carries, else `default`."""
    value = getattr(values, name, None)
    if value is not None:
        return value
    carried = plan.settings.get(name)
    if carried is None:
        return default
    if name in ("upstream", "downstream", "start"):
        return tuple(carried)
    if name == "landing":
        return [tuple(p) for p in carried]
    return carried


def write_plan(plan, values, log=None, water=None) -> list[str]:
    """The mission or lines file(s) of values.output; a long mission is split at values.max_items."""
    return write_plan_files(plan, values, log, water).paths


def write_plan_files(plan, values, log=None, water=None, rally_xy=None):
    """write_plan, and the fence of every mission part (Written.fences) when `water` is given and
    values.no_fence is not set; rally points at `rally_xy` (default: the launch point)."""
    from .mission.output import export_plan

    plan = with_settings(plan, values)
    written = export_plan(plan, values.output, export_settings(plan, values), log=log, water=water,
                          fence=fence_settings(values), rally_xy=rally_xy)
    if plan.shallow is not None and not plan.shallow.is_empty:  # the water too shallow to plan, beside it
        written.paths.append(write_shallow(plan, shallow_path(values.output)))
    return written


def export_settings(plan, values):
    """The mission options of `values`, with the plan's own waypoint thinning."""
    from .mission.output import ExportSettings

    return ExportSettings(values.speed, values.max_items, plan.design.max_deviation, values.rtl, values.transit_speed)


def fence_settings(values):
    """The geofence options (options.FENCE) of `values`."""
    from .mission.output import FenceSettings

    return FenceSettings(enabled=not getattr(values, "no_fence", False),
                         vertices=getattr(values, "fence_vertices", FenceSettings.vertices),
                         margin=getattr(values, "fence_margin", FenceSettings.margin),
                         store_bytes=getattr(values, "fence_bytes", FenceSettings.store_bytes))


def landings_of(channel, values, launch=None):
    """The launch point (metres: `launch`, else values.start or the downstream end, moved onto the water)
    and the values.landing points: where sorties and rests may start and end."""
    from .coverage.planners import snap_launch
    from .coverage.sorties import landing_points

    if launch is None:
        start = channel.river.from_lonlat(values.start) if values.start is not None else channel.downstream
        launch = snap_launch(channel, start)
    return landing_points(channel, launch, values.landing)


def split_sorties(plan, channel, current, vehicle, values, landings):
    """The plan cut into sorties within values.endurance minutes (a coverage.sorties.SortieSplit)."""
    from .coverage.sorties import split_plan

    return split_plan(plan, channel, current, vehicle, values.endurance * 60.0, landings)


def write_sorties_of(split, plan, values, water=None, log=None):
    """Each sortie as OUT_sNN.EXT (split further at values.max_items), with its fences (when `water` is
    given) and rally points at the landing points: the mission.output.Written of each sortie."""
    from dataclasses import replace

    from .mission import write_sorties

    carried = with_settings(plan, values).settings
    split = replace(split, sorties=tuple(replace(s, plan=replace(s.plan, settings=carried)) for s in split.sorties))
    return write_sorties(split, values.output, export_settings(plan, values), log=log, water=water,
                         fence=fence_settings(values))


def sortie_timing(split, current, vehicle, summary) -> list[dict]:
    """Under a tide or a current field, each sortie's start_time, end_time and time flown back to back from the
    summary's start_time ([] under a steady current); RiverCoverError, before anything is written, where a
    sortie would end after the series."""
    from .objectives.sortie_times import sortie_times

    return sortie_times(split, current, vehicle, summary.get("start_time"))


def sortie_summary(split, outputs, channel=None, timing=()) -> dict:
    """The `sorties` (in the order they are flown, each with its sortie_timing), `carries` (by land, between
    landing points) and `sortie_totals` of a plan's summary."""
    sorties = split.entries([out.paths for out in outputs], [out.fences for out in outputs])
    for entry, times in zip(sorties, timing):
        entry.update(times)
    return {"sorties": sorties, "carries": split.carry_entries(channel), "sortie_totals": split.summary()}


def carry_lines(split, channel=None) -> list[str]:
    """One line a carry by land the sorties need, for the terminal and the QGIS log."""
    return [f"carry the boat by land from {c['from'][0]:.6f},{c['from'][1]:.6f} to {c['to'][0]:.6f},{c['to'][1]:.6f} "
            f"before sortie {c['before_sortie']:02d} ({c.get('along_river_m', c['straight_m']) / 1000:.1f} km "
            f"{'along the river' if 'along_river_m' in c else 'apart'}): no order of the sorties chains them all there"
            for c in split.carry_entries(channel)]


def rest_of(plan, channel, values, track, landings, start=None):
    """(the survey.resume.Rest of an interrupted run whose log's track is `track`, current, vehicle):
    the passes seen less than values.min_seen, from `start` (metres; default where the track ends)."""
    from .coverage.passes import PassGeometry
    from .coverage.route import Router
    from .survey.report import report_track
    from .survey.resume import plan_rest

    report = report_track(plan, track, channel.water)
    router = Router(PassGeometry(channel, plan.design.clearance, plan.design.max_deviation))
    current, vehicle = current_of(channel, values), vehicle_of(values, speed=values.speed)
    rest = plan_rest(plan, report, router, current, vehicle, landings, start=start, min_seen=values.min_seen)
    return rest, current, vehicle


def swath_model(channel, values):
    """The swath the plan's interior holidays are measured with: with depth-adaptive multibeam lanes (a depth
    raster), the swath at the local depth (objectives.swath.depth_swath); else None, the lines buffered by half
    the spacing."""
    sensor = sensor_of(values)
    if sensor is None or not sensor.adaptive:
        return None
    from .model.sensors import read_depth_raster
    from .objectives.swath import depth_swath

    return depth_swath(read_depth_raster(sensor.depth_raster, channel), sensor.swath_angle)


def plan_summary(plan, channel, current, vehicle, swath=None) -> dict:
    """What a user reads after planning: lengths, the simulator's time and coverage, the interior holidays (at
    the `swath` model, default the lines buffered by half the spacing), clusters and segments."""
    from .model.plan import Search, Spans
    from .objectives.holidays import plan_holidays
    from .objectives.summary import summary as simulate_summary

    out = {
        "method": plan.method, "path_length_m": round(plan.length, 1), "survey_length_m": round(plan.survey_length, 1),
        "survey_legs": len(plan.passes), "reach_length_m": round(channel.length, 1),
        "median_width_m": round(channel.median_width, 1), "closed": plan.closed,
        "spacing_m": round(plan.spacing, 2), "clearance_m": round(plan.design.clearance, 2),
        **{k: v for k, v in plan.design.facts().items() if k in DESIGN_KEYS},
    }
    if channel.river.water_rule:
        out["water"] = channel.river.water_rule
    if plan.ties:
        out.update(tie_lines=len(plan.ties), tie_length_m=round(sum(t.length for t in plan.ties), 1),
                   tie_interval_m=round(plan.design.tie_interval_m, 1))
    from .mission.thin import plan_line_quality

    out.update(plan_line_quality(plan).as_dict())
    out.update(plan_holidays(plan, channel.water, swath).as_dict())
    if isinstance(plan.details, Spans):
        if plan.details.clusters:
            out["clusters"] = [span_summary(c) for c in plan.details.clusters]
        if plan.details.segments:
            out["segments"] = [{**span_summary(sp), "inner": sp.inner} for sp in plan.details.segments]
    if isinstance(plan.details, Search):  # optimal: the search's size, its lower bound and the plan's gap to it
        out["search"] = plan.details.search
    sim = simulate_summary(plan, channel, current, vehicle)
    out.update({k: v for k, v in sim.items() if k not in out})
    return out


def span_summary(span) -> dict:
    return {"s0": round(span.s0, 1), "s1": round(span.s1, 1), "k": span.k, "width": round(span.width, 1)}


DESIGN_KEYS = ("max_deviation_m", "spacing_rule", "bank_strips_m2", "bank_strips_share", "shallow_m2", "shallow_share", "min_depth_m")


def check_extension(path: str, option) -> None:
    """`path` has one of the extensions `option` allows (an OUTPUT or FILE option of options.py)."""
    import os

    ext = os.path.splitext(path or "")[1].lower()
    if option.extensions and ext not in option.extensions:
        raise RiverCoverError(f"{option.short or option.cli_flag} {path!r}: unknown format {ext or '(none)'!r}; "
                              f"use one of {', '.join(option.extensions)}")


def duration_text(seconds) -> str:
    if seconds is None or not np.isfinite(seconds):
        return "infeasible (the current beats the vehicle on some legs)"
    minutes = int(round(seconds / 60))
    return f"{minutes // 60} h {minutes % 60:02d} m"


def qa_of(values, river, channel, progress=None):
    """(the survey.qa.QAResult of values.soundings over the reach, the depth raster or None, the stream):
    what `rivercover qa` and QGIS's rivercover:qa both run."""
    from .model.orders import order_of
    from .model.sensors import read_depth_raster
    from .survey.logs import log_options_of
    from .survey.qa import run_qa
    from .survey.soundings import SoundingStream, SwathMode

    raster = read_depth_raster(values.depth_raster, channel) if values.depth_raster else None
    swath = None
    if values.swath_from_track:
        if raster is None or values.swath_angle is None:
            raise RiverCoverError("--swath-from-track computes footprints from the depth raster and the swath angle; "
                                  "give --depth-raster TIF and --swath-angle DEG")
        swath = SwathMode(values.swath_angle, raster, values.beams, values.ping_rate)
    elif values.swath_angle is not None:
        raise RiverCoverError("--swath-angle belongs to --swath-from-track (footprints from the track); give both, "
                              "or leave it out to read the soundings")
    stream = SoundingStream(tuple(values.soundings), river.epsg, csv_epsg=values.csv_epsg,
                            log_options=log_options_of(values), swath=swath)
    qa = run_qa(stream, channel.water, order_of(values.standard), resolution=values.resolution, raster=raster,
                min_depth=values.min_depth, holiday_soundings=values.holiday_soundings, tvu_measured=swath is None,
                progress=progress)
    return qa, raster, stream


def qa_holidays(qa, raster) -> tuple[list, list[dict]]:
    """(holiday polygons in metres, their GeoJSON features in WGS84) of the asked order."""
    from .survey.qa import holiday_features, holiday_polygons

    polys, _ = holiday_polygons(qa.asked)
    return polys, holiday_features(qa, polys, raster)


def write_qa_outputs(qa, raster, values, holidays=None) -> tuple[list[str], list[dict]]:
    """The QA GeoTIFF, and when asked the holidays GeoJSON, the HTML report and the PNG: (paths, holidays);
    `holidays`: qa_holidays(qa, raster) when already made."""
    from .survey.qa import write_holidays, write_qa_geotiff
    from .survey.qa_report import write_qa_png, write_report

    polys, features = holidays or qa_holidays(qa, raster)
    write_qa_geotiff(qa, values.output)
    written = [values.output]
    if values.holidays:
        write_holidays(qa, features, values.holidays)
        written.append(values.holidays)
    if values.report:
        write_report(qa, polys, features, list(values.soundings), values.report)
        written.append(values.report)
    if getattr(values, "png", None):
        write_qa_png(qa, polys, values.png)
        written.append(values.png)
    return written, features


def infill_of(values, channel, progress=None):
    """(the coverage.infill.Infill over values.holidays, current, vehicle, landing points): what `rivercover
    infill` and QGIS's rivercover:infill both run. The tour starts at values.start, else where values.log
    ends, else the launch (the downstream end), and ends at the launch or a values.landing point."""
    from .coverage.infill import plan_infill, read_holidays
    from .coverage.passes import PassGeometry
    from .coverage.planners import snap_launch
    from .coverage.route import Router
    from .coverage.sorties import landing_points
    from .model.sensors import read_depth_raster
    from .survey.resume import resume_start

    raster = read_depth_raster(values.depth_raster, channel) if values.depth_raster else None
    holidays = read_holidays(values.holidays, channel.river.epsg, raster, values.depth)
    launch = snap_launch(channel, channel.downstream)
    landings = landing_points(channel, launch, values.landing)
    if values.start is not None:
        start = resume_start(channel.river.water, channel.river.from_lonlat(np.asarray(values.start, float)), True)
    elif values.log:
        from .survey.logs import read_log, track_xy

        track = read_log(values.log).track
        if not len(track):
            raise RiverCoverError(f"log {values.log!r} has no positions; give --start LON,LAT")
        start = resume_start(channel.river.water, track_xy(track, channel.river.epsg)[-1], False)
    else:
        start = launch
    current, vehicle = current_of(channel, values), vehicle_of(values, speed=values.speed)
    router = Router(PassGeometry(channel, values.clearance, 1.0))
    infill = plan_infill(holidays, channel, router, current, vehicle, landings, start, angle=values.swath_angle,
                         overlap=values.overlap, min_depth=values.min_depth, min_area=values.min_holiday_area,
                         clearance=values.clearance)
    return infill, current, vehicle, landings
