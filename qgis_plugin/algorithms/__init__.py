"""The RiverCover Processing algorithms, one per module.

The survey-side algorithms wrap core modules that arrived after the planner (simulate, logs, report,
bathymetry); each is offered only when the core it wraps is present in this build.
"""
from __future__ import annotations

import importlib.util

from .channel import ChannelAlgorithm
from .exportmission import ExportMissionAlgorithm
from .plan import PlanAlgorithm
from .uploadmission import UploadMissionAlgorithm
from .watermask import WaterMaskAlgorithm

ALGORITHMS = [WaterMaskAlgorithm, ChannelAlgorithm, PlanAlgorithm, ExportMissionAlgorithm, UploadMissionAlgorithm]

# (algorithm module, class name, core modules it needs)
OPTIONAL = (
    ("simulate", "SimulateAlgorithm", ("simulate", "currents", "vehicle")),
    ("importlog", "ImportLogAlgorithm", ("logs",)),
    ("report", "ReportAlgorithm", ("logs", "report")),
    ("depthmap", "DepthMapAlgorithm", ("logs", "bathymetry")),
)


def _core_has(module: str) -> bool:
    try:
        return importlib.util.find_spec(f"rivercover_core.{module}") is not None
    except (ImportError, ValueError):
        return False


def algorithm_classes() -> list:
    """Every algorithm class, with the optional ones whose core modules exist in this build."""
    from .. import bootstrap

    classes = list(ALGORITHMS)
    try:
        bootstrap.import_core()
    except Exception:  # reported by bootstrap.dependency_problem
        return classes
    for module, name, needs in OPTIONAL:
        if all(_core_has(m) for m in needs):
            classes.append(getattr(importlib.import_module(f".{module}", __name__), name))
    return classes
