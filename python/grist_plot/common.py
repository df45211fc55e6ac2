"""What every figure shares: reading the run's files, titles, reference bands,
and writing a PNG atomically (a reader never sees half a figure)."""

import csv
import json
import os
import re

import matplotlib

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REFERENCE_COLOUR = "tab:green"
FIT_COLOUR = "tab:red"


class PlotError(Exception):
    """Bad or missing input, named by file: exit code 2."""


def load_json(path):
    """The parsed JSON object in `path`, or a PlotError naming the file."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except FileNotFoundError:
        raise PlotError(f"{path}: no such file (is this a grist output folder?)") from None
    except json.JSONDecodeError as e:
        raise PlotError(f"{path}: line {e.lineno}, column {e.colno}: not valid JSON ({e.msg})") from None
    except (OSError, UnicodeDecodeError) as e:
        raise PlotError(f"{path}: cannot be read ({e})") from None
    if not isinstance(data, dict):
        raise PlotError(f"{path}: expected a JSON object, found {type(data).__name__}")
    return data


def read_rows(path, missing_hint=""):
    """The rows of a CSV file, the header first; a missing, unreadable or
    empty file is a PlotError naming it (`missing_hint` says what it should be)."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except FileNotFoundError:
        raise PlotError(f"{path}: no such file{missing_hint}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise PlotError(f"{path}: cannot be read ({e})") from None
    if not rows:
        raise PlotError(f"{path}: empty (expected a header line)")
    return rows


def read_csv(path, required=()):
    """The columns of a grist CSV series as a dict name -> numpy array of floats.

    `required` names the columns the caller needs; a missing one, a missing
    file or a cell that is not a number is a PlotError naming the file."""
    rows = read_rows(path)
    header = [h.strip() for h in rows[0]]
    for name in required:
        if name not in header:
            raise PlotError(f"{path}: line 1: expected a column '{name}', found {', '.join(header)}")
    cols = {h: [] for h in header}
    for line, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise PlotError(f"{path}: line {line}: expected {len(header)} values, found {len(row)}")
        for h, cell in zip(header, row):
            try:
                cols[h].append(float(cell))
            except ValueError:
                raise PlotError(f"{path}: line {line}, column '{h}': expected a number, found '{cell}'") from None
    return {h: np.asarray(v, dtype=float) for h, v in cols.items()}


def series_path(outdir, entry, key):
    """OUTDIR/<entry[key]> when the entry names a file under that key, else None."""
    rel = entry.get(key)
    if not isinstance(rel, str) or not rel:
        return None
    return os.path.join(outdir, rel)


def number(entry, key):
    """entry[key] as a float, or None when it is absent, null or not a number."""
    v = entry.get(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return None
    return float(v)


def reference(entry):
    """(value, uncertainty) of the entry's lab reference, or None."""
    ref = entry.get("reference")
    if not isinstance(ref, dict):
        return None
    v = number(ref, "value")
    if v is None:
        return None
    u = number(ref, "uncertainty") or 0.0
    return v, abs(u)


def title(scenario, name, kind=None, entry=None):
    """'<scenario>: <measurement> (<type>)', with the reason when there is no value."""
    text = f"{scenario}: {name}" + (f" ({kind})" if kind else "")
    if entry is not None and entry.get("value") is None and entry.get("reason"):
        text += f"\nno value: {entry['reason']}"
    return text


def reference_band(ax, ref, unit, vertical=False, label="lab reference"):
    """The lab value +/- its uncertainty as a shaded band (horizontal: a y range)."""
    if ref is None:
        return
    v, u = ref
    unit = "" if unit == "-" else unit
    text = f"{label} {v:.4g} \u00b1 {u:.2g} {unit}".rstrip()
    span = ax.axvspan if vertical else ax.axhspan
    line = ax.axvline if vertical else ax.axhline
    if u > 0:
        span(v - u, v + u, color=REFERENCE_COLOUR, alpha=0.25, label=text, zorder=0)
        line(v, color=REFERENCE_COLOUR, lw=0.8, zorder=0)
    else:
        line(v, color=REFERENCE_COLOUR, lw=1.5, label=text, zorder=0)


def figure(nrows=1, ncols=1, width=7.0, height=4.5):
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False, constrained_layout=True)
    return fig, axes


def file_stem(name):
    """A measurement name as a file name: anything but letters, digits, '-', '_' and '.' becomes '_'."""
    stem = re.sub(r"[^A-Za-z0-9_.-]", "_", str(name)).lstrip(".")
    return stem or "measurement"


def save(fig, plots_dir, name):
    """Writes plots_dir/<file_stem(name)>.png via a temporary name and a rename; returns the path."""
    stem = file_stem(name)
    os.makedirs(plots_dir, exist_ok=True)
    final = os.path.join(plots_dir, f"{stem}.png")
    tmp = os.path.join(plots_dir, f".{stem}.png.tmp.{os.getpid()}")
    try:
        fig.savefig(tmp, format="png", dpi=120)
        os.replace(tmp, final)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.remove(tmp)
    return final


def unit_label(quantity, unit):
    return f"{quantity} ({unit})" if unit and unit != "-" else f"{quantity} (-)"
