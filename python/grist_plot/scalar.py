"""packing_fraction, bulk_density, bed_height: the value against time when the
measurement was sampled (`interval`), else the final value, with the lab value
as a band."""

from .common import figure, number, read_csv, reference, reference_band, save, series_path, title, unit_label

QUANTITY = {"packing_fraction": "packing fraction", "bulk_density": "bulk density", "bed_height": "bed height"}


def plot(outdir, plots_dir, scenario, name, entry):
    kind = entry.get("type")
    unit = entry.get("unit") or ""
    fig, axes = figure(1, 1, width=7.0, height=4.5)
    ax = axes[0][0]
    value = number(entry, "value")
    path = series_path(outdir, entry, "series")
    if path:
        s = read_csv(path, required=("time", "value"))
        ax.plot(s["time"], s["value"], ".-", color="C0", label="sampled")
        if value is not None:
            ax.axhline(value, color="C0", ls="--", lw=1, label=f"final {value:.4g} {unit}")
        ax.set_xlabel("time (s)")
    else:
        t = number(entry, "time")
        if value is not None:
            ax.plot([t if t is not None else 0.0], [value], "o", color="C0", ms=8,
                    label=f"{value:.4g} {unit}".rstrip())
        ax.set_xlabel("time of the measurement (s)")
    reference_band(ax, reference(entry), unit)
    ax.set_ylabel(unit_label(QUANTITY.get(kind, kind), unit))
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    fig.suptitle(title(scenario, name, kind, entry))
    return [save(fig, plots_dir, name)]
