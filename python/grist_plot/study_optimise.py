"""A `method: optimise` study (docs/calibrate_methods.md): the weighted
misfit of every evaluation against its run number on a log scale, with the
best so far, and the path of the points the optimiser chose."""

import numpy as np

from .common import PlotError, figure, save
from .study import axis_label, parameter_unit


def plot(study, plots_dir):
    section = study.calibration.get("optimise") or {}
    history = [h for h in section.get("history") or [] if isinstance(h, dict)]
    if not history:
        raise PlotError(f"{study.outdir}/calibration.json: optimise.history: no evaluations")
    misfit = np.array([h.get("misfit") if isinstance(h.get("misfit"), (int, float)) else np.nan
                       for h in history], dtype=float)
    values = np.array([[float((h.get("parameters") or {}).get(p, np.nan)) for p in study.paths] for h in history])
    run = np.arange(1, len(history) + 1)
    fig, axes = figure(1, 2, width=11.0, height=4.6)
    ax = axes[0][0]
    shown = np.maximum(misfit, 1e-12)  # a misfit of exactly 0 still gets a place on the log axis
    ax.semilogy(run, shown, "o-", ms=4, color="C0", lw=0.8, label="evaluation")
    ax.semilogy(run, np.fmin.accumulate(shown), "-", color="tab:red", lw=1.5, drawstyle="steps-post", label="best so far")
    ax.set_xlabel("run (evaluation number)")
    ax.set_ylabel("misfit \u03a3 w ((y \u2212 lab) / u)\u00b2 (-)")
    ax.legend(fontsize=8)
    ax = axes[0][1]
    best = section.get("best") or {}
    bp = best.get("parameters") or {}
    if len(study.paths) >= 2:
        ax.plot(values[:, 0], values[:, 1], "-", color="0.6", lw=0.8, zorder=1)
        sc = ax.scatter(values[:, 0], values[:, 1], c=run, cmap="viridis", s=22, zorder=2)
        fig.colorbar(sc, ax=ax).set_label("run (-)")
        ax.plot(values[0, 0], values[0, 1], "o", ms=10, mfc="none", mec="k", label="start")
        if study.paths[0] in bp and study.paths[1] in bp:
            ax.plot(bp[study.paths[0]], bp[study.paths[1]], "*", ms=14, color="tab:red", mec="k",
                    label=f"best ({bp[study.paths[0]]:.4g}, {bp[study.paths[1]]:.4g})")
        for i, setter, lim in ((0, ax.set_xscale, ax.set_xlim), (1, ax.set_yscale, ax.set_ylim)):
            lim(*study.bounds(i))
            if study.is_log(i):
                setter("log")
        ax.set_xlabel(axis_label(study.paths[0], parameter_unit(study.paths[0])))
        ax.set_ylabel(axis_label(study.paths[1], parameter_unit(study.paths[1])))
    else:
        ax.plot(run, values[:, 0], "o-", ms=4, lw=0.8, color="C0", label="evaluation")
        if study.paths[0] in bp:
            ax.axhline(bp[study.paths[0]], color="tab:red", lw=1.0, label=f"best {bp[study.paths[0]]:.4g}")
        ax.set_ylim(*study.bounds(0))
        if study.is_log(0):
            ax.set_yscale("log")
        ax.set_xlabel("run (evaluation number)")
        ax.set_ylabel(axis_label(study.paths[0], parameter_unit(study.paths[0])))
    ax.legend(fontsize=8)
    fig.suptitle(f"{study.name}: {section.get('algorithm', 'optimiser')}, {len(history)} runs, "
                 f"stopped by {section.get('stopped_by', '?')}")
    return save(fig, plots_dir, "optimise")
