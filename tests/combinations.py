"""The test space of `rivercover plan`: the options a user combines in one run, generated from the option table
(rivercover_core/options.py), on real reaches and a synthetic river with islands.

Every factor's values come from the table: the methods and the output formats its choices, the sensors and
standards its choices, --min-depth its default and two more, --max-items its default and a small board's,
the fence on and off (--no-fence), ties by --tie-spacing and by --tie-ratio, --passes, sorties by
--endurance with and without a --landing. `pairwise(...)` covers every pair of values (a greedy covering
array, deterministic), `sample(...)` draws from the whole product.

A run passes when it exits 0 and its files hold what users check (check_run), or exits 2 with one line
that names the cause and nothing written. Never a traceback, never exit 1.
"""
from __future__ import annotations

import contextlib
import io
import itertools
import json
import os
import random
import time
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import shapely

from rivercover_core import options as opt

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SAMPLES = os.path.join(ROOT, "resources", "samples")
MIN_LINE_M = 10.0  # plans promise no survey line shorter


@dataclass(frozen=True)
class Reach:
    """A river to plan on: its water, ends, launch, a spacing that suits it, and what its runs use."""

    name: str
    water: str
    upstream: tuple
    downstream: tuple
    start: tuple
    spacing: float
    depth_raster: str | None = None
    endurance_min: float = 120.0  # a few sorties of its tours
    landing: tuple | None = None  # a landing point on its water, halfway along


def plan_option(name: str) -> opt.Option:
    return opt.by_name(opt.PLAN)[name]


def factors() -> dict[str, list]:
    """The factors of the test space and their values, from the option table."""
    min_depth = plan_option("min_depth").default
    return {
        "reach": ["congaree", "tarauaca", "jurua30", "synth_islands"],
        "method": list(plan_option("method").choices),
        "spacing": ["given", *(f"{s}" for s in plan_option("sensor").choices), "multibeam_raster",
                    f"multibeam_raster_min{min_depth * 1.5:g}", f"multibeam_raster_min{min_depth * 3:g}"],
        "ties": [None, "tie_spacing", "tie_ratio"],
        "passes": [None, 4],
        "sorties": [None, "endurance", "endurance_landing"],
        "max_items": [plan_option("max_items").default, 150],
        "fence": [True, False],
        "output": list(plan_option("output").extensions),
    }


PASSES_METHODS = ("lcover", "mcover", "lmcover", "optimal")  # what --passes applies to (planners/__init__.py)


def allowed(combo: dict) -> bool:
    """Whether a (partial) combination is one that can work: a depth raster needs a reach that has one, and
    --passes a method that counts passes (the others are refused in one line: test_combinations tests that)."""
    reach = combo.get("reach")
    spacing = combo.get("spacing") or ""
    if reach is not None and spacing.startswith("multibeam_raster") and reach in ("tarauaca", "jurua30"):
        return False
    if combo.get("passes") is not None and combo.get("method") is not None and combo["method"] not in PASSES_METHODS:
        return False
    return True


def pairwise(space: dict[str, list], ok=allowed, seed: int = 0, candidates: int = 24) -> list[dict]:
    """Combinations covering every allowed pair of values of two factors (greedy, as AETG does)."""
    rng = random.Random(seed)
    names = list(space)
    uncovered = {(a, va, b, vb) for a, b in itertools.combinations(names, 2) for va in space[a] for vb in space[b]
                 if ok({a: va, b: vb})}
    tests = []
    while uncovered:
        best, best_gain = None, -1
        first = min(uncovered, key=lambda p: (names.index(p[0]), names.index(p[2]), repr(p)))
        for _ in range(candidates):
            combo = {first[0]: first[1], first[2]: first[3]}
            for name in rng.sample([n for n in names if n not in combo], len(names) - 2):
                scored = []
                for value in space[name]:
                    trial = {**combo, name: value}
                    if not ok(trial):
                        continue
                    gain = sum((a, trial[a], name, value) in uncovered or (name, value, a, trial[a]) in uncovered
                               for a in combo)
                    scored.append((gain, rng.random(), value))
                combo[name] = max(scored)[2]
            gain = len(_pairs_of(combo, names) & uncovered)
            if gain > best_gain:
                best, best_gain = combo, gain
        tests.append({n: best[n] for n in names})
        uncovered -= _pairs_of(best, names)
    return tests


def _pairs_of(combo: dict, names: list[str]) -> set:
    return {(a, combo[a], b, combo[b]) for a, b in itertools.combinations(names, 2)}


def sample(space: dict[str, list], count: int, seed: int, ok=allowed) -> list[dict]:
    """`count` distinct allowed combinations drawn from the whole product."""
    rng = random.Random(seed)
    seen, out = set(), []
    while len(out) < count:
        combo = {n: rng.choice(v) for n, v in space.items()}
        key = json.dumps(combo, sort_keys=True)
        if ok(combo) and key not in seen:
            seen.add(key)
            out.append(combo)
    return out


def label(combo: dict) -> str:
    return "-".join(f"{v}" for v in combo.values()).replace(" ", "")


# ---------------------------------------------------------------- reaches


def real_reaches(shared_rivers: str, mask_case: dict | None = None) -> dict[str, Reach]:
    """The real reaches; without ../shared (its cases.json missing) the samples', and `mask_case` (a case of
    conftest's, with the file and depth raster as paths) as "congaree", the matrix's raster-mask reach."""
    path = os.path.join(shared_rivers, "cases.json")
    with open(path if os.path.exists(path) else os.path.join(SAMPLES, "samples.json")) as fh:
        cases = json.load(fh)
    if not os.path.exists(path):
        cases["congaree_long"] = mask_case
        shared_rivers = ""  # the mask case's paths are absolute

    def of(name, key, water, **kw):
        c = cases[key]
        return Reach(name, water, tuple(c["upstream"]), tuple(c["downstream"]), tuple(c["start"]), float(c["spacing_m"]),
                     **kw)

    return {
        "congaree": of("congaree", "congaree_long", os.path.join(shared_rivers, cases["congaree_long"]["file"]),
                       depth_raster=os.path.join(shared_rivers, cases["congaree_long"]["depth_raster_synthetic"]),
                       endurance_min=150.0),
        # long enough to reach the upstream end from the launch at the downstream one and back
        "tarauaca": of("tarauaca", "tarauaca_2017_20km", os.path.join(SAMPLES, "tarauaca_2017_20km.geojson"),
                       endurance_min=720.0),
        "jurua30": of("jurua30", "jurua_2017_30km", os.path.join(SAMPLES, "jurua_2017_30km.geojson"),
                      endurance_min=900.0),
    }


def synth_reach(folder: str) -> Reach:
    """A synthetic river with two islands and its depth truth (rivercover synth), written into `folder`."""
    from rivercover_core.cli import main

    with contextlib.redirect_stderr(io.StringIO()):
        assert main(["synth", "-o", folder, "--seed", "11", "--islands", "2", "--length", "2500", "--width", "90"]) == 0
    def point(name: str) -> tuple:
        with open(os.path.join(folder, f"{name}.txt")) as fh:
            return tuple(map(float, fh.read().split(",")))

    up, down = point("upstream"), point("downstream")
    return Reach("synth_islands", os.path.join(folder, "river_mask.tif"), up, down, down, 20.0,
                 depth_raster=os.path.join(folder, "depth.tif"), endurance_min=120.0)


def with_landing(reach: Reach) -> Reach:
    """The reach with a landing point on its centreline, halfway along."""
    from dataclasses import replace

    channel = channel_of_reach(reach)
    k = len(channel.s) // 2
    return replace(reach, landing=tuple(map(float, channel.river.to_lonlat(channel.xy[k]))))


@lru_cache(maxsize=None)
def channel_of_reach(reach: Reach):
    from rivercover_core.geo.river import load_river
    from rivercover_core.model.channel import build_channel

    return build_channel(load_river(reach.water), reach.upstream, reach.downstream)


# ---------------------------------------------------------------- a run


def argv_of(combo: dict, reach: Reach, output: str) -> list[str]:
    """The `rivercover plan` command line of a combination."""
    point = "{:.7f},{:.7f}".format
    argv = ["plan", reach.water, f"--upstream={point(*reach.upstream)}", f"--downstream={point(*reach.downstream)}",
            f"--start={point(*reach.start)}", "--method", combo["method"]]
    spacing = combo["spacing"]
    if spacing == "given":
        argv += ["--spacing", f"{reach.spacing:g}"]
    elif spacing == "singlebeam":  # IHO S-44 order 1b: max(3 x depth, 25 m), the reach's own spacing
        argv += ["--sensor", "singlebeam", "--standard", "iho-1b", "--depth", f"{reach.spacing / 3:.2f}"]
    elif spacing == "multibeam":  # 120 degrees, 10% overlap: 3.12 x depth, about the reach's own spacing
        argv += ["--sensor", "multibeam", "--swath-angle", "120", "--depth", f"{reach.spacing / 3.12:.2f}"]
    else:
        argv += ["--sensor", "multibeam", "--swath-angle", "120", "--depth-raster", reach.depth_raster]
        if "_min" in spacing:
            argv += ["--min-depth", spacing.split("_min")[1]]
    if combo["ties"] == "tie_spacing":
        argv += ["--tie-spacing", f"{10 * reach.spacing:g}"]
    elif combo["ties"] == "tie_ratio":
        argv += ["--tie-ratio", f"{opt.IHO_MAX_RATIO:g}"]
    if combo["passes"] is not None:
        argv += ["--passes", str(combo["passes"])]
    if combo["sorties"] is not None:
        argv += ["--endurance", f"{reach.endurance_min:g}"]
        if combo["sorties"] == "endurance_landing":
            argv += [f"--landing={point(*reach.landing)}"]
    if combo["max_items"] != plan_option("max_items").default:
        argv += ["--max-items", str(combo["max_items"])]
    if not combo["fence"]:
        argv += ["--no-fence"]
    return argv + ["-o", output, "--quiet"]


@dataclass
class Outcome:
    combo: dict
    code: int
    message: str  # the one line of an exit 2
    seconds: float
    summary: dict = field(default_factory=dict)


def run(combo: dict, reach: Reach, folder: str, extra=()) -> Outcome:
    """The CLI in this process (an exception other than a user's mistake propagates: a traceback fails)."""
    from rivercover_core.cli import main

    os.makedirs(folder, exist_ok=True)
    output = os.path.join(folder, "survey" + combo["output"])
    out, err = io.StringIO(), io.StringIO()
    started = time.perf_counter()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv_of(combo, reach, output)[:-3] + list(extra) + ["-o", output, "--quiet"])
        except SystemExit as exc:  # argparse's usage errors
            code = exc.code
    seconds = time.perf_counter() - started
    lines = err.getvalue().strip().splitlines()
    summary = json.loads(out.getvalue()) if code == 0 else {}
    return Outcome(combo, code, lines[-1] if lines else "", seconds, summary)


def check_exit_2(outcome: Outcome, folder: str, stderr_lines: int = 1) -> None:
    assert outcome.code == 2, outcome
    assert outcome.message.startswith(("rivercover: error: ", "rivercover plan: error: ")), outcome.message
    assert os.listdir(folder) == [], f"an exit 2 left files: {os.listdir(folder)}"


def check_run(outcome: Outcome, reach: Reach, folder: str) -> dict:
    """What users check of a run that exited 0, from its files (tests/readers.py, tests/mission_checks.py)."""
    from mission_checks import check_missions
    from readers import read_output

    from rivercover_core.geo.river import load_river

    combo, summary = outcome.combo, outcome.summary
    assert outcome.code == 0
    files = summary["files"]
    assert sorted(os.listdir(folder)) == sorted(os.path.basename(f) for f in files), "files not in the summary"
    assert summary["on_land_m"] == 0.0, f"{summary['on_land_m']} m on land"
    assert 0.0 <= summary["coverage"] <= 1.0
    for sortie in summary.get("sorties", []):
        assert sortie["time_s"] <= reach.endurance_min * 60 + 1e-6
    checked = {}
    for path in files:
        checked[path] = read_output(path)
    river = load_river(reach.water)
    if combo["output"] in (".waypoints", ".plan"):
        rows = check_missions(files, river.water, river.epsg, combo["max_items"], fenced=combo["fence"])
        if combo["fence"]:
            reported = [f for s in summary.get("sorties", [{"fences": summary.get("fences", [])}]) for f in
                        s.get("fences", [])]
            assert len(reported) == len(rows)
    lines = survey_line_lengths(checked, combo["output"])
    if lines is not None:
        assert min(lines.values(), default=MIN_LINE_M) >= MIN_LINE_M - 0.05, \
            f"survey lines under {MIN_LINE_M:g} m: {sorted((v, k) for k, v in lines.items())[:3]}"
    return checked


def survey_line_lengths(checked: dict, extension: str) -> dict | None:
    """Length (m) of every named survey and tie line of the line files, or None for formats without lines."""
    from pyproj import Geod

    geod = Geod(ellps="WGS84")
    out = {}
    for path, read in checked.items():
        if read is None:
            continue
        if extension == ".gpx" and path.endswith(".gpx"):
            for route in read.routes:
                out[f"{os.path.basename(path)}:{route.name}"] = geod.line_length(*np.asarray(route.lonlat).T)
        elif extension == ".lnw" and path.endswith(".lnw"):
            for name, xy in read.lines:
                out[f"{os.path.basename(path)}:{name}"] = float(np.hypot(*np.diff(np.asarray(xy), axis=0).T).sum())
        elif extension == ".geojson" and path.endswith(".geojson"):
            rows = read.layer.rows
            for i in read.legs:
                if rows[i]["kind"] in ("survey", "tie"):
                    lonlat = shapely.get_coordinates(read.layer.geometries[i])
                    out[f"{os.path.basename(path)}:{rows[i]['name']}"] = geod.line_length(*lonlat.T)
    return out if extension in (".gpx", ".lnw", ".geojson") else None


def qgis_params_of(combo: dict, reach: Reach, output: str) -> dict:
    """The same run as rivercover:plan parameters: every flag of argv_of under its option's QGIS name."""
    from rivercover_core.options import BOOL, POINT, POINTS

    argv = argv_of(combo, reach, output)
    table = {o.cli_flag: o for o in opt.PLAN}
    params, k = {"WATER": reach.water}, 2
    while k < len(argv):
        flag, _, inline = argv[k].partition("=")
        if flag in ("-o", "--quiet"):
            k += 2 if flag == "-o" else 1
            continue
        option = table[flag]
        if option.kind == BOOL:
            params[option.qgis], k = True, k + 1
            continue
        value = inline if inline else argv[k + 1]
        k += 1 if inline else 2
        if option.kind == POINT:
            value = f"{value} [EPSG:4326]"
        elif option.kind == POINTS:
            value = value if option.qgis not in params else f"{params[option.qgis]}; {value}"
        params[option.qgis] = value
    params.update(MISSION=output, PASSES="TEMPORARY_OUTPUT", WAYPOINTS="TEMPORARY_OUTPUT")
    return params
