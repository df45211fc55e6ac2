"""dynamic_repose_angle: the drum's free surface in the last frame with the
line fitted to it, and the angle of every frame against time with the
averaging window and the lab value."""

import numpy as np

from .common import FIT_COLOUR, figure, number, read_csv, reference, reference_band, save, series_path, title


def surface_line(last_fit, x):
    """z = intercept + slope * x over the fitted points' x range (end points)."""
    slope, intercept = float(last_fit["slope"]), float(last_fit["intercept"])
    x0, x1 = float(np.min(x)), float(np.max(x))
    return (x0, intercept + slope * x0), (x1, intercept + slope * x1)


def plot(outdir, plots_dir, scenario, name, entry):
    fig, axes = figure(1, 2, width=11.0, height=4.5)
    ax_s, ax_t = axes[0]
    path = series_path(outdir, entry, "profile")
    if path:
        prof = read_csv(path, required=("x", "z", "fitted"))
        fitted = prof["fitted"] > 0.5
        ax_s.plot(prof["x"][fitted], prof["z"][fitted], "o", ms=3, color="C0", label="surface (fitted)")
        ax_s.plot(prof["x"][~fitted], prof["z"][~fitted], "o", ms=3, mfc="none", color="C0", alpha=0.6,
                  label="surface (outside the fit)")
        fit = entry.get("last_fit")
        if isinstance(fit, dict) and fitted.any():
            (x0, z0), (x1, z1) = surface_line(fit, prof["x"][fitted])
            ax_s.plot([x0, x1], [z0, z1], "-", lw=2, color=FIT_COLOUR, label="fitted line")
        ax_s.set_aspect("equal", adjustable="datalim")
        ax_s.legend(fontsize=8)
    ax_s.set_xlabel("x along the surface (m)")
    ax_s.set_ylabel("z, up (m)")
    ax_s.set_title("free surface, last frame", fontsize=9)

    path = series_path(outdir, entry, "series")
    if path:
        s = read_csv(path, required=("time", "angle"))
        ax_t.plot(s["time"], s["angle"], ".-", lw=0.8, color="C0", label="angle per frame")
    win = entry.get("window")
    if isinstance(win, list) and len(win) == 2 and all(isinstance(w, (int, float)) for w in win):
        ax_t.axvspan(win[0], win[1], color="0.85", zorder=0, label="averaging window")
    mean = number(entry, "value")
    if mean is not None:
        ax_t.axhline(mean, color="C0", lw=1.5, ls="--", label=f"mean {mean:.3g} deg")
    reference_band(ax_t, reference(entry), "deg")
    ax_t.set_xlabel("time (s)")
    ax_t.set_ylabel("dynamic angle of repose (deg)")
    ax_t.set_title("angle against time", fontsize=9)
    if ax_t.get_legend_handles_labels()[0]:
        ax_t.legend(fontsize=8)
    fig.suptitle(title(scenario, name, "dynamic_repose_angle", entry))
    return [save(fig, plots_dir, name)]
