"""cpgwalk: walking animation from neural-oscillator pattern generators (Kurihara, Kuriyama and
Kaneko), with the Rust engine at native speed and numpy arrays.

- ``Scenario.from_file`` / ``from_toml`` / ``from_dict`` / ``walker``: a validated scenario
  (the format of docs/scenario.md);
- ``run(scenario)``: a whole run, the numbers of the CLI's ``trajectory.csv`` and ``metrics.json``;
- ``batch(scenarios, threads=None)``: many runs in parallel in Rust, the GIL released; with
  ``executor=`` (a Dask ``distributed.Client``, or any ``concurrent.futures.Executor``) spread
  over its workers in chunks, each chunk one Rust batch call, with the same results;
- ``sweep(base, c=[...], k=[...])``: a parameter grid, the metrics as a table;
- ``tune(base, vary={...}, goals=[...])``: CMA-ES over scenario keys towards goals;
- ``Walker(scenario)`` / ``Network(scenario)``: step by step, for control loops.

All model logic is in the Rust core; this package converts and plumbs.
"""

from __future__ import annotations

import itertools
import math
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Union

import numpy as np

from ._cpgwalk import (
    Network,
    Result,
    RunError,
    Scenario,
    ScenarioError,
    Simulation,
    Walker,
    __version__,
    batch as _batch,
    run,
    tune,
)

__all__ = [
    "Network",
    "Result",
    "RunError",
    "Scenario",
    "ScenarioError",
    "Simulation",
    "Walker",
    "__version__",
    "batch",
    "flatten_metrics",
    "run",
    "sweep",
    "tune",
]

Scalar = Union[float, int, bool, None]


def flatten_metrics(metrics: Mapping[str, Any]) -> Dict[str, Scalar]:
    """The scalar metrics of a ``Result.metrics`` dict, flattened to dotted keys.

    Nested dicts give ``outer.inner``; a list of dicts that have a ``name`` gives
    ``list.NAME.key`` (e.g. ``oscillators.LH.frequency_hz``); other lists (the touchdowns in
    ``steps``, couplings, disturbances) and strings are left out.
    """
    out: Dict[str, Scalar] = {}

    def walk(prefix: str, v: Any) -> None:
        if isinstance(v, Mapping):
            for k, x in v.items():
                walk(f"{prefix}.{k}" if prefix else str(k), x)
        elif isinstance(v, list):
            if v and all(isinstance(x, Mapping) and isinstance(x.get("name"), str) for x in v):
                for x in v:
                    walk(f"{prefix}.{x['name']}", {k: y for k, y in x.items() if k != "name"})
        elif v is None or isinstance(v, (bool, int, float)):
            out[prefix] = v

    walk("", metrics)
    return out


def _column(values: List[Scalar]) -> np.ndarray:
    if values and all(isinstance(v, bool) for v in values):
        return np.array(values, dtype=bool)
    if values and all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return np.array(values, dtype=np.int64)
    return np.array([math.nan if v is None else float(v) for v in values], dtype=np.float64)


def _run_chunk(scenarios: List[Scenario], threads: Optional[int]) -> List[Any]:
    """One chunk of ``batch(..., executor=...)``, run on a worker: a Rust batch call."""
    return list(_batch(scenarios, threads, errors="return"))


def batch(
    scenarios: Iterable[Scenario],
    threads: Optional[int] = None,
    *,
    progress: Union[bool, None, Callable[[int, int], object]] = None,
    errors: str = "raise",
    executor: Any = None,
    chunk_size: Optional[int] = None,
) -> List[Any]:
    """Runs many scenarios in parallel in Rust (the GIL released) and returns their
    ``Result``s in order. ``threads`` is the size of the Rust pool (``None``: all cores);
    ``progress`` ``True`` shows a bar, a callable sees ``(done, total)``; ``errors="raise"``
    raises the first failure, ``"return"`` puts the exception in its place.

    ``executor``: an object with ``submit(fn, *args)`` returning futures with ``result()`` -
    a Dask ``distributed.Client`` (``Client(LocalCluster(n_workers=2))`` or a real cluster's
    scheduler address) or a ``concurrent.futures`` executor. The scenarios go to it in chunks
    of ``chunk_size`` (default: a quarter of an even share per worker, at least 1); each chunk
    is one Rust batch call on a worker (``threads`` threads there). Results are bit-identical
    to a local run: every run is deterministic, and the results are put back in order.
    """
    if executor is None and errors == "return":
        return list(_batch(scenarios, threads, progress=progress, errors="return"))
    if executor is None and errors == "raise":
        return list(_batch(scenarios, threads, progress=progress, errors="raise"))
    if errors not in ("raise", "return"):
        raise ValueError(f'errors = {errors!r}: must be "raise" or "return"')
    items = list(scenarios)
    for i, sc in enumerate(items):
        if not isinstance(sc, Scenario):
            raise TypeError(f"batch(): item {i} is a {type(sc).__name__}, not a cpgwalk.Scenario")
    if chunk_size is None:
        workers = 1
        info = getattr(executor, "scheduler_info", None)
        if callable(info):
            workers = max(1, len(info().get("workers", {})))
        chunk_size = max(1, len(items) // (4 * workers))
    if not (isinstance(chunk_size, int) and chunk_size >= 1):
        raise ValueError(f"chunk_size = {chunk_size!r}: must be a whole number >= 1")
    chunks = [items[i : i + chunk_size] for i in range(0, len(items), chunk_size)]
    futures = [executor.submit(_run_chunk, c, threads) for c in chunks]
    out: List[Any] = []
    for f in futures:
        out.extend(f.result())
        if callable(progress):
            progress(len(out), len(items))
    if errors == "raise":
        for r in out:
            if isinstance(r, BaseException):
                raise r
    return out


def sweep(
    base: Scenario,
    grid: Optional[Mapping[str, Iterable[Any]]] = None,
    /,
    *,
    threads: Optional[int] = None,
    progress: Union[bool, None, Callable[[int, int], object]] = None,
    frame: bool = False,
    executor: Any = None,
    **axes: Iterable[Any],
) -> Any:
    """Runs ``base`` over every combination of the given values and returns the metrics as a
    table: a dict of 1-D numpy arrays, one entry per grid point (the last key varies fastest),
    or a pandas DataFrame with ``frame=True``.

    Keys are key paths as for ``Scenario.replace`` (``c`` is ``walker.c`` in a walker
    scenario; ``walker__gait__k_f`` in keywords, or ``{"walker.gait.k_f": [...]}`` as ``grid``).
    The table has one column per key (the value used), ``ok`` (the run finished), ``error``
    (its message, or ``None``) and every scalar metric (``flatten_metrics``; ``NaN`` where a
    run failed or a metric is ``None``). All scenarios are validated before any runs: an
    invalid combination raises ``ScenarioError``. ``executor`` spreads the runs as for
    ``batch`` (a Dask ``Client``); the table is the same.

    Example: ``sweep(Scenario.walker(terrain, duration=9), c=np.linspace(0.8, 2, 13), k=[5, 9, 13])``.
    """
    if not isinstance(base, Scenario):
        raise TypeError(f"sweep() needs a cpgwalk.Scenario, not a {type(base).__name__}")
    keys: List[str] = []
    values: List[List[Any]] = []
    for k, v in itertools.chain((grid or {}).items(), axes.items()):
        vals = np.asarray(v).tolist() if isinstance(v, np.ndarray) else list(v)
        if not vals:
            raise ValueError(f"sweep: {k!r} has no values")
        keys.append(k)
        values.append(vals)
    if not keys:
        raise ValueError("sweep: give at least one key with its values, e.g. c=[1.0, 1.5]")
    points = list(itertools.product(*values))
    scenarios = [base.replace(dict(zip(keys, p))) for p in points]
    results = batch(scenarios, threads, progress=progress, errors="return", executor=executor)
    flat = [flatten_metrics(r.metrics) if isinstance(r, Result) else {} for r in results]
    names: Dict[str, None] = {}
    for f in flat:
        names.update(dict.fromkeys(f))
    table: Dict[str, Any] = {}
    for i, k in enumerate(keys):
        col = [p[i] for p in points]
        table[k] = np.array(col)
    table["ok"] = np.array([isinstance(r, Result) for r in results], dtype=bool)
    table["error"] = np.array([None if isinstance(r, Result) else str(r) for r in results], dtype=object)
    for n in names:
        if n in table:
            continue
        table[n] = _column([f.get(n) for f in flat])
    if frame:
        try:
            import pandas as pd  # type: ignore
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("sweep(frame=True) needs pandas: pip install pandas") from e
        return pd.DataFrame(table)
    return table
