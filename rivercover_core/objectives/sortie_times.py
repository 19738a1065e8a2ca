"""Sorties in a tide (or a current field over time): each sortie timed by the simulator in time (timed.py)
from the moment it leaves.

The sorties are flown back to back in the order of the split: the first leaves at the survey's start (the
summary's start_time), each next one when the one before is back (no time is counted for a battery change or
a carry by land). A sortie that would end after the tide series ends is refused in one line saying until
when the sorties need the series.
"""
from __future__ import annotations

import os

import numpy as np

from ..errors import RiverCoverError
from ..model.tide import hours, iso, parse_time
from .timed import Route


def timing_series(current) -> tuple[float, str] | None:
    """(the last time, what it is) of what times a current: a tide's series or a current field; None if steady."""
    stream = getattr(current, "stream", None)
    if stream is not None:
        return stream.last, f"the tide series {os.path.basename(stream.source or '')}".rstrip()
    if hasattr(current, "last_time"):
        return current.last_time, f"the current field {os.path.basename(current.source.rstrip(os.sep))}"
    return None


def sortie_times(split, current, vehicle, start_time: str | None) -> list[dict]:
    """Per sortie: start_time, end_time and tide_time_s under the tide or current field (and the shallow lines
    it drives over too little water, with a level); [] under a steady current."""
    series = timing_series(current)
    if series is None or start_time is None or not split.sorties:
        return []
    last, what = series
    first = t = parse_time(start_time)
    out = []
    for k, sortie in enumerate(split.sorties):
        route = Route.of(sortie.plan, current, vehicle)
        total = float(route.simulation(t).total_time) if t <= last else float(sortie.time_s)
        end = t + (total if np.isfinite(total) else sortie.time_s)
        if end > last + 1e-6:
            needed = end + float(sum(s.time_s for s in split.sorties[k + 1:]))
            raise RiverCoverError(
                f"sortie {k + 1:02d} of {len(split.sorties)} ends at {iso(end)}, after {what} ends "
                f"({iso(last)}): flown back to back from "
                f"{iso(first)} the sorties need the series until about {iso(needed)} ({hours(needed - first)}); give a "
                f"longer series or an earlier start")
        entry = {"start_time": iso(t), "end_time": iso(end),
                 "tide_time_s": round(total, 1) if np.isfinite(total) else None}
        shallows = route.shallows_report(t)
        if shallows is not None and shallows["too_shallow_legs"]:
            entry["too_shallow_legs"] = shallows["too_shallow_legs"]
        if np.isfinite(total) and total > split.settings.endurance_s:
            entry["over_endurance_s"] = round(total - split.settings.endurance_s, 1)
        out.append(entry)
        t = end
    return out
