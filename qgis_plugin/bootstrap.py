"""Finding the RiverCover core and checking the Python packages it needs, without failing to load.

The core is looked for, in order: already imported; vendored inside the plugin folder
(`rivercover/rivercover_core/`, the layout of dist/rivercover.zip); beside the plugin folder (the
repository, where the plugin lives in `qgis_plugin/` next to `rivercover_core/`); installed with pip.

The plugin's own `vendor/` folder (filled by installer.py: `make install-plugin` or the Install
button) goes first on sys.path when the plugin loads (`use_vendor`), so its verified packages win
over other copies on QGIS's path.

A missing, too old or clashing dependency does not stop the plugin from loading: `dependency_problem()`
says what is wrong and exactly how to fix it, the provider shows that text as its warning and
every algorithm refuses to run with it. Libraries whose native code clashes with QGIS's (a shapely
wheel with another GEOS, a pip pyproj with its own PROJ) are recognised before they are imported,
and `self_test()` checks that shapely, pyproj, rasterio and OpenCV give the known answers on a unit
square, a known point, a 4 x 4 GeoTIFF and a 4 x 4 blob, so a broken library names itself instead
of surfacing later as a wrong river.
"""
from __future__ import annotations

import importlib
import importlib.util
import os
import sys

PLUGIN_DIR = os.path.dirname(os.path.abspath(__file__))
# Installed from the zip, resources/ sits inside the plugin folder; in the repository, beside it.
RESOURCES = next((d for d in (os.path.join(PLUGIN_DIR, "resources"), os.path.join(os.path.dirname(PLUGIN_DIR), "resources"))
                  if os.path.isdir(d)), os.path.join(PLUGIN_DIR, "resources"))


def resource(*parts: str) -> str:
    """Path of a file under resources/ (icon, QML styles)."""
    return os.path.join(RESOURCES, *parts)


def help_url() -> str:
    """The plugin's documentation: docs/qgis.md shipped in the plugin folder (the repository's beside it)."""
    from qgis.PyQt.QtCore import QUrl

    for path in (os.path.join(PLUGIN_DIR, "docs", "qgis.md"), os.path.join(os.path.dirname(PLUGIN_DIR), "docs", "qgis.md")):
        if os.path.exists(path):
            return QUrl.fromLocalFile(path).toString()
    return ""
CORE = "rivercover_core"
VENDOR_DIR = os.path.join(PLUGIN_DIR, "vendor")


def use_vendor() -> bool:
    """Put the plugin's vendor/ folder first on sys.path (before user and system site-packages)."""
    if not os.path.isdir(VENDOR_DIR):
        return False
    if VENDOR_DIR in sys.path:
        sys.path.remove(VENDOR_DIR)
    sys.path.insert(0, VENDOR_DIR)
    return True


# (import name, what pip installs, minimum version or None, what it is for)
REQUIREMENTS = (
    ("numpy", "numpy<2", None, "arrays (QGIS's own GDAL bindings need numpy 1.x)"),
    ("scipy", "scipy", None, "the channel model"),
    ("shapely", "shapely>=2", (2, 0), "geometry (shapely 2 or newer)"),
    ("pyproj", "pyproj", None, "coordinate transformations"),
    ("rasterio", "rasterio", None, "water-mask rasters"),
    ("affine", "affine<3", None, "raster transforms"),
    ("cv2", "opencv-python-headless", None, "tracing water masks (OpenCV)"),
    ("pymavlink", "pymavlink", None, "ArduPilot missions and upload"),
)


def _version_tuple(text: str) -> tuple[int, ...]:
    out = []
    for part in str(text).split(".")[:3]:
        digits = "".join(ch for ch in part if ch.isdigit())
        if not digits:
            break
        out.append(int(digits))
    return tuple(out)


def inside_qgis_binary() -> bool:
    """True when Python is embedded in a QGIS executable (qgis, qgis_process), not a python interpreter."""
    try:
        exe = os.path.basename(os.readlink("/proc/self/exe"))
    except OSError:
        return False
    return exe.startswith("qgis")


def _loaded_libraries() -> list[str]:
    try:
        with open("/proc/self/maps", encoding="utf-8", errors="replace") as fh:
            return sorted({line.split()[-1] for line in fh if "/" in line})
    except OSError:
        return []


def pyproj_clash() -> str | None:
    """Why importing pyproj would crash this process, or None.

    A pip wheel of pyproj carries its own PROJ (pyproj.libs/libproj-*.so). Inside a QGIS executable on
    Linux, QGIS's own libproj is already in the global symbol scope and the wheel's extension binds
    to it: the import aborts the whole process (std::bad_alloc) -- seen with pyproj 3.6.1 from pip
    and QGIS 3.22 / PROJ 9.1 on Debian 12. A python interpreter that imports qgis is not affected.
    """
    if "pyproj" in sys.modules:
        return None
    package_dir, libs, files = _wheel_libraries("pyproj")
    bundled = [f for f in files if f.startswith("libproj")]
    if not bundled:
        return None
    qgis_proj = [p for p in _loaded_libraries() if os.path.basename(p).startswith("libproj.so") and libs not in p]
    if not qgis_proj:
        return None
    return (f"pyproj at {package_dir} is a pip wheel with its own PROJ ({bundled[0]}); QGIS has already loaded "
            f"{qgis_proj[0]}, and importing that pyproj inside QGIS aborts QGIS (std::bad_alloc). Make QGIS's "
            f"Python use the pyproj built for your PROJ: remove the pip copy from QGIS's path "
            f"({qgis_python()} -m pip uninstall --break-system-packages pyproj, or drop its folder from "
            f"PYTHONPATH) and keep the "
            f"system package (Debian/Ubuntu: sudo apt install python3-pyproj)")


def _wheel_libraries(module: str) -> tuple[str, str, list[str]]:
    """Inside a QGIS executable: (package folder, its wheel's <module>.libs folder, the files in it), found
    without importing the module; empty outside QGIS or when the module is absent."""
    spec = importlib.util.find_spec(module) if inside_qgis_binary() else None
    if spec is None or not spec.origin:
        return "", "", []
    package_dir = os.path.dirname(spec.origin)
    libs = os.path.join(os.path.dirname(package_dir), f"{module}.libs")
    return package_dir, libs, sorted(os.listdir(libs)) if os.path.isdir(libs) else []


def _geos_of(path: str) -> tuple[int, int] | None:
    import re

    m = re.search(r"libgeos(?:-[0-9a-f]+)?\.so\.(\d+)\.(\d+)", os.path.basename(path))
    return (int(m.group(1)), int(m.group(2))) if m else None


def _distribution_version(package_dir: str, name: str) -> str:
    parent = os.path.dirname(package_dir)
    for entry in sorted(os.listdir(parent)):
        if entry.lower().startswith(name + "-") and entry.endswith((".dist-info", ".egg-info")):
            return entry.split("-")[1].replace(".dist", "").replace(".egg", "")
    return "?"


def shapely_clash() -> str | None:
    """Why shapely would go wrong inside this QGIS, or None: its GEOS is not the GEOS QGIS has loaded.

    A shapely wheel bundles its own GEOS (shapely.libs/libgeos-<hash>.so.X.Y.Z); inside a QGIS
    executable QGIS's libgeos is loaded first and a wheel of another GEOS version returns empty
    geometries (shapely 2.2, GEOS 3.14, with QGIS 3.22's GEOS 3.11) or crashes QGIS (2.1, GEOS 3.13).
    Found from the file names, without importing shapely.
    """
    package_dir, libs, files = _wheel_libraries("shapely")
    bundled = [g for g in map(_geos_of, files) if g]
    qgis = [g for p in _loaded_libraries() if libs not in p and (g := _geos_of(p))]
    if not bundled or not qgis or bundled[0] == qgis[0]:
        return None
    version = _distribution_version(package_dir, "shapely")
    return (f"shapely {version} at {package_dir} clashes with QGIS: its wheel bundles GEOS {bundled[0][0]}.{bundled[0][1]} "
            f"but QGIS runs GEOS {qgis[0][0]}.{qgis[0][1]}, and inside QGIS such a shapely returns empty or wrong "
            f"geometries or crashes QGIS. Fix: install the plugin's own packages (the Install button in QGIS's "
            f"message bar, or make install-plugin: shapely 2.0.6, GEOS 3.11, in the plugin's vendor folder), or "
            f"remove that shapely ({qgis_python()} -m pip uninstall --break-system-packages shapely, or drop its "
            f"folder from PYTHONPATH)")


INSTALL_FIX = ("reinstall the plugin's own packages: the Install button in QGIS's message bar, or "
               "make install-plugin from a clone")


def _check(name: str, computed, expected, tolerance: float = 0.0):
    """None when computed matches expected (numbers within tolerance), else what went wrong."""
    if isinstance(expected, (int, float)):
        ok = isinstance(computed, (int, float)) and abs(computed - expected) <= tolerance
    else:
        ok = computed == expected
    return None if ok else f"{name} gave {computed!r}, expected {expected!r}"


def _shapely_answers():
    from shapely.geometry import Point, Polygon

    square = Polygon([(0, 0), (1, 0), (1, 1), (0, 1)])
    return [_check("the unit square's area", square.area, 1.0),
            _check("the unit square's WKT", square.wkt, "POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))"),
            _check("a unit circle's area (buffer of a point)", Point(0, 0).buffer(1.0).area, 3.1365, 1e-3),
            _check("the square's overlap with itself shifted by half", square.intersection(
                Polygon([(0.5, 0), (1.5, 0), (1.5, 1), (0.5, 1)])).area, 0.5, 1e-12)]


def _pyproj_answers():
    from pyproj import Transformer

    to_utm = Transformer.from_crs(4326, 32617, always_xy=True)
    east, north = to_utm.transform(-81.0, 45.0)  # on UTM 17N's central meridian
    return [_check("the UTM 17N easting of 81 W 45 N", float(east), 500000.0, 0.01),
            _check("the UTM 17N northing of 81 W 45 N", float(north), 4982950.40, 0.01)]


def _rasterio_answers():
    import numpy as np
    import rasterio
    from rasterio.io import MemoryFile
    from rasterio.transform import from_origin

    data = np.arange(16, dtype="uint8").reshape(4, 4)
    transform = from_origin(500000.0, 4000000.0, 4.0, 4.0)
    with MemoryFile() as memory:
        with memory.open(driver="GTiff", width=4, height=4, count=1, dtype="uint8", crs="EPSG:32617",
                         transform=transform) as dst:
            dst.write(data, 1)
        with memory.open() as src:
            back, crs, read_transform = src.read(1), src.crs.to_epsg(), src.transform
    return [_check("a 4 x 4 GeoTIFF read back", back.tolist(), data.tolist()),
            _check("its CRS", crs, 32617), _check("its transform", tuple(read_transform), tuple(transform)),
            _check("rasterio's version", bool(rasterio.__version__), True)]


def _opencv_answers():
    import cv2
    import numpy as np

    blob = np.zeros((10, 10), np.uint8)
    blob[3:7, 3:7] = 1
    contours, _hierarchy = cv2.findContours(blob, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_SIMPLE)
    return [_check("the contour count of a 4 x 4 blob", len(contours), 1),
            _check("its contour area", float(cv2.contourArea(contours[0])) if contours else 0.0, 9.0)]


SELF_TESTS = (("shapely", _shapely_answers), ("pyproj", _pyproj_answers), ("rasterio", _rasterio_answers),
              ("cv2", _opencv_answers))


def self_test() -> list[tuple[str, str]]:
    """(library, what is wrong and the fix) for each library that gives a wrong answer on a tiny known case."""
    problems = []
    for module, answers in SELF_TESTS:
        try:
            wrong = [w for w in answers() if w]
        except Exception as exc:  # a broken wheel raises anything (GEOSException, CRSError, cv2.error, ...)
            wrong = [f"raised {type(exc).__name__}: {exc}"]
        if wrong:
            where = os.path.dirname(getattr(sys.modules.get(module), "__file__", "") or "") or "?"
            version = getattr(sys.modules.get(module), "__version__", "?")
            fix = ("use the distribution's pyproj built for QGIS's PROJ (Debian/Ubuntu: sudo apt install "
                   "python3-pyproj) and remove any pip copy" if module == "pyproj" else INSTALL_FIX)
            problems.append((module, f"{module} {version} at {where} gives wrong results inside this QGIS: "
                                     f"{'; '.join(wrong)}. Fix: {fix}"))
    return problems


def missing_dependencies() -> list[tuple[str, str, str]]:
    """(import name, pip requirement, why) of every dependency that cannot be imported or is too old."""
    missing = []
    clashes = {"pyproj": pyproj_clash, "shapely": shapely_clash}
    for module, pip_name, minimum, purpose in REQUIREMENTS:
        clash = clashes[module]() if module in clashes else None
        if clash:
            missing.append((module, "", clash))
            continue
        try:
            mod = importlib.import_module(module)
        except Exception as exc:  # ImportError, or a broken binary wheel
            missing.append((module, pip_name,
                            f"{module} is not importable ({type(exc).__name__}: {exc}); needed for {purpose}"))
            continue
        if minimum is not None:
            found = _version_tuple(getattr(mod, "__version__", "0"))
            if found < minimum:
                missing.append((module, pip_name, f"{module} {getattr(mod, '__version__', '?')} is too old; "
                                                  f"{pip_name} is needed for {purpose}"))
    if not missing:
        missing = [(module, "", why) for module, why in self_test()]
    return missing


def _quoted(requirements) -> str:
    return " ".join(f'"{r}"' if any(c in r for c in "<>=") else r for r in requirements)


def qgis_python() -> str:
    """Best guess at the interpreter QGIS embeds (sys.executable is the QGIS binary inside QGIS)."""
    if os.name == "nt":
        return "python"
    exe = os.path.join(sys.exec_prefix, "bin", f"python{sys.version_info.major}.{sys.version_info.minor}")
    return exe if os.path.exists(exe) else "python3"


def install_instructions(missing) -> str:
    wanted = [pip_name for _m, pip_name, _why in missing if pip_name]
    # numpy<2 rides along so pip does not replace the numpy QGIS was built against
    if not any(w.startswith("numpy") for w in wanted):
        wanted.append("numpy<2")
    reqs = _quoted(wanted)
    py = qgis_python()
    return (
        "Install them for the Python that QGIS runs, then restart QGIS:\n"
        "  Debian/Ubuntu: the Install button in QGIS's message bar, or from a clone: make install-plugin, or\n"
        f"    {py} {os.path.join(PLUGIN_DIR, 'installer.py')} --packages {PLUGIN_DIR}\n"
        "    (into the plugin's own vendor folder, versions verified with QGIS's GEOS; pyproj stays the\n"
        "    distribution's python3-pyproj: a pip pyproj brings its own PROJ and aborts QGIS)\n"
        f"  Windows (OSGeo4W Shell, as administrator; untested): python -m pip install {reqs}\n"
        f"  macOS (QGIS.app; untested): /Applications/QGIS.app/Contents/MacOS/bin/python3 -m pip install {reqs}"
    )


_problem_cache: list = []


def dependency_problem(refresh: bool = False) -> str | None:
    """None when everything imports; else a message naming what is missing and how to install it."""
    if refresh:
        _problem_cache.clear()
    if not _problem_cache:
        missing = missing_dependencies()
        text = None
        if missing:
            lines = "\n".join(f"  - {why}" for _m, _p, why in missing)
            text = (f"RiverCover cannot run: QGIS's Python (Python {sys.version.split()[0]} in {sys.exec_prefix}) "
                    f"lacks what it needs:\n{lines}")
            if any(pip_name for _m, pip_name, _why in missing):
                text += "\n" + install_instructions(missing)
        else:
            try:
                import_core()
            except Exception as exc:
                text = (f"RiverCover cannot run: its core package {CORE} cannot be imported "
                        f"({type(exc).__name__}: {exc}); reinstall the plugin from rivercover.zip")
        _problem_cache.append(text)
    return _problem_cache[0]


def ready_line() -> str:
    """What the message log's RiverCover tab says when every package imports and passes the self-test."""
    versions = []
    for module, _pip, _minimum, _purpose in REQUIREMENTS:
        found = sys.modules.get(module)
        versions.append(f"{module} {getattr(found, '__version__', '?')}" if found is not None else module)
    where = os.path.dirname(getattr(sys.modules.get(CORE), "__file__", "") or "") or "?"
    return (f"RiverCover ready: its packages import and pass the self-test ({', '.join(versions)}); core at "
            f"{where}")


# ---------------------------------------------------------------- the core


def _core_candidates() -> list[str]:
    return [os.path.join(PLUGIN_DIR, CORE), os.path.join(os.path.dirname(PLUGIN_DIR), CORE)]


def _load_package(name: str, folder: str):
    spec = importlib.util.spec_from_file_location(name, os.path.join(folder, "__init__.py"),
                                                  submodule_search_locations=[folder])
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        sys.modules.pop(name, None)
        raise
    return module


def import_core():
    """The rivercover_core package: the copy already imported, the vendored one, the repo's, or pip's."""
    if CORE in sys.modules:
        return sys.modules[CORE]
    for folder in _core_candidates():
        if os.path.isfile(os.path.join(folder, "__init__.py")):
            return _load_package(CORE, folder)
    return importlib.import_module(CORE)


def core_location() -> str:
    core = import_core()
    return os.path.dirname(getattr(core, "__file__", "") or "")
