"""Result: numpy arrays without copies, columns by name, metrics, pandas."""

from __future__ import annotations

import numpy as np
import pytest

import cpgwalk
from conftest import ROOT


@pytest.fixture(scope="module")
def result() -> cpgwalk.Result:
    return cpgwalk.run(cpgwalk.Scenario.from_file(ROOT / "scenarios/paper/fig09_c_change.toml"))


def test_arrays(result: cpgwalk.Result) -> None:
    d = result.data
    assert d.dtype == np.float64 and d.ndim == 2 and d.shape == (len(result), len(result.columns))
    assert d.flags.c_contiguous and not d.flags.writeable
    with pytest.raises(ValueError):
        d[0, 0] = 1.0
    # The run's buffer itself, handed over without a copy: views share it, every access gives
    # the same array.
    assert not d.flags.owndata and result.data is d
    assert np.shares_memory(result.t, d) and np.shares_memory(result.column("hip_x"), d)
    assert result.t.ndim == 1 and result.t[0] == 0.0 and np.all(np.diff(result.t) > 0)
    assert np.array_equal(result.column("LH.c"), d[:, result.columns.index("LH.c")])


def test_schedule_shows_in_the_columns(result: cpgwalk.Result) -> None:
    # fig09 changes c during the walk: the c column must follow the schedule of the file.
    spec = result.scenario.to_dict()
    changes = [e for e in spec["schedule"] if "c" in e["set"]]
    c = result.column("LH.c")
    t = result.t
    for e in changes:
        after = c[(t > e["at"] + 0.01)][0]
        assert after == e["set"]["c"]


def test_unknown_column(result: cpgwalk.Result) -> None:
    with pytest.raises(KeyError, match="hip_z"):
        result.column("hip_z")


def test_metrics_are_a_fresh_dict(result: cpgwalk.Result) -> None:
    m = result.metrics
    assert m["steps"] and {"t", "foot", "x", "y"} <= set(m["steps"][0])
    m["steps"] = None
    assert result.metrics["steps"]


def test_flatten_metrics(result: cpgwalk.Result) -> None:
    flat = cpgwalk.flatten_metrics(result.metrics)
    assert flat["step_length_m"] == result.metrics["step_length_m"]
    assert flat["oscillators.RH.amplitude"] == result.metrics["oscillators"][1]["amplitude"]
    assert all(not isinstance(v, (list, dict, str)) for v in flat.values())


def test_to_pandas(result: cpgwalk.Result) -> None:
    pd = pytest.importorskip("pandas")
    df = result.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == result.columns and df.shape == result.data.shape
    assert np.array_equal(df["hip_x"].to_numpy(), result.column("hip_x"))


def test_scenario_properties() -> None:
    s = cpgwalk.Scenario.from_file(ROOT / "scenarios/networks/biped4.toml")
    assert not s.is_walker and s.pg_names == ["LH", "RH", "LS", "RS"]
    assert s.columns[:3] == ["t", "LH.x1", "LH.x2"] and s.n_steps == round(s.duration / s.dt)
    assert "biped4" in repr(s) or s.name in repr(s)
    r = cpgwalk.run(s)
    assert r.columns == s.columns and len(r) == s.n_steps // round(1 / (200 * s.dt)) + 1


@pytest.mark.parametrize("path", sorted((ROOT / "scenarios").glob("*/*.toml")), ids=lambda p: p.stem)
def test_toml_and_dict_round_trip(path) -> None:
    s = cpgwalk.Scenario.from_file(path)
    assert cpgwalk.Scenario.from_toml(s.to_toml()) == s
    assert cpgwalk.Scenario(s.to_dict()) == s
