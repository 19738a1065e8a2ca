"""The saved plans of the real reaches are the ones recorded in tests/data (see plan_fingerprints.py)."""
import json

import pytest

from plan_fingerprints import METHODS, REACHES, REFERENCE, fingerprint
from conftest import plan_of


@pytest.mark.parametrize("reach", REACHES)
@pytest.mark.parametrize("method", METHODS)
def test_plan_is_the_recorded_one(reach, method):
    recorded = json.load(open(REFERENCE))[f"{reach}/{method}"]
    now = fingerprint(plan_of(reach, method))
    assert now["legs"] == recorded["legs"]
    assert now["length_m"] == pytest.approx(recorded["length_m"], abs=1e-6)
    assert now["sha256"] == recorded["sha256"], "same length, other vertices or labels"
