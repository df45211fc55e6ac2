"""A `method: bayesian` study (docs/calibrate_methods.md): the posterior
sample as a corner plot (each parameter's histogram with its mean and 95 %
interval on the diagonal, each pair's scatter below it with the correlation)
and the 95 % interval widths round by round, as a fraction of the range."""

import numpy as np

from .common import PlotError, figure, save
from .study import axis_label, parameter_unit, short


def _section(study):
    section = study.calibration.get("bayesian")
    if not isinstance(section, dict):
        raise PlotError(f"{study.outdir}/calibration.json: no 'bayesian' section")
    return section


def plot_corner(study, plots_dir):
    section = _section(study)
    sample = np.array(section.get("sample") or [], dtype=float)
    n = len(study.paths)
    if sample.ndim != 2 or sample.shape[1] != n or sample.shape[0] == 0:
        raise PlotError(f"{study.outdir}/calibration.json: bayesian.sample: expected rows of {n} values")
    post = section.get("posterior") or {}
    corr = np.array(section.get("correlation") or np.eye(n), dtype=float)
    side = min(max(3.2 * n, 7.5), 12.0)
    fig, axes = figure(n, n, width=side, height=max(side, 4.5))
    for i in range(n):
        for j in range(n):
            ax = axes[i][j]
            if j > i:
                ax.set_visible(False)
                continue
            if i == j:
                ax.hist(sample[:, i], bins=30, range=study.bounds(i), color="C0", alpha=0.7)
                p = post.get(study.paths[i]) or {}
                if "lower_95" in p and "upper_95" in p:
                    ax.axvspan(p["lower_95"], p["upper_95"], color="tab:green", alpha=0.2,
                               label=f"95 %: {p['lower_95']:.4g} \u2013 {p['upper_95']:.4g}")
                if "mean" in p:
                    ax.axvline(p["mean"], color="tab:red", lw=1.2, label=f"mean {p['mean']:.4g}")
                ax.set_xlim(*study.bounds(i))
                ax.set_ylabel("samples (-)")
                ax.legend(fontsize=7)
            else:
                ax.plot(sample[:, j], sample[:, i], ".", ms=2, alpha=0.4, color="C0")
                ax.set_xlim(*study.bounds(j))
                ax.set_ylim(*study.bounds(i))
                ax.text(0.03, 0.95, f"r = {corr[i][j]:+.2f}", transform=ax.transAxes, va="top", fontsize=8,
                        bbox={"fc": "white", "alpha": 0.7, "lw": 0})
                if j == 0:
                    ax.set_ylabel(axis_label(study.paths[i], parameter_unit(study.paths[i])), fontsize=8)
            if i == n - 1 or i == j:
                ax.set_xlabel(axis_label(study.paths[j], parameter_unit(study.paths[j])), fontsize=8)
    fig.suptitle(f"{study.name}: posterior sample\n({sample.shape[0]} points, effective sample size "
                 f"{section.get('effective_sample_size', float('nan')):.0f})")
    return save(fig, plots_dir, "posterior_corner")


def interval_widths(study, rounds):
    """Per round, each parameter's 95 % interval width as a fraction of its range
    (in the unit coordinate: on the log scale, of log(max / min))."""
    out = []
    for r in rounds:
        lo, hi = r.get("lower_95") or {}, r.get("upper_95") or {}
        row = []
        for i, p in enumerate(study.paths):
            if p in lo and p in hi:
                row.append(abs(float(study.coded(i, hi[p]) - study.coded(i, lo[p]))) / 2)
            else:
                row.append(np.nan)
        out.append(row)
    return np.array(out, dtype=float)


def plot_rounds(study, plots_dir):
    section = _section(study)
    rounds = [r for r in section.get("rounds") or [] if isinstance(r, dict)]
    if not rounds:
        raise PlotError(f"{study.outdir}/calibration.json: bayesian.rounds: no rounds")
    widths = interval_widths(study, rounds)
    runs = [r.get("total_points", k + 1) for k, r in enumerate(rounds)]
    fig, axes = figure(1, 1, width=7.0, height=4.5)
    ax = axes[0][0]
    for i, p in enumerate(study.paths):
        ax.plot(runs, widths[:, i], "o-", ms=4, color=f"C{i % 10}", label=short(p))
    ax.set_ylim(0, 1.05)
    ax.set_xlabel("runs so far (-)")
    ax.set_ylabel("95 % interval width / range (-)")
    ax.legend(fontsize=8)
    fig.suptitle(f"{study.name}: posterior interval widths per round (stopped by "
                 f"{section.get('stopped_by', '?')})")
    return save(fig, plots_dir, "posterior_rounds")
