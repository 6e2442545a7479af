"""The same scenario through Python gives the CLI's numbers: every value of trajectory.csv to
the last bit (the CSV writes the shortest text that reads back to the identical float64) and
metrics.json exactly."""

from __future__ import annotations

import json
import pathlib
import subprocess

import numpy as np
import pytest

import cpgwalk
from conftest import SCENARIOS, scenario_id


def read_csv(path: pathlib.Path) -> tuple[list[str], np.ndarray]:
    lines = path.read_text().splitlines()
    columns = lines[0].split(",")
    # The CSV writes the walker's stance foot as l/r; the arrays hold its index 0/1.
    label = {"l": 0.0, "r": 1.0}
    rows = [[label[v] if v in label else float(v) for v in line.split(",")] for line in lines[1:]]
    return columns, np.array(rows, dtype=np.float64)


def cli_run(cli: str, scenario: pathlib.Path, out: pathlib.Path) -> None:
    subprocess.run([cli, "run", str(scenario), "--out", str(out), "--quiet"], check=True, capture_output=True)


@pytest.mark.parametrize("path", SCENARIOS, ids=scenario_id)
def test_same_numbers_as_cli(cli: str, path: pathlib.Path, tmp_path: pathlib.Path) -> None:
    cli_run(cli, path, tmp_path)
    columns, csv = read_csv(tmp_path / "trajectory.csv")
    r = cpgwalk.run(cpgwalk.Scenario.from_file(path))
    assert r.columns == columns
    assert r.data.shape == csv.shape
    assert r.data.dtype == np.float64
    # Bit for bit: compare the raw bytes, not within a tolerance.
    diff = np.flatnonzero(r.data.view(np.uint64) != csv.view(np.uint64))
    assert diff.size == 0, f"first differing value: row {diff[0] // csv.shape[1]}, column {columns[diff[0] % csv.shape[1]]}"
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert r.metrics == metrics
    np.testing.assert_array_equal(r.t, csv[:, 0])


def test_every_scenario_file_is_covered() -> None:
    # The comparison above runs over the repository's scenarios: make sure there are some of
    # both kinds, so that it cannot pass by comparing nothing.
    kinds = {cpgwalk.Scenario.from_file(p).is_walker for p in SCENARIOS}
    assert len(SCENARIOS) >= 10 and kinds == {True, False}


@pytest.mark.parametrize("path", SCENARIOS[:3] + SCENARIOS[-3:], ids=scenario_id)
def test_file_text_and_dict_give_the_same_run(path: pathlib.Path) -> None:
    a = cpgwalk.Scenario.from_file(path)
    b = cpgwalk.Scenario.from_toml(path.read_text())
    c = cpgwalk.Scenario.from_dict(a.to_dict())
    d = cpgwalk.Scenario.from_toml(a.to_toml())
    assert a == b == c == d
    ra, rc = cpgwalk.run(a), cpgwalk.run(c)
    assert ra.data.tobytes() == rc.data.tobytes()
    assert ra.metrics == rc.metrics


def test_runs_are_deterministic() -> None:
    s = cpgwalk.Scenario.from_file(SCENARIOS[0])
    assert cpgwalk.run(s).data.tobytes() == cpgwalk.run(s).data.tobytes()
