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


def plugin_profile(tmp_path, processing: bool = False):
    """A QGIS profiles folder whose default profile enables the plugin (and QGIS's Processing plugin when
    asked) and skips the version check and tips."""
    profiles = tmp_path / "profiles"
    ini = profiles / "profiles" / "default" / "QGIS" / "QGIS3.ini"
    ini.parent.mkdir(parents=True)
    ini.write_text("[PythonPlugins]\nrivercover=true\n" + ("processing=true\n" if processing else "")
                   + "\n[qgis]\ncheckVersion=false\nshowTips322=false\n")
    return profiles


def run_desktop(profiles, script, env: dict, out_json, cwd, timeout: float, screen: str = "1600x1000") -> dict:
    """QGIS desktop under Xvfb running `script` at start-up; what the script wrote to `out_json`."""
    import json

    cmd = ["xvfb-run", "-a", "-s", f"-screen 0 {screen}x24", "qgis", "--nologo", "--noversioncheck",
           "--profiles-path", str(profiles), "--code", str(script)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env, cwd=str(cwd))
    assert out_json.exists(), f"QGIS exited ({proc.returncode}) without running the startup script:\n" \
                              f"{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
    result = json.loads(out_json.read_text())
    assert "error" not in result, result["error"]
    return result
