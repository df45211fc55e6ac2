"""force_displacement: the compression curve with the peak, the rupture point
and the energy absorbed up to rupture shaded (the area under the curve)."""

import numpy as np

from .common import figure, number, read_csv, reference, reference_band, save, series_path, title


def energy_area(displacement, force, upto=None):
    """The work done on the specimen, J: the trapezoid integral of force over
    displacement from the first sample to `upto` (m; None = the last sample),
    the curve cut at `upto` by linear interpolation. Returns (energy, d, f)
    with d, f the polygon that is shaded."""
    d = np.asarray(displacement, dtype=float)
    f = np.asarray(force, dtype=float)
    if upto is not None:
        keep = d < upto
        d_cut, f_cut = d[keep], f[keep]
        if d.size and d[0] <= upto <= d[-1]:
            d_cut = np.append(d_cut, upto)
            f_cut = np.append(f_cut, np.interp(upto, d, f))
        d, f = d_cut, f_cut
    if d.size < 2:
        return 0.0, d, f
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(d))), d, f


def plot(outdir, plots_dir, scenario, name, entry):
    fig, axes = figure(1, 1, width=7.5, height=5.0)
    ax = axes[0][0]
    rupture = entry.get("rupture") if isinstance(entry.get("rupture"), dict) else None
    path = series_path(outdir, entry, "curve")
    if path:
        c = read_csv(path, required=("displacement", "force"))
        upto = number(rupture, "displacement") if rupture else None
        energy, d, f = energy_area(c["displacement"], c["force"], upto)
        e_json = number(entry, "energy")
        e_text = f"{e_json:.4g}" if e_json is not None else f"{energy:.4g}"
        ax.fill_between(d, 0, f, color="C0", alpha=0.2,
                        label=f"energy to {'rupture' if rupture else 'the end'} {e_text} J")
        cell = entry.get("load_cell")
        where = f"on the load cell {cell}" if isinstance(cell, str) else f"on {entry.get('wall', 'the wall')}"
        ax.plot(c["displacement"], c["force"], "-", color="C0", label=f"force {where}")
    peak, dpeak = number(entry, "value"), number(entry, "peak_displacement")
    if peak is not None and dpeak is not None:
        ax.plot([dpeak], [peak], "^", color="C1", ms=8, label=f"peak {peak:.4g} N")
    if rupture and number(rupture, "force") is not None and number(rupture, "displacement") is not None:
        ax.plot([rupture["displacement"]], [rupture["force"]], "X", color="C3", ms=10,
                label=f"rupture {rupture['force']:.4g} N at {rupture['displacement']:.3g} m")
    reference_band(ax, reference(entry), "N", label="lab peak force")
    ax.set_xlabel("displacement (m)")
    ax.set_ylabel("force (N)")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    fig.suptitle(title(scenario, name, "force_displacement", entry))
    return [save(fig, plots_dir, name)]
