"""The run's time series: energy.csv (energies against time) and walls.csv
(per wall: force, power, work, mass processed, travel of a moving wall)."""

import os

import numpy as np

from .common import figure, read_csv, save

ENERGY = (("kinetic_translational", "kinetic, translational"), ("kinetic_rotational", "kinetic, rotational"))
WALL_SUFFIXES = ("_fx", "_fy", "_fz", "_torque_axis", "_power", "_work", "_mass_processed", "_travel")


def plot_energy(outdir, plots_dir, scenario):
    e = read_csv(os.path.join(outdir, "energy.csv"), required=("time", "kinetic_translational", "potential"))
    fig, axes = figure(2, 1, width=7.5, height=7.0)
    ax_k, ax_p = axes[0][0], axes[1][0]
    t = e["time"]
    positive = False
    for key, label in ENERGY:
        if key in e:
            ax_k.plot(t, e[key], "-", label=label)
            positive = positive or bool((e[key] > 0).any())
    for k in (1, 2, 3):
        key = f"rotational_axis_{k}"
        if key in e:
            ax_k.plot(t, e[key], ":", lw=1, label=f"rotational, principal axis {k}")
    if positive:
        ax_k.set_yscale("log")  # kinetic energy falls by decades while a bed settles
    ax_k.set_ylabel("kinetic energy (J)")
    ax_p.plot(t, e["potential"], "-", color="C2", label="potential")
    if "total" in e:
        ax_p.plot(t, e["total"], "--", color="k", lw=1, label="total (kinetic + potential)")
    ax_p.set_ylabel("energy (J)")
    for ax in (ax_k, ax_p):
        ax.set_xlabel("time (s)")
        ax.legend(fontsize=8)
    fig.suptitle(f"{scenario}: energy")
    return save(fig, plots_dir, "energy")


def wall_names(columns):
    """The walls of walls.csv in column order: the prefixes of the '<wall>_fx' columns."""
    return [c[:-3] for c in columns if c.endswith("_fx")]


def plot_walls(outdir, plots_dir, scenario):
    w = read_csv(os.path.join(outdir, "walls.csv"), required=("time",))
    t = w["time"]
    names = wall_names(list(w))
    travel = any(f"{n}_travel" in w for n in names)
    panels = [("force magnitude (N)", lambda n: np.sqrt(sum(w[f"{n}_{c}"] ** 2 for c in ("fx", "fy", "fz")))),
              ("power delivered (W)", lambda n: w.get(f"{n}_power")),
              ("work (J)", lambda n: w.get(f"{n}_work")),
              ("mass processed (kg)", lambda n: w.get(f"{n}_mass_processed"))]
    if travel:
        panels.append(("travel (m)", lambda n: w.get(f"{n}_travel")))
    fig, axes = figure(len(panels), 1, width=7.5, height=2.2 * len(panels) + 0.8)
    for (label, get), row in zip(panels, axes):
        ax = row[0]
        for k, n in enumerate(names):
            y = get(n)
            if y is not None:
                ax.plot(t, y, "-", color=f"C{k % 10}", label=n)
        ax.set_ylabel(label)
        ax.set_xlabel("time (s)")
    if names:
        axes[0][0].legend(fontsize=8, ncol=min(len(names), 4))
    fig.suptitle(f"{scenario}: walls")
    return save(fig, plots_dir, "walls")
