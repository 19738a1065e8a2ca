"""The RiverCover Processing algorithms, one per module, each thin over the core."""
from __future__ import annotations

from .channel import ChannelAlgorithm
from .depthmap import DepthMapAlgorithm
from .exportmission import ExportMissionAlgorithm
from .importlog import ImportLogAlgorithm
from .plan import PlanAlgorithm
from .report import ReportAlgorithm
from .simulate import SimulateAlgorithm
from .uploadmission import UploadMissionAlgorithm
from .waterimage import WaterImageAlgorithm
from .watermask import WaterMaskAlgorithm

ALGORITHMS = [WaterMaskAlgorithm, WaterImageAlgorithm, ChannelAlgorithm, PlanAlgorithm, ExportMissionAlgorithm, UploadMissionAlgorithm,
              SimulateAlgorithm, ImportLogAlgorithm, ReportAlgorithm, DepthMapAlgorithm]


def algorithm_classes() -> list:
    return list(ALGORITHMS)
