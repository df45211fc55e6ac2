"""grist_plot (python/grist_plot) against synthetic output folders written in
the formats of docs/output.md: every figure is a valid PNG, and the helpers
that decide what is drawn give the values computed here by hand.

Run: PYTHONPATH=python /usr/bin/python3 tests/python/test_grist_plot.py
(ctest: python_grist_plot)."""

import contextlib
import io
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy as np

from grist_plot import cli
from grist_plot.common import file_stem
from grist_plot.discharge import flow_rate
from grist_plot.force_displacement import energy_area
from grist_plot.heap import fit_segment
from grist_plot.repeats import spread

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def write_csv(path, header, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")


def write_json(path, data):
    with open(path, "w") as f:
        json.dump(data, f)


def heap_entry(d):
    """A conical heap of 31 deg, apex 0.02 m, two half-planes, its profile CSV."""
    tan = math.tan(math.radians(31.0))
    halves, rows = [], []
    for k, az in enumerate((0.0, 180.0)):
        halves.append({"azimuth": az, "angle": 31.0, "r2": 0.99, "slope": -tan, "intercept": 0.02,
                       "r_min": 0.005, "r_max": 0.025})
        for r in np.linspace(0.001, 0.034, 12):
            rows.append((k, az, r, max(0.02 - tan * r, 0.0), 1.0 if 0.005 <= r <= 0.025 else 0.0))
    write_csv(os.path.join(d, "measurements", "heap_profile.csv"), ("half_plane", "azimuth", "r", "z", "fitted"), rows)
    return {"type": "repose_angle", "value": 31.0, "unit": "deg", "at": "end", "time": 1.0, "std": 0.0,
            "half_planes": halves, "height": 0.02, "base_diameter": 2 * 0.02 / tan,
            "angle_from_height": 31.0, "axis": [0, 0, 0], "base": 0.0,
            "reference": {"value": 31.04, "uncertainty": 0.21}, "profile": "measurements/heap_profile.csv"}


def full_folder(d):
    """One measurement of every type grist_plot draws, energy.csv and walls.csv."""
    m = {"heap": heap_entry(d)}
    t = np.linspace(0, 2, 41)
    write_csv(os.path.join(d, "measurements", "drum.csv"), ("time", "angle", "r2"),
              [(x, 30 + math.sin(5 * x), 0.98) for x in t])
    write_csv(os.path.join(d, "measurements", "drum_profile.csv"), ("x", "z", "fitted"),
              [(x, 0.5 * x, 1.0 if abs(x) < 0.04 else 0.0) for x in np.linspace(-0.05, 0.05, 21)])
    m["drum"] = {"type": "dynamic_repose_angle", "value": 30.0, "unit": "deg", "std": 0.7, "frames": 20,
                 "window": [1.0, 2.0], "series": "measurements/drum.csv",
                 "profile": "measurements/drum_profile.csv", "last_fit": {"slope": 0.5, "intercept": 0.0},
                 "reference": {"value": 31.0, "uncertainty": 1.0}}
    write_csv(os.path.join(d, "measurements", "hopper.csv"), ("time", "mass_discharged"),
              [(x, min(0.05 * x, 0.08)) for x in t])
    m["hopper"] = {"type": "discharge", "value": 0.05, "unit": "kg/s", "window": [0.32, 1.28],
                   "fractions": [0.2, 0.8], "discharge_time": 1.6, "stage_start": 0.0, "mass_discharged": 0.08,
                   "mass_left": 0.0, "initial_mass": 0.08, "series": "measurements/hopper.csv"}
    write_csv(os.path.join(d, "measurements", "press_curve.csv"), ("displacement", "force"),
              [(x, 1e4 * x if x < 3e-4 else 1e4 * (6e-4 - x)) for x in np.linspace(0, 5e-4, 26)])
    m["press"] = {"type": "force_displacement", "value": 3.0, "unit": "N", "peak_displacement": 3e-4,
                  "rupture": {"force": 3.0, "displacement": 3e-4}, "energy": 4.5e-4, "energy_per_mass": 1.0,
                  "wall": "piston", "curve": "measurements/press_curve.csv",
                  "reference": {"value": 2.8, "uncertainty": 0.3}}
    m["bounce"] = {"type": "restitution", "value": 0.8, "unit": "-",
                   "impacts": [{"time": 0.1, "v_in": 1.0, "v_out": 0.8, "e": 0.8},
                               {"time": 0.26, "v_in": 0.8, "v_out": 0.64, "e": 0.8}],
                   "from_heights": 0.8, "h1": 0.05, "h2": 0.032}
    write_csv(os.path.join(d, "measurements", "tilt.csv"), ("time", "tilt", "displacement", "rotation"),
              [(x, 10 * x, max(0.0, x - 1.5) * 0.01, 0.0) for x in t])
    m["tilt"] = {"type": "sliding_angle", "value": 15.0, "unit": "deg", "rolling_angle": None,
                 "series": "measurements/tilt.csv", "reference": {"value": 16.0, "uncertainty": 2.0}}
    m["forces"] = {"type": "contact_forces", "value": 0.01, "unit": "N", "count": 500, "std": 0.008,
                   "max": 0.06, "strong_fraction": 0.38,
                   "histogram": {"edges": [0, 0.5, 1, 1.5, 2, 3, 6], "counts": [150, 140, 100, 60, 40, 10]},
                   "orientation": {"edges_deg": [0, 30, 60, 90], "strong": [90, 60, 40], "all": [200, 180, 120]}}
    m["product"] = {"type": "product_size", "value": 1.8e-3, "unit": "m", "sieves": [2e-4, 5e-4, 1e-3, 2e-3],
                    "passing": [0.04, 0.09, 0.18, 0.6], "measured_passing": [0.05, 0.1, 0.2, 0.55],
                    "psd_mean_error": 0.12, "dust_size": 2e-4, "feed_size": 1.91e-3}
    m["bed"] = {"type": "bed_height", "value": 0.012, "unit": "m", "slice": 5e-4, "bottom": 0.0,
                "solid_volume": 1e-6, "reference": {"value": 0.0125, "uncertainty": 0.0005}}
    write_json(os.path.join(d, "results.json"), {"scenario": "synthetic.yaml", "name": "synthetic",
                                                 "status": "completed", "measurements": m})
    write_csv(os.path.join(d, "energy.csv"), ("time", "kinetic_translational", "kinetic_rotational", "potential",
                                               "total"),
              [(x, math.exp(-3 * x), 0.1 * math.exp(-3 * x), 1 - 0.1 * x, 1 - 0.1 * x + 1.1 * math.exp(-3 * x))
               for x in t])
    walls = []
    for name in ("bin", "piston"):
        walls += [f"{name}_{c}" for c in ("fx", "fy", "fz", "torque_axis", "power", "work", "mass_processed")]
    walls.append("piston_travel")
    write_csv(os.path.join(d, "walls.csv"), ["time"] + walls, [[x] + [x] * len(walls) for x in t])
    return sorted(m)


def run_main(d):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([d])
    return rc, out.getvalue(), err.getvalue()


class PngChecks:
    def assertPng(self, path):
        self.assertTrue(os.path.isfile(path), f"{path} not written")
        with open(path, "rb") as f:
            head = f.read(24)
        self.assertEqual(head[:8], PNG_SIGNATURE, f"{path} is not a PNG")
        self.assertEqual(head[12:16], b"IHDR")
        width, height = struct.unpack(">II", head[16:24])
        # figure() sizes are 7-11 in wide, 4.5-13 in tall, at 120 dpi.
        self.assertTrue(600 <= width <= 1500 and 400 <= height <= 1800, f"{path}: {width} x {height} px")
        self.assertGreater(os.path.getsize(path), 10_000, f"{path}: too small to hold a figure")
        import matplotlib.image
        self.assertEqual(matplotlib.image.imread(path).shape[:2], (height, width))


class TestFolder(unittest.TestCase, PngChecks):
    def test_every_measurement_and_series_gets_its_png(self):
        with tempfile.TemporaryDirectory() as d:
            names = full_folder(d)
            rc, out, err = run_main(d)
            self.assertEqual(rc, 0, err)
            expected = [os.path.join(d, "plots", f"{n}.png") for n in names + ["energy", "walls"]]
            for p in expected:
                self.assertPng(p)
            self.assertEqual(sorted(out.split()), sorted(expected), "the list of PNGs printed")
            self.assertEqual([f for f in os.listdir(os.path.join(d, "plots")) if f.startswith(".")], [],
                             "a temporary file was left")

    def test_unknown_type_is_skipped_with_a_note(self):
        with tempfile.TemporaryDirectory() as d:
            write_json(os.path.join(d, "results.json"),
                       {"name": "x", "measurements": {"odd": {"type": "psd", "value": 1.0, "unit": "m"}}})
            rc, out, err = run_main(d)
            self.assertEqual(rc, 0)
            self.assertIn("'odd'", err)
            self.assertIn("'psd'", err)
            self.assertFalse(os.path.exists(os.path.join(d, "plots", "odd.png")))

    def test_a_name_that_is_no_file_name_gets_a_safe_one(self):
        with tempfile.TemporaryDirectory() as d:
            write_json(os.path.join(d, "results.json"), {"name": "x", "measurements": {
                "../bed height": {"type": "bed_height", "value": 0.01, "unit": "m"}}})
            rc, out, err = run_main(d)
            self.assertEqual(rc, 0, err)
            self.assertEqual(out.split(), [os.path.join(d, "plots", "_bed_height.png")])

    def test_missing_csv_is_named_and_the_rest_still_drawn(self):
        with tempfile.TemporaryDirectory() as d:
            full_folder(d)
            os.remove(os.path.join(d, "measurements", "hopper.csv"))
            rc, out, err = run_main(d)
            self.assertEqual(rc, 2)
            self.assertIn(os.path.join(d, "measurements", "hopper.csv"), err)
            self.assertPng(os.path.join(d, "plots", "heap.png"))
            self.assertFalse(os.path.exists(os.path.join(d, "plots", "hopper.png")))

    def test_heap_without_a_fit_is_drawn_with_its_reason(self):
        # A measurement that found no flank writes null and its reason; its
        # half-planes carry no line (ok false). The figure still shows the
        # profile, and its title the reason (a hopper that jammed, the
        # grains still standing in it, 2026-12-18).
        with tempfile.TemporaryDirectory() as d:
            e = heap_entry(d)
            e["value"], e["std"] = None, None
            e["reason"] = "only 0 of 8 half-planes have 3 or more surface points in the fit band"
            e["half_planes"] = [{"azimuth": h["azimuth"], "ok": False, "points": 2} for h in e["half_planes"]]
            write_json(os.path.join(d, "results.json"), {"name": "x", "measurements": {"heap": e}})
            rc, out, err = run_main(d)
            self.assertEqual(rc, 0, err)
            self.assertPng(os.path.join(d, "plots", "heap.png"))
            # an ok half-plane without its line is still an error
            e["half_planes"][0] = {"azimuth": 0.0, "ok": True, "angle": 31.0}
            write_json(os.path.join(d, "results.json"), {"name": "x", "measurements": {"heap": e}})
            rc, _, err = run_main(d)
            self.assertEqual(rc, 2)
            self.assertIn("half_planes[0]: expected slope", err)

    def test_garbled_results_exit_2_naming_the_file(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "results.json"), "w") as f:
                f.write('{"name": "x", "measurements": {')
            env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(cli.__file__)))
            p = subprocess.run([sys.executable, "-m", "grist_plot", d], capture_output=True, text=True, env=env)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(os.path.join(d, "results.json"), p.stderr)
            self.assertIn("line 1", p.stderr)

    def test_missing_results_and_folder_exit_2(self):
        with tempfile.TemporaryDirectory() as d:
            rc, _, err = run_main(d)
            self.assertEqual(rc, 2)
            self.assertIn(os.path.join(d, "results.json"), err)
            rc, _, err = run_main(os.path.join(d, "nowhere"))
            self.assertEqual(rc, 2)
            self.assertIn("nowhere", err)

    def test_repeat_folder_gets_repeat_pngs(self):
        with tempfile.TemporaryDirectory() as d:
            values = [30.2, 31.5, None, 30.9]
            write_json(os.path.join(d, "summary.json"), {
                "scenario": "heap.yaml", "name": "heap", "repeats": 4, "seeds": [1, 2, 3, 4],
                "runs": ["repeat_00", "repeat_01", "repeat_02", "repeat_03"],
                "measurements": {"repose": {"type": "repose_angle", "unit": "deg",
                                            "value": {"mean": 30.87, "std": 0.65, "min": 30.2, "max": 31.5,
                                                      "values": values, "count": 3},
                                            "reference": {"value": 31.04, "uncertainty": 0.21}}}})
            rc, out, err = run_main(d)
            self.assertEqual(rc, 0, err)
            self.assertPng(os.path.join(d, "plots", "repeat_repose.png"))
            self.assertEqual(out.split(), [os.path.join(d, "plots", "repeat_repose.png")])


class TestHelpers(unittest.TestCase):
    def test_repose_segment_ends_on_the_fitted_line(self):
        # z = h - tan(31 deg) r over [5, 25] mm, h = 20 mm: by hand
        # z(5 mm) = 20 - 3.00434 = 16.99566 mm, z(25 mm) = 20 - 15.02170 = 4.97830 mm.
        tan31 = 0.6008606190275604
        (r0, z0), (r1, z1) = fit_segment({"slope": -tan31, "intercept": 0.02, "r_min": 0.005, "r_max": 0.025})
        self.assertEqual((r0, r1), (0.005, 0.025))
        self.assertAlmostEqual(z0, 0.01699569690486, places=12)
        self.assertAlmostEqual(z1, 0.00497848452431, places=12)

    def test_energy_area_is_the_trapezoid_integral_up_to_rupture(self):
        # d = 0,1,2,3 mm, f = 0,2,2,0 N, rupture at 2.5 mm where f = 1 N (linear):
        # 1 + 2 + (2 + 1) / 2 * 0.5 = 3.75 N mm.
        e, d, f = energy_area([0, 1e-3, 2e-3, 3e-3], [0, 2, 2, 0], upto=2.5e-3)
        self.assertAlmostEqual(e, 3.75e-3, places=15)
        self.assertAlmostEqual(d[-1], 2.5e-3, places=15)
        self.assertAlmostEqual(f[-1], 1.0, places=12)
        # Without a rupture: the whole curve, 1 + 2 + 1 = 4 N mm.
        self.assertAlmostEqual(energy_area([0, 1e-3, 2e-3, 3e-3], [0, 2, 2, 0])[0], 4e-3, places=15)
        # A linear curve f = k d cut between samples: k u^2 / 2 exactly.
        x = np.linspace(0, 1e-3, 11)
        self.assertAlmostEqual(energy_area(x, 5e3 * x, upto=7.3e-4)[0], 0.5 * 5e3 * 7.3e-4 ** 2, places=15)

    def test_flow_rate_of_a_linear_discharge_is_its_slope(self):
        t = np.cumsum(np.r_[0.0, np.random.default_rng(3).uniform(0.005, 0.02, 80)])  # uneven sampling
        q = flow_rate(t, 0.01 + 0.037 * t)
        np.testing.assert_allclose(q, 0.037, rtol=1e-10)

    def test_flow_rate_smoothing_does_not_shift_a_ramp(self):
        # m = a t^2: second-order differences (one-sided ones at the ends too) give
        # 2 a t exactly, and a centred average of a linear rate keeps it.
        t = np.linspace(0, 1, 51)
        q = flow_rate(t, 0.2 * t ** 2, smoothing=7)
        np.testing.assert_allclose(q, 0.4 * t, rtol=1e-10, atol=1e-13)

    def test_spread_of_repeats_skips_runs_without_a_value(self):
        mean, std, n = spread([1.0, 2.0, None, 4.0])
        self.assertEqual(n, 3)
        self.assertAlmostEqual(mean, 7 / 3, places=14)
        self.assertAlmostEqual(std, math.sqrt(7 / 3), places=14)  # (16/9 + 1/9 + 25/9) / 2

    def test_measurement_names_become_safe_file_names(self):
        self.assertEqual(file_stem("a/b c"), "a_b_c")
        self.assertEqual(file_stem("../x"), "_x")


if __name__ == "__main__":
    unittest.main()


class TestBreakageFitFolder(unittest.TestCase, PngChecks):
    def test_fit_json_gets_probability_and_e50_figures(self):
        with tempfile.TemporaryDirectory() as d:
            e = sorted(300 * math.exp(0.6 * x) for x in np.linspace(-2, 2, 12))
            cls = {"size": 4.25e-3, "size_range": [4e-3, 4.5e-3], "n": 12, "specific_energies": e,
                   "plotting_positions": [(i + 0.5) / 12 for i in range(12)],
                   "lognormal": {"e50": {"value": 300.0}, "sigma": {"value": 0.6}}}
            model = {"sizes": [4.25e-3, 4.75e-3], "medians": [300.0, 250.0], "e_inf": {"value": 26.87},
                     "d0": {"value": 12.56e-3}, "phi": {"value": 2.75}, "k_p": 53.43e6, "k_st": 230e9, "r2": 0.9}
            write_json(os.path.join(d, "fit.json"), {"command": "fit breakage", "classes": [cls],
                                                     "size_model": [model]})
            rc, out, err = run_main(d)
            self.assertEqual(rc, 0, err)
            for n in ("breakage_probability", "e50_size_model"):
                self.assertPng(os.path.join(d, "plots", f"{n}.png"))
            self.assertFalse(os.path.exists(os.path.join(d, "plots", "energy.png")))

