"""The command-line examples of the README and the docs/ pages run as written from a clone, on the
bundled sample reaches (the README's first, then the pages in name order, in one shell)."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT

RUNNABLE = ("R=", "rivercover channel", "rivercover plan", "rivercover export", "rivercover simulate")


PLACEHOLDER = re.compile(r"\b(WATER|LON,LAT|OUT\.EXT|M)\b")  # a synopsis line, not an example


def documentation_pages() -> list[str]:
    docs = os.path.join(ROOT, "docs")
    return [os.path.join(ROOT, "README.md"), *sorted(os.path.join(docs, n) for n in os.listdir(docs) if n.endswith(".md"))]


def readme_commands() -> list[str]:
    """The runnable lines of the sh blocks, continuations joined and [optional] parts left out."""
    lines = []
    for page in documentation_pages():
        text = open(page, encoding="utf-8").read()
        for block in re.findall(r"```sh\n(.*?)```", text, re.S):
            for line in block.replace("\\\n", " ").splitlines():
                line = re.sub(r"\s+#.*$", "", re.sub(r"\[[^\]]*\]", "", line)).strip()
                if (line.startswith(RUNNABLE) and "..." not in line and "jurua" not in line
                        and not PLACEHOLDER.search(line)):
                    lines.append(line)
    return lines


def test_the_readme_names_the_bundled_samples():
    commands = readme_commands()
    assert commands[0] == "R=resources/samples"
    assert any(c.startswith("rivercover plan $R/tarauaca_2017_20km.geojson") for c in commands)
    samples = json.load(open(os.path.join(ROOT, "resources", "samples", "samples.json")))
    for case in samples.values():
        assert os.path.exists(os.path.join(ROOT, "resources", "samples", case["file"]))


@pytest.mark.slow
def test_readme_commands_run_as_written(tmp_path):
    env = dict(os.environ, PATH=os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"])
    script = "\n".join(["set -e", *[c.replace("R=resources/samples", f"R={ROOT}/resources/samples")
                                    for c in readme_commands()]])
    out = subprocess.run(["bash", "-c", script], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-2000:]
    for name in ("channel.geojson", "channel.png", "mission.waypoints", "plan.png", "plan.geojson", "lines.lnw"):
        assert (tmp_path / name).exists() or any(tmp_path.glob(name.replace(".", "_01."))), name
    summaries = [json.loads(chunk) for chunk in re.findall(r"^\{.*?^\}", out.stdout, re.S | re.M)]
    plans = [s for s in summaries if s.get("method") == "optimal" and "path_length_m" in s]
    assert plans and all(s["on_land_m"] == 0 and s["coverage"] > 0.96 for s in plans)


def test_the_readme_is_a_five_minute_read_and_links_every_docs_page():
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    assert len(text.splitlines()) < 250
    linked = set(re.findall(r"\]\((docs/[\w-]+\.md)\)", text))
    pages = {os.path.relpath(p, ROOT) for p in documentation_pages()[1:]}
    assert linked == pages
    for image in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text):
        assert os.path.exists(os.path.join(ROOT, image)), image
