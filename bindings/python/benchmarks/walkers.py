"""What the batch benchmarks share: their options and the walker scenarios they time."""

from __future__ import annotations

import argparse

import numpy as np

import cpgwalk


def parse(doc: str, runs: int) -> argparse.Namespace:
    """`--runs` (default `runs`), `--duration`, `--threads`, `--repeat`."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=runs)
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=3)
    return ap.parse_args()


def scenarios(args: argparse.Namespace) -> tuple[list[cpgwalk.Scenario], int]:
    """`args.runs` flat walkers with `c` spread over 0.9–1.5, and their total steps."""
    base = cpgwalk.Scenario.walker(duration=args.duration)
    s = [base.replace(c=float(c)) for c in np.linspace(0.9, 1.5, args.runs)]
    return s, sum(x.n_steps for x in s)
