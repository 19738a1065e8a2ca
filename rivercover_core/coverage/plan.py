"""The plan's types moved to model/plan.py (issue 27: objectives time plans, so the types sit below them).
This name stays only for code written before the move on the branches worked on beside it (qgis_plugin,
survey QA); import rivercover_core.model.plan."""
from ..model.plan import *  # noqa: F401,F403
