"""Every user-facing option, declared once: name, kind, unit, default, range and help.

The command line (cli/) and the QGIS algorithms (qgis_plugin/parameters.py) are both built from these
tables, so an option exists under the same name (`--snap-tolerance` / `SNAP_TOLERANCE`) with the same
default in both, and a new option cannot reach one face only. The defaults are
here too, and the modules whose models they belong to take them from here. Standard library only: the
QGIS plugin builds its parameters from these tables even when a package the core needs is missing
(it then says what to install instead of failing to load).
"""
from __future__ import annotations

import math
from dataclasses import replace

from .option_type import (BOOL, CHOICE, FILE, FILES, FLOAT, FLOATS, INT, OUTPUT, POINT, POINTS, TEXT,  # noqa: F401
                          Option, by_name, parse_lonlat, with_changes)

# ---------------------------------------------------------------- defaults

SNAP_TOLERANCE = 500.0  # m: a reach end this close to the water is moved onto it
WATER_INDEXES = {"ndwi": "GREEN,NIR", "mndwi": "GREEN,SWIR"}  # watermask --index: the bands --bands names
DEFAULT_THRESHOLD = "otsu"  # watermask --threshold: Otsu's split, or an index value (water above it)
LAUNCH_TOLERANCE = 50.0  # m: a launch this close to the water (a ramp, a bank) is moved onto it
METHODS = ("zcover", "tcover", "lcover", "mcover", "lmcover", "optimal")  # the public order
DEFAULT_METHOD = "mcover"
CURRENT_SPEED = 0.5  # m/s, mean current of the reach
FLOW_DEPTH = 3.0  # m, mean flow depth H
FRICTION = 0.006  # Cf, dimensionless bed friction coefficient
GAMMA = 2.5  # IPS bank-excess coefficient, 1 + (A + F^2) / 2
VEHICLE_SPEED = 1.5  # m/s through the water (the paper's Jetyak on the Congaree)
TURN_RATE = 10.0  # deg/s
MIN_TURN_RADIUS = 15.0  # m: the boat's smallest turn; plans smooth survey lines to it, the simulator caps turns
IHO_MAX_RATIO = 15.0  # IHO S-44 5th ed.: cross (tie) lines at most 15 x the main line spacing apart
USACE_RATIO = 5.0  # USACE EM 1110-2-1003: tie lines about 5 x the main line spacing apart
# ArduPilot Rover SITL with 16 KB of storage (Pixhawk 1 / 2.4.8-class boards): a MISSION_COUNT of 655
# items (home included) is accepted, 656 gets MAV_MISSION_NO_SPACE. Boards with more storage, or
# BRD_SD_MISSION with an SD card, hold more.
DEFAULT_MAX_ITEMS = 655
MIN_MAX_ITEMS = 6  # home, speed, two waypoints, a speed change and RTL
FENCE_STORE_ITEMS = 84  # ArduPilot Rover SITL, 16 KB storage: a MISSION_COUNT of 85 fence items gets NO_SPACE
# ... but the fence store holds 672 bytes, counted per polygon (mission/items.py fence_store_bytes): one
# 84-vertex polygon is refused after its last item ("Fence exceeds storage size"), 83 fit.
FENCE_STORE_BYTES = 672
DEFAULT_FENCE_MARGIN_M = 2.0  # ArduPilot's FENCE_MARGIN default
MIN_POLYGON_VERTICES = 3
LANDING_TOLERANCE = 50.0  # m: a landing point this close to the water is moved onto it
MIN_SEEN = 0.9  # resume: a pass with less of its planned swath seen is surveyed again
FORMATS = {
    ".waypoints": "ArduPilot mission, QGC WPL 110 (Mission Planner, MAVProxy, QGroundControl)",
    ".plan": "QGroundControl plan (JSON), ArduPilot surface boat",
    ".gpx": "GPX 1.1: a route per survey pass and tie line (TIE_001, ...) and the whole plan as a track",
    ".kml": "KML 2.2: styled lines per pass in Survey, Ties and Transit folders",
    ".geojson": "saved RiverCover plan (WGS84, loadable by read_plan) with the mission waypoints",
    ".csv": "waypoint points: seq,lat,lon,pass,kind,direction,tie,line (OUT.csvt and OUT.prj beside it for GDAL/QGIS)",
    ".lnw": "HYPACK planned lines, tie lines named TIE_001, ... (UTM metres; the CRS goes to OUT.lnw.prj beside it)",
}
DEFAULT_CLEARANCE = 5.0  # m, the most a default clearance keeps survey lanes off the banks
SENSORS = ("singlebeam", "multibeam")
ORDERS = ("exclusive", "special", "1a", "1b", "2")  # IHO S-44 6th ed. (2020) orders (model/orders.py, Table 1)
# --standard: the 2020 orders, and the 5th edition's single-beam spacing rules under their old names
STANDARDS = ORDERS + ("iho-1b", "iho-2")
SWATH_OVERLAP = 10.0  # %, of neighbouring multibeam swaths
MIN_DEPTH = 1.0  # m: with a depth raster, shallower water is not planned
OPTIMAL_BEAM = 64  # optimal: states each piece passes on to the next in the search
OPTIMAL_MAX_JUMP = 1.0  # optimal: spacings a pass-through may move across on wide water
OPTIMAL_MAX_STATES = 3000  # optimal: lane splits a piece may take before they are narrowed

# The QGIS dialog shows the options in these sections, in this order, as a hydrographer thinks of a
# survey (the command line's --help groups them by `group` alone): each section is a title and the
# groups it holds, in the order they are shown.
SECTIONS = (
    ("The reach", ("water", "reach")),
    ("The survey: a sensor, or a line spacing", ("sensor", "survey")),
    ("The method", ("method",)),
    ("The vehicle and the current", ("vehicle", "current", "tide")),
    ("The mission and its safety", ("mission", "fence", "sorties")),
    ("The log", ("log",)),
    ("A multispectral scene", ("imagery",)),
    ("Output", ("output",)),
)


def section_of(option: "Option") -> tuple[int, int, str]:
    """(section number, group number within it, section title) of an option; options without a group first."""
    for k, (title, groups) in enumerate(SECTIONS):
        if option.group in groups:
            return k + 1, groups.index(option.group), title
    return 0, 0, ""


# ---------------------------------------------------------------- groups shared by several commands

WATER = (
    Option("water", FILE, "Water: a water-mask GeoTIFF (non-zero = water) or a river polygon file, any CRS",
           positional=True, required=True, metavar="WATER", group="water",
           label='Water (mask raster or river polygons)'),
    Option("water_values", FLOATS, "Raster values that mean water (default: any non-zero value)",
           metavar="V", advanced=True, group="water", label='Raster values that are water'),
    Option("water_min", FLOAT, "Raster values at or above this are water (occurrence or probability rasters, "
           "e.g. 50); nodata never", metavar="V", advanced=True, group="water",
           label='Water from raster value', decimals=3),
    Option("min_area", FLOAT, "Drop water specks and fill land holes smaller than this (default 9 pixels)",
           unit="m²", minimum=0.0, metavar="M2", advanced=True, group="water",
           label='Smallest water speck or land hole', decimals=1),
)

REACH = (
    Option("upstream", POINT, "Upstream end of the reach", required=True, metavar="LON,LAT", group="reach",
           label='Upstream end'),
    Option("downstream", POINT, "Downstream end of the reach", required=True, metavar="LON,LAT", group="reach",
           label='Downstream end'),
    Option("snap_tolerance", FLOAT, "How far an end may be from the water; it is moved onto it", SNAP_TOLERANCE,
           unit="m", minimum=0.0, metavar="M", advanced=True, group="reach",
           label='Farthest an end may be off the water', decimals=1),
    Option("ds", FLOAT, "Station spacing along the centreline (default width / 10)", unit="m", minimum=0.0,
           above=True, metavar="M", advanced=True, group="reach",
           label='Station spacing along the centreline', decimals=2),
)

CURRENT = (
    Option("current_speed", FLOAT, "Mean current speed of the reach", CURRENT_SPEED, unit="m/s",
           minimum=0.0, maximum=20.0, metavar="M/S", group="current", label='Mean current speed', decimals=2),
    Option("depth", FLOAT, f"Mean depth of the reach: the current model's flow depth H (default {FLOW_DEPTH:g}) "
           "and the depth --sensor reads", unit="m", minimum=0.0, above=True, metavar="M", advanced=True,
           group="current", label='Mean depth', decimals=2),
    Option("friction", FLOAT, "Bed friction coefficient Cf, typically 0.002-0.01", FRICTION,
           minimum=0.0, above=True, metavar="CF", advanced=True, group="current",
           label='Bed friction coefficient Cf', decimals=4),
    Option("gamma", FLOAT, "Bend-flow coefficient Gamma = 1 + (A + F^2)/2", GAMMA, metavar="G",
           advanced=True, group="current", label='Bend-flow coefficient Gamma', decimals=2),
    Option("current_raster", FILE, "Current GeoTIFF: bands u, v (m/s east, north) or speed, direction "
           "(degrees the water flows toward, from north)", metavar="TIF", extensions=(".tif", ".tiff"),
           advanced=True, group="current", label='Current raster (u, v or speed, direction)'),
    Option("current_points", FILE, "ADCP/drifter CSV: lon, lat, speed (m/s), direction (degrees toward, "
           "from north)", metavar="CSV", extensions=(".csv",), advanced=True, group="current",
           label='Current measurements (ADCP or drifter CSV)'),
)

TIDE = (
    Option("tide", FILE, "Tidal stream at the reach's downstream end: CSV time (ISO 8601 UTC), speed_m_s (+ flood, "
           "flowing upstream)[, level_m]; the plan is timed from --start-time or the best start in --start-window. "
           "level_m is the water level on the --depth-raster's datum (depth then = raster depth + level): multibeam "
           "lanes are planned at its lowest, water deep enough only at higher levels is toured while the level allows",
           metavar="CSV", extensions=(".csv",), group="tide", label="Tidal stream at the downstream end (CSV)"),
    Option("tide_constituents", TEXT, "Tidal stream as harmonic constituents instead of --tide: EPOCH;NAME:AMP:PHASE;... "
           "(NAME M2, S2, N2, K2, K1, O1, P1, Q1, M4, MS4 or a period in hours; AMP m/s, + flood; PHASE degrees at "
           "EPOCH)", metavar="SPEC", advanced=True, group="tide", label="Tidal stream as harmonic constituents"),
    Option("tide_celerity", FLOAT, "Speed at which the tide travels up the reach (default sqrt(g x --depth), "
           f"{math.sqrt(9.81 * FLOW_DEPTH):.1f} m/s at {FLOW_DEPTH:g} m)", unit="m/s", minimum=0.0, above=True,
           metavar="M/S", group="tide", label="Tide's speed up the reach", decimals=2),
    Option("tide_decay", FLOAT, "Share of the tidal amplitude lost by the upstream end (linear up the reach)", 0.0,
           unit="1", minimum=0.0, maximum=0.99, metavar="F", group="tide", label="Tide lost by the upstream end",
           decimals=3),
    Option("start_time", TEXT, "When the survey starts, ISO 8601 UTC (default: when the tide series has reached "
           "the upstream end, or the current field's first time)", metavar="ISO", group="tide",
           label="Survey start (UTC)"),
    Option("start_window", TEXT, "Choose the best start within FIRST/LAST (ISO 8601 UTC): every 10 min, refined to "
           "30 s; the summary gives the saving over the worst start", metavar="ISO/ISO", group="tide",
           label="Choose the start within (UTC, first/last)"),
)
CURRENT_FIELD = Option(
    "current_field", FILE, "Current over time from a hydrodynamic model, instead of --tide: a NetCDF file of u, v "
    "(m/s east, north; CF time, x/y or lon/lat) or GeoTIFFs of u, v per time step, the time in each name "
    "(current_20270301T0600Z.tif): their folder, a glob or one of them (those beside it named alike); linear in "
    "time, bilinear in space; it must cover the reach and the survey's times", metavar="NC|DIR|GLOB", extensions=(".nc", ".tif"), advanced=True, group="tide",
    label="Current over time from a hydrodynamic model (NetCDF or GeoTIFFs per step)")
TIDE = TIDE + (CURRENT_FIELD,)
TIDE_PLAN = Option("tide_plan", BOOL, "optimal with --tide and --start-window: plan for the tide (the optimal planner "
                   "under the tide averaged over the survey from each hour of the window; the best of those and the "
                   "tide-blind plan at its best start; about 12 x the planning time)", False, advanced=True,
                   group="tide", label="Plan for the tide")

VEHICLE_SPEED_OPTION = Option("vehicle_speed", FLOAT, "Vehicle speed through the water", VEHICLE_SPEED, unit="m/s",
                       minimum=0.0, above=True, maximum=50.0, metavar="M/S", group="vehicle",
                       label='Vehicle speed through the water', decimals=2)
TURNS = (
    Option("turn_rate", FLOAT, "Fastest heading change of the vehicle", TURN_RATE, unit="deg/s",
           minimum=0.0, above=True, maximum=360.0, metavar="DEG/S", advanced=True, group="vehicle",
           label='Fastest turn rate', decimals=1),
    Option("min_turn_radius", FLOAT, "The boat's smallest turn radius: plan smooths survey lines to it, the "
           "simulator caps the turn rate at speed / radius (0: neither)", MIN_TURN_RADIUS, unit="m", minimum=0.0,
           metavar="M", advanced=True, group="vehicle", label='Smallest turn radius', decimals=1),
)

MISSION = (
    Option("speed", FLOAT, "Survey speed (DO_CHANGE_SPEED; the vehicle's speed through the water)", VEHICLE_SPEED,
           unit="m/s", minimum=0.0, above=True, maximum=50.0, metavar="M/S", group='vehicle',
           label='Survey speed', decimals=2),
    Option("transit_speed", FLOAT, "Speed on transit legs (default: the survey speed)", unit="m/s", minimum=0.0,
           above=True, maximum=50.0, metavar="M/S", advanced=True, group='vehicle', label='Transit speed', decimals=2),
    Option("max_items", INT, "Vehicle mission item limit, home included; longer missions are split into OUT_01, "
           "OUT_02, ... (a 16 KB board such as a Pixhawk 1 takes 655 and refuses 656; more storage or "
           "BRD_SD_MISSION holds more)", DEFAULT_MAX_ITEMS, minimum=MIN_MAX_ITEMS, metavar="N", advanced=True,
           group="mission", label='Mission items the vehicle holds'),
    Option("max_deviation", FLOAT, "Waypoints are thinned to this cross-track deviation (at most a tenth of the "
           "narrowest swath: the spacing, or the lane spacing at --min-depth)", 1.0, unit="m", minimum=0.0, above=True,
           metavar="M", advanced=True, group="mission", label='Waypoint deviation from the lines', decimals=2),
    Option("rtl", BOOL, "End the mission with RETURN_TO_LAUNCH", False, advanced=True, group="mission",
           label='Return to launch at the end'),
)

SENSOR = (
    Option("sensor", CHOICE, "Set the spacing from the sensor instead of --spacing: singlebeam (with --standard) or "
           "multibeam (with --swath-angle), and --depth or --depth-raster", choices=SENSORS, group="sensor",
           label='Sensor',
           choice_labels=('Single beam echo sounder', 'Multibeam echo sounder')),
    Option("standard", CHOICE, "IHO S-44 (2020) order: exclusive (multibeam, 200% coverage: lanes half a swath "
           "spacing apart), special and 1a (multibeam, 100%), 1b and 2 (single beam at max(3 x mean depth, 25 m) and "
           "max(4 x mean depth, 200 m), or multibeam); iho-1b, iho-2: the 5th edition's single-beam spacings",
           choices=STANDARDS, group="sensor", label='IHO S-44 order',
           choice_labels=('Exclusive Order (2020, multibeam, 200%)', 'Special Order (2020, multibeam, 100%)',
                          'Order 1a (2020, multibeam, 100%)', 'Order 1b (2020, 5%)', 'Order 2 (2020, 5%)',
                          'Order 1b (5th edition, single beam)', 'Order 2 (5th edition, single beam)')),
    Option("swath_angle", FLOAT, "Multibeam: total swath angle, e.g. 120", unit="deg", minimum=0.0, above=True,
           maximum=180.0, metavar="DEG", group="sensor",
           must="the total swath angle in degrees, between 0 and 180 (exclusive), e.g. 120",
           label='Multibeam: total swath angle', decimals=1),
    Option("overlap", FLOAT, "Multibeam: overlap of neighbouring swaths", SWATH_OVERLAP, unit="%",
           minimum=0.0, maximum=100.0, metavar="PCT", group="sensor",
           must="a percentage from 0 up to (not including) 100", label='Multibeam: swath overlap', decimals=1),
    Option("depth_raster", FILE, "Depth GeoTIFF (band 1 in metres, nodata off the water, any CRS; e.g. from "
           "rivercover depth): multibeam lanes placed by the local depth, single beam its mean depth",
           metavar="TIF", extensions=(".tif", ".tiff"), group="sensor", label='Depth raster'),
    Option("min_depth", FLOAT, "With --depth-raster: water shallower than this is not planned (reported, and "
           "written as a polygon layer)", MIN_DEPTH, unit="m", minimum=0.0, above=True,
           metavar="M", group="sensor", label='Minimum depth planned', decimals=2),
)

FENCE = (
    Option("fence_vertices", INT, "Fence items per mission: the inclusion polygon's vertices and the island "
           f"exclusions' together ({FENCE_STORE_ITEMS}: what a 16 KB board takes)",
           FENCE_STORE_ITEMS, minimum=MIN_POLYGON_VERTICES, metavar="N", advanced=True, group="fence",
           label='Fence vertices per mission'),
    Option("fence_bytes", INT, f"Bytes of the vehicle's fence store ({FENCE_STORE_BYTES} on a 16 KB board: 4, then 2 "
           "a polygon and 8 a vertex, 13 a circle, 1 at the end); each mission's fence is planned a vertex below it",
           FENCE_STORE_BYTES, minimum=39, metavar="N", advanced=True, group="fence",
           label='Fence store of the vehicle'),
    Option("fence_margin", FLOAT, "Every leg of the mission stays this far inside its fence (ArduPilot's "
           "FENCE_MARGIN)", DEFAULT_FENCE_MARGIN_M, unit="m", minimum=0.0, metavar="M", advanced=True, group="fence",
           label='Fence margin', decimals=2),
    Option("no_fence", BOOL, "Write no geofence and no rally points with the mission", False, advanced=True,
           group="fence", label='No geofence or rally points'),
)

# ---------------------------------------------------------------- commands

GEOJSON_OUT = Option("output", OUTPUT, "GeoJSON file to write", required=True, short="-o",
                     extensions=(".geojson", ".json"), metavar="OUT.geojson", group="output", label='GeoJSON file')
PNG_OUT = Option("png", OUTPUT, "Also draw it to this PNG", extensions=(".png",), metavar="PNG", group="output",
                 label='Picture (PNG)')
PLAN = (
    WATER + REACH + (
        Option("start", POINT, "Launch point (default: the downstream end); moved onto the water when within "
               f"{LAUNCH_TOLERANCE:g} m of it", metavar="LON,LAT", group='reach', label='Launch point'),
        Option("spacing", FLOAT, "Line spacing, the sensor footprint (or let --sensor set it)", unit="m",
               minimum=0.0, above=True, metavar="M", group="survey",
               must="a positive line spacing in metres (the sensor footprint)",
               label='Line spacing', decimals=2),
        Option("method", CHOICE, "Coverage method", DEFAULT_METHOD, choices=tuple(METHODS), group='method',
               label='Coverage method', choice_labels=(
                   'Z-cover (one zig-zag, not complete)', 'T-cover (lines across the river)',
                   'L-cover (lines along the river)', 'M-cover (meander-based)',
                   'LM-cover (M-cover per width cluster)', 'Optimal (current-aware)')),
        Option("clearance", FLOAT, f"Survey passes keep this far off the banks (default {DEFAULT_CLEARANCE:g} m, at "
               "most half the narrowest swath less twice the waypoint deviation)", unit="m", minimum=0.0,
               metavar="M", group="survey", label='Clearance off the banks', decimals=2),
        Option("angle", FLOAT, "Z-cover: zig-zag angle to the flow (default 30)", unit="deg", minimum=0.0,
               above=True, maximum=89.0, metavar="DEG", advanced=True, group='method',
               label='Z-cover: zig-zag angle to the flow', decimals=1),
        Option("crossing_length", FLOAT, "M-cover: along-channel span of a crossing (default half a width)",
               unit="m", minimum=0.0, above=True, metavar="M", advanced=True, group='method',
               label='M-cover: length of a crossing', decimals=1),
        Option("min_cluster_length", FLOAT, "L-cover: shortest width cluster (default 5 widths)", unit="m",
               minimum=0.0, above=True, metavar="M", advanced=True, group='method',
               label='L-cover: shortest width cluster', decimals=1),
        Option("passes", INT, "lcover, mcover, lmcover, optimal: exactly K passes in every cluster or segment "
               "(M-cover keeps it even: an odd K runs K + 1)", minimum=1, metavar="K", group='method',
               qgis_name="FIXED_PASSES", aliases=("--fixed-passes",),  # PASSES is the plan algorithm's layer of legs
               label='Fixed number of passes'),
        Option("beam", INT, "optimal: states each channel piece passes on to the next in the search (the cheapest "
               "so far; more is slower, closer to the exact optimum; the plan reports its bound gap)", OPTIMAL_BEAM,
               minimum=1, metavar="N", advanced=True, group='method', label='Optimal: search beam width'),
        Option("max_jump", FLOAT, "optimal: on wide water (more than 8 lanes) a pass-through between pieces moves "
               "at most this many line spacings across (longer diagonals leave end-zone corners unsurveyed)",
               OPTIMAL_MAX_JUMP, minimum=0.0, above=True, metavar="SPACINGS", advanced=True, group='method',
               label='Optimal: widest jump across (line spacings)', decimals=2),
        Option("lane_deadheads", BOOL, "optimal: upstream deadheads on the survey lanes' lines, not on the slack "
               "lines near the banks (halfway from the outermost lane to the bank, at least 1.5 clearances off it, "
               "where the current is weakest): for shallow or obstructed banks", False, advanced=True, group='method',
               label='Optimal: upstream runs on the survey lines'),
        Option("max_states", INT, "optimal: lane splits (states) a piece may take; above it the splits of wide "
               "pieces are narrowed to blocks, bank blocks and alternations", OPTIMAL_MAX_STATES, minimum=1,
               metavar="N", advanced=True, group='method', label='Optimal: lane splits per piece'),
        Option("tie_spacing", FLOAT, "Tie (cross) lines at most this far apart along the centreline", unit="m",
               minimum=0.0, above=True, metavar="M", group="survey",
               label='Tie lines at most this far apart', decimals=1),
        Option("tie_ratio", FLOAT, f"Tie lines at most R x the line spacing apart (IHO S-44 5th ed.: at most "
               f"{IHO_MAX_RATIO:g}; USACE EM 1110-2-1003: {USACE_RATIO:g})", minimum=0.0, above=True, metavar="R",
               group="survey", label='Tie lines at most this many line spacings apart', decimals=2),
    ) + SENSOR + MISSION + FENCE + CURRENT + TURNS + (
        Option("output", OUTPUT, "Output file; its extension picks the format", required=True, short="-o",
               qgis_name="MISSION", extensions=tuple(FORMATS), metavar="OUT", group="output", label='Mission file'),
    )
)
SORTIES = (
    Option("endurance", FLOAT, "Battery or fuel time: the tour is cut into sorties of at most this long in the "
           "simulator, each from a landing point and back to one (OUT_s01.EXT, OUT_s02.EXT, ...)", unit="min",
           minimum=0.0, above=True, metavar="MIN", group="sorties",
           label='Endurance (battery or fuel time)', decimals=1),
)
LANDINGS = Option("landing", POINTS, "Landing point where sorties may start and end (repeatable, or 'lon,lat; "
                  f"lon,lat'; the launch point always is one); moved onto the water when within "
                  f"{LANDING_TOLERANCE:g} m of it", metavar="LON,LAT", group="sorties",
                  label='Landing points for sorties')
PLAN = PLAN[:-1] + SORTIES + (LANDINGS,) + PLAN[-1:]
PLAN = PLAN[:-1] + TIDE + (TIDE_PLAN,) + PLAN[-1:]
# command-line only: how the terminal run looks, not what is planned
PLAN_CLI_ONLY = (replace(PNG_OUT, help="Also draw the plan to this PNG"),)

SIMULATE = (
    Option("plan", FILE, "Saved plan (.geojson written by rivercover plan) or the mission file that flew "
           "(.waypoints, .plan)", positional=True, required=True, metavar="PLAN",
           extensions=(".geojson", ".json", ".waypoints", ".plan"), label='Saved plan or mission file'),
    Option("spacing", FLOAT, "Line spacing of a mission file given as the plan (a saved plan carries its own)",
           unit="m", minimum=0.0, above=True, metavar="M", must="a positive line spacing in metres",
           label='Line spacing of a mission file', decimals=2),
) + with_changes(WATER, water={"positional": False, "flag": "--water"}) + REACH + CURRENT + (VEHICLE_SPEED_OPTION,) + TURNS + (
    Option("step", FLOAT, "Longest integration sub-segment", 10.0, unit="m", minimum=0.0, above=True,
           metavar="M", advanced=True, label='Longest integration step', decimals=2),
    Option("legs", BOOL, "Also give every leg's time (QGIS: the LEGS layer)", False, cli_only=True,
           label="Every leg's time"),
)
SIMULATE = SIMULATE + TIDE

RESUME = (
    replace(SIMULATE[0], help="The interrupted run's plan: the saved plan (.geojson), or the mission that flew (.plan, "
                              ".waypoints) as rivercover plan wrote it; it carries the water, the ends, the landing "
                              "points and the mission's options, so those need not be given again"),
) + with_changes(WATER, water={"positional": False, "flag": "--water", "required": False}) + with_changes(
    REACH, upstream={"required": False}, downstream={"required": False}) + (
    Option("min_seen", FLOAT, "A pass with less of its planned swath seen is surveyed again", MIN_SEEN, unit="1",
           minimum=0.0, above=True, maximum=1.0, metavar="F", must="a share of a pass's swath in (0, 1]",
           label='Share of a pass that counts as surveyed', decimals=3),
    Option("start", POINT, "Where the rest begins (default: where the log ends)", metavar="LON,LAT",
           label='Where the rest begins'),
    replace(LANDINGS, help="Landing point where the rest may end (repeatable; the plan's launch point always is one)",
            label="Landing points where the rest may end"),
) + tuple(o for o in MISSION if o.name != "max_deviation") + FENCE + CURRENT + TURNS + (
    Option("output", OUTPUT, "The rest mission; its extension picks the format", required=True, short="-o",
           qgis_name="MISSION", extensions=tuple(FORMATS), metavar="OUT", group="output",
           label='Mission file of the rest'),
    replace(PNG_OUT, help="Also draw the rest and the flown track to this PNG (QGIS: the REST layer)", cli_only=True),
)

EXPORT = (
    Option("plan", FILE, "Saved plan (.geojson written by rivercover plan)", positional=True, required=True,
           metavar="PLAN", extensions=(".geojson", ".json"), qgis_name="INPUT", label='Saved plan'),
) + with_changes(MISSION, max_deviation={"minimum": 0.0, "above": False, "default": None,
                                         "help": "Waypoint thinning: largest cross-track deviation (0 keeps every "
                                                 "vertex; default: the plan's own, saved with it, as plan -o thins)"}
                 ) + FENCE + (
    Option("water", FILE, "The river (mask GeoTIFF or polygon file) for the geofence of .waypoints and .plan "
           "missions; without it no fence is written", flag="--water", metavar="WATER",
           label='Water, for the geofence'),
    Option("output", OUTPUT, "Output file; its extension picks the format", required=True, short="-o",
           qgis_name="OUTPUT", extensions=tuple(FORMATS), metavar="OUT", group="output", label='Output file'),
)
CHANNEL = WATER + REACH + (GEOJSON_OUT, PNG_OUT)
# watermask: optional ends read a large raster by window only; a scene gives water through a water index
IMAGERY = (
    Option("index", CHOICE, "WATER is a multispectral scene: trace the water with this index (ndwi: --bands "
           "GREEN,NIR; mndwi: --bands GREEN,SWIR)", choices=tuple(WATER_INDEXES), group="imagery",
           label='Water index of a multispectral scene', choice_labels=('NDWI (green, NIR)', 'MNDWI (green, SWIR)')),
    Option("bands", TEXT, "Band numbers (1-based) of the index's two bands, in order, e.g. 3,8", metavar="B1,B2",
           group="imagery", label='Band numbers of the index'),
    Option("threshold", TEXT, "Index value above which a pixel is water, or otsu", DEFAULT_THRESHOLD,
           metavar="V|otsu", group="imagery", label='Water above this index value (or otsu)'),
)
WATERMASK = WATER + with_changes(
    REACH[:3], upstream={"required": False, "help": "Upstream end: with the downstream one, only the water round "
                                                    "the reach is read (for large rasters)"},
    downstream={"required": False, "help": "Downstream end of the reach"}) + IMAGERY + (
    replace(GEOJSON_OUT, help="GeoJSON to write (with --index also a water-mask GeoTIFF)",
            extensions=(".geojson", ".json", ".tif", ".tiff")),)


# ---------------------------------------------------------------- after the survey: logs, report, depth map

POSITION_SOURCES = ("auto", "GLOBAL_POSITION_INT", "GPS_RAW_INT", "GPS", "POS")
DEPTH_SOURCES = ("auto", "DISTANCE_SENSOR", "RANGEFINDER", "RFND")
DOWNWARD = 25  # MAV_SENSOR_ROTATION_PITCH_270: a rangefinder looking down (RNGFND1_ORIENT = 25)
MAX_GAP_S = 2.0  # s: a range is positioned only between fixes at most this far apart
LOG_EXTENSIONS = (".tlog", ".bin", ".log")
SOUNDING_TABLE_EXTENSIONS = (".csv", ".tsv", ".txt", ".xyz")
HEADING_TOLERANCE = 45.0  # deg: report counts a track point on a pass heading within this of it
DEPTH_RESOLUTION = 2.0  # m, depth-map cell
HOLDOUT = 0.1  # share of the soundings held out to measure the depth map's error
FIT_SOUNDINGS = 800  # soundings the depth kernel is fitted on (survey/bathymetry.py's n_fit)

LOG_FILE = Option("log", FILE, "ArduPilot telemetry log (.tlog) or DataFlash log (.bin)", positional=True,
                  required=True, metavar="LOG", extensions=LOG_EXTENSIONS, label='Telemetry or DataFlash log')
LOG_TRACK = (
    LOG_FILE,
    Option("position_source", CHOICE, "Position messages (auto: GLOBAL_POSITION_INT, else GPS_RAW_INT; GPS, else "
           "POS in .bin)", "auto", choices=POSITION_SOURCES, metavar="MSG", advanced=True, group="log",
           label='Position messages'),
    Option("sysid", INT, "The vehicle's MAVLink system id in a .tlog (default: the one sending most positions)",
           minimum=1, maximum=255, metavar="N", advanced=True, group="log", label='Vehicle system id'),
    Option("max_gap", FLOAT, "A range is positioned only between fixes at most this far apart in time", MAX_GAP_S,
           unit="s", minimum=0.0, above=True, metavar="S", advanced=True, group="log",
           label='Longest gap between fixes', decimals=2),
)
LOG_RANGES = (
    Option("depth_source", CHOICE, "Range messages (auto: DISTANCE_SENSOR, else RANGEFINDER; RFND in .bin)", "auto",
           choices=DEPTH_SOURCES, metavar="MSG", advanced=True, group="log", label='Range messages'),
    Option("draft", FLOAT, "Added to every range: the transducer's depth below the surface, or any offset", 0.0,
           unit="m", metavar="M", group="log", label='Transducer draft (added to ranges)', decimals=3),
    Option("min_range", FLOAT, "Ranges at or below this are dropouts (default: the sensor's own minimum, else 0)",
           unit="m", minimum=0.0, metavar="M", advanced=True, group="log", label='Shortest valid range', decimals=3),
    Option("max_range", FLOAT, "Ranges at or above this are dropouts (default: the sensor's own maximum)", unit="m",
           minimum=0.0, metavar="M", advanced=True, group="log", label='Longest valid range', decimals=3),
    Option("orientation", INT, f"Rangefinder orientation to keep (MAV_SENSOR_ORIENTATION, {DOWNWARD} = looking "
           "down; any or -1: every one)", DOWNWARD, minimum=-1, maximum=100, metavar="N|any", advanced=True,
           group="log", none_words=("any", "all"), label='Rangefinder orientation'),
    Option("sensor_id", INT, "Keep only this rangefinder id / instance", minimum=0, metavar="N", advanced=True,
           group="log", label='Rangefinder id'),
)
LOG_READING = LOG_TRACK + LOG_RANGES
FLOWN_PLAN = (
    Option("plan", FILE, "The saved plan (.geojson written by rivercover plan), or the mission that flew "
           "(.waypoints, .plan)", required=True, flag="--plan", metavar="PLAN",
           extensions=(".geojson", ".json", ".waypoints", ".plan"), label='Saved plan or mission that flew'),
    SIMULATE[1],  # --spacing of a mission file
)
OPTIONAL_WATER = with_changes(WATER, water={"positional": False, "flag": "--water", "required": False,
                                            "help": "Water mask or polygon file: coverage is clipped to it and "
                                                    "also given for it"})

IMPORTLOG = LOG_READING + (
    replace(GEOJSON_OUT, help="GeoJSON (WGS84) with the track and one point a sounding (QGIS: the TRACK and "
            "SOUNDINGS layers)", metavar="OUT.geojson", cli_only=True),
    Option("csv", OUTPUT, "Also write the soundings as lon, lat, depth, time", extensions=(".csv",),
           metavar="SOUNDINGS.csv", cli_only=True, label='Soundings CSV'),
    Option("no_soundings", BOOL, "Leave the sounding points out of the GeoJSON", False, cli_only=True,
           label='Leave the soundings out'),
)
REPORT = FLOWN_PLAN + with_changes(LOG_READING, draft={"advanced": True}) + OPTIONAL_WATER + (
    Option("max_offset", FLOAT, "Farthest a point may be from a pass to count as on it (default: the plan's "
           "spacing)", unit="m", minimum=0.0, above=True, metavar="M",
           label='Farthest a track point may be off a pass', decimals=2),
    Option("heading_tolerance", FLOAT, "Largest angle between the track and a pass for a point to count as on it",
           HEADING_TOLERANCE, unit="deg", minimum=0.0, above=True, maximum=180.0, metavar="DEG",
           label='Largest heading difference on a pass', decimals=1),
    replace(GEOJSON_OUT, help="Report GeoJSON (WGS84) to write (QGIS: the PASSES, SWATH and GAPS layers)",
            metavar="REPORT.geojson", cli_only=True),
    replace(PNG_OUT, help="Also draw the report to this PNG", metavar="REPORT.png", cli_only=True),
)
DEPTH = (
    replace(LOG_FILE, help=LOG_FILE.help + " or sounding CSV (lon, lat, depth[, time])", metavar="LOG_OR_CSV",
            label="Log or soundings CSV",
            extensions=LOG_EXTENSIONS + SOUNDING_TABLE_EXTENSIONS),
) + LOG_READING[1:] + (
    Option("csv_epsg", INT, "CRS of a CSV's x/y (easting/northing) columns when they are not lon/lat degrees",
           minimum=1024, metavar="EPSG", advanced=True, group="log", label="EPSG code of a CSV's x, y"),
) + with_changes(WATER, water={"positional": False, "flag": "--water"}) + with_changes(
    REACH, upstream={"required": False, "help": "Upstream end of the reach: the kernel follows the channel (else "
                                                "the soundings' principal axis)"},
    downstream={"required": False, "help": "Downstream end of the reach"}) + (
    Option("resolution", FLOAT, "Grid cell size", DEPTH_RESOLUTION, unit="m", minimum=0.0, above=True, metavar="M",
           label='Depth grid cell size', decimals=2),
    Option("holdout", FLOAT, "Share of soundings held out to measure the error", HOLDOUT, unit="1", minimum=0.0,
           maximum=0.5, metavar="F", label='Share of soundings held out', decimals=3),
    Option("seed", INT, "Seed of the hold-out draw and the fitting subsample", 0, minimum=0, metavar="N",
           advanced=True, label='Random seed'),
    Option("fit_soundings", INT, "Soundings the kernel is fitted on (a subsample; fewer is faster)", FIT_SOUNDINGS,
           minimum=50, metavar="N", advanced=True, label='Soundings the model is fitted on'),
    Option("output", OUTPUT, "Depth GeoTIFF to write (2 bands, float32: mean and standard deviation)",
           required=True, short="-o", extensions=(".tif", ".tiff"), metavar="DEPTH.tif", group="output",
           label='Depth raster'),
    replace(PNG_OUT, help="Also draw the mean depth and its standard deviation to this PNG", metavar="DEPTH.png",
            cli_only=True),
)

# ---------------------------------------------------------------- upload

DEFAULT_CONNECTION = "udpin:0.0.0.0:14550"  # where a ground station listens for a vehicle's (or SITL's) telemetry
CONNECTIONS = ("udpout:HOST:PORT | udpin:HOST:PORT | tcp:HOST:PORT | serial:DEVICE:BAUD (e.g. tcp:127.0.0.1:5760 "
               "for SITL, serial:/dev/ttyACM0:115200)")
UPLOAD = (
    Option("mission", FILE, "Mission file (.waypoints or .plan)", positional=True, required=True, metavar="MISSION",
           extensions=(".waypoints", ".plan", ".txt"), label='Mission file'),
    Option("connection", TEXT, f"MAVLink connection: {CONNECTIONS}", DEFAULT_CONNECTION, metavar="LINK",
           label='MAVLink connection'),
    Option("timeout", FLOAT, "Seconds to wait for the vehicle's heartbeat", 10.0, unit="s", minimum=0.0, above=True,
           metavar="S", label='Heartbeat timeout', decimals=1),
    Option("item_timeout", FLOAT, "Seconds to wait for each reply before resending", 1.5, unit="s", minimum=0.0,
           above=True, metavar="S", advanced=True, label='Reply timeout', decimals=2),
    Option("retries", INT, "Resends after silence before giving up", 5, minimum=0, metavar="N", advanced=True,
           label='Resends before giving up'),
    Option("clear", BOOL, "Send MISSION_CLEAR_ALL before uploading", False, label="Clear the vehicle's mission first"),
    Option("no_verify", BOOL, "Do not read the mission back and compare it", False,
           label='Do not read the mission back'),
    Option("part", INT, "When the vehicle holds fewer items than the mission, the parts that fit are written beside "
           "it as MISSION_01, MISSION_02, ... and part N is uploaded", 1, minimum=1, metavar="N", advanced=True,
           label='Mission part to upload'),
    Option("no_fence", BOOL, "Upload the mission only, not its geofence and rally points (those of a .plan, or the "
           ".fence and .rally files beside a .waypoints)", False, advanced=True,
           label='Mission only (no geofence or rally points)'),
    Option("signing_key", FILE, "Sign every message (MAVLink 2 signing) with the vehicle's key: a file of the "
           "32-byte secret or its 64 hex digits", metavar="FILE", advanced=True, label='MAVLink signing key'),
)


# ---------------------------------------------------------------- S-44 QA of what was logged, and infill

SOUNDING_EXTENSIONS = LOG_EXTENSIONS + SOUNDING_TABLE_EXTENSIONS + (".las", ".laz")
QA_STANDARD = "special"
HOLIDAY_SOUNDINGS = 1  # qa: a node with fewer soundings is a gap (1: empty)
SWATH_BEAMS = 64  # qa --swath-from-track: beams a ping
PING_RATE = 5.0  # Hz, pings a second
INFILL_CLEARANCE = 3.0  # m: infill lines keep this far off the banks (more than the fence margin)
MIN_HOLIDAY_AREA = 1.0  # m^2: smaller holidays are listed, not planned

QA = (
    Option("soundings", FILES, "Soundings: sounding tables (.csv/.tsv/.txt/.xyz: lon, lat, depth or x, y, depth), "
           "LAS/LAZ point clouds, or ArduPilot logs (.tlog, .bin); one or more", positional=True, required=True,
           metavar="SOUNDINGS", extensions=SOUNDING_EXTENSIONS, label='Sounding files (tables, LAS/LAZ, logs)'),
    replace(by_name(DEPTH)["csv_epsg"], help="CRS of a table's x/y columns (or of a LAS file whose header has none) "
            "when they are not lon/lat degrees"),
) + LOG_READING[1:] + with_changes(WATER, water={"positional": False, "flag": "--water"}) + REACH + (
    Option("standard", CHOICE, "IHO S-44 (2020) order the survey is checked against (every order is also judged on "
           "its own node size where the grid allows)", QA_STANDARD, choices=ORDERS, group="qa", label='IHO S-44 (2020) order'),
    Option("resolution", FLOAT, "Grid node size (default: half the order's feature size; 1b, 2: NOAA's bands, 1 m "
           "to 20 m depth)", unit="m", minimum=0.0, above=True, metavar="M", group="qa", label='Grid node size', decimals=2),
    Option("depth_raster", FILE, "Depth GeoTIFF: the survey area is its cells at least --min-depth deep (as plan "
           "has it); the depths of --swath-from-track", metavar="TIF", extensions=(".tif", ".tiff"), group="qa", label='Depth raster'),
    Option("min_depth", FLOAT, "Water shallower than this is not part of the survey area", MIN_DEPTH, unit="m",
           minimum=0.0, metavar="M", group="qa", label='Shallowest water surveyed', decimals=2),
    Option("holiday_soundings", INT, "A node with fewer soundings than this is a gap (1: only empty nodes)",
           HOLIDAY_SOUNDINGS, minimum=1, metavar="N", advanced=True, group="qa", label='Soundings a node needs not to be a gap'),
    Option("swath_from_track", BOOL, "The sonar's data stays in its own software: compute each ping's footprint "
           "from the logs' track, --depth-raster and --swath-angle", False, group="swath", label='Footprints from the track (swath mode)'),
    replace(by_name(SENSOR)["swath_angle"], group="swath", help="Swath mode: total swath angle, e.g. 120"),
    Option("beams", INT, "Swath mode: beams a ping", SWATH_BEAMS, minimum=2, metavar="N", advanced=True, group="swath", label='Swath mode: beams a ping'),
    Option("ping_rate", FLOAT, "Swath mode: pings a second", PING_RATE, unit="Hz", minimum=0.0, above=True,
           metavar="HZ", advanced=True, group="swath", label='Swath mode: pings a second', decimals=1),
    Option("output", OUTPUT, "QA GeoTIFF to write (4 bands, float32: count, depth, sd, TVU ratio)", required=True,
           short="-o", extensions=(".tif", ".tiff"), metavar="QA.tif", group="output", label='QA grid (GeoTIFF)'),
    Option("holidays", OUTPUT, "Holiday polygons (GeoJSON, WGS84) to write (QGIS: also the HOLIDAYS layer)",
           extensions=(".geojson", ".json"), metavar="HOLIDAYS.geojson", group="output", qgis_name="HOLIDAYS_FILE", label='Holiday polygons file'),
    Option("report", OUTPUT, "QA report to write (HTML: map, table per order, verdict)", extensions=(".html", ".htm"),
           metavar="REPORT.html", group="output", label='QA report (HTML)'),
    replace(PNG_OUT, help="Also draw the QA map to this PNG", metavar="QA.png", cli_only=True),
)

INFILL = (
    Option("holidays", FILE, "Holiday polygons (.geojson written by rivercover qa)", positional=True, required=True,
           metavar="HOLIDAYS", extensions=(".geojson", ".json"), qgis_name="HOLIDAYS", label='Holidays (from QA)'),
) + with_changes(WATER, water={"positional": False, "flag": "--water"}) + REACH + (
    Option("start", POINT, "Where the infill begins (default: the --log's last position, else the launch: the "
           "downstream end)", metavar="LON,LAT", group="survey", label='Where the infill begins'),
    Option("log", FILE, "The survey's log (.tlog, .bin): the infill begins where it ends", flag="--log",
           metavar="LOG", extensions=(".tlog", ".bin"), group="survey", label="The survey's log"),
    replace(LANDINGS, help="Landing point where the infill may end (repeatable; the launch always is one)"),
    Option("sensor", CHOICE, "The sensor that fills the holidays", "multibeam", choices=("multibeam",), group="sensor", label='Sensor'),
    replace(by_name(SENSOR)["swath_angle"], required=True),
    by_name(SENSOR)["overlap"],
    Option("depth_raster", FILE, "Depth GeoTIFF: the swath over each holiday from its depth (else the holidays' "
           "depth_m, else --depth, the reach's mean depth)", metavar="TIF", extensions=(".tif", ".tiff"), group="sensor", label='Depth raster'),
    Option("min_depth", FLOAT, "Holidays shallower than this are listed, not planned (a swath too narrow to be "
           "worth it)", MIN_DEPTH, unit="m", minimum=0.0, above=True, metavar="M", group="sensor", label='Shallowest holiday planned', decimals=2),
    Option("min_holiday_area", FLOAT, "Holidays smaller than this are listed, not planned", MIN_HOLIDAY_AREA,
           unit="m²", minimum=0.0, metavar="M2", group="survey", label='Smallest holiday planned', decimals=1),
    Option("clearance", FLOAT, "Infill lines keep this far off the banks (more than the fence margin)",
           INFILL_CLEARANCE, unit="m", minimum=0.0, metavar="M", group="survey", label='Clearance off the banks', decimals=1),
) + tuple(o for o in MISSION if o.name != "max_deviation") + FENCE + CURRENT + TURNS + (
    Option("output", OUTPUT, "The infill mission; its extension picks the format", required=True, short="-o",
           qgis_name="MISSION", extensions=tuple(FORMATS), metavar="OUT", group="output", label='Infill mission'),
    replace(PNG_OUT, help="Also draw the infill over the holidays to this PNG", cli_only=True),
)
