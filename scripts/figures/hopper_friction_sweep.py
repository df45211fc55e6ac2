"""The wedge-hopper friction sweep of docs/experiments.md as one figure:
discharge time and pile angle against the grain-grain friction, with and
without rolling resistance, from the results.json of each run.

    python3 scripts/figures/hopper_friction_sweep.py OUT.png MU,F,RUN_DIR...

MU is the run's grain-grain friction and F its rolling friction; runs of
the same point (seeds) are drawn as dots and joined through their mean."""

import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def point(arg):
    mu, f, run_dir = arg.split(",", 2)
    with open(os.path.join(run_dir, "results.json"), encoding="utf-8") as fh:
        m = json.load(fh)["measurements"]
    pile = m["pile_angle"]
    return (float(mu), float(f), m["discharge"]["discharge_time"], pile["value"], pile["angle_from_height"])


def main(out, args):
    points = [point(a) for a in args]
    fig, (ax_t, ax_a) = plt.subplots(1, 2, figsize=(10, 4))
    for f, colour in ((0.3, "tab:blue"), (0.0, "tab:orange")):
        rows = sorted(p for p in points if p[1] == f)
        mus = sorted({p[0] for p in rows})
        label = f"rolling resistance f = {f:g}" if f else "no rolling resistance"
        for ax, k in ((ax_t, 2), (ax_a, 3)):
            ax.plot([p[0] for p in rows], [p[k] for p in rows], "o", color=colour, alpha=0.5)
            mean = [sum(p[k] for p in rows if p[0] == mu) / sum(1 for p in rows if p[0] == mu) for mu in mus]
            ax.plot(mus, mean, "-", color=colour, label=label)
        mean_h = [sum(p[4] for p in rows if p[0] == mu) / sum(1 for p in rows if p[0] == mu) for mu in mus]
        ax_a.plot(mus, mean_h, "--", color=colour, label=f"arctan(2h/D), {label}")
    ax_t.set_xlabel("grain-grain friction coefficient")
    ax_t.set_ylabel("discharge time (s)")
    ax_t.set_title("rice-wedge-hopper, 1,200 grains: discharge")
    ax_a.set_xlabel("grain-grain friction coefficient")
    ax_a.set_ylabel("pile angle (deg)")
    ax_a.set_title("rice-wedge-hopper, 1,200 grains: pile")
    for ax in (ax_t, ax_a):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
