#!/usr/bin/env bash
# SIGINT finishes the step, writes a checkpoint, exits 130 and says how to
# resume; --resume then finishes the run with the same final state, to the
# bit, as an uninterrupted run (same thread count).
set -u
grist=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cat > "$tmp/s.yaml" <<YAML
simulation: {name: irq, seed: 5, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
contact_model: {rolling: epsd}
particles:
  bead: {material: glass, shape: sphere, diameter: 2.0e-3}
walls:
  bin: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.04], material: glass}
insert:
  - {particles: bead, count: 600, region: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.04]}}
stages:
  - {name: settle, duration: 1.5}
output: {directory: $tmp/unused, interval: 0.05, series: [energy], checkpoint: {interval: 0.5, keep: 2}}
YAML

"$grist" run "$tmp/s.yaml" --out "$tmp/full" --threads 1 --quiet > /dev/null || fail "uninterrupted run failed"

"$grist" run "$tmp/s.yaml" --out "$tmp/cut" --threads 1 --quiet > "$tmp/out" 2> "$tmp/err" &
pid=$!
# Interrupt right after the first periodic checkpoint (t = 0.5 s of 1.5 s),
# so the signal lands mid-run whatever the machine's speed.
for _ in $(seq 600); do
  ls "$tmp/cut/checkpoints/"*.grist > /dev/null 2>&1 && break
  sleep 0.1
done
kill -INT $pid
wait $pid
rc=$?
[[ $rc -eq 130 ]] || fail "interrupted run exited $rc, expected 130 ($(cat "$tmp/err"))"
grep -q -- "--resume" "$tmp/err" || fail "no resume hint: $(cat "$tmp/err")"
ls "$tmp/cut/checkpoints/"*.grist > /dev/null 2>&1 || fail "no checkpoint written on SIGINT"
[[ ! -e $tmp/cut/results.json ]] || fail "an interrupted run wrote results.json as if complete"

"$grist" run "$tmp/s.yaml" --out "$tmp/cut" --threads 1 --quiet --resume > "$tmp/out2" 2>&1 || fail "resume failed: $(cat "$tmp/out2")"
python3 - "$tmp/full/results.json" "$tmp/cut/results.json" <<'PY' || fail "resumed run differs from the uninterrupted one"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["steps"] == b["steps"], (a["steps"], b["steps"])
assert a["energy"] == b["energy"], (a["energy"], b["energy"])
PY
cmp -s "$tmp/full/energy.csv" "$tmp/cut/energy.csv" || fail "energy.csv of the resumed run differs"
echo "interrupt and resume: ok"
