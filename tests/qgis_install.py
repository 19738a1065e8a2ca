"""The plugin zip installed as QGIS's "Install from ZIP" would, into a temporary profile, for qgis_process.

QGIS embeds Debian's /usr/bin/python3, which has no shapely 2, OpenCV or pymavlink; the venv's
site-packages provide them through PYTHONPATH -- all but pip's pyproj, whose bundled PROJ aborts a
QGIS executable (std::bad_alloc) because QGIS's own libproj is already loaded: Debian's
python3-pyproj is used inside QGIS instead (see bootstrap.pyproj_clash and test_qgis_process).
"""
from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from dataclasses import dataclass

from conftest import ROOT

QGIS_PROCESS = "/usr/bin/qgis_process.bin"
RUN_TIMEOUT = 120


def venv_site_packages() -> str:
    import sysconfig

    return sysconfig.get_paths()["purelib"]


def qgis_pythonpath(folder: str) -> str:
    """A folder of links to the venv's packages without pip's pyproj (Debian's is used inside QGIS)."""
    os.makedirs(folder, exist_ok=True)
    site = venv_site_packages()
    for name in sorted(os.listdir(site)):
        if name.split("-")[0].split(".")[0] in ("pyproj", "__editable__", "_distutils_hack", "__pycache__") \
                or name.endswith(".pth"):
            continue
        link = os.path.join(folder, name)
        if not os.path.lexists(link):
            os.symlink(os.path.join(site, name), link)
    return folder


@dataclass
class Installed:
    root: str
    plugins: str
    env: dict

    def run(self, *args, env: dict | None = None, timeout: float = RUN_TIMEOUT) -> subprocess.CompletedProcess:
        return subprocess.run([QGIS_PROCESS, *args], capture_output=True, text=True, timeout=timeout,
                              env=env or self.env, cwd=self.root)

    def env_with(self, **changes) -> dict:
        env = dict(self.env)
        for key, value in changes.items():
            if value is None:
                env.pop(key, None)
            else:
                env[key] = value
        return env


def install(root: str) -> Installed:
    """Build dist/rivercover.zip into root, unzip it as QGIS's "Install from ZIP" would, enable it."""
    zip_path = os.path.join(root, "dist", "rivercover.zip")
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "package_plugin.py"), zip_path], check=True,
                   capture_output=True, timeout=60)
    plugins = os.path.join(root, "plugins")
    with zipfile.ZipFile(zip_path) as zf:
        zf.extractall(plugins)
    home, runtime = os.path.join(root, "home"), os.path.join(root, "xdg-runtime")
    os.makedirs(home, exist_ok=True)
    os.makedirs(runtime, mode=0o700, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("QGIS", "PYTHON"))}
    env.update(HOME=home, XDG_RUNTIME_DIR=runtime, QT_QPA_PLATFORM="offscreen", QGIS_PLUGINPATH=plugins,
               PYTHONPATH=qgis_pythonpath(os.path.join(root, "qgis-pythonpath")), PYTHONDONTWRITEBYTECODE="1")
    installed = Installed(root=root, plugins=plugins, env=env)
    out = installed.run("plugins", "enable", "rivercover")
    assert out.returncode == 0 and "Enabled rivercover" in out.stdout, out.stdout + out.stderr
    return installed
