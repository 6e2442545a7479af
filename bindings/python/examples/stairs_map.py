"""Which (c, k) climb stairs? A parallel sweep over excitation c and joint stiffness k on a
staircase of 20 steps 0.15 m high and 0.30 m deep, plotted as a success map and a step-length
map — the study the paper did by hand, for every grid point at once.

    python examples/stairs_map.py --out out/stairs_map            # 15 x 6 grid
    python examples/stairs_map.py --out out/stairs_map --svg docs/img/python_stairs_map.svg

A run counts as a climb when the walker never stalls and rises at least half the flight; as a
clean climb when, besides, no swing runs into a riser and no part of the leg goes more than
1 cm into the ground; else as failed. The numbers are the run's own metrics.
"""

from __future__ import annotations

import argparse
import csv
import pathlib
from typing import Any, Dict, List

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

import cpgwalk  # noqa: E402

STAIRS = [{"flat": 1.0}, {"stairs": 20, "rise": 0.15, "run": 0.3}]
LABELS = ["failed (stalled, or below half the flight)", "climbed, with riser hits / penetration", "clean climb"]
HALF_FLIGHT = 0.5 * 20 * 0.15  # m


def outcome(table: Dict[str, Any]) -> np.ndarray:
    stalled = ~table["ok"] | table["stalled"] | ~(table["height_gain_m"] >= HALF_FLIGHT)
    clean = (table["riser_hits"] == 0) & (table["max_penetration_m"] < 0.01)
    return np.where(stalled, 0, np.where(clean, 2, 1))


def main(argv: List[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/stairs_map"))
    ap.add_argument("--svg", type=pathlib.Path, help="also write the figure as SVG here")
    ap.add_argument("--quick", action="store_true", help="a 3 x 2 grid (for tests)")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--duration", type=float, default=9.0)
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    if args.quick:
        cs, ks = np.array([1.2, 1.6, 2.0]), np.array([5.0, 13.0])
    else:
        cs, ks = np.round(np.linspace(1.0, 2.4, 15), 3), np.array([3.0, 5.0, 7.0, 9.0, 11.0, 13.0])
    base = cpgwalk.Scenario.walker(terrain=STAIRS, duration=args.duration, name="stairs 0.15 x 0.30")
    table = cpgwalk.sweep(base, c=cs, k=ks, threads=args.threads)

    shape = (len(cs), len(ks))  # the last key varies fastest
    result = outcome(table).reshape(shape)
    step = np.where(result > 0, table["step_length_m"].reshape(shape), np.nan)

    with open(args.out / "stairs_map.csv", "w", newline="") as f:
        w = csv.writer(f)
        cols = ["c", "k", "outcome", "height_gain_m", "riser_hits", "max_penetration_m", "step_length_m", "cadence_spm", "speed_mps"]
        w.writerow(cols)
        flat_outcome = result.ravel()
        for i in range(len(table["c"])):
            w.writerow([table["c"][i], table["k"][i], LABELS[flat_outcome[i]]] + [table[c][i] for c in cols[3:]])

    plt.rcParams["svg.hashsalt"] = "cpgwalk"  # reproducible SVG ids
    plt.rcParams["svg.fonttype"] = "none"  # text as text: a small SVG
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
    edges_c = np.concatenate([[cs[0] - (cs[1] - cs[0]) / 2], (cs[1:] + cs[:-1]) / 2, [cs[-1] + (cs[-1] - cs[-2]) / 2]])
    edges_k = np.concatenate([[ks[0] - (ks[1] - ks[0]) / 2], (ks[1:] + ks[:-1]) / 2, [ks[-1] + (ks[-1] - ks[-2]) / 2]])
    cmap = ListedColormap(["#d7301f", "#fdbb84", "#31a354"])
    a.pcolormesh(edges_c, edges_k, result.T, cmap=cmap, vmin=-0.5, vmax=2.5, edgecolors="white", linewidth=0.5)
    a.set_title("outcome on 20 stairs (0.15 × 0.30 m)", fontsize=10)
    handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(i)) for i in range(3)]
    a.legend(handles, LABELS, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=1, frameon=False)
    m = b.pcolormesh(edges_c, edges_k, step.T, cmap="viridis", edgecolors="white", linewidth=0.5)
    fig.colorbar(m, ax=b, label="mean step length [m]")
    b.set_title("step length (where it climbed)", fontsize=10)
    for ax in (a, b):
        ax.set_xlabel("excitation c")
        ax.set_ylabel("stiffness k [N·m/rad]")
        ax.set_yticks(ks)
    png = args.out / "stairs_map.png"
    fig.savefig(png, dpi=110)
    print(png)
    if args.svg:
        args.svg.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.svg, metadata={"Date": None})
        print(args.svg)
    print(args.out / "stairs_map.csv")
    clean = [(c, k) for (c, k), o in zip(zip(table["c"], table["k"]), result.ravel()) if o == 2]
    print(f"{len(clean)} of {result.size} grid points climb cleanly")


if __name__ == "__main__":
    main()
