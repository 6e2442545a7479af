"""Bad input raises cpgwalk.ScenarioError (a ValueError) naming the key, with the CLI's
message; wrong types, NaN and huge values never crash."""

from __future__ import annotations

import math
import pathlib
import random
import subprocess
import sys
from typing import Any

import numpy as np
import pytest

import cpgwalk

FLAT = "duration = 3.0\n[walker]\nc = 1.0\n"

BAD_FILES = {
    "unknown_key": "duration = 3.0\n[walker]\nc = 1.0\nfoo = 2\n",
    "out_of_range": "duration = 3.0\n[walker]\nc = 11.0\n",
    "wrong_type": "duration = 3.0\n[walker]\nc = \"high\"\n",
    "nan": "duration = 3.0\n[walker]\nc = nan\n",
    "huge": "duration = 1e300\n[[oscillator]]\nname = \"a\"\n",
    "missing_duration": "[[oscillator]]\nname = \"a\"\n",
    "syntax": "duration = = 3\n",
    "unstable_dt": "duration = 3.0\ndt = 0.05\n[[oscillator]]\nname = \"a\"\n",
    "dangling_coupling": "duration = 3.0\n[[oscillator]]\nname = \"a\"\n[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -1.0\n",
    "bad_terrain": "duration = 3.0\n[walker]\n[terrain]\ncourse = [{ stairs = 3, rise = 2.0, run = 0.3 }]\n",
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_file_errors_have_the_cli_message(cli: str, name: str, tmp_path: pathlib.Path) -> None:
    path = tmp_path / f"{name}.toml"
    path.write_text(BAD_FILES[name])
    p = subprocess.run([cli, "check", str(path)], capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    cli_message = p.stderr.strip().removeprefix("error: ")
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.from_file(path)
    assert str(e.value) == cli_message
    assert isinstance(e.value, ValueError)
    # The same text without a file: the message without the file name.
    with pytest.raises(cpgwalk.ScenarioError) as e2:
        cpgwalk.Scenario.from_toml(BAD_FILES[name])
    assert str(e2.value) == cli_message.removeprefix(f"{path}: ")


def test_missing_file_has_the_cli_message(cli: str, tmp_path: pathlib.Path) -> None:
    path = tmp_path / "nope.toml"
    p = subprocess.run([cli, "check", str(path)], capture_output=True, text=True)
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.from_file(path)
    assert str(e.value) == p.stderr.strip().removeprefix("error: ")


def test_error_attributes_name_key_and_line() -> None:
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.from_toml(BAD_FILES["out_of_range"])
    assert e.value.key == "walker.c" and e.value.line == 3
    assert "`walker.c` = 11" in str(e.value)


@pytest.mark.parametrize(
    "kwargs, key",
    [
        ({"foo": 1}, "walker.foo"),
        ({"c": float("nan")}, "walker.c"),
        ({"c": float("inf")}, "walker.c"),
        ({"c": -1e308}, "walker.c"),
        ({"c": 10**400}, "walker.c"),
        ({"c": "high"}, "walker.c"),
        ({"c": [1.0]}, "walker.c"),
        ({"c": object()}, "walker.c"),
        ({"c": {1: 2}}, "walker.c"),
        ({"gait": {"nope": 1.0}}, "walker.gait.nope"),
        ({"gait": {"k_f": None, "a_f": "x"}}, "walker.gait.a_f"),
        ({"body": {"thigh": 1e9}}, "walker.body.thigh"),
        ({"pg": {"LH": {"init": {"x1": math.nan}}}}, "walker.pg.LH.init.x1"),
        ({"pg": {"XX": {"c": 1.0}}}, "walker.pg.XX"),
        ({"control": 3}, "walker.control"),
        ({"control": "fly"}, "walker.control"),
        ({"dt": 0.5}, "dt"),
        ({"sample_rate": -1}, "sample_rate"),
        ({"schedule": [{"at": 1.0, "target": "hips", "set": {"q": 1.0}}]}, "schedule[0].set.q"),
        ({"schedule": [{"at": 1.0, "target": "nobody", "set": {"c": 1.0}}]}, "schedule[0].target"),
        ({"schedule": [None]}, "schedule[0]"),
    ],
)
def test_dict_errors_name_the_key(kwargs: dict[str, Any], key: str) -> None:
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.walker(**kwargs)
    assert e.value.key == key, str(e.value)
    assert f"`{key}`" in str(e.value)


def test_dict_errors_match_the_file_message() -> None:
    # The same mistake in a dict and in a file: the same message, without the line.
    with pytest.raises(cpgwalk.ScenarioError) as f:
        cpgwalk.Scenario.from_toml(BAD_FILES["out_of_range"])
    with pytest.raises(cpgwalk.ScenarioError) as d:
        cpgwalk.Scenario.from_dict({"duration": 3.0, "walker": {"c": 11.0}})
    assert str(f.value) == f"line 3: {d.value}"


def test_missing_duration_names_the_key() -> None:
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.from_dict({"oscillator": [{"name": "a"}]})
    assert e.value.key == "duration"
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.from_dict({"duration": 1.0, "oscillator": [{"T1": 0.05}]})
    assert e.value.key == "oscillator[0].name"


@pytest.mark.parametrize("bad", [None, 3, "duration = 3", [("duration", 3.0)], b"x"])
def test_scenario_needs_a_dict(bad: Any) -> None:
    with pytest.raises(cpgwalk.ScenarioError):
        cpgwalk.Scenario.from_dict(bad)


def test_self_referencing_list_is_an_error() -> None:
    loop: list[Any] = []
    loop.append(loop)
    with pytest.raises(cpgwalk.ScenarioError, match="nested too deeply"):
        cpgwalk.Scenario.walker(terrain=loop)


def test_numpy_values_are_numbers() -> None:
    a = cpgwalk.Scenario.walker(c=np.float64(1.25), k=np.int64(5), duration=np.float32(3.0))
    b = cpgwalk.Scenario.walker(c=1.25, k=5, duration=3.0)
    assert a == b
    with pytest.raises(cpgwalk.ScenarioError):
        cpgwalk.Scenario.walker(c=np.array([1.0, 2.0]))


def test_random_garbage_never_crashes() -> None:
    # Valid keys with garbage values, garbage keys with valid values: always ScenarioError or
    # a valid scenario, never another exception.
    rng = random.Random(6)
    garbage: list[Any] = [None, math.nan, -math.inf, 1e308, -(10**30), 0, -1, 2**63, "", "x", [], [1, "a"], {}, {"a": 1}, True, object(), 1j, b"\x00", (1.0,)]
    keys = ["c", "k", "b", "M", "T1", "T2", "B", "W", "w", "control", "first_stance", "gait", "body", "auto", "pg", "dt", "sample_rate", "duration", "integrator", "schedule", "disturbance", "metrics", "terrain", "name", "zzz"]
    outcomes = {"ok": 0, "error": 0}
    for _ in range(400):
        kw = {rng.choice(keys): rng.choice(garbage) for _ in range(rng.randint(1, 3))}
        try:
            s = cpgwalk.Scenario.walker(duration=1.0, **{k: v for k, v in kw.items() if k != "duration"})
            outcomes["ok"] += 1
            assert s.is_walker
        except cpgwalk.ScenarioError as e:
            outcomes["error"] += 1
            assert str(e)
    assert outcomes["error"] > 300 and outcomes["ok"] > 0


def test_live_changes_are_checked_all_or_nothing() -> None:
    w = cpgwalk.Walker(cpgwalk.Scenario.from_toml(FLAT))
    w.step(100)
    with pytest.raises(cpgwalk.ScenarioError) as e:
        w.set("hips", c=1.5, k=1e9)
    assert e.value.key == "LH.k"
    assert w.get("LH", "c") == 1.0, "a rejected set() changed nothing"
    for bad in [dict(c=math.nan), dict(c="x"), dict(c=None), dict(c=True), dict(q=1.0), dict()]:
        with pytest.raises(cpgwalk.ScenarioError):
            w.set("hips", **bad)
    with pytest.raises(cpgwalk.ScenarioError) as e:
        w.set("nobody", c=1.0)
    assert "nobody" in str(e.value)
    with pytest.raises(cpgwalk.ScenarioError):
        w.push("hips", math.inf, 0.2)
    with pytest.raises(cpgwalk.ScenarioError):
        w.push("hips", 0.5, -1.0)
    with pytest.raises(cpgwalk.ScenarioError) as e:
        w.set_gait(k_f=99.0)
    assert e.value.key == "walker.gait.k_f"
    with pytest.raises(cpgwalk.ScenarioError):
        w.set_gait(nope=1.0)
    with pytest.raises(cpgwalk.ScenarioError):
        w.set_control("fly")
    with pytest.raises(cpgwalk.ScenarioError):
        w.set_terrain([{"stairs": 3, "rise": 2.0, "run": 0.3}])
    with pytest.raises(cpgwalk.ScenarioError):
        w.set_terrain("course = [")
    with pytest.raises(cpgwalk.ScenarioError):
        w.get("LH", "q")
    # Still walking.
    w.step(100)
    assert w.steps == 200 and w.fault is None


@pytest.mark.parametrize("n, exc", [(-1, ValueError), (2**64, ValueError), (1.5, TypeError), ("3", TypeError), (True, TypeError), (None, TypeError)])
def test_step_count_is_checked(n: Any, exc: type) -> None:
    w = cpgwalk.Walker(cpgwalk.Scenario.from_toml(FLAT))
    if n is None:
        w.step()
        assert w.steps == 1
        return
    with pytest.raises(exc):
        w.step(n)
    assert w.steps == 0


def test_wrong_kinds_are_rejected() -> None:
    net = cpgwalk.Scenario.from_toml('duration = 1.0\n[[oscillator]]\nname = "a"\n')
    walker = cpgwalk.Scenario.from_toml(FLAT)
    with pytest.raises(cpgwalk.ScenarioError):
        cpgwalk.Walker(net)
    with pytest.raises(cpgwalk.ScenarioError):
        cpgwalk.Network(walker)
    for bad in [None, "scenario.toml", {"duration": 1.0}]:
        with pytest.raises(TypeError):
            cpgwalk.run(bad)  # type: ignore[arg-type]
        with pytest.raises(TypeError):
            cpgwalk.Walker(bad)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        cpgwalk.batch([walker, "x"])  # type: ignore[list-item]
    with pytest.raises(TypeError):
        cpgwalk.batch(3)  # type: ignore[arg-type]
    for t in [0, -1, 10**6]:
        with pytest.raises(ValueError):
            cpgwalk.batch([walker], t)
    for t in ["2", 1.5, True]:
        with pytest.raises(TypeError):
            cpgwalk.batch([walker], t)  # type: ignore[arg-type]
    with pytest.raises(ValueError):
        cpgwalk.batch([walker], errors="ignore")  # type: ignore[call-overload]
    with pytest.raises(TypeError):
        cpgwalk.run(walker, progress=3)  # type: ignore[arg-type]
    with pytest.raises(cpgwalk.ScenarioError):
        net.terrain()
    with pytest.raises(cpgwalk.ScenarioError):
        walker.terrain("x")


def test_replace_paths() -> None:
    net = cpgwalk.Scenario.from_toml('duration = 1.0\n[[oscillator]]\nname = "a"\n[[oscillator]]\nname = "b"\n')
    assert net.replace({"oscillator[1].c": 2.0}).to_dict()["oscillator"][1]["c"] == 2.0
    assert [o.get("c") for o in net.replace({"oscillator.*.c": 1.5}).to_dict()["oscillator"]] == [1.5, 1.5]
    assert net.replace(oscillator__0__joint__k=9.0).to_dict()["oscillator"][0]["joint"] == {"k": 9.0}
    for bad in ["oscillator[5].c", "oscillator[x].c", "duration.x", "a..b", "", "oscillator.*.*"]:
        with pytest.raises(cpgwalk.ScenarioError):
            net.replace({bad: 1.0})
    w = cpgwalk.Scenario.walker(c=1.5)
    assert w.replace(c=None) == cpgwalk.Scenario.walker()
    assert w.replace({"walker.c": 1.5}) == w.replace(c=1.5) == w
    assert w.replace(dt=0.0005).dt == 0.0005


def test_a_run_too_large_to_hold_is_a_scenario_error() -> None:
    # 3.6e9 steps at 1 MHz sampling: hundreds of GB. The core refuses it when compiling,
    # naming the key, as the CLI does.
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.from_dict({"duration": 3600, "dt": 1e-6, "sample_rate": 1e6, "oscillator": [{"name": "a"}]})
    assert e.value.key == "sample_rate" and "values" in str(e.value)


def test_a_batch_too_large_for_memory_is_a_memory_error() -> None:
    # Each run is allowed (under a GB), but 200 of them (190 GB) are more than a machine holds. In a
    # subprocess, so that a failure (an aborted allocation) cannot take the test session down.
    code = (
        "import cpgwalk\n"
        "s = cpgwalk.Scenario.from_dict({'duration': 3600, 'dt': 1e-4, 'sample_rate': 2500, 'oscillator': [{'name': 'a'}]})\n"
        "try:\n"
        "    cpgwalk.batch([s] * 200, 2)\n"
        "except MemoryError as e:\n"
        "    print('MemoryError:', e)\n"
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert len(lines) == 1 and "GB" in lines[0] and "sample_rate" in lines[0], p.stdout
