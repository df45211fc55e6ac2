"""Per target of a study: the value each run measured against each
parameter (a dot per run, so repeats show their scatter), the response
surface's prediction along that parameter with the others at the best
point, and the lab value as a band (docs/calibrate.md, "Response surfaces")."""

import numpy as np

from .common import FIT_COLOUR, figure, reference_band, save, unit_label
from .study import axis_label, parameter_unit


def plot(study, plots_dir, k):
    label = study.labels[k]
    target = study.targets[k]
    unit = study.target_unit(k)
    n = len(study.paths)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig, axes = figure(rows, cols, width=min(4.2 * cols, 12.0) if cols > 1 else 7.0,
                       height=max(4.5, 3.6 * rows))
    y = study.runs[label]
    surface = study.surfaces.get(label) or {}
    for i, path in enumerate(study.paths):
        ax = axes[i // cols][i % cols]
        x = study.runs[path]
        ok = np.isfinite(y)
        ax.plot(x[ok], y[ok], "o", ms=4, color="C0", alpha=0.8, label=f"runs ({int(ok.sum())})")
        if (~ok).any():
            ax.plot(x[~ok], np.full((~ok).sum(), np.nanmin(y) if ok.any() else 0.0), "x", color="0.5",
                    label="runs without a value")
        line = study.span(i)
        at = [line if j == i else np.full_like(line, study.best[j]) for j in range(n)]
        pred = study.predict(label, at)
        if pred is not None:
            others = ", others at the best point" if n > 1 else ""
            ax.plot(line, pred, "-", color=FIT_COLOUR,
                    label=f"response surface (R\u00b2 {surface.get('r_squared', float('nan')):.3f}){others}")
        reference_band(ax, (float(target["value"]), float(target["uncertainty"])), unit, label="lab value")
        if study.is_log(i):
            ax.set_xscale("log")
        ax.axvline(study.best[i], color="0.4", lw=0.8, ls=":", zorder=0, label="best point")
        ax.set_xlabel(axis_label(path, parameter_unit(path)))
        ax.set_ylabel(unit_label(label, unit))
        ax.legend(fontsize=7)
    for j in range(n, rows * cols):
        axes[j // cols][j % cols].set_visible(False)
    why = "" if surface.get("terms") else f"\nno response surface: {surface.get('error', 'none in calibration.json')}"
    fig.suptitle(f"{study.name}: {label} at each run against each parameter{why}")
    return save(fig, plots_dir, f"target_{label}")
