"""Batch speed-up: a batch of ten-second walker runs on 1 thread against N threads.

    python benchmarks/batch_speedup.py                 # 200 runs, 1 vs 2 threads
    python benchmarks/batch_speedup.py --runs 400 --threads 4

A measurement to read, not a test: it depends on the machine and on what else runs on it, so
it takes the best of a few repetitions of each. Every run is a different scenario (c spread
over 0.9-1.5 on flat ground), and the batch results are checked to equal the 1-thread ones.
"""

from __future__ import annotations

import os
import time

import cpgwalk
import walkers


def main() -> None:
    args = walkers.parse(__doc__, 200)
    scenarios, steps = walkers.scenarios(args)

    def timed(threads: int) -> tuple[float, list[cpgwalk.Result]]:
        t0 = time.perf_counter()
        r = cpgwalk.batch(scenarios, threads)
        return time.perf_counter() - t0, r

    timed(args.threads)  # warm-up (page faults, thread start)
    one, many = [], []
    for _ in range(args.repeat):
        t1, r1 = timed(1)
        tn, rn = timed(args.threads)
        one.append(t1)
        many.append(tn)
    assert all(a.data.tobytes() == b.data.tobytes() for a, b in zip(r1, rn)), "threads changed the results"
    best1, bestn = min(one), min(many)
    print(f"{args.runs} walker runs of {args.duration:g} s ({steps} steps), cpus: {os.cpu_count()}")
    print(f"  1 thread : {best1:.3f} s  ({steps / best1 / 1e6:.2f} M walker-steps/s)")
    print(f"  {args.threads} threads: {bestn:.3f} s  ({steps / bestn / 1e6:.2f} M walker-steps/s)")
    print(f"batch speed-up, {args.threads} threads vs 1: {best1 / bestn:.2f}x")


if __name__ == "__main__":
    main()
