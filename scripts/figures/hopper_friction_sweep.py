"""The wedge-hopper friction sweep of docs/experiments.md as one figure:
discharge time and pile angle against the grain-grain friction, with and
without rolling resistance.

    python3 scripts/figures/hopper_friction_sweep.py OUT.png [--grains N] POINTS...
    python3 scripts/figures/hopper_friction_sweep.py --record CSV MU F SEED RUN_DIR

POINTS are MU,F,RUN_DIR (a run's results.json; MU its grain-grain
friction, F its rolling friction) or a CSV file of recorded runs. --record
appends one run's numbers to such a CSV (written with its header when new),
so a sweep that takes days of runs keeps its points after the run folders
are gone. Runs of the same point (seeds) are drawn as dots and joined
through their mean. --grains names the runs' grain count in the titles
(default 1,200)."""

import csv
import json
import os
import sys

COLUMNS = ["mu", "f", "seed", "discharge_time_s", "mass_flow_kg_s", "pile_angle_deg", "pile_angle_sd_deg",
           "angle_from_height_deg", "angle_from_moments_deg", "pile_height_mm", "pile_diameter_mm", "source"]


def measured(run_dir):
    """The sweep's numbers from a run's results.json (measurements named
    `discharge` and `pile_angle`, as in examples/rice_wedge_hopper*.yaml)."""
    with open(os.path.join(run_dir, "results.json"), encoding="utf-8") as fh:
        m = json.load(fh)["measurements"]
    pile, out = m["pile_angle"], m["discharge"]
    # Rounded to a tenth of what the docs quote (ms, 0.1 g/s, 0.01 deg,
    # 0.01 mm). A value the run could not measure (a hopper that jammed has
    # no discharge time, its grains no pile) stays None: an empty cell.
    def r(v, digits, scale=1.0):
        return None if v is None else round(scale * v, digits)

    if pile.get("value") is None:  # no flank fitted: its height and width are of whatever stands, not a pile
        pile = {}

    return {"discharge_time_s": r(out.get("discharge_time"), 4), "mass_flow_kg_s": r(out.get("value"), 5),
            "pile_angle_deg": r(pile.get("value"), 2), "pile_angle_sd_deg": r(pile.get("std"), 2),
            "angle_from_height_deg": r(pile.get("angle_from_height"), 2),
            "angle_from_moments_deg": r(pile.get("angle_from_moments"), 2),
            "pile_height_mm": r(pile.get("height"), 2, 1e3), "pile_diameter_mm": r(pile.get("base_diameter"), 2, 1e3)}


def record(path, mu, f, seed, run_dir):
    row = {"mu": float(mu), "f": float(f), "seed": int(seed), **measured(run_dir),
           "source": os.path.basename(os.path.normpath(run_dir))}
    new = not os.path.exists(path) or os.path.getsize(path) == 0
    with open(path, "a", encoding="utf-8", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS)
        if new:
            w.writeheader()
        w.writerow(row)


def number(v):
    """A CSV cell (or a results.json value) as a float; empty or None is None."""
    return None if v in ("", None) else float(v)


def points_of(arg):
    """(mu, f, discharge time, fitted pile angle, arctan(2h/D)) per run, from
    a recorded CSV or from MU,F,RUN_DIR: both give rows of COLUMNS."""
    if arg.endswith(".csv"):
        with open(arg, encoding="utf-8", newline="") as fh:
            rows = list(csv.DictReader(fh))
        missing = [c for c in COLUMNS if rows and c not in rows[0]]
        if missing:
            sys.exit(f"{arg}: expected the columns {', '.join(COLUMNS)}; missing {', '.join(missing)}")
    else:
        mu, f, run_dir = arg.split(",", 2)
        rows = [{"mu": mu, "f": f, **measured(run_dir)}]
    keys = ("mu", "f", "discharge_time_s", "pile_angle_deg", "angle_from_height_deg")
    return [tuple(number(r[k]) for k in keys) for r in rows]


def means(rows, k):
    """The mean of value k over the runs of each mu that measured it (a
    jammed run has no discharge time): (mus, means)."""
    mus, out = [], []
    for mu in sorted({p[0] for p in rows}):
        vals = [p[k] for p in rows if p[0] == mu and p[k] is not None]
        if vals:
            mus.append(mu)
            out.append(sum(vals) / len(vals))
    return mus, out


def draw(out, args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    grains = 1200
    if args and args[0] == "--grains":
        if len(args) < 2 or not args[1].isdigit():
            sys.exit("--grains: expected a whole number of grains")
        grains, args = int(args[1]), args[2:]
    points = [p for a in args for p in points_of(a)]
    fig, (ax_t, ax_a) = plt.subplots(1, 2, figsize=(10, 6))
    for f, colour in ((0.3, "tab:blue"), (0.0, "tab:orange")):
        rows = [p for p in points if p[1] == f]
        label = f"rolling resistance f = {f:g}" if f else "no rolling resistance"
        for ax, k in ((ax_t, 2), (ax_a, 3)):
            got = [p for p in rows if p[k] is not None]
            ax.plot([p[0] for p in got], [p[k] for p in got], "o", color=colour, alpha=0.5)
            ax.plot(*means(rows, k), "-", color=colour, label=label)
        # triangles: a point measured at one friction only still shows
        ax_a.plot(*means(rows, 4), "--^", color=colour, markersize=4, label=f"arctan(2h/D), {label}")
        for mu in sorted({p[0] for p in rows if p[2] is None}):  # runs that never emptied
            ax_t.axvline(mu, color=colour, ls=":", lw=1.2, label=f"hopper jammed (no discharge time), f = {f:g}")
    ax_t.set_xlabel("grain-grain friction coefficient")
    ax_t.set_ylabel("discharge time (s)")
    ax_t.set_title(f"rice-wedge-hopper, {grains:,} grains: discharge")
    ax_a.set_xlabel("grain-grain friction coefficient")
    ax_a.set_ylabel("pile angle (deg)")
    ax_a.set_title(f"rice-wedge-hopper, {grains:,} grains: pile")
    for ax in (ax_t, ax_a):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14))  # below: no point hidden
        ax.set_xlim(0.0, 1.1)  # the paper's range, 0.1-1.0, on both panels
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) == 7 and sys.argv[1] == "--record":
        record(*sys.argv[2:])
    elif len(sys.argv) >= 3 and sys.argv[1] != "--record":
        draw(sys.argv[1], sys.argv[2:])
    else:
        sys.exit(__doc__)
