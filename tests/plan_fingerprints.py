"""Fingerprints of the saved plans of the real reaches: a refactor must leave every plan the same.

    python tests/plan_fingerprints.py write     # after a change that is meant to alter plans (say why)

A fingerprint is the SHA-256 of every leg's labels and of its vertices rounded to 1e-6 m, with the
path length beside it to show how far a changed plan moved. Plans are the same to the bit only on the
floating point they were recorded with: another CPU (its OpenBLAS and OpenCV kernels, its SIMD paths)
moves them by millimetres to metres (measured: an AMD EPYC against the recording machine, every method
on every reach, 2 Z-cover legs more or fewer, up to 10.8 m of 174 km), so the file keeps the recording
machine's `platform` and elsewhere the test compares legs and length within PORTABLE_* only.
"""
from __future__ import annotations

import hashlib
import json
import os
import platform
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "data", "plan_fingerprints.json")
REACHES = ("congaree_long", "jurua_2017_30km", "tarauaca_2017_20km")
METHODS = ("zcover", "tcover", "lcover", "mcover", "lmcover", "optimal")


PORTABLE_LEGS = 0.1  # share of the legs a plan may gain or lose on another machine
PORTABLE_LENGTH = 1e-3  # share of its length


def floating_point_platform() -> str:
    """What decides the plans' last bits: the CPU (model and flags) and the numeric libraries' versions."""
    import cv2
    import numpy
    import scipy
    import shapely

    cpu = platform.processor()
    if os.path.exists("/proc/cpuinfo"):
        fields = {}
        for line in open("/proc/cpuinfo"):
            key, _, value = line.partition(":")
            fields.setdefault(key.strip(), value.strip())
        cpu = " ".join(fields.get(k, "") for k in ("vendor_id", "cpu family", "model", "model name"))
        cpu += " " + hashlib.sha256(fields.get("flags", "").encode()).hexdigest()[:12]
    libraries = f"numpy {numpy.__version__} scipy {scipy.__version__} shapely {shapely.__version__} " \
                f"GEOS {shapely.geos_version_string} OpenCV {cv2.__version__}"
    return f"{platform.machine()} {cpu}; {libraries}"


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
        json.dump({"platform": floating_point_platform(), **current_fingerprints()}, f, indent=1, sort_keys=True)
        f.write("\n")
    print(f"wrote {REFERENCE}")
