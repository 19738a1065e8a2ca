"""The stages of rivercover_core import only the stages below them, and no module of the core or the plugin
imports itself round a circle: read from the code's own import statements (ast, lazy imports inside functions included), so a
new upward import or circle fails here, naming the file and what it imports."""
from __future__ import annotations

import ast
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORE = "rivercover_core"

# The allowed order, lowest first: a module may import its own stage and any stage before it. Why this order:
# errors is what every stage raises; option_type, options, fileio, progress and threads are the base every
# stage uses (what an option is and the options declared once, atomic writes, progress callbacks, the worker
# pool); geo reads rasters and vectors; model builds the channel, currents, vehicle and sensors on geo; objectives time and measure a
# plan (simulate, swath, holidays) with the model; coverage plans lines that objectives time; mission writes
# and uploads those plans; views draws rivers and plans (geo only) and sits below survey because
# survey.report draws its figures with views.render; pipeline runs them all; cli and the QGIS plugin are
# the two faces over pipeline, the plugin above everything.
LAYERS = ("errors", "option_type options fileio progress threads " + CORE, "geo", "model", "objectives", "coverage", "mission",
          "views", "survey", "pipeline", "cli", "qgis_plugin")
RANK = {stage: rank for rank, names in enumerate(LAYERS) for stage in names.split()}


def modules_under(root: str, packages=(CORE, "qgis_plugin")) -> dict[str, str]:
    """Dotted module name -> file of every .py file of these packages (a package is its __init__)."""
    out = {}
    for package in packages:
        for folder, _, files in os.walk(os.path.join(root, package)):
            for name in files:
                if name.endswith(".py"):
                    path = os.path.join(folder, name)
                    dotted = os.path.relpath(path, root)[:-3].replace(os.sep, ".")
                    out[dotted.removesuffix(".__init__")] = path
    return out


def imports_of(modules: dict[str, str]) -> set[tuple[str, str]]:
    """(importer, imported) pairs between these modules, from every import statement of each file."""
    edges = set()
    for module, path in modules.items():
        package = module if path.endswith("__init__.py") else module.rpartition(".")[0]
        for node in ast.walk(ast.parse(open(path, encoding="utf-8").read(), path)):
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = package.split(".")[:len(package.split(".")) - node.level + 1] if node.level else []
                target = ".".join(base + ([node.module] if node.module else []))
                targets = [f"{target}.{alias.name}" for alias in node.names]  # a submodule, or a name in target
                targets = [t if t in modules else target for t in targets]
            else:
                continue
            for target in targets:
                while target and target not in modules:  # a name inside a module: the module
                    target = target.rpartition(".")[0]
                if target and target != module:
                    edges.add((module, target))
    return edges


def stage_of(module: str) -> str:
    """The stage a module belongs to: qgis_plugin, or the folder (or base module) under rivercover_core."""
    parts = module.split(".")
    return parts[0] if parts[0] != CORE else (parts[1] if len(parts) > 1 else CORE)


def upward_imports(edges) -> list[str]:
    return sorted(f"{a} imports {b} ({stage_of(a)} is below {stage_of(b)})" for a, b in edges
                  if RANK[stage_of(a)] < RANK[stage_of(b)])


def import_circles(edges) -> list[list[str]]:
    """The strongly connected groups of more than one module (Tarjan, iterative)."""
    graph: dict[str, list[str]] = {}
    for a, b in sorted(edges):
        graph.setdefault(a, []).append(b)
        graph.setdefault(b, [])
    index, low, on_stack, stack, circles = {}, {}, set(), [], []
    for start in graph:
        if start in index:
            continue
        work = [(start, iter(graph[start]))]
        index[start] = low[start] = len(index)
        stack.append(start), on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    group = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        group.append(member)
                        if member == node:
                            break
                    if len(group) > 1:
                        circles.append(sorted(group))
            elif child not in index:
                index[child] = low[child] = len(index)
                stack.append(child), on_stack.add(child)
                work.append((child, iter(graph[child])))
            elif child in on_stack:
                low[node] = min(low[node], index[child])
    return sorted(circles)


@pytest.fixture(scope="module")
def code_edges():
    return imports_of(modules_under(ROOT))


def test_every_stage_has_its_place_in_the_order():
    stages = {stage_of(m) for m in modules_under(ROOT)}
    assert stages - set(RANK) == set(), "a new stage folder: give it its place in LAYERS"
    assert {"geo", "coverage", "mission", "qgis_plugin"} <= stages


def test_no_module_imports_a_stage_above_it(code_edges):
    assert len(code_edges) > 300  # the scan sees the code's imports (about 500 between modules)
    assert upward_imports(code_edges) == []


def test_no_import_circle_in_the_core_or_the_plugin(code_edges):
    """(The plugin's last circle was algorithms.plan <-> plan_results: which written files are missions is the
    core's knowledge, mission.output.mission_paths.)"""
    assert import_circles(code_edges) == []


def write_tree(root, files: dict[str, str]) -> None:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def test_an_upward_import_and_a_circle_are_found(tmp_path):
    """The checks on a fake tree: geo importing coverage (relative, inside a function) is upward, and two
    modules of one stage importing each other are a circle; the same tree without them passes."""
    files = {f"{CORE}/__init__.py": "from .errors import RiverCoverError\n", f"{CORE}/errors.py": "",
             f"{CORE}/geo/__init__.py": "", f"{CORE}/geo/river.py": "from .vectors import read\n",
             f"{CORE}/geo/vectors.py": "import numpy\n",
             f"{CORE}/coverage/__init__.py": "", f"{CORE}/coverage/plan.py": "from ..geo import river\n",
             "qgis_plugin/__init__.py": "from rivercover_core.coverage.plan import Plan\n"}
    write_tree(tmp_path, files)
    clean = imports_of(modules_under(str(tmp_path)))
    assert (f"{CORE}.coverage.plan", f"{CORE}.geo.river") in clean and ("qgis_plugin", f"{CORE}.coverage.plan") in clean
    assert upward_imports(clean) == [] and import_circles(clean) == []
    write_tree(tmp_path, {f"{CORE}/geo/river.py": "def f():\n    from ..coverage.plan import Plan\n"})
    broken = imports_of(modules_under(str(tmp_path)))
    assert upward_imports(broken) == [f"{CORE}.geo.river imports {CORE}.coverage.plan (geo is below coverage)"]
    assert import_circles(broken) == [[f"{CORE}.coverage.plan", f"{CORE}.geo.river"]]
    write_tree(tmp_path, {f"{CORE}/geo/river.py": "from .vectors import read\n",
                          f"{CORE}/geo/vectors.py": "from rivercover_core.geo import river\n"})
    assert upward_imports(imports_of(modules_under(str(tmp_path)))) == []
    assert import_circles(imports_of(modules_under(str(tmp_path)))) == [[f"{CORE}.geo.river", f"{CORE}.geo.vectors"]]
