"""The surrogate objective of a study over its first two parameters (the
others at the best point): filled contours of the objective the study ranks
by, each target's lab-value contour (where its surface predicts the lab
value: one target alone allows the whole curve), the design points, the best
point and the surrogate optimum (docs/calibrate.md, "Objective")."""

import numpy as np

from .common import PlotError, figure, save
from .study import axis_label, parameter_unit

LEVELS = 161


def grid(study):
    """The first two parameters' values on a LEVELS x LEVELS grid, the others
    at the best point, as the list study.predict takes."""
    a, b = np.meshgrid(study.span(0, LEVELS), study.span(1, LEVELS))
    return [a, b] + [np.full_like(a, study.best[j]) for j in range(2, len(study.paths))]


def plot(study, plots_dir):
    at = grid(study)
    preds = [study.predict(label, at) for label in study.labels]
    if any(p is None for p in preds):
        missing = [lab for lab, p in zip(study.labels, preds) if p is None]
        raise PlotError(f"objective map: no response surface of {', '.join(missing)} in calibration.json")
    f = study.objective(preds)
    fig, axes = figure(1, 1, width=7.5, height=6.0)
    ax = axes[0][0]
    weighted = study.spec.get("objective") != "multiplicative"
    shown = np.log10(np.maximum(f, 1e-6)) if weighted else f
    cs = ax.contourf(at[0], at[1], shown, levels=24, cmap="viridis_r")
    cb = fig.colorbar(cs, ax=ax)
    cb.set_label("log10 weighted squares (-)" if weighted else "multiplicative criterion (-)")
    for k, (label, t, p) in enumerate(zip(study.labels, study.targets, preds)):
        colour = f"C{(k + 1) % 10}"
        v, u = float(t["value"]), float(t["uncertainty"])
        if np.nanmin(p) <= v <= np.nanmax(p):
            ax.contour(at[0], at[1], p, levels=[v], colors=[colour], linewidths=1.8)
            ax.contour(at[0], at[1], p, levels=[v - u, v + u], colors=[colour], linewidths=0.8,
                       linestyles="--")
        ax.plot([], [], "-", color=colour, label=f"{label} = lab {v:.4g} (dashed: \u00b1 {u:.2g})")
    ax.plot(study.runs[study.paths[0]], study.runs[study.paths[1]], "o", ms=4, mfc="white", mec="k",
            label="runs")
    ax.plot(study.best[0], study.best[1], "s", ms=8, color="tab:orange", mec="k", label="best point")
    opt = (study.calibration.get("surrogate_optimum") or {}).get("parameters") or {}
    if study.paths[0] in opt and study.paths[1] in opt:
        ax.plot(opt[study.paths[0]], opt[study.paths[1]], "*", ms=14, color="tab:red", mec="k",
                label=f"surrogate optimum ({opt[study.paths[0]]:.4g}, {opt[study.paths[1]]:.4g})")
    for i, setter in ((0, ax.set_xscale), (1, ax.set_yscale)):
        if study.is_log(i):
            setter("log")
    ax.set_xlabel(axis_label(study.paths[0], parameter_unit(study.paths[0])))
    ax.set_ylabel(axis_label(study.paths[1], parameter_unit(study.paths[1])))
    ax.legend(fontsize=7, loc="best", framealpha=0.85)
    rest = " (the others at the best point)" if len(study.paths) > 2 else ""
    fig.suptitle(f"{study.name}: surrogate objective over the first two parameters{rest}")
    return save(fig, plots_dir, "objective_map")
