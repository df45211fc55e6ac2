"""scripts/figures/hopper_friction_sweep.py: a run's numbers recorded into
the sweep CSV in the units of its columns, the figure drawn from the CSV and
a run folder together, and a CSV without the columns refused.

Run: /usr/bin/python3 tests/python/test_hopper_sweep_figure.py
(ctest: python_hopper_sweep_figure)."""

import csv
import importlib.util
import json
import os
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "figures", "hopper_friction_sweep.py")
spec = importlib.util.spec_from_file_location("hopper_friction_sweep", SCRIPT)
sweep = importlib.util.module_from_spec(spec)
spec.loader.exec_module(sweep)


def fake_run(root, name, time, rate, angle):
    d = os.path.join(root, name)
    os.makedirs(d)
    results = {"measurements": {
        "discharge": {"value": rate, "discharge_time": time},
        "pile_angle": {"value": angle, "std": None if angle is None else 2.5,
                       "angle_from_height": None if angle is None else angle - 10,
                       "angle_from_moments": None if angle is None else angle - 5,
                       "height": 0.0311, "base_diameter": 0.129}}}
    with open(os.path.join(d, "results.json"), "w", encoding="utf-8") as fh:
        json.dump(results, fh)
    return d


class Sweep(unittest.TestCase):
    def test_record_then_draw(self):
        with tempfile.TemporaryDirectory() as tmp:
            table = os.path.join(tmp, "sweep.csv")
            a = fake_run(tmp, "a", 1.5, 0.0625, 38.0)
            b = fake_run(tmp, "b", 1.2, 0.085, 24.0)
            sweep.record(table, "0.425", "0.3", "4", a)
            sweep.record(table, "0.2", "0.3", "4", b)
            with open(table, encoding="utf-8", newline="") as fh:
                rows = list(csv.DictReader(fh))
            self.assertEqual(len(rows), 2)  # one header, written once
            self.assertAlmostEqual(float(rows[0]["pile_height_mm"]), 31.1)  # m -> mm
            self.assertAlmostEqual(float(rows[1]["pile_diameter_mm"]), 129.0)
            self.assertEqual(rows[0]["source"], "a")
            pts = sweep.points_of(table)
            self.assertEqual(pts[1], (0.2, 0.3, 1.2, 24.0, 14.0))
            png = os.path.join(tmp, "sweep.png")
            c = fake_run(tmp, "c", 1.4, 0.07, 25.0)
            sweep.draw(png, ["--grains", "5000", table, f"0.425,0,{c}"])
            # a hopper that jammed: no discharge time and no pile, empty cells, still drawn
            jam = fake_run(tmp, "jam", None, 0.05, None)
            sweep.record(table, "1.0", "0.3", "4", jam)
            with open(table, encoding="utf-8", newline="") as fh:
                last = list(csv.DictReader(fh))[-1]
            self.assertEqual((last["discharge_time_s"], last["pile_angle_deg"], last["pile_height_mm"]), ("", "", ""))
            self.assertEqual(last["mass_flow_kg_s"], "0.05")
            self.assertEqual(sweep.points_of(table)[-1][:4], (1.0, 0.3, None, None))
            sweep.draw(png, ["--grains", "5000", table])
            with open(png, "rb") as fh:
                self.assertEqual(fh.read(8), b"\x89PNG\r\n\x1a\n")

    def test_table_without_columns_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            table = os.path.join(tmp, "bad.csv")
            with open(table, "w", encoding="utf-8") as fh:
                fh.write("mu,f\n0.2,0.3\n")
            with self.assertRaises(SystemExit) as e:
                sweep.points_of(table)
            self.assertIn("missing seed", str(e.exception))


if __name__ == "__main__":
    unittest.main()
