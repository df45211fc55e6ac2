"""product_size: the product's cumulative passing against sieve size (log
axis), with the measured PSD when the scenario gives one, the dust size and
the feed size."""

import numpy as np

from .common import figure, number, save, title


def plot(outdir, plots_dir, scenario, name, entry):
    del outdir
    fig, axes = figure(1, 1, width=7.0, height=4.5)
    ax = axes[0][0]
    sieves = np.array(entry.get("sieves") or [], dtype=float) * 1e3  # mm
    passing = np.array(entry.get("passing") or [], dtype=float) * 100
    if sieves.size and sieves.size == passing.size:
        ax.plot(sieves, passing, "o-", color="C0", label="simulated product")
    measured = entry.get("measured_passing")
    if measured and len(measured) == sieves.size:
        ax.plot(sieves, np.array(measured, dtype=float) * 100, "s--", color="C1", label="measured")
        err = number(entry, "psd_mean_error")
        if err is not None:
            ax.plot([], [], " ", label=f"mean relative error {100 * err:.1f} %")
    dust = number(entry, "dust_size")
    if dust is not None:
        ax.axvline(dust * 1e3, color="0.5", ls=":", lw=1, label=f"dust below {dust * 1e3:.3g} mm")
    feed = number(entry, "feed_size")
    if feed is not None:
        ax.axvline(feed * 1e3, color="C2", ls="-.", lw=1, label=f"feed {feed * 1e3:.3g} mm")
    ax.set_xscale("log")
    ax.set_ylim(0, 105)
    ax.set_xlabel("sieve opening (mm)")
    ax.set_ylabel("cumulative passing (% by mass)")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    fig.suptitle(title(scenario, name, "product_size", entry))
    return [save(fig, plots_dir, name)]
