"""Step-by-step Walker and Network: a live change equals the scenario entry that records it."""

from __future__ import annotations

from typing import Callable

import numpy as np
import pytest

import cpgwalk
from conftest import ROOT

FLAT = cpgwalk.Scenario.walker(duration=6.0, c=1.0, k=5.0)


def nothing(i: int) -> None:
    pass


def record(sim: cpgwalk.Simulation, n_steps: int, every: int, before_row: Callable[[int], None] = nothing, after_row: Callable[[int], None] = nothing) -> np.ndarray:
    """Rows as `run` samples them: at t = 0, then after every `every` steps. At each time
    i·dt, `before_row(i)` runs before the row of that time is taken and `after_row(i)` after
    it, both before step i + 1. (A row shows the parameters of the step that led to it but the
    disturbance acting on the coming step: a set() shows from the next row, a push() in the
    row of its own time, as in a scenario's schedule and disturbance.)"""
    rows = []
    for i in range(n_steps + 1):
        before_row(i)
        if i % every == 0:
            rows.append(sim.row())
        after_row(i)
        if i < n_steps:
            sim.step()
    return np.array(rows)


def bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


def test_live_set_equals_schedule() -> None:
    every = round(1 / (200 * FLAT.dt))
    w = cpgwalk.Walker(FLAT)

    def control(i: int) -> None:
        if i == 2000:
            w.set("*", c=1.4)
        if i == 3500:
            w.set("hips", k=7.0, b=0.8)

    live = record(w, FLAT.n_steps, every, after_row=control)
    scheduled = FLAT.replace(schedule=[{"at": 2.0, "target": "*", "set": {"c": 1.4}}, {"at": 3.5, "target": "hips", "set": {"k": 7.0, "b": 0.8}}])
    r = cpgwalk.run(scheduled)
    assert live.shape == r.data.shape
    assert np.array_equal(bits(live), bits(r.data)), "live and scheduled walks differ"
    assert not np.array_equal(live, cpgwalk.run(FLAT).data), "the change did something"


def test_live_push_equals_disturbance() -> None:
    every = round(1 / (200 * FLAT.dt))
    w = cpgwalk.Walker(FLAT)
    live = record(w, FLAT.n_steps, every, before_row=lambda i: w.push("hips", 0.6, 0.2) if i == 2500 else None)
    r = cpgwalk.run(FLAT.replace(disturbance=[{"target": "hips", "start": 2.5, "end": 2.7, "value": 0.6}]))
    assert np.array_equal(bits(live), bits(r.data))


def test_network_steps_equal_its_run() -> None:
    s = cpgwalk.Scenario.from_file(ROOT / "scenarios/paper/fig04_disturbance.toml")
    every = round(1 / (200 * s.dt))
    live = record(cpgwalk.Network(s), s.n_steps, every)
    assert np.array_equal(bits(live), bits(cpgwalk.run(s).data))


def test_step_n_equals_n_single_steps() -> None:
    a, b = cpgwalk.Walker(FLAT), cpgwalk.Walker(FLAT)
    a.step(1234)
    for _ in range(1234):
        b.step()
    assert a.steps == b.steps == 1234 and a.t == b.t
    assert np.array_equal(bits(a.row()), bits(b.row()))


def test_pose_and_state_are_the_row() -> None:
    w = cpgwalk.Walker(FLAT)
    w.step(777)
    row = dict(zip(w.columns, w.row()))
    pose = w.pose()
    assert pose.shape == (len(cpgwalk.Walker.points), 2)
    for name, (x, y) in zip(cpgwalk.Walker.points, pose):
        assert (x, y) == (row[f"{name}_x"], row[f"{name}_y"])
    state = w.state()
    assert state.shape == (4, 6) and w.pg_names == ["LH", "RH", "LS", "RS"]
    for pg, values in zip(w.pg_names, state):
        for var, v in zip(cpgwalk.Simulation.state_names, values):
            assert v == row[f"{pg}.{var}"]
    assert w.stance == "lr"[int(row["stance"])]


def test_reset_returns_to_the_start() -> None:
    w = cpgwalk.Walker(FLAT)
    start = w.row()
    w.set("*", c=1.3)
    w.step(3000)
    assert not np.array_equal(start, w.row())
    w.reset()
    assert w.steps == 0 and np.array_equal(bits(start), bits(w.row()))
    assert w.get("LH", "c") == 1.0


def test_gait_control_and_terrain_act_on_the_walk() -> None:
    # c = 1.3 by hand; auto control would set the flat-ground value instead.
    base = FLAT.replace(c=1.3)
    plain = cpgwalk.Walker(base)
    plain.step(5000)
    for change in [lambda w: w.set_gait(k_f=0.5), lambda w: w.set_control("auto"), lambda w: w.set_terrain([{"flat": 1.0}, {"slope": 5.0, "length": 50.0}])]:
        w = cpgwalk.Walker(base)
        w.step(1000)
        change(w)
        w.step(4000)
        assert not np.array_equal(plain.row(), w.row())
    w = cpgwalk.Walker(FLAT)
    w.set_terrain("[terrain]\ncourse = [{ flat = 1.0 }, { stairs = 10, rise = 0.1, run = 0.3 }]")
    assert w.scenario.terrain()[-1][1] == pytest.approx(1.0)
    w.step(3000)
    stats = w.gait_stats()
    assert stats["steps"] >= 2 and stats["cadence"] > 0 and stats["speed"] > 0


def test_terrain_polyline() -> None:
    s = cpgwalk.Scenario.walker(terrain={"left": {"course": [{"flat": 1.0}, {"profile": [[0.4, 0.3]]}]}, "right": {"course": [{"flat": 2.0}]}})
    left, right = s.terrain("l"), s.terrain("r")
    assert left.shape[1] == 2 and left[-1][1] == pytest.approx(0.3) and right[-1][1] == 0.0


def test_session_replays_the_live_changes() -> None:
    w = cpgwalk.Walker(FLAT)
    w.step(2000)
    w.set("*", c=1.3)
    w.push("hips", 0.5, 0.2)
    w.step(1500)
    s = w.session
    assert s.duration == 3500 * FLAT.dt
    d = s.to_dict()
    assert len(d["schedule"]) == 1 and len(d["disturbance"]) == 1
    r = cpgwalk.run(s)
    assert np.array_equal(bits(r.data[-1]), bits(w.row())), "the replay ends where the live walk is"
    plain = cpgwalk.run(FLAT.replace(duration=s.duration))
    assert not np.array_equal(plain.data[-1], w.row()), "the live changes did something"
    w.reset()
    w.step(10)
    assert "schedule" not in w.session.to_dict()
