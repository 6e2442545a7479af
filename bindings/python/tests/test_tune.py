"""cpgwalk.tune: the CLI's tuner from Python (CMA-ES over dotted keys, goals from metrics)."""

import pathlib

import pytest

import cpgwalk

ROOT = pathlib.Path(__file__).resolve().parents[3]
SLOPE = ROOT / "scenarios/paper/fig11_slope_c10.toml"


def test_tune_returns_the_tuned_scenario_and_its_history():
    flat = cpgwalk.run(cpgwalk.Scenario.from_file(ROOT / "scenarios/paper/fig08_flat_arms.toml"))
    want = flat.metrics["step_length_m"]
    seen = []
    tuned, history = cpgwalk.tune(SLOPE, vary={"walker.c": (0.8, 2.5)}, goals=[f"step_length_m={want}", "clean"], budget=100, seed=1, progress=seen.append)
    assert isinstance(tuned, cpgwalk.Scenario)
    assert len(history) == len(seen) >= 2
    assert history[-1]["runs"] <= 100
    c = history[-1]["values"]["walker.c"]
    assert 0.8 <= c <= 2.5 and c > 1.0
    got = cpgwalk.run(tuned).metrics["step_length_m"]
    assert abs(got / want - 1) < 0.005, (got, want)


def test_tune_is_the_same_on_one_thread_and_two_and_from_a_scenario():
    args = dict(vary={"walker.c": (0.8, 2.5), "walker.k": (3.0, 8.0)}, goals=["max:speed_mps", "clean"], budget=30, seed=4)
    a, ha = cpgwalk.tune(SLOPE, threads=1, **args)
    b, hb = cpgwalk.tune(cpgwalk.Scenario.from_file(SLOPE), threads=2, **args)
    assert ha == hb
    assert a.to_toml() == b.to_toml()


@pytest.mark.parametrize(
    "vary, goals, needle",
    [
        ({"walker.c": (0.8, 2.5)}, ["fastest"], "allowed: clean"),
        ({"walker.nope": (0.0, 1.0)}, ["clean"], "nope"),
        ({"walker.c": (2.0, 1.0)}, ["clean"], "below HI"),
        ({"walker.c": "wide"}, ["clean"], "(lo, hi)"),
        ({}, ["clean"], "nothing to tune"),
    ],
)
def test_tune_bad_input_names_what_is_wrong(vary, goals, needle):
    with pytest.raises(ValueError, match=None) as e:
        cpgwalk.tune(SLOPE, vary=vary, goals=goals, budget=20)
    assert needle in str(e.value)


def test_tune_stops_when_progress_raises():
    def stop(gen):
        if gen["generation"] == 2:
            raise KeyError("enough")

    with pytest.raises(KeyError):
        cpgwalk.tune(SLOPE, vary={"walker.c": (0.8, 2.5)}, goals=["clean"], budget=100, progress=stop)
