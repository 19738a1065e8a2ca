"""The parameters of the algorithms that read what the vehicle logged (.tlog, .bin, sounding CSV), from
rivercover_core.options.LOG_READING, and read_log's keywords from their values."""
from __future__ import annotations

from ..parameters import add_parameters, values_of


def add_log_parameters(alg, with_depth: bool = True) -> None:
    """LOG and how to read it (with_depth: also the rangefinder options), for an algorithm whose table lacks them."""
    from rivercover_core.options import LOG_READING, LOG_TRACK

    add_parameters(alg, LOG_READING if with_depth else LOG_TRACK)


def log_options(alg, parameters, context) -> dict:
    """Keyword arguments of rivercover_core.survey.logs.read_log from the log parameters the algorithm has."""
    from rivercover_core.options import LOG_READING
    from rivercover_core.survey.logs import log_options_of

    names = {p.name() for p in alg.parameterDefinitions()}
    return log_options_of(values_of(alg, [o for o in LOG_READING if o.qgis in names], parameters, context))
