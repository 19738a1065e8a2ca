"""Finding the RiverCover core and checking the Python packages it needs, without failing to load.

The core is looked for, in order: already imported; vendored inside the plugin folder
(`rivercover/rivercover_core/`, the layout of dist/rivercover.zip); beside the plugin folder (the
repository, where the plugin lives in `qgis_plugin/` next to `rivercover_core/`); installed with pip.

A missing or too old dependency does not stop the plugin from loading: `dependency_problem()` says
what is missing and exactly how to install it, the provider shows that text as its warning and
every algorithm refuses to run with it.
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
    """The plugin's documentation: the README shipped in the plugin folder (the repository's beside it)."""
    from qgis.PyQt.QtCore import QUrl

    for path in (os.path.join(PLUGIN_DIR, "docs", "README.md"), os.path.join(os.path.dirname(PLUGIN_DIR), "README.md")):
        if os.path.exists(path):
            return QUrl.fromLocalFile(path).toString()
    return ""
CORE = "rivercover_core"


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
    if "pyproj" in sys.modules or not inside_qgis_binary():
        return None
    spec = importlib.util.find_spec("pyproj")
    if spec is None or not spec.origin:
        return None
    package_dir = os.path.dirname(spec.origin)
    libs = os.path.join(os.path.dirname(package_dir), "pyproj.libs")
    bundled = [f for f in os.listdir(libs) if f.startswith("libproj")] if os.path.isdir(libs) else []
    if not bundled:
        return None
    qgis_proj = [p for p in _loaded_libraries() if os.path.basename(p).startswith("libproj.so") and libs not in p]
    if not qgis_proj:
        return None
    return (f"pyproj at {package_dir} is a pip wheel with its own PROJ ({bundled[0]}); QGIS has already loaded "
            f"{qgis_proj[0]}, and importing that pyproj inside QGIS aborts QGIS (std::bad_alloc). Make QGIS's "
            f"Python use the pyproj built for your PROJ: remove the pip copy from QGIS's path "
            f"({qgis_python()} -m pip uninstall pyproj, or drop its folder from PYTHONPATH) and keep the "
            f"system package (Debian/Ubuntu: sudo apt install python3-pyproj)")


def missing_dependencies() -> list[tuple[str, str, str]]:
    """(import name, pip requirement, why) of every dependency that cannot be imported or is too old."""
    missing = []
    for module, pip_name, minimum, purpose in REQUIREMENTS:
        if module == "pyproj":
            clash = pyproj_clash()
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
    # On Linux pyproj must be the distribution's (built for QGIS's PROJ): a pip wheel aborts QGIS
    linux = [w for w in wanted if not w.startswith("pyproj")]
    linux_reqs = _quoted(linux)
    apt = " and sudo apt install python3-pyproj" if len(linux) < len(wanted) else ""
    py = qgis_python()
    if os.name == "nt":
        console_args = ["install", *wanted]
    elif sys.platform == "darwin":
        console_args = ["install", "--user", *wanted]
    else:
        console_args = ["install", "--user", "--break-system-packages", *linux]
    return (
        "Install them into the Python that QGIS runs, then restart QGIS:\n"
        f"  Windows (OSGeo4W Shell, as administrator): python -m pip install {reqs}\n"
        f"  macOS (QGIS.app): /Applications/QGIS.app/Contents/MacOS/bin/python3 -m pip install {reqs}\n"
        f"  Debian/Ubuntu: {py} -m pip install --user --break-system-packages {linux_reqs}{apt}\n"
        "    (Debian's python3-shapely is 1.8, too old; pymavlink is not packaged by Debian; never pip-install\n"
        "    pyproj for QGIS on Linux: its wheel brings its own PROJ and aborts QGIS, keep python3-pyproj)\n"
        "  or in the QGIS Python console: import subprocess; subprocess.check_call("
        f"[{py!r}, '-m', 'pip', {', '.join(repr(a) for a in console_args)}])"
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
