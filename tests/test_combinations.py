"""Every combination of options a user can ask for either works or says why (issue 24): the pairwise covering
array of the plan's option table (tests/combinations.py) on the Congaree, the Tarauaca, the Jurua 30 km and a
synthetic river with islands, each run checked as users check it; `make fuzz` samples the whole product."""
from __future__ import annotations

import json
import os

import pytest

import combinations as space
from conftest import ARTIFACTS, MASK_REACH, SHARED_RIVERS, cases

OUTCOMES: list = []  # printed by conftest's terminal summary


@pytest.fixture(scope="session")
def reaches(tmp_path_factory):
    found = space.real_reaches(SHARED_RIVERS, cases()[MASK_REACH])  # "congaree": the stand-in without ../shared
    found["synth_islands"] = space.synth_reach(str(tmp_path_factory.mktemp("synth_islands")))
    return {name: space.with_landing(reach) for name, reach in found.items()}


PAIRWISE = space.pairwise(space.factors())


def run_and_check(combo, reaches, folder):
    reach = reaches[combo["reach"]]
    outcome = space.run(combo, reach, folder)
    OUTCOMES.append(outcome)
    if outcome.code == 2:
        space.check_exit_2(outcome, folder)
    else:
        assert outcome.code == 0, f"exit {outcome.code}: {outcome.message}"
        space.check_run(outcome, reach, folder)
    return outcome


@pytest.mark.parametrize("combo", PAIRWISE, ids=[space.label(c) for c in PAIRWISE])
def test_pairwise_combination_works_or_says_why(combo, reaches, tmp_path):
    run_and_check(combo, reaches, str(tmp_path / "out"))


REFUSED = [  # (what a user combines, what the one line must say)
    ({"method": "zcover", "passes": 4}, "--passes applies to lcover, mcover, lmcover, optimal, not zcover"),
    ({"method": "tcover", "passes": 4}, "--passes applies to lcover, mcover, lmcover, optimal, not tcover"),
    ({"sorties": "endurance", "endurance": 5}, "--endurance 5 min cannot reach the survey pass"),
    ({"extra": ["--tie-spacing", "300", "--tie-ratio", "10"]}, "give --tie-spacing or --tie-ratio, not both"),
    ({"extra": ["--sensor", "singlebeam", "--standard", "iho-1b"]}, "give the line spacing one way"),
    ({"extra": ["--fence-vertices", "3"]}, "--fence-vertices 3 cannot hold the fence of part 01"),
    ({"extra": ["--fence-bytes", "38"]}, "argument --fence-bytes: '38' must be a finite whole number >= 39"),
]


@pytest.mark.parametrize("change, message", REFUSED, ids=[m[:40] for _, m in REFUSED])
def test_a_combination_that_cannot_work_says_why_in_one_line(change, message, reaches, tmp_path):
    """What cannot be had, asked explicitly: exit 2, one line naming the option and the fix, nothing written."""
    from dataclasses import replace

    combo = {**PAIRWISE[0], "reach": "congaree", "method": "lcover", "spacing": "given", "ties": None, "passes": None,
             "sorties": None, "max_items": 655, "fence": True, "output": ".plan"}
    combo.update({k: v for k, v in change.items() if k in combo})
    reach = reaches["congaree"]
    if "endurance" in change:
        reach = replace(reach, endurance_min=change["endurance"])
    folder = str(tmp_path / "out")
    outcome = space.run(combo, reach, folder, extra=change.get("extra", []))
    if "--sensor" in change.get("extra", []):  # a sensor beside a given spacing
        assert outcome.code == 2
    space.check_exit_2(outcome, folder)
    assert message in outcome.message, outcome.message


def test_the_pairwise_array_covers_every_allowed_pair():
    factors = space.factors()
    names = list(factors)
    for a in range(len(names)):
        for b in range(a + 1, len(names)):
            for va in factors[names[a]]:
                for vb in factors[names[b]]:
                    if space.allowed({names[a]: va, names[b]: vb}):
                        assert any(c[names[a]] == va and c[names[b]] == vb for c in PAIRWISE), (names[a], va, names[b], vb)
    assert len(PAIRWISE) < 80  # about the product of the two largest factors, not the 36,000 of all


FUZZ = os.environ.get("RIVERCOVER_FUZZ") == "1"
FUZZ_COUNT = int(os.environ.get("RIVERCOVER_FUZZ_COMBINATIONS", "60"))
FUZZ_SEED = int(os.environ.get("RIVERCOVER_FUZZ_SEED", "0"))


@pytest.mark.skipif(not FUZZ, reason="make fuzz: a sample of the whole product of the options")
@pytest.mark.parametrize("k", range(FUZZ_COUNT) if FUZZ else [0])  # one skip, not FUZZ_COUNT, outside make fuzz
def test_sampled_combination_works_or_says_why(k, reaches, tmp_path):
    combo = space.sample(space.factors(), FUZZ_COUNT, FUZZ_SEED)[k]
    run_and_check(combo, reaches, str(tmp_path / "out"))


def write_outcomes() -> list[str]:
    """The matrix's counts, for the terminal summary and test-artifacts/combinations.json."""
    if not OUTCOMES:
        return []
    ok = [o for o in OUTCOMES if o.code == 0]
    refused = [o for o in OUTCOMES if o.code == 2]
    messages = {}
    for o in refused:
        key = o.message.replace("rivercover: error: ", "")
        messages.setdefault(key[:160], []).append(space.label(o.combo))
    seconds = sum(o.seconds for o in OUTCOMES)
    os.makedirs(ARTIFACTS, exist_ok=True)
    with open(os.path.join(ARTIFACTS, "combinations.json"), "w") as fh:
        json.dump({"runs": len(OUTCOMES), "exit_0": len(ok), "exit_2": len(refused), "seconds": round(seconds, 1),
                   "messages": messages,
                   "runs_detail": [{"combo": o.combo, "code": o.code, "seconds": round(o.seconds, 2),
                                    "message": o.message} for o in OUTCOMES]}, fh, indent=1)
    lines = [f"combinations: {len(OUTCOMES)} runs, {len(ok)} exit 0, {len(refused)} exit 2, {seconds:.0f} s of planning"]
    lines += [f"  exit 2 x{len(v)}: {k}" for k, v in sorted(messages.items(), key=lambda kv: -len(kv[1]))]
    return lines
