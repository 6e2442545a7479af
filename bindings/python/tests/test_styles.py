"""Walking styles from Python: `Scenario.walker(style=..., speed=...)` passes them into
`[walker]` like any key (same output as the CLI), `Walker.set_style` changes the style live."""

from __future__ import annotations

import numpy as np
import pytest

import cpgwalk


def hip_speed(rows: np.ndarray, cols: list[str], a: int, b: int, dt: float) -> float:
    x = rows[:, cols.index("hip_x")]
    return float((x[b] - x[a]) / ((b - a) * dt))


def test_scenario_takes_style_and_speed() -> None:
    tired = cpgwalk.run(cpgwalk.Scenario.walker(duration=12.0, style="tired"))
    neutral = cpgwalk.run(cpgwalk.Scenario.walker(duration=12.0))
    assert tired.metrics["speed_mps"] <= 0.85 * neutral.metrics["speed_mps"]
    fast = cpgwalk.run(cpgwalk.Scenario.walker(duration=12.0, speed=1.4))
    assert abs(fast.metrics["speed_mps"] / 1.4 - 1.0) < 0.05


def test_set_style_acts_live_and_rejects_bad_styles() -> None:
    w = cpgwalk.Walker(cpgwalk.Scenario.walker(duration=12.0))
    cols = list(w.columns)
    rows = []
    for i in range(12000):
        if i == 4000:
            w.set_style({"preset": "brisk"})
        w.step()
        rows.append(w.row())
    r = np.array(rows)
    dt = w.scenario.dt
    before, after = hip_speed(r, cols, 1000, 3999, dt), hip_speed(r, cols, 7000, 11999, dt)
    assert after >= 1.25 * before
    with pytest.raises(cpgwalk.ScenarioError, match="walker.style"):
        w.set_style("lazy")
    with pytest.raises(cpgwalk.ScenarioError, match="walker.style.swagger"):
        w.set_style({"preset": "tired", "swagger": 1.0})


def test_set_target_reaches_the_speed() -> None:
    w = cpgwalk.Walker(cpgwalk.Scenario.walker(duration=12.0))
    cols = list(w.columns)
    rows = []
    for i in range(12000):
        if i == 3000:
            w.set_target(speed=0.9)
        w.step()
        rows.append(w.row())
    v = hip_speed(np.array(rows), cols, 7000, 11999, w.scenario.dt)
    assert abs(v / 0.9 - 1.0) < 0.05
    with pytest.raises(cpgwalk.ScenarioError, match="walker.speed"):
        w.set_target(speed=9.0)


def test_set_style_ramps_the_lean_over_a_second_by_default() -> None:
    w = cpgwalk.Walker(cpgwalk.Scenario.walker(duration=4.0))
    cols = list(w.columns)
    trunk = cols.index("trunk")
    leans = []
    for i in range(3000):
        if i == 1000:
            w.set_style("sneak")
        w.step()
        leans.append(w.row()[trunk])
    assert leans[999] == 0.0
    assert 0.0 < leans[1500] < np.radians(15.0)
    assert abs(leans[2500] - np.radians(15.0)) < 1e-12
    w.set_style("neutral", ramp=0.0)
    w.step()
    assert w.row()[trunk] == 0.0
    with pytest.raises(cpgwalk.ScenarioError, match="ramp"):
        w.set_style("tired", ramp=-1.0)
