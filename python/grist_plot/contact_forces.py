"""contact_forces: the distribution of normal contact forces (scaled by the
mean) and the orientation of the contact normals, all and strong contacts."""

import numpy as np

from .common import figure, number, reference, save, title, REFERENCE_COLOUR


def plot(outdir, plots_dir, scenario, name, entry):
    del outdir
    fig, axes = figure(1, 2, width=11.0, height=4.5)
    ax_h, ax_o = axes[0]
    hist = entry.get("histogram") if isinstance(entry.get("histogram"), dict) else {}
    edges, counts = np.asarray(hist.get("edges") or [], float), np.asarray(hist.get("counts") or [], float)
    if edges.size >= 2 and counts.size == edges.size - 1:
        ax_h.stairs(counts, edges, fill=True, alpha=0.6, color="C0", label="contacts")
        ax_h.set_yscale("log" if counts.max() > 100 * max(counts[counts > 0].min(), 1) else "linear")
    ax_h.axvline(1.0, color="C3", ls="--", lw=1, label="mean force")
    mean = number(entry, "value")
    ref = reference(entry)
    if ref is not None and mean:
        # The lab mean on the same f / <f> axis: where it falls against this run's mean.
        v, u = ref
        ax_h.axvspan((v - u) / mean, (v + u) / mean, color=REFERENCE_COLOUR, alpha=0.25,
                     label=f"lab mean {v:.4g} \u00b1 {u:.2g} N")
    info = f"mean {mean:.4g} N" if mean is not None else "no mean"
    for key, text in (("count", "contacts"), ("strong_fraction", "strong fraction")):
        v = number(entry, key)
        if v is not None:
            info += f", {text} {v:.4g}"
    ax_h.set_title(info, fontsize=9)
    ax_h.set_xlabel("normal force / mean normal force (-)")
    ax_h.set_ylabel("contacts per bin")
    orient = entry.get("orientation") if isinstance(entry.get("orientation"), dict) else {}
    oe = np.asarray(orient.get("edges_deg") or [], float)
    for key, colour, label in (("all", "C0", "all contacts"), ("strong", "C3", "strong (above the mean)")):
        c = np.asarray(orient.get(key) or [], float)
        if oe.size >= 2 and c.size == oe.size - 1 and c.sum() > 0:
            ax_o.stairs(c / c.sum(), oe, color=colour, lw=1.5, label=label)
    ax_o.set_xlabel("angle of the contact normal from the vertical (deg)")
    ax_o.set_ylabel("share of contacts (-)")
    for ax in (ax_h, ax_o):
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.suptitle(title(scenario, name, "contact_forces", entry))
    return [save(fig, plots_dir, name)]
