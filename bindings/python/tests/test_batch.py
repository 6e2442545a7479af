"""batch() equals running one by one, in order; sweep() is a grid of batch runs."""

from __future__ import annotations

import signal
import subprocess
import sys

import numpy as np
import pytest

import cpgwalk
from conftest import NETWORKS, WALKERS


def same(a: cpgwalk.Result, b: cpgwalk.Result) -> bool:
    return a.columns == b.columns and a.data.tobytes() == b.data.tobytes() and a.metrics == b.metrics


@pytest.mark.parametrize("threads", [1, 2, None])
def test_batch_equals_one_by_one(threads: int | None) -> None:
    scenarios = [cpgwalk.Scenario.from_file(p) for p in (WALKERS[:4] + NETWORKS[:3])]
    # Different parameters of one scenario too, so that an order mix-up would show.
    base = cpgwalk.Scenario.walker(duration=4.0)
    scenarios += [base.replace(c=c) for c in (0.9, 1.2, 1.5, 1.8)]
    singles = [cpgwalk.run(s) for s in scenarios]
    results = cpgwalk.batch(scenarios, threads)
    assert len(results) == len(scenarios)
    for s, a, b in zip(scenarios, singles, results):
        assert same(a, b)
        assert b.scenario == s
    assert not same(results[-1], results[-2])


def test_walkers_batched_in_lanes_equal_runs_one_by_one(monkeypatch: pytest.MonkeyPatch) -> None:
    # Walkers run in chunks stepped together by the core's SIMD batch: every array and metric
    # must equal its run alone, over every shipped terrain kind and both controls (manual and
    # `control = "auto"`), with durations that differ within a chunk and networks mixed in.
    monkeypatch.delenv("CPGWALK_SIMD", raising=False)
    files = [p for p in WALKERS if p.parent.name in ("terrain", "paper", "styles")]
    scenarios = [cpgwalk.Scenario.from_file(p) for p in files] + [cpgwalk.Scenario.from_file(p) for p in NETWORKS[:2]]
    base = cpgwalk.Scenario.walker(duration=3.0)
    scenarios += [base.replace(c=1.0 + 0.05 * i, duration=2.0 + 0.25 * i) for i in range(9)]
    assert any("auto" in s.to_toml() for s in scenarios) and any("stairs" in s.to_toml() for s in scenarios)
    singles = [cpgwalk.run(s) for s in scenarios]
    for threads in (1, 2):
        results = cpgwalk.batch(scenarios, threads)
        for a, b in zip(singles, results):
            assert a.columns == b.columns
            np.testing.assert_array_equal(a.data, b.data)
            assert a.data.tobytes() == b.data.tobytes() and a.metrics == b.metrics
    # The scenarios alone, as before the batch (CPGWALK_SIMD=off), give the same too.
    monkeypatch.setenv("CPGWALK_SIMD", "off")
    assert all(same(a, b) for a, b in zip(singles, cpgwalk.batch(scenarios, 2)))


def test_batch_accepts_any_iterable_and_empty() -> None:
    base = cpgwalk.Scenario.walker(duration=1.0)
    assert cpgwalk.batch([]) == []
    assert len(cpgwalk.batch(base.replace(c=c) for c in (1.0, 1.1))) == 2


def test_progress_callback_counts_steps() -> None:
    base = cpgwalk.Scenario.walker(duration=3.0)
    scenarios = [base.replace(c=c) for c in (1.0, 1.2, 1.4)]
    seen: list[tuple[int, int]] = []
    cpgwalk.batch(scenarios, 2, progress=lambda d, t: seen.append((d, t)))
    total = sum(s.n_steps for s in scenarios)
    assert seen[-1] == (total, total)
    assert all(t == total for _, t in seen)
    assert [d for d, _ in seen] == sorted(d for d, _ in seen)
    # A bar on stderr (hidden when stderr is not a terminal) must not change the results.
    assert same(cpgwalk.run(scenarios[0], progress=True), cpgwalk.run(scenarios[0]))


def test_an_exception_in_the_progress_callback_stops_the_batch() -> None:
    base = cpgwalk.Scenario.walker(duration=20.0)

    def boom(done: int, total: int) -> None:
        raise KeyError("stop")

    # Called every 100 ms while running and once at the end: either way it must propagate.
    with pytest.raises(KeyError):
        cpgwalk.batch([base.replace(c=1.0 + i / 100) for i in range(8)], 1, progress=boom)


def test_sweep_table_matches_single_runs() -> None:
    base = cpgwalk.Scenario.walker(duration=6.0)
    c = np.linspace(0.9, 1.5, 3)
    table = cpgwalk.sweep(base, c=c, k=[5, 9], threads=2)
    assert isinstance(table, dict)
    n = len(c) * 2
    assert list(table["c"]) == [0.9, 0.9, 1.2, 1.2, 1.5, 1.5]
    assert list(table["k"]) == [5, 9] * 3
    assert table["ok"].all() and list(table["error"]) == [None] * n
    for i in range(n):
        m = cpgwalk.run(base.replace(c=float(table["c"][i]), k=int(table["k"][i]))).metrics
        assert table["step_length_m"][i] == m["step_length_m"]
        assert table["oscillators.LH.frequency_hz"][i] == m["oscillators"][0]["frequency_hz"]
        assert table["stalled"][i] == m["stalled"]
    assert table["stalled"].dtype == bool and table["riser_hits"].dtype == np.int64
    # c scales the stride at equal cadence (the core's property; here just seen through).
    assert table["step_length_m"][0] < table["step_length_m"][4]


def test_sweep_over_a_network_grid() -> None:
    net = cpgwalk.Scenario.from_toml('duration = 8.0\n[[oscillator]]\nname = "pg"\n')
    table = cpgwalk.sweep(net, {"oscillator.*.joint.k": [2.0, 5.0, 10.0]})
    f = table["oscillators.pg.frequency_hz"]
    assert np.all(np.diff(f) > 0), f  # stiffer joint, faster rhythm


def test_sweep_rejects_bad_grids() -> None:
    base = cpgwalk.Scenario.walker(duration=1.0)
    with pytest.raises(ValueError):
        cpgwalk.sweep(base)
    with pytest.raises(ValueError):
        cpgwalk.sweep(base, c=[])
    with pytest.raises(cpgwalk.ScenarioError):
        cpgwalk.sweep(base, c=[1.0, 99.0])
    with pytest.raises(TypeError):
        cpgwalk.sweep("base", c=[1.0])  # type: ignore[arg-type]


def test_sweep_frame() -> None:
    pd = pytest.importorskip("pandas")
    base = cpgwalk.Scenario.walker(duration=2.0)
    df = cpgwalk.sweep(base, c=[1.0, 1.2], frame=True)
    assert isinstance(df, pd.DataFrame) and len(df) == 2 and list(df["c"]) == [1.0, 1.2]


# The child's preamble. A shell starts background jobs (`make test &`, nohup, cron) with SIGINT
# ignored, and Python then keeps it ignored, so Ctrl-C would never raise KeyboardInterrupt:
# restore Python's handler first. The progress callback is the handshake: it prints one line per
# call (every 100 ms while the work runs), so the test knows the work is under way, and the last
# line says how far it got.
CHILD = """import signal, sys
signal.signal(signal.SIGINT, signal.default_int_handler)
import cpgwalk
def progress(done, total):
    print("progress", done, total, flush=True)
"""


def assert_ctrl_c_stops(work: str, sigint_ignored: bool) -> None:
    """Runs `work` (Python using cpgwalk and `progress`) in a subprocess, sends SIGINT (Ctrl-C)
    once its progress callback has reported work under way, and checks that it stops with
    KeyboardInterrupt before the work is done. No timing: a stop that did not happen shows as
    "finished" (the work takes seconds); a hang as the 120 s guard."""
    code = f"{CHILD}{work}\nprint('finished', flush=True)\n"
    ignore = (lambda: signal.signal(signal.SIGINT, signal.SIG_IGN)) if sigint_ignored else None
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=ignore)
    assert p.stdout is not None
    try:
        while True:
            line = p.stdout.readline()
            assert line.startswith("progress"), f"no work under way to interrupt: {line!r} {p.communicate(timeout=120)}"
            _, done, total = line.split()
            if 0 < int(done) < int(total):
                break
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert "KeyboardInterrupt" in err, err
    assert "finished" not in out, out
    last = [ln.split() for ln in out.splitlines() if ln.startswith("progress")]
    if last:
        assert int(last[-1][1]) < int(last[-1][2]), f"the work ran to its end: {last[-1]}"
    assert p.returncode != 0


@pytest.mark.parametrize("sigint_ignored", [False, True], ids=["foreground", "sigint-ignored"])
def test_ctrl_c_stops_a_batch(sigint_ignored: bool) -> None:
    # A batch of 100 runs of 60 000 steps on one thread.
    base = "cpgwalk.Scenario.walker(duration=60.0)"
    assert_ctrl_c_stops(f"cpgwalk.batch([{base}.replace(c=1.0 + i / 1000) for i in range(100)], 1, progress=progress)", sigint_ignored)


@pytest.mark.parametrize("sigint_ignored", [False, True], ids=["foreground", "sigint-ignored"])
def test_ctrl_c_stops_a_single_long_run(sigint_ignored: bool) -> None:
    # One run of an hour of walking (3.6 M steps, seconds of work): stopped within the run.
    assert_ctrl_c_stops("cpgwalk.run(cpgwalk.Scenario.walker(duration=3600.0, sample_rate=1.0), progress=progress)", sigint_ignored)
