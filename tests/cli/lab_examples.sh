#!/usr/bin/env bash
# The three fast lab-test examples run as they are (examples/, docs/
# experiments_lab_tests.md) and their measurements hold against closed forms:
#  - rice_restitution_drop: a flat grain meets the plate with its central
#    sphere, under its mass centre, so each grain's first impact gives back
#    the rice-steel restitution the scenario sets, e = 0.68 (Hertz-Mindlin
#    damping is built from e), and sqrt(h2/h1) = e (no drag, no spin);
#  - corn_tilting_plate: the glued block cannot slide before
#    tan(alpha) = mu_s = 0.22 (Coulomb), and with 0.05 mm of slip as the
#    onset at 0.05 rad/s it is seen within 0.5 deg after it;
#  - rice_compression: until the spheres beside the central one touch
#    (D < 0.07 mm), the grain is two equal Hertz contacts in series,
#    F = (4/3) E* sqrt(H/2) (D/2)^1.5: d(F^(2/3))/dD = ((4/3) E* sqrt(H/2))^(2/3) / 2.
# Plots are switched off (they need matplotlib and take longer than the runs).
set -u
grist=$1
examples=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

for name in rice_restitution_drop corn_tilting_plate rice_compression; do
  sed 's/plots: true/plots: false/' "$examples/$name.yaml" > "$tmp/$name.yaml"
  "$grist" run "$tmp/$name.yaml" --threads 1 --quiet --out "$tmp/$name" > "$tmp/$name.log" 2>&1 ||
    { cat "$tmp/$name.log"; fail "$name did not run"; }
done

python3 - "$tmp" <<'PY' || fail "a measurement is off (above)"
import csv, json, math, sys
tmp = sys.argv[1]
ok = True
def check(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond

m = json.load(open(f"{tmp}/rice_restitution_drop/results.json"))["measurements"]["restitution_rice_steel"]
first = m["impacts"][:3]   # the three grains' first impacts (dropped from 40, 70, 100 mm)
for i in first:
    check(abs(i["e"] - 0.68) < 0.005, f"first impact at v_in = {i['v_in']:.3f} m/s: e = {i['e']:.4f} (0.68)")
check(abs(m["from_heights"] - 0.68) < 0.005, f"sqrt(h2/h1) = {m['from_heights']:.4f} (0.68)")
check(abs(m["h1"] - 0.040) < 1e-4, f"h1 = {m['h1']:.5f} m (dropped from 40 mm)")

m = json.load(open(f"{tmp}/corn_tilting_plate/results.json"))["measurements"]["sliding_glued"]
onset = math.degrees(math.atan(0.22))
check(m["value"] is not None and onset <= m["value"] <= onset + 0.5,
      f"glued block slides at {m['value']} deg (atan 0.22 = {onset:.3f} deg, + < 0.5 deg)")

m = json.load(open(f"{tmp}/rice_compression/results.json"))["measurements"]["compression"]
E = 1.4366e8; nu = 0.4; Es = 2 * 7.9e10 * 1.3; nus = 0.3
Estar = 1 / ((1 - nu**2) / E + (1 - nus**2) / Es)
k = 4 / 3 * Estar * math.sqrt(1.528e-3 / 2)
pts = [(float(r["displacement"]), float(r["force"]))
       for r in csv.DictReader(open(f"{tmp}/rice_compression/" + m["curve"]))]
pts = [(d, f ** (2 / 3)) for d, f in pts if 0.02e-3 < d < 0.07e-3]
n = len(pts); sx = sum(d for d, _ in pts); sy = sum(y for _, y in pts)
slope = (n * sum(d * y for d, y in pts) - sx * sy) / (n * sum(d * d for d, _ in pts) - sx * sx)
want = k ** (2 / 3) / 2
check(n > 50 and abs(slope / want - 1) < 0.01,
      f"d(F^2/3)/dD = {slope:.1f} over {n} points, Hertz in series {want:.1f}")
check(m["value"] > k * (0.29e-3 / 2) ** 1.5, f"peak {m['value']:.2f} N above the one-sphere Hertz force")
check(abs(m["energy_per_mass"] - m["energy"] / 1.608e-5) < 1e-9 * m["energy_per_mass"],
      "energy per mass = energy / grain mass (eq. 6)")
sys.exit(0 if ok else 1)
PY
echo "lab examples OK"
