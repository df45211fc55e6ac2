#!/usr/bin/env python3
"""Scaling benchmark (issue: the hot path): the settle bed of bench/settle.yaml
at several sizes, the box's floor area grown with the sphere count so the bed
is the same (0.1 x 0.1 m for 20,000 spheres, the fill 60 mm deep, solid
fraction 0.14 at rest), timed by grist_settle_bench over the same steps for
every size. Prints a Markdown table (particle-steps/s, cost per
particle-step relative to the smallest bed, bytes per particle from the
peak resident memory, the share of each phase) and writes the raw JSON.

  python3 bench/settle_scaling.py build/bench/grist_settle_bench \
      [--sizes 20000,100000,500000,2000000] [--steps 100] [--threads 1] [--out DIR]

The first steps of a bed poured at rest are free fall: the pair loop checks
neighbour candidates, few touch. The figures measure how the cost of the
list, the pair loop's memory traffic and the integration grow with the bed,
not the contact law (the settle benchmark itself does that)."""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

SCENARIO = """simulation: {{name: settle-scaling-{n}, seed: 1, gravity: [0, 0, -9.81], timestep: 1.9e-5}}
materials:
  bead: {{density: 1500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}}
interactions:
  - {{between: [bead, bead], restitution: 0.5, static_friction: 0.5}}
contact_model: {{normal: hertz_mindlin, damping: tsuji}}
particles:
  sphere: {{material: bead, shape: sphere, diameter: 2.0e-3}}
walls:
  box: {{type: box, min: [{lo}, {lo}, 0], max: [{hi}, {hi}, 0.2], material: bead}}
insert:
  - {{particles: sphere, count: {n}, region: {{type: box, min: [{lo}, {lo}, 0], max: [{hi}, {hi}, 0.06]}}}}
stages:
  - {{name: settle, duration: {duration}}}
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench", help="path of grist_settle_bench")
    ap.add_argument("--sizes", default="20000,100000,500000,2000000")
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", default=None, help="folder for the scenarios and results (default: a temporary one)")
    a = ap.parse_args()
    out = a.out or tempfile.mkdtemp(prefix="grist-scaling-")
    os.makedirs(out, exist_ok=True)
    rows = []
    for n in [int(s) for s in a.sizes.split(",")]:
        half = 0.05 * math.sqrt(n / 20000.0)
        path = os.path.join(out, f"settle_{n}.yaml")
        with open(path, "w") as f:
            f.write(SCENARIO.format(n=n, lo=f"{-half:.6g}", hi=f"{half:.6g}", duration=f"{(a.steps + 10) * 1.9e-5:.6g}"))
        run = subprocess.run([a.bench, path, "--steps", str(a.steps), "--threads", str(a.threads), "--profile"],
                             capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"{a.bench} {path}: exit {run.returncode}\n{run.stderr}")
        r = json.loads(run.stdout)
        r["box_side"] = 2 * half
        rows.append(r)
        print(f"{n} spheres: {r['particle_steps_per_second']:.3e} particle-steps/s", file=sys.stderr)
    with open(os.path.join(out, "scaling.json"), "w") as f:
        json.dump(rows, f, indent=1)
    base = rows[0]["particles"] / rows[0]["particle_steps_per_second"] / rows[0]["particles"]
    phases = sorted(rows[0].get("phase_seconds", {}).keys())
    shown = [p for p in phases if any(r["phase_seconds"][p] > 0.01 * r["wall_seconds"] for r in rows)]
    print(f"| spheres | box side (m) | steps | particle-steps/s | cost per particle-step vs {rows[0]['particles']:,} | "
          "peak memory (MiB) | bytes per particle | " + " | ".join(shown) + " |")
    print("| " + " | ".join(["---"] * (7 + len(shown))) + " |")
    for r in rows:
        cost = 1.0 / r["particle_steps_per_second"]
        mib = r["peak_memory_mib"]
        share = [f"{100 * r['phase_seconds'][p] / r['wall_seconds']:.0f} %" for p in shown]
        print(f"| {r['particles']:,} | {r['box_side']:.4g} | {r['steps']} | {r['particle_steps_per_second']:.3e} | "
              f"{cost / base:.2f} | {mib:.0f} | {mib * 1048576 / r['particles']:.0f} | " + " | ".join(share) + " |")
    print(f"(raw figures: {os.path.join(out, 'scaling.json')})", file=sys.stderr)


if __name__ == "__main__":
    main()
