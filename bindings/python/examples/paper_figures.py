"""The paper's figures with matplotlib: Kurihara, Kuriyama and Kaneko, "Real-time controls of
human gait with pattern generators", Figs. 2, 3, 4, 5 (waveforms and entrainment of the
oscillators) and 8-13 (strobe pictures of the walking character).

    python examples/paper_figures.py --out out/paper_figures

Every scenario comes from the repository's scenarios/ folder and runs in one parallel batch;
this script only draws what the runs return.
"""

from __future__ import annotations

import argparse
import pathlib
from typing import Any, Dict, List, Sequence

import matplotlib

matplotlib.use("Agg")  # files only, no window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cpgwalk  # noqa: E402

HERE = pathlib.Path(__file__).resolve()
SCENARIOS = HERE.parents[3] / "scenarios"

NETWORK_FIGS = {
    "fig02_no_feedback": ("paper/fig02_no_feedback", "Fig. 2: one PG, no joint feedback"),
    "fig03_feedback": ("paper/fig03_feedback", "Fig. 3: one PG with the joint angle fed back"),
    "fig04_disturbance": ("paper/fig04_disturbance", "Fig. 4: disturbance into f (shaded) and recovery"),
}
ENTRAINMENT = [("paper/fig05_inhibitory", "w = −1: anti-phase"), ("paper/fig05_excitatory", "w = +1: in phase")]
STROBES = {
    "fig08_flat_arms": (["paper/fig08_flat_arms"], "Fig. 8: flat ground, arm swing"),
    "fig09_c_change": (["paper/fig09_c_change"], "Fig. 9: c changed while walking"),
    "fig10_k_change": (["paper/fig10_k_change"], "Fig. 10: k changed while walking"),
    "fig11_slope": (["paper/fig11_slope_c10", "paper/fig11_slope_c15"], "Fig. 11: 5° uphill at c = 1.0 (top) and 1.5 (bottom)"),
    "fig12_stairs": (["paper/fig12_stairs", "terrain/stairs_up"], "Fig. 12: stairs, the paper's k = 13, c = 1.7 (top) and c = 2, k = 5 (bottom)"),
    "fig13_uneven": (["paper/fig13_uneven"], "Fig. 13: left/right footing 0.3 m apart, hip b = 0.4 / 1.0"),
}

# The body's segments as pairs of named points (Walker.points / the trajectory columns).
LEGS = [("hip", "knee_l"), ("knee_l", "toe_l"), ("hip", "knee_r"), ("knee_r", "toe_r")]
TRUNK = [("hip", "neck"), ("neck", "head")]
ARMS = [("neck", "elbow_l"), ("elbow_l", "hand_l"), ("neck", "elbow_r"), ("elbow_r", "hand_r")]


def waveform(ax: Any, r: cpgwalk.Result, pgs: Sequence[str], title: str) -> None:
    spec = r.scenario.to_dict()
    for d in spec.get("disturbance", []):
        ax.axvspan(d["start"], d["end"], color="0.85", lw=0)
    for e in spec.get("schedule", []):
        ax.axvline(e["at"], color="0.6", lw=0.8, ls=":")
    for pg in pgs:
        ax.plot(r.t, r.column(f"{pg}.out"), lw=1.2, label=f"{pg}: θ_out")
        ax.plot(r.t, r.column(f"{pg}.theta"), lw=0.9, ls="--", label=f"{pg}: θ")
    ax.set_title(title, fontsize=10, loc="left")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("rad")
    ax.legend(fontsize=7, loc="upper right", ncol=2)
    ax.grid(alpha=0.3)


def strobe(ax: Any, r: cpgwalk.Result, interval: float = 0.1, arms: bool = False) -> None:
    s = r.scenario
    t = r.t
    every = max(1, int(round(interval / (t[1] - t[0]))))
    idx = np.arange(0, len(t), every)
    cmap = plt.get_cmap("coolwarm")
    xy = {p: (r.column(f"{p}_x"), r.column(f"{p}_y")) for p in cpgwalk.Walker.points}
    segments = LEGS + TRUNK + (ARMS if arms else [])
    for n, i in enumerate(idx):
        color = cmap(n / max(1, len(idx) - 1))
        for a, b in segments:
            ax.plot([xy[a][0][i], xy[b][0][i]], [xy[a][1][i], xy[b][1][i]], color=color, lw=0.7, alpha=0.85)
        ax.plot(xy["head"][0][i], xy["head"][1][i], "o", ms=2.5, color=color)
    x_end = float(np.max(r.column("toe_l_x")) + 1.0)
    for foot, style in (("l", "k-"), ("r", "k--")):
        g = s.terrain(foot)
        # The polyline up to x_end (level after its last point), cut at x_end.
        gx = np.append(g[:, 0], max(x_end, g[-1, 0]) + 1.0)
        gy = np.append(g[:, 1], g[-1, 1])
        keep = gx < x_end
        ax.plot(np.append(gx[keep], x_end), np.append(gy[keep], np.interp(x_end, gx, gy)), style, lw=1.0)
    steps = r.metrics["steps"]
    ax.plot([p["x"] for p in steps], [p["y"] for p in steps], "k.", ms=4)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    m = r.metrics
    length = "–" if m["step_length_m"] is None else f"{m['step_length_m']:.2f} m"
    cadence = "–" if m["cadence_spm"] is None else f"{m['cadence_spm']:.0f}/min"
    ax.set_title(f"{s.name}: step {length}, cadence {cadence}, speed {m['speed_mps']:.2f} m/s", fontsize=9, loc="left")


def main(argv: List[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/paper_figures"))
    ap.add_argument("--scenarios", type=pathlib.Path, default=SCENARIOS)
    ap.add_argument("--dpi", type=int, default=110)
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    names = sorted({n for n, _ in NETWORK_FIGS.values()} | {n for n, _ in ENTRAINMENT} | {n for ns, _ in STROBES.values() for n in ns})
    scenarios = [cpgwalk.Scenario.from_file(args.scenarios / f"{n}.toml") for n in names]
    results: Dict[str, cpgwalk.Result] = dict(zip(names, cpgwalk.batch(scenarios)))

    def save(fig: Any, stem: str) -> None:
        path = args.out / f"{stem}.png"
        fig.savefig(path, dpi=args.dpi, bbox_inches="tight")
        plt.close(fig)
        print(path)

    for stem, (name, title) in NETWORK_FIGS.items():
        fig, ax = plt.subplots(figsize=(9, 3))
        r = results[name]
        waveform(ax, r, r.scenario.pg_names, title)
        save(fig, stem)

    fig, axes = plt.subplots(len(ENTRAINMENT), 1, figsize=(9, 5.5), sharex=True)
    for ax, (name, title) in zip(axes, ENTRAINMENT):
        r = results[name]
        for pg in r.scenario.pg_names:
            ax.plot(r.t, r.column(f"{pg}.out"), lw=1.1, label=f"{pg}: θ_out")
        phase = r.metrics["couplings"][0]["phase_deg"] if r.metrics["couplings"] else float("nan")
        ax.set_title(f"Fig. 5: {title} (measured phase {phase:.1f}°)", fontsize=10, loc="left")
        ax.set_ylabel("rad")
        ax.legend(fontsize=7, loc="upper right")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    save(fig, "fig05_entrainment")

    for stem, (ns, title) in STROBES.items():
        fig, axes = plt.subplots(len(ns), 1, figsize=(14, 3.4 * len(ns) + 0.4), squeeze=False, constrained_layout=True)
        for ax, name in zip(axes[:, 0], ns):
            strobe(ax, results[name], arms=stem == "fig08_flat_arms")
        fig.suptitle(title, fontsize=11)
        save(fig, stem)


if __name__ == "__main__":
    main()
