"""Batch through the SIMD lanes against the batch before them, in the same run.

    python benchmarks/batch_lanes.py                   # 1000 ten-second walkers, 2 threads
    python benchmarks/batch_lanes.py --runs 200 --threads 1

"before": `CPGWALK_SIMD=off`, every scenario run alone (`run` per scenario on the rayon pool,
what `batch` did before chunks). "after": walker scenarios in chunks stepped together by the
core's batch (AVX2 lanes where the CPU has them). The two alternate, best of `--repeat`; the
results are checked equal bit for bit. A measurement to read, not a test: it depends on the
machine and on what else runs on it.
"""

from __future__ import annotations

import os
import time

import cpgwalk
import walkers


def main() -> None:
    args = walkers.parse(__doc__, 1000)
    scenarios, steps = walkers.scenarios(args)

    def timed(lanes: bool) -> tuple[float, list[cpgwalk.Result]]:
        if lanes:
            os.environ.pop("CPGWALK_SIMD", None)
        else:
            os.environ["CPGWALK_SIMD"] = "off"
        t0 = time.perf_counter()
        r = cpgwalk.batch(scenarios, args.threads)
        return time.perf_counter() - t0, r

    timed(True)  # warm-up (page faults, thread start)
    before, after = [], []
    for _ in range(args.repeat):
        tb, rb = timed(False)
        ta, ra = timed(True)
        before.append(tb)
        after.append(ta)
        assert all(a.data.tobytes() == b.data.tobytes() and a.metrics == b.metrics for a, b in zip(rb, ra)), "the lanes changed the results"
        del rb, ra
    b, a = min(before), min(after)
    print(f"{args.runs} walker runs of {args.duration:g} s ({steps} steps), {args.threads} threads, cpus: {os.cpu_count()}")
    print(f"  before (each alone): {b:.3f} s  ({steps / b / 1e6:.2f} M walker-steps/s)")
    print(f"  after (SIMD batch) : {a:.3f} s  ({steps / a / 1e6:.2f} M walker-steps/s)")
    print(f"batch through the lanes vs each alone: {b / a:.2f}x")


if __name__ == "__main__":
    main()
