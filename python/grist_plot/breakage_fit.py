"""`grist fit breakage` output (fit.json): the breakage probability of each
size class, the tests at their Hazen plotting positions with the fitted
log-normal (the style of Kruszelnicka et al.'s Fig. 6), and the class
medians against size with the fitted e50 model (their Fig. 7)."""

import math
import os

import numpy as np

from .common import PlotError, figure, load_json, save


def _phi(x):
    return 0.5 * (1 + math.erf(x / math.sqrt(2)))


def _value(entry, key):
    v = entry.get(key)
    return v.get("value") if isinstance(v, dict) else None


def plot_probability(fit, plots_dir, name):
    fig, axes = figure(1, 1, width=7.5, height=4.8)
    ax = axes[0][0]
    classes = fit.get("classes") or []
    if not classes:
        raise PlotError("fit.json: no classes")
    for k, c in enumerate(classes):
        e = np.sort(np.array(c.get("specific_energies") or [], dtype=float))
        p = np.array(c.get("plotting_positions") or [], dtype=float)
        lo, hi = (c.get("size_range") or [c.get("size"), c.get("size")])[:2]
        label = f"{lo * 1e3:.2f}-{hi * 1e3:.2f} mm" if lo != hi else f"{lo * 1e3:.2f} mm"
        colour = f"C{k % 10}"
        if e.size and e.size == p.size:
            ax.plot(e, p, "o", ms=3, color=colour)
        ln = c.get("lognormal") or {}
        e50, sigma = _value(ln, "e50"), _value(ln, "sigma")
        if e50 and sigma and e.size:
            x = np.geomspace(max(e.min() * 0.5, 1e-9), e.max() * 2, 200)
            ax.plot(x, [_phi(math.log(v / e50) / sigma) for v in x], "-", color=colour,
                    label=f"{label}: e50 {e50:.4g} J/kg, sigma {sigma:.3g}")
    ax.set_xscale("log")
    ax.set_ylim(0, 1)
    ax.set_xlabel("specific fracture energy (J/kg)")
    ax.set_ylabel("breakage probability (-)")
    ax.legend(fontsize=8)
    fig.suptitle(f"{name}: breakage probability per size class (log-normal fits)")
    return save(fig, plots_dir, "breakage_probability")


def plot_median_model(fit, plots_dir, name):
    models = [m for m in (fit.get("size_model") or []) if isinstance(m, dict)]
    if not models:
        return None
    fig, axes = figure(1, 1, width=7.0, height=4.5)
    ax = axes[0][0]
    for k, m in enumerate(models):
        sizes = np.array(m.get("sizes") or [], dtype=float)
        medians = np.array(m.get("medians") or [], dtype=float)
        colour = f"C{k % 10}"
        ax.plot(sizes * 1e3, medians, "o", color=colour, label="class medians")
        e_inf, d0, phi = _value(m, "e_inf"), _value(m, "d0"), _value(m, "phi")
        if None not in (e_inf, d0, phi) and sizes.size:
            kp, kst = m.get("k_p") or 0.0, m.get("k_st") or 230e9
            d = np.linspace(sizes.min() * 0.8, sizes.max() * 1.2, 200)
            ax.plot(d * 1e3, e_inf / (1 + kp / kst) * (1 + (d0 / d) ** phi), "-", color=colour,
                    label=f"e50 model: e_inf {e_inf:.4g} J/kg, d0 {d0 * 1e3:.3g} mm, phi {phi:.3g}, "
                          f"R^2 {m.get('r2', float('nan')):.3f}")
    ax.set_xlabel("particle size (mm)")
    ax.set_ylabel("median specific fracture energy e50 (J/kg)")
    ax.legend(fontsize=8)
    fig.suptitle(f"{name}: e50 against size")
    return save(fig, plots_dir, "e50_size_model")


def plot(outdir):
    fit = load_json(os.path.join(outdir, "fit.json"))
    plots_dir = os.path.join(outdir, "plots")
    name = os.path.basename(os.path.abspath(outdir))
    out = [plot_probability(fit, plots_dir, name)]
    m = plot_median_model(fit, plots_dir, name)
    if m:
        out.append(m)
    return out
