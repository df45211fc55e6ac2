#!/usr/bin/env python3
"""Scaling benchmark (issue: the hot path): the settle bed of bench/settle.yaml
at several sizes, the box's floor area grown with the sphere count so the bed
is the same (0.1 x 0.1 m for 20,000 spheres, the fill 60 mm deep, solid
fraction 0.14 at rest), timed by grist_settle_bench over the same steps for
every size. Prints a Markdown table (particle-steps/s, cost per
particle-step relative to the smallest bed, bytes per particle from the
peak resident memory, the share of each phase) and writes the raw JSON.

  python3 bench/settle_scaling.py build/bench/grist_settle_bench \
      [--sizes 20000,100000,500000,2000000] [--steps 100] [--threads 1] [--out DIR] \
      [--settled particles.csv]

The first steps of a bed poured at rest are free fall: the pair loop checks
neighbour candidates, few touch. The figures measure how the cost of the
list, the pair loop's memory traffic and the integration grow with the bed,
not the contact law (the settle benchmark itself does that).

With --settled, every size is instead the settled 20,000-sphere bed (the last
frame of a particles.csv written by `grist run` of the settle benchmark with
`series: [particles]`) laid side by side in a grid of 0.1 x 0.1 m tiles, a x b
of them (as square as the count allows: 100,000 = 5 x 1), placed at rest with
`at:` (tangential springs start empty), so the pair loop runs the contact law
on about 4.6 contacts a sphere from the first step at every size. grist
refuses explicit particles that overlap by more than 1 % of a radius (their
elastic energy would throw them apart); the deepest overlaps at the bed's
floor are about that, so the diameter is reduced by what brings the deepest
to 0.95 % (a few tenths of a micrometre)."""
import argparse
import itertools
import json
import math
import os
import subprocess
import sys
import tempfile

# The settle benchmark's beads, walls and stage; the two kinds of bed differ
# in the sphere diameter, the box and the insertion.
BED = """simulation: {{name: {name}-{n}, seed: 1, gravity: [0, 0, -9.81], timestep: 1.9e-5}}
materials:
  bead: {{density: 1500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}}
interactions:
  - {{between: [bead, bead], restitution: 0.5, static_friction: 0.5}}
contact_model: {{normal: hertz_mindlin, damping: tsuji}}
particles:
  sphere: {{material: bead, shape: sphere, diameter: {diameter:.9g}}}
walls:
  box: {{type: box, min: [{xlo}, {ylo}, 0], max: [{xhi}, {yhi}, 0.2], material: bead}}
insert:
{insert}
stages:
  - {{name: settle, duration: {duration}}}
"""
POURED = "  - {{particles: sphere, count: {n}, region: {{type: box, min: [{lo}, {lo}, 0], max: [{hi}, {hi}, 0.06]}}}}"
TILE = 0.1  # m, the settle benchmark's box side
DIAMETER = 2.0e-3  # m, the settle benchmark's beads


def settled_diameter(bed):
    """The bead diameter that leaves no overlap, sphere-sphere or sphere-wall
    (the floor and the tile's four sides), deeper than 0.95 % of a radius."""
    r, allowed = 0.5 * DIAMETER, 0.0095 * 0.5 * DIAMETER
    wall = max(max(r - z, r - (x + 0.5 * TILE), r - (0.5 * TILE - x), r - (y + 0.5 * TILE), r - (0.5 * TILE - y))
               for x, y, z in bed)
    cells = {}
    for n, (x, y, z) in enumerate(bed):
        cells.setdefault((int(x // DIAMETER), int(y // DIAMETER), int(z // DIAMETER)), []).append(n)
    offsets = list(itertools.product((-1, 0, 1), repeat=3))
    pair = max((DIAMETER - math.dist(bed[m], bed[n])
                for (i, j, k), members in cells.items()
                for di, dj, dk in offsets
                for m in cells.get((i + di, j + dj, k + dk), ())
                for n in members if m < n), default=0.0)
    # a smaller diameter takes its whole reduction off a pair's overlap, half of it off a wall's
    return DIAMETER - max(0.0, pair - allowed, 2 * (wall - allowed))


def read_bed(path):
    """The last frame's centres of a grist particles.csv (particles_layout: single)."""
    with open(path) as f:
        head = f.readline().strip().split(",")
        it, ix, iy, iz = (head.index(k) for k in ("time", "x", "y", "z"))
        frames = {}
        for line in f:
            c = line.split(",")
            frames.setdefault(c[it], []).append((float(c[ix]), float(c[iy]), float(c[iz])))
    return frames[max(frames, key=float)]


def tiles_for(n, bed):
    """a x b tiles of the bed for n spheres, a >= b and as square as possible."""
    if n % len(bed):
        sys.exit(f"--settled: {n} is not a multiple of the bed's {len(bed)} spheres")
    k = n // len(bed)
    b = max(d for d in range(1, int(math.isqrt(k)) + 1) if k % d == 0)
    return k // b, b


def poured_scenario(n, duration):
    """The settle bed poured at rest, its floor grown with n."""
    half = 0.05 * math.sqrt(n / 20000.0)
    lo, hi = f"{-half:.6g}", f"{half:.6g}"
    return BED.format(name="settle-scaling", n=n, diameter=DIAMETER, xlo=lo, xhi=hi, ylo=lo, yhi=hi,
                      insert=POURED.format(n=n, lo=lo, hi=hi), duration=duration), (2 * half, 2 * half)


def settled_scenario(n, bed, diameter, duration):
    """The settled bed in a x b tiles, its beads of the given diameter."""
    a, b = tiles_for(n, bed)
    rows = []
    for i in range(a):
        for j in range(b):
            ox, oy = (i - 0.5 * (a - 1)) * TILE, (j - 0.5 * (b - 1)) * TILE
            rows.extend(f"      - [{x + ox:.9g}, {y + oy:.9g}, {z:.9g}]" for x, y, z in bed)
    insert = "  - particles: sphere\n    at:\n" + "\n".join(rows)
    return BED.format(name="settled-scaling", n=n, diameter=diameter, xlo=f"{-0.5 * a * TILE:.6g}",
                      xhi=f"{0.5 * a * TILE:.6g}", ylo=f"{-0.5 * b * TILE:.6g}", yhi=f"{0.5 * b * TILE:.6g}",
                      insert=insert, duration=duration), (a * TILE, b * TILE)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench", help="path of grist_settle_bench")
    ap.add_argument("--sizes", default="20000,100000,500000,2000000")
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", default=None, help="folder for the scenarios and results (default: a temporary one)")
    ap.add_argument("--settled", default=None, help="particles.csv of a settled 20,000-sphere bed to tile")
    a = ap.parse_args()
    bed = read_bed(a.settled) if a.settled else None
    diameter = settled_diameter(bed) if bed else DIAMETER
    out = a.out or tempfile.mkdtemp(prefix="grist-scaling-")
    os.makedirs(out, exist_ok=True)
    rows = []
    for n in [int(s) for s in a.sizes.split(",")]:
        duration = f"{(a.steps + 10) * 1.9e-5:.6g}"
        path = os.path.join(out, f"{'settled' if bed else 'settle'}_{n}.yaml")
        text, box = settled_scenario(n, bed, diameter, duration) if bed else poured_scenario(n, duration)
        with open(path, "w") as f:
            f.write(text)
        run = subprocess.run([a.bench, path, "--steps", str(a.steps), "--threads", str(a.threads), "--profile"],
                             capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"{a.bench} {path}: exit {run.returncode}\n{run.stderr}")
        r = json.loads(run.stdout)
        r["box"] = box
        rows.append(r)
        print(f"{n} spheres: {r['particle_steps_per_second']:.3e} particle-steps/s", file=sys.stderr)
    with open(os.path.join(out, "scaling.json"), "w") as f:
        json.dump(rows, f, indent=1)
    base = rows[0]["particles"] / rows[0]["particle_steps_per_second"] / rows[0]["particles"]
    phases = sorted(rows[0].get("phase_seconds", {}).keys())
    shown = [p for p in phases if any(r["phase_seconds"][p] > 0.01 * r["wall_seconds"] for r in rows)]
    print(f"| spheres | box (m) | steps | particle-steps/s | cost per particle-step vs {rows[0]['particles']:,} | "
          "contacts per sphere | " + ("resident memory at the end" if bed else "peak memory") + " (MiB) | bytes per particle | " + " | ".join(shown) + " |")
    print("| " + " | ".join(["---"] * (8 + len(shown))) + " |")
    for r in rows:
        cost = 1.0 / r["particle_steps_per_second"]
        mib = r["resident_memory_mib"] if bed else r["peak_memory_mib"]
        share = [f"{100 * r['phase_seconds'][p] / r['wall_seconds']:.0f} %" for p in shown]
        print(f"| {r['particles']:,} | {r['box'][0]:.4g} x {r['box'][1]:.4g} | {r['steps']} | {r['particle_steps_per_second']:.3e} | "
              f"{cost / base:.2f} | {r['contacts_per_particle']:.2f} | {mib:.0f} | {mib * 1048576 / r['particles']:.0f} | " + " | ".join(share) + " |")
    print(f"(raw figures: {os.path.join(out, 'scaling.json')})", file=sys.stderr)


if __name__ == "__main__":
    main()
