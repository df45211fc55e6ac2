"""A repeat folder (summary.json): for each measurement, the value of every
run, their mean and the sample standard deviation as a band, and the lab value."""

import numpy as np

from .common import figure, number, reference, reference_band, save, unit_label


def spread(values):
    """(mean, sample std (n-1), count) of the runs that have a value (None skipped)."""
    v = np.array([x for x in values if isinstance(x, (int, float)) and not isinstance(x, bool)], float)
    if v.size == 0:
        return None, None, 0
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else 0.0, int(v.size)


def plot(plots_dir, summary, name, entry):
    scenario = summary.get("name") or "grist"
    runs = summary.get("runs") or []
    stats = entry.get("value") if isinstance(entry.get("value"), dict) else {}
    values = stats.get("values") or []
    unit = entry.get("unit") or ""
    fig, axes = figure(1, 1, width=7.0, height=4.5)
    ax = axes[0][0]
    idx = np.arange(len(values))
    y = np.array([v if isinstance(v, (int, float)) and not isinstance(v, bool) else np.nan for v in values], float)
    ax.plot(idx, y, "o", color="C0", ms=7, label="run")
    for k in np.flatnonzero(np.isnan(y)):
        ax.annotate("no value", (k, 0), xycoords=("data", "axes fraction"), xytext=(0, 4),
                    textcoords="offset points", ha="center", fontsize=7, color="C3")
    mean, std = number(stats, "mean"), number(stats, "std")
    if mean is None:
        mean, std, _ = spread(values)
    if mean is not None:
        ax.axhline(mean, color="C0", lw=1.5, label=f"mean {mean:.4g} {unit}".rstrip())
        if std:
            ax.axhspan(mean - std, mean + std, color="C0", alpha=0.15, label=f"\u00b1 std {std:.2g}")
    reference_band(ax, reference(entry), unit)
    ax.set_xticks(idx)
    ax.set_xticklabels([str(r).replace("repeat_", "") for r in runs] if len(runs) == len(values)
                       else [str(k) for k in idx])
    ax.set_xlabel("repeat (run k, its own seed)")
    ax.set_ylabel(unit_label(name, unit))
    ax.legend(fontsize=8)
    count = number(stats, "count")
    fig.suptitle(f"{scenario}: {name} ({entry.get('type', '?')}) over "
                 f"{int(count) if count is not None else len(values)} of {len(values)} runs")
    return save(fig, plots_dir, f"repeat_{name}")
