"""Bench rows measured each in a fresh Python process, so that a row's peak memory is its own.

A script runs itself with `--case ARG ARG` (row_in_fresh_process) and, called so, prints the row as
one JSON line (serve_row)."""
from __future__ import annotations

import json
import os
import subprocess
import sys


def row_in_fresh_process(script: str, *args: str) -> dict:
    """The row `script --case ARGS` prints, or {"error": its last line of stderr}."""
    proc = subprocess.run([sys.executable, script, "--case", *args], capture_output=True, text=True)
    if proc.returncode != 0:
        return {"error": (proc.stderr.strip().splitlines() or ["failed"])[-1]}
    return json.loads(proc.stdout.strip().splitlines()[-1])


def serve_row(run_case) -> bool:
    """Called as `script --case A B`: print run_case(A, B) as JSON and say so."""
    if len(sys.argv) > 3 and sys.argv[1] == "--case":
        print(json.dumps(run_case(sys.argv[2], sys.argv[3])))
        return True
    return False


def rivers_missing(rivers: str, script: str) -> bool:
    """The real rivers are not there: say the script is skipped."""
    if os.path.exists(os.path.join(rivers, "cases.json")):
        return False
    print(f"{os.path.basename(script)}: no river data at {rivers}; skipped")
    return True


def served_or_skipped(run_case, rivers: str, script: str) -> bool:
    """The script has nothing more to do: it was called to serve one row, or the real rivers are missing."""
    return serve_row(run_case) or rivers_missing(rivers, script)


def print_table_head(title: str, columns: list[str], text_columns: int = 1) -> None:
    """A markdown table's title and header; the first `text_columns` columns are text, the rest numbers."""
    print(f"{title}\n")
    print("| " + " | ".join(columns) + " |")
    print("|" + "---|" * text_columns + "---:|" * (len(columns) - text_columns))
