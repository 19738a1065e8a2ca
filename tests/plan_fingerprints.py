"""Fingerprints of the saved plans of the real reaches: a refactor must leave every plan the same.

    python tests/plan_fingerprints.py write     # after a change that is meant to alter plans (say why)

A fingerprint is the SHA-256 of every leg's labels and of its vertices rounded to 1e-6 m, with the
path length beside it to show how far a changed plan moved.
"""
from __future__ import annotations

import hashlib
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "data", "plan_fingerprints.json")
REACHES = ("congaree_long", "jurua_2017_30km", "tarauaca_2017_20km")
METHODS = ("zcover", "tcover", "lcover", "mcover", "lmcover", "optimal")


def fingerprint(plan) -> dict:
    digest = hashlib.sha256()
    for leg in plan.legs:
        labels = (leg.kind, leg.pass_id, leg.cluster, leg.direction, leg.bend)
        digest.update(repr(labels).encode())
        digest.update(np.round(np.asarray(leg.coords, float), 6).tobytes())
    return {"sha256": digest.hexdigest(), "legs": len(plan.legs), "length_m": round(plan.length, 6)}


def current_fingerprints() -> dict:
    sys.path.insert(0, HERE)
    from conftest import plan_of

    return {f"{reach}/{method}": fingerprint(plan_of(reach, method)) for reach in REACHES for method in METHODS}


if __name__ == "__main__" and sys.argv[1:] == ["write"]:
    with open(REFERENCE, "w") as f:
        json.dump(current_fingerprints(), f, indent=1, sort_keys=True)
        f.write("\n")
    print(f"wrote {REFERENCE}")
