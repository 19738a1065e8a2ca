"""The saved plans of the real reaches are the ones recorded in tests/data (see plan_fingerprints.py)."""
import json

import pytest

from plan_fingerprints import (METHODS, PORTABLE_LEGS, PORTABLE_LENGTH, REACHES, REFERENCE, fingerprint,
                               floating_point_platform)
from conftest import plan_of


@pytest.mark.parametrize("reach", REACHES)
@pytest.mark.parametrize("method", METHODS)
def test_plan_is_the_recorded_one(reach, method):
    reference = json.load(open(REFERENCE))
    recorded = reference[f"{reach}/{method}"]
    now = fingerprint(plan_of(reach, method))
    if reference["platform"] != floating_point_platform():  # other floating point: the same plan, not the same bits
        assert now["legs"] == pytest.approx(recorded["legs"], rel=PORTABLE_LEGS)
        assert now["length_m"] == pytest.approx(recorded["length_m"], rel=PORTABLE_LENGTH)
        return
    assert now["legs"] == recorded["legs"]
    assert now["length_m"] == pytest.approx(recorded["length_m"], abs=1e-6)
    assert now["sha256"] == recorded["sha256"], "same length, other vertices or labels"


def test_the_portable_comparison_tells_a_changed_plan():
    """What the other machines check is still a check: a plan with another pass count fails it."""
    reference = json.load(open(REFERENCE))
    lcover, optimal = reference["congaree_long/lcover"], reference["congaree_long/optimal"]
    assert abs(lcover["length_m"] - optimal["length_m"]) > PORTABLE_LENGTH * lcover["length_m"]
