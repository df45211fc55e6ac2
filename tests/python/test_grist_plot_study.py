"""grist_plot on synthetic `grist calibrate` study folders (study.json,
runs.csv, calibration.json in the formats of docs/output.md): each method
gets its own set of figures, every one a valid PNG, and the helpers that
decide what is drawn give the values computed here by hand.

Run: PYTHONPATH=python /usr/bin/python3 tests/python/test_grist_plot_study.py
(ctest: python_grist_plot_study)."""

import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_grist_plot import PngChecks, run_main, write_json  # noqa: E402

from grist_plot.study import Study  # noqa: E402
from grist_plot.study_bayesian import interval_widths  # noqa: E402

E = "interactions[a,a].restitution"
MU = "interactions[a,a].static_friction"
K = "materials.a.youngs_modulus"


def quadratic(terms, coefficients):
    return {"terms": terms, "coefficients": coefficients, "r_squared": 0.99}


def study_folder(d, params, method, with_section=None, objective="weighted_squares"):
    """A study over `params` ((path, min, max, scale) each) with one target
    'bounce' (lab 0.6 +/- 0.02) whose surface is 0.6 + 0.3 x_0 (+ 0.1 x_1 x_0
    with two parameters), nine runs on a 3^k grid or fewer, two repeats of the first."""
    paths = [p[0] for p in params]
    write_json(os.path.join(d, "study.json"), {
        "study": "examples/studies/synthetic.yaml", "objective": objective, "method": {"type": method},
        "parameters": [{"path": p, "min": lo, "max": hi, "scale": s} for p, lo, hi, s in params],
        "targets": [{"measurement": "bounce", "field": "value", "value": 0.6, "uncertainty": 0.02, "weight": 1}]})
    rows, points = [], []
    levels = [[lo, math.sqrt(lo * hi) if s == "log" else (lo + hi) / 2, hi] for _, lo, hi, s in params]
    grid = np.array(np.meshgrid(*levels, indexing="ij")).reshape(len(params), -1).T
    for p, v in enumerate(grid):
        for r in range(2 if p == 0 else 1):
            y = "" if p == 1 else repr(0.3 + 0.1 * p + 0.01 * r)  # point 1 failed: no value
            rows.append([str(p), str(r), str(1000 + p)] + [repr(float(x)) for x in v] + [y, "ok" if y else "failed"])
        points.append({"point": p, "parameters": dict(zip(paths, map(float, v)))})
    with open(os.path.join(d, "runs.csv"), "w") as f:
        f.write(",".join(["point", "repeat", "seed"] + [f'"{p}"' for p in paths] + ["bounce", "status"]) + "\n")
        for row in rows:
            f.write(",".join(row) + "\n")
    terms = ["1"] + paths + ([f"{paths[0]}*{paths[1]}"] if len(paths) > 1 else []) + [f"{p}^2" for p in paths]
    coeffs = [0.6, 0.3] + [0.0] * (len(paths) - 1) + ([0.1] if len(paths) > 1 else []) + [0.0] * len(paths)
    cal = {"points": points, "best_point": {"point": 0, "parameters": dict(zip(paths, grid[4 % len(grid)]))},
           "surfaces": [dict(quadratic(terms, coeffs), target="bounce")],
           "surrogate_optimum": {"parameters": dict(zip(paths, grid[4 % len(grid)]))}}
    if with_section:
        cal[method] = with_section
    write_json(os.path.join(d, "calibration.json"), cal)


def optimise_section(paths):
    history = [{"parameters": {p: 0.5 - 0.1 / (k + 1) for p in paths}, "misfit": 10.0 ** -k,
                "measured": {"bounce": 0.6}} for k in range(6)]
    return {"algorithm": "bobyqa", "history": history, "best": history[-1], "runs_used": 6, "stopped_by": "xtol_rel"}


def bayesian_section(params):
    rng = np.random.default_rng(1)
    sample = [[rng.uniform(lo, hi) for _, lo, hi, _ in params] for _ in range(300)]
    post = {p: {"mean": (lo + hi) / 2, "sd": 0.1, "lower_95": lo + 0.1 * (hi - lo), "upper_95": hi - 0.1 * (hi - lo)}
            for p, lo, hi, _ in params}
    rounds = [{"total_points": 10 + 4 * k, "new_points": 4,
               "lower_95": {p: lo + 0.05 * k * (hi - lo) for p, lo, hi, _ in params},
               "upper_95": {p: hi - 0.05 * k * (hi - lo) for p, lo, hi, _ in params}} for k in range(3)]
    n = len(params)
    return {"posterior": post, "correlation": np.eye(n).tolist(), "sample": sample, "rounds": rounds,
            "effective_sample_size": 900.0, "stopped_by": "tolerance"}


ONE = [(E, 0.3, 0.9, "linear")]
TWO = [(E, 0.3, 0.9, "linear"), (MU, 0.1, 0.9, "linear")]


class TestStudyFigures(unittest.TestCase, PngChecks):
    def figures(self, params, method, section=None):
        with tempfile.TemporaryDirectory() as d:
            study_folder(d, params, method, section)
            rc, out, err = run_main(d)
            self.assertEqual(rc, 0, err)
            names = sorted(os.listdir(os.path.join(d, "plots")))
            for n in names:
                self.assertPng(os.path.join(d, "plots", n))
            self.assertEqual(sorted(out.split()), [os.path.join(d, "plots", n) for n in names])
            return names

    def test_a_design_over_one_parameter_gets_the_target_figure_only(self):
        self.assertEqual(self.figures(ONE, "grid"), ["target_bounce.png"])

    def test_two_parameters_add_the_objective_map(self):
        self.assertEqual(self.figures(TWO, "central_composite"), ["objective_map.png", "target_bounce.png"])

    def test_optimise_adds_misfit_and_path(self):
        self.assertEqual(self.figures(ONE, "optimise", optimise_section([E])), ["optimise.png", "target_bounce.png"])
        self.assertEqual(self.figures(TWO, "optimise", optimise_section([E, MU])),
                         ["objective_map.png", "optimise.png", "target_bounce.png"])

    def test_bayesian_adds_corner_plot_and_rounds(self):
        self.assertEqual(self.figures(TWO, "bayesian", bayesian_section(TWO)),
                         ["objective_map.png", "posterior_corner.png", "posterior_rounds.png", "target_bounce.png"])

    def test_a_missing_section_is_named_and_exits_2(self):
        with tempfile.TemporaryDirectory() as d:
            study_folder(d, ONE, "optimise", {"algorithm": "bobyqa", "history": []})
            rc, out, err = run_main(d)
            self.assertEqual(rc, 2)
            self.assertIn("optimise.history", err)
            self.assertEqual(out.split(), [os.path.join(d, "plots", "target_bounce.png")], "the rest is drawn")

    def test_a_garbled_runs_csv_is_named(self):
        with tempfile.TemporaryDirectory() as d:
            study_folder(d, ONE, "grid")
            with open(os.path.join(d, "runs.csv"), "a") as f:
                f.write("9,0,1,zero,0.5,ok\n")
            rc, _, err = run_main(d)
            self.assertEqual(rc, 2)
            self.assertIn(os.path.join(d, "runs.csv"), err)
            self.assertIn("'zero'", err)


class TestStudyHelpers(unittest.TestCase):
    def test_runs_keep_repeats_and_failures(self):
        with tempfile.TemporaryDirectory() as d:
            study_folder(d, ONE, "grid")
            s = Study(d)
            # Points 0 (two repeats), 1 (failed), 2: y = 0.3, 0.31, NaN, 0.5.
            np.testing.assert_array_equal(s.runs["point"], [0, 0, 1, 2])
            np.testing.assert_allclose(s.runs["bounce"], [0.3, 0.31, np.nan, 0.5])
            self.assertEqual(s.runs["folders"], ["p0000_r00", "p0000_r01", "p0001_r00", "p0002_r00"])

    def test_surface_prediction_uses_the_coded_values(self):
        with tempfile.TemporaryDirectory() as d:
            study_folder(d, TWO, "grid")
            s = Study(d)
            # e = 0.75 -> x0 = 2 (0.75 - 0.3) / 0.6 - 1 = 0.5; mu = 0.3 -> x1 = 2 (0.2 / 0.8) - 1 = -0.5;
            # y = 0.6 + 0.3 (0.5) + 0.1 (0.5)(-0.5) = 0.725.
            self.assertAlmostEqual(float(s.predict("bounce", [0.75, 0.3])), 0.725, places=13)

    def test_log_scale_codes_in_log_space(self):
        with tempfile.TemporaryDirectory() as d:
            study_folder(d, [(K, 1e6, 1e8, "log")], "grid")
            s = Study(d)
            # 1e7 is the log centre: x = 0; 1e6 * 10^0.5 -> u = 0.25, x = -0.5.
            self.assertAlmostEqual(float(s.coded(0, 1e7)), 0.0, places=13)
            self.assertAlmostEqual(float(s.coded(0, 10 ** 6.5)), -0.5, places=13)
            self.assertAlmostEqual(float(s.predict("bounce", [10 ** 6.5])), 0.6 - 0.15, places=13)
            self.assertAlmostEqual(s.centre(0), 1e7, delta=1e-3)

    def test_objectives_by_hand(self):
        with tempfile.TemporaryDirectory() as d:
            study_folder(d, ONE, "grid")
            s = Study(d)
            y = np.array([0.62, 0.64, 0.5])  # deviations 1, 2, 5 uncertainties
            np.testing.assert_allclose(s.objective([y]), [1.0, 4.0, 25.0], rtol=1e-12)
            study_folder(d, ONE, "grid", objective="multiplicative")
            # normalised over the values given: (d - 1) / (5 - 1)
            np.testing.assert_allclose(Study(d).objective([y]), [0.0, 0.25, 1.0], rtol=1e-12, atol=1e-15)

    def test_interval_widths_are_fractions_of_the_range(self):
        with tempfile.TemporaryDirectory() as d:
            study_folder(d, [(E, 0.3, 0.9, "linear"), (K, 1e6, 1e8, "log")], "bayesian")
            s = Study(d)
            rounds = [{"lower_95": {E: 0.45, K: 1e6}, "upper_95": {E: 0.6, K: 1e7}}]
            # 0.15 / 0.6 = 0.25; log10 1e7 - log10 1e6 = 1 of 2 decades = 0.5.
            np.testing.assert_allclose(interval_widths(s, rounds), [[0.25, 0.5]], rtol=1e-12)


if __name__ == "__main__":
    unittest.main()
