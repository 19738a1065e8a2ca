"""The RiverCover Processing algorithms, one per module, each thin over the core."""
from __future__ import annotations

from .channel import ChannelAlgorithm
from .depthmap import DepthMapAlgorithm
from .exportmission import ExportMissionAlgorithm
from .importlog import ImportLogAlgorithm
from .plan import PlanAlgorithm
from .report import ReportAlgorithm
from .resume import ResumeAlgorithm
from .simulate import SimulateAlgorithm
from .uploadmission import UploadMissionAlgorithm
from .watermask import WaterMaskAlgorithm

ALGORITHMS = [WaterMaskAlgorithm, ChannelAlgorithm, PlanAlgorithm, ExportMissionAlgorithm, UploadMissionAlgorithm,
              SimulateAlgorithm, ImportLogAlgorithm, ReportAlgorithm, ResumeAlgorithm, DepthMapAlgorithm]


def algorithm_classes() -> list:
    """The algorithms, with the core they are built from imported first (the zip's vendored copy)."""
    from .. import bootstrap

    try:
        bootstrap.import_core()
    except Exception:  # reported by bootstrap.dependency_problem; the algorithms still load, and refuse to run
        pass
    return list(ALGORITHMS)
