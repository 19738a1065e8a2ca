"""Threads change no number: the pool's work (threads.py) gives what one thread gives, bit for bit, and the
optimal planner's tables and plan on the Congaree are the same with RIVERCOVER_THREADS=2 as with 1."""
from __future__ import annotations

import numpy as np
import pytest

from rivercover_core import threads
from rivercover_core.coverage.planners import make_plan
from rivercover_core.coverage.planners import optimal as op
from rivercover_core.coverage.planners.optimal import build as optimal_build
from rivercover_core.model.currents import VELOCITY_CHUNK, GeometricCurrent
from channels import sine_channel
from conftest import MASK_REACH, cases, channel_of


def test_nested_work_comes_back_whole_and_in_order(monkeypatch):
    monkeypatch.setenv(threads.THREADS_ENV, "2")
    # every worker busy with work that hands out more: the callers run what has not started (no deadlock)
    rows = threads.parallel_map(lambda i: threads.parallel_map(lambda j: 10 * i + j, list(range(7))), list(range(9)))
    assert rows == [[10 * i + j for j in range(7)] for i in range(9)]
    tasks = [threads.Task(sum, range(n)) for n in range(50)]
    assert [t.result() for t in reversed(tasks)][::-1] == [n * (n - 1) // 2 for n in range(50)]


def test_one_thread_runs_work_when_its_result_is_asked_for(monkeypatch):
    monkeypatch.setenv(threads.THREADS_ENV, "1")
    ran = []
    task = threads.Task(ran.append, 1)
    assert ran == [] and task.result() is None and ran == [1]
    assert task.result() is None and ran == [1]  # once


def test_the_current_and_the_projection_are_the_same_on_two_threads(monkeypatch):
    ch = sine_channel()
    current = GeometricCurrent(ch, mean_speed=0.5)
    rng = np.random.default_rng(3)
    s = rng.uniform(0.0, ch.length, 3 * VELOCITY_CHUNK + 17)
    xy = ch.to_xy(s, rng.uniform(-0.45, 0.45, len(s)) * ch.at(s, "width"))
    out = {}
    for count in ("1", "2"):
        monkeypatch.setenv(threads.THREADS_ENV, count)
        out[count] = (current.velocity(xy), *ch.to_sn(xy))
    for one, two in zip(out["1"], out["2"]):
        assert one.shape[0] == len(xy) and np.array_equal(one, two)


def test_optimal_tables_and_plan_on_the_congaree_are_the_same_on_two_threads(monkeypatch):
    case = cases()[MASK_REACH]
    made = {}
    build_tables = op.build_tables

    def kept(*args, **kwargs):
        made.setdefault(count, []).append(build_tables(*args, **kwargs))
        return made[count][-1]

    monkeypatch.setattr(optimal_build, "build_tables", kept)  # prepare() looks it up there
    on_workers = []
    busy = threads.busy

    def counted(fn, *args):
        on_workers.append(getattr(fn, "__name__", "?"))
        return busy(fn, *args)

    monkeypatch.setattr(threads, "busy", counted)
    plans = {}
    for count in ("1", "2"):
        monkeypatch.setenv(threads.THREADS_ENV, count)
        plans[count] = make_plan(channel_of(MASK_REACH), "optimal", case["spacing_m"], start_lonlat=case.get("start"))
    assert {"turns_on_water", "passes_on_water", "middle_seconds"} <= set(on_workers)  # the threads did work
    one, two = made["1"][-1], made["2"][-1]
    assert len(made["1"]) == len(made["2"])
    for name in ("middle", "up", "down", "bottom", "top"):
        a, b = getattr(one, name), getattr(two, name)
        assert len(a) == len(b) > 10 and all(np.array_equal(x, y) for x, y in zip(a, b)), name
    assert np.array_equal(one.launch_out, two.launch_out) and np.array_equal(one.launch_in, two.launch_in)
    assert plans["1"].details.optimum_s == plans["2"].details.optimum_s > 10_000
    assert plans["1"].details.search == plans["2"].details.search
    legs_1, legs_2 = plans["1"].legs, plans["2"].legs
    assert len(legs_1) == len(legs_2) > 40  # 49 legs
    for a, b in zip(legs_1, legs_2):
        assert (a.kind, a.pass_id, a.direction, a.bend) == (b.kind, b.pass_id, b.direction, b.bend)
        assert np.array_equal(a.coords, b.coords)


def test_crossings_counted_in_words_are_the_matrix_products(monkeypatch):
    rng = np.random.default_rng(8)
    fa, fb = np.sort(rng.uniform(0, 1, 6)), np.sort(rng.uniform(0, 1, 7))
    for joins in (1, 3, 6, 13):  # 13 joins: 78 pairs, two words
        above = rng.integers(-1, len(fa), (40, joins))
        below = rng.integers(-1, len(fb), (55, joins))
        j, k = np.triu_indices(joins, 1)
        ga, gb = np.r_[fa, np.nan], np.r_[fb, np.nan]
        da, db = ga[above[:, j]] - ga[above[:, k]], gb[below[:, j]] - gb[below[:, k]]
        product = ((da > 1e-12).astype(float) @ (db < -1e-12).T + (da < -1e-12).astype(float) @ (db > 1e-12).T) > 0
        got = op.crossed(fa, fb, above, below)
        assert got.shape == (40, 55) and np.array_equal(got, product)
        assert joins == 1 or 0 < got.sum() < got.size


def test_quick_handoffs_shorten_the_switch_interval_inside_and_put_it_back_after_the_last():
    import sys

    before = sys.getswitchinterval()
    with threads.quick_handoffs():
        assert sys.getswitchinterval() == pytest.approx(threads.HANDOFF_S)
        with threads.quick_handoffs():  # a second planner (another QGIS task) inside the first
            assert sys.getswitchinterval() == pytest.approx(threads.HANDOFF_S)
        assert sys.getswitchinterval() == pytest.approx(threads.HANDOFF_S)
    assert sys.getswitchinterval() == before
    try:
        with threads.quick_handoffs():
            raise ValueError("a planner that fails")
    except ValueError:
        pass
    assert sys.getswitchinterval() == before
