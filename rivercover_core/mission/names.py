"""Names of the plan's lines, unique within a plan, the same in every format (GPX, HYPACK, KML).

HYPACK names its raw data files after the planned line, and GIS tools key features by name, so no
two lines may share one. A survey pass is `P024` (its pass number); a pass driven in several pieces
(broken by islands or the clearance) is `P024_a`, `P024_b`, ...; a survey leg without a pass number
is `L` and its order among the survey legs (`L001`). Every other kind is its kind and its order among the
legs of that kind: `TRANSIT_001`, and `TIE_001` for tie lines.
"""
from __future__ import annotations

from collections import Counter, defaultdict
from typing import Sequence

from ..coverage.plan import SURVEY, Leg

NUMBER_DIGITS = 3


def _piece_suffix(index: int) -> str:
    """a, b, ..., z, aa, ab, ...: the index-th piece (from 0) of a pass driven in pieces."""
    letters = ""
    index += 1
    while index:
        index, rest = divmod(index - 1, 26)
        letters = chr(ord("a") + rest) + letters
    return letters


def _number(value: int, count: int) -> str:
    return f"{value:0{max(NUMBER_DIGITS, len(str(count)))}d}"


def leg_names(legs: Sequence[Leg]) -> list[str]:
    """One unique name per leg, in order (see the module's docstring)."""
    pieces = Counter(leg.pass_id for leg in legs if leg.kind == SURVEY and leg.pass_id is not None)
    widest = max([*pieces, len(legs)], default=0)
    seen_pieces: Counter = Counter()
    per_kind: defaultdict = defaultdict(int)
    names = []
    for leg in legs:
        per_kind[leg.kind] += 1
        if leg.kind != SURVEY:
            names.append(f"{leg.kind.upper()}_{_number(per_kind[leg.kind], len(legs))}")
        elif leg.pass_id is None:
            names.append(f"L{_number(per_kind[leg.kind], widest)}")
        else:
            name = f"P{_number(leg.pass_id, widest)}"
            if pieces[leg.pass_id] > 1:
                name += "_" + _piece_suffix(seen_pieces[leg.pass_id])
                seen_pieces[leg.pass_id] += 1
            names.append(name)
    return names
