"""repose_angle: the heap silhouette of each half-plane with the line fitted
to its flank drawn on it, and the angle of each half-plane against the lab
value."""

import numpy as np

from .common import (FIT_COLOUR, PlotError, figure, number, read_csv, reference, reference_band, save,
                     series_path, title)


def fit_segment(half_plane):
    """The fitted flank line of one half-plane as its two end points
    ((r_min, z(r_min)), (r_max, z(r_max))), z(r) = intercept + slope * r:
    the line the measurement fitted, drawn only over the band it was fitted on."""
    slope = float(half_plane["slope"])
    intercept = float(half_plane["intercept"])
    r0, r1 = float(half_plane["r_min"]), float(half_plane["r_max"])
    return (r0, intercept + slope * r0), (r1, intercept + slope * r1)


def plot(outdir, plots_dir, scenario, name, entry):
    halves = entry.get("half_planes") or []
    profile = None
    path = series_path(outdir, entry, "profile")
    if path:
        profile = read_csv(path, required=("half_plane", "r", "z", "fitted"))
    fig, axes = figure(1, 2, width=11.0, height=4.5)
    ax, ax_angle = axes[0]
    colours = [f"C{k % 10}" for k in range(max(len(halves), 1))]
    if profile is not None:
        ids = profile["half_plane"].astype(int)
        for k in sorted(set(ids.tolist())):
            sel = ids == k
            r, z, fitted = profile["r"][sel], profile["z"][sel], profile["fitted"][sel] > 0.5
            c = colours[k % len(colours)]
            ax.plot(r, z, "-", color=c, lw=0.8, alpha=0.6)
            ax.plot(r[fitted], z[fitted], "o", color=c, ms=3)
            ax.plot(r[~fitted], z[~fitted], "o", color=c, ms=3, mfc="none", alpha=0.6)
    fitted_lines = 0
    for k, hp in enumerate(halves):
        if hp.get("ok") is False:
            continue  # too few surface points in the band: no line was fitted, the profile still shows
        try:
            (r0, z0), (r1, z1) = fit_segment(hp)
        except (KeyError, TypeError, ValueError):
            raise PlotError(f"{outdir}/results.json: measurements.{name}.half_planes[{k}]: expected slope, "
                            f"intercept, r_min and r_max") from None
        ax.plot([r0, r1], [z0, z1], "-", color=FIT_COLOUR, lw=2, label=None if fitted_lines else "fitted flank")
        fitted_lines += 1
    ax.set_xlabel("r, distance from the heap axis (m)")
    ax.set_ylabel("z, height of the surface (m)")
    ax.set_title("silhouette per half-plane (filled: inside the fit band)", fontsize=9)
    if fitted_lines:
        ax.legend(loc="upper right", fontsize=8)

    az = np.array([number(h, "azimuth") or 0.0 for h in halves])
    ang = np.array([number(h, "angle") or np.nan for h in halves])
    if len(halves):
        ax_angle.plot(az, ang, "o", color="C0", label="half-plane fit")
    mean = number(entry, "value")
    if mean is not None:
        std = number(entry, "std") or 0.0
        ax_angle.axhline(mean, color="C0", lw=1.5, label=f"mean {mean:.3g} \u00b1 {std:.2g} deg")
        if std > 0:
            ax_angle.axhspan(mean - std, mean + std, color="C0", alpha=0.12)
    h = number(entry, "angle_from_height")
    if h is not None:
        ax_angle.axhline(h, color="C1", ls="--", lw=1.2, label=f"atan(2h/D) {h:.3g} deg")
    reference_band(ax_angle, reference(entry), "deg")
    ax_angle.set_xlabel("azimuth of the half-plane (deg)")
    ax_angle.set_ylabel("angle of repose (deg)")
    ax_angle.set_title("angle per half-plane", fontsize=9)
    if ax_angle.get_legend_handles_labels()[0]:
        ax_angle.legend(fontsize=8)
    fig.suptitle(title(scenario, name, "repose_angle", entry))
    return [save(fig, plots_dir, name)]

