"""sliding_angle: the specimen's displacement and rotation on the tilting plate
against the tilt angle, with the sliding onset, the rolling onset and the lab
value marked on the tilt axis."""

from .common import figure, number, read_csv, reference, reference_band, save, series_path, title


def plot(outdir, plots_dir, scenario, name, entry):
    fig, axes = figure(1, 1, width=7.5, height=5.0)
    ax = axes[0][0]
    ax_r = ax.twinx()
    path = series_path(outdir, entry, "series")
    if path:
        s = read_csv(path, required=("time", "tilt", "displacement"))
        ax.plot(s["tilt"], s["displacement"], "-", color="C0", label="displacement along the plate")
        if "rotation" in s:
            ax_r.plot(s["tilt"], s["rotation"], "-", color="C2", label="rotation")
    onset = number(entry, "value")
    if onset is not None:
        ax.axvline(onset, color="C3", ls="--", lw=1.5, label=f"sliding onset {onset:.3g} deg")
    rolling = number(entry, "rolling_angle")
    if rolling is not None:
        ax.axvline(rolling, color="C1", ls="-.", lw=1.2, label=f"rolling onset {rolling:.3g} deg")
    reference_band(ax, reference(entry), "deg", vertical=True)
    ax.set_xlabel("plate tilt (deg)")
    ax.set_ylabel("displacement relative to the plate (m)")
    ax_r.set_ylabel("rotation (rad)", color="C2")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax_r.get_legend_handles_labels()
    if h1 or h2:
        ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper left")
    fig.suptitle(title(scenario, name, "sliding_angle", entry))
    return [save(fig, plots_dir, name)]
