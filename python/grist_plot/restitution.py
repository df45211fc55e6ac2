"""restitution: the coefficient of every impact (v_out / v_in) against time,
the mean, the value from the rebound heights and the lab value."""

import numpy as np

from .common import figure, number, reference, reference_band, save, title


def plot(outdir, plots_dir, scenario, name, entry):
    del outdir
    fig, axes = figure(1, 2, width=11.0, height=4.5)
    ax_e, ax_v = axes[0]
    impacts = [i for i in (entry.get("impacts") or []) if isinstance(i, dict)]
    t = np.array([number(i, "time") or np.nan for i in impacts])
    e = np.array([number(i, "e") or np.nan for i in impacts])
    # v_in and v_out are velocities along the impact normal (v_in < 0): plot the speeds
    vin = np.abs(np.array([number(i, "v_in") or np.nan for i in impacts]))
    vout = np.abs(np.array([number(i, "v_out") or np.nan for i in impacts]))
    if impacts:
        ax_e.plot(t, e, "o", color="C0", label="impact")
        ax_v.plot(vin, vout, "o", color="C0", label="impact")
        top = float(np.nanmax(np.abs(vin))) if np.isfinite(vin).any() else 1.0
        ax_v.plot([0, top], [0, top], ":", color="0.5", lw=1, label="e = 1")
    mean = number(entry, "value")
    if mean is not None:
        ax_e.axhline(mean, color="C0", lw=1.5, ls="--", label=f"mean {mean:.3g}")
        if impacts:
            ax_v.plot([0, top], [0, mean * top], "--", color="C0", lw=1, label=f"e = {mean:.3g}")
    fh = number(entry, "from_heights")
    if fh is not None:
        ax_e.axhline(fh, color="C1", lw=1.2, ls="-.", label=f"sqrt(h2/h1) {fh:.3g}")
    reference_band(ax_e, reference(entry), "")
    ax_e.set_xlabel("time of impact (s)")
    ax_e.set_ylabel("coefficient of restitution (-)")
    ax_v.set_xlabel("normal speed before impact (m/s)")
    ax_v.set_ylabel("normal speed after impact (m/s)")
    for ax in (ax_e, ax_v):
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.suptitle(title(scenario, name, "restitution", entry))
    return [save(fig, plots_dir, name)]
