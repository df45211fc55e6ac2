"""A `grist calibrate` study folder (docs/output.md, "Calibration studies"):
what its figures share. Reading study.json, runs.csv and calibration.json,
the map between a parameter's value and its coded value, the response
surfaces' predictions and the surrogate objective (docs/calibrate.md)."""

import csv
import math
import os

import numpy as np

from .common import PlotError, load_json, read_rows

# Units of the scenario keys a study usually varies (docs/scenario.md); a
# parameter whose last key is not here is labelled without a unit.
PARAMETER_UNITS = {
    "static_friction": "-", "rolling_friction": "-", "restitution": "-", "twisting_friction": "-",
    "youngs_modulus": "Pa", "shear_modulus": "Pa", "poisson_ratio": "-", "density": "kg/m\u00b3",
    "surface_energy": "J/m\u00b2", "cohesion_energy_density": "J/m\u00b3", "e_inf": "J/kg", "d0": "m",
    "diameter": "m", "count": "-", "duration": "s", "auto": "-",
}

# Units of the measurement fields other than `value` (docs/measurements.md).
FIELD_UNITS = {"discharge_time": "s", "mass_discharged": "kg", "mass_left": "kg", "initial_mass": "kg",
               "angle": "deg", "angle_from_height": "deg", "height": "m", "base_diameter": "m",
               "std": None, "rolling_angle": "deg", "energy": "J", "energy_per_mass": "J/kg"}


def parameter_unit(path):
    key = str(path).replace("]", "").split(".")[-1]
    return PARAMETER_UNITS.get(key)


class Study:
    """The parts of a study folder every figure needs."""

    def __init__(self, outdir):
        self.outdir = outdir
        self.spec = load_json(os.path.join(outdir, "study.json"))
        self.calibration = load_json(os.path.join(outdir, "calibration.json"))
        self.name = os.path.splitext(os.path.basename(str(self.spec.get("study") or outdir)))[0] or "study"
        params = self.spec.get("parameters")
        targets = self.spec.get("targets")
        if not isinstance(params, list) or not params or not all(isinstance(p, dict) for p in params):
            raise PlotError(f"{os.path.join(outdir, 'study.json')}: 'parameters': expected a list of "
                            "{path, min, max, scale}")
        if not isinstance(targets, list) or not all(isinstance(t, dict) for t in targets):
            raise PlotError(f"{os.path.join(outdir, 'study.json')}: 'targets': expected a list")
        self.parameters = params
        self.paths = [str(p.get("path")) for p in params]
        self.targets = targets
        self.labels = [target_label(t) for t in targets]
        self.runs = read_runs(os.path.join(outdir, "runs.csv"), self.paths, self.labels)
        self.surfaces = {s.get("target"): s for s in self.calibration.get("surfaces") or []
                         if isinstance(s, dict)}
        best = self.calibration.get("best_point") or {}
        bp = best.get("parameters") if isinstance(best, dict) else None
        self.best = [float(bp[p]) if isinstance(bp, dict) and p in bp else self.centre(i)
                     for i, p in enumerate(self.paths)]
        self._units = None

    # The value <-> coded map of docs/calibrate.md, "Parameter values".
    def is_log(self, i):
        return self.parameters[i].get("scale") == "log"

    def bounds(self, i):
        return float(self.parameters[i]["min"]), float(self.parameters[i]["max"])

    def coded(self, i, v):
        lo, hi = self.bounds(i)
        v = np.asarray(v, dtype=float)
        u = np.log(v / lo) / math.log(hi / lo) if self.is_log(i) else (v - lo) / (hi - lo)
        return 2 * u - 1

    def centre(self, i):
        lo, hi = self.bounds(i)
        return math.sqrt(lo * hi) if self.is_log(i) else 0.5 * (lo + hi)

    def span(self, i, n=101):
        lo, hi = self.bounds(i)
        return np.geomspace(lo, hi, n) if self.is_log(i) else np.linspace(lo, hi, n)

    def predict(self, label, values):
        """The response surface of `label` at parameter values (a list, one array per
        parameter, broadcast together), or None when the study has no surface for it."""
        s = self.surfaces.get(label)
        if not s or not s.get("terms") or not s.get("coefficients"):
            return None
        x = [self.coded(i, v) for i, v in enumerate(values)]
        term_value = {"1": lambda: np.ones(np.broadcast(*x).shape)}
        for i, p in enumerate(self.paths):
            term_value[p] = lambda i=i: x[i]
            term_value[f"{p}^2"] = lambda i=i: x[i] ** 2
            for j in range(i + 1, len(self.paths)):
                term_value[f"{p}*{self.paths[j]}"] = lambda i=i, j=j: x[i] * x[j]
        y = 0.0
        for term, b in zip(s["terms"], s["coefficients"]):
            if term not in term_value:
                raise PlotError(f"{os.path.join(self.outdir, 'calibration.json')}: surface of '{label}': "
                                f"term '{term}' is not a product of the study's parameters")
            y = y + float(b) * term_value[term]()
        return y

    def objective(self, predictions):
        """The study's objective (docs/calibrate.md, "Objective") of a list of predicted
        target arrays; the multiplicative one normalised over the arrays given."""
        d = [np.abs(y - float(t["value"])) / float(t["uncertainty"]) for y, t in zip(predictions, self.targets)]
        w = [float(t.get("weight", 1.0)) for t in self.targets]
        if self.spec.get("objective") == "multiplicative":
            out = 1.0
            for di, wi in zip(d, w):
                lo, hi = float(np.min(di)), float(np.max(di))
                out = out * (((di - lo) / (hi - lo)) ** wi if hi > lo else 1.0)
            return out
        return sum(wi * di ** 2 for di, wi in zip(d, w))

    def target_unit(self, k):
        """The unit of target k, read from the first run's results.json."""
        if self._units is None:
            self._units = {}
            for folder in self.runs.get("folders", []):
                path = os.path.join(self.outdir, "runs", folder, "results.json")
                if os.path.exists(path):
                    try:
                        self._units = load_json(path).get("measurements") or {}
                    except PlotError:
                        continue
                    break
        t = self.targets[k]
        field = t.get("field", "value")
        if field != "value":
            return FIELD_UNITS.get(field)
        entry = self._units.get(t.get("measurement"))
        return entry.get("unit") if isinstance(entry, dict) else None


def target_label(t):
    """`measurement` or `measurement.field`: the column name of runs.csv."""
    m, f = str(t.get("measurement")), t.get("field", "value")
    return m if f in (None, "value") else f"{m}.{f}"


def read_runs(path, paths, labels):
    """runs.csv as numpy arrays: 'point', 'repeat', each parameter and each target
    (NaN where a run has no value), and 'folders' (runs/pNNNN_rKK)."""
    rows = read_rows(path, " (is this a grist calibrate study folder?)")
    header = rows[0]
    for name in ["point", "repeat"] + list(paths) + list(labels):
        if name not in header:
            raise PlotError(f"{path}: line 1: expected a column '{name}', found {', '.join(header)}")
    out = {h: [] for h in ["point", "repeat"] + list(paths) + list(labels)}
    for line, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise PlotError(f"{path}: line {line}: expected {len(header)} values, found {len(row)}")
        cells = dict(zip(header, row))
        for h in out:
            cell = cells[h].strip()
            try:
                out[h].append(float(cell) if cell else math.nan)
            except ValueError:
                raise PlotError(f"{path}: line {line}, column '{h}': expected a number, found '{cell}'") from None
    runs = {h: np.asarray(v, dtype=float) for h, v in out.items()}
    runs["folders"] = [f"p{int(p):04d}_r{int(r):02d}" for p, r in zip(runs["point"], runs["repeat"])]
    return runs


def short(path):
    """A parameter path short enough for an axis: 'interactions[glass,glass].restitution'
    stays whole, a long one keeps its last two steps."""
    path = str(path)
    if len(path) <= 48:
        return path
    return "\u2026" + ".".join(path.split(".")[-2:])


def axis_label(path, unit):
    return f"{short(path)} ({unit})" if unit else short(path)
