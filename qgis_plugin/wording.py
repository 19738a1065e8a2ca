"""The QGIS face's words: a parameter is named as the dialog shows it, never by its command-line flag.

The core's messages and help texts name options by their flags (`--fence-vertices 3 cannot hold ...`,
`-o x.docx: unknown format`, `... or let --sensor set it`). `in_dialog_terms` is the one place where
the plugin turns every flag into the parameter's label and QGIS name (`“Fence vertices per mission”
(FENCE_VERTICES) 3 cannot hold ...`): every message an algorithm raises, every check's message, every
parameter's tooltip and help goes through it. Standard library only.
"""
from __future__ import annotations

import re
from functools import lru_cache

# a flag as the core writes it: --name-with-dashes, or -o; not a dash inside a word or a negative number
FLAG = re.compile(r"(?<![\w-])(--[a-z][a-z0-9]*(?:-[a-z0-9]+)*|-o)(?![\w-])")
METAVAR = re.compile(r" (?:[A-Z][A-Z0-9]*(?:[/,][A-Z0-9]+)*)(?![\w'])")  # M, N, LON,LAT, M/S after a flag
# CLI words with no parameter behind them: what they are in QGIS
CLI_ONLY_WORDS = {"--quiet": "the quiet mode", "--json": "the JSON summary", "--version": "the version"}


def term(option) -> str:
    """How a message names an option: its dialog label in quotes, and its QGIS name for scripts."""
    label = option.label or option.help
    return f"“{label}”" if option.cli_only else f"“{label}” ({option.qgis})"


@lru_cache(maxsize=None)
def _every_table() -> tuple:
    from rivercover_core import options

    tables = [v for v in vars(options).values() if isinstance(v, tuple) and v and isinstance(v[0], options.Option)]
    singles = [v for v in vars(options).values() if isinstance(v, options.Option)]
    return tuple(o for table in tables for o in table) + tuple(singles)


def flag_table(options=()) -> dict:
    """flag -> Option: the algorithm's own `options` first, then every option table's."""
    table = {}
    for option in _every_table():
        for flag in option.flags:
            table.setdefault(flag, option)
    for option in options:
        for flag in option.flags:
            table[flag] = option
    return table


def in_dialog_terms(text: str, options=()) -> str:
    """`text` with every command-line flag replaced by the parameter's term (its metavar after it dropped:
    `--spacing M` -> `“Line spacing” (SPACING)`); `options`: the algorithm's own table, whose labels win."""
    if not text or "-" not in text:
        return text
    table = flag_table(tuple(options))

    def name(match: re.Match) -> str:
        flag = match.group(1)
        option = table.get(flag)
        if option is None:
            return CLI_ONLY_WORDS.get(flag, f"“{flag.lstrip('-').replace('-', ' ')}”")
        return term(option)

    out, at = [], 0
    for match in FLAG.finditer(text):
        out.append(text[at:match.start()])
        out.append(name(match))
        at = match.end()
        placeholder = METAVAR.match(text, at)  # `--depth D`: the command line's placeholder for the value
        if placeholder and match.group(1) in table:
            at = placeholder.end()
    out.append(text[at:])
    return "".join(out)


def must_be(option) -> str:
    """What a value of the option must be, in words (for QGIS's own refusals of a value)."""
    from rivercover_core import options as o

    if option.must:
        return option.must
    if option.kind in (o.FLOAT, o.INT):
        bounds = []
        if option.minimum is not None:
            bounds.append(f"{'above' if option.above else 'at least'} {option.minimum:g}")
        if option.maximum is not None:
            bounds.append(f"at most {option.maximum:g}")
        unit = f" {option.unit}" if option.unit and option.unit != "1" and bounds else ""
        return f"a {'whole number' if option.kind == o.INT else 'number'} {' and '.join(bounds)}{unit}".strip()
    if option.kind == o.CHOICE:
        return "one of " + ", ".join(option.choice_labels or option.choices)
    if option.kind in (o.POINT, o.POINTS):
        return "a point on the river: pick it on the map, or type 'x,y [CRS]' (e.g. '-80.66,33.77 [EPSG:4326]')"
    if option.kind == o.FILE:
        return "an existing file" + (f" ({', '.join(option.extensions)})" if option.extensions else "")
    return "a valid value"
