"""Build the QGIS plugin zip: dist/rivercover.zip, installable through QGIS "Install from ZIP".

    python tools/package_plugin.py dist/rivercover.zip

Layout (one top folder, named as QGIS will name the plugin):

    rivercover/
        __init__.py  plugin.py  provider.py  bootstrap.py  ...   the plugin (qgis_plugin/ of the repo)
        algorithms/                                               one Processing algorithm per module
        resources/icon.svg  resources/styles/*.qml                from resources/ of the repo
        resources/samples/                                        the samples samples.json names, its NOTICE
        metadata.txt  LICENSE                                     metadata.txt of the repo
        rivercover_core/                                          the core, vendored

Only what the plugin needs goes in, by name: the plugin's and the core's Python files, the icon, the QML
styles and the bundled samples that samples.json lists; never what a run left in the clone (a mission
planned beside a sample, a vendor/ folder of packages). The plugin imports the vendored core
(bootstrap.import_core); from the repository it imports the core beside qgis_plugin/ instead. The zip
is reproducible: sorted entries, fixed timestamps.
"""
from __future__ import annotations

import argparse
import configparser
import os
import re
import sys
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN_SRC = os.path.join(ROOT, "qgis_plugin")
CORE_SRC = os.path.join(ROOT, "rivercover_core")
RESOURCES_SRC = os.path.join(ROOT, "resources")
METADATA_SRC = os.path.join(ROOT, "metadata.txt")
PLUGIN_NAME = "rivercover"
FIXED_TIME = (2024, 1, 1, 0, 0, 0)
SKIP_DIRS = {"__pycache__", ".pytest_cache", ".mypy_cache", "tests", ".git", "vendor"}
PLUGIN_FILES = (".py", "README.md")  # what of qgis_plugin/ and rivercover_core/ is the plugin's code
SKIP_SUFFIXES = (".pyc", ".pyo", ".orig", ".rej", "~", ".swp")
REQUIRED_METADATA = ("name", "qgisMinimumVersion", "description", "about", "version", "author", "email",
                     "repository", "hasProcessingProvider", "icon")
LICENSE_TEXT = """RiverCover is free software: you can redistribute it and/or modify it under the terms of the
GNU General Public License as published by the Free Software Foundation, either version 2 of the
License, or (at your option) any later version (GPL-2.0-or-later).

It is distributed in the hope that it will be useful, but WITHOUT ANY WARRANTY; without even the
implied warranty of MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE. See the GNU General Public
License for more details: https://www.gnu.org/licenses/old-licenses/gpl-2.0.html
"""


def files_under(folder: str):
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames[:] = sorted(d for d in dirnames if d not in SKIP_DIRS and not d.startswith("."))
        for name in sorted(filenames):
            if name.endswith(SKIP_SUFFIXES) or name.startswith("."):
                continue
            path = os.path.join(dirpath, name)
            yield path, os.path.relpath(path, folder).replace(os.sep, "/")


def check_metadata() -> dict:
    parser = configparser.ConfigParser(interpolation=None)
    parser.optionxform = str
    parser.read(METADATA_SRC, encoding="utf-8")
    meta = dict(parser["general"])
    missing = [k for k in REQUIRED_METADATA if not meta.get(k)]
    if missing:
        raise SystemExit(f"metadata.txt lacks {', '.join(missing)}")
    core_init = open(os.path.join(CORE_SRC, "__init__.py"), encoding="utf-8").read()
    m = re.search(r'__version__\s*=\s*"([^"]+)"', core_init)
    if m and m.group(1) != meta["version"]:
        print(f"package_plugin: note: plugin version {meta['version']} differs from the core's {m.group(1)}",
              file=sys.stderr)
    if not os.path.exists(os.path.join(ROOT, meta["icon"])):
        raise SystemExit(f"metadata icon {meta['icon']} not found beside metadata.txt")
    return meta


def resource_files() -> list[str]:
    """The files of resources/ the plugin uses (relative): the icon, the QML styles, the samples."""
    import json

    styles = sorted(f"styles/{n}" for n in os.listdir(os.path.join(RESOURCES_SRC, "styles")) if n.endswith(".qml"))
    samples_json = os.path.join(RESOURCES_SRC, "samples", "samples.json")
    samples = []
    if os.path.exists(samples_json):
        with open(samples_json, encoding="utf-8") as fh:
            listed = sorted({case["file"] for case in json.load(fh).values()})
        samples = ["samples/samples.json", "samples/NOTICE"] + [f"samples/{name}" for name in listed]
    wanted = ["icon.svg", *styles, *samples]
    missing = [w for w in wanted if not os.path.isfile(os.path.join(RESOURCES_SRC, w))]
    if missing:
        raise SystemExit(f"resources/ lacks {', '.join(missing)}")
    return wanted


def entries() -> list[tuple[str, str | bytes]]:
    """(archive name, source path or bytes), sorted."""
    out: list[tuple[str, str | bytes]] = []
    for path, rel in files_under(PLUGIN_SRC):
        if rel.endswith(PLUGIN_FILES):
            out.append((f"{PLUGIN_NAME}/{rel}", path))
    for path, rel in files_under(CORE_SRC):
        if rel.endswith(".py"):
            out.append((f"{PLUGIN_NAME}/rivercover_core/{rel}", path))
    for rel in resource_files():
        out.append((f"{PLUGIN_NAME}/resources/{rel}", os.path.join(RESOURCES_SRC, rel)))
    out.append((f"{PLUGIN_NAME}/metadata.txt", METADATA_SRC))
    out.append((f"{PLUGIN_NAME}/docs/README.md", os.path.join(ROOT, "README.md")))
    for name in sorted(os.listdir(os.path.join(ROOT, "docs"))):  # the reference pages: qgis.md is the help URL
        if name.endswith(".md"):
            out.append((f"{PLUGIN_NAME}/docs/{name}", os.path.join(ROOT, "docs", name)))
    if not os.path.exists(os.path.join(PLUGIN_SRC, "LICENSE")):
        out.append((f"{PLUGIN_NAME}/LICENSE", LICENSE_TEXT.encode()))
    return sorted(out, key=lambda e: e[0])


def build(zip_path: str) -> list[str]:
    meta = check_metadata()
    os.makedirs(os.path.dirname(os.path.abspath(zip_path)), exist_ok=True)
    tmp = zip_path + ".part"
    names = []
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as zf:
        folders = {"/".join(n.split("/")[:k]) + "/" for n, _ in entries() for k in range(1, n.count("/") + 1)}
        for folder in sorted(folders):
            info = zipfile.ZipInfo(folder, FIXED_TIME)
            info.external_attr = (0o40755 << 16) | 0x10
            zf.writestr(info, b"")
        for name, source in entries():
            data = source if isinstance(source, bytes) else open(source, "rb").read()
            info = zipfile.ZipInfo(name, FIXED_TIME)
            info.external_attr = 0o644 << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            zf.writestr(info, data)
            names.append(name)
    os.replace(tmp, zip_path)
    print(f"{zip_path}: RiverCover {meta['version']}, {len(names)} files")
    return names


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("output", nargs="?", default=os.path.join(ROOT, "dist", "rivercover.zip"))
    args = parser.parse_args(argv)
    build(args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
