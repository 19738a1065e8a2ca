"""Names of the plan's lines, unique within a plan, the same in every format (LNW, GPX, KML, GeoJSON,
CSV and the QGIS layers): the one place a line gets its name.

HYPACK names its raw data files after the planned line, and GIS tools key features by name, so no
two lines may share one. A survey pass is `P024` (its pass number); a pass driven in several pieces
(broken by islands or the clearance) is `P024_a`, `P024_b`, ...; a survey leg without a pass number
is `L` and its order among the survey legs (`L001`). A tie line is `TIE_` and its tie number, its own
series numbered from the upstream end (`TIE_001` the most upstream; ties.py), so the same tie keeps
its name in every sortie and mission part; ties without a number (built by hand) follow the highest
number in driving order. Every other kind is its kind and its order among the legs of that kind:
`TRANSIT_001`.
"""
from __future__ import annotations

from collections import Counter, defaultdict
from typing import Sequence

from ..model.plan import SURVEY, TIE, Leg

NUMBER_DIGITS = 3


def _piece_suffix(index: int) -> str:
    """a, b, ..., z, aa, ab, ...: the index-th piece (from 0) of a line driven in pieces."""
    letters = ""
    index += 1
    while index:
        index, rest = divmod(index - 1, 26)
        letters = chr(ord("a") + rest) + letters
    return letters


def _number(value: int, count: int) -> str:
    return f"{value:0{max(NUMBER_DIGITS, len(str(count)))}d}"


def tie_numbers(legs: Sequence[Leg]) -> list[int | None]:
    """Each leg's tie number (None for other kinds); unnumbered ties after the highest, in order."""
    highest = max((leg.tie for leg in legs if leg.kind == TIE and leg.tie is not None), default=0)
    out = []
    for leg in legs:
        if leg.kind == TIE and leg.tie is None:
            highest += 1
            out.append(highest)
        else:
            out.append(leg.tie if leg.kind == TIE else None)
    return out


def leg_names(legs: Sequence[Leg]) -> list[str]:
    """One unique name per leg, in order (see the module's docstring)."""
    ties = tie_numbers(legs)
    # a line's number and its series: P for passes, TIE_ for ties; a number repeated is a line in pieces
    numbered = [("P", leg.pass_id) if leg.kind == SURVEY and leg.pass_id is not None
                else ("TIE_", tie) if tie is not None else None for leg, tie in zip(legs, ties)]
    pieces = Counter(key for key in numbered if key is not None)
    widest = max([*(number for _, number in pieces), len(legs)], default=0)
    seen_pieces: Counter = Counter()
    per_kind: defaultdict = defaultdict(int)
    names = []
    for leg, key in zip(legs, numbered):
        per_kind[leg.kind] += 1
        if key is not None:
            name = f"{key[0]}{_number(key[1], widest)}"
            if pieces[key] > 1:
                name += "_" + _piece_suffix(seen_pieces[key])
                seen_pieces[key] += 1
            names.append(name)
        elif leg.kind == SURVEY:
            names.append(f"L{_number(per_kind[leg.kind], widest)}")
        else:
            names.append(f"{leg.kind.upper()}_{_number(per_kind[leg.kind], len(legs))}")
    return names


def leg_labels(legs: Sequence[Leg]) -> list[dict]:
    """Each leg's name and labels as every format writes them: name, kind, pass_id (survey passes only),
    tie (ties only, the number in its name), cluster, direction, bend."""
    return [{"name": name, **leg.attributes(), "tie": tie}
            for leg, name, tie in zip(legs, leg_names(legs), tie_numbers(legs))]
