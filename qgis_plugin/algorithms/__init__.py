"""The RiverCover Processing algorithms, one per module, each thin over the core."""
from __future__ import annotations

from .channel import ChannelAlgorithm
from .depthmap import DepthMapAlgorithm
from .exportmission import ExportMissionAlgorithm
from .importlog import ImportLogAlgorithm
from .infill import InfillAlgorithm
from .plan import PlanAlgorithm
from .qa import QAAlgorithm
from .report import ReportAlgorithm
from .resume import ResumeAlgorithm
from .simulate import SimulateAlgorithm
from .uploadmission import UploadMissionAlgorithm
from .waterimage import WaterImageAlgorithm
from .watermask import WaterMaskAlgorithm

ALGORITHMS = [WaterMaskAlgorithm, WaterImageAlgorithm, ChannelAlgorithm, PlanAlgorithm, ExportMissionAlgorithm,
              UploadMissionAlgorithm, SimulateAlgorithm, ImportLogAlgorithm, ReportAlgorithm, ResumeAlgorithm,
              DepthMapAlgorithm, QAAlgorithm, InfillAlgorithm]


def algorithm_classes() -> list:
    """The algorithms, with the core they are built from imported first (the zip's vendored copy)."""
    from .. import bootstrap

    try:
        bootstrap.import_core()
    except Exception:  # reported by bootstrap.dependency_problem; the algorithms still load, and refuse to run
        pass
    return list(ALGORITHMS)
