"""Installing RiverCover into a QGIS profile, with the Python packages QGIS's Python lacks.

    /usr/bin/python3 qgis_plugin/installer.py dist/rivercover.zip      (what `make install-plugin` runs)

1. finds QGIS (`qgis_process.bin --version` gives its Python, GEOS and PROJ versions) and its Python;
2. unzips the plugin into a hidden folder beside its destination
   (`$QGIS_PROFILE_DIR/python/plugins/`, by default `~/.local/share/QGIS/QGIS3/profiles/default/...`);
3. pip-installs what QGIS's Python lacks into the plugin's own `vendor/` folder (`pip install --target`,
   no dependencies but the ones listed in VENDOR_PINS, each verified with QGIS 3.22 on Debian 12), which
   the plugin puts first on sys.path when it loads; shapely only as a wheel whose bundled GEOS is
   QGIS's GEOS version; pyproj never from pip (its PROJ aborts QGIS), the distribution's python3-pyproj;
4. renames the finished folder into place and enables the plugin in the profile's QGIS3.ini
   (`[PythonPlugins] rivercover=true`, what `qgis_process.bin plugins enable` writes).

Inside QGIS the message bar's Install button runs `install_packages` on the installed plugin.
A failure (no QGIS, no write access, no package registry) is one InstallError line, exit 2, and leaves
the profile as it was. Standard library only: it runs before any of the plugin's packages exist.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from dataclasses import dataclass
from typing import Callable, Optional

PLUGIN_NAME = "rivercover"
VENDOR = "vendor"
QGIS_PROCESS_DEFAULT = "/usr/bin/qgis_process.bin"
PIP_TIMEOUT_S = 900
Say = Optional[Callable[[str], None]]


@dataclass(frozen=True)
class Pin:
    """A package for QGIS's Python: what pip installs, and which versions already there will do."""
    distribution: str  # the name pip and importlib.metadata know
    pip: str  # what goes into vendor/ when the present version does not do
    accepts: Callable[[tuple[int, ...]], bool]


# Verified inside qgis_process.bin / qgis of QGIS 3.22.16 (GEOS 3.11.1, PROJ 9.1.1) on Debian 12.
# shapely 2.0.6 bundles GEOS 3.11.4; 2.1 (GEOS 3.13) segfaults and 2.2 (GEOS 3.14) returns empty
# geometries inside QGIS. rasterio 1.4 needs affine < 3, attrs and click at import.
VENDOR_PINS = (
    Pin("numpy", "numpy==1.26.4", lambda v: (1, 24) <= v < (2,)),  # QGIS's GDAL bindings are numpy 1.x
    Pin("scipy", "scipy==1.13.1", lambda v: v >= (1, 10)),
    Pin("shapely", "shapely==2.0.6", lambda v: (2, 0) <= v < (2, 1)),
    Pin("rasterio", "rasterio==1.4.3", lambda v: v >= (1, 3)),
    Pin("affine", "affine==2.4.0", lambda v: (2, 3) <= v < (3,)),
    Pin("attrs", "attrs==26.1.0", lambda v: v >= (21,)),
    Pin("click", "click==8.5.1", lambda v: v >= (8,)),
    Pin("opencv-python-headless", "opencv-python-headless==4.10.0.84", lambda v: v >= (4, 5)),
    Pin("pymavlink", "pymavlink==2.4.41", lambda v: v >= (2, 4, 30)),
    # rivercover:qa's LAS/LAZ soundings (laspy, and lazrs's LAZ codec): read inside qgis_process 3.22
    Pin("laspy", "laspy==2.7.0", lambda v: v >= (2, 0)),
    Pin("lazrs", "lazrs==0.8.2", lambda v: v >= (0, 5)),
)
# OpenCV under any of its wheel names does
OPENCV_DISTRIBUTIONS = ("opencv-python-headless", "opencv-python", "opencv-contrib-python",
                        "opencv-contrib-python-headless")
PROBE = """
import importlib.metadata as m, json, sys
names = json.loads(sys.argv[1])
found = {}
for name in names:
    try:
        found[name] = m.version(name)
    except m.PackageNotFoundError:
        found[name] = None
try:
    import pyproj
    found["pyproj-location"] = pyproj.__file__
except Exception as exc:
    found["pyproj-location"] = None
print(json.dumps(found))
"""


class InstallError(Exception):
    """One line naming what stops the installation and how to fix it."""


@dataclass(frozen=True)
class Qgis:
    process: str  # qgis_process.bin
    python: str  # the interpreter whose version and site-packages QGIS embeds
    version: str
    python_version: tuple[int, int]
    geos: tuple[int, int]


# ---------------------------------------------------------------- finding QGIS


def version_tuple(text: str) -> tuple[int, ...]:
    return tuple(int(p) for p in re.findall(r"\d+", str(text).split("+")[0].split("-")[0])[:3])


def find_qgis(env=None) -> Qgis:
    """The QGIS on this machine, from `qgis_process.bin --version`; InstallError when there is none."""
    env = os.environ if env is None else env
    process = env.get("QGIS_PROCESS") or shutil.which("qgis_process.bin") or QGIS_PROCESS_DEFAULT
    if not os.access(process, os.X_OK):
        raise InstallError("QGIS not found: no qgis_process.bin on PATH or in /usr/bin; install QGIS 3.22 or "
                           "newer (Debian/Ubuntu: sudo apt install qgis python3-qgis qgis-providers), or give "
                           "its qgis_process.bin as QGIS_PROCESS=/path/to/qgis_process.bin")
    with tempfile.TemporaryDirectory() as home:  # --version must not touch the user's profile
        run_env = dict(env, HOME=home, XDG_RUNTIME_DIR=home, QT_QPA_PLATFORM="offscreen")
        try:
            out = subprocess.run([process, "--version"], capture_output=True, text=True, timeout=120, env=run_env)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise InstallError(f"QGIS at {process} does not run ({exc}); reinstall QGIS") from None
    # 3.22 prints "QGIS 3.22.16-Białowieża ...", "Python version 3.11.1", "GEOS version 3.11.1-CAPI-1.17.1"
    fields = dict(re.findall(r"^(QGIS|Python|GEOS)(?: version)?:? (\d\S*)", out.stdout, flags=re.M))
    if not {"QGIS", "Python", "GEOS"} <= set(fields):
        raise InstallError(f"{process} --version did not say its QGIS, Python and GEOS versions "
                           f"(exit {out.returncode}); reinstall QGIS or set QGIS_PROCESS to a working qgis_process.bin")
    python_version = version_tuple(fields["Python"])[:2]
    return Qgis(process, qgis_python(python_version, env), fields["QGIS"].strip(), python_version,
                version_tuple(fields["GEOS"])[:2])


def qgis_python(version: tuple[int, int], env=None) -> str:
    """QGIS's Python: QGIS_PYTHON, else the system's pythonX.Y of QGIS's Python version."""
    env = os.environ if env is None else env
    if env.get("QGIS_PYTHON"):
        return env["QGIS_PYTHON"]
    for candidate in (f"/usr/bin/python{version[0]}.{version[1]}", shutil.which(f"python{version[0]}.{version[1]}")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    if sys.version_info[:2] == tuple(version):
        return sys.executable
    raise InstallError(f"QGIS runs Python {version[0]}.{version[1]} but no python{version[0]}.{version[1]} was "
                       f"found; give QGIS's Python as QGIS_PYTHON=/path/to/python")


def profile_dir(env=None) -> str:
    env = os.environ if env is None else env
    return env.get("QGIS_PROFILE_DIR") or os.path.join(os.path.expanduser("~"), ".local", "share", "QGIS", "QGIS3",
                                                       "profiles", "default")


# ---------------------------------------------------------------- what QGIS's Python lacks


def probe(python: str) -> dict:
    """Installed version of every pinned distribution (None when absent), and where pyproj imports from."""
    names = [p.distribution for p in VENDOR_PINS] + list(OPENCV_DISTRIBUTIONS)
    out = subprocess.run([python, "-c", PROBE, json.dumps(names)], capture_output=True, text=True, timeout=120)
    if out.returncode != 0:
        raise InstallError(f"QGIS's Python {python} does not run ({out.stderr.strip().splitlines()[-1:]}); "
                           f"give a working one as QGIS_PYTHON=/path/to/python")
    return json.loads(out.stdout.strip().splitlines()[-1])


def packages_to_install(found: dict) -> list[str]:
    """pip requirements of the pinned packages that are absent or at a version not verified with QGIS."""
    wanted = []
    for pin in VENDOR_PINS:
        names = OPENCV_DISTRIBUTIONS if pin.distribution in OPENCV_DISTRIBUTIONS else (pin.distribution,)
        versions = [found.get(n) for n in names if found.get(n)]
        # shapely is always vendored: vendor/ comes first, so a clashing copy elsewhere cannot win
        if pin.distribution == "shapely" or not any(pin.accepts(version_tuple(v)) for v in versions):
            wanted.append(pin.pip)
    return wanted


def check_pyproj(found: dict, python: str, say: Say = None) -> None:
    """pyproj must be the distribution's (built for QGIS's PROJ); apt-get installs it when missing and root."""
    location = found.get("pyproj-location")
    if location and "dist-packages" in location and location.startswith("/usr/lib/"):
        return
    if location:
        raise InstallError(f"pyproj at {os.path.dirname(location)} is not the distribution's: a pip wheel brings its "
                           f"own PROJ and aborts QGIS; remove it ({python} -m pip uninstall --break-system-packages "
                           f"pyproj) and keep python3-pyproj, then install again")
    apt_install("python3-pyproj", "pyproj (the distribution's, built for QGIS's PROJ)", say)


def apt_install(package: str, what: str, say: Say = None) -> None:
    fix = f"sudo apt install {package}, then install again"
    if shutil.which("apt-get") is None:
        raise InstallError(f"QGIS's Python lacks {what} and there is no apt-get here; install {package} "
                           f"for QGIS's Python, then install again")
    if os.geteuid() != 0:
        raise InstallError(f"QGIS's Python lacks {what}; {fix}")
    if say:
        say(f"apt-get install {package}")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    out = subprocess.run(["apt-get", "install", "-y", "-qq", package], capture_output=True, text=True, env=env)
    if out.returncode != 0:
        raise InstallError(f"apt-get install {package} failed ({_last_line(out.stderr)}); {fix}")


# ---------------------------------------------------------------- pip into vendor/


def _last_line(text: str) -> str:
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    return lines[-1] if lines else "no message"


NETWORK_WORDS = ("NewConnectionError", "Failed to establish", "Connection refused", "Name or service not known",
                 "Temporary failure in name resolution", "Network is unreachable", "ConnectTimeout",
                 "Read timed out", "ProxyError", "SSLError", "Could not fetch URL", "No route to host")


def pip_install(python: str, target: str, requirements: list[str], say: Say = None) -> None:
    """pip install --target (no dependencies beyond the list) with QGIS's Python, for its version."""
    check = subprocess.run([python, "-m", "pip", "--version"], capture_output=True, text=True)
    if check.returncode != 0:
        if python.startswith("/usr/bin/"):
            apt_install("python3-pip", "pip", say)
        else:
            raise InstallError(f"QGIS's Python {python} has no pip; install pip for it, then install again")
    if say:
        say(f"pip install into {target}: {' '.join(requirements)}")
    cmd = [python, "-m", "pip", "install", "--target", target, "--no-deps", "--only-binary=:all:",
           "--disable-pip-version-check", "--no-warn-script-location", "--no-input", "--retries", "2",
           "--timeout", "20", *requirements]
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PIP_TARGET", "PIP_USER", "PIP_PREFIX")}
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=PIP_TIMEOUT_S, env=env)
    except subprocess.TimeoutExpired:
        raise InstallError(f"pip did not finish in {PIP_TIMEOUT_S} s; check the network and install again") from None
    if out.returncode == 0:
        return
    text = out.stdout + out.stderr
    if any(word in text for word in NETWORK_WORDS):
        index = os.environ.get("PIP_INDEX_URL", "https://pypi.org/simple")
        raise InstallError(f"no package registry reachable: pip could not download from {index}; connect to the "
                           f"network (or set HTTPS_PROXY / PIP_INDEX_URL) and install again")
    raise InstallError(f"pip could not install {' '.join(requirements)}: {_last_line(out.stderr or out.stdout)}")


def bundled_geos(vendor: str) -> tuple[int, int] | None:
    """GEOS version of the shapely wheel in vendor/ (shapely.libs/libgeos-<hash>.so.X.Y.Z)."""
    libs = os.path.join(vendor, "shapely.libs")
    for name in sorted(os.listdir(libs)) if os.path.isdir(libs) else []:
        m = re.match(r"libgeos-[0-9a-f]+\.so\.(\d+)\.(\d+)", name)
        if m:
            return int(m.group(1)), int(m.group(2))
    return None


def check_geos(vendor: str, qgis: Qgis) -> None:
    geos = bundled_geos(vendor)
    if geos is not None and geos != qgis.geos:
        raise InstallError(f"the shapely wheel bundles GEOS {geos[0]}.{geos[1]} but QGIS {qgis.version} runs GEOS "
                           f"{qgis.geos[0]}.{qgis.geos[1]}; shapely breaks inside QGIS unless they match: "
                           f"pin a shapely whose GEOS is {qgis.geos[0]}.{qgis.geos[1]} in VENDOR_PINS")


def install_packages(plugin_dir: str, qgis: Qgis | None = None, say: Say = None) -> list[str]:
    """Fill plugin_dir/vendor with what QGIS's Python lacks; the old vendor/ stays until the new one is whole."""
    qgis = qgis or find_qgis()
    found = probe(qgis.python)
    check_pyproj(found, qgis.python, say)
    wanted = packages_to_install(found)
    try:
        staging = tempfile.mkdtemp(prefix=".vendor-", dir=plugin_dir)
    except OSError as exc:
        raise InstallError(f"no write access to the plugin folder {plugin_dir} ({exc.strerror}); run as the user "
                           f"who installed it, or reinstall it with make install-plugin") from None
    try:
        if wanted:  # else an empty vendor/: QGIS's Python has everything at verified versions
            pip_install(qgis.python, staging, wanted, say)
        check_geos(staging, qgis)
        _replace(staging, os.path.join(plugin_dir, VENDOR))
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return wanted


def _replace(new: str, dest: str) -> None:
    """Rename new onto dest; an existing dest is moved aside first and removed after."""
    old = None
    if os.path.exists(dest):
        old = tempfile.mkdtemp(prefix=".old-", dir=os.path.dirname(dest))
        os.replace(dest, os.path.join(old, "x"))
    try:
        os.replace(new, dest)
    except OSError:
        if old:
            os.replace(os.path.join(old, "x"), dest)
        raise
    finally:
        if old:
            shutil.rmtree(old, ignore_errors=True)


# ---------------------------------------------------------------- the plugin folder and the profile


def writable_plugins_dir(profile: str) -> str:
    plugins = os.path.join(profile, "python", "plugins")
    try:
        os.makedirs(plugins, exist_ok=True)
        probe_file = tempfile.NamedTemporaryFile(dir=plugins, prefix=".rivercover-write-")
        probe_file.close()
    except OSError as exc:
        raise InstallError(f"no write access to the QGIS profile's plugin folder {plugins} "
                           f"({exc.strerror}); run as the user who runs QGIS, or give a profile folder you own "
                           f"as QGIS_PROFILE_DIR") from None
    return plugins


def unpack_plugin(zip_path: str, into: str) -> str:
    try:
        with zipfile.ZipFile(zip_path) as zf:
            names = zf.namelist()
            if not names or any(not n.startswith(PLUGIN_NAME + "/") for n in names):
                raise InstallError(f"{zip_path} is not the RiverCover plugin zip (every entry must be under "
                                   f"{PLUGIN_NAME}/); build it with make package")
            zf.extractall(into)
    except (OSError, zipfile.BadZipFile) as exc:
        raise InstallError(f"cannot read the plugin zip {zip_path} ({exc}); build it with make package") from None
    return os.path.join(into, PLUGIN_NAME)


def enable_plugin(profile: str) -> str:
    """Set [PythonPlugins] rivercover=true in the profile's QGIS/QGIS3.ini, keeping every other line."""
    ini = os.path.join(profile, "QGIS", "QGIS3.ini")
    lines = open(ini, encoding="utf-8").read().splitlines() if os.path.exists(ini) else []
    setting = f"{PLUGIN_NAME}=true"
    sections = [i for i, ln in enumerate(lines) if ln.strip().startswith("[")]
    start = next((i for i in sections if lines[i].strip() == "[PythonPlugins]"), None)
    if start is None:
        lines += ([""] if lines else []) + ["[PythonPlugins]", setting]
    else:
        end = next((i for i in sections if i > start), len(lines))
        keys = [i for i in range(start + 1, end) if lines[i].split("=", 1)[0].strip() == PLUGIN_NAME]
        if keys:
            lines[keys[0]] = setting
        else:
            lines.insert(start + 1, setting)
    os.makedirs(os.path.dirname(ini), exist_ok=True)
    tmp = ini + ".rivercover-tmp"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")
    os.replace(tmp, ini)
    return ini


def install_plugin(zip_path: str, env=None, say: Say = None) -> str:
    """Unzip, vendor the packages, rename into the profile, enable; the plugin folder's path."""
    qgis = find_qgis(env)
    profile = profile_dir(env)
    plugins = writable_plugins_dir(profile)
    staging = tempfile.mkdtemp(prefix=".rivercover-install-", dir=plugins)
    dest = os.path.join(plugins, PLUGIN_NAME)
    try:
        plugin_dir = unpack_plugin(zip_path, staging)
        install_packages(plugin_dir, qgis, say)
        _replace(plugin_dir, dest)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    ini = enable_plugin(profile)
    if say:
        say(f"RiverCover installed in {dest} for QGIS {qgis.version} (Python {qgis.python_version[0]}."
            f"{qgis.python_version[1]}, {qgis.python}) and enabled in {ini}; restart QGIS")
    return dest


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(description="Install the RiverCover plugin zip into the QGIS profile "
                                                 "(QGIS_PROFILE_DIR, default ~/.local/share/QGIS/QGIS3/profiles/default)")
    parser.add_argument("zip", nargs="?", help="the plugin zip built by make package (dist/rivercover.zip)")
    parser.add_argument("--packages", metavar="PLUGIN_DIR",
                        help="only fill PLUGIN_DIR/vendor with what QGIS's Python lacks (an installed plugin)")
    args = parser.parse_args(argv)
    if bool(args.zip) == bool(args.packages):
        parser.error("give the plugin zip, or --packages PLUGIN_DIR")
    say = lambda text: print(f"install-plugin: {text}", flush=True)  # noqa: E731
    try:
        if args.packages:
            install_packages(args.packages, say=say)
        else:
            install_plugin(args.zip, say=say)
    except InstallError as exc:
        print(f"install-plugin: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
