"""The wedge-hopper friction sweep of docs/experiments.md as one figure:
discharge time and pile angle against the grain-grain friction, with and
without rolling resistance, from the results.json of each run.

    python3 scripts/figures/hopper_friction_sweep.py OUT.png [--grains N] MU,F,RUN_DIR...

MU is the run's grain-grain friction and F its rolling friction; runs of
the same point (seeds) are drawn as dots and joined through their mean.
--grains names the runs' grain count in the titles (default 1,200)."""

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
    grains = 1200
    if args and args[0] == "--grains":
        if len(args) < 2 or not args[1].isdigit():
            sys.exit("--grains: expected a whole number of grains")
        grains, args = int(args[1]), args[2:]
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
        # triangles: a point measured at one friction only still shows
        ax_a.plot(mus, mean_h, "--^", color=colour, markersize=4, label=f"arctan(2h/D), {label}")
    ax_t.set_xlabel("grain-grain friction coefficient")
    ax_t.set_ylabel("discharge time (s)")
    ax_t.set_title(f"rice-wedge-hopper, {grains:,} grains: discharge")
    ax_a.set_xlabel("grain-grain friction coefficient")
    ax_a.set_ylabel("pile angle (deg)")
    ax_a.set_title(f"rice-wedge-hopper, {grains:,} grains: pile")
    for ax in (ax_t, ax_a):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
