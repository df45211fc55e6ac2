"""discharge: the mass that has left against time and the mass-flow rate (its
smoothed derivative) against time, with the steady-flow window shaded."""

import numpy as np

from .common import figure, number, read_csv, reference, reference_band, save, series_path, title


def flow_rate(time, mass, smoothing=5):
    """The mass-flow rate dm/dt (kg/s) at each sample: central differences
    (np.gradient, second order on uneven steps and at the ends too), then a centred moving
    average over `smoothing` samples, shrunk at the ends so the average never
    reaches past the data (a linear discharge gives its slope everywhere)."""
    t = np.asarray(time, dtype=float)
    m = np.asarray(mass, dtype=float)
    if t.size < 2:
        return np.zeros_like(t)
    rate = np.gradient(m, t, edge_order=2 if t.size > 2 else 1)
    half = max(int(smoothing), 1) // 2
    if half == 0:
        return rate
    out = np.empty_like(rate)
    for i in range(rate.size):
        h = min(half, i, rate.size - 1 - i)
        out[i] = rate[i - h:i + h + 1].mean()
    return out


def plot(outdir, plots_dir, scenario, name, entry):
    fig, axes = figure(2, 1, width=7.5, height=7.0)
    ax_m, ax_q = axes[0][0], axes[1][0]
    path = series_path(outdir, entry, "series")
    if path:
        s = read_csv(path, required=("time", "mass_discharged"))
        ax_m.plot(s["time"], s["mass_discharged"], "-", color="C0", label="discharged")
        ax_q.plot(s["time"], flow_rate(s["time"], s["mass_discharged"]), "-", color="C0",
                  label="dm/dt (5-sample average)")
    initial = number(entry, "initial_mass")
    if initial is not None:
        ax_m.axhline(initial, color="0.4", ls=":", lw=1, label=f"initial mass {initial:.4g} kg")
    win = entry.get("window")
    if isinstance(win, list) and len(win) == 2 and all(isinstance(w, (int, float)) for w in win):
        fr = entry.get("fractions") or [None, None]
        label = "steady-flow window" + (f" ({fr[0]:g}-{fr[1]:g} of the mass discharged)" if None not in fr else "")
        for ax in (ax_m, ax_q):
            ax.axvspan(win[0], win[1], color="0.85", zorder=0, label=label)
    start = number(entry, "stage_start")
    dt = number(entry, "discharge_time")
    if start is not None and dt is not None:
        ax_m.axvline(start + dt, color="C3", ls="--", lw=1, label=f"discharge time {dt:.3g} s")
    elif entry.get("discharge_time_reason"):  # a hopper that jammed: say so where the time would be
        ax_m.text(0.02, 0.95, f"no discharge time: {entry['discharge_time_reason']}", transform=ax_m.transAxes,
                  va="top", fontsize=8, color="C3")
    q = number(entry, "value")
    if q is not None:
        ax_q.axhline(q, color="C3", lw=1.5, ls="--", label=f"steady rate {q:.4g} kg/s")
    reference_band(ax_q, reference(entry), "kg/s")
    ax_m.set_ylabel("mass discharged (kg)")
    ax_q.set_ylabel("mass-flow rate (kg/s)")
    for ax in (ax_m, ax_q):
        ax.set_xlabel("time (s)")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.suptitle(title(scenario, name, "discharge", entry))
    return [save(fig, plots_dir, name)]
